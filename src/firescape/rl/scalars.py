"""Reading a run's TensorBoard scalars back (TensorBoard's EventAccumulator): the reward experiment's
curves, the fire agents' cards and a resumed fire run's reward curve."""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path

import numpy as np
from tensorboard.backend.event_processing import event_accumulator as ea

__all__ = ["event_folder", "read_scalars"]


def event_folder(run_dir: str | os.PathLike[str]) -> Path:
    """Where a run's robot scalars are: ``run_dir/tensorboard`` (the trainer's writer; the adversary's
    own scalars in ``tensorboard/fire/`` are left out), or ``run_dir`` itself if it has no such folder."""
    folder = Path(run_dir) / "tensorboard"
    return folder if folder.is_dir() else Path(run_dir)


def read_scalars(run_dir: str | os.PathLike[str], tags: Iterable[str]) -> dict[str, np.ndarray]:
    """The TensorBoard scalars ``tags`` found in the event files of ``event_folder(run_dir)`` (read
    with TensorBoard's EventAccumulator, every event kept; subfolders are not read), each as a
    (steps, values) array of shape (2, n) sorted by step; a step logged more than once (a resumed
    run) keeps its latest value."""
    wanted = set(tags)
    folder = event_folder(run_dir)
    if not folder.is_dir():
        return {}
    acc = ea.EventAccumulator(str(folder), size_guidance={ea.SCALARS: 0})
    acc.Reload()
    out = {}
    for tag in acc.Tags().get("scalars", []):
        if tag not in wanted:
            continue
        latest: dict[int, float] = {}
        for e in sorted(acc.Scalars(tag), key=lambda e: (e.step, e.wall_time)):
            latest[int(e.step)] = float(e.value)
        steps = sorted(latest)
        out[tag] = np.array([steps, [latest[s] for s in steps]], dtype=float).reshape(2, len(steps))
    return out
