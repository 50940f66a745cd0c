"""A Python agent on the drape leaderboard: pull the object pixel farthest from the goal's mask
to the goal pixel nearest to it.

    .venv/bin/python python/examples/greedy_agent.py --suite quick --trials 3 --out out/py
    drape leaderboard out/py out/quick --out out/board     # ranked next to the Rust agents
"""

import argparse

import numpy as np

import drape.bench


class GreedyMaskAgent:
    """Greedy mask matching on the active sub-goal."""

    name = "py:greedy-mask"

    def config(self):
        return {"rule": "farthest object pixel to the nearest goal pixel"}

    def reset(self, subgoals, stage_budget, seed):
        self.subgoals, self.budget, self.step = subgoals, stage_budget, 0

    def act(self, obs):
        goal = self.subgoals[min(self.step // self.budget, len(self.subgoals) - 1)]
        self.step += 1
        here = np.argwhere(obs["mask"][..., 0] > 0)   # (row, col) of the object's pixels
        there = np.argwhere(goal["mask"][..., 0] > 0)
        h, w, _ = obs["mask"].shape
        if len(here) == 0 or len(there) == 0:
            return np.zeros(6, dtype=np.float32)
        d = ((here[:, None, :] - there[None, :, :]) ** 2).sum(-1)   # object × goal pixels
        nearest = d.argmin(1)
        i = d[np.arange(len(here)), nearest].argmax()
        (r, c), (gr, gc) = here[i], there[nearest[i]]
        u, v = (c + 0.5) / w * 2 - 1, (r + 0.5) / h * 2 - 1
        gu, gv = (gc + 0.5) / w * 2 - 1, (gr + 0.5) / h * 2 - 1
        return np.array([u, v, -1.0, np.clip(gv - v, -1, 1), np.clip(gu - u, -1, 1), 0.0], dtype=np.float32)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--suite", default="quick")
    p.add_argument("--trials", type=int, default=3)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--max-actions", type=int, default=None)
    p.add_argument("--tasks", nargs="*", default=None, help="short task names, e.g. FlattenRope")
    p.add_argument("--dynamics", default=None, help=f"cloth dynamics version, v0 to v4 (default {drape.bench.DYNAMICS})")
    p.add_argument("--out", default="out/python-bench")
    a = p.parse_args()
    path = drape.bench.run(GreedyMaskAgent(), suite=a.suite, trials=a.trials, out=a.out, seed=a.seed,
                           max_actions=a.max_actions, tasks=a.tasks, dynamics=a.dynamics)
    print(f"records in {path}")


if __name__ == "__main__":
    main()
