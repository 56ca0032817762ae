"""Experiment 1 (§V-B-2 a, Fig. 5): does the evacuation efficiency E (eq. 12) track the outcomes?

The paper: "one thousand test iterations under five predefined difficulty conditions", with
difficulty indicators that vary (unlike Experiment 2's pinned spread); survival and global health
averaged by difficulty axis (HA 2.5K ... 4.5K, "the data selection on both sides of the difficulty
axis") and by E (E >= 1.0 ... E >= 1.4).

``run_exp1(config, out_dir)`` plays every strategy on every level with the spread drawn from each
episode's seed (``L1:drawn`` ... ``L5:drawn``) for the table seeds (``episodes.csv``, one file for all
strategies, resumable), scores every episode with ONE set of eq. 12 constants for all strategies
(a file, or fitted first on the selection seeds: ``calibration_episodes.csv`` and ``constants.yaml``,
both kept and reused by a rerun), and writes

- ``fig5.csv``: per strategy (and ``all``, the strategies pooled), difficulty axis (``h``, the
  paper's eq. 11; ``h_120``, the fixed-horizon h), difficulty band and E threshold: n and mean ± SEM
  of survival (%) and global health of the band's episodes with E >= threshold;
- ``e_bands.csv``: per strategy (and ``all``) and band of E: the same;
- ``levels.csv``: per strategy and level: survival, global health, h, h_120 and E (mean ± SEM);
- ``within_bands.csv``: per strategy (and ``all``), axis and difficulty band: the band's episodes of
  each level and Spearman's rho of E with survival and with global health;
- ``scored.csv``: one short row per episode with its E (small enough to commit);
- ``exp1.png`` (Fig. 5: the strategies pooled, by HA band and E threshold, both difficulty axes),
  ``exp1_e_bands.png`` (by band of E, a line per strategy),
  ``report.md`` and ``config.yaml``.

The difficulty bands are the paper's fixed axes: HA2.5K is h in [2,250, 2,750), ..., HA4.5K is
[4,250, 4,750) (``difficulty_edges``, ours: the axis ± half its step), and two open bands below and
above them so that every episode is counted once.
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
    score_rows,
)
from firescape.evaluation.experiments.files import (
    ExperimentConfigError,
    check_strategies,
    read_experiment_file,
    strategy_label,
    write_csv,
)
from firescape.evaluation.experiments.statistics import mean_sem
from firescape.evaluation.runner import run_episodes
from firescape.seeds import SELECTION_SEEDS, TABLE_SEEDS

PAPER_NOTES = (
    "HA 2.5K -> 4.5K: survival falls in general and global health declines notably.",
    "E >= 1.2 at the hardest band (HA4.5K): survival about 82 %.",
    "E >= 1.4: survival about 85-96 % and global health 57.39-66.72 at every difficulty.",
    "E >= 1.0 at the hardest band (HA4.5K): survival about 58.8 %, global health 43.11 (the lowest).",
    "E >= 1.4 at HA2.5K: survival about 96 %, the highest of the data set.",
    "Survival and global health rise with E at fixed difficulty.",
)
# The difficulty axes of the axis names (the paper's h), the bands' metric names and their rows' keys.
AXES = {"h": "difficulty", "h_120": "difficulty_h_120"}
POOLED = "all"
DRAWN_LEVELS = ("L1:drawn", "L2:drawn", "L3:drawn", "L4:drawn", "L5:drawn")
# the learned rlr and arlr (from scratch) and the planner's clones rlr-o-clone and arlr-o-clone
STRATEGIES = ("none", "greedy", "planner", "rlr", "arlr", "rlr-o-clone", "arlr-o-clone")


@dataclass(frozen=True)
class Exp1Config:
    """Experiment 1's settings (``configs/experiments/exp1.yaml``)."""

    strategies: tuple[str, ...] = STRATEGIES
    levels: tuple[str, ...] = DRAWN_LEVELS
    episodes: int = 200  # per strategy and level
    seed: int = 0  # seeds seed .. seed + episodes - 1 (the table seeds)
    workers: int = 1
    building: str | None = None
    population: int | None = None
    constants: str | None = None  # a constants file; None: calibrate here (or reuse out/constants.yaml)
    calibration_strategies: tuple[str, ...] = STRATEGIES  # whose episodes fit k and beta, pooled
    calibration_episodes: int = 8  # per calibration strategy and level
    calibration_seed: int = SELECTION_SEEDS.start
    worst_case_strategy: str = "none"  # the robots of the GWC search for R_w (key point 1)
    worst_seeds: int = 5  # GWC seeds (from calibration_seed)
    best_seeds: int = 5  # spawns of R_b (eq. 14, from calibration_seed)
    candidates: int = 6  # GWC candidate cells per fire slot
    difficulty_edges: tuple[float, ...] = (2250.0, 2750.0, 3250.0, 3750.0, 4250.0, 4750.0)
    thresholds: tuple[float, ...] = (1.0, 1.1, 1.2, 1.3, 1.4)
    reward: str = "optimized"

    def to_dict(self) -> dict[str, Any]:
        d = dataclasses.asdict(self)
        return {k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}

    @property
    def seeds(self) -> range:
        return range(self.seed, self.seed + self.episodes)

    @property
    def calibration_seeds(self) -> range:
        """Every seed the calibration plays: its episodes, the GWC seeds and the R_b spawns."""
        n = max(self.calibration_episodes, self.worst_seeds, self.best_seeds)
        return range(self.calibration_seed, self.calibration_seed + n)


