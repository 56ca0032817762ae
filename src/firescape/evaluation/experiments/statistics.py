"""Statistics of docs/design.md §5: means with standard errors, the one-way ANOVA of Experiment 2,
and the paired comparisons of the robustness experiment (t intervals, bootstrap, Wilcoxon)."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import stats


def mean_sem(values: Iterable[float]) -> tuple[float, float, int]:
    """Mean, standard error of the mean (ddof=1) and count of the finite values (NaN if none)."""
    a = np.asarray([v for v in values if v is not None and math.isfinite(v)], dtype=float)
    if len(a) == 0:
        return float("nan"), float("nan"), 0
    sem = float(stats.sem(a)) if len(a) > 1 else float("nan")
    return float(a.mean()), sem, len(a)


@dataclass(frozen=True)
class AnovaResult:
    """One one-way ANOVA: which level and metric, the F statistic, its p value and the group sizes."""

    level: str
    metric: str
    f_statistic: float
    p_value: float
    group_sizes: tuple[int, ...]
    strategies: tuple[str, ...]


def one_way_anova(groups: Sequence[Sequence[float]]) -> tuple[float, float]:
    """F and p of a one-way ANOVA across the groups (SciPy's f_oneway)."""
    clean = [np.asarray([v for v in g if math.isfinite(v)], dtype=float) for g in groups]
    if len(clean) < 2 or any(len(g) < 2 for g in clean):
        return float("nan"), float("nan")
    result = stats.f_oneway(*clean)
    return float(result.statistic), float(result.pvalue)


def anova_by_level(
    rows: Iterable[dict[str, Any]],
    metrics: Sequence[str],
    *,
    sample_per_strategy: int = 40,
    seed: int = 0,
) -> list[AnovaResult]:
    """Experiment 2's test: for every level, draw ``sample_per_strategy`` episodes of each strategy
    at random (seeded, without replacement) and run a one-way ANOVA across strategies per metric."""
    by_level: dict[str, dict[str, list[dict[str, Any]]]] = {}
    for row in rows:
        by_level.setdefault(str(row["level"]), {}).setdefault(str(row["strategy"]), []).append(row)
    rng = np.random.default_rng(seed)
    out = []
    for level in sorted(by_level):
        strategies = sorted(by_level[level])
        picked = {}
        for s in strategies:
            episodes = sorted(by_level[level][s], key=lambda r: int(r["seed"]))
            n = min(sample_per_strategy, len(episodes))
            idx = rng.choice(len(episodes), size=n, replace=False)
            picked[s] = [episodes[i] for i in sorted(idx)]
        for metric in metrics:
            groups = [[float(r[metric]) for r in picked[s]] for s in strategies]
            f, p = one_way_anova(groups)
            out.append(AnovaResult(level, metric, f, p, tuple(len(g) for g in groups), tuple(strategies)))
    return out


# --------------------------------------------------------------------------------------------------
# paired comparisons (the robustness experiment)


def mean_ci(values: Iterable[float], confidence: float = 0.95) -> tuple[float, float, int]:
    """Mean, half-width of its two-sided ``confidence`` interval (Student's t, ddof=1) and count of
    the finite values; the half-width is NaN with fewer than two values."""
    a = np.asarray([v for v in values if v is not None and math.isfinite(v)], dtype=float)
    if len(a) == 0:
        return float("nan"), float("nan"), 0
    if len(a) == 1:
        return float(a[0]), float("nan"), 1
    sem = float(stats.sem(a))
    half = float(stats.t.ppf(0.5 + confidence / 2.0, len(a) - 1)) * sem
    return float(a.mean()), half, len(a)


def paired(a: dict[int, float], b: dict[int, float]) -> tuple[list[int], np.ndarray, np.ndarray]:
    """The seeds both maps hold (sorted) and their values in ``a`` and ``b`` in that order."""
    seeds = sorted(set(a) & set(b))
    return seeds, np.array([a[s] for s in seeds], dtype=float), np.array([b[s] for s in seeds], dtype=float)


def bootstrap_ci(
    values: Sequence[float], *, samples: int = 10_000, seed: int = 0, confidence: float = 0.95
) -> tuple[float, float]:
    """The percentile bootstrap interval of the mean of ``values`` (``samples`` resamples with
    replacement, generator seeded with ``seed``); NaN with no values."""
    a = np.asarray(values, dtype=float)
    if len(a) == 0:
        return float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    means = a[rng.integers(len(a), size=(samples, len(a)))].mean(axis=1)
    tail = (1.0 - confidence) / 2.0
    lo, hi = np.quantile(means, [tail, 1.0 - tail])
    return float(lo), float(hi)


def wilcoxon_signed_rank(values: Sequence[float]) -> tuple[float, float]:
    """Statistic and two-sided p of the Wilcoxon signed-rank test that ``values`` (paired
    differences) are centred on zero (SciPy's ``wilcoxon``, zero differences dropped); NaN when no
    difference is non-zero."""
    a = np.asarray(values, dtype=float)
    a = a[np.isfinite(a)]
    if not np.any(a != 0):
        return float("nan"), float("nan")
    result = stats.wilcoxon(a, zero_method="wilcox", alternative="two-sided")
    return float(result.statistic), float(result.pvalue)
