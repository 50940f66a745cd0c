"""Python step loop vs the Rust step loop on the same env, actions and seed.

The Python loop is ``gym.make(id)`` (DrapeEnv behind Gymnasium's standard wrappers) stepped
from Python; the Rust loop plays the same actions on the same env entirely in Rust
(``drape._drape.rust_step_loop``, same release build). Both reset (unseeded) when an episode
ends, so both simulate exactly the same trajectory (their reward sums are compared). The ratio
python/rust is the cost of crossing into Python per step.

    .venv/bin/python python/benchmarks/step_loop.py --json out/step_loop.json
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import gymnasium as gym
import numpy as np

import drape
from drape import _drape


def record_actions(env_id: str, seed: int, n: int) -> np.ndarray:
    """`n` random actions with picks on the object mask, recorded from one play of the env."""
    env = gym.make(env_id)
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    out = np.empty((n, 6), np.float32)
    for i in range(n):
        a = rng.uniform(-1, 1, 6).astype(np.float32)
        rows, cols = np.nonzero(obs["mask"])
        if len(rows):
            k = rng.integers(len(rows))
            h, w = obs["mask"].shape
            a[0], a[1] = (2 * cols[k] + 1) / w - 1, (2 * rows[k] + 1) / h - 1
        out[i] = a
        obs, _, term, trunc, _ = env.step(a)
        if term or trunc:
            obs, _ = env.reset()
    return out


def python_loop(env_id: str, seed: int, actions: np.ndarray) -> tuple[float, float]:
    env = gym.make(env_id)
    start = time.perf_counter()
    total = 0.0
    env.reset(seed=seed)
    for a in actions:
        _, r, term, trunc, _ = env.step(a)
        total += r
        if term or trunc:
            env.reset()
    return time.perf_counter() - start, total


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--env", action="append", help="env id (repeatable); default rope and cloth")
    p.add_argument("--rope-actions", type=int, default=100)
    p.add_argument("--cloth-actions", type=int, default=20)
    p.add_argument("--miss-actions", type=int, default=2000)
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", help="write the results to this file")
    args = p.parse_args()
    ids = args.env or ["drape/FlattenRope-v0", "drape/SmoothCloth-v0"]
    results = []
    for env_id in ids:
        n = args.rope_actions if "Rope" in env_id else args.cloth_actions
        actions = record_actions(env_id, args.seed, n)  # also warms up caches
        rust_t, py_t = [], []
        for _ in range(args.repeats):  # interleaved, so machine load hits both alike
            t, rust_sum = _drape.rust_step_loop(env_id, args.seed, actions)
            rust_t.append(t)
            t, py_sum = python_loop(env_id, args.seed, actions)
            py_t.append(t)
            if not np.isclose(rust_sum, py_sum, rtol=0, atol=1e-12):
                raise SystemExit(f"{env_id}: the loops diverged (rewards {rust_sum} vs {py_sum})")
        # the minimum is the estimate least disturbed by other load on the machine
        r, q = min(rust_t), min(py_t)
        row = {
            "env": env_id,
            "actions": n,
            "repeats": args.repeats,
            "rust_s": r,
            "python_s": q,
            "rust_ms_per_step": 1e3 * r / n,
            "python_ms_per_step": 1e3 * q / n,
            "overhead_us_per_step": 1e6 * (q - r) / n,
            "ratio": q / r,
            "rust_all_s": rust_t,
            "python_all_s": py_t,
        }
        results.append(row)
        print(
            f"{env_id:28s} {n:4d} actions  rust {row['rust_ms_per_step']:8.2f} ms/step  "
            f"python {row['python_ms_per_step']:8.2f} ms/step  "
            f"overhead {row['overhead_us_per_step']:7.1f} us/step  ratio {row['ratio']:.4f}"
        )
    # the pure per-step cost of Python: picks that miss the object take no physics step, so a
    # step is only the render, the checks and the conversions
    for env_id in ids[:1]:
        n = args.miss_actions
        actions = np.tile(np.array([0.98, 0.98, -1, 0, 0, 0], np.float32), (n, 1))
        probe = gym.make(env_id)
        probe.reset(seed=args.seed)
        if probe.step(actions[0])[4]["grasped"]:
            raise SystemExit(f"{env_id}: the corner pick grasped the object; pick elsewhere")
        rust_t, py_t = [], []
        for _ in range(args.repeats):
            rust_t.append(_drape.rust_step_loop(env_id, args.seed, actions)[0])
            py_t.append(python_loop(env_id, args.seed, actions)[0])
        r, q = min(rust_t), min(py_t)
        row = {
            "env": env_id + " (missed picks: no physics)",
            "actions": n,
            "repeats": args.repeats,
            "rust_s": r,
            "python_s": q,
            "rust_ms_per_step": 1e3 * r / n,
            "python_ms_per_step": 1e3 * q / n,
            "overhead_us_per_step": 1e6 * (q - r) / n,
            "ratio": q / r,
        }
        results.append(row)
        print(
            f"{env_id} missed picks, {n} actions: rust {row['rust_ms_per_step']:.3f} ms/step, "
            f"python {row['python_ms_per_step']:.3f} ms/step: "
            f"Python costs {row['overhead_us_per_step']:.1f} us per step"
        )
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"drape": drape.__name__, "results": results}, f, indent=2)


if __name__ == "__main__":
    main()