def load_exp1_config(path: str | os.PathLike[str], **overrides: Any) -> Exp1Config:
    """Read an experiment file strictly (yaml.safe_load); ``overrides`` (not None) win over it."""
    return exp1_config_from_dict(read_experiment_file(path, "exp1", overrides), where=str(path))


def _numbers(where: str, key: str, value: Any, *, increasing: bool) -> tuple[float, ...]:
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        value = [value]
    ok = (
        isinstance(value, (list, tuple))
        and bool(value)
        and all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in value)
    )
    if ok and increasing:
        ok = all(b > a for a, b in zip(value, value[1:], strict=False))
    if not ok:
        what = "an increasing list" if increasing else "a non-empty list"
        raise ExperimentConfigError(f"{where}: key '{key}': expected {what} of numbers, got {value!r}")
    return tuple(float(v) for v in value)


def exp1_config_from_dict(data: dict[str, Any], *, where: str = "exp1 config") -> Exp1Config:
    """Exp1Config from a mapping, strictly: an unknown key or a bad value is an error naming it;
    the calibration's seeds must lie in the selection range and apart from the experiment's."""

    def checked(key: str, value: Any) -> Any:
        if key in ("strategies", "levels", "calibration_strategies"):
            if isinstance(value, str):
                value = [value]
            if (
                not isinstance(value, (list, tuple))
                or not value
                or not all(isinstance(v, str) and v for v in value)
            ):
                raise ExperimentConfigError(f"{where}: key '{key}': expected a non-empty list of names")
            if len(set(value)) != len(value):
                raise ExperimentConfigError(f"{where}: key '{key}': a name is given twice in {value!r}")
            return tuple(value)
        if key == "worst_case_strategy":
            if not isinstance(value, str) or not value:
                raise ExperimentConfigError(f"{where}: key '{key}': expected a strategy name")
            return value
        if key in ("building", "constants"):
            if value is not None and not isinstance(value, str):
                raise ExperimentConfigError(f"{where}: key '{key}': expected a file path")
            return value
        if key == "reward":
            if value not in ("optimized", "basic"):
                raise ExperimentConfigError(f"{where}: key 'reward': expected 'optimized' or 'basic'")
            return value
        if key in ("thresholds", "difficulty_edges"):
            return _numbers(where, key, value, increasing=True)
        # integers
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
            "worst_seeds": 1,
            "best_seeds": 1,
            "calibration_episodes": 1,
            "population": 1,
        }.get(key, 0)
        if value < least:
            raise ExperimentConfigError(f"{where}: key '{key}': expected >= {least}, got {value}")
        return value

    convert = {f.name: functools.partial(checked, f.name) for f in dataclasses.fields(Exp1Config)}
    config = load_dataclass(Exp1Config, data, where=where, error=ExperimentConfigError, convert=convert)
    if config.constants is None:
        check_calibration_seeds(config, where)
    return config


