"""The markdown tables of docs/measured/results.md from an Experiment 2 episodes CSV.

    python scripts/exp2_tables.py results/exp2/episodes.csv

Per strategy and level: survival and global health (mean ± standard error), fire / smoke deaths, h
and h_120; then each strategy's survival gain over ``none`` per level and, paired by seed (each seed's
gain averaged over the levels), its mean ± standard error across seeds, for survival and global health.
"""

from __future__ import annotations

import argparse
import csv
import math
from collections import defaultdict


def _mean_se(xs: list[float]) -> tuple[float, float]:
    n = len(xs)
    m = sum(xs) / n
    if n < 2:
        return m, math.nan
    var = sum((x - m) ** 2 for x in xs) / (n - 1)
    return m, math.sqrt(var / n)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("episodes", help="an Experiment 2 episodes.csv")
    ap.add_argument("--baseline", default="none")
    args = ap.parse_args()
    cells: dict[tuple[str, str], dict[int, dict[str, float]]] = defaultdict(dict)
    strategies: list[str] = []
    levels: list[str] = []
    with open(args.episodes, newline="") as f:
        for row in csv.DictReader(f):
            s, lv = row["strategy"], row["level"]
            if s not in strategies:
                strategies.append(s)
            if lv not in levels:
                levels.append(lv)
            cells[(s, lv)][int(row["seed"])] = {k: float(row[k]) for k in (
                "survival_rate", "global_health", "fire_deaths", "smoke_deaths", "difficulty",
                "difficulty_h_120")}
    print("| strategy | level | n | survival % | global health | fire / smoke deaths | h | h_120 |")
    print("|---|---|---|---|---|---|---|---|")
    for s in strategies:
        for lv in levels:
            rows = list(cells[(s, lv)].values())
            sv, sv_se = _mean_se([100 * r["survival_rate"] for r in rows])
            gh, gh_se = _mean_se([r["global_health"] for r in rows])
            fd = sum(r["fire_deaths"] for r in rows) / len(rows)
            sd = sum(r["smoke_deaths"] for r in rows) / len(rows)
            h, h_se = _mean_se([r["difficulty"] for r in rows])
            h120 = sum(r["difficulty_h_120"] for r in rows) / len(rows)
            print(f"| {s} | {lv} | {len(rows)} | {sv:.1f} ± {sv_se:.1f} | {gh:.2f} ± {gh_se:.2f} | "
                  f"{fd:.2f} / {sd:.2f} | {h:,.0f} ± {h_se:,.0f} | {h120:,.0f} |")
    print()
    print("| strategy | survival gain L1 / L2 / L3 / L4 / L5 (points) | mean survival gain ± SE | "
          "mean global-health gain ± SE |")
    print("|---|---|---|---|")
    base = args.baseline
    for s in strategies:
        if s == base:
            continue
        seeds = sorted(set.intersection(*(set(cells[(s, lv)]) & set(cells[(base, lv)]) for lv in levels)))

        def gain(metric: str, lv: str, k: int, scale: float) -> float:
            return scale * (cells[(s, lv)][k][metric] - cells[(base, lv)][k][metric])  # noqa: B023

        per_level = [sum(gain("survival_rate", lv, k, 100) for k in seeds) / len(seeds) for lv in levels]
        sv = [sum(gain("survival_rate", lv, k, 100) for lv in levels) / len(levels) for k in seeds]
        gh = [sum(gain("global_health", lv, k, 1) for lv in levels) / len(levels) for k in seeds]
        (m_sv, se_sv), (m_gh, se_gh) = _mean_se(sv), _mean_se(gh)
        print(f"| {s} | {' / '.join(f'{g:+.1f}' for g in per_level)} | {m_sv:+.1f} ± {se_sv:.1f} | "
              f"{m_gh:+.2f} ± {se_gh:.2f} |")


if __name__ == "__main__":
    main()
