"""Experiment 2 (§V-B-2, Fig. 6): strategies x levels, mean ± SEM, one-way ANOVA, bar charts, report.

``run_exp2(config, out_dir)`` writes into ``out_dir``: ``episodes.csv`` (one row per episode as it
finishes; a rerun resumes from it and never repeats or loses a row), ``aggregates.csv`` (mean, SEM
and n of the six metrics per strategy and level), ``anova.csv``, ``exp2_bars.png`` and ``report.md``,
plus ``config.yaml``, the resolved configuration.
"""

from __future__ import annotations

import dataclasses
import functools
import io
import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from firescape._atomic import write_bytes_atomic, write_text_atomic
from firescape._strict import load_dataclass
from firescape.building import default_building, load_building
from firescape.evaluation.experiments.files import (
    ExperimentConfigError,
    read_experiment_file,
    strategy_label,
    write_csv,
)
from firescape.evaluation.experiments.statistics import AnovaResult, anova_by_level, mean_sem
from firescape.evaluation.runner import METRICS, run_episodes

ANOVA_METRICS = ("survival_rate", "global_health", "remaining_health", "evacuation_time_s")
METRIC_TITLES = {
    "smoke_deaths": "Smoke deaths",
    "fire_deaths": "Fire deaths",
    "survival_rate": "Survival rate (%)",
    "evacuation_time_s": "Evacuation time (s)",
    "remaining_health": "Remaining health",
    "global_health": "Global health",
}
# The paper's figures, for the report (§V-B-2 text; Fig. 6 itself is a chart).
PAPER_NOTES = (
    "No robots at the hardest level: 46.7 % survival; ARLR 64.4 %, RLR 1.7 points lower.",
    "Average over levels vs Baseline: Greedy +8.4 points survival / +4.18 global health; "
    "RLR +13.5 / +8.07; ARLR +14.7 / +8.92.",
    "ANOVA (40 episodes per strategy) survival F: L1 11.56, L2 14.98, L3 23.55, L4 25.24, L5 36.71; "
    "global health F: 23.79, 20.28, 24.67, 42.74, 35.48 (all p < .001).",
)


def linear_twins(rows: list[dict[str, Any]], metrics: tuple[str, ...]) -> dict[str, tuple[str, float, float]]:
    """The metrics that are an exact linear function of an earlier one over these rows,
    ``{twin: (metric, slope, intercept)}``: their ANOVA would repeat that metric's test.

    Remaining health and evacuation time are such a pair in this world: an evacuated person's health
    falls only by smoke, at a constant rate, for as long as they are inside (fire kills on contact),
    so an episode's mean remaining health is ``initial - rate x`` its mean evacuation time.
    """
    twins: dict[str, tuple[str, float, float]] = {}
    for j, b in enumerate(metrics):
        for a in metrics[:j]:
            if a in twins:
                continue
            pairs = [(float(r[a]), float(r[b])) for r in rows]
            pairs = [(x, y) for x, y in pairs if np.isfinite(x) and np.isfinite(y)]
            xs, ys = np.array([p[0] for p in pairs]), np.array([p[1] for p in pairs])
            if len(pairs) < 3 or np.ptp(xs) == 0 or np.ptp(ys) == 0:
                continue
            slope, intercept = np.polyfit(xs, ys, 1)
            if np.max(np.abs(ys - (slope * xs + intercept))) <= 1e-6 * (1.0 + np.max(np.abs(ys))):
                twins[b] = (a, float(slope), float(intercept))
                break
    return twins


@dataclass(frozen=True)
class Exp2Config:
    """Experiment 2's settings (``configs/experiments/exp2.yaml``)."""

    strategies: tuple[str, ...] = ("none", "greedy", "planner")
    levels: tuple[str, ...] = ("L1", "L2", "L3", "L4", "L5")
    episodes: int = 200
    seed: int = 0
    anova_sample: int = 40
    anova_seed: int = 0
    workers: int = 2
    building: str | None = None
    population: int | None = None
    metrics: tuple[str, ...] = field(default=ANOVA_METRICS)
    backend: str = "local"  # or "ray"
    address: str | None = None  # a Ray cluster address (Ray's conventions); None: a local Ray

    def to_dict(self) -> dict[str, Any]:
        d = dataclasses.asdict(self)
        return {k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}


def load_exp2_config(path: str | os.PathLike[str], **overrides: Any) -> Exp2Config:
    """Read an experiment file strictly (yaml.safe_load); ``overrides`` (not None) win over it."""
    return exp2_config_from_dict(read_experiment_file(path, "exp2", overrides), where=str(path))


