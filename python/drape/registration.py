"""The drape ids in Gymnasium's registry (done on ``import drape``)."""

from __future__ import annotations

from dataclasses import dataclass

import gymnasium as gym

from drape import _drape


@dataclass(frozen=True)
class EnvInfo:
    """One registered drape environment."""

    id: str
    """The id, e.g. ``drape/SmoothCloth-v0``."""
    description: str
    """What the task is, in one line."""
    horizon: int
    """Actions per episode (``TimeLimit`` of ``gym.make``)."""
    stages: int | None
    """Number of sub-goals of a tracking task, ``None`` for short-horizon tasks."""
    stage_budget: int | None
    """Actions per sub-goal of a tracking task, ``None`` for short-horizon tasks."""


def envs() -> list[EnvInfo]:
    """Every drape environment, in the registry's order (short-horizon, then tracking tasks)."""
    return [EnvInfo(*entry) for entry in _drape.registry()]


def env_ids() -> list[str]:
    """Every drape id."""
    return [e.id for e in envs()]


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
