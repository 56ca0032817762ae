"""Experiment 1 (§V-B-2 a, Fig. 5): does the evacuation efficiency E (eq. 12) track the outcomes?

``run_exp1(config, out_dir)`` plays random-fire episodes of one strategy (``episodes.csv``, resumable),
scores each with E from the constants (a file, or calibrated first and saved as ``constants.yaml``),
splits the episodes into difficulty bands by quantiles of h (ours: the paper's HA axes are fixed
difficulty values) and, for each band and E threshold, reports the survival rate and global health
(mean, n) of the episodes with E >= threshold: ``fig5.csv``, ``exp1.png`` (one panel per threshold,
bars per band), ``report.md`` and ``config.yaml``.
"""

from __future__ import annotations

import dataclasses
import functools
import io
import math
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from firescape._atomic import write_bytes_atomic, write_text_atomic
from firescape._strict import load_dataclass
from firescape.building import default_building, load_building
from firescape.evaluation.experiments.efficiency import (
    ConstantsError,
    EfficiencyConstants,
    calibrate,
    load_constants,
    save_constants,
)
from firescape.evaluation.experiments.exp2 import ExperimentConfigError, _write_csv, read_experiment_file
from firescape.evaluation.experiments.statistics import mean_sem
from firescape.evaluation.runner import run_episodes

PAPER_NOTES = (
    "E >= 1.4: survival about 85-96 % and global health 57.39-66.72 at every difficulty.",
    "E >= 1.0 at the hardest band (HA4.5K): survival about 58.8 %, global health 43.11 (the lowest).",
    "Survival and global health fall as difficulty rises and rise with E at fixed difficulty.",
)


@dataclass(frozen=True)
class Exp1Config:
    """Experiment 1's settings (``configs/experiments/exp1.yaml``)."""

    strategy: str = "greedy"
    level: str = "random"
    episodes: int = 1000
    seed: int = 0
    workers: int = 2
    building: str | None = None
    population: int | None = None
    constants: str | None = None  # a constants file; None: calibrate (or reuse out/constants.yaml)
    calibration_episodes: int = 100
    calibration_seed: int = 100000
    candidates: int = 6
    bands: int = 5
    thresholds: tuple[float, ...] = (1.0, 1.1, 1.2, 1.3, 1.4)
    reward: str = "optimized"

    def to_dict(self) -> dict[str, Any]:
        d = dataclasses.asdict(self)
        return {k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}


def load_exp1_config(path: str | os.PathLike[str], **overrides: Any) -> Exp1Config:
    """Read an experiment file strictly (yaml.safe_load); ``overrides`` (not None) win over it."""
    return exp1_config_from_dict(read_experiment_file(path, "exp1", overrides), where=str(path))


def exp1_config_from_dict(data: dict[str, Any], *, where: str = "exp1 config") -> Exp1Config:
    def checked(key: str, value: Any) -> Any:
        if key in ("strategy", "level"):
            if not isinstance(value, str) or not value:
                raise ExperimentConfigError(f"{where}: key '{key}': expected a name")
        elif key in ("building", "constants"):
            if value is not None and not isinstance(value, str):
                raise ExperimentConfigError(f"{where}: key '{key}': expected a file path")
        elif key == "reward":
            if value not in ("optimized", "basic"):
                raise ExperimentConfigError(f"{where}: key 'reward': expected 'optimized' or 'basic'")
        elif key == "thresholds":
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                value = [value]
            if (
                not isinstance(value, (list, tuple))
                or not value
                or not all(
                    isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
                    for v in value
                )
            ):
                raise ExperimentConfigError(
                    f"{where}: key 'thresholds': expected a non-empty list of numbers"
                )
            value = tuple(float(v) for v in value)
        else:  # integers
            if value is None and key == "population":
                return value
            if isinstance(value, bool) or not isinstance(value, int) or value < 0:
                raise ExperimentConfigError(
                    f"{where}: key '{key}': expected a non-negative integer, got {value!r}"
                )
            least = {
                "episodes": 1,
                "workers": 1,
                "candidates": 1,
                "bands": 1,
                "calibration_episodes": 4,
                "population": 1,
            }.get(key, 0)
            if value < least:
                raise ExperimentConfigError(f"{where}: key '{key}': expected >= {least}")
        return value

    convert = {f.name: functools.partial(checked, f.name) for f in dataclasses.fields(Exp1Config)}
    return load_dataclass(Exp1Config, data, where=where, error=ExperimentConfigError, convert=convert)


