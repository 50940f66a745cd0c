"""``DrapeEnv``: one drape environment as a Gymnasium ``Env``."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from drape import _drape
from drape.registration import warn_if_deprecated
from drape.spaces import action_space, as_action, as_seed, observation_space

NO_LIMIT = 2**62
"""The Rust-side episode limit of a :class:`DrapeEnv`: none (``gym.make`` adds ``TimeLimit``)."""


class DrapeEnv(gym.Env[dict, np.ndarray]):
    """A drape rope or cloth environment (built by ``gym.make("drape/...")``).

    Observation: ``{"rgb": (H, W, 3) uint8, "depth": (H, W, 1) float32 metres, "mask": (H, W,
    1) uint8 0/1}``, or with ``obs_type="image"`` every key a uint8 image in ``[0, 255]`` (see
    :data:`drape.spaces.OBS_TYPES`). Action: ``Box(-1, 1, (6,), float32)``, ``[u, v, d, dv, du, dd]``. Reward: mask IoU
    to the (active) goal. The env itself never truncates; ``gym.make`` wraps it in
    ``TimeLimit`` at the task's horizon (``max_episode_steps=`` changes it).

    Goals: ``info["goal"]`` (every reset and step) is the active goal observation, a dict like
    the observation; on reset of a tracking task ``info["subgoals"]`` is the sub-goal sequence,
    each image stacked along a first axis of length M. The same are the attributes
    :attr:`goal`, :attr:`subgoals` and :attr:`stage_budget`.

    Seeding follows Gymnasium: ``reset(seed=s)`` reproduces an episode exactly, ``reset()``
    continues the env's random stream. ``reset(options={"state": s})`` starts from a state
    saved by :meth:`get_state`.

    Args:
        env_id: the registered id, e.g. ``"drape/SmoothCloth-v4"``.
        render_mode: ``None`` or ``"rgb_array"`` (:meth:`render` returns a
            ``(render_size, render_size, 3)`` uint8 image).
        image_size: observation size in pixels (16 to 1024; the thesis uses 64).
        domain_randomization: randomise lighting, colours, mass, friction, damping per episode.
        render_size: size of :meth:`render`'s images in pixels.
        obs_type: ``"sensor"`` (raw units, the default) or ``"image"`` (uint8 images in
            ``[0, 255]`` for CNN policies of RL libraries); goals and sub-goals come in the
            same form.

    Example::

        >>> import gymnasium as gym, drape
        >>> env = gym.make("drape/SmoothCloth-v4", render_mode="rgb_array")
        >>> obs, info = env.reset(seed=1)
        >>> env.render().shape
        (256, 256, 3)
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 2}

    def __init__(
        self,
        env_id: str,
        render_mode: str | None = None,
        *,
        image_size: int = 64,
        domain_randomization: bool = False,
        render_size: int = 256,
        obs_type: str = "sensor",
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode {render_mode!r} is not supported; use None or 'rgb_array'"
            )
        self.render_mode = render_mode
        self.render_size = int(render_size)
        warn_if_deprecated(env_id)
        self._env = _drape.RustEnv(
            env_id,
            image_size=int(image_size),
            domain_randomization=bool(domain_randomization),
            max_episode_steps=NO_LIMIT,
            obs_type=str(obs_type),
        )
        self.obs_type = str(obs_type)
        """``"sensor"`` or ``"image"``: the form of the observations (and goals)."""
        self.observation_space = observation_space(
            self._env.height, self._env.width, self._env.max_depth, self.obs_type
        )
        self.action_space = action_space()

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict, dict]:
        """Starts an episode; see the class docs for seeding and ``options``."""
        super().reset(seed=seed)
        state = None
        if options:
            unknown = set(options) - {"state"}
            if unknown:
                raise ValueError(
                    f"unknown reset options {sorted(unknown)}; the only option is 'state' "
                    "(a string from get_state())"
                )
            state = options.get("state")
            if state is not None and not isinstance(state, str):
                raise ValueError("options['state'] must be a string from get_state()")
        obs, info = self._env.reset(as_seed(seed), state)
        info["goal"] = self._env.goal()
        subgoals = self._env.subgoals()
        if subgoals is not None:
            info["subgoals"] = subgoals
        return obs, info

    def step(self, action: Any) -> tuple[dict, float, bool, bool, dict]:
        """Applies one pick-and-pull action ``[u, v, d, dv, du, dd]`` in ``[-1, 1]``."""
        obs, reward, terminated, truncated, info = self._env.step(as_action(action))
        info["goal"] = self._env.goal()
        return obs, reward, terminated, truncated, info

    def render(self) -> np.ndarray | None:
        """The current scene as an RGB image (with ``render_mode="rgb_array"``), else ``None``."""
        if self.render_mode != "rgb_array":
            return None
        return self._env.render(self.render_size)

    @property
    def goal(self) -> dict | None:
        """The active goal observation (``None`` before the first reset)."""
        return self._env.goal()

    @property
    def subgoals(self) -> dict | None:
        """A tracking episode's sub-goals stacked along a first axis, else ``None``."""
        return self._env.subgoals()

    @property
    def stage_budget(self) -> int | None:
        """Actions per sub-goal of a tracking task, ``None`` for short-horizon tasks."""
        return self._env.stage_budget()

    @property
    def elapsed_steps(self) -> int:
        """Actions taken in the current episode."""
        return self._env.elapsed_steps()

    def get_state(self) -> str:
        """The complete episode state (simulator, domain, goals) as a JSON string."""
        return self._env.get_state()

    def set_state(self, state: str) -> None:
        """Restores a state from :meth:`get_state`; continuing from it is bit-identical."""
        self._env.set_state(state)
