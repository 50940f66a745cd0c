"""Benchmark a Python agent: :func:`run` plays the trials of a suite with a Python agent and
writes result records in exactly the format ``drape bench`` writes (JSON lines, format 1;
see docs/benchmark.md), so ``drape leaderboard`` ranks Python and Rust agents together.

An agent is any object with::

    name: str                                   # e.g. "py:greedy"
    def reset(self, subgoals, stage_budget, seed): ...   # list of goal dicts, actions per sub-goal
    def act(self, obs) -> action                # 6 floats in [-1, 1]

and optionally ``config() -> dict`` and ``obs_type: str`` (the form of the observations and
goals it is given: ``"sensor"``, the default, or ``"image"``; see :data:`drape.spaces.OBS_TYPES`).
Trial ``t`` resets the env with the ``t``-th start of the split, the same starts the Rust runner
gives its agents, so results are paired.

    >>> import drape.bench
    >>> # drape.bench.run(MyAgent(), suite="quick", trials=3, out="out/py")
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import time
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

import drape  # noqa: F401  (registers the ids)
from drape import _drape

FORMAT_VERSION = 1


def _short_name(task_id: str) -> str:
    """``drape/SmoothCloth-v4`` → ``SmoothCloth``."""
    return task_id.removeprefix("drape/").rsplit("-v", 1)[0]


#: The tasks of each suite, as short names: read from the Rust side (``drape_envs::protocol``),
#: the one definition the Rust runner uses too.
SUITES: dict[str, list[str]] = {
    name: [_short_name(t) for t in _drape.suite_tasks(name)] for name in _drape.suite_names()
}

#: The dynamics version the suites run on unless ``run`` is told otherwise (as ``drape bench
#: --dynamics``): the current cloth's (``"v4"``); the rope has v0 only.
DYNAMICS: str = _drape.suite_dynamics()


#: The protocol's named ranges of env seeds (``drape_envs::protocol``): ``"training"`` (training
#: data; train an agent on these), ``"dev"`` (choose its settings here), ``"test"`` (the board of
#: record) and ``"plan-set"`` (model diagnostics). No two overlap.
SEED_RANGES: dict[str, range] = {name: range(start, end) for name, start, end in _drape.seed_ranges()}


def tasks(suite: str, dynamics: str | None = None) -> list[str]:
    """The env ids ``suite`` runs on ``dynamics`` (default :data:`DYNAMICS`), as ``drape bench``
    runs them: ``tasks("quick", "v4") == ["drape/FlattenRope-v0", "drape/SmoothCloth-v4"]``.
    Raises ``ValueError`` for an unknown suite or version, naming the allowed ones."""
    return _drape.suite_tasks(suite, dynamics)


def _version() -> str:
    """The installed drape package's version."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("drape")
    except PackageNotFoundError:
        return "unknown"


def _commit() -> str:
    if "DRAPE_COMMIT" in os.environ:
        return os.environ["DRAPE_COMMIT"]
    try:
        out = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], capture_output=True, text=True, check=True)
        return out.stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def _machine() -> str:
    model = platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    caches = _data_caches()
    cores = f"{os.cpu_count() or 1} cores"
    return f"{model} ({cores}, {caches})" if caches else f"{model} ({cores})"


def _read(path: str) -> str:
    with open(path) as f:
        return f.read().strip()


def _data_caches() -> str:
    """The first core's data and unified caches, as the Rust runner names them (the encoder's
    GEMMs size their depth blocks from them, so they decide the latents' last bits)."""
    found = []
    for i in range(8):
        base = f"/sys/devices/system/cpu/cpu0/cache/index{i}"
        try:
            level, kind, size = (_read(f"{base}/{w}") for w in ("level", "type", "size"))
        except OSError:
            break
        if kind != "Instruction":
            found.append(f"L{level}{'d' if kind == 'Data' else ''} {size}")
    return ", ".join(found)


def _final(info: dict[str, Any]) -> tuple[float, float | None]:
    iou = info.get("final_iou", info.get("iou", 0.0))
    shape = info.get("final_shape_distance", info.get("shape_distance"))
    return float(iou), (None if shape is None else float(shape))


def _subgoals(info: dict[str, Any]) -> list[dict[str, np.ndarray]]:
    sub = info.get("subgoals")
    if sub is None:
        return [info["goal"]]
    return [{k: v[i] for k, v in sub.items()} for i in range(len(sub["mask"]))]


def _done_keys(path: Path) -> set[tuple[str, str, str, int]]:
    """Keys of the records on file; a half-written last line is cut off (as the Rust runner does)."""
    if not path.exists():
        return set()
    data = path.read_bytes()
    keep = data.rfind(b"\n") + 1
    if keep < len(data):
        with open(path, "r+b") as f:
            f.truncate(keep)
    keys = set()
    for n, line in enumerate(data[:keep].decode().splitlines(), 1):
        if not line.strip():
            continue
        try:
            r = json.loads(line)
            keys.add((r["suite"], r["task"], r["agent"], r["trial"], _drape.split_of_seed(r["env_seed"])))
        except (json.JSONDecodeError, KeyError) as e:
            raise ValueError(f"{path} line {n}: {e}; delete the line (or the file) to run those trials again") from e
    return keys


