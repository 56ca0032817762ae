"""The ``firescape`` command line: ``run``, its results file, and one-line errors with exit status 2."""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import pytest

from firescape.building import generate_building, save_building
from firescape.cli.main import main
from firescape.evaluation import COLUMNS


@pytest.fixture(scope="module")
def building_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("building") / "small.yaml"
    save_building(generate_building(5, rows=20, cols=24, population_per_floor=5), path)
    return path


def run_cli(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def csv_rows(path: Path) -> list[dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def test_run_prints_one_summary_row_per_strategy_and_level(capsys, building_file, tmp_path):
    out = tmp_path / "results.csv"
    code, stdout, _ = run_cli(
        capsys,
        "run",
        "--building",
        str(building_file),
        "--strategy",
        "none",
        "greedy",
        "--level",
        "random",
        "none",
        "--episodes",
        "2",
        "--out",
        str(out),
        "--no-progress",
    )
    assert code == 0
    table = [line.split() for line in stdout.splitlines()]
    body = [cells[:3] for cells in table if cells[:1] in (["none"], ["greedy"])]
    assert body == [
        ["none", "random", "2"],
        ["none", "none", "2"],
        ["greedy", "random", "2"],
        ["greedy", "none", "2"],
    ]
    assert any("±" in line for line in stdout.splitlines())
    rows = csv_rows(out)
    assert list(rows[0]) == list(COLUMNS)
    assert len(rows) == 8


def test_seeds_run_from_seed_to_seed_plus_episodes_minus_one(capsys, building_file, tmp_path):
    out = tmp_path / "results.csv"
    code, _, _ = run_cli(
        capsys,
        "run",
        "--building",
        str(building_file),
        "--strategy",
        "none",
        "--level",
        "random",
        "--episodes",
        "3",
        "--seed",
        "4",
        "--out",
        str(out),
        "--no-progress",
    )
    assert code == 0
    assert [r["seed"] for r in csv_rows(out)] == ["4", "5", "6"]


def test_an_existing_out_file_needs_resume_or_force(capsys, building_file, tmp_path):
    out = tmp_path / "results.csv"
    common = [
        "run",
        "--building",
        str(building_file),
        "--strategy",
        "none",
        "--level",
        "random",
        "--no-progress",
        "--out",
        str(out),
    ]
    assert run_cli(capsys, *common, "--episodes", "2")[0] == 0
    first = out.read_text(encoding="utf-8").splitlines()

    code, _, err = run_cli(capsys, *common, "--episodes", "3")
    assert code == 2
    assert err.startswith("firescape: error: ") and str(out) in err and "--resume" in err

    code, stdout, err = run_cli(capsys, *common, "--episodes", "3", "--resume")
    assert code == 0
    assert "2 of 3 episodes already done" in err
    lines = out.read_text(encoding="utf-8").splitlines()
    assert lines[:3] == first and len(lines) == 4
    assert any(line.split()[:3] == ["none", "random", "3"] for line in stdout.splitlines())

    assert run_cli(capsys, *common, "--episodes", "1", "--force")[0] == 0
    assert len(out.read_text(encoding="utf-8").splitlines()) == 2


def test_a_bad_building_file_exits_2_with_the_file_name_in_one_line(capsys, tmp_path):
    bad = tmp_path / "broken-building.yaml"
    bad.write_text("firescape_building: 1\nfloors:\n  - map: |\n      #E#\n      #?#\n", encoding="utf-8")
    code, stdout, err = run_cli(
        capsys,
        "run",
        "--building",
        str(bad),
        "--strategy",
        "none",
        "--level",
        "random",
        "--episodes",
        "1",
        "--no-progress",
    )
    assert code == 2
    assert stdout == ""
    assert err.startswith("firescape: error: ")
    assert "broken-building.yaml" in err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--level", "L9"], "unknown level 'L9'"),
        (["--level", "missing-level.yaml"], "missing-level.yaml"),
        (["--strategy", "clairvoyant"], "unknown strategy 'clairvoyant'"),
        (["--population", "0"], "--population"),
        (["--population", "many"], "--population"),
        (["--population", "1000000"], "too few"),
        (["--episodes", "-1"], "--episodes"),
        (["--resume"], "--out"),
        (["--level", "L1"], "made for building 'default'"),
    ],
)
def test_bad_inputs_exit_2_with_one_clear_line(capsys, building_file, args, message):
    base = [
        "run",
        "--building",
        str(building_file),
        "--strategy",
        "none",
        "--level",
        "random",
        "--episodes",
        "1",
        "--no-progress",
    ]
    code, stdout, err = run_cli(capsys, *base, *args)
    assert code == 2
    assert stdout == ""
    assert err.startswith("firescape: error: ")
    assert message in err
    assert len(err.strip().splitlines()) == 1


def test_version_prints_the_package_version(capsys):
    code, stdout, _ = run_cli(capsys, "--version")
    assert code == 0
    assert stdout.startswith("firescape ")


def test_no_command_prints_help_and_exits_2(capsys):
    code, _, err = run_cli(capsys)
    assert code == 2
    assert "run" in err


def test_the_installed_command_reports_errors_without_a_traceback(tmp_path):
    bad = tmp_path / "not-yaml.yaml"
    bad.write_text("floors: [\n", encoding="utf-8")
    proc = subprocess.run(
        [sys.executable, "-m", "firescape.cli", "run", "--building", str(bad), "--no-progress"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2
    assert proc.stderr.startswith("firescape: error: ")
    assert "not-yaml.yaml" in proc.stderr
    assert "Traceback" not in proc.stderr
