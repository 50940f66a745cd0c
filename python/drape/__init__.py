"""drape: rope and cloth manipulation environments on MuJoCo 3, as Gymnasium environments.

Importing the package registers every drape id with Gymnasium::

    >>> import gymnasium as gym
    >>> import drape
    >>> env = gym.make("drape/FlattenRope-v0")
    >>> obs, info = env.reset(seed=0)
    >>> obs["rgb"].shape, obs["depth"].dtype, obs["mask"].dtype
    ((64, 64, 3), dtype('float32'), dtype('uint8'))
    >>> obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    >>> sorted(info["goal"])
    ['depth', 'mask', 'rgb']

The simulation runs in Rust (``drape._drape``) with the GIL released; this package adds the
Gymnasium protocol around it: :class:`DrapeEnv` (one env) and :class:`DrapeVectorEnv`
(several envs stepped in parallel on Rust threads, what ``gym.make_vec`` builds by default).
"""

# The extension links against libmujoco.so.3.17.0 from the `mujoco` wheel. Importing mujoco
# first loads that library into the process by its soname, so the extension finds it wherever
# the package is installed, with no LD_LIBRARY_PATH (the extension also carries a run path to
# ../mujoco for installs next to the wheel).
import mujoco as _mujoco  # noqa: F401  (imported for its side effect)

from drape._drape import DrapeError
from drape.env import DrapeEnv
from drape.registration import EnvInfo, env_ids, envs, register_envs
from drape.vector import DrapeVectorEnv

__all__ = [
    "DrapeEnv",
    "DrapeError",
    "DrapeVectorEnv",
    "EnvInfo",
    "env_ids",
    "envs",
    "register_envs",
]

register_envs()
