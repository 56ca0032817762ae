"""`firescape train` end to end on every shipped config: train, resume, export, run the policy, plot."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from firescape.cli.main import main
from firescape.rl.policy_io import load_policy

CONFIGS = Path(__file__).resolve().parents[2] / "configs" / "train"


@pytest.mark.parametrize("name", ["rlr_basic", "rlr_optimized", "arlr_basic", "arlr_optimized"])
def test_each_shipped_config_trains_resumes_exports_and_runs(tmp_path, capsys, name):
    results = tmp_path / "results"
    base = [
        "train",
        str(CONFIGS / f"{name}.yaml"),
        "--run-id",
        name,
        "--results",
        str(results),
        "--num-envs",
        "2",
        "--workers",
        "0",
        "--summary-freq",
        "64",
        "--no-progress",
    ]
    assert main([*base, "--max-steps", "128"]) == 0
    run = results / name
    assert (run / "policy.pt").is_file() and (run / "policy.onnx").is_file()
    assert load_policy(run).step == 128
    assert main(base + ["--max-steps", "128"]) == 2  # the folder exists: --resume or --force
    assert "--resume" in capsys.readouterr().err
    assert main([*base, "--max-steps", "256", "--resume"]) == 0
    assert load_policy(run).step == 256
    assert sorted(p.name for p in (run / "checkpoints").glob("*.pt")) == ["step-128.pt", "step-256.pt"]
    out = tmp_path / "rows.csv"
    code = main(
        ["run", "--strategy", str(run / "policy.pt"), "--level", "L1", "--episodes", "1", "--out", str(out)]
        + ["--no-progress"]
    )
    assert code == 0
    with out.open() as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 1 and rows[0]["strategy"] == str(run / "policy.pt")
    assert main(["curves", str(run), "--out", str(tmp_path / "curves")]) == 0
    assert (tmp_path / "curves.png").stat().st_size > 0


def test_train_collection_overlapped_is_saved_with_the_run_and_its_report_names_the_lag(tmp_path, capsys):
    from firescape.rl.config import Collection, load_train_config

    results = tmp_path / "results"
    args = ["train", str(CONFIGS / "rlr_basic.yaml"), "--run-id", "o", "--results", str(results)]
    args += ["--num-envs", "2", "--workers", "0", "--max-steps", "64", "--collection", "overlapped"]
    assert main([*args, "--no-progress"]) == 0
    assert load_train_config(results / "o" / "config.yaml").collection is Collection.OVERLAPPED
    assert "collection overlapped: the policy lag was at most 0 updates" in capsys.readouterr().out


def test_a_bad_training_config_is_a_one_line_error(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("robots:\n  batch_sise: 12\n")
    assert main(["train", str(bad), "--run-id", "x", "--results", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "bad.yaml" in err and "robots.batch_sise" in err


def test_record_demos_writes_a_demonstrations_file_and_refuses_another_suffix(tmp_path, capsys):
    from firescape.rl.demos import load_demos

    out = tmp_path / "demos.npz"
    assert main(["record-demos", "--episodes", "1", "--fire", "random", "--out", str(out)]) == 0
    assert "1 episodes" in capsys.readouterr().out
    assert load_demos(out).meta["episodes"] == 1
    assert main(["record-demos", "--episodes", "1", "--out", str(tmp_path / "demos.csv")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("firescape: error:") and "\n" not in err and "--out" in err


def test_record_demos_with_a_driver_that_is_not_a_policy_is_an_error_naming_it(tmp_path, capsys):
    bad = tmp_path / "notes.txt"
    bad.write_text("not a policy")
    args = ["record-demos", "--episodes", "1", "--fire", "random", "--driver", str(bad)]
    assert main([*args, "--out", str(tmp_path / "d.npz")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("firescape: error:") and "\n" not in err and "notes.txt" in err
    assert not (tmp_path / "d.npz").exists()


def test_train_fire_until_flat_stops_at_a_flat_curve_and_saves_the_rule(tmp_path, capsys, monkeypatch):
    import yaml

    from firescape.rl import fire_trainer
    from firescape.rl.fire_agent import load_fire_agent

    def flat_from_the_third_summary(rows):
        flat = len(rows) >= 3
        return {"flat": flat, "change": 1.0, "change_ci95": [-2.0, 4.0], "rise": 50.0}

    monkeypatch.setattr(fire_trainer, "plateau", flat_from_the_third_summary)
    config = tmp_path / "fire.yaml"
    tiny = {"batch_size": 8, "buffer_size": 16, "network": {"hidden_units": 16, "num_layers": 1}}
    config.write_text(
        yaml.safe_dump({"env": {"population": 12}, "fire": tiny, "num_envs": 2, "summary_freq": 16})
    )
    results = tmp_path / "results"
    base = ["train-fire", str(config), "--run-id", "flat", "--results", str(results), "--no-progress"]
    assert main([*base, "--max-steps", "4000", "--until-flat"]) == 0
    assert "flat over the last fifth at step 48" in capsys.readouterr().err
    saved = yaml.safe_load((results / "flat" / "config.yaml").read_text())
    assert saved["stop"] == "flat" and saved["max_steps"] == 4000

    # --no-until-flat on a resume sets the saved rule back: the run now goes on to --max-steps
    assert main([*base, "--resume", "--max-steps", "96", "--no-until-flat"]) == 0
    assert "flat over the last fifth" not in capsys.readouterr().err
    saved = yaml.safe_load((results / "flat" / "config.yaml").read_text())
    assert saved["stop"] == "max_steps" and saved["max_steps"] == 96
    assert load_fire_agent(results / "flat").step >= 96