def check_calibration_seeds(config: Exp1Config, where: str = "exp1 config") -> None:
    """The calibration plays only selection seeds (1,000,000-1,999,999), never a table seed (0-199)
    nor one of the experiment's own: an ExperimentConfigError naming the key otherwise."""
    cal, own = config.calibration_seeds, config.seeds
    if cal.start < SELECTION_SEEDS.start or cal.stop > SELECTION_SEEDS.stop:
        raise ExperimentConfigError(
            f"{where}: key 'calibration_seed': the calibration plays seeds {cal.start}..{cal.stop - 1}, "
            f"outside the selection seeds {SELECTION_SEEDS.start}..{SELECTION_SEEDS.stop - 1}"
        )
    for name, other in (("the table seeds", TABLE_SEEDS), ("the experiment's seeds", own)):
        if cal.start < other.stop and other.start < cal.stop:
            raise ExperimentConfigError(
                f"{where}: key 'calibration_seed': seeds {cal.start}..{cal.stop - 1} overlap {name} "
                f"{other.start}..{other.stop - 1}"
            )


# --------------------------------------------------------------------------------------------------
# the one calibration


def shared_constants(
    config: Exp1Config, out: Path, building: Any, *, progress: bool = False
) -> EfficiencyConstants:
    """The constants every strategy of the experiment is scored with: ``config.constants``, else
    ``out/constants.yaml`` of an earlier run, else fitted here (see :func:`fit_shared_constants`)."""
    if config.constants:
        return load_constants(config.constants)
    saved = out / "constants.yaml"
    if saved.exists():  # a rerun scores with the constants of the first run
        return load_constants(saved)
    constants = fit_shared_constants(config, out, building, progress=progress)
    save_constants(constants, saved)
    return constants


def fit_shared_constants(
    config: Exp1Config, out: Path, building: Any, *, progress: bool = False
) -> EfficiencyConstants:
    """One calibration of eq. 12 for all strategies, on the selection seeds only.

    k and β from the pooled episodes of ``calibration_strategies`` on the experiment's levels
    (``calibration_episodes`` seeds from ``calibration_seed`` each, kept in
    ``out/calibration_episodes.csv`` and resumed); R_w by the GWC search with the robots of
    ``worst_case_strategy`` (``none``: key point 1, "the agent's strategy incapable of influencing the
    environment"); R_b by eq. 14 (it has no robots)."""
    check_calibration_seeds(config)
    seeds = range(config.calibration_seed, config.calibration_seed + config.calibration_episodes)
    rows = run_episodes(
        building,
        list(config.calibration_strategies),
        list(config.levels),
        seeds,
        population=config.population,
        csv_path=out / "calibration_episodes.csv",
        resume=True,
        progress=progress,
        workers=config.workers,
        reward=config.reward,
    )
    constants = calibrate(
        building,
        config.worst_case_strategy,
        episodes=len(rows),
        seed=config.calibration_seed,
        candidates=config.candidates,
        worst_seeds=config.worst_seeds,
        best_seeds=config.best_seeds,
        reward=config.reward,
        population=config.population,
        workers=config.workers,
        rows=rows,
    )
    pooled = (
        f"{len(rows)} episodes pooled: {', '.join(strategy_label(s) for s in config.calibration_strategies)} "
        f"x {', '.join(config.levels)} x seeds {seeds.start}..{seeds.stop - 1} (selection seeds)"
    )
    how = dict(constants.how)
    how["k"] = how["k"].rsplit(" of ", 1)[0] + f" of the {pooled}"
    how["beta"] = f"median unnormalised E of the {pooled}, so E ~ 1 for a median episode (ours)"
    how["strategy"] = (
        f"one calibration for every strategy: R_w with {config.worst_case_strategy} robots, k and beta "
        f"from {', '.join(strategy_label(s) for s in config.calibration_strategies)}"
    )
    return dataclasses.replace(constants, how=how)


# --------------------------------------------------------------------------------------------------
# bands


def band_labels(edges: tuple[float, ...]) -> list[str]:
    """'<2.25K', 'HA2.5K', ..., 'HA4.5K', '>=4.75K' for the paper's edges: a band is named by its
    middle (the paper's difficulty axis), the open ends by their edge."""
    inner = [f"HA{(a + b) / 2000:g}K" for a, b in zip(edges, edges[1:], strict=False)]
    return [f"<{edges[0] / 1000:g}K", *inner, f">={edges[-1] / 1000:g}K"]


