"""The two observation forms: the sensor form (raw units, the default) and the image form
(every key a uint8 image, for the CNN policies of RL libraries)."""

import warnings

import gymnasium as gym
import numpy as np
import pytest

import drape
from conftest import CURRENT_IDS, ROPE_ID, TRACKING_ID, mask_action


def as_image(obs: dict, max_depth: float) -> dict:
    """The image form of a sensor-form observation (batched or not), written out here
    independently of the binding's conversion."""
    depth = np.clip(obs["depth"], 0.0, max_depth) / np.float32(max_depth) * np.float32(255.0)
    return {
        "rgb": obs["rgb"],
        "depth": np.round(depth).astype(np.uint8),
        "mask": (obs["mask"] * 255).astype(np.uint8),
    }


def assert_same(a: dict, b: dict) -> None:
    assert sorted(a) == ["depth", "mask", "rgb"] and set(a) <= set(b)  # b may carry "_key" masks
    for key in a:
        assert a[key].dtype == b[key].dtype and a[key].shape == b[key].shape, key
        # float32 rounding of the scale may land a level apart at a .5; nothing more
        diff = np.abs(a[key].astype(np.int16) - b[key].astype(np.int16))
        assert diff.max() <= 1 and (diff > 0).mean() < 1e-3, key


def test_every_image_has_a_channel_axis_and_the_space_says_so():
    for obs_type in drape.spaces.OBS_TYPES:
        env = gym.make(ROPE_ID, obs_type=obs_type)
        obs, info = env.reset(seed=3)
        for key, channels in [("rgb", 3), ("depth", 1), ("mask", 1)]:
            assert obs[key].shape == (64, 64, channels) == env.observation_space[key].shape
            assert info["goal"][key].shape == (64, 64, channels)
        assert obs in env.observation_space
        env.close()


def test_the_image_form_is_the_sensor_form_scaled_to_uint8():
    sensor = gym.make(TRACKING_ID)
    image = gym.make(TRACKING_ID, obs_type="image")
    max_depth = float(sensor.observation_space["depth"].high.max())
    assert all(s.dtype == np.uint8 and s.low.min() == 0 and s.high.max() == 255
               for s in image.observation_space.spaces.values())
    (s_obs, s_info), (i_obs, i_info) = sensor.reset(seed=5), image.reset(seed=5)
    assert s_obs["depth"].max() > 0 and s_obs["mask"].any()
    assert_same(as_image(s_obs, max_depth), i_obs)
    assert_same(as_image(s_info["goal"], max_depth), i_info["goal"])
    assert_same(as_image(s_info["subgoals"], max_depth), i_info["subgoals"])
    action = mask_action(s_obs, np.random.default_rng(0))
    (s_obs, s_r, *_), (i_obs, i_r, *_) = sensor.step(action), image.step(action)
    assert s_r == i_r  # the form changes what the agent sees, never the physics
    assert_same(as_image(s_obs, max_depth), i_obs)
    sensor.close()
    image.close()


def test_the_vector_env_gives_the_same_image_form():
    sensor = gym.make_vec(TRACKING_ID, num_envs=2)
    image = gym.make_vec(TRACKING_ID, num_envs=2, obs_type="image")
    assert image.single_observation_space == gym.make(TRACKING_ID, obs_type="image").observation_space
    max_depth = float(sensor.single_observation_space["depth"].high.max())
    (s_obs, s_info), (i_obs, i_info) = sensor.reset(seed=7), image.reset(seed=7)
    assert i_obs in image.observation_space
    assert_same(as_image(s_obs, max_depth), i_obs)
    assert_same(as_image(s_info["subgoals"], max_depth), i_info["subgoals"])
    actions = np.stack([mask_action({"mask": s_obs["mask"][i]}, np.random.default_rng(i)) for i in range(2)])
    (s_obs, *_), (i_obs, *_) = sensor.step(actions), image.step(actions)
    assert_same(as_image(s_obs, max_depth), i_obs)
    sensor.close()
    image.close()


def test_an_unknown_obs_type_names_the_allowed_ones():
    for make in (lambda: gym.make(ROPE_ID, obs_type="rgbd"),
                 lambda: gym.make_vec(ROPE_ID, num_envs=1, obs_type="rgbd")):
        with pytest.raises(ValueError, match=r'"sensor" \(raw units.*"image"'):
            make()


def test_stable_baselines3_check_env_passes_without_warnings_on_the_image_form():
    env_checker = pytest.importorskip(
        "stable_baselines3.common.env_checker",
        reason="stable-baselines3 is not installed (bash scripts/setup.sh --rl)",
    )
    for env_id in CURRENT_IDS:
        env = gym.make(env_id, obs_type="image")
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            env_checker.check_env(env)
        assert [str(w.message) for w in caught] == [], env_id
        env.close()
    # the sensor form is raw units (depth in metres, mask 0/1), which SB3 takes for images it
    # cannot normalise; this is why the image form exists
    env = gym.make(ROPE_ID)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        env_checker.check_env(env)
    said = " ".join(str(w.message) for w in caught)
    assert "observation depth is an image but its `dtype`" in said
    assert "observation space mask is an image but the upper and lower bounds" in said
    env.close()