def run(
    agent: Any,
    suite: str = "quick",
    trials: int = 3,
    out: str | os.PathLike = "out/python-bench",
    seed: int | None = None,
    max_actions: int | None = None,
    tasks: list[str] | None = None,
    dynamics: str | None = None,
    split: str = "dev",
    shard: tuple[int, int] = (0, 1),
) -> Path:
    """Plays ``trials`` episodes of ``agent`` on every task of ``suite`` and appends one record
    per trial to ``out/results-python.jsonl`` (skipping trials already there). Returns the file.

    ``shard=(i, n)`` plays only every ``n``-th trial, starting at the ``i``-th, in the order
    ``drape bench --shard i/n`` uses (round by round: trial 0 of every task first), into
    ``out/results-python-{i}of{n}.jsonl``; the ``n`` shards together play every trial once,
    from the same starts, so ``drape leaderboard`` of their files ranks as one run would
    (python/examples/ray_bench.py runs the shards as Ray tasks).

    ``tasks`` (short names such as ``"SmoothCloth"``) narrows the suite; ``max_actions`` cuts
    episodes short, as ``drape bench --max-actions`` does; ``dynamics`` (``"v0"`` to ``"v4"``;
    default :data:`DYNAMICS`) picks the cloth's version, as ``drape bench --dynamics`` does.
    ``split`` (``"dev"``, the default, where settings are chosen, or ``"test"``, the board of
    record) picks the starts, as ``drape bench --split`` does; ``seed`` (default: the split's
    first seed) must keep every trial's start inside the split.
    """
    if suite not in SUITES:
        raise ValueError(f"unknown suite {suite!r}; use one of {', '.join(SUITES)}")
    if trials < 1:
        raise ValueError("trials must be at least 1")
    index, count = _shard(shard)
    seed = _drape.run_base_seed(split, seed, trials)
    split_name = _drape.split_of_seed(seed)
    ids = {_short_name(t): t for t in _drape.suite_tasks(suite, dynamics)}
    names = SUITES[suite] if tasks is None else tasks
    unknown = [t for t in names if t not in SUITES[suite]]
    if unknown:
        raise ValueError(f"{unknown} are not tasks of the {suite} suite: {SUITES[suite]}")
    spec = str(agent.name)
    out_dir = Path(out)
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / ("results-python.jsonl" if count == 1 else f"results-python-{index}of{count}.jsonl")
    done = _done_keys(path)
    # round by round, as the Rust runner orders its units before it shards them
    units = [(name, trial) for trial in range(trials) for name in names]
    mine = {u for j, u in enumerate(units) if j % count == index}
    config = agent.config() if hasattr(agent, "config") else {}
    provenance = {
        "drape_version": _version(),
        "commit": _commit(),
        "machine": _machine(),
        "runner": "python",
        "finished_unix": 0,
    }
    with open(path, "a") as f:
        for name in names:
            task = ids[name]
            env = None
            for trial in range(trials):
                if (name, trial) not in mine or (suite, task, spec, trial, split_name) in done:
                    continue
                if env is None:
                    env = gym.make(task, obs_type=getattr(agent, "obs_type", "sensor"))
                record = _trial(env, agent, suite, task, spec, config, trial, seed, max_actions, provenance)
                f.write(json.dumps(record) + "\n")
                f.flush()
            if env is not None:
                env.close()
    return path


def _shard(shard: Any) -> tuple[int, int]:
    """``(i, n)`` with ``0 <= i < n``, or a ``ValueError`` saying how to write it."""
    try:
        index, count = (int(x) for x in shard)
    except (TypeError, ValueError):
        index, count = -1, 0
    if count < 1 or not 0 <= index < count:
        raise ValueError(f"shard {shard!r}: give (i, n) with 0 <= i < n, e.g. (0, 4)")
    return index, count


def _trial(env, agent, suite, task, spec, config, trial, seed, max_actions, provenance) -> dict[str, Any]:
    started = time.perf_counter()
    env_seed, agent_seed = _drape.trial_seeds(seed, trial)
    obs, info = env.reset(seed=env_seed)
    base = env.unwrapped
    budget = base.stage_budget or env.spec.max_episode_steps
    agent.reset(_subgoals(info), budget, agent_seed)
    start_iou, start_shape = _final(info)
    final_iou, final_shape = start_iou, start_shape
    steps, env_s, agent_s = [], 0.0, 0.0
    while max_actions is None or len(steps) < max_actions:
        t0 = time.perf_counter()
        action = np.asarray(agent.act(obs), dtype=np.float32)
        t1 = time.perf_counter()
        obs, reward, terminated, truncated, info = env.step(action)
        t2 = time.perf_counter()
        agent_s += t1 - t0
        env_s += t2 - t1
        final_iou, final_shape = _final(info)
        steps.append({
            "action": [float(a) for a in action],
            "reward": float(reward),
            "iou": final_iou,
            "shape_distance": final_shape,
            "stage": int(info.get("stage", 0)),
            "grasped": info.get("grasped"),
            "stay": False,
            "model": None,
            "latent_size": None,
            "distance": None,
            "selector_value": None,
            "prediction_error": None,
            "predicted": None,
            "actual": None,
        })
        if terminated or truncated:
            break
    prov = dict(provenance, finished_unix=int(time.time()))
    return {
        "format": FORMAT_VERSION,
        "suite": suite,
        "task": task,
        "agent": spec,
        "agent_name": spec,
        "agent_config": config,
        "privileged": False,
        "trial": trial,
        "split": _drape.split_of_seed(env_seed),
        "protocol": _drape.protocol_version(),
        "env_seed": env_seed,
        "agent_seed": agent_seed,
        "start_iou": start_iou,
        "final_iou": final_iou,
        "start_shape_distance": start_shape,
        "final_shape_distance": final_shape,
        "steps": steps,
        "timing": {
            "trial_s": time.perf_counter() - started,
            "env_s": env_s,
            "agent_s": agent_s,
            "plan_ms_median": None,
            "encode_ms_median": None,
        },
        "provenance": prov,
    }
