"""Evaluation: run strategies on levels for many seeds, write per-episode rows, summarise them.

The names below come from ``firescape.evaluation.runner``. They are loaded on first use so that
importing this package does not import the simulator (and Numba): a process-pool worker imports
``firescape.evaluation._worker`` and must set ``NUMBA_NUM_THREADS`` before Numba loads.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from firescape.evaluation.runner import (
        COLUMNS,
        METRICS,
        EpisodeRun,
        ResultsFileError,
        format_summary,
        read_results,
        run_episodes,
        summarise,
    )

__all__ = [
    "COLUMNS",
    "METRICS",
    "EpisodeRun",
    "ResultsFileError",
    "format_summary",
    "read_results",
    "run_episodes",
    "summarise",
]


def __getattr__(name: str) -> Any:
    if name in __all__:
        return getattr(importlib.import_module("firescape.evaluation.runner"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
