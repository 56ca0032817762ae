"""Fire-agent files (weights only, never code), the ARLR export of the co-trained adversary, and the
fire trainer against fixed robots: its strict config, its run folder and its exact resume."""

from __future__ import annotations

import os
import pickle
from pathlib import Path

import numpy as np
import pytest
import torch

from firescape.env.config import EnvConfig
from firescape.env.firescape_env import FirescapeEnv
from firescape.rl import fire_trainer
from firescape.rl.fire_agent import (
    CO_TRAINED,
    FIRE_AGENT_FILE,
    FireAgentFileError,
    FireAgentPlayer,
    fire_agent_dict,
    fire_env_settings,
    load_fire_agent,
    save_fire_agent,
)
from firescape.rl.fire_trainer import FireTrainConfig, StopRule, load_fire_train_config, train_fire
from firescape.rl.models import FireActorCritic, NetworkSettings, ObsSpec, RobotActor
from firescape.rl.policy_io import policy_dict, save_torch
from firescape.rl.trainer import RunFolderError, train
from firescape.sim.config import ConfigError

PEOPLE = 12
CONFIGS = Path(__file__).resolve().parents[2] / "configs" / "train"


def tiny_fire_agent(path: Path, seed: int = 0) -> Path:
    """A small random fire agent for the default building with 12 people."""
    cfg = EnvConfig.from_kwargs(fire="adversary", population=PEOPLE)
    space = FirescapeEnv(cfg).observation_space("fire")
    torch.manual_seed(seed)
    model = FireActorCritic(
        ObsSpec(tuple(space["grid"].shape), int(space["vector"].shape[0])),
        NetworkSettings(hidden_units=16, num_layers=1, normalize=False, memory_size=0),
    )
    return save_fire_agent(fire_agent_dict(model, fire_env_settings(cfg), 5, trained_against="greedy"), path)


def tiny_fire_config(**changes) -> FireTrainConfig:
    data = {
        "against": "greedy",
        "env": {"population": PEOPLE},
        "fire": {
            "batch_size": 8,
            "buffer_size": 16,
            "network": {"hidden_units": 16, "num_layers": 1, "normalize": False, "memory_size": 0},
        },
        "num_envs": 2,
        "workers": 0,
        "max_steps": 64,
        "checkpoint_interval": 20,
        "summary_freq": 16,
        "seed": 5,
    }
    data.update(changes)
    return FireTrainConfig.from_dict(data)


def test_a_fire_agent_file_loads_with_weights_only_into_the_same_network(tmp_path):
    path = tiny_fire_agent(tmp_path / "agent.pt")
    agent = load_fire_agent(path)
    saved = torch.load(path, weights_only=True)["model"]
    assert agent.model.state_dict().keys() == saved.keys()
    for key, value in agent.model.state_dict().items():
        assert torch.equal(value, saved[key])
    assert agent.trained_against == "greedy" and agent.step == 5
    assert agent.env["population"] == PEOPLE and agent.env["fire_sources"] == 8


def test_loading_a_fire_agent_never_runs_code_from_the_file(tmp_path):
    marker = tmp_path / "ran"

    class Payload:
        def __reduce__(self):
            return (os.system, (f"touch {marker}",))

    bad = tmp_path / "evil.pt"
    bad.write_bytes(pickle.dumps({"format": "firescape-fire-agent v1", "model": Payload()}, protocol=2))
    with pytest.raises(FireAgentFileError, match="evil.pt"):
        load_fire_agent(bad)
    assert not marker.exists()


def test_a_robot_policy_is_refused_as_a_fire_agent_naming_the_file(tmp_path):
    space = FirescapeEnv(fire="random", population=PEOPLE).observation_space("robot_0")
    actor = RobotActor(
        ObsSpec(tuple(space["grid"].shape), int(space["vector"].shape[0])), NetworkSettings(32, 1)
    )
    path = tmp_path / "robots.pt"
    save_torch(policy_dict(actor, {"population": PEOPLE}, 1), path)
    with pytest.raises(FireAgentFileError, match=r"robots\.pt: a robot policy, not a fire agent"):
        load_fire_agent(path)
    with pytest.raises(FireAgentFileError, match="no such fire-agent file"):
        load_fire_agent(tmp_path / "missing.pt")


