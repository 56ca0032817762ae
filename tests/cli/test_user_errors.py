"""Every failure a user can cause ends in one line naming the file or option and what to do, exit
status 2, and no finished work lost; ``--resume`` never mixes rows made from other inputs."""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "policies"))
from policytools import save_policy, tiny_actor  # noqa: E402

from firescape.building import CellType, generate_building, load_building, save_building  # noqa: E402
from firescape.cli.main import main  # noqa: E402

CONFIGS = Path(__file__).resolve().parents[2] / "configs" / "train"
PEOPLE = 12  # the learned-strategy cases: a small crowd on the default building


def one_line_error(capsys: pytest.CaptureFixture[str], *argv: str) -> str:
    """Run the command, check it failed with status 2 and one line, and return that line."""
    code = main(list(argv))
    err = capsys.readouterr().err
    lines = [line for line in err.splitlines() if line.strip()]
    assert code == 2, err
    assert len(lines) == 1 and lines[0].startswith("firescape: error: "), err
    assert "Traceback" not in err
    return lines[0]


def rows_of(path: Path) -> list[dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def building_file(path: Path, seed: int, name: str = "Office") -> Path:
    """A small generated building saved under ``name`` (so that two seeds share name and head count)."""
    save_building(generate_building(seed, rows=20, cols=24, population_per_floor=5), path)
    data = yaml.safe_load(path.read_text())
    data["name"] = name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def run_args(building: Path, out: Path, episodes: int = 1, *extra: str) -> list[str]:
    return [
        "run", "--building", str(building), "--strategy", "none", "--level", "random",
        "--episodes", str(episodes), "--out", str(out), "--no-progress", *extra,
    ]  # fmt: skip


# ----------------------------------------------------------------------------------------------
# results files that cannot be written
# ----------------------------------------------------------------------------------------------
def test_run_out_through_a_file_is_one_line_naming_it(capsys, tmp_path):
    blocker = tmp_path / "notes.txt"
    blocker.write_text("not a folder\n")
    b = building_file(tmp_path / "b.yaml", 5)
    line = one_line_error(capsys, *run_args(b, blocker / "results.csv"))
    assert "notes.txt/results.csv" in line and "is a file, not a folder" in line


def test_run_out_in_a_folder_that_cannot_be_made_is_one_line_naming_it(capsys, tmp_path):
    b = building_file(tmp_path / "b.yaml", 5)
    line = one_line_error(capsys, *run_args(b, Path("/proc/firescape-results/results.csv")))
    assert "/proc/firescape-results/results.csv" in line and "choose another results file" in line


def test_run_out_that_fails_while_writing_keeps_the_finished_rows(capsys, tmp_path, monkeypatch):
    from firescape.evaluation import runner

    b = building_file(tmp_path / "b.yaml", 5)
    out = tmp_path / "results.csv"
    real_write = runner._CsvSink.write
    written = []

    def write_twice_then_fail(self, row):
        if len(written) == 2:
            raise OSError(28, "No space left on device")
        real_write(self, row)
        written.append(row)

    monkeypatch.setattr(runner._CsvSink, "write", write_twice_then_fail)
    line = one_line_error(capsys, *run_args(b, out, 4))
    assert "--out" in line and "No space left on device" in line and "--resume" in line
    assert len(rows_of(out)) == 2  # the finished episodes are kept
    monkeypatch.setattr(runner._CsvSink, "write", real_write)
    assert main(run_args(b, out, 4, "--resume")) == 0
    assert [r["seed"] for r in rows_of(out)] == ["0", "1", "2", "3"]


# ----------------------------------------------------------------------------------------------
# --resume refuses rows made from other inputs
# ----------------------------------------------------------------------------------------------
def test_resume_after_the_building_file_was_edited_is_refused_naming_the_building(capsys, tmp_path):
    b = building_file(tmp_path / "office.yaml", 5)
    out = tmp_path / "results.csv"
    assert main(run_args(b, out, 2)) == 0
    kept = out.read_bytes()
    building_file(b, 6)  # another layout, the same name and head count
    line = one_line_error(capsys, *run_args(b, out, 3, "--resume"))
    assert "other inputs" in line and "the building 'Office'" in line and "--force" in line
    assert out.read_bytes() == kept  # nothing appended, nothing lost
    building_file(b, 5)  # the same building again: resuming continues
    assert main(run_args(b, out, 3, "--resume")) == 0
    assert len(rows_of(out)) == 3


def test_resume_after_the_level_file_was_edited_is_refused_naming_the_level(capsys, tmp_path):
    level = tmp_path / "mine.yaml"
    text = (Path(__file__).resolve().parents[2] / "src/firescape/levels/L1.yaml").read_text()
    level.write_text(text)
    out = tmp_path / "results.csv"
    args = ["run", "--level", str(level), "--strategy", "none", "--population", str(PEOPLE)]
    args += ["--out", str(out), "--no-progress", "--episodes"]
    assert main([*args, "1"]) == 0
    data = yaml.safe_load(text)
    data["spread_seed"] = int(data["spread_seed"]) + 1
    level.write_text(yaml.safe_dump(data, sort_keys=False))
    line = one_line_error(capsys, *args, "2", "--resume")
    assert "other inputs" in line and f"the level {data['name']}" in line


def test_resume_after_the_policy_file_was_replaced_is_refused_naming_the_policy(capsys, tmp_path):
    policy = save_policy(
        tmp_path / "run" / "policy.pt", tiny_actor(seed=0, population=PEOPLE), population=PEOPLE
    )
    out = tmp_path / "results.csv"
    args = ["run", "--strategy", str(policy), "--level", "L1", "--population", str(PEOPLE)]
    args += ["--out", str(out), "--no-progress", "--episodes"]
    assert main([*args, "1"]) == 0
    save_policy(policy, tiny_actor(seed=1, population=PEOPLE), population=PEOPLE)  # retrained, same path
    line = one_line_error(capsys, *args, "2", "--resume")
    assert "other inputs" in line and "policy file" in line and str(policy) in line
    assert len(rows_of(out)) == 1


def test_rerun_of_an_experiment_folder_after_a_building_edit_is_refused(capsys, tmp_path):
    b = building_file(tmp_path / "office.yaml", 5)
    out = tmp_path / "exp2"
    args = ["experiment", "exp2", "--out", str(out), "--building", str(b), "--strategies", "none"]
    args += ["--levels", "random", "--workers", "1", "--no-progress", "--episodes"]
    assert main([*args, "1"]) == 0
    capsys.readouterr()
    building_file(b, 6)
    line = one_line_error(capsys, *args, "2")
    assert "episodes.csv" in line and "the building 'Office'" in line
    assert len(rows_of(out / "episodes.csv")) == 1


def test_rows_carry_the_fingerprint_of_their_inputs(tmp_path):
    from firescape.evaluation.fingerprint import PARTS, parse_fingerprint

    b = building_file(tmp_path / "b.yaml", 5)
    out = tmp_path / "results.csv"
    assert main(run_args(b, out, 2)) == 0
    first = rows_of(out)
    parts = parse_fingerprint(first[0]["inputs"])
    assert parts is not None and set(parts) == set(PARTS)
    assert len({r["inputs"] for r in first}) == 1
    # re-saving the same building (other formatting) keeps the fingerprint
    from firescape.building import load_building

    save_building(load_building(b), b)
    assert main(run_args(b, out, 3, "--resume")) == 0
    assert len({r["inputs"] for r in rows_of(out)}) == 1


# ----------------------------------------------------------------------------------------------
# training and export
# ----------------------------------------------------------------------------------------------
def test_train_results_pointing_at_a_file_is_one_line_naming_the_option(capsys, tmp_path):
    blocker = tmp_path / "results"
    blocker.write_text("a file\n")
    line = one_line_error(
        capsys, "train", str(CONFIGS / "rlr_basic.yaml"), "--run-id", "x", "--results", str(blocker)
    )
    assert "--results" in line and "is a file, not a folder" in line


def test_train_with_a_ray_address_but_worker_processes_is_one_line_naming_the_key(capsys, tmp_path):
    config = str(CONFIGS / "rlr_basic.yaml")
    line = one_line_error(
        capsys, "train", config, "--run-id", "x", "--results", str(tmp_path), "--ray-address", "auto"
    )
    assert "ray_address" in line and "workers_backend: ray" in line


def test_train_on_ray_without_ray_installed_says_what_to_install(capsys, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # as on the base install
    config = str(CONFIGS / "rlr_basic.yaml")
    line = one_line_error(
        capsys, "train", config, "--run-id", "x", "--results", str(tmp_path), "--backend", "ray"
    )
    assert "pip install 'firescape[cluster]'" in line


def test_export_without_the_onnx_packages_says_what_to_install(capsys, tmp_path, monkeypatch):
    policy = save_policy(tmp_path / "policy.pt")
    monkeypatch.setitem(sys.modules, "onnx", None)  # as on the base install
    line = one_line_error(capsys, "export", str(policy), "--out", str(tmp_path / "p.onnx"))
    assert "onnx" in line and "pip install 'firescape[export]'" in line


def test_training_without_the_onnx_packages_says_why_there_is_no_policy_onnx(capsys, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "onnx", None)
    results = tmp_path / "results"
    code = main(
        [
            "train",
            str(CONFIGS / "rlr_basic.yaml"),
            "--run-id",
            "r",
            "--results",
            str(results),
            "--num-envs",
            "2",
            "--workers",
            "0",
            "--summary-freq",
            "64",
            "--max-steps",
            "64",
            "--no-progress",
        ]
    )
    err = capsys.readouterr().err
    assert code == 0
    assert (results / "r" / "policy.pt").is_file() and not (results / "r" / "policy.onnx").exists()
    assert "no " in err and "policy.onnx" in err and "onnx not installed" in err
    assert "pip install 'firescape[export]'" in err and "firescape export" in err


def test_a_yaml_file_given_as_a_policy_is_one_line_without_torch_advice(capsys, tmp_path):
    bogus = tmp_path / "policy.yaml"
    bogus.write_text("robots: 3\n")
    line = one_line_error(capsys, "run", "--strategy", str(bogus), "--episodes", "1", "--no-progress")
    assert "policy.yaml" in line and "weights_only" not in line


def test_a_level_made_for_another_building_is_one_line_naming_both(capsys, tmp_path):
    b = building_file(tmp_path / "office.yaml", 5)
    r, c = np.argwhere(load_building(b).cells[0] == CellType.FLOOR)[0]  # a level's source is on a floor cell
    level = tmp_path / "mine.yaml"
    level.write_text(
        "firescape_level: 1\nname: mine\nbuilding: warehouse\nspread_rate_per_s: 0.1\nspread_seed: 1\n"
        f"sources: [{{time_s: 0, floor: 1, x: {c + 0.5}, y: {r + 0.5}}}]\n"
    )
    line = one_line_error(capsys, "run", "--building", str(b), "--level", str(level), "--no-progress")
    assert "mine.yaml" in line and "'warehouse'" in line and "'Office'" in line and "'office'" in line
    level.write_text(level.read_text().replace("warehouse", "office"))  # the building's file stem
    assert main(["run", "--building", str(b), "--level", str(level), "--episodes", "1", "--no-progress"]) == 0
