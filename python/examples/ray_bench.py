"""Fan a Python agent's benchmark trials out over a Ray cluster, one drape.bench shard per task.

Each Ray task plays one shard (`drape.bench.run(..., shard=(i, n))`: every n-th trial, as
`drape bench --shard i/n` splits a run) into its own results file in one folder; the shards
together play every trial once from the same starts, so `drape leaderboard` ranks the folder as
if one process had run it (python/tests/test_ray.py checks the records equal a one-process
run's). Here the agent is the greedy mask matcher of greedy_agent.py:

    bash scripts/setup.sh --ray                      # Ray into .venv
    .venv/bin/python python/examples/ray_bench.py --shards 4 --suite short --trials 30 --out out/py-ray
    drape leaderboard out/py-ray --out out/py-ray/board

Without --address it starts a local Ray cluster on this machine (one CPU per shard task);
with --address it joins a running one (`ray start --head` on one machine, `ray start
--address=HEAD:6379` on the others; every machine needs this checkout set up and the same
--out folder reachable, e.g. on shared storage).
"""

import argparse
import os
import sys
from pathlib import Path

import ray

import drape.bench

HERE = Path(__file__).resolve().parent


@ray.remote(num_cpus=1)
def play_shard(index: int, count: int, options: dict) -> str:
    """One shard of the run, in a Ray worker."""
    sys.path.insert(0, str(HERE))
    from greedy_agent import GreedyMaskAgent

    return str(drape.bench.run(GreedyMaskAgent(), shard=(index, count), **options))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--shards", type=int, default=2, help="Ray tasks, each one shard of the trials (default 2)")
    p.add_argument("--address", default=None, help="a running Ray cluster's address (default: start a local one)")
    p.add_argument("--suite", default="quick")
    p.add_argument("--trials", type=int, default=3)
    p.add_argument("--tasks", nargs="*", default=None, help="short task names, e.g. FlattenRope")
    p.add_argument("--max-actions", type=int, default=None)
    p.add_argument("--split", default="dev", choices=["dev", "test"])
    p.add_argument("--out", default="out/py-ray")
    a = p.parse_args()
    if a.shards < 1:
        p.error("--shards must be at least 1")
    # workers import this checkout's examples as the driver does
    env = {"env_vars": {"PYTHONPATH": os.pathsep.join([str(HERE), os.environ.get("PYTHONPATH", "")])}}
    if a.address:
        ray.init(address=a.address, runtime_env=env)
    else:
        ray.init(num_cpus=min(a.shards, os.cpu_count() or 1), include_dashboard=False, runtime_env=env)
    options = {"suite": a.suite, "trials": a.trials, "tasks": a.tasks, "max_actions": a.max_actions,
               "split": a.split, "out": str(Path(a.out).resolve())}
    files = ray.get([play_shard.remote(i, a.shards, options) for i in range(a.shards)])
    ray.shutdown()
    print("records in", *files, sep="\n  ")
    print(f"rank them with: drape leaderboard {a.out} --out {a.out}/board")


if __name__ == "__main__":
    main()
