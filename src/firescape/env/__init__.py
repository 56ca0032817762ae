"""The learning interface: a PettingZoo ParallelEnv over the simulator (see ``firescape_env``)."""

import sys
import types

from firescape.env.config import EnvConfig, FireControl, RewardVariant, RewardWeights, RobotCommandMode
from firescape.env.firescape_env import (
    EPISODE_KEYS,
    FirescapeEnv,
    env,
    episode_metrics,
    parallel_env,
    render_frame,
)
from firescape.env.flat import FlatEnv, flatten_env
from firescape.env.vector import VectorEnv, batched_random_actions, vector_env

__all__ = [
    "EPISODE_KEYS",
    "EnvConfig",
    "FlatEnv",
    "FireControl",
    "FirescapeEnv",
    "RewardVariant",
    "RewardWeights",
    "RobotCommandMode",
    "env",
    "episode_metrics",
    "flatten_env",
    "parallel_env",
    "VectorEnv",
    "batched_random_actions",
    "render_frame",
    "vector_env",
]


class _CallableModule(types.ModuleType):
    """``firescape.env`` is this package and, called, PettingZoo's AEC constructor ``env(**config)``
    (the package name and the PettingZoo convention ``module.env()`` coincide)."""

    def __call__(self, **config):
        return env(**config)


sys.modules[__name__].__class__ = _CallableModule