def exp2_config_from_dict(data: dict[str, Any], *, where: str = "exp2 config") -> Exp2Config:

    def checked(key: str, value: Any) -> Any:
        if key in ("strategies", "levels", "metrics"):
            if isinstance(value, str):
                value = [value]
            if (
                not isinstance(value, (list, tuple))
                or not value
                or not all(isinstance(v, str) for v in value)
            ):
                raise ExperimentConfigError(f"{where}: key '{key}': expected a non-empty list of names")
            value = tuple(value)
            if key == "metrics":
                bad = [m for m in value if m not in METRICS]
                if bad:
                    raise ExperimentConfigError(
                        f"{where}: key 'metrics': unknown {bad}; expected some of {METRICS}"
                    )
        elif key in ("episodes", "seed", "anova_sample", "anova_seed", "workers", "population"):
            if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < 0):
                raise ExperimentConfigError(
                    f"{where}: key '{key}': expected a non-negative integer, got {value!r}"
                )
            if key in ("episodes", "anova_sample", "workers") and value == 0:
                raise ExperimentConfigError(f"{where}: key '{key}': expected >= 1")
        elif key == "building" and value is not None and not isinstance(value, str):
            raise ExperimentConfigError(f"{where}: key 'building': expected a file path")
        elif key == "backend" and value not in ("local", "ray"):
            raise ExperimentConfigError(f"{where}: key 'backend': expected 'local' or 'ray', got {value!r}")
        elif key == "address" and value is not None and not isinstance(value, str):
            raise ExperimentConfigError(f"{where}: key 'address': expected a Ray address string")
        return value

    convert = {f.name: functools.partial(checked, f.name) for f in dataclasses.fields(Exp2Config)}
    return load_dataclass(Exp2Config, data, where=where, error=ExperimentConfigError, convert=convert)


def _write_atomic(path: Path, text: str) -> None:
    write_text_atomic(path, text)


def aggregate(
    rows: list[dict[str, Any]], strategies: tuple[str, ...], levels: list[str]
) -> list[dict[str, Any]]:
    """Mean, SEM and n of the six metrics per (strategy, level), survival in percent."""
    out = []
    for s in strategies:
        for level in levels:
            cell = [r for r in rows if r["strategy"] == s and r["level"] == level]
            entry: dict[str, Any] = {"strategy": s, "level": level, "n": len(cell)}
            for m in METRICS:
                scale = 100.0 if m == "survival_rate" else 1.0
                mean, sem, n = mean_sem(float(r[m]) * scale for r in cell)
                entry[f"{m}_mean"], entry[f"{m}_sem"], entry[f"{m}_n"] = mean, sem, n
            out.append(entry)
    return out


def run_exp2(config: Exp2Config, out_dir: str | os.PathLike[str], *, progress: bool = True) -> dict[str, Any]:
    """Run (or resume) Experiment 2 and write its outputs; returns the aggregates and ANOVA results."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    _write_atomic(
        out / "config.yaml", yaml.safe_dump({"experiment": "exp2", **config.to_dict()}, sort_keys=False)
    )
    building = load_building(config.building) if config.building else default_building()
    seeds = range(config.seed, config.seed + config.episodes)
    started = time.perf_counter()
    rows = run_episodes(
        building,
        list(config.strategies),
        list(config.levels),
        seeds,
        population=config.population,
        csv_path=out / "episodes.csv",
        resume=True,
        progress=progress,
        workers=config.workers,
    )
    wall_s = time.perf_counter() - started
    levels = sorted({r["level"] for r in rows}, key=lambda name: (list(config.levels) + [name]).index(name))
    table = aggregate(rows, config.strategies, levels)
    twins = linear_twins(rows, config.metrics)
    tested = tuple(m for m in config.metrics if m not in twins)
    anova = anova_by_level(rows, tested, sample_per_strategy=config.anova_sample, seed=config.anova_seed)
    write_csv(out / "aggregates.csv", table)
    write_csv(out / "anova.csv", [dataclasses.asdict(a) for a in anova])
    plot = out / "exp2_bars.png"
    bar_charts(table, config.strategies, levels, plot)
    _write_atomic(out / "report.md", report(config, table, anova, wall_s, building.name, levels, twins))
    return {
        "aggregates": table,
        "anova": anova,
        "rows": rows,
        "wall_s": wall_s,
        "plot": plot,
        "twins": twins,
    }


def bars_title(table: list[dict[str, Any]], strategies: tuple[str, ...], levels: list[str]) -> str:
    """The bar charts' title: the strategies and levels that were run and the episodes per bar."""
    sizes = sorted({int(e["n"]) for e in table})
    n_text = f"n = {sizes[0]}" if len(sizes) == 1 else f"n = {sizes[0]}-{sizes[-1]}"
    names = ", ".join(strategy_label(s) for s in strategies)
    return f"Experiment 2: {names} on {', '.join(levels)} (mean ± SEM, {n_text} episodes per bar)"


