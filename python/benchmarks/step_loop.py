"""Python step loop vs the Rust step loop on the same env, actions and seed.

The Python loop is ``gym.make(id)`` (DrapeEnv behind Gymnasium's standard wrappers) stepped
from Python; the Rust loop plays the same actions on the same env entirely in Rust
(``drape._drape.rust_step_loop``, same release build). Both reset (unseeded) when an episode
ends, so both simulate exactly the same trajectory (their reward sums are compared). The ratio
python/rust is the cost of crossing into Python per step.

Both loops run on the calling thread (the Rust one with the GIL released), so besides wall time
each also reports the thread's CPU time, which other load on a shared machine disturbs much less;
each figure is the minimum over interleaved repeats.

    .venv/bin/python python/benchmarks/step_loop.py --json out/step_loop.json
"""

from __future__ import annotations

import argparse
import json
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
        rows, cols = np.nonzero(obs["mask"][..., 0])
        if len(rows):
            k = rng.integers(len(rows))
            h, w, _ = obs["mask"].shape
            a[0], a[1] = (2 * cols[k] + 1) / w - 1, (2 * rows[k] + 1) / h - 1
        out[i] = a
        obs, _, term, trunc, _ = env.step(a)
        if term or trunc:
            obs, _ = env.reset()
    return out


def python_loop(env_id: str, seed: int, actions: np.ndarray) -> tuple[float, float, float]:
    """`(wall seconds, thread CPU seconds, sum of rewards)` of the loop in Python."""
    env = gym.make(env_id)
    start, cpu = time.perf_counter(), time.thread_time()
    total = 0.0
    env.reset(seed=seed)
    for a in actions:
        _, r, term, trunc, _ = env.step(a)
        total += r
        if term or trunc:
            env.reset()
    return time.perf_counter() - start, time.thread_time() - cpu, total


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

    def measure(env_id: str, actions: np.ndarray, label: str) -> dict:
        n = len(actions)
        rust, py = [], []
        for _ in range(args.repeats):  # interleaved, so machine load hits both alike
            rust.append(_drape.rust_step_loop(env_id, args.seed, actions))
            py.append(python_loop(env_id, args.seed, actions))
            if rust[-1][2] != py[-1][2]:
                raise SystemExit(f"{env_id}: the loops diverged ({rust[-1][2]} vs {py[-1][2]})")
        row = {"env": env_id, "actions": label, "n": n, "repeats": args.repeats}
        for k, clock in (("wall", 0), ("cpu", 1)):
            r = min(x[clock] for x in rust)
            q = min(x[clock] for x in py)
            row[f"rust_{k}_ms_per_step"] = 1e3 * r / n
            row[f"python_{k}_ms_per_step"] = 1e3 * q / n
            row[f"{k}_overhead_us_per_step"] = 1e6 * (q - r) / n
            row[f"{k}_ratio"] = q / r
        row["rust_all"] = rust
        row["python_all"] = py
        print(
            f"{env_id:22s} {label:13s} {n:5d} steps | CPU: rust {row['rust_cpu_ms_per_step']:8.3f}"
            f" python {row['python_cpu_ms_per_step']:8.3f} ms/step, ratio {row['cpu_ratio']:.4f}"
            f" ({row['cpu_overhead_us_per_step']:+.1f} us/step) | wall: ratio {row['wall_ratio']:.4f}",
            flush=True,
        )
        return row

    for env_id in ids:
        n = args.rope_actions if "Rope" in env_id else args.cloth_actions
        actions = record_actions(env_id, args.seed, n)  # also warms up caches
        results.append(measure(env_id, actions, "mask picks"))
    # the pure per-step cost of Python: picks that miss the object take no physics step, so a
    # step is only the render, the checks and the conversions
    for env_id in ids[:1]:
        actions = np.tile(np.array([0.98, 0.98, -1, 0, 0, 0], np.float32), (args.miss_actions, 1))
        probe = gym.make(env_id)
        probe.reset(seed=args.seed)
        if probe.step(actions[0])[4]["grasped"]:
            raise SystemExit(f"{env_id}: the corner pick grasped the object; pick elsewhere")
        results.append(measure(env_id, actions, "missed picks"))
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"drape": drape.__name__, "results": results}, f, indent=2)


if __name__ == "__main__":
    main()
