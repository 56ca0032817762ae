"""What the experiments share about their files: the experiment file's reader and its error, the
CSV writer of their tables, and how a report names a strategy.

Experiment 1 (:mod:`.exp1`), Experiment 2 (:mod:`.exp2`), the reward comparison (:mod:`.rewards`)
and the robustness experiment (:mod:`.robustness`) read their settings with
:func:`read_experiment_file` and write their tables with :func:`write_csv` (atomically: a reader
never sees half a table).
"""

from __future__ import annotations

import csv
import io
import os
from pathlib import Path
from typing import Any

from firescape._atomic import write_text_atomic
from firescape._yaml import read_yaml
from firescape.policies import make_strategy
from firescape.policies.shipped import is_shipped_name

__all__ = ["ExperimentConfigError", "check_strategies", "read_experiment_file", "strategy_label", "write_csv"]


class ExperimentConfigError(ValueError):
    """A malformed experiment file; the message names the file and key."""


def read_experiment_file(
    path: str | os.PathLike[str], name: str, overrides: dict[str, Any]
) -> dict[str, Any]:
    """The settings of experiment file ``path`` (yaml.safe_load), which must say ``experiment: name``,
    with the ``overrides`` that are not None on top."""
    path = Path(path)
    data = read_yaml(path, ExperimentConfigError) or {}
    if not isinstance(data, dict) or data.get("experiment") != name:
        raise ExperimentConfigError(f"{path}: expected a mapping with 'experiment: {name}'")
    data = {k: v for k, v in data.items() if k != "experiment"}
    data.update({k: v for k, v in overrides.items() if v is not None})
    return data


def write_csv(path: Path, rows: list[dict[str, Any]]) -> None:
    """The rows as a CSV file (header from the first row's keys; tuples written as lists), atomically."""
    buffer = io.StringIO()
    if rows:
        writer = csv.DictWriter(buffer, fieldnames=list(rows[0]), lineterminator="\n")
        writer.writeheader()
        for r in rows:
            writer.writerow({k: (list(v) if isinstance(v, tuple) else v) for k, v in r.items()})
    write_text_atomic(path, buffer.getvalue())


def check_strategies(names: tuple[str, ...] | list[str], key: str, where: str) -> None:
    """Every strategy of ``names`` can be played (a known name, a shipped policy that is in this release,
    a readable policy file): an ExperimentConfigError naming ``where`` and ``key`` otherwise, before
    any episode is played."""
    for name in names:
        try:
            make_strategy(name)
        except (ValueError, OSError) as exc:
            raise ExperimentConfigError(f"{where}: key '{key}': {exc}") from None


def strategy_label(name: str) -> str:
    """How reports name a strategy: a scripted one or a shipped policy (``rlr-b``, ``rlr-o-clone``) by
    its name, a learned one given by path by its run id
    (``results/ID/policy.pt``, a run folder ``results/ID``), its run id and checkpoint
    (``ID step-N``) or its file's stem, never by a path of the machine that ran it."""
    if name in ("none", "greedy", "planner") or is_shipped_name(name):
        return name
    path = Path(name)
    if path.parent.name == "checkpoints" and path.parent.parent.name:
        return f"{path.parent.parent.name} {path.stem}"
    if path.name == "policy.pt" and path.parent.name:
        return path.parent.name
    if path.suffix:
        return path.stem
    return path.name or name
