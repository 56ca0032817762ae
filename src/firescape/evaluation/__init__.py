"""Evaluation: run strategies on levels for many seeds, write per-episode rows, summarise them."""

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
