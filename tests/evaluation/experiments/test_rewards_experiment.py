"""The reward-function comparison (Fig. 4) with a fake trainer that writes synthetic TensorBoard scalars."""

from __future__ import annotations

import csv
import re
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

from firescape.cli.main import main
from firescape.evaluation.experiments import rewards
from firescape.evaluation.experiments.exp2 import ExperimentConfigError
from firescape.evaluation.experiments.rewards import (
    GROUP_REWARD,
    align_curves,
    load_rewards_config,
    read_scalars,
    rewards_config_from_dict,
    run_dir_for,
    run_rewards,
)

SHIPPED = Path(__file__).parents[3] / "configs" / "experiments" / "rewards.yaml"


def curve_value(method: str, seed: int, step: int) -> float:
    """The synthetic group reward of a run, as float32 (what TensorBoard stores)."""
    slope = 2.0 if method.endswith("O") else 1.0
    return float(np.float32(slope * step + 37.0 * seed + 25.0 * np.sin(step / 90.0 + seed)))


def write_scalars(run_dir: Path, method: str, seed: int, steps, *, survival: bool = True) -> None:
    from torch.utils.tensorboard import SummaryWriter

    writer = SummaryWriter(log_dir=str(run_dir / "tensorboard"))
    for step in steps:
        writer.add_scalar(GROUP_REWARD, curve_value(method, seed, step), global_step=step)
        writer.add_scalar(
            "Environment/Cumulative Reward", curve_value(method, seed, step) / 3, global_step=step
        )
        if survival:
            writer.add_scalar("Evacuation/Survival Rate", 0.5 + seed / 100, global_step=step)
    writer.close()


class FakeTrainer:
    """Stands in for firescape.rl.trainer.train: logs scalars every ``interval(seed)`` steps up to
    max_steps and writes the policy.pt marker; records its calls."""

    def __init__(self, interval=lambda seed: 100) -> None:
        self.calls: list[dict] = []
        self.interval = interval

    def __call__(
        self, config_path, run_dir, *, seed=0, max_steps=None, num_envs=None, resume=False, force=False
    ):
        run_dir = Path(run_dir)
        method = run_dir.name.rsplit("-seed", 1)[0]
        self.calls.append(
            {
                "config": Path(config_path),
                "run_dir": run_dir,
                "seed": seed,
                "max_steps": max_steps,
                "num_envs": num_envs,
                "resume": resume,
                "method": method,
            }
        )
        write_scalars(run_dir, method, seed, range(0, (max_steps or 1000) + 1, self.interval(seed)))
        (run_dir / "policy.pt").write_bytes(b"fake policy")
        return run_dir


@pytest.fixture
def train_configs(tmp_path: Path) -> dict[str, str]:
    out = {}
    for name in ("RLR-B", "ARLR-O"):
        path = tmp_path / "train" / f"{name}.yaml"
        path.parent.mkdir(exist_ok=True)
        path.write_text("# a training config\n")
        out[name] = str(path)
    return out


