"""Demonstrations from the scripted robots (the planner's by default) and behavioural cloning
(ML-Agents' ``behavioral_cloning``)."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from test_trainer import tiny

from firescape.rl.demos import DemoError, load_demos, record_demos
from firescape.rl.trainer import Trainer, train

ENV = {"fire": "random", "population": 12}


@pytest.fixture(scope="module")
def demo_file(tmp_path_factory: pytest.TempPathFactory):
    path = tmp_path_factory.mktemp("demos") / "planner.npz"
    record_demos(2, path, env=ENV, seed=0)
    return path


def _bc_config(path, learning_rate: float = 3e-4, **bc):
    base = tiny()
    robots = {
        "learning_rate": learning_rate,
        "batch_size": 64,
        "buffer_size": 192,
        "time_horizon": 8,
        "network": {"hidden_units": 32, "num_layers": 1, "memory_size": 16, "sequence_length": 4},
        "behavioral_cloning": {"demo_path": str(path), "batch_size": 16, **bc},
    }
    data = base.to_dict()
    data["robots"] = robots
    data.pop("fire")
    return type(base).from_dict(data)


def test_recorded_demos_load_without_pickle_and_hold_the_planners_decisions(demo_file):
    demos = load_demos(demo_file)
    with np.load(demo_file, allow_pickle=False) as data:
        assert {"grid", "vector", "alive", "target", "command", "starts", "meta"} <= set(data.files)
    assert demos.steps > 10 and demos.starts.sum() == 2 and demos.starts[0]
    assert demos.grid.dtype == np.uint8 and demos.alive.any(axis=1).all()
    assert np.abs(demos.target).max() <= 1.0 and set(np.unique(demos.command)) <= {0, 1, 2}
    assert demos.meta["episodes"] == 2 and demos.meta["format"] == "firescape-demos v1"
    assert 0.0 <= demos.meta["teacher_survival"] <= 1.0
    assert demos.meta["parts"][-1]["teacher"] == "planner"
    assert demos.meta["seeds"] == [10**9, 10**9 + 1]  # training seeds, as training plays


def test_cloning_the_planners_demos_lowers_the_bc_loss(demo_file, tmp_path):
    cfg = _bc_config(demo_file, learning_rate=3e-3, warm_start_epochs=30)
    trainer = Trainer(cfg, tmp_path / "run", progress=False)
    trainer.venv.close()
    bc = trainer.bc
    batch = bc._batch(bc._sequences)
    with torch.no_grad():
        before = float(bc.loss(batch, torch.Generator().manual_seed(0)))
    bc.warm_start(torch.Generator().manual_seed(1), lambda msg: None)
    with torch.no_grad():
        after = float(bc.loss(batch, torch.Generator().manual_seed(0)))
    assert after < 0.8 * before, (before, after)


def test_a_run_with_behavioral_cloning_logs_its_loss_and_fades_it_out(demo_file, tmp_path):
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    cfg = _bc_config(demo_file, strength=0.5, steps=400, samples_per_update=64)
    run = train(cfg.replace(max_steps=640), tmp_path / "run", progress=False)
    logs = EventAccumulator(str(run / "tensorboard"))
    logs.Reload()
    strength = [e.value for e in logs.Scalars("Policy/BC Strength")]
    assert "Losses/Pretraining Loss" in logs.Tags()["scalars"]
    assert strength[0] == pytest.approx(0.5 * (1 - 192 / 3 / 400), abs=0.2) and strength[-1] == 0.0
    assert all(a >= b for a, b in zip(strength, strength[1:], strict=False))


def test_a_missing_demonstrations_file_is_an_error_naming_it(tmp_path):
    with pytest.raises(DemoError, match="nowhere.npz"):
        Trainer(_bc_config(tmp_path / "nowhere.npz"), tmp_path / "run", progress=False)


def test_demos_driven_by_a_learned_policy_are_labelled_by_the_planner_and_merge_onto_its_own(
    demo_file, tmp_path
):
    run = train(tiny(max_steps=192), tmp_path / "run", progress=False)
    out = tmp_path / "dagger.npz"
    record_demos(2, out, env=ENV, seed=7, driver=run / "policy.pt", merge=demo_file)
    again = tmp_path / "again.npz"
    record_demos(2, again, env=ENV, seed=7, driver=run / "policy.pt")
    first, merged, alone = load_demos(demo_file), load_demos(out), load_demos(again)
    n = first.steps
    assert merged.steps == n + alone.steps and merged.starts.sum() == 4
    assert np.array_equal(merged.target[:n], first.target) and np.array_equal(merged.vector[n:], alone.vector)
    assert [p["driver"] for p in merged.meta["parts"]] == ["planner", str(run / "policy.pt")]
    assert merged.meta["episodes"] == 4 and merged.meta["teacher_survival"] == first.meta["teacher_survival"]
    planner_alone, _ = record_demos(2, tmp_path / "g.npz", env=ENV, seed=7)
    # the learner moved the robots, so the episodes differ from the planner's own on the same seeds
    assert alone.steps != planner_alone.steps or not np.array_equal(alone.vector, planner_alone.vector)
    assert np.abs(alone.target).max() <= 1.0 and set(np.unique(alone.command)) <= {0, 1, 2}


def test_merging_demos_of_another_env_is_an_error_naming_the_file_and_keys(demo_file, tmp_path):
    with pytest.raises(DemoError, match=r"planner.npz.*population"):
        record_demos(1, tmp_path / "x.npz", env={**ENV, "population": 9}, seed=0, merge=demo_file)


def test_each_teacher_moves_and_labels_the_robots_and_is_named_in_the_file(tmp_path):
    path = tmp_path / "lookahead.npz"
    short = {**ENV, "sim": {"max_duration_s": 60.0}}
    demos, _ = record_demos(1, path, env=short, seed=0, teacher="lookahead")
    part = load_demos(path).meta["parts"][-1]
    assert part["teacher"] == part["driver"] == "lookahead" and part["episodes"] == 1
    assert demos.steps > 5 and np.abs(demos.target).max() <= 1.0
    planner, _ = record_demos(1, tmp_path / "planner.npz", env=short, seed=0)
    assert planner.meta["parts"][-1]["teacher"] == "planner"
    greedy, _ = record_demos(1, tmp_path / "greedy.npz", env=short, seed=0, teacher="greedy")
    assert greedy.meta["parts"][-1]["teacher"] == "greedy" and greedy.steps > 5
    # the paper's greedy and the planner are other robots: their labels differ on the same episode
    n = min(greedy.steps, planner.steps)
    assert not np.array_equal(greedy.target[:n], planner.target[:n])
    with pytest.raises(ValueError, match="unknown teacher 'oracle'"):
        record_demos(1, tmp_path / "x.npz", env=ENV, teacher="oracle")
