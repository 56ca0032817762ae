"""`firescape experiment exp2` from the command line."""

from __future__ import annotations

import contextlib
from pathlib import Path

import pytest

from firescape.building import generate_building, save_building
from firescape.cli.main import main


@pytest.fixture(scope="module")
def building_file(tmp_path_factory) -> str:
    path = tmp_path_factory.mktemp("b") / "small.yaml"
    save_building(generate_building(0, rows=20, cols=24, population_per_floor=4), path)
    return str(path)


def test_exp2_from_the_command_line_writes_the_report(building_file: str, tmp_path: Path, capsys) -> None:
    out = tmp_path / "exp2"
    code = main(
        [
            "experiment",
            "exp2",
            "--out",
            str(out),
            "--episodes",
            "3",
            "--strategies",
            "none",
            "greedy",
            "--levels",
            "random",
            "--workers",
            "1",
            "--building",
            building_file,
            "--no-progress",
        ]
    )
    assert code == 0
    printed = capsys.readouterr().out
    assert "# Experiment 2" in printed and "| none | random | 3 |" in printed
    assert (out / "exp2_bars.png").exists() and (out / "anova.csv").exists()
    assert len((out / "episodes.csv").read_text().strip().splitlines()) == 1 + 6


def test_exp2_with_a_shipped_config_file_and_flag_overrides(building_file: str, tmp_path: Path) -> None:
    config = Path(__file__).parents[2] / "configs" / "experiments" / "exp2.yaml"
    code = main(
        [
            "experiment",
            "exp2",
            "--config",
            str(config),
            "--out",
            str(tmp_path / "o"),
            "--episodes",
            "2",
            "--strategies",
            "none",
            "--levels",
            "random",
            "--workers",
            "1",
            "--building",
            building_file,
            "--no-progress",
        ]
    )
    assert code == 0
    saved = (tmp_path / "o" / "config.yaml").read_text()
    assert "episodes: 2" in saved and "anova_sample: 40" in saved


def test_exp2_bad_input_is_one_line_and_exit_2(tmp_path: Path, capsys) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("experiment: exp2\nepisodez: 3\n")
    assert main(["experiment", "exp2", "--config", str(bad), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "unknown key 'episodez'" in err[0]
    assert main(["experiment", "exp3", "--out", str(tmp_path / "o")]) == 2
    capsys.readouterr()
    assert main(["experiment", "exp1", "--backend", "ray", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "unrecognized arguments: --backend" in err[0]


def test_each_experiment_lists_only_its_own_options_in_its_help(capsys) -> None:
    for name, own, foreign in [
        ("exp1", "--constants", "--backend"),
        ("exp2", "--strategies", "--runs"),
        ("rewards", "--runs", "--episodes"),
        ("robustness", "--gwc-episodes", "--levels"),
    ]:
        with contextlib.suppress(SystemExit):
            main(["experiment", name, "--help"])
        text = capsys.readouterr().out
        assert own in text and foreign not in text, name


def test_exp1_and_calibrate_from_the_command_line(building_file: str, tmp_path: Path, capsys) -> None:
    constants = tmp_path / "constants.yaml"
    code = main(
        [
            "calibrate",
            "--strategy",
            "greedy",
            "--episodes",
            "12",
            "--candidates",
            "2",
            "--building",
            building_file,
            "--out",
            str(constants),
            "--no-progress",
        ]
    )
    assert code == 0
    printed = capsys.readouterr().out
    assert "r_best" in printed and "GWC" in printed and constants.exists()
    out = tmp_path / "exp1"
    args = [
        "experiment",
        "exp1",
        "--out",
        str(out),
        "--episodes",
        "4",
        "--strategies",
        "none",
        "greedy",
        "--levels",
        "random",
        "--workers",
        "1",
        "--building",
        building_file,
        "--constants",
        str(constants),
        "--no-progress",
    ]
    assert main(args) == 0
    assert "# Experiment 1" in capsys.readouterr().out
    assert (out / "exp1.png").exists() and len((out / "episodes.csv").read_text().splitlines()) == 1 + 2 * 4
    assert main(["calibrate", "--strategy", "nobody", "--out", str(tmp_path / "x.yaml")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "unknown strategy" in err[0]
