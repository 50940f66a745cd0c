"""Gymnasium's own env checker passes on every drape id, with every warning an error."""

import warnings

import gymnasium as gym
import pytest
from gymnasium.utils.env_checker import check_env

import drape
from conftest import ALL_IDS, CURRENT_IDS, LISTED_IDS


# the deprecated ids build the same classes on older dynamics; the make test below covers them.
# The image form is checked on the current ids (the thesis's -v0 references are the same
# classes, and its conversion is the same code for every id)
@pytest.mark.parametrize(
    "env_id, obs_type",
    [(i, "sensor") for i in LISTED_IDS] + [(i, "image") for i in CURRENT_IDS],
)
def test_check_env_passes_without_warnings(env_id, obs_type):
    env = gym.make(env_id, render_mode="rgb_array", obs_type=obs_type)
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


def test_a_deprecated_id_warns_once_and_names_the_current_id():
    info = {e.id: e for e in drape.envs()}
    assert info["drape/SmoothCloth-v4"].standing == "current"
    assert info["drape/SmoothCloth-v0"].standing == "thesis reference"
    assert info["drape/FlattenRope-v0"].standing == "current"
    assert info["drape/ClothFold-v2"].standing == "deprecated"
    assert "drape/ClothFold-v2" not in LISTED_IDS and "drape/ClothFold-v4" in LISTED_IDS
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        gym.make("drape/RandomCloth-v2").close()
        drape.DrapeVectorEnv("drape/SmoothCloth-v3", 1).close()
        gym.make("drape/RandomCloth-v4").close()
    ours = [str(w.message) for w in caught if "deprecated" in str(w.message)]
    assert len(ours) == 2, ours
    assert "drape/RandomCloth-v2 is deprecated" in ours[0] and "drape/RandomCloth-v4 (current)" in ours[0]
    assert "drape/SmoothCloth-v4 (current)" in ours[1]
    assert all(issubclass(w.category, DeprecationWarning) for w in caught if "deprecated" in str(w.message))
