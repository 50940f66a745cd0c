"""Stable-Baselines3 on drape: train on drape's vector env, rank on drape's leaderboard.

SB3 steps its own ``VecEnv`` type, not Gymnasium's ``VectorEnv``; :class:`SB3VecEnv` presents
the vector env ``gym.make_vec`` builds (sub-envs on Rust threads) as one, and
:class:`PolicyAgent` makes a trained model a :mod:`drape.bench` agent, so its records rank
next to drape's own agents in ``drape leaderboard``::

    envs = gym.make_vec("drape/FlattenRope-v0", num_envs=2, obs_type="image",
                        autoreset_mode=gym.vector.AutoresetMode.SAME_STEP)
    model = PPO("MultiInputPolicy", VecMonitor(SB3VecEnv(envs)), device="cpu").learn(2048)
    drape.bench.run(PolicyAgent(model, "py:sb3-ppo"), suite="quick", tasks=["FlattenRope"])

Use the image form (``obs_type="image"``): SB3 gives a CNN only to uint8 images in
``[0, 255]`` and flattens everything else into an MLP. This module needs stable-baselines3
(``bash scripts/setup.sh --rl`` installs it); ``import drape`` does not import it.
python/examples/sb3_ppo.py trains, evaluates and ranks one end to end.
"""

from __future__ import annotations

from typing import Any, Sequence

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode
from stable_baselines3.common.vec_env import VecEnv


class SB3VecEnv(VecEnv):
    """A Gymnasium vector env (a :class:`drape.DrapeVectorEnv`) as an SB3 ``VecEnv``.

    SB3 expects an ended sub-env to be reset within the step, with its last observation in
    ``infos[i]["terminal_observation"]`` and ``infos[i]["TimeLimit.truncated"]`` telling a
    time limit from a termination: Gymnasium's ``AutoresetMode.SAME_STEP``, which the vector
    env must be made with. ``seed(s)`` seeds sub-env ``i`` with ``s + i`` at the next reset,
    as SB3's own vector envs do.
    """

    def __init__(self, envs: gym.vector.VectorEnv) -> None:
        mode = envs.metadata.get("autoreset_mode")
        if mode != AutoresetMode.SAME_STEP:
            raise ValueError(
                f"the vector env resets with {mode}; SB3 needs the reset within the step: make "
                "it with gym.make_vec(id, n, autoreset_mode=gym.vector.AutoresetMode.SAME_STEP)"
            )
        self.envs = envs
        self.render_mode = None
        super().__init__(envs.num_envs, envs.single_observation_space, envs.single_action_space)
        self._actions: np.ndarray | None = None

    def reset(self) -> dict[str, np.ndarray]:
        """Resets every sub-env (with the seeds of :meth:`seed`, once)."""
        if any(o for o in self._options):
            raise ValueError(f"drape envs take no reset options from SB3; got {self._options}")
        seeds = self._seeds
        if any(s is not None for s in seeds):
            obs, infos = self.envs.reset(seed=list(seeds))
        else:
            obs, infos = self.envs.reset()
        self.reset_infos = [_env_info(infos, i) for i in range(self.num_envs)]
        self._reset_seeds()
        self._reset_options()
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        """Stores the actions (shape ``(num_envs, 6)``) for :meth:`step_wait`."""
        self._actions = np.asarray(actions, dtype=np.float32)

    def step_wait(self) -> tuple[dict[str, np.ndarray], np.ndarray, np.ndarray, list[dict]]:
        """Steps every sub-env in parallel: ``(obs, rewards, dones, infos)`` in SB3's form."""
        if self._actions is None:
            raise RuntimeError("step_wait() without step_async(actions) first")
        obs, rewards, terminated, truncated, infos = self.envs.step(self._actions)
        self._actions = None
        dones = np.logical_or(terminated, truncated)
        out = []
        for i in range(self.num_envs):
            info = _env_info(infos, i)
            info["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
            if dones[i]:
                info["terminal_observation"] = info.pop("final_obs")
                self.reset_infos[i] = {k: v for k, v in info.items() if k != "final_info"}
            out.append(info)
        return obs, np.asarray(rewards, dtype=np.float32), dones, out

    def close(self) -> None:
        """Closes the vector env (its worker threads stop)."""
        self.envs.close()

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        """The vector env's attribute, once per sub-env asked for (drape's sub-envs live in Rust
        and share one Python object)."""
        return [getattr(self.envs, attr_name) for _ in self._get_indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: Any = None) -> None:
        """Sets an attribute of the vector env (shared by every sub-env)."""
        setattr(self.envs, attr_name, value)

    def env_method(self, method_name: str, *args: Any, indices: Any = None, **kwargs: Any) -> list[Any]:
        """Calls a method of the vector env once, and returns its result for each sub-env asked."""
        result = getattr(self.envs, method_name)(*args, **kwargs)
        return [result for _ in self._get_indices(indices)]

    def env_is_wrapped(self, wrapper_class: type[gym.Wrapper], indices: Any = None) -> list[bool]:
        """``False`` for each sub-env: they are Rust envs, not wrapped Python ones."""
        return [False for _ in self._get_indices(indices)]


def _env_info(infos: dict, i: int) -> dict:
    """Sub-env ``i``'s info out of a Gymnasium vector info (keys present only where their
    ``_key`` mask says so, nested dicts unbatched the same way)."""
    out = {}
    for key, value in infos.items():
        if key.startswith("_"):
            continue
        present = infos.get("_" + key)
        if present is not None and not present[i]:
            continue
        out[key] = _env_info(value, i) if isinstance(value, dict) else value[i]
    return out


class PolicyAgent:
    """A trained SB3 model (any with ``predict``) as a :mod:`drape.bench` agent.

    It sees the env in the form it was trained on (``obs_type``, default ``"image"``) and acts
    deterministically, so a rerun of its trials gives the same records. The goal reaches it
    only as the env's reward during training: like any model-free agent here it is not told
    the (sub-)goal at test time.
    """

    def __init__(self, model: Any, name: str, obs_type: str = "image", config: dict | None = None) -> None:
        self.model = model
        self.name = name
        self.obs_type = obs_type
        self._config = dict(config or {})

    def config(self) -> dict:
        """What the record's ``agent_config`` says about the agent."""
        return dict(self._config, obs_type=self.obs_type, policy=type(self.model.policy).__name__)

    def reset(self, subgoals: Sequence[dict], stage_budget: int, seed: int) -> None:
        """Nothing to reset: the policy is fixed and deterministic."""

    def act(self, obs: dict) -> np.ndarray:
        """The policy's deterministic action for ``obs``."""
        action, _ = self.model.predict(obs, deterministic=True)
        return np.asarray(action, dtype=np.float32)
