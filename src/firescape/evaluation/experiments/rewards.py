"""The reward-function comparison (§V-A, Fig. 4): RLR-B, RLR-O, ARLR-B, ARLR-O, N training runs each.

``run_rewards(config, out_dir)`` trains every method ``runs`` times (seeds seed, seed + 1, ...) into
``out_dir/runs/<method>-seed<k>/``, reads each run's robot TensorBoard scalars (``SCALARS``, the
ones present, from ``tensorboard/``) with TensorBoard's ``EventAccumulator``, puts the runs of a
method on a common step grid (every logged step of its runs inside the range that all of them cover;
each curve linearly interpolated there) and writes into ``out_dir``:

- ``curves.csv``: the aligned curves, one row per (method, seed, scalar, step) with its value;
- ``mean_curves.csv``: per (method, scalar, step) the mean across runs, its SEM (ddof=1) and n;
- ``summary.csv``: per (method, scalar) the final mean ± SEM (at the last common step) and the best
  mean reached (the maximum of the mean curve) with its step;
- ``rewards.png`` / ``rewards.svg``: Fig. 4, the mean group cumulative reward of each method with
  standard-error bands; ``scalars.png`` / ``scalars.svg``: one such panel per scalar found;
- ``report.md`` (the paper's statement beside ours) and ``config.yaml`` (the resolved settings).

A rerun continues an interrupted experiment: a run whose folder holds ``policy.pt`` (written by the
trainer when it finishes) is not retrained, a run whose folder exists but has no ``policy.pt`` is
resumed (``resume=True``), the others are trained from scratch. The trainer is injectable
(``trainer=``); by default it is ``firescape.rl.trainer.train``, imported when first needed.
"""

from __future__ import annotations

import csv
import dataclasses
import functools
import io
import math
import os
import re
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from scipy import stats

from firescape._atomic import write_bytes_atomic, write_text_atomic
from firescape._strict import load_dataclass
from firescape.evaluation.experiments.files import ExperimentConfigError, read_experiment_file
from firescape.rl.scalars import read_scalars as _read_scalars
from firescape.rl.trainer import train

GROUP_REWARD = "Environment/Group Cumulative Reward"
SCALARS = (
    GROUP_REWARD,
    "Environment/Cumulative Reward",
    "Evacuation/Survival Rate",
    "Evacuation/Global Health",
)
# how well the critics follow their targets (ML-Agents' names), plotted with a run's curves
CRITIC_SCALARS = ("Policy/Value Explained Variance", "Policy/Baseline Explained Variance")
DEFAULT_METHODS = {
    "RLR-B": "configs/train/rlr_basic.yaml",
    "RLR-O": "configs/train/rlr_optimized.yaml",
    "ARLR-B": "configs/train/arlr_basic.yaml",
    "ARLR-O": "configs/train/arlr_optimized.yaml",
}
# The paper's statement (§V-A, Fig. 4), per method, for the report.
PAPER_BEST = {
    "RLR-B": "about 6000 (nearly identical to RLR-O)",
    "RLR-O": "about 6000 (nearly identical to RLR-B)",
    "ARLR-B": "not stated (below ARLR-O)",
    "ARLR-O": "over 10000 on average, the highest, reached fastest",
}
PAPER_NOTES = (
    "ARLR-O reaches higher rewards at a faster rate, the highest over 10000 (on average over 5 runs).",
    "RLR-O and RLR-B reach nearly identical maximum rewards of about 6000.",
    "Error bands: standard error of the mean over the 5 runs of each method.",
)
POLICY_FILE = "policy.pt"
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.+-]*$")
_PROJECT_ROOT = Path(__file__).resolve().parents[4]  # the checkout (src layout), for configs/train/...

Trainer = Callable[..., Any]


@dataclass(frozen=True)
class RewardsConfig:
    """The reward comparison's settings (``configs/experiments/rewards.yaml``)."""

    methods: dict[str, str] = field(default_factory=lambda: dict(DEFAULT_METHODS))
    runs: int = 5
    seed: int = 0
    max_steps: int | None = None  # per run; None: the training config's own
    num_envs: int | None = None  # None: the training config's own
    summary_freq: int | None = None  # steps between logged points; None: the training config's own

    def to_dict(self) -> dict[str, Any]:
        return {
            "methods": dict(self.methods),
            "runs": self.runs,
            "seed": self.seed,
            "max_steps": self.max_steps,
            "num_envs": self.num_envs,
            "summary_freq": self.summary_freq,
        }

    def select(self, names: Sequence[str]) -> RewardsConfig:
        """The same settings with only the methods ``names`` (in that order)."""
        unknown = [n for n in names if n not in self.methods]
        if unknown:
            raise ExperimentConfigError(
                f"unknown method {unknown[0]!r}; the configured methods are {', '.join(self.methods)}"
            )
        return dataclasses.replace(self, methods={n: self.methods[n] for n in dict.fromkeys(names)})

    @property
    def seeds(self) -> range:
        return range(self.seed, self.seed + self.runs)


