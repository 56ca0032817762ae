"""Learned strategies: a policy file played through FirescapeEnv by the evaluation runner."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from policytools import save_policy, tiny_actor

from firescape.building import default_building
from firescape.env.firescape_env import FirescapeEnv, episode_metrics
from firescape.evaluation import COLUMNS, read_results, run_episodes
from firescape.evaluation.fingerprint import changed_parts
from firescape.policies import make_strategy
from firescape.policies.learned import LearnedStrategy, LearnedStrategyError
from firescape.rl.policy_io import load_policy


@pytest.fixture(scope="module")
def policy(tmp_path_factory: pytest.TempPathFactory):
    return save_policy(tmp_path_factory.mktemp("run") / "policy.pt")


@pytest.fixture(scope="module")
def serial_rows(policy):
    return run_episodes(default_building(), str(policy), "L1", range(2), progress=False)


def test_a_learned_strategy_gives_rows_with_the_standard_columns(policy, serial_rows):
    assert [tuple(row) for row in serial_rows] == [COLUMNS, COLUMNS]
    assert [row["seed"] for row in serial_rows] == [0, 1]
    assert {row["strategy"] for row in serial_rows} == {str(policy)}
    assert {row["level"] for row in serial_rows} == {"L1"}
    scripted = run_episodes(default_building(), "none", "L1", range(1), progress=False)[0]
    for row in serial_rows:
        for column in COLUMNS:
            assert type(row[column]) is type(scripted[column]), column
        assert row["population"] == 60 and 0 <= row["survival_rate"] <= 1


def test_the_same_seed_gives_identical_rows(policy, serial_rows):
    again = run_episodes(default_building(), str(policy), "L1", range(2), progress=False)
    assert again == serial_rows


def test_two_workers_give_the_same_rows_as_a_serial_run(policy, serial_rows):
    parallel = run_episodes(default_building(), str(policy), "L1", range(2), progress=False, workers=2)
    assert parallel == serial_rows


def test_sampled_actions_differ_from_the_deterministic_mean_actions(policy, serial_rows):
    deterministic = run_episodes(
        default_building(), f"{policy}:deterministic", "L1", range(2), progress=False
    )
    assert {row["strategy"] for row in deterministic} == {f"{policy}:deterministic"}
    keys = ("survival_rate", "group_return", "evacuation_time_s")
    assert [[r[k] for k in keys] for r in deterministic] != [[r[k] for k in keys] for r in serial_rows]


def test_the_group_return_is_the_envs_cumulative_group_reward(policy):
    strategy = make_strategy(f"{policy}:deterministic")
    serial_rows = run_episodes(default_building(), f"{policy}:deterministic", "L1", range(1), progress=False)
    env = FirescapeEnv(fire="level", level="L1", training=False)
    obs, _ = env.reset(seed=0)
    loaded = load_policy(policy)
    state = {a: loaded.actor.initial_state(1) for a in env.agents}
    total = 0.0
    while env.agents:
        actions = {}
        for a in env.agents:
            tensors = {k: torch.from_numpy(v[None]) for k, v in obs[a].items()}
            with torch.no_grad():
                dist, state[a] = loaded.actor(tensors, state[a])
            mode = dist.mode()
            scale = loaded.actor.action_scale
            actions[a] = {
                "target": (mode.continuous[0].clamp(-scale, scale) / scale).numpy(),
                "command": int(mode.discrete[0, 0]),
            }
        obs, _, _, _, infos = env.step(actions)
        total += next(iter(infos.values()))["group_reward"] if infos else 0.0
    episode = next(episode_metrics(info) for info in infos.values() if info["episode_over"])
    assert isinstance(strategy, LearnedStrategy)
    assert serial_rows[0]["group_return"] == pytest.approx(episode["group_return"])
    assert serial_rows[0]["survival_rate"] == episode["survival_rate"]


def test_a_checkpoint_and_a_run_folder_are_learned_strategies_too(tmp_path, policy, serial_rows):
    checkpoint = save_policy(tmp_path / "run" / "checkpoints" / "step-100.pt", tiny_actor(), checkpoint=True)
    for name in (str(checkpoint), str(tmp_path / "run")):
        row = run_episodes(default_building(), name, "L1", [0], progress=False)[0]
        assert row["strategy"] == name
        other = ("strategy", "inputs")  # another file: the strategy part of the fingerprint differs
        assert {k: v for k, v in row.items() if k not in other} == {
            k: v for k, v in serial_rows[0].items() if k not in other
        }
        assert changed_parts(row["inputs"], serial_rows[0]["inputs"]) == ["strategy"]


def test_a_policy_trained_on_random_fire_runs_on_every_level_unpadded(tmp_path):
    # the env gives every level as many source slots as random fire has (8)
    path = save_policy(tmp_path / "random.pt", tiny_actor(fire="random"))
    rows = run_episodes(default_building(), str(path), ["none", "L1", "random"], [3], progress=False)
    assert [r["level"] for r in rows] == ["none", "L1", "random"]
    assert rows[0]["spread_fires"] == 0 and rows[0]["fire_deaths"] == 0
    assert make_strategy(str(path)).bind(default_building(), "L1")._pad == 0


def test_a_policy_trained_with_more_source_slots_runs_with_the_missing_ones_as_zeros(tmp_path):
    # trained with 12 sources per episode, run where there are 8: 4 slots of absent sources (zeros)
    path = save_policy(tmp_path / "random12.pt", tiny_actor(fire="random", sim={"fire_sources": 12}))
    bound = make_strategy(str(path)).bind(default_building(), "L1")
    obs, _ = bound.env.reset(seed=0)
    vector = obs["robot_0"]["vector"][None]
    padded = np.insert(vector, [bound._pad_at] * bound._pad, 0.0, axis=1)[0]
    assert padded.shape == (310,) and bound._pad == 16
    people_robots_time = 4 * 60 + 5 * 3 + 1
    assert bound._pad_at == people_robots_time + 4 * 8  # after the env's 8 source slots
    assert np.array_equal(padded[: bound._pad_at], vector[0, : bound._pad_at])
    assert not padded[bound._pad_at : bound._pad_at + 16].any()
    assert np.array_equal(padded[-6:], vector[0, -6:])  # burning fractions and the floor one-hot


def test_a_policy_trained_on_fewer_source_slots_is_refused_on_a_level_with_more(tmp_path):
    policy = save_policy(tmp_path / "policy.pt", tiny_actor(fire="random", sim={"fire_sources": 4}))
    with pytest.raises(ValueError, match=r"policy\.pt: the policy expects .*fire 'L5' \(8 source slots\)"):
        run_episodes(default_building(), str(policy), "L5", [0], progress=False)


def test_a_memoryless_policy_and_auto_commands_work(tmp_path):
    path = save_policy(tmp_path / "policy.pt", tiny_actor(memory_size=0), robot_command="auto")
    row = run_episodes(default_building(), str(path), "L1", [0], progress=False)[0]
    assert row["strategy"] == str(path)


def test_resuming_keeps_the_learned_rows(policy, serial_rows, tmp_path):
    out = tmp_path / "results.csv"
    run_episodes(default_building(), str(policy), "L1", range(1), csv_path=out, progress=False)
    rows = run_episodes(
        default_building(), str(policy), "L1", range(2), csv_path=out, resume=True, progress=False
    )
    assert len(read_results(out)) == 2
    assert rows[1] == serial_rows[1]
    assert rows[0]["survival_rate"] == pytest.approx(serial_rows[0]["survival_rate"])


def test_a_policy_with_other_observation_shapes_is_refused_naming_the_file(tmp_path):
    path = save_policy(tmp_path / "small.pt", tiny_actor(population=15))
    with pytest.raises(
        ValueError,
        match=r"small\.pt: the policy expects observations .*vector \(114,\).*"
        r"gives .*vector \(294,\)",
    ):
        run_episodes(default_building(), str(path), "L1", [0], progress=False)


@pytest.mark.parametrize("content", [b"not a policy", None])
def test_a_file_that_is_not_a_policy_is_refused_naming_it(tmp_path, content):
    path = tmp_path / "junk.pt"
    if content is None:
        torch.save({"weights": torch.zeros(3)}, path)
    else:
        path.write_bytes(content)
    pattern = r"junk\.pt: (not a firescape policy|expected format)"
    with pytest.raises(LearnedStrategyError, match=pattern) as info:
        make_strategy(str(path))
    assert "\n" not in str(info.value)
    with pytest.raises(ValueError, match=r"junk\.pt"):
        run_episodes(default_building(), str(path), "L1", [0], progress=False)


def test_another_existing_file_or_an_empty_folder_is_refused(tmp_path):
    other = tmp_path / "notes.txt"
    other.write_text("hello")
    with pytest.raises(ValueError, match=r"notes\.txt: not a policy"):
        make_strategy(str(other))
    with pytest.raises(ValueError, match=r"no policy\.pt and no checkpoints"):
        make_strategy(str(tmp_path))


def test_an_unknown_name_that_is_no_path_keeps_the_clear_error():
    with pytest.raises(ValueError, match="unknown strategy 'results/nothing/policy.pt': expected one of"):
        make_strategy("results/nothing/policy.pt")


def test_a_learned_strategy_cannot_drive_a_bare_simulation(policy):
    strategy = make_strategy(str(policy))
    assert strategy.robots_present and strategy.name == str(policy)
    with pytest.raises(LearnedStrategyError, match="plays its episodes through FirescapeEnv"):
        strategy.reset(None)


def test_torch_threads_are_restored_after_a_serial_episode(policy):
    before = torch.get_num_threads()
    run_episodes(default_building(), str(policy), "none", [0], progress=False)
    assert torch.get_num_threads() == before
    assert np.isfinite(before)


def test_an_exp2_config_may_list_a_policy_among_its_strategies(policy, tmp_path):
    from firescape.evaluation.experiments.exp2 import exp2_config_from_dict, run_exp2

    config = exp2_config_from_dict(
        {
            "strategies": ["none", str(policy)],
            "levels": ["L1"],
            "episodes": 2,
            "anova_sample": 2,
            "workers": 1,
        }
    )
    result = run_exp2(config, tmp_path / "exp2", progress=False)
    assert [e["strategy"] for e in result["aggregates"]] == ["none", str(policy)]
    report = (tmp_path / "exp2" / "report.md").read_text()
    assert policy.parent.name in report and str(policy) not in report  # named by its run, not its path


def test_a_policy_trained_with_route_features_plays_with_them(tmp_path):
    actor = tiny_actor(route_features="door_deadlines")
    path = save_policy(tmp_path / "routes.pt", actor, route_features="door_deadlines")
    bound = make_strategy(str(path)).bind(default_building(), "L3")
    obs, _ = bound.env.reset(seed=0)
    assert obs["robot_0"]["vector"].shape == (actor.spec.vector_dim,) and bound._pad == 0
    row = run_episodes(default_building(), str(path), "L3", [0], progress=False)[0]
    assert row["population"] == 60