def bar_charts(
    table: list[dict[str, Any]], strategies: tuple[str, ...], levels: list[str], path: Path
) -> None:
    """Fig. 6: one panel per metric, bars per level and strategy with SEM error bars."""
    import matplotlib  # here: the backend is chosen before pyplot loads, and only plots need it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 3, figsize=(15, 8), constrained_layout=True)
    width = 0.8 / max(1, len(strategies))
    x = np.arange(len(levels))
    for ax, metric in zip(axes.ravel(), METRICS, strict=True):
        for k, s in enumerate(strategies):
            cells = [next(e for e in table if e["strategy"] == s and e["level"] == lv) for lv in levels]
            means = [c[f"{metric}_mean"] for c in cells]
            sems = [0.0 if not np.isfinite(c[f"{metric}_sem"]) else c[f"{metric}_sem"] for c in cells]
            offset = (k - (len(strategies) - 1) / 2) * width
            ax.bar(x + offset, means, width, yerr=sems, capsize=2, label=strategy_label(s))
        ax.set_xticks(x, levels)
        ax.set_title(METRIC_TITLES[metric])
        ax.grid(axis="y", alpha=0.3)
    axes[0, 0].legend()
    fig.suptitle(bars_title(table, strategies, levels))
    image = io.BytesIO()
    fig.savefig(image, format="png", dpi=110)
    plt.close(fig)
    write_bytes_atomic(path, image.getvalue())


def report(
    config: Exp2Config,
    table: list[dict[str, Any]],
    anova: list[AnovaResult],
    wall_s: float,
    building_name: str,
    levels: list[str] | None = None,
    twins: dict[str, tuple[str, float, float]] | None = None,
) -> str:
    """A readable Markdown report of the experiment (strategies named by ``strategy_label``)."""
    levels = list(config.levels) if levels is None else levels
    twins = twins or {}
    label = strategy_label
    lines = [
        "# Experiment 2",
        "",
        f"Building: {building_name}. Strategies: {', '.join(label(s) for s in config.strategies)}. "
        f"Levels: {', '.join(levels)}. "
        f"{config.episodes} episodes per cell (seeds {config.seed}..{config.seed + config.episodes - 1}). "
        f"Wall time of this run: {wall_s:.0f} s with {config.workers} worker(s).",
        "",
        "## Mean ± SEM",
        "",
        "| strategy | level | n | " + " | ".join(METRIC_TITLES[m] for m in METRICS) + " |",
        "|---|---|---|" + "---|" * len(METRICS),
    ]
    for e in table:
        cells = [f"{e[f'{m}_mean']:.2f} ± {e[f'{m}_sem']:.2f}" for m in METRICS]
        lines.append(f"| {label(e['strategy'])} | {e['level']} | {e['n']} | " + " | ".join(cells) + " |")
    base = [e for e in table if e["strategy"] == config.strategies[0]]
    if len(config.strategies) > 1:
        lines += ["", f"## Differences from `{label(config.strategies[0])}` (averaged over levels)", ""]
        for s in config.strategies[1:]:
            mine = [e for e in table if e["strategy"] == s]
            d_surv = sum(
                m["survival_rate_mean"] - b["survival_rate_mean"] for m, b in zip(mine, base, strict=True)
            )
            d_gh = sum(
                m["global_health_mean"] - b["global_health_mean"] for m, b in zip(mine, base, strict=True)
            )
            n = max(1, len(mine))
            lines.append(f"- {label(s)}: survival {d_surv / n:+.1f} points, global health {d_gh / n:+.2f}")
    sizes = sorted({size for a in anova for size in a.group_sizes})
    if not sizes:
        drawn = "no episodes"
    elif len(sizes) == 1:
        drawn = f"{sizes[0]} random episodes per strategy and level"
    else:
        drawn = f"{sizes[0]}-{sizes[-1]} random episodes per strategy and level"
    if sizes and sizes[-1] < config.anova_sample:
        drawn += f"; the configured sample is {config.anova_sample}, but only {config.episodes} were run"
    lines += [
        "",
        f"## One-way ANOVA ({drawn})",
        "",
        "| level | metric | n per strategy | F | p |",
        "|---|---|---|---|---|",
    ]
    for a in anova:
        n_text = "/".join(str(g) for g in a.group_sizes)
        lines.append(f"| {a.level} | {a.metric} | {n_text} | {a.f_statistic:.2f} | {a.p_value:.3g} |")
    for twin, (of, slope, intercept) in twins.items():
        lines += [
            "",
            f"{METRIC_TITLES[twin]} has no test of its own: in every episode here it equals "
            f"{intercept:.4g} {'+' if slope >= 0 else '-'} {abs(slope):.4g} x {METRIC_TITLES[of].lower()} "
            "(an evacuated person's health falls only by smoke, at a constant rate, while inside), so its "
            f"ANOVA is that of {METRIC_TITLES[of].lower()}, the same finding.",
        ]
    lines += ["", "## The paper's figures", ""] + [f"- {note}" for note in PAPER_NOTES]
    lines += ["", "![bar charts](exp2_bars.png)", ""]
    return "\n".join(lines)
