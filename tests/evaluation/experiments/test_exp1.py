"""Experiment 1 end to end on a small building: outputs, resume, strict config."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from firescape.building import generate_building, save_building
from firescape.evaluation.experiments.exp1 import (
    difficulty_bands,
    exp1_config_from_dict,
    load_exp1_config,
    run_exp1,
)
from firescape.evaluation.experiments.exp2 import ExperimentConfigError


@pytest.fixture(scope="module")
def small_building(tmp_path_factory) -> str:
    path = tmp_path_factory.mktemp("b") / "small.yaml"
    save_building(generate_building(4, rows=20, cols=24, population_per_floor=5), path)
    return str(path)


def _config(building: str, episodes: int, **extra):
    return exp1_config_from_dict(
        {
            "episodes": episodes,
            # the planner: on this building 12 calibration episodes of the paper's greedy hold no pair
            # of episodes that k can be fitted on (a higher reward and a lower difficulty than its partner)
            "strategy": "planner",
            "workers": 1,
            "candidates": 2,
            "calibration_episodes": 12,
            "building": building,
            "bands": 3,
            **extra,
        }
    )


def test_exp1_writes_its_outputs_and_resumes(small_building: str, tmp_path: Path) -> None:
    result = run_exp1(_config(small_building, 12), tmp_path, progress=False)
    for name in ("episodes.csv", "fig5.csv", "exp1.png", "report.md", "config.yaml", "constants.yaml"):
        assert (tmp_path / name).stat().st_size > 0, name
    assert (tmp_path / "exp1.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    table = result["table"]
    assert len(table) == 3 * 5
    # E >= 1.0 holds a subset of the band; higher thresholds keep no more episodes
    for band in (1, 2, 3):
        ns = [e["n"] for e in table if e["band"] == band]
        assert ns == sorted(ns, reverse=True) and ns[0] <= table[(band - 1) * 5]["n_band"]
    assert sum(table[b * 5]["n_band"] for b in range(3)) == 12
    report = (tmp_path / "report.md").read_text()
    assert "# Experiment 1" in report and "rise with E" in report and "| 1 |" in report
    before = (tmp_path / "episodes.csv").read_text()
    constants = (tmp_path / "constants.yaml").read_text()
    # rerun with more episodes: the 12 stored rows are kept, the constants reused
    run_exp1(_config(small_building, 14), tmp_path, progress=False)
    after = (tmp_path / "episodes.csv").read_text()
    assert after.startswith(before) and len(after.splitlines()) == 1 + 14
    assert (tmp_path / "constants.yaml").read_text() == constants
    with open(tmp_path / "fig5.csv", newline="") as fh:
        assert len(list(csv.DictReader(fh))) == 15


def test_exp1_with_a_constants_file(small_building: str, tmp_path: Path) -> None:
    run_exp1(_config(small_building, 6), tmp_path / "a", progress=False)
    given = tmp_path / "a" / "constants.yaml"
    result = run_exp1(_config(small_building, 6, constants=str(given)), tmp_path / "b", progress=False)
    assert not (tmp_path / "b" / "constants.yaml").exists()
    assert result["constants"].beta > 0
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: nope\n")
    with pytest.raises(ExperimentConfigError, match="format"):
        run_exp1(_config(small_building, 6, constants=str(bad)), tmp_path / "c", progress=False)


def test_difficulty_bands_split_by_quantiles() -> None:
    import numpy as np

    band, edges = difficulty_bands(np.arange(10.0), 5)
    assert list(band) == [0, 0, 1, 1, 2, 2, 3, 3, 4, 4] and edges[0] == 0 and edges[-1] == 9


def test_exp1_config_is_strict_and_the_shipped_file_loads(tmp_path: Path) -> None:
    shipped = Path(__file__).parents[3] / "configs" / "experiments" / "exp1.yaml"
    cfg = load_exp1_config(shipped)
    assert cfg.episodes == 1000 and cfg.strategy == "greedy" and cfg.thresholds == (1.0, 1.1, 1.2, 1.3, 1.4)
    assert load_exp1_config(shipped, episodes=5).episodes == 5
    path = tmp_path / "e.yaml"
    path.write_text("experiment: exp1\nepisode: 3\n")
    with pytest.raises(ExperimentConfigError, match="unknown key 'episode'"):
        load_exp1_config(path)
    with pytest.raises(ExperimentConfigError, match="'thresholds'"):
        exp1_config_from_dict({"thresholds": ["high"]})
    with pytest.raises(ExperimentConfigError, match="'bands'"):
        exp1_config_from_dict({"bands": 0})
    path.write_text("experiment: exp2\n")
    with pytest.raises(ExperimentConfigError, match="exp1"):
        load_exp1_config(path)
