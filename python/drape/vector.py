"""``DrapeVectorEnv``: several drape environments stepped in parallel on Rust threads, as a
Gymnasium ``VectorEnv`` (what ``gym.make_vec("drape/...", n)`` builds by default)."""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from drape import _drape
from drape.registration import warn_if_deprecated
from drape.spaces import action_space, as_action, as_seed, observation_space

_MODES = {
    AutoresetMode.NEXT_STEP: "next_step",
    AutoresetMode.SAME_STEP: "same_step",
    AutoresetMode.DISABLED: "disabled",
}


class DrapeVectorEnv(VectorEnv):
    """``num_envs`` copies of one drape env on a pool of Rust worker threads; a step runs
    them in parallel with the GIL released.

    Observations are batched dicts (``rgb`` ``(n, H, W, 3)``, ``depth`` and ``mask``
    ``(n, H, W, 1)``, in the form ``obs_type`` names), rewards/terminations/truncations arrays of length ``n``, and ``infos``
    Gymnasium's vector form (each key an array, with a ``_key`` mask). ``infos["goal"]`` holds
    every sub-env's active goal; after a reset of a tracking task ``infos["subgoals"]`` its
    sub-goals. Episodes end at the task's horizon (``max_episode_steps``), truncated.

    Seeding follows Gymnasium: ``reset(seed=s)`` seeds sub-env ``i`` with ``s + i`` (a list
    seeds each sub-env with its own entry); ``reset()`` continues every sub-env's stream.

    Autoreset: ``autoreset_mode`` is Gymnasium's ``AutoresetMode`` (default ``NEXT_STEP``: the
    step after an episode ended resets that sub-env and ignores its action; ``SAME_STEP``: it
    is reset within the step and ``infos["final_obs"]``/``infos["final_info"]`` hold the last
    observation and info; ``DISABLED``: call ``reset(options={"reset_mask": mask})``).

    Args:
        env_id: the registered id.
        num_envs: number of sub-environments.
        autoreset_mode: an ``AutoresetMode`` or its value as a string.
        image_size: observation size in pixels.
        domain_randomization: randomise the domain per episode.
        max_episode_steps: episode length; ``None`` is the task's horizon.
        render_mode: only ``None`` (render a single :class:`drape.DrapeEnv` for pictures).
        obs_type: ``"sensor"`` (raw units, the default) or ``"image"`` (uint8 images in
            ``[0, 255]``), as for :class:`drape.DrapeEnv`.
        num_threads: worker threads; ``None`` is one per sub-env up to the machine's cores.
            Fewer threads than sub-envs share them: a step waits for its slowest pull, and
            several sub-envs per thread even out the pulls' unequal lengths. Which thread
            steps a sub-env never changes what it returns.
    """

    def __init__(
        self,
        env_id: str,
        num_envs: int = 1,
        *,
        autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
        image_size: int = 64,
        domain_randomization: bool = False,
        max_episode_steps: int | None = None,
        render_mode: str | None = None,
        obs_type: str = "sensor",
        num_threads: int | None = None,
    ) -> None:
        if render_mode is not None:
            raise ValueError(
                f"render_mode {render_mode!r} is not supported by DrapeVectorEnv; use None "
                "(render a single drape.DrapeEnv for pictures)"
            )
        try:
            mode = AutoresetMode(autoreset_mode)
        except ValueError as e:
            raise ValueError(
                f"autoreset_mode {autoreset_mode!r} is not known; use one of "
                f"{[m.value for m in AutoresetMode]}"
            ) from e
        warn_if_deprecated(env_id)
        self._env = _drape.RustVectorEnv(
            env_id,
            int(num_envs),
            autoreset=_MODES[mode],
            image_size=int(image_size),
            domain_randomization=bool(domain_randomization),
            max_episode_steps=max_episode_steps,
            obs_type=str(obs_type),
            num_threads=None if num_threads is None else int(num_threads),
        )
        self.obs_type = str(obs_type)
        """``"sensor"`` or ``"image"``: the form of the observations (and goals)."""
        self.num_envs = int(num_envs)
        self.render_mode = None
        self.metadata = {"autoreset_mode": mode, "render_modes": []}
        self.single_observation_space = observation_space(
            self._env.height, self._env.width, self._env.max_depth, self.obs_type
        )
        self.single_action_space = action_space()
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self._autoreset_mode = mode
        self._last_obs: dict | None = None

    def reset(
        self,
        *,
        seed: int | Sequence[int] | None = None,
        options: dict[str, Any] | None = None,
    ) -> tuple[dict, dict]:
        """Resets sub-envs; ``options={"reset_mask": mask}`` resets only those where ``mask``
        is true (``AutoresetMode.DISABLED``), every other option is an error."""
        mask = None
        if options:
            unknown = set(options) - {"reset_mask"}
            if unknown:
                raise ValueError(
                    f"unknown reset options {sorted(unknown)}; the only option is 'reset_mask'"
                )
            mask = np.asarray(options["reset_mask"], dtype=bool)
            if mask.shape != (self.num_envs,):
                raise ValueError(
                    f"reset_mask has shape {mask.shape}, expected ({self.num_envs},)"
                )
        if isinstance(seed, (list, tuple)) or mask is not None:
            return self._reset_each(seed, mask)
        super().reset(seed=seed)
        obs, infos, goals, subgoals = self._env.reset(as_seed(seed))
        self._last_obs = obs
        return obs, self._infos(infos, goals, subgoals)

    def _reset_each(self, seed: Any, mask: np.ndarray | None) -> tuple[dict, dict]:
        """Resets sub-envs one by one (a seed list, or a reset mask)."""
        super().reset(seed=None if isinstance(seed, (list, tuple)) else seed)
        if isinstance(seed, (list, tuple)):
            if len(seed) != self.num_envs:
                raise ValueError(
                    f"{len(seed)} seeds given for {self.num_envs} sub-environments; give one each"
                )
            seeds = [as_seed(s) for s in seed]
        else:
            s = as_seed(seed)
            seeds = [None if s is None else s + i for i in range(self.num_envs)]
        if mask is None:
            mask = np.ones(self.num_envs, dtype=bool)
        rows: list[dict | None] = [None] * self.num_envs
        infos: dict = {}
        for i in np.flatnonzero(mask):
            o, info, goal, sub = self._env.reset_one(int(i), seeds[i])
            rows[i] = o
            info["goal"] = goal
            if sub is not None:
                info["subgoals"] = sub
            infos = self._add_info(infos, info, int(i))
        # sub-envs not reset keep their last observation (zeros before any)
        last = self._last_obs
        obs = {
            key: np.stack(
                [
                    r[key]
                    if r is not None
                    else (last[key][i] if last is not None else np.zeros(space.shape, space.dtype))
                    for i, r in enumerate(rows)
                ]
            )
            for key, space in self.single_observation_space.spaces.items()
        }
        self._last_obs = obs
        return obs, infos

    def step(self, actions: Any) -> tuple[dict, np.ndarray, np.ndarray, np.ndarray, dict]:
        """Steps every sub-env with its row of ``actions`` (shape ``(num_envs, 6)``)."""
        a = as_action(actions, (self.num_envs,))
        obs, rewards, terminated, truncated, infos, goals, subgoals, finals, final_infos = (
            self._env.step(a)
        )
        self._last_obs = obs
        if self._autoreset_mode == AutoresetMode.SAME_STEP:
            # as Gymnasium's SyncVectorEnv: an ended sub-env was reset within the step, so its
            # obs, info and "goal" are the new episode's reset, and "final_obs"/"final_info"
            # the last step of the old one
            merged_infos = []
            for i, info in enumerate(infos):
                if finals[i] is not None:
                    info = dict(info, final_obs=finals[i], final_info=final_infos[i])
                    if subgoals[i] is not None:
                        info["subgoals"] = subgoals[i]
                info["goal"] = goals[i]
                merged_infos.append(info)
            return obs, rewards, terminated, truncated, self._merge(merged_infos)
        return obs, rewards, terminated, truncated, self._infos(infos, goals, subgoals)

    def close_extras(self, **kwargs: Any) -> None:
        """Stops the worker threads (the sub-environments are dropped)."""
        self._env = None

    def _infos(self, infos: list[dict], goals: list, subgoals: list) -> dict:
        for i, info in enumerate(infos):
            info["goal"] = goals[i]
            if subgoals[i] is not None:
                info["subgoals"] = subgoals[i]
        return self._merge(infos)

    def _merge(self, infos: list[dict]) -> dict:
        """The sub-envs' infos as one Gymnasium vector info. A key that is ``None`` in some
        sub-env (``grasped_vertex`` when nothing was grasped) gets an object array up front;
        Gymnasium would otherwise size it by the first sub-env's value and fail on the ``None``."""
        out = _object_slots(infos, self.num_envs)
        for i, info in enumerate(infos):
            out = self._add_info(out, info, i)
        return out


def _object_slots(infos: list, n: int) -> dict:
    """Object arrays of length ``n`` for the keys of ``infos`` (dicts, or ``None`` where a
    sub-env has none) that are ``None`` in some of them, nested as the infos are."""
    slots: dict = {}
    for key in {k for info in infos if info for k in info}:
        values = [info.get(key) for info in infos if info and key in info]
        if any(isinstance(v, dict) for v in values):
            inner = _object_slots([v if isinstance(v, dict) else None for v in values], n)
            if inner:
                slots[key] = inner
        elif any(v is None for v in values):
            slots[key] = np.full(n, None, dtype=object)
    return slots

