"""firescape: building-fire evacuation with guidance robots (see README.md).

The simulator (``firescape.building``, ``firescape.sim``) needs only NumPy and Numba; the learning
interface (``parallel_env``, ``env``, ``vector_env``) is loaded on first use and brings PettingZoo.
"""

from __future__ import annotations

import importlib
from typing import Any

from firescape._version import __version__
from firescape.building import default_building, generate_building, load_building
from firescape.sim.config import SimConfig
from firescape.sim.simulation import Simulation

_LAZY = {
    "parallel_env": ("firescape.env", "parallel_env"),
    "vector_env": ("firescape.env.vector", "vector_env"),
}


def __getattr__(name: str) -> Any:
    if name == "env":  # the package firescape.env, callable as PettingZoo's env(**config)
        return importlib.import_module("firescape.env")
    if name in _LAZY:
        module, attr = _LAZY[name]
        return getattr(importlib.import_module(module), attr)
    raise AttributeError(f"module 'firescape' has no attribute '{name}'")


__all__ = [
    "SimConfig",
    "__version__",
    "Simulation",
    "default_building",
    "env",
    "generate_building",
    "load_building",
    "parallel_env",
    "vector_env",
]