def load_rewards_config(path: str | os.PathLike[str], **overrides: Any) -> RewardsConfig:
    """Read an experiment file strictly (yaml.safe_load); ``overrides`` (not None) win over it."""
    return rewards_config_from_dict(read_experiment_file(path, "rewards", overrides), where=str(path))


def rewards_config_from_dict(data: dict[str, Any], *, where: str = "rewards config") -> RewardsConfig:
    """Check every key and value; an unknown key or a bad value raises ExperimentConfigError."""

    def checked(key: str, value: Any) -> Any:
        if key == "methods":
            if not isinstance(value, dict) or not value:
                raise ExperimentConfigError(
                    f"{where}: key 'methods': expected a mapping of method names to training config files"
                )
            for name, config_path in value.items():
                if not isinstance(name, str) or not _NAME.match(name):
                    raise ExperimentConfigError(
                        f"{where}: key 'methods': bad method name {name!r} (letters, digits, _ . + -)"
                    )
                if not isinstance(config_path, str) or not config_path:
                    raise ExperimentConfigError(
                        f"{where}: key 'methods': method {name!r}: expected a training config file path"
                    )
            value = dict(value)
        else:  # integers
            least = 0 if key == "seed" else 1
            if value is None and key in ("max_steps", "num_envs", "summary_freq"):
                return value
            if isinstance(value, bool) or not isinstance(value, int) or value < least:
                raise ExperimentConfigError(
                    f"{where}: key '{key}': expected an integer >= {least}, got {value!r}"
                )
        return value

    convert = {f.name: functools.partial(checked, f.name) for f in dataclasses.fields(RewardsConfig)}
    return load_dataclass(RewardsConfig, data, where=where, error=ExperimentConfigError, convert=convert)


def _default_trainer() -> Trainer:
    return train


def resolve_train_config(path: str) -> Path:
    """A training config path as given if it exists (absolute or relative to the working directory),
    else relative to the project checkout (``configs/train/...`` from anywhere)."""
    p = Path(path)
    if p.is_absolute() or p.exists():
        return p
    in_project = _PROJECT_ROOT / p
    return in_project if in_project.exists() else p


def run_dir_for(out_dir: str | os.PathLike[str], method: str, seed: int) -> Path:
    return Path(out_dir) / "runs" / f"{method}-seed{seed}"


def run_state(run_dir: Path) -> str:
    """'finished' (policy.pt written), 'unfinished' (the folder holds something else) or 'new'."""
    if (run_dir / POLICY_FILE).is_file():
        return "finished"
    if run_dir.is_dir() and any(run_dir.iterdir()):
        return "unfinished"
    return "new"


def train_runs(
    config: RewardsConfig,
    out_dir: str | os.PathLike[str],
    *,
    trainer: Trainer | None = None,
    progress: bool = True,
) -> list[dict[str, Any]]:
    """Train (or resume) every (method, seed) run that has not finished; returns one record per run
    with ``method``, ``seed``, ``run_dir`` and ``state`` (what was found: new, unfinished, finished)."""
    records = []
    for method, config_path in config.methods.items():
        for seed in config.seeds:
            run_dir = run_dir_for(out_dir, method, seed)
            state = run_state(run_dir)
            records.append({"method": method, "seed": seed, "run_dir": run_dir, "state": state})
            if state == "finished":
                if progress:
                    print(f"{method} seed {seed}: finished earlier, kept", file=sys.stderr)
                continue
            train_config = resolve_train_config(config_path)
            if not train_config.is_file():
                raise ExperimentConfigError(f"method {method!r}: training config {config_path!r} not found")
            if trainer is None:
                trainer = _default_trainer()
            if progress:
                verb = "resuming" if state == "unfinished" else "training"
                print(f"{method} seed {seed}: {verb} into {run_dir}", file=sys.stderr, flush=True)
            run_dir.parent.mkdir(parents=True, exist_ok=True)
            extra = {} if config.summary_freq is None else {"summary_freq": config.summary_freq}
            returned = trainer(
                train_config,
                run_dir,
                seed=seed,
                max_steps=config.max_steps,
                num_envs=config.num_envs,
                resume=state == "unfinished",
                **extra,
            )
            if returned is not None and Path(returned) != run_dir:
                records[-1]["run_dir"] = Path(returned)
    return records


