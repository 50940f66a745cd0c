"""Gymnasium's standard wrappers work on drape envs."""

import gymnasium as gym
import numpy as np
from gymnasium.wrappers import (
    FlattenObservation,
    FrameStackObservation,
    RecordEpisodeStatistics,
    TimeLimit,
)

from conftest import ROPE_ID, TRACKING_ID


def test_flatten_observation():
    env = FlattenObservation(gym.make(ROPE_ID, image_size=32))
    obs, _ = env.reset(seed=0)
    # gymnasium flattens a Dict in sorted key order: depth, mask, rgb
    assert obs.shape == (32 * 32 + 32 * 32 + 32 * 32 * 3,)
    assert obs in env.observation_space
    obs, *_ = env.step(env.action_space.sample())
    assert obs in env.observation_space


def test_time_limit_and_record_episode_statistics():
    env = RecordEpisodeStatistics(TimeLimit(gym.make(ROPE_ID), max_episode_steps=3))
    env.reset(seed=0)
    for i in range(3):
        _, _, term, trunc, info = env.step(env.action_space.sample())
    assert trunc and not term
    assert info["episode"]["l"] == 3
    assert np.isfinite(info["episode"]["r"])
    assert len(env.return_queue) == 1


def test_frame_stack_observation():
    env = FrameStackObservation(gym.make(TRACKING_ID), stack_size=3)
    obs, info = env.reset(seed=0)
    assert obs["rgb"].shape == (3, 64, 64, 3) and obs["depth"].shape == (3, 64, 64, 1)
    assert obs in env.observation_space
    obs, *_ = env.step(env.action_space.sample())
    assert obs in env.observation_space
    # the newest frame is last; Gymnasium pads the start with the reset observation
    np.testing.assert_array_equal(obs["rgb"][0], obs["rgb"][1])
    assert obs["mask"][-1].any()
