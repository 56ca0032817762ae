"""``firescape generate-building``: the file it writes is the generator's building, loads, runs with
``firescape run --building``, repeats exactly for the same arguments, and bad input is one line."""

from __future__ import annotations

import numpy as np
import pytest

from firescape.building import generate_building, load_building
from firescape.cli.main import main


def test_the_written_file_is_the_generators_building_and_repeats_for_the_same_arguments(tmp_path, capsys):
    out = tmp_path / "tower.yaml"
    argv = ["generate-building", "--seed", "7", "--floors", "4", "--rows", "24", "--cols", "30"]
    assert main([*argv, "--population-per-floor", "15", "--out", str(out)]) == 0
    assert "4 floors" in capsys.readouterr().out
    loaded = load_building(out)
    expected = generate_building(7, n_floors=4, rows=24, cols=30, population_per_floor=15)
    assert np.array_equal(loaded.cells, expected.cells)
    assert loaded.population_per_floor == (15, 15, 15, 15)
    again = tmp_path / "again.yaml"
    assert main([*argv, "--population-per-floor", "15", "--out", str(again)]) == 0
    assert again.read_text() == out.read_text()
    other = tmp_path / "other.yaml"
    assert main(["generate-building", "--seed", "8", "--floors", "4", "--rows", "24", "--cols", "30",
                 "--out", str(other)]) == 0  # fmt: skip
    assert not np.array_equal(load_building(other).cells, loaded.cells)


def test_the_written_file_runs_as_a_building(tmp_path, capsys):
    out = tmp_path / "b.yaml"
    assert main(["generate-building", "--seed", "3", "--floors", "2", "--rows", "20", "--cols", "24",
                 "--population-per-floor", "5", "--out", str(out)]) == 0  # fmt: skip
    capsys.readouterr()
    code = main(["run", "--building", str(out), "--strategy", "none", "--level", "none", "--episodes", "1",
                 "--no-progress"])  # fmt: skip
    assert code == 0
    assert "none" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("extra", "says"),
    [
        (["--rows", "5"], "rows must be a whole number >= 20"),
        (["--population-per-floor", "-1"], "population_per_floor must be"),
    ],
)
def test_an_impossible_size_is_one_line_naming_it(tmp_path, capsys, extra, says):
    code = main(["generate-building", "--out", str(tmp_path / "x.yaml"), *extra])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and says in err, err
    assert not (tmp_path / "x.yaml").exists()


def test_an_existing_file_is_kept_unless_forced_and_the_suffix_must_be_yaml(tmp_path, capsys):
    out = tmp_path / "keep.yaml"
    out.write_text("mine\n")
    assert main(["generate-building", "--out", str(out)]) == 2
    assert "--force" in capsys.readouterr().err and out.read_text() == "mine\n"
    assert main(["generate-building", "--out", str(out), "--force"]) == 0
    assert load_building(out).n_floors == 3
    assert main(["generate-building", "--out", str(tmp_path / "b.json")]) == 2
    assert "expected a name ending in .yaml or .yml" in capsys.readouterr().err
