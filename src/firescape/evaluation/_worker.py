"""The process-pool side of ``run_episodes(..., workers=K)``.

This module imports nothing from firescape at import time, so that a spawned worker sets
``NUMBA_NUM_THREADS=1`` before Numba is first imported (Numba reads it once, at import).
"""

from __future__ import annotations

import os
from typing import Any

_STATE: dict[str, Any] = {}


def init_worker(building: Any, population: int | None, config: Any) -> None:
    """Pool initializer: one Numba thread per worker (the processes are the parallelism)."""
    os.environ["NUMBA_NUM_THREADS"] = "1"
    _readonly_arrays(building)
    _STATE.update(building=building, population=population, config=config, sims={})


def _readonly_arrays(building: Any) -> None:
    """Make the building's arrays read-only again, as they were in the parent process.

    Pickling drops numpy's writeable=False flag, and Numba types a read-only array differently from a
    writeable one: without this, every worker would compile (and cache) a second copy of the kernels.
    """
    import dataclasses

    import numpy as np

    for f in dataclasses.fields(building):
        value = getattr(building, f.name)
        if isinstance(value, np.ndarray):
            value.flags.writeable = False


def play(episode: Any) -> dict[str, Any]:
    """Play one episode on this worker's simulation for the episode's (strategy, level)."""
    from firescape.evaluation.runner import _new_simulation, _play

    sims = _STATE["sims"]
    pair = (episode.strategy, episode.level)
    if pair not in sims:
        sims[pair] = _new_simulation(
            _STATE["building"], episode.strategy, episode.level, _STATE["population"], _STATE["config"]
        )
    return _play(sims[pair], episode, _STATE["building"].name)
