"""``firescape ship-policy`` then ``run``/``replay`` by the shipped name, on a policy trained here."""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "policies"))
from policytools import train_tiny_run  # noqa: E402

from firescape.cli.main import main  # noqa: E402
from firescape.evaluation.fingerprint import _digest, parse_fingerprint  # noqa: E402
from firescape.policies.shipped import POLICY_DIR_ENV  # noqa: E402


@pytest.fixture(scope="module")
def shipped(tmp_path_factory: pytest.TempPathFactory):
    """A tiny from-scratch run of configs/train/rlr_optimized.yaml shipped as rlr-o (into a policy
    folder with no rlr-o/ yet) with ``firescape ship-policy``; yields its folder."""
    root = tmp_path_factory.mktemp("cli-shipped")
    run = train_tiny_run(root / "results", config="rlr_optimized")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv(POLICY_DIR_ENV, str(root / "policies"))
        argv = ["ship-policy", str(run), "--name", "rlr-o", "--eval-episodes", "1", "--levels", "L1"]
        code = main([*argv, "--no-progress"])
        assert code == 0
        yield root / "policies" / "rlr-o"


def test_ship_policy_writes_the_policy_and_its_card(shipped):
    assert sorted(p.name for p in shipped.iterdir()) == ["card.md", "card.yaml", "policy.pt"]
    assert "| rlr-o | L1 | 1 |" in (shipped / "card.md").read_text()
    assert "from scratch" in (shipped / "card.md").read_text()


def test_run_by_the_names_labels_rows_by_name_and_digests_the_shipped_file(shipped, tmp_path, capsys):
    out = tmp_path / "rows.csv"
    argv = ["run", "--strategy", "rlr", "rlr-o:deterministic", "--level", "L1", "--episodes", "1"]
    assert main([*argv, "--out", str(out), "--no-progress"]) == 0
    printed = capsys.readouterr().out
    assert "rlr-o:deterministic" in printed and str(shipped) not in printed
    with out.open() as fh:
        rows = list(csv.DictReader(fh))
    assert [r["strategy"] for r in rows] == ["rlr", "rlr-o:deterministic"]
    digest = _digest((shipped / "policy.pt").read_bytes())
    assert all(parse_fingerprint(r["inputs"])["strategy"] == digest for r in rows)


def test_replay_of_a_shipped_name_writes_an_html_page(shipped, tmp_path, capsys):
    out = tmp_path / "replay.html"
    assert main(["replay", "--strategy", "rlr", "--level", "L1", "--out", str(out)]) == 0
    assert out.stat().st_size > 10_000 and out.read_text().lstrip().lower().startswith("<!doctype html")
    assert capsys.readouterr().out.startswith("rlr on L1, seed 0: survival")


def test_a_name_that_ships_no_policy_is_a_one_line_error(monkeypatch, tmp_path, capsys):
    monkeypatch.setenv(POLICY_DIR_ENV, str(tmp_path))
    assert main(["run", "--strategy", "greedy", "rlr-b", "--level", "L1", "--episodes", "1"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert "'rlr-b'" in err and "no trained policy ships for it in this release" in err
    assert "firescape train configs/train/rlr_basic.yaml" in err and "firescape ship-policy" in err
    assert main(["replay", "--strategy", "rlr", "--out", str(tmp_path / "r.html")]) == 2
    assert "'rlr' (rlr-o)" in capsys.readouterr().err
    assert main(["run", "--strategy", "arlr-o-clone", "--level", "L1", "--episodes", "1"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "configs/train/shipped/arlr_optimized.yaml" in err


def test_ship_policy_refuses_a_bad_name_or_folder_in_one_line(tmp_path, capsys):
    assert main(["ship-policy", str(tmp_path), "--name", "rlr"]) == 2
    assert capsys.readouterr().err.startswith("firescape: error: --name 'rlr': expected one of rlr-b")
    assert main(["ship-policy", str(tmp_path / "nope"), "--name", "rlr-b"]) == 2
    assert "no such run folder" in capsys.readouterr().err


def test_the_package_plays_the_clones_by_name(tmp_path, monkeypatch, capsys):
    monkeypatch.delenv(POLICY_DIR_ENV, raising=False)
    out = tmp_path / "rows.csv"
    argv = ["run", "--strategy", "rlr-b-clone", "arlr-b-clone:deterministic", "--level", "L1"]
    assert main([*argv, "--episodes", "1", "--out", str(out), "--no-progress"]) == 0
    with out.open() as fh:
        rows = list(csv.DictReader(fh))
    assert [r["strategy"] for r in rows] == ["rlr-b-clone", "arlr-b-clone:deterministic"]
    assert all(0 <= float(r["survival_rate"]) <= 1 for r in rows)
