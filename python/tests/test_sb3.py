"""Stable-Baselines3 trains on drape's vector env and its agent ranks on drape's leaderboard
(skipped, with the reason in the summary, when stable-baselines3 is not installed)."""

import json
import os
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

pytest.importorskip("stable_baselines3", reason="stable-baselines3 is not installed (bash scripts/setup.sh --rl)")

from drape.sb3 import SB3VecEnv  # noqa: E402  (needs stable_baselines3)

from conftest import ROPE_ID  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "python" / "examples" / "sb3_ppo.py"


def drape_cli() -> Path:
    """The `drape` CLI the workspace's test build made (scripts/test.sh builds it first)."""
    path = Path(os.environ.get("DRAPE_BIN", ROOT / os.environ.get("CARGO_TARGET_DIR", "target") / "debug" / "drape"))
    assert path.exists(), f"{path} is missing: build the CLI (cargo build --bin drape) or set DRAPE_BIN"
    return path


def test_the_sb3_vec_env_resets_within_the_step_as_sb3_expects():
    envs = gym.make_vec(ROPE_ID, num_envs=2, obs_type="image", max_episode_steps=2,
                        autoreset_mode=gym.vector.AutoresetMode.SAME_STEP)
    venv = SB3VecEnv(envs)
    venv.seed(5)
    first = venv.reset()
    venv.seed(5)
    again = venv.reset()
    for key in first:
        np.testing.assert_array_equal(first[key], again[key])
    assert first["mask"].shape == (2, 64, 64, 1) and first["mask"].dtype == np.uint8
    actions = np.zeros((2, 6), np.float32)
    obs, rewards, dones, infos = venv.step(actions)
    assert not dones.any() and rewards.dtype == np.float32
    assert all(not i["TimeLimit.truncated"] and "terminal_observation" not in i for i in infos)
    obs, rewards, dones, infos = venv.step(actions)
    assert dones.all()  # the time limit of 2 actions ended both episodes ...
    for i, info in enumerate(infos):
        assert info["TimeLimit.truncated"]  # ... as a truncation, not a termination
        terminal = info["terminal_observation"]
        assert terminal["mask"].shape == (64, 64, 1)
        # the returned observation is the next episode's start, not the last one
        assert not np.array_equal(terminal["rgb"], obs["rgb"][i])
        assert venv.reset_infos[i]["goal"]["mask"].shape == (64, 64, 1)  # the new episode's goal
    venv.close()


def test_the_sb3_vec_env_refuses_a_vector_env_that_resets_on_the_next_step():
    envs = gym.make_vec(ROPE_ID, num_envs=1)
    with pytest.raises(ValueError, match="AutoresetMode.SAME_STEP"):
        SB3VecEnv(envs)
    envs.close()


def test_the_ppo_example_trains_evaluates_and_ranks_next_to_drapes_agents(tmp_path):
    py_out, rust_out, board = tmp_path / "sb3", tmp_path / "rust", tmp_path / "board"
    subprocess.run([sys.executable, str(EXAMPLE), "--steps", "128", "--n-steps", "32", "--trials", "2",
                    "--out", str(py_out)], check=True, cwd=ROOT)
    assert (py_out / "ppo.zip").exists()
    records = [json.loads(line) for line in (py_out / "results-python.jsonl").read_text().splitlines()]
    assert [r["agent"] for r in records] == ["py:sb3-ppo"] * 2
    assert [r["split"] for r in records] == ["dev"] * 2
    assert records[0]["agent_config"]["obs_type"] == "image" and records[0]["agent_config"]["steps"] == 128
    assert records[0]["task"] == "drape/FlattenRope-v0" and records[0]["steps"]
    cli = drape_cli()
    subprocess.run([cli, "bench", "--suite", "quick", "--tasks", "FlattenRope", "--agents", "random",
                    "--trials", "2", "--out", str(rust_out)], check=True, capture_output=True)
    subprocess.run([cli, "leaderboard", str(py_out), str(rust_out), "--out", str(board)], check=True,
                   capture_output=True)
    table = (board / "leaderboard.md").read_text()
    rows = [line for line in table.splitlines() if line.startswith("| ") and "FlattenRope" not in line]
    ranked = {line.split("|")[2].strip() for line in rows if line.split("|")[1].strip().isdigit()}
    assert {"py:sb3-ppo", "random"} <= ranked, table
    # both ran on the same starts, so their start IoUs agree
    starts = {line.split("|")[2].strip(): line.split("|")[6].strip() for line in rows if "|" in line}
    assert starts["py:sb3-ppo"] == starts["random"], table
