"""The process-pool side of ``run_episodes(..., workers=K)``.

This module imports nothing from firescape at import time, so that a spawned worker sets
``NUMBA_NUM_THREADS=1`` before Numba is first imported (Numba reads it once, at import), and
``OMP_NUM_THREADS=1`` before torch is (a learned strategy also sets ``torch.set_num_threads(1)``
while it plays).
"""

from __future__ import annotations

import os
import signal
from typing import Any

_STATE: dict[str, Any] = {}


def _one_thread() -> None:
    """One Numba thread (and one OpenMP/MKL thread for torch, if a learned strategy imports it)."""
    for name in ("NUMBA_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[name] = "1"


def init_worker(building: Any, writeable: dict[str, bool], population: int | None, config: Any) -> None:
    """Pool initializer: one Numba thread per worker (the processes are the parallelism)."""
    _one_thread()
    # Ctrl-C reaches the whole process group; the parent handles it and cancels the pool
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    restore_writeable(building, writeable)
    _STATE.update(building=building, population=population, config=config, sims={})


def writeable_flags(building: Any) -> dict[str, bool]:
    """numpy's writeable flag of each array field of the building (dataclass)."""
    import dataclasses

    import numpy as np  # here, not at the top: see the module docstring (threads set first)

    return {
        f.name: bool(getattr(building, f.name).flags.writeable)
        for f in dataclasses.fields(building)
        if isinstance(getattr(building, f.name), np.ndarray)
    }


def restore_writeable(building: Any, writeable: dict[str, bool]) -> None:
    """Give the building's arrays back the writeable flags they had in the parent process.

    Pickling drops numpy's writeable=False, and Numba types a read-only array differently from a
    writeable one: without this, every worker would compile (and cache) a second copy of the kernels.
    """
    for name, flag in writeable.items():
        if not flag:
            getattr(building, name).flags.writeable = False


def play(episode: Any) -> dict[str, Any]:
    """Play one episode on this worker's simulation for the episode's (strategy, level)."""
    # imported here, not at the top: the worker must set NUMBA_NUM_THREADS before Numba loads
    from firescape.evaluation.episode import new_simulation, play_episode

    sims = _STATE["sims"]
    key = (episode.strategy, episode.level, episode.reward)
    if key not in sims:
        sims[key] = new_simulation(
            _STATE["building"],
            episode.strategy,
            episode.level,
            _STATE["population"],
            _STATE["config"],
            episode.reward,
        )
    return play_episode(sims[key], episode, _STATE["building"].name)


class RayWorker:
    """A Ray actor that plays episodes like a pool worker (wrapped with ``ray.remote`` by the runner)."""

    def __init__(
        self, building: Any, writeable: dict[str, bool], population: int | None, config: Any
    ) -> None:
        _one_thread()
        restore_writeable(building, writeable)
        _STATE.update(building=building, population=population, config=config, sims={})

    def play(self, episode: Any) -> tuple[int, dict[str, Any]]:
        return episode.index, play(episode)
