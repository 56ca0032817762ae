"""The diagnosis scripts under ``scripts/`` run and account for everybody."""

from __future__ import annotations

import csv
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_deaths_by_stairwell_accounts_for_every_person_of_every_episode() -> None:
    env = {**os.environ, "NUMBA_NUM_THREADS": "1"}
    out = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "deaths_by_stairwell.py"), "--strategy", "greedy"]
        + ["--level", "L3", "--episodes", "2"],
        capture_output=True,
        text=True,
        env=env,
        check=True,
        timeout=600,
    ).stdout
    rows = [line.split() for line in out.splitlines()[2:]]
    assert sum(float(r[-1]) for r in rows) == 60.0  # the default building's people, per episode
    assert {r[0] for r in rows} <= {"north", "south", "none"} and {r[3] for r in rows} & {"evacuated"}
    assert all(r[2] in ("team", "alone") for r in rows)
    assert any(r[0] != "none" and r[1] in ("2", "3") for r in rows)  # people came down the stairs


def test_the_lookahead_probe_pairs_the_oracle_with_the_planner_and_resumes_its_csv(tmp_path: Path) -> None:
    env = {**os.environ, "NUMBA_NUM_THREADS": "1"}
    out = tmp_path / "probe.csv"
    cmd = [sys.executable, str(ROOT / "scripts" / "lookahead_probe.py"), "--level", "L3", "--episodes", "1"]
    cmd += ["--futures", "0", "--window", "40", "--out", str(out)]
    first = subprocess.run(cmd, capture_output=True, text=True, env=env, check=True, timeout=600)
    with out.open() as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 1 and rows[0]["level"] == "L3" and int(rows[0]["decisions"]) > 0
    assert rows[0]["future_sources"] == "uniform"  # the oracle's rollouts: the level's own future
    row = {k: float(v) for k, v in rows[0].items() if k not in ("level", "future_sources")}
    # the oracle's bound is on the score it maximises: 100 x survival rate + global health
    assert row["lookahead_survival"] + row["lookahead_global_health"] >= (
        row["planner_survival"] + row["planner_global_health"]
    )
    again = subprocess.run(cmd, capture_output=True, text=True, env=env, check=True, timeout=600)
    with out.open() as fh:
        assert len(list(csv.DictReader(fh))) == 1  # the episode on record is not played again
    assert "seed 0" in first.stderr and "seed 0" not in again.stderr
    assert again.stdout.splitlines()[1].split()[:2] == ["L3", "1"]


def test_exp2_tables_pairs_gains_by_seed_on_a_hand_made_table(tmp_path: Path) -> None:
    cols = ["seed", "strategy", "level", "survival_rate", "global_health", "fire_deaths", "smoke_deaths",
            "difficulty", "difficulty_h_120"]
    rows = []
    for seed, (base, robots) in enumerate(((0.5, 0.7), (0.6, 0.7))):  # gains 20 and 10 points
        for level in ("L1", "L2"):
            rows.append([seed, "none", level, base, 40.0, 1, 2, 100, 50])
            rows.append([seed, "robots", level, robots, 43.0, 0, 1, 90, 50])
    path = tmp_path / "episodes.csv"
    with path.open("w", newline="") as fh:
        csv.writer(fh).writerows([cols, *rows])
    out = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "exp2_tables.py"), str(path)],
        capture_output=True, text=True, check=True, timeout=60,
    ).stdout
    assert "| none | L1 | 2 | 55.0 ± 5.0 | 40.00 ± 0.00 | 1.00 / 2.00 | 100 ± 0 | 50 |" in out
    assert "| robots | +15.0 / +15.0 | +15.0 ± 5.0 | +3.00 ± 0.00 |" in out


def test_stage1_table_averages_each_level_then_the_levels_and_draws_the_curves(tmp_path: Path) -> None:
    cols = ["seed", "strategy", "level", "survival_rate", "global_health"]
    rows = []
    for level, (base, step1, step2) in zip(("L1", "L2", "L3", "L4", "L5"),
                                           ((0.9, 0.5, 0.6), (0.8, 0.5, 0.7), (0.7, 0.4, 0.5),
                                            (0.6, 0.3, 0.4), (0.5, 0.3, 0.3)), strict=True):
        for seed in (0, 1):
            rows.append([seed, "none", level, base, 40.0])
            rows.append([seed, "runs/x/run-a_step-1000.pt", level, step1, 30.0])
            rows.append([seed, "run-a_step-2000.pt", level, step2 + (0.1 if seed else -0.1), 32.0])
    path = tmp_path / "curve.csv"
    with path.open("w", newline="") as fh:
        csv.writer(fh).writerows([cols, *rows])
    png = tmp_path / "curves.png"
    out = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "stage1_table.py"), str(path), "--plot", str(png)],
        capture_output=True, text=True, check=True, timeout=120,
    ).stdout
    lines = [line for line in out.splitlines() if line.startswith("| ")]
    assert lines[1] == "| none |  | 90.0 / 80.0 / 70.0 / 60.0 / 50.0 | 70.0 | 40.00 | 2 |"
    assert lines[2] == "| run-a | 1,000 | 50.0 / 50.0 / 40.0 / 30.0 / 30.0 | 40.0 | 30.00 | 2 |"
    assert lines[3] == "| run-a | 2,000 | 60.0 / 70.0 / 50.0 / 40.0 / 30.0 | 50.0 | 32.00 | 2 |"
    assert png.stat().st_size > 10_000
