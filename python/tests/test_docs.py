"""The examples in the package's docstrings run and print what they say."""

import doctest

import pytest

import drape
import drape.env


@pytest.mark.parametrize("module", [drape, drape.env])
def test_docstring_examples(module):
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0, result
