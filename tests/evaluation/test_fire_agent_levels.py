"""A trained fire agent as a fire mode by name (``fire-agent:NAME``) in run, replay and the runner:
scripted and learned strategies against it, bit-for-bit episodes from a seed, clear errors."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import torch

from firescape.building import default_building
from firescape.cli.main import main
from firescape.env.config import EnvConfig
from firescape.env.firescape_env import FirescapeEnv
from firescape.evaluation.runner import read_results, run_episodes
from firescape.rl.fire_agent import fire_agent_dict, fire_env_settings, save_fire_agent
from firescape.rl.models import FireActorCritic, NetworkSettings, ObsSpec, RobotActor
from firescape.rl.policy_io import policy_dict, save_torch
from firescape.sim.fire import LevelError
from firescape.viz.record import record_episode

PEOPLE = 12
SEEDS = range(1_000_000, 1_000_002)


def tiny_fire_agent(path: Path, seed: int = 0) -> Path:
    cfg = EnvConfig.from_kwargs(fire="adversary", population=PEOPLE)
    space = FirescapeEnv(cfg).observation_space("fire")
    torch.manual_seed(seed)
    model = FireActorCritic(
        ObsSpec(tuple(space["grid"].shape), int(space["vector"].shape[0])),
        NetworkSettings(hidden_units=16, num_layers=1, normalize=False, memory_size=0),
    )
    path.parent.mkdir(parents=True, exist_ok=True)
    return save_fire_agent(fire_agent_dict(model, fire_env_settings(cfg), 5, trained_against="greedy"), path)


def tiny_robot_policy(path: Path) -> Path:
    space = FirescapeEnv(fire="random", population=PEOPLE).observation_space("robot_0")
    torch.manual_seed(3)
    actor = RobotActor(
        ObsSpec(tuple(space["grid"].shape), int(space["vector"].shape[0])),
        NetworkSettings(32, 1, memory_size=8),
    )
    save_torch(policy_dict(actor.eval(), {"population": PEOPLE, "robot_command": "learned"}, 1), path)
    return path


def _same(a: dict, b: dict) -> bool:
    return all((isinstance(a[k], float) and math.isnan(a[k]) and math.isnan(b[k])) or a[k] == b[k] for k in a)


@pytest.fixture
def shipped(tmp_path, monkeypatch) -> str:
    """A fire agent shipped as 'demo' in a fire-agent folder of the test's own."""
    folder = tmp_path / "fire_agents"
    tiny_fire_agent(folder / "demo" / "fire_agent.pt")
    monkeypatch.setenv("FIRESCAPE_FIRE_AGENT_DIR", str(folder))
    return "fire-agent:demo"


def test_the_same_seed_gives_the_same_episodes_bit_for_bit_against_a_fire_agent(shipped, tmp_path):
    policy = str(tiny_robot_policy(tmp_path / "robots.pt"))
    strategies = ["none", "greedy", policy]
    one = run_episodes(default_building(), strategies, [shipped], SEEDS, population=PEOPLE, progress=False)
    two = run_episodes(default_building(), strategies, [shipped], SEEDS, population=PEOPLE, progress=False)
    assert len(one) == 6
    for a, b in zip(one, two, strict=True):
        assert _same(a, b)
        assert a["level"] == "fire-agent:demo"
    greedy = [r for r in one if r["strategy"] == "greedy"]
    metrics = ("spread_fires", "difficulty", "duration_s", "global_health")
    assert any(greedy[0][m] != greedy[1][m] for m in metrics), "two seeds gave the same episode"
    mode = run_episodes(
        default_building(), ["greedy"], [shipped + ":deterministic"], SEEDS, population=PEOPLE, progress=False
    )
    again = run_episodes(
        default_building(), ["greedy"], [shipped + ":deterministic"], SEEDS, population=PEOPLE, progress=False
    )
    assert all(_same(a, b) for a, b in zip(mode, again, strict=True))


def test_a_fire_agent_by_name_plays_in_run_and_replay_the_same_episode(shipped, tmp_path, capsys):
    out = tmp_path / "runs.csv"
    argv = ["run", "--strategy", "greedy", "--level", shipped, "--episodes", "1", "--seed", str(SEEDS.start)]
    assert main([*argv, "--population", str(PEOPLE), "--out", str(out), "--no-progress"]) == 0
    row = read_results(out)[0]
    assert row["level"] == "fire-agent:demo"
    trace = record_episode(default_building(), "greedy", shipped, SEEDS.start, population=PEOPLE)
    result = trace.to_dict()["result"]
    assert result["survival_rate"] == row["survival_rate"]
    assert result["spread_fires"] == row["spread_fires"]
    html = tmp_path / "replay.html"
    argv = ["replay", "--strategy", "greedy", "--level", shipped, "--seed", str(SEEDS.start)]
    assert main([*argv, "--population", str(PEOPLE), "--out", str(html)]) == 0
    assert html.is_file()
    assert "fire-agent:demo" in capsys.readouterr().out