def read_scalars(run_dir: str | os.PathLike[str], tags: Iterable[str] = SCALARS) -> dict[str, np.ndarray]:
    """:func:`firescape.rl.scalars.read_scalars`, by default of the scalars this experiment compares."""
    return _read_scalars(run_dir, tags)


def align_curves(curves: Sequence[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """The common grid of some runs' curves (each a (2, n) steps/values array) and the curves on it,
    shape (runs, len(grid)): every logged step of the runs inside the range that all runs cover, each
    curve linearly interpolated there. An empty grid if the ranges do not overlap."""
    curves = [c for c in curves if c.shape[1] > 0]
    if not curves:
        return np.zeros(0), np.zeros((0, 0))
    lo = max(float(c[0, 0]) for c in curves)
    hi = min(float(c[0, -1]) for c in curves)
    steps = np.unique(np.concatenate([c[0] for c in curves]))
    grid = steps[(steps >= lo) & (steps <= hi)]
    return grid, np.vstack([np.interp(grid, c[0], c[1]) for c in curves])


def mean_sem_curve(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Mean across runs (axis 0) and the standard error of the mean (SciPy, ddof=1; NaN with one run),
    as ``statistics.mean_sem`` computes for single values."""
    values = np.asarray(values, dtype=float)
    mean = values.mean(axis=0)
    if values.shape[0] < 2:
        return mean, np.full_like(mean, np.nan)
    return mean, np.asarray(stats.sem(values, axis=0, ddof=1), dtype=float)


def collect(records: Sequence[dict[str, Any]], methods: Sequence[str]) -> dict[str, dict[str, Any]]:
    """Per scalar and method: the seeds, the common grid, the aligned curves, mean and SEM."""
    by_run = {(r["method"], r["seed"]): read_scalars(r["run_dir"]) for r in records}
    out: dict[str, dict[str, Any]] = {}
    for tag in SCALARS:
        for method in methods:
            runs = [(seed, s[tag]) for (m, seed), s in sorted(by_run.items()) if m == method and tag in s]
            if not runs:
                continue
            grid, values = align_curves([c for _, c in runs])
            if len(grid) == 0:
                continue
            mean, sem = mean_sem_curve(values)
            out.setdefault(tag, {})[method] = {
                "seeds": [seed for seed, _ in runs],
                "grid": grid,
                "values": values,
                "mean": mean,
                "sem": sem,
            }
    return out


def summarise_curves(curves: dict[str, dict[str, Any]]) -> list[dict[str, Any]]:
    """Per scalar and method: runs, last common step, final mean ± SEM, best mean and its step."""
    table = []
    for tag, methods in curves.items():
        for method, c in methods.items():
            best = int(np.argmax(c["mean"]))
            table.append(
                {
                    "scalar": tag,
                    "method": method,
                    "runs": len(c["seeds"]),
                    "final_step": int(c["grid"][-1]),
                    "final_mean": float(c["mean"][-1]),
                    "final_sem": float(c["sem"][-1]),
                    "best_mean": float(c["mean"][best]),
                    "best_sem": float(c["sem"][best]),
                    "best_step": int(c["grid"][best]),
                }
            )
    return table


def run_rewards(
    config: RewardsConfig,
    out_dir: str | os.PathLike[str],
    *,
    trainer: Trainer | None = None,
    progress: bool = True,
) -> dict[str, Any]:
    """Run (or continue) the reward comparison and write its outputs; returns the curves and table."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    write_text_atomic(
        out / "config.yaml", yaml.safe_dump({"experiment": "rewards", **config.to_dict()}, sort_keys=False)
    )
    started = time.perf_counter()
    records = train_runs(config, out, trainer=trainer, progress=progress)
    wall_s = time.perf_counter() - started
    methods = list(config.methods)
    curves = collect(records, methods)
    table = summarise_curves(curves)
    _write_rows(
        out / "curves.csv",
        ["method", "seed", "scalar", "step", "value"],
        (
            (method, seed, tag, int(step), repr(float(v)))
            for tag, per in curves.items()
            for method, c in per.items()
            for seed, row in zip(c["seeds"], c["values"], strict=True)
            for step, v in zip(c["grid"], row, strict=True)
        ),
    )
    _write_rows(
        out / "mean_curves.csv",
        ["method", "scalar", "step", "mean", "sem", "n"],
        (
            (method, tag, int(step), repr(float(m)), repr(float(s)), len(c["seeds"]))
            for tag, per in curves.items()
            for method, c in per.items()
            for step, m, s in zip(c["grid"], c["mean"], c["sem"], strict=True)
        ),
    )
    _write_rows(out / "summary.csv", list(_SUMMARY_FIELDS), ([e[k] for k in _SUMMARY_FIELDS] for e in table))
    plots = []
    if GROUP_REWARD in curves:
        plots += plot_curves(
            {GROUP_REWARD: curves[GROUP_REWARD]},
            methods,
            out / "rewards",
            title="Reward comparison (Fig. 4): mean group cumulative reward ± SEM",
        )
    if curves:
        plots += plot_curves(curves, methods, out / "scalars", title="Training scalars: mean ± SEM over runs")
    write_text_atomic(out / "report.md", report(config, records, table, wall_s))
    return {"records": records, "curves": curves, "table": table, "wall_s": wall_s, "plots": plots}


_SUMMARY_FIELDS = (
    "scalar",
    "method",
    "runs",
    "final_step",
    "final_mean",
    "final_sem",
    "best_mean",
    "best_sem",
    "best_step",
)


def _write_rows(path: Path, header: list[str], rows: Iterable[Iterable[Any]]) -> None:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    write_text_atomic(path, buffer.getvalue())


def plot_curves(
    curves: dict[str, dict[str, Any]], methods: Sequence[str], stem: Path, *, title: str
) -> list[Path]:
    """One panel per scalar: each method's mean curve with a mean ± SEM band; ``stem``.png and .svg."""
    import matplotlib  # here: the backend is chosen before pyplot loads, and only plots need it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tags = list(curves)
    cols = min(2, len(tags))
    rows = math.ceil(len(tags) / cols)
    fig, axes = plt.subplots(
        rows, cols, figsize=(7.5 * cols, 4.8 * rows), squeeze=False, constrained_layout=True
    )
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, tag in zip(axes.ravel(), tags, strict=False):
        for k, method in enumerate(methods):
            c = curves[tag].get(method)
            if c is None:
                continue
            colour = colours[k % len(colours)]
            # a run logged at one or two steps gets markers: a single point draws no line
            marker = "o" if len(c["grid"]) <= 2 else None
            label = f"{method} (n={len(c['seeds'])})"
            ax.plot(c["grid"], c["mean"], color=colour, label=label, marker=marker)
            sem = np.nan_to_num(c["sem"], nan=0.0)
            if len(c["grid"]) > 1:
                ax.fill_between(c["grid"], c["mean"] - sem, c["mean"] + sem, color=colour, alpha=0.25, lw=0)
            else:
                ax.errorbar(c["grid"], c["mean"], yerr=sem, color=colour, capsize=3)
        ax.set_title(tag)
        ax.set_xlabel("training step")
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:  # a tag no method logged has no lines
            ax.legend(fontsize=8)
    for ax in axes.ravel()[len(tags) :]:
        ax.set_visible(False)
    fig.suptitle(title)
    paths = []
    for fmt in ("png", "svg"):
        image = io.BytesIO()
        fig.savefig(image, format=fmt, dpi=110)
        paths.append(write_bytes_atomic(stem.with_suffix(f".{fmt}"), image.getvalue()))
    plt.close(fig)
    return paths


def plot_runs(run_dirs: Sequence[str | os.PathLike[str]], stem: str | os.PathLike[str]) -> list[Path]:
    """Training curves of some runs (one line per run, its folder name as label) from their TensorBoard
    scalars, one panel per scalar, as ``stem``.png and .svg; raises ValueError if no run logged any."""
    curves: dict[str, dict[str, Any]] = {}
    names = []
    for run_dir in run_dirs:
        name = Path(run_dir).name
        names.append(name)
        for tag, (steps, values) in read_scalars(run_dir, SCALARS + CRITIC_SCALARS).items():
            curves.setdefault(tag, {})[name] = {
                "grid": steps,
                "mean": values,
                "sem": np.full_like(values, np.nan),
                "seeds": [0],
            }
    if not curves:
        raise ValueError(
            f"no training scalars in {', '.join(str(r) for r in run_dirs)} (tensorboard/ folder)"
        )
    tags = [t for t in SCALARS + CRITIC_SCALARS if t in curves]
    ordered = {t: curves[t] for t in tags}
    return plot_curves(ordered, names, Path(stem), title="training curves")


def _pm(mean: float, sem: float) -> str:
    """Mean ± SEM with one decimal, or three for values below 1 in size (survival rates)."""
    digits = 3 if abs(mean) < 1.0 else 1
    return f"{mean:.{digits}f}" + (f" ± {sem:.{digits}f}" if math.isfinite(sem) else "")


def report(
    config: RewardsConfig, records: Sequence[dict[str, Any]], table: Sequence[dict[str, Any]], wall_s: float
) -> str:
    """A readable Markdown report: the runs, the final and best means, the paper's statement beside ours."""
    kept = sum(r["state"] == "finished" for r in records)
    steps = "the training configs' own" if config.max_steps is None else f"{config.max_steps}"
    lines = [
        "# Reward-function comparison (Fig. 4)",
        "",
        f"Methods: {', '.join(f'{m} (`{p}`)' for m, p in config.methods.items())}. "
        f"{config.runs} training runs each (seeds {config.seed}..{config.seed + config.runs - 1}), "
        f"max steps per run: {steps}"
        + ("" if config.num_envs is None else f", {config.num_envs} environments")
        + f". {kept} of {len(records)} runs had finished before this invocation; "
        f"training time of this invocation: {wall_s:.0f} s.",
        "",
        "Curves: each run's TensorBoard scalar interpolated onto the steps that all runs of the method "
        "cover; bands and ± are the standard error of the mean across runs (ddof=1).",
        "",
    ]
    group = {e["method"]: e for e in table if e["scalar"] == GROUP_REWARD}
    lines += [
        f"## `{GROUP_REWARD}`: the paper's statement beside ours",
        "",
        "| method | paper: maximum (average over runs) | ours: best mean (step) "
        "| ours: final mean ± SEM (step) | runs |",
        "|---|---|---|---|---|",
    ]
    for method in config.methods:
        e = group.get(method)
        ours = (
            ("no data", "no data", "0")
            if e is None
            else (
                f"{_pm(e['best_mean'], e['best_sem'])} ({e['best_step']})",
                f"{_pm(e['final_mean'], e['final_sem'])} ({e['final_step']})",
                str(e["runs"]),
            )
        )
        paper = PAPER_BEST.get(method, "not in the paper")
        lines.append(f"| {method} | {paper} | " + " | ".join(ours) + " |")
    if not group:
        lines += [
            "",
            f"No run logged `{GROUP_REWARD}` yet (a run shorter than its training config's "
            "summary_freq logs no scalars).",
        ]
    if group:
        ranking = sorted(group, key=lambda m: group[m]["best_mean"], reverse=True)
        lines += ["", f"Ours, by best mean: {' > '.join(ranking)}."]
        if "ARLR-O" in group and len(group) > 1:
            verdict = "agrees" if ranking[0] == "ARLR-O" else "does not agree"
            lines.append(f"The paper's claim that ARLR-O reaches the highest reward {verdict} with ours.")
        if "RLR-O" in group and "RLR-B" in group:
            a, b = group["RLR-O"]["best_mean"], group["RLR-B"]["best_mean"]
            ratio = abs(a - b) / max(abs(a), abs(b), 1e-12)
            lines.append(
                f"RLR-O vs RLR-B best means: {a:.1f} vs {b:.1f} (differ by {100 * ratio:.0f} %; "
                "the paper: nearly identical)."
            )
        lines.append(
            "Absolute values depend on the reward weights and episode length of our simulator, so compare "
            "the ordering and ratios rather than the paper's numbers."
        )
    others = [e for e in table if e["scalar"] != GROUP_REWARD]
    if others:
        lines += [
            "",
            "## Other scalars",
            "",
            "| scalar | method | runs | best mean (step) | final mean ± SEM (step) |",
            "|---|---|---|---|---|",
        ]
        for e in others:
            lines.append(
                f"| {e['scalar']} | {e['method']} | {e['runs']} | {_pm(e['best_mean'], e['best_sem'])} "
                f"({e['best_step']}) | {_pm(e['final_mean'], e['final_sem'])} ({e['final_step']}) |"
            )
    lines += ["", "## The paper's figures", ""] + [f"- {note}" for note in PAPER_NOTES]
    if group:
        lines += ["", "![Fig. 4](rewards.png)", ""]
    lines += [
        "",
        "Outputs: `curves.csv`, `mean_curves.csv`, `summary.csv`, `rewards.png`/`.svg`, "
        "`scalars.png`/`.svg`, `runs/<method>-seed<k>/`.",
        "",
    ]
    return "\n".join(lines)
