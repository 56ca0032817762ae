"""Running episodes, the per-episode CSV, resuming it, and the summary of mean ± sem."""

from __future__ import annotations

import csv
import math
import pickle
from pathlib import Path

import numpy as np
import pytest

from firescape.building import generate_building, load_building, save_building
from firescape.evaluation import (
    COLUMNS,
    METRICS,
    EpisodeRun,
    ResultsFileError,
    _worker,
    format_summary,
    read_results,
    run_episodes,
    summarise,
)

HEADER = ",".join(COLUMNS)


@pytest.fixture(scope="module")
def small_building(tmp_path_factory: pytest.TempPathFactory):
    """A small generated three-floor building (15 people), saved and loaded back as a user's file."""
    path = tmp_path_factory.mktemp("building") / "small.yaml"
    save_building(generate_building(2, rows=20, cols=24, population_per_floor=5), path)
    return load_building(path)


def lines_of(path: Path) -> list[str]:
    return path.read_text(encoding="utf-8").splitlines()


def same_row(a: dict, b: dict) -> bool:
    """Rows equal value for value, NaN equal to NaN."""
    if list(a) != list(b):
        return False
    for key in a:
        x, y = a[key], b[key]
        if isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y):
            continue
        if x != y:
            return False
    return True


def test_the_csv_has_the_exact_header_and_one_row_per_episode(small_building, tmp_path):
    out = tmp_path / "results.csv"
    rows = run_episodes(small_building, "none", "random", range(3), csv_path=out, progress=False)
    lines = lines_of(out)
    assert lines[0] == HEADER
    assert HEADER == (
        "seed,strategy,level,smoke_deaths,fire_deaths,survival_rate,evacuation_time_s,remaining_health,"
        "global_health,duration_s,spread_fires,difficulty,spread_at_120_s,difficulty_h_120,evacuated,population,building,group_return,inputs"
    )
    assert len(lines) == 1 + 3
    assert [list(r) for r in rows] == [list(COLUMNS)] * 3
    assert [r["seed"] for r in rows] == [0, 1, 2]
    assert {(r["strategy"], r["level"]) for r in rows} == {("none", "random")}
    assert {r["building"] for r in rows} == {small_building.name}
    for r in rows:
        assert r["population"] == 15
        assert r["evacuated"] + r["smoke_deaths"] + r["fire_deaths"] <= r["population"]
        assert r["survival_rate"] == pytest.approx(r["evacuated"] / r["population"])


def test_the_csv_reads_back_as_the_returned_rows(small_building, tmp_path):
    out = tmp_path / "results.csv"
    rows = run_episodes(small_building, "none", "random", [3, 4], csv_path=out, progress=False)
    back = read_results(out)
    assert len(back) == 2
    assert all(same_row(a, b) for a, b in zip(rows, back, strict=True))


def test_the_same_seed_gives_identical_csv_rows_and_different_seeds_differ(small_building, tmp_path):
    first, second = tmp_path / "first.csv", tmp_path / "second.csv"
    run_episodes(small_building, "none", "random", [7, 8], csv_path=first, progress=False)
    run_episodes(small_building, "none", "random", [7, 8], csv_path=second, progress=False)
    assert lines_of(first) == lines_of(second)
    row_7, row_8 = lines_of(first)[1:]
    assert row_7.split(",")[1:] != row_8.split(",")[1:]


def test_an_episode_does_not_depend_on_the_seeds_run_before_it(small_building):
    together = run_episodes(small_building, "none", "random", [0, 1, 2], progress=False)
    alone = run_episodes(small_building, "none", "random", [2], progress=False)
    assert same_row(together[2], alone[0])


def test_resume_skips_the_episodes_already_in_the_file(small_building, tmp_path):
    out = tmp_path / "results.csv"
    run_episodes(small_building, "none", "random", [0, 1], csv_path=out, progress=False)
    before = lines_of(out)
    plan = EpisodeRun(small_building, "none", "random", range(4), csv_path=out, resume=True, progress=False)
    assert [e.seed for e in plan.pending] == [2, 3]
    rows = plan.run()
    after = lines_of(out)
    assert after[: len(before)] == before
    assert len(after) == 1 + 4
    assert [r["seed"] for r in rows] == [0, 1, 2, 3]
    fresh = run_episodes(small_building, "none", "random", range(4), progress=False)
    assert all(same_row(a, b) for a, b in zip(rows, fresh, strict=True))
    again = EpisodeRun(small_building, "none", "random", range(4), csv_path=out, resume=True, progress=False)
    assert again.pending == []