def test_the_player_samples_from_the_episode_seed_and_the_mode_when_deterministic(tmp_path):
    agent = load_fire_agent(tiny_fire_agent(tmp_path / "agent.pt"))
    env = FirescapeEnv(fire="adversary", population=PEOPLE)
    obs, _ = env.reset(seed=4)
    one, two = FireAgentPlayer(agent), FireAgentPlayer(agent)
    one.reset(9)
    two.reset(9)
    a, b = one.act(obs["fire"]), two.act(obs["fire"])
    assert a["floor"] == b["floor"] and np.array_equal(a["position"], b["position"])
    two.reset(10)
    assert not np.array_equal(two.act(obs["fire"])["position"], a["position"])
    mode = FireAgentPlayer(agent, deterministic=True)
    mode.reset(1)
    first = mode.act(obs["fire"])
    mode.reset(2)
    again = mode.act(obs["fire"])
    assert first["floor"] == again["floor"] and np.array_equal(first["position"], again["position"])
    assert np.all(np.abs(first["position"]) <= 1.0)


def test_an_arlr_run_exports_its_co_trained_fire_agent_also_readable_from_its_checkpoint(tmp_path):
    from firescape.rl.config import TrainConfig

    cfg = TrainConfig.from_dict(
        {
            "env": {"fire": "adversary", "population": PEOPLE},
            "robots": {
                "batch_size": 64,
                "buffer_size": 96,
                "time_horizon": 8,
                "network": {"hidden_units": 32, "num_layers": 1, "memory_size": 16, "sequence_length": 4},
            },
            "fire": {"batch_size": 16, "network": {"hidden_units": 16, "num_layers": 1}},
            "adversarial": {"solver_updates_per_generator_update": 1},
            "num_envs": 2,
            "workers": 0,
            "max_steps": 96,
            "checkpoint_interval": 1000,
            "summary_freq": 1000,
            "seed": 1,
        }
    )
    run = train(cfg, tmp_path / "arlr", progress=False)
    exported = load_fire_agent(run / FIRE_AGENT_FILE)
    assert exported.trained_against == CO_TRAINED
    assert exported.step == torch.load(run / "policy.pt", weights_only=True)["step"]
    # from the newest checkpoint (rebuilt with the run's config.yaml): the same network
    (run / FIRE_AGENT_FILE).unlink()
    rebuilt = load_fire_agent(run)
    for key, value in exported.model.state_dict().items():
        assert torch.equal(value, rebuilt.model.state_dict()[key])


def test_the_fire_train_config_is_strict_and_needs_adversary_fire(tmp_path):
    with pytest.raises(ConfigError, match="agains"):
        FireTrainConfig.from_dict({"agains": "greedy"})
    with pytest.raises(ConfigError, match="env.fire.*adversary"):
        FireTrainConfig.from_dict({"env": {"fire": "random"}})
    with pytest.raises(ConfigError, match="memory_size"):
        FireTrainConfig.from_dict({"fire": {"network": {"memory_size": 8}}})
    shipped = load_fire_train_config(CONFIGS / "fire_greedy.yaml")
    assert shipped.against == "greedy" and shipped.env_config().robot_driver == "greedy"


def _weights(trainer) -> dict[str, torch.Tensor]:
    return {k: v.clone() for k, v in trainer.model.state_dict().items()}


def test_the_fire_trainer_resumes_to_the_same_updates_as_an_uninterrupted_run(tmp_path):
    cfg = tiny_fire_config()
    straight: list[tuple[int, dict]] = []
    train_fire(
        cfg, tmp_path / "a", progress=False, on_update=lambda t: straight.append((t.step, _weights(t)))
    )
    assert len(straight) >= 3

    class Stop(Exception):
        pass

    def stop(t):
        if t.updates == 2:  # past the first checkpoint (taken at the first update)
            raise Stop

    with pytest.raises(Stop):
        train_fire(cfg, tmp_path / "b", progress=False, on_update=stop)
    resumed: list[tuple[int, dict]] = []
    train_fire(
        cfg,
        tmp_path / "b",
        resume=True,
        progress=False,
        on_update=lambda t: resumed.append((t.step, _weights(t))),
    )
    assert resumed
    tail = straight[-len(resumed) :]
    assert [s for s, _ in tail] == [s for s, _ in resumed]
    for (_, a), (_, b) in zip(tail, resumed, strict=True):
        for key in a:
            assert torch.equal(a[key], b[key]), key
    final_a = load_fire_agent(tmp_path / "a" / FIRE_AGENT_FILE)
    final_b = load_fire_agent(tmp_path / "b" / FIRE_AGENT_FILE)
    for key, value in final_a.model.state_dict().items():
        assert torch.equal(value, final_b.model.state_dict()[key])
    assert final_a.trained_against == "greedy" and final_a.decisions > 0


