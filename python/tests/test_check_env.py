"""Gymnasium's own env checker passes on every drape id, with every warning an error."""

import warnings

import gymnasium as gym
import pytest
from gymnasium.utils.env_checker import check_env

from conftest import ALL_IDS


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_check_env_passes_without_warnings(env_id):
    env = gym.make(env_id, render_mode="rgb_array")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped)
    env.close()


@pytest.mark.parametrize("env_id", ALL_IDS)
def test_make_builds_the_standard_stack(env_id):
    env = gym.make(env_id)
    spec = gym.spec(env_id)
    assert env.spec.max_episode_steps == spec.max_episode_steps > 0
    assert isinstance(env.unwrapped, __import__("drape").DrapeEnv)
    assert env.action_space == gym.spaces.Box(-1, 1, (6,), "float32")
    assert set(env.observation_space.spaces) == {"rgb", "depth", "mask"}
