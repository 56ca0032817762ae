"""A learning curve on the selection seeds as a Markdown table: survival and global health per level.

Reads ``firescape run`` CSVs (one per evaluated checkpoint, plus one holding the scripted
baselines) and prints one row per strategy and checkpoint, the levels as columns and their mean::

    python scripts/stage1_table.py docs/measured/stage1/*.csv
    python scripts/stage1_table.py docs/measured/stage1/*.csv --plot docs/measured/stage1_curves.png
    python scripts/stage1_table.py --tensorboard runs/stage1/rlr-o-scratch-s0 [--every 50000]

``--plot`` also draws the curves: mean survival and global health over L1-L5 against env steps, one
line per run, the scripted strategies as horizontal lines.

The second form prints a run's training scalars (survival and global health of the training
episodes, the critic's explained variance, steps per second) at about every ``--every`` env steps.
A learned strategy is named by its checkpoint file (``RUN_step-N.pt``); rows are ordered by run and
env steps, the scripted strategies first.
"""

from __future__ import annotations

import argparse
import csv
import re
from collections import defaultdict
from pathlib import Path

LEVELS = ("L1", "L2", "L3", "L4", "L5")


def label(strategy: str) -> tuple[str, int]:
    """(run, env steps) of a checkpoint path, (name, -1) of a scripted strategy."""
    match = re.search(r"([^/]+)_step-(\d+)\.pt$", strategy)
    if match:
        return match.group(1), int(match.group(2))
    return Path(strategy).name, -1


Cells = dict[tuple[str, int], dict[str, list[tuple[float, float]]]]


def read_cells(paths: list[str]) -> Cells:
    """(survival, global health) of every episode, by (run or strategy, env steps) and level."""
    cells: Cells = defaultdict(lambda: defaultdict(list))
    for path in paths:
        with open(path, newline="", encoding="utf-8") as f:
            for row in csv.DictReader(f):
                key = label(row["strategy"])
                cells[key][row["level"]].append((float(row["survival_rate"]), float(row["global_health"])))
    return cells


def level_means(by_level: dict[str, list[tuple[float, float]]]) -> tuple[float, float] | None:
    """Mean over L1-L5 of each level's mean survival (%) and global health; None if a level is missing."""
    if not all(by_level.get(lv) for lv in LEVELS):
        return None
    survival = [100 * sum(s for s, _ in by_level[lv]) / len(by_level[lv]) for lv in LEVELS]
    health = [sum(h for _, h in by_level[lv]) / len(by_level[lv]) for lv in LEVELS]
    return sum(survival) / len(LEVELS), sum(health) / len(LEVELS)


def plot(cells: Cells, out: str) -> None:
    """The learning curves on the selection seeds, the scripted strategies as horizontal lines."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FuncFormatter

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    runs = sorted({k[0] for k in cells if k[1] >= 0})
    for panel, (ax, name) in enumerate(
        zip(axes, ("mean survival over L1-L5 (%)", "mean global health"), strict=True)
    ):
        for i, (strategy, _) in enumerate(sorted(k for k in cells if k[1] < 0)):
            means = level_means(cells[(strategy, -1)])
            if means is not None:
                ax.axhline(means[panel], color="0.4", ls=("--", ":", "-.")[i % 3], lw=1, label=strategy)
        for run in runs:
            points = sorted((k[1], level_means(cells[k])) for k in cells if k[0] == run and k[1] >= 0)
            points = [(x, m) for x, m in points if m is not None]
            ax.plot([x for x, _ in points], [m[panel] for _, m in points], marker="o", label=run)
        ax.xaxis.set_major_formatter(FuncFormatter(lambda x, _: f"{x / 1000:.0f}k"))
        ax.set_xlabel("env steps")
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("Learning on the selection seeds (20 episodes per level and checkpoint)")
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def main(paths: list[str], plot_to: str | None = None) -> None:
    cells = read_cells(paths)
    if plot_to:
        plot(cells, plot_to)
    scripted = sorted(k for k in cells if k[1] < 0)
    learned = sorted(k for k in cells if k[1] >= 0)
    print(
        "| strategy | env steps | survival L1 / L2 / L3 / L4 / L5 (%) | mean | global health mean "
        "| n per level |"
    )
    print("|---|---|---|---|---|---|")
    for key in scripted + learned:
        by_level = cells[key]
        seen = [lv for lv in LEVELS if by_level[lv]]
        survival = [100 * sum(s for s, _ in by_level[lv]) / len(by_level[lv]) for lv in seen]
        health = [sum(h for _, h in by_level[lv]) / len(by_level[lv]) for lv in seen]
        if len(survival) != len(LEVELS):
            continue  # an evaluation still running
        n = min(len(by_level[lv]) for lv in LEVELS)
        steps = f"{key[1]:,}" if key[1] >= 0 else ""
        print(
            f"| {key[0]} | {steps} | {' / '.join(f'{s:.1f}' for s in survival)} | "
            f"{sum(survival) / len(survival):.1f} | {sum(health) / len(health):.2f} | {n} |"
        )


TRAINING_TAGS = (
    ("Evacuation/Survival Rate", "training survival (%)", 100.0),
    ("Evacuation/Global Health", "training global health", 1.0),
    ("Policy/Value Explained Variance", "value explained variance", 1.0),
    ("Environment/Steps per Second", "env steps/s", 1.0),
)


def training_table(run_dir: str, every: int) -> None:
    """The run's TensorBoard scalars nearest each multiple of ``every`` env steps."""
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    events = EventAccumulator(str(Path(run_dir) / "tensorboard"))
    events.Reload()
    series = {tag: events.Scalars(tag) for tag, _, _ in TRAINING_TAGS if tag in events.Tags()["scalars"]}
    last = max((s[-1].step for s in series.values() if s), default=0)
    print("| env steps | " + " | ".join(name for _, name, _ in TRAINING_TAGS) + " |")
    print("|---" * (len(TRAINING_TAGS) + 1) + "|")
    for mark in list(range(every, last + 1, every)) + ([last] if last % every else []):
        cells = []
        for tag, _, scale in TRAINING_TAGS:
            points = series.get(tag, [])
            near = min(points, key=lambda e: abs(e.step - mark)) if points else None
            cells.append(f"{near.value * scale:.2f}" if near is not None else "")
        print(f"| {mark:,} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", nargs="*", help="firescape run CSVs")
    parser.add_argument("--tensorboard", metavar="RUN_DIR", help="print a run's training scalars instead")
    parser.add_argument("--every", type=int, default=50000)
    parser.add_argument("--plot", metavar="PNG", help="also draw the curves into this file")
    args = parser.parse_args()
    if args.tensorboard:
        training_table(args.tensorboard, args.every)
    else:
        main(args.csv, args.plot)
