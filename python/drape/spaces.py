"""The observation and action spaces of the drape environments."""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

ACTION_NAMES = ("u", "v", "d", "dv", "du", "dd")
"""The components of a pick-and-pull action, in order."""


def observation_space(height: int, width: int, max_depth: float) -> spaces.Dict:
    """``Dict(rgb: Box(0, 255, (H, W, 3), uint8), depth: Box(0, max_depth, (H, W), float32),
    mask: Box(0, 1, (H, W), uint8))``: raw sensor units (depth in metres along the optical
    axis, mask 1 on the object)."""
    return spaces.Dict(
        {
            "rgb": spaces.Box(0, 255, (height, width, 3), np.uint8),
            "depth": spaces.Box(0.0, float(max_depth), (height, width), np.float32),
            "mask": spaces.Box(0, 1, (height, width), np.uint8),
        }
    )


def action_space() -> spaces.Box:
    """``Box(-1, 1, (6,), float32)``: ``[u, v, d, dv, du, dd]`` (pick pixel, reach depth,
    pull along the image axes, lift height), all normalised."""
    return spaces.Box(-1.0, 1.0, (6,), np.float32)


def as_action(action: object, leading: tuple[int, ...] = ()) -> np.ndarray:
    """``action`` as a float32 array of shape ``leading + (6,)``, or a ``ValueError`` saying what
    is allowed. Values are checked (finite, in ``[-1, 1]``) by the Rust action checker."""
    expected = leading + (6,)
    try:
        a = np.asarray(action, dtype=np.float32)
    except (TypeError, ValueError) as e:
        raise ValueError(
            f"action must be numbers of shape {expected} ([u, v, d, dv, du, dd] each in "
            f"[-1, 1]); got {action!r}"
        ) from e
    if a.shape != expected:
        raise ValueError(
            f"action has shape {a.shape}, expected {expected}: [u, v, d, dv, du, dd], "
            "each a finite number in [-1, 1]"
        )
    return a


def as_seed(seed: object) -> int | None:
    """A Gymnasium seed (``None`` or an integer in ``[0, 2**64)``) for the Rust env."""
    if seed is None:
        return None
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)):
        raise ValueError(f"seed must be None or an integer in [0, 2**64); got {seed!r}")
    if not 0 <= int(seed) < 2**64:
        raise ValueError(f"seed must be None or an integer in [0, 2**64); got {seed}")
    return int(seed)