def test_a_fire_agent_path_plays_as_a_level_and_a_changed_agent_is_noticed_on_resume(tmp_path):
    agent = tiny_fire_agent(tmp_path / "run" / "fire_agent.pt")
    out = tmp_path / "runs.csv"
    level = f"fire-agent:{agent.parent}"  # a run folder: its fire_agent.pt
    run_episodes(
        default_building(), ["none"], [level], SEEDS, population=PEOPLE, csv_path=out, progress=False
    )
    tiny_fire_agent(agent, seed=1)  # another agent in the same place
    with pytest.raises(ValueError, match="other inputs: the level"):
        run_episodes(
            default_building(),
            ["none"],
            [level],
            SEEDS,
            population=PEOPLE,
            csv_path=out,
            resume=True,
            progress=False,
        )


def test_a_bad_fire_agent_name_is_refused_naming_it_and_the_shipped_agents(shipped, capsys):
    with pytest.raises(LevelError, match=r"'fire-agent:nope'.*shipped fire agents: demo"):
        run_episodes(default_building(), ["greedy"], ["fire-agent:nope"], SEEDS, progress=False)
    code = main(
        ["run", "--strategy", "greedy", "--level", "fire-agent:nope", "--episodes", "1", "--no-progress"]
    )
    assert code != 0
    err = capsys.readouterr().err
    assert "fire-agent:nope" in err and "demo" in err


def test_a_fire_agent_trained_on_another_head_count_is_refused_naming_its_file(shipped):
    with pytest.raises(LevelError, match=r"fire_agent\.pt: the fire agent expects observations"):
        run_episodes(default_building(), ["greedy"], [shipped], SEEDS, population=PEOPLE + 3, progress=False)


def test_a_shipped_fire_agent_has_its_card_and_plays_by_its_name(tmp_path, monkeypatch):
    from firescape.evaluation.fire_shipping import ship_fire_agent
    from firescape.policies.fire_agents import load_fire_agent_card
    from firescape.rl.fire_trainer import FireTrainConfig, train_fire

    monkeypatch.setenv("FIRESCAPE_FIRE_AGENT_DIR", str(tmp_path / "shipped"))
    cfg = FireTrainConfig.from_dict(
        {
            "against": "none",
            "env": {"population": PEOPLE},
            "fire": {"batch_size": 8, "buffer_size": 16, "network": {"hidden_units": 16, "num_layers": 1}},
            "num_envs": 2,
            "max_steps": 32,
            "summary_freq": 16,
        }
    )
    run = train_fire(cfg, tmp_path / "vs-none", progress=False)
    folder = ship_fire_agent(run, "vs-none", note="a test", episodes=2, strategies=["none"], progress=False)
    card = load_fire_agent_card("vs-none")
    assert card["trained_against"] == "none" and card["training"]["env_steps"] >= 32
    assert [r["fire"] for r in card["evaluation"]["rows"]] == ["fire-agent:vs-none", "random"]
    assert card["reward_curve"] and card["reward_curve"][0]["step"] >= 16
    assert (folder / "card.md").read_text().startswith("# Fire agent `vs-none`")
    rows = run_episodes(
        default_building(),
        ["none"],
        ["fire-agent:vs-none"],
        range(1_000_000, 1_000_002),
        population=PEOPLE,
        progress=False,
    )
    shipped = card["evaluation"]["rows"][0]
    assert shipped["survival_pct"] == pytest.approx(100 * sum(r["survival_rate"] for r in rows) / 2, abs=1e-3)


def test_an_arlr_runs_co_trained_fire_agent_ships_and_plays_by_its_name(tmp_path, monkeypatch):
    from firescape.evaluation.fire_shipping import ship_fire_agent
    from firescape.policies.fire_agents import load_fire_agent_card
    from firescape.rl.config import TrainConfig
    from firescape.rl.trainer import train

    monkeypatch.setenv("FIRESCAPE_FIRE_AGENT_DIR", str(tmp_path / "shipped"))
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
            "seed": 2,
        }
    )
    run = train(cfg, tmp_path / "arlr", progress=False)
    ship_fire_agent(run, "arlr-adversary", episodes=1, strategies=["none"], progress=False)
    card = load_fire_agent_card("arlr-adversary")
    assert card["trained_against"] == "co-trained"
    newest = sorted((run / "checkpoints").glob("step-*.pt"), key=lambda p: int(p.stem.split("-")[1]))[-1]
    assert card["training"]["updates"] == torch.load(newest, weights_only=True)["fire_updates"] >= 1
    rows = run_episodes(
        default_building(),
        ["greedy"],
        ["fire-agent:arlr-adversary"],
        range(1),
        population=PEOPLE,
        progress=False,
    )
    assert rows[0]["level"] == "fire-agent:arlr-adversary"