def band_index(values: np.ndarray, edges: tuple[float, ...]) -> np.ndarray:
    """0 below edges[0], i for edges[i-1] <= v < edges[i], len(edges) at or above the last edge."""
    return np.searchsorted(np.asarray(edges, dtype=float), np.asarray(values, dtype=float), side="right")


def e_band_labels(thresholds: tuple[float, ...]) -> list[str]:
    inner = [f"{a:g}-{b:g}" for a, b in zip(thresholds, thresholds[1:], strict=False)]
    return [f"E<{thresholds[0]:g}", *inner, f"E>={thresholds[-1]:g}"]


def _outcomes(rows: list[dict[str, Any]]) -> dict[str, Any]:
    entry: dict[str, Any] = {"n": len(rows)}
    for m, scale in (("survival_rate", 100.0), ("global_health", 1.0)):
        mean, sem, _ = mean_sem(float(r[m]) * scale for r in rows)
        entry[f"{m}_mean"], entry[f"{m}_sem"] = mean, sem
    return entry


def _groups(rows: list[dict[str, Any]], strategies: tuple[str, ...]) -> list[tuple[str, list[int]]]:
    """(name, row indices): the strategies pooled, then each strategy."""
    out = [(POOLED, list(range(len(rows))))]
    for s in strategies:
        out.append((s, [i for i, r in enumerate(rows) if r["strategy"] == s]))
    return out


def fig5_table(
    rows: list[dict[str, Any]],
    E: np.ndarray,
    strategies: tuple[str, ...],
    edges: tuple[float, ...],
    thresholds: tuple[float, ...],
) -> list[dict[str, Any]]:
    """Per group (all, each strategy), axis (h, h_120), band and threshold: n_band (the band's
    episodes), n and the outcomes of the band's episodes with E >= threshold."""
    labels = band_labels(edges)
    bounds = [-math.inf, *edges, math.inf]
    table = []
    for group, picked in _groups(rows, strategies):
        for axis, key in AXES.items():
            values = np.array([float(rows[i][key]) for i in picked])
            band = band_index(values, edges)
            for b, label in enumerate(labels):
                in_band = [picked[j] for j in np.nonzero(band == b)[0]]
                for t in thresholds:
                    chosen = [rows[i] for i in in_band if E[i] >= t]
                    table.append(
                        {
                            "strategy": group,
                            "axis": axis,
                            "band": label,
                            "h_low": bounds[b],
                            "h_high": bounds[b + 1],
                            "threshold": t,
                            "n_band": len(in_band),
                            **_outcomes(chosen),
                        }
                    )
    return table


def e_band_table(
    rows: list[dict[str, Any]], E: np.ndarray, strategies: tuple[str, ...], thresholds: tuple[float, ...]
) -> list[dict[str, Any]]:
    """Per group (all, each strategy) and band of E (below the first threshold, between two, above
    the last): n, the outcomes and the mean h and h_120 of its episodes."""
    labels = e_band_labels(thresholds)
    bounds = [-math.inf, *thresholds, math.inf]
    table = []
    for group, picked in _groups(rows, strategies):
        band = band_index(E[picked], thresholds)
        for b, label in enumerate(labels):
            chosen = [rows[picked[j]] for j in np.nonzero(band == b)[0]]
            entry = {"strategy": group, "e_band": label, "e_low": bounds[b], "e_high": bounds[b + 1]}
            entry.update(_outcomes(chosen))
            for axis, key in AXES.items():
                entry[f"{axis}_mean"] = mean_sem(float(r[key]) for r in chosen)[0]
            table.append(entry)
    return table


def level_table(
    rows: list[dict[str, Any]], E: np.ndarray, strategies: tuple[str, ...], levels: tuple[str, ...]
) -> list[dict[str, Any]]:
    """Per strategy and level: n and mean ± SEM of survival (%), global health, h, h_120 and E."""
    table = []
    for s in strategies:
        for level in levels:
            picked = [i for i, r in enumerate(rows) if r["strategy"] == s and r["level"] == level]
            entry: dict[str, Any] = {"strategy": s, "level": level, **_outcomes([rows[i] for i in picked])}
            for name, values in (
                ("h", [float(rows[i]["difficulty"]) for i in picked]),
                ("h_120", [float(rows[i]["difficulty_h_120"]) for i in picked]),
                ("E", [float(E[i]) for i in picked]),
            ):
                entry[f"{name}_mean"], entry[f"{name}_sem"], _ = mean_sem(values)
            table.append(entry)
    return table