def test_resume_drops_a_last_row_cut_short_by_an_interrupted_write(small_building, tmp_path):
    out = tmp_path / "results.csv"
    run_episodes(small_building, "none", "random", [0, 1], csv_path=out, progress=False)
    complete = out.read_text(encoding="utf-8")
    out.write_text(complete + "2,none,rand", encoding="utf-8")
    assert len(read_results(out)) == 2
    plan = EpisodeRun(small_building, "none", "random", [0, 1, 2], csv_path=out, resume=True, progress=False)
    assert plan.truncated_line
    assert [e.seed for e in plan.pending] == [2]
    assert out.read_text(encoding="utf-8").endswith("2,none,rand")  # nothing changes before run()
    plan.run()
    lines = lines_of(out)
    assert lines[:3] == complete.splitlines()
    assert len(lines) == 4 and lines[3].startswith("2,none,random,")


def test_resume_of_a_missing_file_starts_it(small_building, tmp_path):
    out = tmp_path / "sub" / "results.csv"
    run_episodes(small_building, "none", "random", [0], csv_path=out, resume=True, progress=False)
    assert lines_of(out)[0] == HEADER and len(lines_of(out)) == 2


def test_an_existing_file_is_an_error_without_resume_and_is_overwritten_with_force(small_building, tmp_path):
    out = tmp_path / "results.csv"
    out.write_text("old\n", encoding="utf-8")
    with pytest.raises(ResultsFileError, match="already exists"):
        run_episodes(small_building, "none", "random", [0], csv_path=out, progress=False)
    assert out.read_text(encoding="utf-8") == "old\n"
    run_episodes(small_building, "none", "random", [0], csv_path=out, force=True, progress=False)
    assert lines_of(out)[0] == HEADER and len(lines_of(out)) == 2


def test_resume_refuses_a_file_with_another_header(small_building, tmp_path):
    out = tmp_path / "results.csv"
    out.write_text("a,b,c\n1,2,3\n", encoding="utf-8")
    with pytest.raises(ResultsFileError, match="header"):
        run_episodes(small_building, "none", "random", [0], csv_path=out, resume=True, progress=False)


def test_resume_refuses_rows_of_another_population(small_building, tmp_path):
    out = tmp_path / "results.csv"
    run_episodes(small_building, "none", "random", [0], csv_path=out, progress=False)
    with pytest.raises(ResultsFileError, match="people"):
        run_episodes(
            small_building, "none", "random", [0], population=6, csv_path=out, resume=True, progress=False
        )


def test_every_strategy_and_level_runs_every_seed_and_gives_one_summary_row(small_building, tmp_path):
    out = tmp_path / "results.csv"
    rows = run_episodes(
        small_building, ["none", "greedy"], ["random", "none"], [0, 1], csv_path=out, progress=False
    )
    pairs = [("none", "random"), ("none", "none"), ("greedy", "random"), ("greedy", "none")]
    assert [(r["strategy"], r["level"], r["seed"]) for r in rows] == [(*p, s) for p in pairs for s in (0, 1)]
    assert len(lines_of(out)) == 1 + 8
    assert all(r["spread_fires"] == 0 and r["fire_deaths"] == 0 for r in rows if r["level"] == "none")
    table = summarise(rows)
    assert [(e["strategy"], e["level"], e["n"]) for e in table] == [(*p, 2) for p in pairs]
    lines = format_summary(table).splitlines()
    assert len(lines) == 2 + 4
    assert [line.split()[:2] for line in lines[2:]] == [list(p) for p in pairs]


def test_pickled_buildings_get_their_read_only_arrays_back(small_building):
    # a worker's building must type like the parent's in Numba, or the kernels compile twice
    flags = _worker.writeable_flags(small_building)
    assert flags and not any(flags.values())
    copy = pickle.loads(pickle.dumps(small_building))
    _worker.restore_writeable(copy, flags)
    assert _worker.writeable_flags(copy) == flags


def test_parallel_workers_give_the_same_rows_as_serial(small_building, tmp_path):
    serial = run_episodes(small_building, "none", ["random", "none"], range(3), progress=False)
    out = tmp_path / "parallel.csv"
    parallel = run_episodes(
        small_building, "none", ["random", "none"], range(3), csv_path=out, workers=2, progress=False
    )
    assert all(same_row(a, b) for a, b in zip(serial, parallel, strict=True))
    assert len(lines_of(out)) == 1 + 6


