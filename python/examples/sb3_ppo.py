"""Train Stable-Baselines3's PPO on a drape env, evaluate it with drape.bench, rank it.

PPO with SB3's MultiInputPolicy (one CNN per image) learns from drape's vector env (sub-envs on
Rust threads) in the image form, on training starts; drape.bench then plays it on the starts of
a benchmark split and writes records in the Rust runner's format:

    bash scripts/setup.sh --rl                      # stable-baselines3 and torch into .venv
    .venv/bin/python python/examples/sb3_ppo.py --steps 4096 --trials 20 --out out/sb3
    drape bench --suite quick --tasks FlattenRope --agents random,mpc:8 --trials 20 --out out/quick
    drape leaderboard out/sb3 out/quick --out out/board   # PPO ranked next to drape's agents

A few thousand steps is a smoke run, not a result: PPO on pick-and-pull actions needs far more
(docs/python.md says what it reaches).
"""

import argparse
import time
from pathlib import Path

import gymnasium as gym
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecMonitor

import drape.bench
from drape.sb3 import PolicyAgent, SB3VecEnv


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--task", default="FlattenRope", help="a task of the quick suite (default FlattenRope)")
    p.add_argument("--steps", type=int, default=4096, help="environment steps of training (default 4096)")
    p.add_argument("--envs", type=int, default=2, help="sub-environments stepped in parallel (default 2)")
    p.add_argument("--n-steps", type=int, default=64, help="PPO rollout length per sub-env (default 64)")
    p.add_argument("--trials", type=int, default=20, help="evaluation trials (default 20)")
    p.add_argument("--split", default="dev", choices=["dev", "test"],
                   help="starts to evaluate on: dev while choosing settings, test for the board (default dev)")
    p.add_argument("--seed", type=int, default=0, help="training seed (default 0)")
    p.add_argument("--out", default="out/sb3", help="folder for the records and the model (default out/sb3)")
    a = p.parse_args()

    task = dict(zip(drape.bench.SUITES["quick"], drape.bench.tasks("quick")))[a.task]
    envs = gym.make_vec(task, num_envs=a.envs, obs_type="image",
                        autoreset_mode=gym.vector.AutoresetMode.SAME_STEP)
    venv = VecMonitor(SB3VecEnv(envs))
    # training starts come from the protocol's training range, never a benchmark split
    venv.seed(drape.bench.SEED_RANGES["training"].start + a.seed)
    model = PPO("MultiInputPolicy", venv, n_steps=a.n_steps, batch_size=a.n_steps, n_epochs=4,
                seed=a.seed, device="cpu", verbose=0)
    started = time.perf_counter()
    model.learn(total_timesteps=a.steps, progress_bar=False)
    print(f"trained PPO for {model.num_timesteps} steps on {task} in {time.perf_counter() - started:.0f} s")
    venv.close()

    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    model.save(out / "ppo.zip")
    agent = PolicyAgent(model, "py:sb3-ppo", config={"steps": model.num_timesteps, "envs": a.envs,
                                                      "n_steps": a.n_steps, "seed": a.seed})
    path = drape.bench.run(agent, suite="quick", tasks=[a.task], trials=a.trials, out=out, split=a.split)
    print(f"records in {path}; rank them with: drape leaderboard {out} <other record folders>")


if __name__ == "__main__":
    main()
