"""Shared helpers of the drape Python tests."""

import numpy as np
import pytest

import drape

ALL_IDS = drape.env_ids()
LISTED_IDS = drape.env_ids(deprecated=False)
CURRENT_IDS = [e.id for e in drape.envs() if e.standing == "current"]
ROPE_ID = "drape/FlattenRope-v0"
CLOTH_ID = "drape/SmoothCloth-v0"
TRACKING_ID = "drape/RopeUnloop-v0"


def assert_obs_equal(a: dict, b: dict) -> None:
    """Two observations are bit-identical."""
    assert sorted(a) == sorted(b) == ["depth", "mask", "rgb"]
    for key in a:
        assert a[key].dtype == b[key].dtype
        np.testing.assert_array_equal(a[key], b[key], err_msg=key)


def mask_action(obs: dict, rng: np.random.Generator) -> np.ndarray:
    """A random pick-pull whose pick pixel lies on the object (so physics runs)."""
    rows, cols = np.nonzero(obs["mask"][..., 0])
    a = rng.uniform(-1, 1, 6).astype(np.float32)
    if len(rows):
        k = rng.integers(len(rows))
        h, w, _ = obs["mask"].shape
        a[0] = (2 * cols[k] + 1) / w - 1
        a[1] = (2 * rows[k] + 1) / h - 1
    return a


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(0)