def scored_rows(rows: list[dict[str, Any]], E: np.ndarray) -> list[dict[str, Any]]:
    """One short row per episode: what the tables are made of (E with the constants used)."""
    keep = (
        "seed",
        "strategy",
        "level",
        "survival_rate",
        "global_health",
        "smoke_deaths",
        "fire_deaths",
        "spread_fires",
        "difficulty",
        "spread_at_120_s",
        "difficulty_h_120",
        "group_return",
    )
    return [{**{k: r[k] for k in keep}, "E": float(e)} for r, e in zip(rows, E, strict=True)]


def within_band_table(
    rows: list[dict[str, Any]],
    E: np.ndarray,
    strategies: tuple[str, ...],
    edges: tuple[float, ...],
    levels: tuple[str, ...],
) -> list[dict[str, Any]]:
    """Per group (all, each strategy), axis and difficulty band: n, the episodes of each level, and
    Spearman's rank correlation of E with survival and with global health over the band's episodes
    (does E order the outcomes at fixed difficulty?; NaN with fewer than 3 or a constant column)."""
    from scipy.stats import spearmanr

    labels = band_labels(edges)
    table = []
    for group, picked in _groups(rows, strategies):
        for axis, key in AXES.items():
            band = band_index(np.array([float(rows[i][key]) for i in picked]), edges)
            for b, label in enumerate(labels):
                in_band = [picked[j] for j in np.nonzero(band == b)[0]]
                entry: dict[str, Any] = {"strategy": group, "axis": axis, "band": label, "n": len(in_band)}
                for level in levels:
                    entry[f"n_{level}"] = sum(1 for i in in_band if rows[i]["level"] == level)
                e = E[in_band]
                for m in ("survival_rate", "global_health"):
                    y = np.array([float(rows[i][m]) for i in in_band])
                    ok = np.isfinite(y) & np.isfinite(e)
                    rho = math.nan
                    if ok.sum() >= 3 and np.ptp(y[ok]) > 0 and np.ptp(e[ok]) > 0:
                        rho = float(spearmanr(e[ok], y[ok]).statistic)
                    entry[f"rho_E_{m}"] = rho
                table.append(entry)
    return table


def rising(table: list[dict[str, Any]], group: str = POOLED) -> dict[tuple[str, str], dict[str, bool | None]]:
    """Per (axis, band) of ``group``: whether survival and global health never fall as the E
    threshold rises (over the thresholds with episodes; None with fewer than two)."""
    out: dict[tuple[str, str], dict[str, bool | None]] = {}
    for e in table:
        if e["strategy"] != group:
            continue
        out.setdefault((e["axis"], e["band"]), {})
    for (axis, band), flags in out.items():
        cells = [e for e in table if e["strategy"] == group and e["axis"] == axis and e["band"] == band]
        cells = [e for e in cells if e["n"] > 0]
        for m in ("survival_rate", "global_health"):
            values = [e[f"{m}_mean"] for e in cells]
            pairs = zip(values, values[1:], strict=False)
            flags[m] = None if len(values) < 2 else all(y >= x - 1e-9 for x, y in pairs)
    return out


# --------------------------------------------------------------------------------------------------
# the run


