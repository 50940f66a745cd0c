"""The drape ids in Gymnasium's registry (done on ``import drape``)."""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import gymnasium as gym

from drape import _drape


@dataclass(frozen=True)
class EnvInfo:
    """One registered drape environment."""

    id: str
    """The id, e.g. ``drape/SmoothCloth-v4``."""
    description: str
    """What the task is, in one line."""
    horizon: int
    """Actions per episode (``TimeLimit`` of ``gym.make``)."""
    stages: int | None
    """Number of sub-goals of a tracking task, ``None`` for short-horizon tasks."""
    stage_budget: int | None
    """Actions per sub-goal of a tracking task, ``None`` for short-horizon tasks."""
    standing: str
    """``"current"`` (the task's newest dynamics), ``"thesis reference"`` (``-v0`` of a task
    with newer dynamics) or ``"deprecated"`` (an older version: it loads, so its records
    rerun, but making it warns); ``"preview"`` only in a package linking a newer MuJoCo line
    than the default build's (the default package lists no preview: it could not make one)."""
    deprecation: str | None
    """The warning a deprecated id gives when made, ``None`` for the others."""


def envs() -> list[EnvInfo]:
    """Every drape environment, in the registry's order (short-horizon, then tracking tasks)."""
    return [EnvInfo(*entry) for entry in _drape.registry()]


def env_ids(deprecated: bool = True) -> list[str]:
    """Every drape id; without the deprecated ones when ``deprecated=False``."""
    return [e.id for e in envs() if deprecated or e.standing != "deprecated"]


# shown once per id, as Gymnasium shows its own deprecations
warnings.filterwarnings("once", "", DeprecationWarning, module=r"^drape\.")


def warn_if_deprecated(env_id: str) -> None:
    """Raises a ``DeprecationWarning`` naming the current id when ``env_id`` is deprecated."""
    for e in envs():
        if e.id == env_id and e.deprecation is not None:
            warnings.warn(e.deprecation, DeprecationWarning, stacklevel=1)


def register_envs() -> None:
    """Registers every drape id with Gymnasium (idempotent).

    ``gym.make(id)`` builds :class:`drape.DrapeEnv` behind ``TimeLimit(horizon)``;
    ``gym.make_vec(id, n)`` builds :class:`drape.DrapeVectorEnv` (Rust threads) unless
    ``vectorization_mode="sync"`` or ``"async"`` asks for Gymnasium's own vector envs.
    """
    for e in envs():
        if e.id in gym.registry:
            continue
        gym.register(
            id=e.id,
            entry_point="drape.env:DrapeEnv",
            vector_entry_point="drape.vector:DrapeVectorEnv",
            max_episode_steps=e.horizon,
            kwargs={"env_id": e.id},
        )
