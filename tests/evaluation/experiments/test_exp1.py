"""Experiment 1 end to end on a small building: one calibration for every strategy, on the selection
seeds; band counts that add up; resume; strict config."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from firescape.evaluation.experiments.efficiency import load_constants
from firescape.evaluation.experiments.exp1 import (
    band_index,
    band_labels,
    e_band_table,
    exp1_config_from_dict,
    fig5_table,
    load_exp1_config,
    run_exp1,
)
from firescape.evaluation.experiments.exp2 import ExperimentConfigError
from firescape.policies.shipped import POLICY_DIR_ENV
from firescape.seeds import SELECTION_SEEDS, TABLE_SEEDS


@pytest.fixture(scope="module")
def small_world(small_level_world) -> tuple[str, str]:
    """A small building and a level for it (three sources on floor cells)."""
    path, level_path = small_level_world
    return str(path), f"{level_path}:drawn"


def _config(world: tuple[str, str], episodes: int, **extra):
    building, level = world
    return exp1_config_from_dict(
        {
            "strategies": ["none", "planner"],
            "calibration_strategies": ["none", "planner"],
            "levels": [level],
            "episodes": episodes,
            "workers": 1,
            "candidates": 1,
            "worst_seeds": 1,
            "best_seeds": 1,
            "calibration_episodes": 6,
            "building": building,
            **extra,
        }
    )


def _csv(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def test_every_strategy_is_scored_with_the_one_calibration_fitted_on_the_selection_seeds(
    small_world: tuple[str, str], tmp_path: Path
) -> None:
    result = run_exp1(_config(small_world, 3), tmp_path, progress=False)
    for name in (
        "episodes.csv",
        "calibration_episodes.csv",
        "constants.yaml",
        "fig5.csv",
        "e_bands.csv",
        "levels.csv",
        "scored.csv",
        "exp1.png",
        "report.md",
        "config.yaml",
    ):
        assert (tmp_path / name).stat().st_size > 0, name
    assert (tmp_path / "exp1.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    calibration = _csv(tmp_path / "calibration_episodes.csv")
    assert {r["strategy"] for r in calibration} == {"none", "planner"}
    assert all(int(r["seed"]) in SELECTION_SEEDS and int(r["seed"]) not in TABLE_SEEDS for r in calibration)
    constants = load_constants(tmp_path / "constants.yaml")
    assert "none, planner" in constants.how["k"] and "selection seeds" in constants.how["beta"]
    scored = _csv(tmp_path / "scored.csv")
    assert {r["strategy"] for r in scored} == {"none", "planner"} and len(scored) == 6
    for r in scored:  # every row's E is eq. 12 with the one set of constants
        expected = constants.evaluate(float(r["group_return"]), float(r["difficulty"]))
        assert float(r["E"]) == pytest.approx(expected, rel=1e-12)
    assert result["constants"] == constants
    report = (tmp_path / "report.md").read_text()
    assert report.count("## The one calibration") == 1 and f"{constants.beta:.6g}" in report


def test_calibration_seeds_never_overlap_the_table_seeds() -> None:
    shipped = load_exp1_config(Path(__file__).parents[3] / "configs" / "experiments" / "exp1.yaml")
    cal = shipped.calibration_seeds
    assert cal.start >= SELECTION_SEEDS.start and cal.stop <= SELECTION_SEEDS.stop
    assert not set(cal) & set(TABLE_SEEDS) and not set(cal) & set(shipped.seeds)
    for bad in ({"calibration_seed": 150}, {"calibration_seed": 0}, {"calibration_seed": 1_999_998}):
        with pytest.raises(ExperimentConfigError, match="calibration_seed"):
            exp1_config_from_dict(bad)
    with pytest.raises(ExperimentConfigError, match="overlap the experiment's seeds"):
        exp1_config_from_dict({"seed": 1_000_005})
    # with a constants file given nothing is calibrated, so its seeds are not checked
    assert exp1_config_from_dict({"calibration_seed": 0, "constants": "c.yaml"}).calibration_seed == 0


def _rows(n: int, seed: int = 0) -> tuple[list[dict], np.ndarray]:
    rng = np.random.default_rng(seed)
    rows = [
        {
            "strategy": ("none", "greedy")[i % 2],
            "level": "L1:drawn",
            "difficulty": float(rng.uniform(0, 7000)),
            "difficulty_h_120": float(rng.uniform(0, 5000)),
            "survival_rate": float(rng.uniform(0.3, 1.0)),
            "global_health": float(rng.uniform(10, 60)),
        }
        for i in range(n)
    ]
    return rows, rng.uniform(0.6, 1.6, size=n)


def test_the_bands_table_counts_add_up_to_the_episodes() -> None:
    rows, E = _rows(101)
    edges, thresholds = (2250.0, 2750.0, 3250.0, 3750.0, 4250.0, 4750.0), (1.0, 1.2, 1.4)
    table = fig5_table(rows, E, ("none", "greedy"), edges, thresholds)
    sizes = {"all": 101, "none": 51, "greedy": 50}
    for group, size in sizes.items():
        for axis in ("h", "h_120"):
            cells = [e for e in table if e["strategy"] == group and e["axis"] == axis]
            assert len(cells) == len(band_labels(edges)) * len(thresholds)
            assert sum(e["n_band"] for e in cells if e["threshold"] == 1.0) == size
            for band in band_labels(edges):
                ns = [e["n"] for e in cells if e["band"] == band]
                n_band = next(e["n_band"] for e in cells if e["band"] == band)
                assert ns == sorted(ns, reverse=True) and ns[0] <= n_band
    e_bands = e_band_table(rows, E, ("none", "greedy"), thresholds)
    for group, size in sizes.items():
        assert sum(e["n"] for e in e_bands if e["strategy"] == group) == size
    # every episode with E >= the top threshold is in the top E band
    top = next(e for e in e_bands if e["strategy"] == "all" and e["e_band"] == "E>=1.4")
    assert top["n"] == int((E >= 1.4).sum())


def test_the_paper_axes_name_the_bands_and_take_each_value_once() -> None:
    edges = (2250.0, 2750.0, 3250.0, 3750.0, 4250.0, 4750.0)
    assert band_labels(edges) == ["<2.25K", "HA2.5K", "HA3K", "HA3.5K", "HA4K", "HA4.5K", ">=4.75K"]
    assert list(band_index(np.array([0.0, 2249.9, 2250.0, 4749.0, 4750.0, 1e9]), edges)) == [0, 0, 1, 5, 6, 6]


def test_a_rerun_skips_the_episodes_already_done(small_world: tuple[str, str], tmp_path: Path) -> None:
    run_exp1(_config(small_world, 2), tmp_path, progress=False)
    episodes = tmp_path / "episodes.csv"
    lines = episodes.read_text().splitlines()
    header = lines[0].split(",")
    first = lines[1].split(",")
    column = header.index("global_health")
    first[column] = "12.345"  # a marker: a replayed episode would not keep it
    marked = "\n".join([lines[0], ",".join(first), *lines[2:]]) + "\n"
    episodes.write_text(marked)
    constants = (tmp_path / "constants.yaml").read_text()
    calibration = (tmp_path / "calibration_episodes.csv").read_text()
    result = run_exp1(_config(small_world, 3), tmp_path, progress=False)
    after = episodes.read_text()
    assert after.startswith(marked) and len(after.splitlines()) == 1 + 2 * 3
    assert any(r["global_health"] == 12.345 for r in result["rows"])
    assert (tmp_path / "constants.yaml").read_text() == constants
    assert (tmp_path / "calibration_episodes.csv").read_text() == calibration


def test_exp1_config_is_strict_and_the_shipped_file_loads(tmp_path: Path) -> None:
    shipped = Path(__file__).parents[3] / "configs" / "experiments" / "exp1.yaml"
    cfg = load_exp1_config(shipped)
    learned = ("rlr", "arlr", "rlr-o-clone", "arlr-o-clone")  # from scratch, beside the planner's clones
    assert cfg.episodes == 200 and cfg.strategies == ("none", "greedy", "planner", *learned)
    assert cfg.calibration_strategies == cfg.strategies
    assert cfg.levels == ("L1:drawn", "L2:drawn", "L3:drawn", "L4:drawn", "L5:drawn")
    assert cfg.thresholds == (1.0, 1.1, 1.2, 1.3, 1.4) and cfg.seeds == range(0, 200)
    assert load_exp1_config(shipped, episodes=5).episodes == 5
    assert exp1_config_from_dict({}) == cfg  # the class defaults are the shipped file's values
    path = tmp_path / "e.yaml"
    path.write_text("experiment: exp1\nepisode: 3\n")
    with pytest.raises(ExperimentConfigError, match="unknown key 'episode'"):
        load_exp1_config(path)
    with pytest.raises(ExperimentConfigError, match="'thresholds'"):
        exp1_config_from_dict({"thresholds": ["high"]})
    with pytest.raises(ExperimentConfigError, match="'difficulty_edges'"):
        exp1_config_from_dict({"difficulty_edges": [3000, 2000]})
    with pytest.raises(ExperimentConfigError, match="'strategies'"):
        exp1_config_from_dict({"strategies": ["none", "none"]})
    path.write_text("experiment: exp2\n")
    with pytest.raises(ExperimentConfigError, match="exp1"):
        load_exp1_config(path)


def test_a_strategy_that_does_not_ship_is_refused_before_any_episode(
    small_world: tuple[str, str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv(POLICY_DIR_ENV, str(tmp_path / "no-policies"))
    out = tmp_path / "out"
    for key in ("strategies", "calibration_strategies"):
        config = _config(small_world, 3, **{key: ["none", "rlr"]})
        with pytest.raises(ExperimentConfigError) as err:
            run_exp1(config, out, progress=False)
        text = str(err.value)
        assert text.startswith(f"exp1: key '{key}': strategy 'rlr' (rlr-o): no trained policy ships")
        assert "firescape ship-policy results/ID --name rlr-o" in text and "\n" not in text
        assert not out.exists()  # nothing played, nothing written