def test_unknown_names_and_bad_values_fail_before_any_episode_runs(small_building, tmp_path):
    out = tmp_path / "results.csv"
    with pytest.raises(ValueError, match="unknown strategy 'nobody'"):
        run_episodes(small_building, "nobody", "random", [0], csv_path=out, progress=False)
    with pytest.raises(ValueError, match="unknown level 'L0'"):
        run_episodes(small_building, "none", "L0", [0], csv_path=out, progress=False)
    with pytest.raises(ValueError, match="population"):
        run_episodes(small_building, "none", "random", [0], population=0, csv_path=out, progress=False)
    level_file = tmp_path / "my-level.yaml"
    level_file.write_text(
        "firescape_level: 1\nname: random\nspread_rate_per_s: 0.1\nspread_seed: 1\n"
        "sources: [{time_s: 0, floor: 1, x: 2.5, y: 6.5}]\n",
        encoding="utf-8",
    )
    with pytest.raises(ValueError, match="both named 'random'"):
        run_episodes(small_building, "none", ["random", str(level_file)], [0], csv_path=out, progress=False)
    with pytest.raises(ValueError, match="distinct"):
        run_episodes(small_building, "none", "random", [1, 1], csv_path=out, progress=False)
    assert not out.exists()


def hand_made_rows() -> list[dict]:
    values = {
        ("none", "L1"): [
            (3, 1, 0.5, 60.0, 70.0, 35.0),
            (5, 0, 0.25, 80.0, 60.0, 15.0),
            (4, 2, 0.75, 50.0, 75.0, 56.25),
        ],
        ("greedy", "L1"): [(1, 0, 0.9, 40.0, 80.0, 72.0), (2, 1, 0.8, 45.0, 78.0, 62.4)],
        ("none", "L5"): [
            (6, 4, 0.0, math.nan, math.nan, 0.0),
            (5, 3, 0.2, 90.0, 50.0, 10.0),
            (4, 4, 0.1, 100.0, 40.0, 4.0),
        ],
    }
    rows = []
    for (strategy, level), episodes in values.items():
        for seed, metrics in enumerate(episodes):
            row = {"seed": seed, "strategy": strategy, "level": level}
            row.update(dict(zip(METRICS, metrics, strict=True)))
            rows.append(row)
    return rows


def test_the_summary_means_and_sems_match_numpy_on_hand_made_rows():
    rows = hand_made_rows()
    table = summarise(rows)
    assert [(e["strategy"], e["level"], e["n"]) for e in table] == [
        ("none", "L1", 3),
        ("greedy", "L1", 2),
        ("none", "L5", 3),
    ]
    for entry in table:
        group = [r for r in rows if (r["strategy"], r["level"]) == (entry["strategy"], entry["level"])]
        for metric in METRICS:
            x = np.array([r[metric] for r in group], dtype=float)
            x = x[~np.isnan(x)]  # an episode where nobody got out has no evacuation time
            assert entry[f"{metric}_mean"] == pytest.approx(np.mean(x))
            assert entry[f"{metric}_sem"] == pytest.approx(np.std(x, ddof=1) / np.sqrt(len(x)))
    greedy = table[1]
    assert greedy["survival_rate_mean"] == pytest.approx(0.85)
    assert greedy["survival_rate_sem"] == pytest.approx(0.05)


def test_a_single_episode_has_a_mean_but_no_sem():
    table = summarise(hand_made_rows()[:1])
    assert table[0]["n"] == 1
    assert table[0]["smoke_deaths_mean"] == 3
    assert math.isnan(table[0]["smoke_deaths_sem"])
    assert "3.00 ±" not in format_summary(table)


def test_the_text_table_shows_mean_plus_minus_sem_per_strategy_and_level():
    text = format_summary(summarise(hand_made_rows()))
    header, rule, *lines = text.splitlines()
    assert header.split()[:3] == ["strategy", "level", "n"]
    assert set(rule) <= {"-", " "}
    assert len(lines) == 3
    assert lines[1].split()[:3] == ["greedy", "L1", "2"]
    assert "85.0 ± 5.0" in lines[1]  # survival rate in percent
    assert "1.50 ± 0.50" in lines[1]  # smoke deaths


def test_a_results_file_written_by_hand_with_a_bad_number_is_reported_with_its_line(tmp_path):
    out = tmp_path / "results.csv"
    with open(out, "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh, lineterminator="\n")
        writer.writerow(COLUMNS)
        writer.writerow(["0", "none", "L1", "x"] + ["0"] * (len(COLUMNS) - 5) + ["B"])
    with pytest.raises(ResultsFileError, match="line 2.*smoke_deaths"):
        read_results(out)


def test_the_csv_columns_and_the_env_infos_name_the_episode_metrics_of_one_list():
    from firescape.env import EPISODE_KEYS
    from firescape.evaluation.runner import COLUMNS
    from firescape.sim.simulation import EPISODE_METRICS, EpisodeResult

    assert (*EPISODE_METRICS, "group_return") == EPISODE_KEYS
    assert [c for c in COLUMNS if c in EPISODE_KEYS] == list(EPISODE_KEYS)
    result = EpisodeResult(10, 8, 1, 1, 0.8, 60.0, 70.0, 56.0, 120.0, 5, 0.4)
    assert tuple(result.as_row()) == EPISODE_METRICS and result.as_row()["evacuated"] == 8
