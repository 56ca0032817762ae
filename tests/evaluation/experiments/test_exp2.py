"""Experiment 2 end to end on a small building: outputs, resume, strict config."""

from __future__ import annotations

import csv
import dataclasses
from pathlib import Path

import pytest

from firescape.building import generate_building, save_building
from firescape.evaluation.experiments.exp2 import (
    METRIC_TITLES,
    ExperimentConfigError,
    exp2_config_from_dict,
    load_exp2_config,
    run_exp2,
)


@pytest.fixture(scope="module")
def small_building(tmp_path_factory) -> str:
    path = tmp_path_factory.mktemp("b") / "small.yaml"
    save_building(generate_building(4, rows=20, cols=24, population_per_floor=5), path)
    return str(path)


def _config(building: str, episodes: int):
    return exp2_config_from_dict(
        {
            "strategies": ["none", "greedy"],
            "levels": ["random"],
            "episodes": episodes,
            "workers": 1,
            "anova_sample": 3,
            "building": building,
        }
    )


def _rows(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        return sorted(csv.DictReader(fh), key=lambda r: (r["strategy"], r["level"], int(r["seed"])))


def test_exp2_writes_rows_aggregates_anova_plot_and_report(small_building: str, tmp_path: Path) -> None:
    result = run_exp2(_config(small_building, 4), tmp_path, progress=False)
    for name in ("episodes.csv", "aggregates.csv", "anova.csv", "exp2_bars.png", "report.md", "config.yaml"):
        assert (tmp_path / name).stat().st_size > 0, name
    assert len(_rows(tmp_path / "episodes.csv")) == 8
    assert {(e["strategy"], e["n"]) for e in result["aggregates"]} == {("none", 4), ("greedy", 4)}
    # a metric that is a linear function of another in these rows (evacuation time of remaining
    # health, unless radiant heat touched someone who got out; global health of remaining health
    # when everyone got out) is tested once, and the relation recorded holds on every row
    twins = result["twins"]
    rows = _rows(tmp_path / "episodes.csv")
    for twin, (of, slope, intercept) in twins.items():
        assert twin != of and {twin, of} <= set(METRIC_TITLES)
        for r in rows:
            if r[twin] not in ("", "nan") and r[of] not in ("", "nan"):
                tol = 1e-6 * (1 + abs(float(r[twin])))
                assert float(r[twin]) == pytest.approx(slope * float(r[of]) + intercept, abs=tol)
    assert len(result["anova"]) == 4 - len(twins) and all(a.group_sizes == (3, 3) for a in result["anova"])
    report = (tmp_path / "report.md").read_text()
    assert "| greedy | random | 4 |" in report and "One-way ANOVA (3 random episodes per strategy" in report
    for twin in twins:
        assert f"{METRIC_TITLES[twin]} has no test of its own" in report
    assert report.count("has no test of its own") == len(twins)
    assert (tmp_path / "exp2_bars.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_an_interrupted_exp2_rerun_gives_the_rows_of_an_uninterrupted_run(
    small_building: str, tmp_path: Path
) -> None:
    whole, parts = tmp_path / "whole", tmp_path / "parts"
    run_exp2(_config(small_building, 4), whole, progress=False)
    run_exp2(_config(small_building, 2), parts, progress=False)  # "killed" after two seeds per cell
    run_exp2(_config(small_building, 4), parts, progress=False)  # rerun: resumes, repeats nothing
    assert _rows(whole / "episodes.csv") == _rows(parts / "episodes.csv")


def test_exp2_config_is_strict_and_flags_override_the_file(tmp_path: Path) -> None:
    path = tmp_path / "exp2.yaml"
    path.write_text("experiment: exp2\nepisodes: 50\nlevels: [L1]\n")
    cfg = load_exp2_config(path, episodes=7, levels=None)
    assert cfg.episodes == 7 and cfg.levels == ("L1",)
    path.write_text("experiment: exp2\nepisode: 50\n")
    with pytest.raises(ExperimentConfigError, match="unknown key 'episode'"):
        load_exp2_config(path)
    with pytest.raises(ExperimentConfigError, match="'episodes'"):
        exp2_config_from_dict({"episodes": 0})
    with pytest.raises(ExperimentConfigError, match="'metrics'"):
        exp2_config_from_dict({"metrics": ["happiness"]})


def test_the_shipped_exp2_config_loads() -> None:
    cfg = load_exp2_config(Path(__file__).parents[3] / "configs" / "experiments" / "exp2.yaml")
    assert cfg.episodes == 200 and cfg.anova_sample == 40 and cfg.levels == ("L1", "L2", "L3", "L4", "L5")


def test_exp2_report_states_the_real_group_sizes_and_titles_the_plot_by_what_was_run(
    small_building: str, tmp_path: Path
) -> None:
    from firescape.evaluation.experiments.exp2 import bars_title

    config = dataclasses.replace(_config(small_building, 2), anova_sample=40)
    result = run_exp2(config, tmp_path, progress=False)
    report = (tmp_path / "report.md").read_text()
    assert "One-way ANOVA (2 random episodes per strategy and level; the configured sample is 40" in report
    assert "40 random episodes" not in report
    title = bars_title(result["aggregates"], config.strategies, ["random"])
    assert title == "Experiment 2: none, greedy on random (mean ± SEM, n = 2 episodes per bar)"
    assert "L1-L5" not in title


def test_remaining_health_and_evacuation_time_are_linear_twins_and_others_are_not() -> None:
    from firescape.evaluation.experiments.exp2 import linear_twins

    rows = [
        {"remaining_health": 100 - 0.5 * t, "evacuation_time_s": t, "survival_rate": s}
        for t, s in ((40.0, 0.9), (61.0, 0.7), (75.5, 0.75), (90.0, 0.2))
    ]
    twins = linear_twins(rows, ("survival_rate", "remaining_health", "evacuation_time_s"))
    assert set(twins) == {"evacuation_time_s"}
    of, slope, intercept = twins["evacuation_time_s"]
    assert of == "remaining_health" and slope == pytest.approx(-2.0) and intercept == pytest.approx(200.0)
    rows[0]["evacuation_time_s"] = 41.0  # no longer exactly linear
    assert linear_twins(rows, ("remaining_health", "evacuation_time_s")) == {}


def test_reports_name_learned_strategies_by_run_id_not_by_path() -> None:
    from firescape.evaluation.experiments.exp2 import strategy_label

    assert strategy_label("greedy") == "greedy"
    assert strategy_label("/home/someone/results/arlr_o/policy.pt") == "arlr_o"
    assert strategy_label("/home/someone/results/arlr_o") == "arlr_o"
    assert strategy_label("results/rlr_b/checkpoints/step-50000.pt") == "rlr_b step-50000"
    assert strategy_label("/tmp/exports/robots.onnx") == "robots"
