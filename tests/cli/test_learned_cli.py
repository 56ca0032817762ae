"""``firescape run --strategy <policy>`` and ``firescape export``."""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "policies"))
from policytools import save_policy, tiny_actor  # noqa: E402

from firescape.cli.main import main  # noqa: E402
from firescape.evaluation import COLUMNS  # noqa: E402


def run_cli(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.fixture(scope="module")
def policy(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return save_policy(tmp_path_factory.mktemp("run") / "policy.pt")


def test_run_plays_a_policy_file_next_to_the_scripted_strategies(capsys, policy, tmp_path):
    out = tmp_path / "results.csv"
    code, stdout, _ = run_cli(
        capsys,
        "run",
        "--strategy",
        "none",
        str(policy),
        "--level",
        "L1",
        "--episodes",
        "2",
        "--out",
        str(out),
        "--no-progress",
    )
    assert code == 0
    body = [line.split()[:3] for line in stdout.splitlines() if line.split()[:1] in (["none"], [str(policy)])]
    assert body == [["none", "L1", "2"], [str(policy), "L1", "2"]]
    with open(out, newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0]) == list(COLUMNS) and len(rows) == 4
    assert [r["strategy"] for r in rows[2:]] == [str(policy)] * 2


def test_run_refuses_a_policy_of_other_shapes_in_one_line(capsys, tmp_path):
    path = save_policy(tmp_path / "small.pt", tiny_actor(population=15))
    code, _, err = run_cli(
        capsys, "run", "--strategy", str(path), "--level", "L1", "--episodes", "1", "--no-progress"
    )
    assert code == 2
    assert err.startswith("firescape: error: ") and "small.pt" in err and err.count("\n") == 1


def test_run_refuses_a_file_that_is_not_a_policy_in_one_line(capsys, tmp_path):
    junk = tmp_path / "junk.pt"
    junk.write_bytes(b"junk")
    code, _, err = run_cli(capsys, "run", "--strategy", str(junk), "--level", "L1", "--no-progress")
    assert code == 2
    assert err.startswith(f"firescape: error: {junk}: not a firescape policy") and err.count("\n") == 1


def test_export_writes_an_onnx_file_and_prints_the_largest_difference(capsys, policy, tmp_path):
    out = tmp_path / "policy.onnx"
    code, stdout, _ = run_cli(capsys, "export", str(policy), "--out", str(out))
    assert code == 0 and out.is_file()
    assert f"ONNX: {out}" in stdout and "max target difference" in stdout
    code, stdout, _ = run_cli(
        capsys, "run", "--strategy", str(out), "--level", "L1", "--episodes", "1", "--no-progress"
    )
    assert code == 0 and str(out) in stdout


def test_export_needs_an_onnx_name_and_a_policy(capsys, policy, tmp_path):
    code, _, err = run_cli(capsys, "export", str(policy), "--out", str(tmp_path / "x.pt"))
    assert code == 2 and ".onnx" in err
    code, _, err = run_cli(capsys, "export", str(tmp_path / "missing"), "--out", str(tmp_path / "x.onnx"))
    assert code == 2 and "missing" in err and err.count("\n") == 1