def test_a_fire_run_folder_holds_its_config_checkpoints_logs_and_agent(tmp_path):
    run = train_fire(tiny_fire_config(), tmp_path / "run", progress=False)
    assert load_fire_train_config(run / "config.yaml") == tiny_fire_config()
    assert list((run / "checkpoints").glob("step-*.pt"))
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    acc = EventAccumulator(str(run / "tensorboard"))
    acc.Reload()
    tags = set(acc.Tags()["scalars"])
    for tag in (
        "Policy/Entropy",
        "Losses/Policy Loss",
        "Losses/Value Loss",
        "Environment/Cumulative Reward",
        "Environment/Steps per Second",
        "Evacuation/Survival Rate",
    ):
        assert tag in tags
    with pytest.raises(RunFolderError, match="--resume"):
        train_fire(tiny_fire_config(), run, progress=False)


def test_the_fire_trainer_trains_against_a_robot_policy_file(tmp_path):
    space = FirescapeEnv(fire="adversary", population=PEOPLE).observation_space("robot_0")
    torch.manual_seed(2)
    actor = RobotActor(
        ObsSpec(tuple(space["grid"].shape), int(space["vector"].shape[0])),
        NetworkSettings(32, 1, memory_size=8),
    )
    policy = tmp_path / "robots.pt"
    save_torch(policy_dict(actor.eval(), {"population": PEOPLE, "robot_command": "learned"}, 1), policy)
    run = train_fire(
        tiny_fire_config(against=str(policy), max_steps=48), tmp_path / "vs-policy", progress=False
    )
    agent = load_fire_agent(run)
    assert agent.trained_against == str(policy) and agent.decisions > 0
    with pytest.raises(ConfigError, match="'nobody' is neither a scripted strategy"):
        train_fire(tiny_fire_config(against="nobody"), tmp_path / "bad", progress=False)


def _flat_after(summaries: int, seen: list[list[dict]]):
    """A plateau test that records the curves it is shown and calls one flat from ``summaries`` on."""

    def verdict(rows):
        seen.append(list(rows))
        flat = len(rows) >= summaries
        return {"flat": flat, "change": 0.0, "change_ci95": [0.0, 0.0], "rise": 1.0}

    return verdict


def _logged_rewards(run: Path) -> list[tuple[int, float]]:
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    acc = EventAccumulator(str(run / "tensorboard"))
    acc.Reload()
    return [(e.step, e.value) for e in acc.Scalars("Environment/Cumulative Reward")]


def test_until_flat_stops_at_the_first_summary_whose_curve_is_flat_and_exports_the_agent(
    tmp_path, monkeypatch
):
    seen: list[list[dict]] = []
    monkeypatch.setattr(fire_trainer, "plateau", _flat_after(3, seen))
    cfg = tiny_fire_config(max_steps=400, stop="flat")
    assert cfg.stop is StopRule.FLAT
    run = train_fire(cfg, tmp_path / "flat", progress=False)
    agent = load_fire_agent(run / FIRE_AGENT_FILE)
    logged = _logged_rewards(run)
    assert len(seen[-1]) == 3 and agent.step == seen[-1][-1]["step"] < 400  # stopped at that summary
    assert [r["step"] for r in seen[-1]] == [step for step, _ in logged]
    assert [r["fire_reward"] for r in seen[-1]] == pytest.approx([v for _, v in logged], rel=1e-5)
    assert load_fire_train_config(run / "config.yaml").stop is StopRule.FLAT
    # stop: max_steps (the default) never asks
    seen.clear()
    run = train_fire(tiny_fire_config(), tmp_path / "steps", progress=False)
    assert not seen and load_fire_agent(run / FIRE_AGENT_FILE).step >= 64
    with pytest.raises(ConfigError, match="stop"):
        FireTrainConfig.from_dict({"stop": "never"})


def test_resuming_until_flat_tests_the_curve_of_the_whole_run_also_from_an_older_checkpoint(
    tmp_path, monkeypatch
):
    run = train_fire(tiny_fire_config(), tmp_path / "run", progress=False)
    before = _logged_rewards(run)
    newest = max((run / "checkpoints").glob("step-*.pt"), key=lambda p: int(p.stem.split("-")[1]))
    data = torch.load(newest, weights_only=True)
    assert [step for step, _ in data["reward_curve"]] == [step for step, _ in before]
    assert [v for _, v in data["reward_curve"]] == pytest.approx([v for _, v in before], rel=1e-5)
    del data["reward_curve"]  # as a checkpoint written before the curve was kept
    torch.save(data, newest)
    seen: list[list[dict]] = []
    monkeypatch.setattr(fire_trainer, "plateau", _flat_after(len(before) + 2, seen))
    train_fire(tiny_fire_config(), run, resume=True, max_steps=400, stop="flat", progress=False)
    first = seen[0]
    assert [r["step"] for r in first[: len(before)]] == [step for step, _ in before]
    assert len(seen[-1]) == len(before) + 2
    assert load_fire_agent(run / FIRE_AGENT_FILE).step < 400

