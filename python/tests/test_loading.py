"""libmujoco is found from the mujoco wheel, never from the dynamic loader's cache.

The project's set-up also registers a copy of the library with ldconfig, so a plain import would
succeed even if the package could not find the library itself; these tests read the loader's
own trace (LD_DEBUG) in a fresh process to see where it came from.
"""

import os
import pathlib
import subprocess
import sys

import mujoco

import drape._drape

WHEEL_DIR = pathlib.Path(mujoco.__file__).resolve().parent
EXTENSION = pathlib.Path(drape._drape.__file__).resolve()


def loader_trace(code: str) -> list[str]:
    env = {k: v for k, v in os.environ.items() if k != "LD_LIBRARY_PATH"}
    env["LD_DEBUG"] = "libs"
    run = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True
    )
    return run.stderr.splitlines()


def mujoco_lookups(lines: list[str]) -> list[list[str]]:
    """The loader's searches for libmujoco: each the lines from 'find library=libmujoco' on."""
    blocks, current = [], None
    for line in lines:
        if "find library=" in line:
            current = [line] if "libmujoco" in line else None
            if current is not None:
                blocks.append(current)
        elif current is not None:
            current.append(line)
    return blocks


def check(lines):
    blocks = mujoco_lookups(lines)
    assert blocks, "libmujoco was never looked up"
    for block in blocks:
        text = "\n".join(block)
        assert "search cache=" not in text, text
        assert "mujoco-lib" not in text, text
    init = [l for l in lines if "calling init:" in l and "libmujoco" in l]
    assert len(init) == 1, init
    loaded = pathlib.Path(init[0].split("calling init:", 1)[1].strip()).resolve()
    assert loaded == (WHEEL_DIR / "libmujoco.so.3.17.0").resolve(), loaded


def test_import_drape_loads_libmujoco_from_the_wheel():
    check(loader_trace("import drape; drape.DrapeEnv('drape/FlattenRope-v0')"))


def test_extension_alone_finds_libmujoco_through_its_run_path():
    # no `import mujoco` first: only the extension's RUNPATH ($ORIGIN/../mujoco) can find it
    lines = loader_trace(f"import ctypes; ctypes.CDLL({str(EXTENSION)!r})")
    check(lines)
    assert any("RUNPATH from file" in l and str(EXTENSION) in l for l in lines)
