"""The observation and action spaces of the drape environments."""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from drape import _drape

ACTION_NAMES = ("u", "v", "d", "dv", "du", "dd")
"""The components of a pick-and-pull action, in order."""


OBS_TYPES: tuple[str, ...] = tuple(_drape.OBS_TYPES)
"""The forms an env can give its observations in (``obs_type=`` of ``gym.make``):

- ``"sensor"`` (the default): raw sensor units, as the Rust env returns them: ``rgb`` uint8,
  ``depth`` float32 metres along the optical axis in ``[0, max_depth]``, ``mask`` uint8 1 on
  the object, 0 elsewhere.
- ``"image"``: every key a uint8 image in ``[0, 255]``, what RL libraries (Stable-Baselines3's
  ``MultiInputPolicy``, …) recognise as an image and give a CNN: ``rgb`` as is, ``depth``
  scaled from ``[0, max_depth]`` and rounded (steps of ``max_depth / 255``: 2.4 mm on the
  cloth scenes' 0.6 m, 3.3 mm on the rope scenes' 0.83 m), ``mask`` 0 or 255.
"""


def observation_space(
    height: int, width: int, max_depth: float, obs_type: str = "sensor"
) -> spaces.Dict:
    """The observation space of an env whose images are ``height`` × ``width``: a ``Dict`` of
    ``rgb``, ``depth`` and ``mask``, each an ``(H, W, channels)`` image (channels 3, 1, 1)."""
    if obs_type not in OBS_TYPES:
        raise ValueError(f"obs_type {obs_type!r} is not known; use one of {list(OBS_TYPES)}")
    channels = dict(_drape.IMAGE_CHANNELS)
    if obs_type == "image":
        bounds = {key: (0, 255, np.uint8) for key in channels}
    else:
        bounds = {
            "rgb": (0, 255, np.uint8),
            "depth": (0.0, float(max_depth), np.float32),
            "mask": (0, 1, np.uint8),
        }
    return spaces.Dict(
        {
            key: spaces.Box(low, high, (height, width, channels[key]), dtype)
            for key, (low, high, dtype) in bounds.items()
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