def difficulty_bands(h: np.ndarray, bands: int) -> tuple[np.ndarray, np.ndarray]:
    """Band index (0 = easiest) of each episode by quantiles of h, and the band edges."""
    edges = np.quantile(h, np.linspace(0.0, 1.0, bands + 1))
    index = np.clip(np.searchsorted(edges, h, side="right") - 1, 0, bands - 1)
    return index, edges


def fig5_table(
    rows: list[dict[str, Any]], E: np.ndarray, bands: int, thresholds: tuple[float, ...]
) -> tuple[list[dict[str, Any]], np.ndarray]:
    """Per band and threshold: n and mean ± SEM of survival (%) and global health where E >= t."""
    h = np.array([float(r["difficulty"]) for r in rows])
    band, edges = difficulty_bands(h, bands)
    table = []
    for b in range(bands):
        for t in thresholds:
            pick = [r for r, bb, e in zip(rows, band, E, strict=True) if bb == b and e >= t]
            entry: dict[str, Any] = {
                "band": b + 1,
                "h_low": float(edges[b]),
                "h_high": float(edges[b + 1]),
                "threshold": t,
                "n": len(pick),
                "n_band": int((band == b).sum()),
            }
            for m, scale in (("survival_rate", 100.0), ("global_health", 1.0)):
                mean, sem, _ = mean_sem(float(r[m]) * scale for r in pick)
                entry[f"{m}_mean"], entry[f"{m}_sem"] = mean, sem
            table.append(entry)
    return table, edges


def _constants(config: Exp1Config, out: Path, building: Any, progress: bool) -> EfficiencyConstants:
    if config.constants:
        return load_constants(config.constants)
    saved = out / "constants.yaml"
    if saved.exists():  # a rerun scores with the constants of the first run
        return load_constants(saved)
    constants = calibrate(
        building,
        config.strategy,
        episodes=config.calibration_episodes,
        seed=config.calibration_seed,
        level=config.level,
        candidates=config.candidates,
        population=config.population,
        workers=config.workers,
        progress=progress,
        reward=config.reward,
    )
    save_constants(constants, saved)
    return constants


