"""The single-env API: spaces, seeding, goals, rendering, states and bad actions."""

import gymnasium as gym
import numpy as np
import pytest

import drape
from conftest import CLOTH_ID, ROPE_ID, TRACKING_ID, assert_obs_equal, mask_action


def play(env, seed, n, action_seed=0):
    """Observations and rewards of `n` mask-picked actions after `reset(seed=seed)`."""
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(action_seed)
    out = [obs]
    rewards = []
    for _ in range(n):
        obs, r, *_ = env.step(mask_action(obs, rng))
        out.append(obs)
        rewards.append(r)
    return out, rewards


def test_observation_dtypes_and_shapes():
    env = gym.make(ROPE_ID, image_size=32)
    obs, info = env.reset(seed=0)
    assert obs["rgb"].shape == (32, 32, 3) and obs["rgb"].dtype == np.uint8
    assert obs["depth"].shape == (32, 32, 1) and obs["depth"].dtype == np.float32
    assert obs["mask"].shape == (32, 32, 1) and obs["mask"].dtype == np.uint8
    assert obs in env.observation_space
    assert obs["mask"].any()


def test_same_seed_same_episode_bit_for_bit():
    env = gym.make(ROPE_ID)
    a, ra = play(env, 7, 3)
    b, rb = play(env, 7, 3)
    for x, y in zip(a, b):
        assert_obs_equal(x, y)
    assert ra == rb


def test_reset_without_seed_continues_the_stream():
    env = gym.make(ROPE_ID)
    env.reset(seed=3)
    first, _ = env.reset()
    env.reset(seed=3)
    again, _ = env.reset()
    assert_obs_equal(first, again)
    other, _ = env.reset()
    assert not np.array_equal(first["mask"], other["mask"])


def test_different_seeds_differ():
    env = gym.make(ROPE_ID)
    a, _ = env.reset(seed=1)
    b, _ = env.reset(seed=2)
    assert not np.array_equal(a["mask"], b["mask"])


def test_goal_in_info_and_attribute():
    env = gym.make(ROPE_ID)
    obs, info = env.reset(seed=0)
    assert_obs_equal(info["goal"], env.unwrapped.goal)
    assert "subgoals" not in info and env.unwrapped.subgoals is None
    assert env.unwrapped.stage_budget is None
    _, _, _, _, info = env.step(mask_action(obs, np.random.default_rng(0)))
    assert_obs_equal(info["goal"], env.unwrapped.goal)


def test_tracking_task_gives_subgoals():
    env = gym.make(TRACKING_ID)
    _, info = env.reset(seed=0)
    sub = info["subgoals"]
    assert sub["rgb"].shape == (4, 64, 64, 3) and sub["mask"].shape == (4, 64, 64, 1)
    assert env.unwrapped.stage_budget == 20
    assert_obs_equal({k: v[0] for k, v in sub.items()}, info["goal"])
    assert env.spec.max_episode_steps == 80


def test_time_limit_truncates_at_the_horizon():
    env = gym.make(ROPE_ID, max_episode_steps=2)
    obs, _ = env.reset(seed=0)
    _, _, term, trunc, _ = env.step(np.zeros(6, np.float32) + 0.9)
    assert not trunc
    _, _, term, trunc, _ = env.step(np.zeros(6, np.float32) + 0.9)
    assert trunc


def test_render_rgb_array():
    env = gym.make(CLOTH_ID, render_mode="rgb_array", render_size=96)
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (96, 96, 3) and frame.dtype == np.uint8 and frame.std() > 0
    assert gym.make(CLOTH_ID).unwrapped.render() is None
    with pytest.raises(ValueError, match="rgb_array"):
        drape.DrapeEnv(CLOTH_ID, render_mode="human")


@pytest.mark.parametrize(
    "action, match",
    [
        ([0, 0, 0, 0, 0, np.nan], r"'dd'.*finite number in \[-1, 1\]"),
        ([0, 0, 1.5, 0, 0, 0], r"'d'.*\[-1, 1\]"),
        ([0, 0, 0, np.inf, 0, 0], r"'dv'.*finite"),
        ([0, 0, 0, 0, 0], r"shape \(5,\), expected \(6,\)"),
        (np.zeros((1, 6)), r"shape \(1, 6\), expected \(6,\)"),
        ("pull", r"numbers of shape \(6,\)"),
    ],
)
def test_bad_actions_raise_value_error_naming_what_is_allowed(action, match):
    env = drape.DrapeEnv(ROPE_ID)
    env.reset(seed=0)
    with pytest.raises(ValueError, match=match):
        env.step(action)
    # the env is unchanged and still usable
    env.step(np.zeros(6, np.float32))


def test_float64_and_list_actions_are_accepted():
    env = drape.DrapeEnv(ROPE_ID)
    env.reset(seed=0)
    env.step([0.0, 0.0, -1.0, 0.1, 0.1, 0.0])
    env.step(np.array([0.0, 0.0, -1.0, 0.1, 0.1, 0.0]))


def test_bad_arguments_raise_value_error():
    with pytest.raises(ValueError, match="registered ids are"):
        drape.DrapeEnv("drape/SmoothClth-v0")
    with pytest.raises(ValueError, match="image_size"):
        drape.DrapeEnv(ROPE_ID, image_size=4)
    env = drape.DrapeEnv(ROPE_ID)
    with pytest.raises(ValueError, match="only option is 'state'"):
        env.reset(options={"seed": 1})
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(6, np.float32))


def test_state_round_trip_is_exact():
    env = drape.DrapeEnv(ROPE_ID)
    obs, _ = env.reset(seed=5)
    rng = np.random.default_rng(1)
    saved_obs, *_ = env.step(mask_action(obs, rng))
    state = env.get_state()
    action = mask_action(obs, rng)
    after, r1, *_ = env.step(action)
    env.set_state(state)
    again, r2, *_ = env.step(action)
    assert_obs_equal(after, again)
    assert r1 == r2
    # a reset to the saved state shows exactly the saved observation, and continues the same
    restored, info = env.reset(options={"state": state})
    assert_obs_equal(restored, saved_obs)
    third, r3, *_ = env.step(action)
    assert_obs_equal(third, after)
    assert r3 == r1


def test_gil_is_released_while_stepping():
    """A Python thread runs while a cloth pick-pull (a fraction of a second of physics) steps.

    Timing-free: a spinner thread notes the time every 1,000 iterations, and some note must fall
    in the middle half of the step. With the GIL held the spinner runs no bytecode until the step
    returns (its turn then, and before the step, falls in the outer quarters), however loaded
    the machine; with it released, the spinner needs only any slice of a core during that half.
    """
    import threading
    import time

    env = drape.DrapeEnv(CLOTH_ID)
    obs, _ = env.reset(seed=0)
    action = mask_action(obs, np.random.default_rng(0))
    stamps = []
    stop = threading.Event()

    def spin():
        i = 0
        while not stop.is_set():
            i += 1
            if i % 1000 == 0:
                stamps.append(time.perf_counter())

    t = threading.Thread(target=spin)
    t.start()
    try:
        time.sleep(0.05)
        t1 = time.perf_counter()
        _, _, _, _, info = env.step(action)
        t2 = time.perf_counter()
    finally:
        stop.set()
        t.join()
    assert info["grasped"] and info["physics_steps"] > 100, info
    a, b = t1 + 0.25 * (t2 - t1), t1 + 0.75 * (t2 - t1)
    inside = sum(1 for s in stamps if a < s < b)
    assert inside > 0, f"the spinner never ran in the middle of a {t2 - t1:.3f} s step"