def _read_csv(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def test_the_mean_curve_and_its_sem_bands_equal_numpy_and_scipy(train_configs, tmp_path: Path) -> None:
    config = rewards_config_from_dict({"methods": train_configs, "runs": 3, "seed": 4, "max_steps": 600})
    result = run_rewards(config, tmp_path / "out", trainer=FakeTrainer(), progress=False)
    steps = np.arange(0, 601, 100)
    for method in train_configs:
        c = result["curves"][GROUP_REWARD][method]
        expected = np.array([[curve_value(method, seed, s) for s in steps] for seed in (4, 5, 6)])
        assert c["seeds"] == [4, 5, 6]
        np.testing.assert_array_equal(c["grid"], steps)
        np.testing.assert_allclose(c["values"], expected)
        np.testing.assert_allclose(c["mean"], np.mean(expected, axis=0))
        np.testing.assert_allclose(c["sem"], stats.sem(expected, axis=0))
        np.testing.assert_allclose(c["sem"], np.std(expected, axis=0, ddof=1) / np.sqrt(3))
        row = next(e for e in result["table"] if e["scalar"] == GROUP_REWARD and e["method"] == method)
        assert row["final_step"] == 600 and row["runs"] == 3
        assert row["final_mean"] == pytest.approx(expected[:, -1].mean())
        assert row["final_sem"] == pytest.approx(stats.sem(expected[:, -1]))
        assert row["best_mean"] == pytest.approx(expected.mean(axis=0).max())
    # the mean curves file holds the same numbers
    means = [r for r in _read_csv(tmp_path / "out" / "mean_curves.csv") if r["scalar"] == GROUP_REWARD]
    arlr = [r for r in means if r["method"] == "ARLR-O"]
    np.testing.assert_allclose(
        [float(r["sem"]) for r in arlr], result["curves"][GROUP_REWARD]["ARLR-O"]["sem"]
    )
    # one run: no SEM (NaN), as statistics.mean_sem
    one = run_rewards(
        rewards_config_from_dict({"methods": train_configs, "runs": 1, "max_steps": 200}),
        tmp_path / "one",
        trainer=FakeTrainer(),
        progress=False,
    )
    assert np.isnan(one["curves"][GROUP_REWARD]["RLR-B"]["sem"]).all()


def test_curves_with_different_step_grids_are_aligned_on_the_common_range() -> None:
    a = np.array([[0.0, 100, 200, 300, 400], [0.0, 10, 20, 30, 40]])
    b = np.array([[50.0, 250, 450], [5.0, 25, 45]])
    grid, values = align_curves([a, b])
    np.testing.assert_array_equal(grid, [50, 100, 200, 250, 300, 400])
    np.testing.assert_allclose(values[0], np.interp(grid, a[0], a[1]))
    np.testing.assert_allclose(values[1], np.interp(grid, b[0], b[1]))
    np.testing.assert_allclose(values[0], [5, 10, 20, 25, 30, 40])
    grid, values = align_curves([np.array([[0.0, 10], [1.0, 2]]), np.array([[20.0, 30], [1.0, 2]])])
    assert len(grid) == 0


def test_runs_logging_at_different_steps_share_one_grid_per_method(train_configs, tmp_path: Path) -> None:
    config = rewards_config_from_dict({"methods": train_configs, "runs": 2, "max_steps": 600})
    trainer = FakeTrainer(interval=lambda seed: 100 if seed == 0 else 150)  # 0..600 and 0..600 by 150
    result = run_rewards(config, tmp_path, trainer=trainer, progress=False)
    c = result["curves"][GROUP_REWARD]["RLR-B"]
    np.testing.assert_array_equal(c["grid"], [0, 100, 150, 200, 300, 400, 450, 500, 600])
    exact = [curve_value("RLR-B", 1, s) for s in (0, 150, 300, 450, 600)]
    np.testing.assert_allclose(c["values"][1][[0, 2, 4, 6, 8]], exact)
    rows = [
        r
        for r in _read_csv(tmp_path / "curves.csv")
        if r["scalar"] == GROUP_REWARD and r["method"] == "RLR-B"
    ]
    steps = {seed: [int(r["step"]) for r in rows if r["seed"] == seed] for seed in ("0", "1")}
    assert steps["0"] == steps["1"] == list(c["grid"])


def test_a_resumed_run_that_logs_a_step_twice_keeps_its_latest_value_and_fire_scalars_are_left_out(
    tmp_path: Path,
) -> None:
    write_scalars(tmp_path, "RLR-B", 0, [0, 100, 200])
    from torch.utils.tensorboard import SummaryWriter

    writer = SummaryWriter(log_dir=str(tmp_path / "tensorboard"))  # a second event file
    writer.add_scalar(GROUP_REWARD, -1.0, global_step=200)
    writer.add_scalar(GROUP_REWARD, -2.0, global_step=300)
    writer.close()
    fire = SummaryWriter(log_dir=str(tmp_path / "tensorboard" / "fire"))  # the adversary's own scalars
    fire.add_scalar("Environment/Cumulative Reward", 999.0, global_step=100)
    fire.close()
    scalars = read_scalars(tmp_path)
    np.testing.assert_array_equal(scalars[GROUP_REWARD][0], [0, 100, 200, 300])
    assert 999.0 not in scalars["Environment/Cumulative Reward"][1]
    np.testing.assert_allclose(scalars[GROUP_REWARD][1][2:], [-1.0, -2.0])
    assert "Evacuation/Global Health" not in scalars  # absent scalars are simply missing


def test_a_finished_run_is_not_retrained_and_an_unfinished_one_is_resumed(
    train_configs, tmp_path: Path
) -> None:
    config = rewards_config_from_dict(
        {"methods": {"RLR-B": train_configs["RLR-B"]}, "runs": 3, "max_steps": 300}
    )
    finished, unfinished, new = (run_dir_for(tmp_path, "RLR-B", seed) for seed in (0, 1, 2))
    FakeTrainer()(train_configs["RLR-B"], finished, seed=0, max_steps=300)
    write_scalars(unfinished, "RLR-B", 1, [0, 100])  # interrupted: events, no policy.pt
    trainer = FakeTrainer()
    result = run_rewards(config, tmp_path, trainer=trainer, progress=False)
    assert [(c["seed"], c["resume"]) for c in trainer.calls] == [(1, True), (2, False)]
    assert [c["run_dir"] for c in trainer.calls] == [unfinished, new]
    assert [r["state"] for r in result["records"]] == ["finished", "unfinished", "new"]
    assert result["curves"][GROUP_REWARD]["RLR-B"]["seeds"] == [0, 1, 2]
    # a rerun trains nothing
    again = FakeTrainer()
    run_rewards(config, tmp_path, trainer=again, progress=False)
    assert again.calls == []


def test_a_missing_training_config_is_an_error_naming_the_method(tmp_path: Path) -> None:
    config = rewards_config_from_dict({"methods": {"RLR-O": str(tmp_path / "nope.yaml")}, "runs": 1})
    with pytest.raises(ExperimentConfigError, match="RLR-O.*nope.yaml"):
        run_rewards(config, tmp_path / "out", trainer=FakeTrainer(), progress=False)


def test_the_cli_subcommand_with_a_fake_trainer_writes_the_csv_plot_and_report(
    train_configs, tmp_path: Path, monkeypatch, capsys
) -> None:
    trainer = FakeTrainer()
    monkeypatch.setattr(rewards, "_default_trainer", lambda: trainer)
    config = tmp_path / "rewards.yaml"
    methods = "".join(f"  {name}: {path}\n" for name, path in train_configs.items())
    config.write_text(f"experiment: rewards\nmethods:\n{methods}runs: 5\nseed: 0\nmax_steps: 10000\n")
    out = tmp_path / "out"
    argv = [
        "experiment",
        "rewards",
        "--config",
        str(config),
        "--out",
        str(out),
        "--runs",
        "2",
        "--seed",
        "3",
        "--max-steps",
        "400",
        "--num-envs",
        "2",
        "--methods",
        "ARLR-O",
        "--no-progress",
    ]
    assert main(argv) == 0
    printed = capsys.readouterr().out
    assert "# Reward-function comparison (Fig. 4)" in printed and "over 10000" in printed
    assert [(c["method"], c["seed"], c["max_steps"], c["num_envs"]) for c in trainer.calls] == [
        ("ARLR-O", 3, 400, 2),
        ("ARLR-O", 4, 400, 2),
    ]
    for name in (
        "curves.csv",
        "mean_curves.csv",
        "summary.csv",
        "rewards.png",
        "rewards.svg",
        "scalars.png",
        "scalars.svg",
        "report.md",
        "config.yaml",
    ):
        assert (out / name).stat().st_size > 0, name
    assert (out / "rewards.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert b"<svg" in (out / "rewards.svg").read_bytes()[:1000]
    rows = _read_csv(out / "curves.csv")
    assert set(rows[0]) == {"method", "seed", "scalar", "step", "value"}
    assert {r["seed"] for r in rows} == {"3", "4"} and {r["method"] for r in rows} == {"ARLR-O"}
    assert "| ARLR-O |" in (out / "report.md").read_text()
    # rates are shown to three decimals (0.535 ± 0.005, not 0.5 ± 0.0)
    assert re.search(
        r"\| Evacuation/Survival Rate \| ARLR-O \| 2 \| 0\.\d{3} ± 0\.\d{3} ", (out / "report.md").read_text()
    )
    assert "max_steps: 400" in (out / "config.yaml").read_text()
    # rerunning keeps the finished runs
    assert main(argv) == 0 and len(trainer.calls) == 2
    # options of the other experiments are refused
    assert main(["experiment", "rewards", "--out", str(out), "--episodes", "3"]) == 2
    assert "unrecognized arguments: --episodes" in capsys.readouterr().err
    assert main(["experiment", "exp2", "--out", str(out), "--runs", "3"]) == 2
    assert "unrecognized arguments: --runs" in capsys.readouterr().err
    assert main(["experiment", "rewards", "--config", str(config), "--out", str(out), "--methods", "XX"]) == 2
    assert "unknown method 'XX'" in capsys.readouterr().err


def test_a_bad_config_key_errors_naming_the_file_and_the_key(tmp_path: Path, capsys) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("experiment: rewards\nrunz: 3\n")
    with pytest.raises(ExperimentConfigError, match=r"bad\.yaml: unknown key 'runz'"):
        load_rewards_config(bad)
    assert main(["experiment", "rewards", "--config", str(bad), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "bad.yaml" in err and "'runz'" in err
    for text, key in (("runs: 0", "runs"), ("methods: [RLR-B]", "methods"), ("max_steps: -5", "max_steps")):
        bad.write_text(f"experiment: rewards\n{text}\n")
        with pytest.raises(ExperimentConfigError, match=rf"bad\.yaml: key '{key}'"):
            load_rewards_config(bad)


def test_the_shipped_config_names_the_four_methods_with_five_runs() -> None:
    config = load_rewards_config(SHIPPED)
    assert list(config.methods) == ["RLR-B", "RLR-O", "ARLR-B", "ARLR-O"]
    assert config.methods["ARLR-O"] == "configs/train/arlr_optimized.yaml"
    assert (config.runs, config.seed) == (5, 0)
    assert config == rewards_config_from_dict({})  # the CLI's defaults without --config
    assert load_rewards_config(SHIPPED, runs=2, max_steps=50).runs == 2


def test_a_curve_logged_at_one_step_is_drawn_as_a_point(tmp_path) -> None:
    import numpy as np
    from PIL import Image

    from firescape.evaluation.experiments.rewards import plot_curves

    one = {"grid": np.array([64]), "mean": np.array([5.0]), "sem": np.array([np.nan]), "seeds": [0]}
    paths = plot_curves(
        {"Environment/Group Cumulative Reward": {"RLR-B": one}}, ["RLR-B"], tmp_path / "c", title="t"
    )
    png = np.asarray(Image.open(next(p for p in paths if p.suffix == ".png")).convert("RGB")).astype(int)
    blue = np.array([31, 119, 180])  # matplotlib's first colour
    legend_and_point = np.sum(np.all(np.abs(png - blue) < 30, axis=-1))
    empty = plot_curves({"Environment/Group Cumulative Reward": {}}, ["RLR-B"], tmp_path / "e", title="t")
    png_empty = np.asarray(Image.open(next(p for p in empty if p.suffix == ".png")).convert("RGB")).astype(
        int
    )
    # the legend sample alone is about 50 such pixels; the marker and its error bar add over 100
    assert legend_and_point > 120 + np.sum(np.all(np.abs(png_empty - blue) < 30, axis=-1))


def test_a_runs_curves_show_its_critics_explained_variance_beside_its_rewards(tmp_path, monkeypatch) -> None:
    from torch.utils.tensorboard import SummaryWriter

    run = tmp_path / "rlr-o"
    writer = SummaryWriter(str(run / "tensorboard"))
    for step in (1000, 2000, 3000):
        writer.add_scalar(GROUP_REWARD, float(step), step)
        writer.add_scalar("Policy/Value Explained Variance", step / 4000.0, step)
        writer.add_scalar("Policy/Baseline Explained Variance", step / 5000.0, step)
        writer.add_scalar("Losses/Value Loss", 1.0, step)  # not a curve panel
    writer.close()
    seen = {}

    def capture(curves, methods, stem, *, title):
        seen.update(curves)
        return []

    monkeypatch.setattr(rewards, "plot_curves", capture)
    rewards.plot_runs([run], tmp_path / "curves")
    assert list(seen) == [GROUP_REWARD, *rewards.CRITIC_SCALARS]
    np.testing.assert_allclose(seen["Policy/Value Explained Variance"]["rlr-o"]["mean"], [0.25, 0.5, 0.75])
