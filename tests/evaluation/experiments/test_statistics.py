"""Means, standard errors, ANOVA and the difficulty h (docs/design.md §5)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats

from firescape.evaluation.experiments.statistics import anova_by_level, mean_sem, one_way_anova
from firescape.sim.fire import difficulty


def test_difficulty_matches_the_papers_worked_example() -> None:
    # two sources on floor 1, three on floor 2, three on floor 3 (0-based floors here)
    floors = [0, 0, 1, 1, 1, 2, 2, 2]
    for c in (0, 1, 137, 2500):
        assert difficulty(floors, c) == pytest.approx((2 / 1.5 + 3 / 5.5 + 3 / 9.5) * c)


def test_mean_sem_equals_scipy_and_skips_missing_values() -> None:
    data = [3.0, 4.5, 1.25, 9.0, 2.0, float("nan")]
    mean, sem, n = mean_sem(data)
    clean = np.array(data[:-1])
    assert n == 5
    assert mean == pytest.approx(clean.mean())
    assert sem == pytest.approx(stats.sem(clean))
    assert sem == pytest.approx(clean.std(ddof=1) / math.sqrt(5))
    assert math.isnan(mean_sem([])[0]) and mean_sem([2.0])[2] == 1


def test_one_way_anova_equals_the_textbook_f_statistic() -> None:
    groups = [[1.0, 2.0, 3.0, 4.0], [2.0, 4.0, 6.0, 8.0, 5.0], [7.0, 8.0, 9.0]]
    f, p = one_way_anova(groups)
    ref = stats.f_oneway(*groups)
    assert f == pytest.approx(ref.statistic) and p == pytest.approx(ref.pvalue)
    allv = np.concatenate([np.array(g) for g in groups])
    grand = allv.mean()
    ss_between = sum(len(g) * (np.mean(g) - grand) ** 2 for g in groups)
    ss_within = sum(((np.array(g) - np.mean(g)) ** 2).sum() for g in groups)
    k, n = len(groups), len(allv)
    assert f == pytest.approx((ss_between / (k - 1)) / (ss_within / (n - k)))


def _rows(level: str, strategy: str, n: int, shift: float) -> list[dict]:
    rng = np.random.default_rng(hash((level, strategy)) % 2**32)
    return [
        {
            "seed": s,
            "level": level,
            "strategy": strategy,
            "survival_rate": float(rng.normal(0.5 + shift, 0.1)),
        }
        for s in range(n)
    ]


def test_anova_by_level_draws_the_sample_per_strategy_and_is_seeded() -> None:
    rows = (
        _rows("L1", "none", 60, 0.0)
        + _rows("L1", "greedy", 60, 0.2)
        + _rows("L2", "none", 30, 0.0)
        + _rows("L2", "greedy", 30, 0.0)
    )
    first = anova_by_level(rows, ["survival_rate"], sample_per_strategy=40, seed=3)
    again = anova_by_level(rows, ["survival_rate"], sample_per_strategy=40, seed=3)
    other = anova_by_level(rows, ["survival_rate"], sample_per_strategy=40, seed=4)
    assert first == again and first != other
    by_level = {a.level: a for a in first}
    assert by_level["L1"].group_sizes == (40, 40) and by_level["L2"].group_sizes == (30, 30)
    assert by_level["L1"].p_value < 1e-6  # a 0.2 shift with sd 0.1 is unmistakable
    assert by_level["L1"].strategies == ("greedy", "none")