def run_exp1(config: Exp1Config, out_dir: str | os.PathLike[str], *, progress: bool = True) -> dict[str, Any]:
    """Run (or resume) Experiment 1 and write its outputs; returns the tables, constants and E.

    Every strategy it will play (``strategies``, ``calibration_strategies``, ``worst_case_strategy``)
    is checked first: one that cannot be played (a shipped policy's name whose policy is not in this
    release) is an ExperimentConfigError before any episode."""
    out = Path(out_dir)
    check_strategies(config.strategies, "strategies", "exp1")
    if not config.constants and not (out / "constants.yaml").exists():  # it calibrates here
        check_strategies(config.calibration_strategies, "calibration_strategies", "exp1")
        check_strategies([config.worst_case_strategy], "worst_case_strategy", "exp1")
    out.mkdir(parents=True, exist_ok=True)
    write_text_atomic(
        out / "config.yaml", yaml.safe_dump({"experiment": "exp1", **config.to_dict()}, sort_keys=False)
    )
    building = load_building(config.building) if config.building else default_building()
    started = time.perf_counter()
    try:
        constants = shared_constants(config, out, building, progress=progress)
    except ConstantsError as e:
        raise ExperimentConfigError(str(e)) from None
    rows = run_episodes(
        building,
        list(config.strategies),
        list(config.levels),
        config.seeds,
        population=config.population,
        csv_path=out / "episodes.csv",
        resume=True,
        progress=progress,
        workers=config.workers,
        reward=config.reward,
    )
    wall_s = time.perf_counter() - started
    return write_outputs(config, out, rows, constants, building.name, wall_s)


def write_outputs(
    config: Exp1Config,
    out: Path,
    rows: list[dict[str, Any]],
    constants: EfficiencyConstants,
    building_name: str,
    wall_s: float,
) -> dict[str, Any]:
    """The tables, figure and report of ``rows`` (all scored with ``constants``) into ``out``."""
    E = score_rows(rows, constants)
    strategies = tuple(s for s in config.strategies if any(r["strategy"] == s for r in rows))
    fig5 = fig5_table(rows, E, strategies, config.difficulty_edges, config.thresholds)
    e_bands = e_band_table(rows, E, strategies, config.thresholds)
    levels = level_table(rows, E, strategies, config.levels)
    write_csv(out / "fig5.csv", fig5)
    write_csv(out / "e_bands.csv", e_bands)
    write_csv(out / "levels.csv", levels)
    write_csv(out / "scored.csv", scored_rows(rows, E))
    plot = out / "exp1.png"
    bar_charts(fig5, config, strategies, plot)
    e_band_chart(e_bands, config, strategies, out / "exp1_e_bands.png")
    within = within_band_table(rows, E, strategies, config.difficulty_edges, config.levels)
    write_csv(out / "within_bands.csv", within)
    trends = rising(fig5)
    text = report(config, rows, fig5, e_bands, levels, constants, E, trends, wall_s, building_name, within)
    write_text_atomic(out / "report.md", text)
    return {
        "fig5": fig5,
        "e_bands": e_bands,
        "levels": levels,
        "constants": constants,
        "E": E,
        "rows": rows,
        "trends": trends,
        "within": within,
        "wall_s": wall_s,
        "plot": plot,
    }


# --------------------------------------------------------------------------------------------------
# the figure and the report


def bar_charts(
    table: list[dict[str, Any]], config: Exp1Config, strategies: tuple[str, ...], path: Path
) -> None:
    """Fig. 5, the strategies pooled: one column per E threshold; rows: survival and global health by
    band of h (the paper's HA axis), then by band of h_120; a bar per band, labelled with its n."""
    import matplotlib  # here: the backend is chosen before pyplot loads, and only plots need it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = band_labels(config.difficulty_edges)
    n = len(config.thresholds)
    fig, axes = plt.subplots(4, n, figsize=(3.0 * n, 11.0), constrained_layout=True, squeeze=False)
    x = np.arange(len(labels))
    panels = [
        (axis, m, title)
        for axis in AXES
        for m, title in (("survival_rate", "survival (%)"), ("global_health", "global health"))
    ]
    for j, t in enumerate(config.thresholds):
        for i, (axis, m, title) in enumerate(panels):
            cells = [
                next(
                    e
                    for e in table
                    if e["strategy"] == POOLED
                    and e["axis"] == axis
                    and e["band"] == b
                    and e["threshold"] == t
                )
                for b in labels
            ]
            ax = axes[i, j]
            means = [0.0 if not math.isfinite(c[f"{m}_mean"]) else c[f"{m}_mean"] for c in cells]
            sems = [0.0 if not math.isfinite(c[f"{m}_sem"]) else c[f"{m}_sem"] for c in cells]
            ax.bar(x, means, yerr=sems, capsize=2, color="tab:blue" if m == "survival_rate" else "tab:green")
            for xi, c, mv in zip(x, cells, means, strict=True):
                ax.text(xi, mv, f"{c['n']}", ha="center", va="bottom", fontsize=6)
            ax.set_xticks(x, labels, rotation=45, fontsize=7)
            ax.set_ylim(0, 100 if m == "survival_rate" else 80)
            ax.set_title(f"E >= {t:g}: {title} by {axis}", fontsize=8)
            ax.grid(axis="y", alpha=0.3)
    fig.suptitle(
        f"Experiment 1: {', '.join(strategy_label(s) for s in strategies)} pooled on "
        f"{', '.join(config.levels)}; outcomes by difficulty band and E threshold (n above each bar)",
        fontsize=10,
    )
    image = io.BytesIO()
    fig.savefig(image, format="png", dpi=90)
    plt.close(fig)
    write_bytes_atomic(path, image.getvalue())