def run_exp1(config: Exp1Config, out_dir: str | os.PathLike[str], *, progress: bool = True) -> dict[str, Any]:
    """Run (or resume) Experiment 1 and write its outputs; returns the table and constants."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    write_text_atomic(
        out / "config.yaml", yaml.safe_dump({"experiment": "exp1", **config.to_dict()}, sort_keys=False)
    )
    building = load_building(config.building) if config.building else default_building()
    started = time.perf_counter()
    try:
        constants = _constants(config, out, building, progress)
    except ConstantsError as e:
        raise ExperimentConfigError(str(e)) from None
    rows = run_episodes(
        building,
        config.strategy,
        config.level,
        range(config.seed, config.seed + config.episodes),
        population=config.population,
        csv_path=out / "episodes.csv",
        resume=True,
        progress=progress,
        workers=config.workers,
        reward=config.reward,
    )
    wall_s = time.perf_counter() - started
    R = np.array([float(r["group_return"]) for r in rows])
    h = np.array([float(r["difficulty"]) for r in rows])
    E = np.asarray(constants.evaluate(R, h), dtype=float)
    table, edges = fig5_table(rows, E, config.bands, config.thresholds)
    _write_csv(out / "fig5.csv", table)
    plot = out / "exp1.png"
    bar_charts(table, config, plot)
    trends = rising(table, config)
    write_text_atomic(out / "report.md", report(config, table, constants, E, trends, wall_s, building.name))
    return {
        "table": table,
        "constants": constants,
        "E": E,
        "rows": rows,
        "trends": trends,
        "wall_s": wall_s,
        "plot": plot,
    }


def rising(table: list[dict[str, Any]], config: Exp1Config) -> dict[int, dict[str, bool | None]]:
    """Per band: whether survival and global health do not fall as the threshold rises (over the
    thresholds with episodes; None with fewer than two)."""
    out: dict[int, dict[str, bool | None]] = {}
    for b in range(1, config.bands + 1):
        cells = [e for e in table if e["band"] == b and e["n"] > 0]
        out[b] = {}
        for m in ("survival_rate", "global_health"):
            values = [e[f"{m}_mean"] for e in cells]
            pairs = zip(values, values[1:], strict=False)
            out[b][m] = None if len(values) < 2 else all(y >= x - 1e-9 for x, y in pairs)
    return out


def bar_charts(table: list[dict[str, Any]], config: Exp1Config, path: Path) -> None:
    """Fig. 5: one column of panels per threshold (survival on top, global health below), a bar per band."""
    import matplotlib  # here: the backend is chosen before pyplot loads, and only plots need it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = len(config.thresholds)
    fig, axes = plt.subplots(2, n, figsize=(3.2 * n, 6.5), constrained_layout=True, squeeze=False)
    x = np.arange(config.bands)
    for j, t in enumerate(config.thresholds):
        cells = [next(e for e in table if e["band"] == b + 1 and e["threshold"] == t) for b in x]
        panels = (("survival_rate", "Survival (%)"), ("global_health", "Global health"))
        for i, (m, title) in enumerate(panels):
            ax = axes[i, j]
            means = [0.0 if not np.isfinite(c[f"{m}_mean"]) else c[f"{m}_mean"] for c in cells]
            sems = [0.0 if not np.isfinite(c[f"{m}_sem"]) else c[f"{m}_sem"] for c in cells]
            ax.bar(x, means, yerr=sems, capsize=2, color="tab:blue" if i == 0 else "tab:green")
            for xi, c, mv in zip(x, cells, means, strict=True):
                ax.text(xi, mv, f"n={c['n']}", ha="center", va="bottom", fontsize=7)
            ax.set_xticks(
                x,
                [f"{c['h_low'] / 1000:.1f}-{c['h_high'] / 1000:.1f}K" for c in cells],
                rotation=45,
                fontsize=7,
            )
            ax.set_title(f"E >= {t:g}: {title}", fontsize=9)
            ax.grid(axis="y", alpha=0.3)
    fig.suptitle(f"Experiment 1: {config.strategy}, outcomes by difficulty band (h) and E threshold")
    image = io.BytesIO()
    fig.savefig(image, format="png", dpi=100)
    plt.close(fig)
    write_bytes_atomic(path, image.getvalue())


def _cell(e: dict[str, Any], m: str) -> str:
    mean, sem = e[f"{m}_mean"], e[f"{m}_sem"]
    if not math.isfinite(mean):
        return "n/a"
    return f"{mean:.2f}" + (f" ± {sem:.2f}" if math.isfinite(sem) else "")


def _yes_no(flag: bool | None) -> str:
    return "n/a" if flag is None else ("yes" if flag else "no")


def report(
    config: Exp1Config,
    table: list[dict[str, Any]],
    constants: EfficiencyConstants,
    E: np.ndarray,
    trends: dict[int, dict[str, bool | None]],
    wall_s: float,
    building_name: str,
) -> str:
    """A readable Markdown report of the experiment."""
    lines = [
        "# Experiment 1",
        "",
        f"Building: {building_name}. Strategy: {config.strategy}. Fire: {config.level}. "
        f"{config.episodes} episodes (seeds {config.seed}..{config.seed + config.episodes - 1}). "
        f"Wall time of this run: {wall_s:.0f} s with {config.workers} worker(s).",
        "",
        f"E per episode: min {np.min(E):.3f}, median {np.median(E):.3f}, max {np.max(E):.3f}. "
        f"Difficulty bands: {config.bands} quantile bands of h (ours).",
        "",
        "## Constants of eq. 12",
        "",
        "```",
        constants.describe(),
        "```",
        "",
        "## Survival (%) and global health of the episodes with E >= threshold (mean ± SEM, n)",
        "",
        "| band | h | E >= | n | survival (%) | global health |",
        "|---|---|---|---|---|---|",
    ]
    for e in table:
        lines.append(
            f"| {e['band']} | {e['h_low']:.0f}-{e['h_high']:.0f} | {e['threshold']:g} | {e['n']} | "
            f"{_cell(e, 'survival_rate')} | {_cell(e, 'global_health')} |"
        )
    lines += [
        "",
        "## Do survival and global health rise with E within each band?",
        "",
        "| band | survival rises | global health rises |",
        "|---|---|---|",
    ]
    for b, t in trends.items():
        lines.append(f"| {b} | {_yes_no(t['survival_rate'])} | {_yes_no(t['global_health'])} |")
    flags = [v for t in trends.values() for v in t.values() if v is not None]
    verdict = (
        "not enough episodes per band to tell"
        if not flags
        else f"{sum(flags)} of {len(flags)} band-metric series never fall as the E threshold rises"
    )
    lines += ["", f"Summary: {verdict}.", "", "## The paper's figures", ""]
    lines += [f"- {note}" for note in PAPER_NOTES]
    lines += ["", "![Fig. 5](exp1.png)", ""]
    return "\n".join(lines)
