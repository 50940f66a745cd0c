"""Vector envs: the Rust-threaded DrapeVectorEnv and Gymnasium's sync vector env."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode

import drape
from conftest import ROPE_ID, TRACKING_ID, assert_obs_equal, mask_action

N = 3


def test_make_vec_defaults_to_rust_threads_and_batches():
    envs = gym.make_vec(ROPE_ID, num_envs=N)
    assert isinstance(envs, drape.DrapeVectorEnv)
    obs, infos = envs.reset(seed=10)
    assert obs["rgb"].shape == (N, 64, 64, 3) and obs["rgb"].dtype == np.uint8
    assert obs["depth"].shape == (N, 64, 64, 1) and obs["depth"].dtype == np.float32
    assert obs["mask"].shape == (N, 64, 64, 1) and obs["mask"].dtype == np.uint8
    assert obs in envs.observation_space
    assert infos["iou"].shape == (N,) and infos["_iou"].all()
    assert infos["goal"]["mask"].shape == (N, 64, 64, 1)
    obs, rewards, term, trunc, infos = envs.step(envs.action_space.sample())
    assert rewards.shape == (N,) and rewards.dtype == np.float64
    assert term.shape == trunc.shape == (N,) and term.dtype == bool
    np.testing.assert_array_equal(rewards, infos["iou"])
    envs.close()


def test_vector_matches_single_envs_seeded_with_seed_plus_i():
    envs = drape.DrapeVectorEnv(ROPE_ID, N)
    obs, _ = envs.reset(seed=20)
    actions = np.random.default_rng(0).uniform(-1, 1, (N, 6)).astype(np.float32)
    vobs, vrew, *_ = envs.step(actions)
    for i in range(N):
        single = drape.DrapeEnv(ROPE_ID)
        o, _ = single.reset(seed=20 + i)
        assert_obs_equal(o, {k: v[i] for k, v in obs.items()})
        o, r, *_ = single.step(actions[i])
        assert_obs_equal(o, {k: v[i] for k, v in vobs.items()})
        assert r == vrew[i]


@pytest.mark.parametrize("num_threads", [1, 2])
def test_a_pool_of_fewer_threads_gives_the_same_steps(num_threads):
    envs = drape.DrapeVectorEnv(ROPE_ID, N)
    pooled = gym.make_vec(ROPE_ID, num_envs=N, num_threads=num_threads)
    a, _ = envs.reset(seed=30)
    b, _ = pooled.reset(seed=30)
    assert_obs_equal(a, b)
    actions = np.random.default_rng(2).uniform(-1, 1, (N, 6)).astype(np.float32)
    a, ra, *_ = envs.step(actions)
    b, rb, *_ = pooled.step(actions)
    assert_obs_equal(a, b)
    np.testing.assert_array_equal(ra, rb)


def test_zero_threads_is_refused():
    with pytest.raises(ValueError, match="num_threads = 0"):
        drape.DrapeVectorEnv(ROPE_ID, 2, num_threads=0)


def test_sync_vector_env_gives_the_same_batches():
    rust = gym.make_vec(ROPE_ID, num_envs=2)
    sync = gym.make_vec(ROPE_ID, num_envs=2, vectorization_mode="sync")
    a, _ = rust.reset(seed=4)
    b, _ = sync.reset(seed=4)
    assert_obs_equal(a, b)
    actions = np.random.default_rng(1).uniform(-1, 1, (2, 6)).astype(np.float32)
    a, ra, *_ = rust.step(actions)
    b, rb, *_ = sync.step(actions)
    assert_obs_equal(a, b)
    np.testing.assert_array_equal(ra, rb)


def test_seed_list_and_reset_mask():
    envs = drape.DrapeVectorEnv(ROPE_ID, 2, autoreset_mode=AutoresetMode.DISABLED)
    a, _ = envs.reset(seed=[5, 9])
    b, _ = envs.reset(seed=5)
    assert_obs_equal({k: v[0] for k, v in a.items()}, {k: v[0] for k, v in b.items()})
    c, infos = envs.reset(seed=8, options={"reset_mask": [False, True]})
    assert infos["_iou"].tolist() == [False, True]  # sub-env 1 got seed 8 + 1
    assert_obs_equal({k: v[1] for k, v in a.items()}, {k: v[1] for k, v in c.items()})
    # the sub-env not reset keeps its observation
    assert_obs_equal({k: v[0] for k, v in b.items()}, {k: v[0] for k, v in c.items()})


def test_async_vector_env_works():
    envs = gym.make_vec(ROPE_ID, num_envs=2, vectorization_mode="async")
    obs, _ = envs.reset(seed=3)
    single = drape.DrapeEnv(ROPE_ID)
    o, _ = single.reset(seed=4)
    assert_obs_equal(o, {k: v[1] for k, v in obs.items()})
    obs, rewards, *_ = envs.step(np.zeros((2, 6), np.float32))
    assert rewards.shape == (2,)
    envs.close()


@pytest.mark.parametrize("mode", [AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP])
def test_autoreset_at_the_horizon(mode):
    envs = drape.DrapeVectorEnv(ROPE_ID, 2, autoreset_mode=mode, max_episode_steps=2)
    envs.reset(seed=0)
    zero = np.zeros((2, 6), np.float32) + 0.9  # picks off the rope: no physics
    envs.step(zero)
    obs, rewards, term, trunc, infos = envs.step(zero)
    assert trunc.all()
    if mode == AutoresetMode.SAME_STEP:
        assert infos["_final_obs"].all()
        assert infos["final_obs"][0]["mask"].shape == (64, 64, 1)
    else:
        obs, rewards, term, trunc, infos = envs.step(zero)  # the reset step
        assert not trunc.any() and (rewards == 0).all()
    obs, rewards, term, trunc, infos = envs.step(zero)
    assert not trunc.any()


def test_tracking_vector_env_carries_subgoals():
    envs = gym.make_vec(TRACKING_ID, num_envs=2)
    _, infos = envs.reset(seed=0)
    assert infos["subgoals"]["rgb"].shape == (2, 4, 64, 64, 3)
    assert infos["goal"]["rgb"].shape == (2, 64, 64, 3)


def test_bad_vector_actions():
    envs = drape.DrapeVectorEnv(ROPE_ID, 2)
    envs.reset(seed=0)
    with pytest.raises(ValueError, match=r"expected \(2, 6\)"):
        envs.step(np.zeros((3, 6)))
    with pytest.raises(ValueError, match="finite number in"):
        envs.step(np.full((2, 6), np.nan))


def _assert_same(a, b, where):
    """Two values from a step are equal: arrays bit for bit, dicts key by key."""
    if isinstance(a, dict) or isinstance(b, dict):
        assert isinstance(a, dict) and isinstance(b, dict), where
        assert sorted(a) == sorted(b), f"{where}: keys {sorted(a)} vs {sorted(b)}"
        for k in a:
            _assert_same(a[k], b[k], f"{where}.{k}")
    elif isinstance(a, np.ndarray) and a.dtype == object:
        assert isinstance(b, np.ndarray) and a.shape == b.shape, where
        for i, (x, y) in enumerate(zip(a, b)):
            _assert_same(x, y, f"{where}[{i}]")
    else:
        np.testing.assert_array_equal(np.asarray(a), np.asarray(b), err_msg=where)


@pytest.mark.parametrize(
    "mode", [AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP, AutoresetMode.DISABLED]
)
def test_rust_vector_env_matches_sync_vector_env_across_episode_boundaries(mode):
    """Step for step, obs, rewards, flags and infos, over three episodes of two actions."""
    horizon, steps = 2, 7
    rust = drape.DrapeVectorEnv(ROPE_ID, 2, autoreset_mode=mode, max_episode_steps=horizon)
    sync = gym.vector.SyncVectorEnv(
        [lambda: gym.make(ROPE_ID, max_episode_steps=horizon)] * 2, autoreset_mode=mode
    )
    a, ia = rust.reset(seed=3)
    b, ib = sync.reset(seed=3)
    _assert_same(a, b, "reset obs")
    _assert_same(ia, ib, "reset info")
    rng = np.random.default_rng(0)
    boundaries = 0
    for t in range(steps):
        actions = np.stack([mask_action({k: v[i] for k, v in a.items()}, rng) for i in range(2)])
        a, ra, ta, ua, ia = rust.step(actions)
        b, rb, tb, ub, ib = sync.step(actions)
        for name, x, y in [("obs", a, b), ("reward", ra, rb), ("terminated", ta, tb),
                           ("truncated", ua, ub), ("info", ia, ib)]:
            _assert_same(x, y, f"step {t} {name}")
        done = ta | ua
        boundaries += int(done.any())
        if mode == AutoresetMode.SAME_STEP and done.any():
            # the returned observation is the fresh reset, final_obs the old episode's end
            assert (ia["_final_obs"] == done).all()
            for i in np.flatnonzero(done):
                assert not np.array_equal(ia["final_obs"][i]["mask"], a["mask"][i])
        if mode == AutoresetMode.DISABLED and done.any():
            a, ia = rust.reset(options={"reset_mask": done})
            b, ib = sync.reset(options={"reset_mask": done})
            _assert_same(a, b, f"step {t} masked reset obs")
            _assert_same(ia, ib, f"step {t} masked reset info")
    assert boundaries >= 2, "the run must cross at least two episode boundaries"


def test_a_step_where_one_sub_env_grasps_and_the_next_does_not_merges_their_infos(rng):
    # Gymnasium sizes a vector info by the first sub-env's value: an int grasped_vertex first
    # and a None second used to raise TypeError inside step
    envs = gym.make_vec(ROPE_ID, num_envs=2)
    obs, _ = envs.reset(seed=10)
    first = mask_action({"mask": obs["mask"][0]}, rng)
    second = first.copy()
    rows, cols = np.nonzero(obs["mask"][1, ..., 0] == 0)
    second[0] = (2 * cols[0] + 1) / 64 - 1
    second[1] = (2 * rows[0] + 1) / 64 - 1
    _, _, _, _, infos = envs.step(np.stack([first, second]))
    assert infos["grasped"].tolist() == [True, False]
    assert isinstance(infos["grasped_vertex"][0], int) and infos["grasped_vertex"][1] is None
    envs.close()