def e_band_chart(
    table: list[dict[str, Any]], config: Exp1Config, strategies: tuple[str, ...], path: Path
) -> None:
    """Survival and global health by band of E, a line per strategy and one for them pooled (n >= 5
    per point; fewer are left out)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = e_band_labels(config.thresholds)
    fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.2), constrained_layout=True)
    x = np.arange(len(labels))
    for ax, (m, title) in zip(
        axes, (("survival_rate", "survival (%)"), ("global_health", "global health")), strict=True
    ):
        for group in (POOLED, *strategies):
            cells = [next(e for e in table if e["strategy"] == group and e["e_band"] == b) for b in labels]
            y = np.array([c[f"{m}_mean"] if c["n"] >= 5 else np.nan for c in cells])
            style = {"color": "black", "linewidth": 2.5} if group == POOLED else {"linewidth": 1.2}
            ax.plot(x, y, marker="o", label=strategy_label(group), **style)
        ax.set_xticks(x, labels, fontsize=8)
        ax.set_xlabel("band of E")
        ax.set_title(f"{title} by band of E", fontsize=10)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"Experiment 1 on {', '.join(config.levels)} (points with n >= 5)", fontsize=10)
    image = io.BytesIO()
    fig.savefig(image, format="png", dpi=90)
    plt.close(fig)
    write_bytes_atomic(path, image.getvalue())


def _cell(e: dict[str, Any], m: str, digits: int = 1) -> str:
    mean, sem = e[f"{m}_mean"], e[f"{m}_sem"]
    if not math.isfinite(mean):
        return "n/a"
    return f"{mean:.{digits}f}" + (f" ± {sem:.{digits}f}" if math.isfinite(sem) else "")


def _yes_no(flag: bool | None) -> str:
    return "n/a" if flag is None else ("yes" if flag else "no")


def fig5_markdown(
    table: list[dict[str, Any]], config: Exp1Config, axis: str, group: str = POOLED
) -> list[str]:
    """A band x threshold table: survival (%) / global health (n) per cell."""
    labels = band_labels(config.difficulty_edges)
    head = "| band | n | " + " | ".join(f"E >= {t:g}" for t in config.thresholds) + " |"
    lines = [head, "|---|---|" + "---|" * len(config.thresholds)]
    for b in labels:
        cells = [e for e in table if e["strategy"] == group and e["axis"] == axis and e["band"] == b]
        text = [
            "–"
            if c["n"] == 0
            else f"{c['survival_rate_mean']:.1f} / {c['global_health_mean']:.1f} ({c['n']})"
            for c in cells
        ]
        lines.append(f"| {b} | {cells[0]['n_band']} | " + " | ".join(text) + " |")
    return lines


def report(
    config: Exp1Config,
    rows: list[dict[str, Any]],
    fig5: list[dict[str, Any]],
    e_bands: list[dict[str, Any]],
    levels: list[dict[str, Any]],
    constants: EfficiencyConstants,
    E: np.ndarray,
    trends: dict[tuple[str, str], dict[str, bool | None]],
    wall_s: float,
    building_name: str,
    within: list[dict[str, Any]] | None = None,
) -> str:
    """A readable Markdown report of the experiment."""
    strategies = [s for s in config.strategies if any(r["strategy"] == s for r in rows)]
    seeds = sorted({int(r["seed"]) for r in rows})
    lines = [
        "# Experiment 1",
        "",
        f"Building: {building_name}. Strategies: {', '.join(strategy_label(s) for s in strategies)}. "
        f"Levels: {', '.join(config.levels)} (the spread drawn from each episode's seed). "
        f"{len(rows)} episodes, seeds {seeds[0] if seeds else '-'}..{seeds[-1] if seeds else '-'} "
        f"({config.episodes} per strategy and level asked). Wall time of this run: {wall_s:.0f} s with "
        f"{config.workers} worker(s).",
        "",
        f"E per episode: min {np.min(E):.3f}, median {np.median(E):.3f}, max {np.max(E):.3f}."
        if len(E)
        else "No episodes.",
        "",
        "## The one calibration of eq. 12 (every strategy scored with it)",
        "",
        "```",
        constants.describe(),
        "```",
        "",
        "## Per strategy and level (mean ± SEM)",
        "",
        "| strategy | level | n | survival (%) | global health | h | h_120 | E |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for e in levels:
        lines.append(
            f"| {strategy_label(e['strategy'])} | {e['level']} | {e['n']} | {_cell(e, 'survival_rate')} | "
            f"{_cell(e, 'global_health')} | {_cell(e, 'h', 0)} | {_cell(e, 'h_120', 0)} | "
            f"{_cell(e, 'E', 3)} |"
        )
    for axis, what in (
        ("h", "h (eq. 11, the paper's HA axis)"),
        ("h_120", "h_120 (eq. 11 with C at 120 s of the fire alone)"),
    ):
        lines += [
            "",
            f"## By band of {what} and E threshold, the strategies pooled",
            "",
            "Each cell: survival (%) / global health (n) of the band's episodes with E >= the threshold; "
            "n: the band's episodes.",
            "",
            *fig5_markdown(fig5, config, axis),
        ]
    if within:
        lines += [
            "",
            "## Within each difficulty band: the levels it holds and how E ranks the outcomes",
            "",
            "Spearman's rho of E with survival and with global health over the band's episodes, "
            "the strategies pooled and each strategy alone.",
            "",
            "| strategy | axis | band | n | "
            + " | ".join(f"n {level}" for level in config.levels)
            + " | rho(E, survival) | rho(E, global health) |",
            "|---|---|---|---|" + "---|" * len(config.levels) + "---|---|",
        ]
        for e in within:
            if e["n"] == 0:
                continue
            counts = " | ".join(str(e[f"n_{level}"]) for level in config.levels)
            rho_s, rho_g = (
                "n/a" if not math.isfinite(e[k]) else f"{e[k]:+.2f}"
                for k in ("rho_E_survival_rate", "rho_E_global_health")
            )
            lines.append(
                f"| {strategy_label(e['strategy'])} | {e['axis']} | {e['band']} | {e['n']} | {counts} | "
                f"{rho_s} | {rho_g} |"
            )
    lines += [
        "",
        "## By band of E (mean ± SEM)",
        "",
        "| strategy | E band | n | survival (%) | global health | mean h | mean h_120 |",
        "|---|---|---|---|---|---|---|",
    ]
    for e in e_bands:
        lines.append(
            f"| {strategy_label(e['strategy'])} | {e['e_band']} | {e['n']} | {_cell(e, 'survival_rate')} | "
            f"{_cell(e, 'global_health')} | {e['h_mean']:.0f} | {e['h_120_mean']:.0f} |"
        )
    lines += [
        "",
        "## Do survival and global health rise with E within each band (the strategies pooled)?",
        "",
        "| axis | band | survival rises | global health rises |",
        "|---|---|---|---|",
    ]
    for (axis, band), t in trends.items():
        lines.append(f"| {axis} | {band} | {_yes_no(t['survival_rate'])} | {_yes_no(t['global_health'])} |")
    flags = [v for t in trends.values() for v in t.values() if v is not None]
    verdict = (
        "not enough episodes per band to tell"
        if not flags
        else f"{sum(flags)} of {len(flags)} band-metric series never fall as the E threshold rises"
    )
    lines += ["", f"Summary: {verdict}.", "", "## The paper's figures (§V-B-2 a)", ""]
    lines += [f"- {note}" for note in PAPER_NOTES]
    lines += ["", "![Fig. 5](exp1.png)", "", "![By band of E](exp1_e_bands.png)", ""]
    return "\n".join(lines)
