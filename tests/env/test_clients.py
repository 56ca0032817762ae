"""The env in the multi-agent ecosystem: PettingZoo's whole test suite, TorchRL rollouts over several
episodes, the Box-only path (``flatten_env``) through SuperSuit, and RLlib's PettingZoo wrappers.
A client that is not installed skips its tests, saying which package to install."""

from __future__ import annotations

import types
import warnings

import numpy as np
import pytest
import torch
from envtools import SMALL, seed_action_spaces
from pettingzoo.test import (
    api_test,
    bombardment_test,
    max_cycles_test,
    parallel_api_test,
    parallel_seed_test,
    render_test,
    seed_test,
    state_test,
)

import firescape
from firescape.env import EPISODE_KEYS, episode_metrics, flatten_env

FIRE_MODES = ["random", "adversary"]
FAST_FIRE = {"spread_rate_per_s": 2.0}  # robots are destroyed within the first minute


def _small(**kwargs):
    return firescape.parallel_env(**SMALL, **kwargs)


def _small_aec(**kwargs):
    return firescape.env(**SMALL, **kwargs)


# ----------------------------------------------------------------------------------------------
# infos: the same keys at every step
# ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("fire", FIRE_MODES)
def test_every_info_has_the_same_keys_and_scalar_values_at_every_step(fire: str) -> None:
    env = _small(fire=fire)
    obs, infos = env.reset(seed=5)
    seed_action_spaces(env, 5)
    keys = set(next(iter(infos.values())))
    assert {"episode_over", *(f"episode_{k}" for k in EPISODE_KEYS)} <= keys
    finals = {}
    while env.agents:
        actions = {a: env.action_space(a).sample() for a in env.agents}
        _, _, terminations, truncations, infos = env.step(actions)
        for agent, info in infos.items():
            assert set(info) == keys, agent
            assert all(isinstance(v, (bool, float)) for v in info.values())
            left = terminations[agent] or truncations[agent]
            assert info["episode_over"] == left
            if left:
                finals[agent] = episode_metrics(info)
            else:
                assert episode_metrics(info) is None
    assert set(finals) == set(env.possible_agents)
    result = env.sim.result().as_row()
    last = [m for a, m in finals.items() if a == "fire" or env.sim.robot_alive[int(a.split("_")[1])]]
    for metrics in last:  # the agents there at the end report the episode as it ended
        assert metrics["evacuated"] == result["evacuated"]
        assert metrics["duration_s"] == result["duration_s"]
        assert metrics["group_return"] == pytest.approx(env._group_return)


def test_max_cycles_truncates_every_agent_at_that_step() -> None:
    env = _small(fire="adversary", max_cycles=3)
    env.reset(seed=0)
    seed_action_spaces(env, 0)
    for _ in range(3):
        assert env.agents
        _, _, terminations, truncations, infos = env.step(
            {a: env.action_space(a).sample() for a in env.agents}
        )
    assert env.agents == []
    assert all(truncations.values()) and not any(terminations.values())
    assert all(info["episode_over"] for info in infos.values())
    assert not env.sim.done  # cut short, not played out


# ----------------------------------------------------------------------------------------------
# PettingZoo's own tests, the whole suite, on the parallel and the AEC env
# ----------------------------------------------------------------------------------------------
@pytest.mark.filterwarnings("ignore::UserWarning")
def test_aec_and_parallel_envs_pass_pettingzoo_seed_tests() -> None:
    seed_test(lambda: _small_aec(fire="adversary"), num_cycles=60)
    parallel_seed_test(lambda: _small(fire="adversary"), num_cycles=60)


@pytest.mark.filterwarnings("ignore::UserWarning")
def test_env_passes_pettingzoo_max_cycles_test() -> None:
    module = types.SimpleNamespace(parallel_env=_small, env=_small_aec)
    max_cycles_test(module)


@pytest.mark.filterwarnings("ignore::UserWarning")
def test_aec_env_passes_pettingzoo_render_test_in_human_and_rgb_array_modes() -> None:
    render_test(_small_aec)


@pytest.mark.filterwarnings("ignore::UserWarning")
def test_parallel_env_renders_under_pettingzoo_render_test_too() -> None:
    # render_test drives an AEC env; the parallel env goes through PettingZoo's converter the same way
    from pettingzoo.utils.conversions import parallel_to_aec

    render_test(lambda **kw: parallel_to_aec(_small(**kw)))


@pytest.mark.filterwarnings("ignore::UserWarning")
@pytest.mark.parametrize("fire", FIRE_MODES)
def test_env_passes_pettingzoo_state_and_bombardment_tests(fire: str) -> None:
    state_test(_small_aec(fire=fire), _small(fire=fire), num_cycles=20)
    bombardment_test(_small_aec(fire=fire), cycles=20)


@pytest.mark.filterwarnings("ignore::UserWarning")
def test_flat_env_passes_pettingzoo_api_tests() -> None:
    from pettingzoo.utils.conversions import parallel_to_aec

    parallel_api_test(flatten_env(_small(fire="adversary")), num_cycles=100)
    api_test(parallel_to_aec(flatten_env(_small(fire="adversary"))), num_cycles=100)


def test_human_render_without_a_display_warns_once_and_returns_none(monkeypatch) -> None:
    import matplotlib

    monkeypatch.setattr(matplotlib, "get_backend", lambda: "agg")
    env = _small(render_mode="human")
    env.reset(seed=0)
    with pytest.warns(UserWarning, match="rgb_array"):
        assert env.render() is None
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert env.render() is None
    env.close()


# ----------------------------------------------------------------------------------------------
# the Box-only path
# ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("fire", FIRE_MODES)
def test_flat_observations_and_actions_round_trip_to_the_dict_ones(fire: str) -> None:
    env = _small(fire=fire)
    flat = flatten_env(_small(fire=fire))
    obs, _ = env.reset(seed=2)
    flat_obs, _ = flat.reset(seed=2)
    seed_action_spaces(env, 2)
    for _ in range(4):
        for agent in env.agents:
            assert flat.observation_space(agent).contains(flat_obs[agent])
            back = flat.unflatten_observation(agent, flat_obs[agent])
            np.testing.assert_array_equal(back["grid"], obs[agent]["grid"])
            np.testing.assert_array_equal(back["vector"], obs[agent]["vector"])
        actions = {a: env.action_space(a).sample() for a in env.agents}
        flat_actions = {a: flat.flatten_action(a, act) for a, act in actions.items()}
        for agent, act in actions.items():
            assert flat.action_space(agent).contains(flat_actions[agent])
            again = flat.unflatten_action(agent, flat_actions[agent])
            assert set(again) == set(act)
            for key in act:
                np.testing.assert_array_equal(again[key], act[key])
        obs, rewards, _, _, _ = env.step(actions)
        flat_obs, flat_rewards, _, _, _ = flat.step(flat_actions)
        assert flat_rewards == rewards  # the same episode through either interface
        if not env.agents:
            break


def test_flat_action_takes_the_highest_scored_command() -> None:
    flat = flatten_env(_small())
    action = flat.unflatten_action("robot_0", np.array([0.5, -0.5, -0.2, 0.9, 0.1], np.float32))
    assert action["command"] == 1
    np.testing.assert_array_equal(action["target"], np.array([0.5, -0.5], np.float32))
    with pytest.raises(ValueError, match="robot_0.*shape"):
        flat.unflatten_action("robot_0", np.zeros(3))


def test_kept_departed_robots_stay_idle_among_agents_until_the_episode_ends() -> None:
    flat = flatten_env(_small(sim=FAST_FIRE), keep_departed=True)
    flat.reset(seed=0)
    rng = np.random.default_rng(0)
    departed_at = None
    while flat.agents:
        assert flat.agents == flat.possible_agents
        actions = {a: rng.uniform(-1, 1, 5).astype(np.float32) for a in flat.agents}
        gone_before = [a for a in flat.possible_agents if a not in flat.env.agents]
        obs, rewards, terminations, truncations, infos = flat.step(actions)
        gone = [a for a in flat.possible_agents if a not in flat.env.agents]
        if flat.env.agents and gone and departed_at is None:
            departed_at = gone[0]
            assert infos[departed_at]["episode_over"]  # its own last step: its metrics
        if flat.env.agents:
            for agent in gone:
                assert not (terminations[agent] or truncations[agent])
            for agent in gone_before:
                assert not infos[agent]["episode_over"]
                assert not (terminations[agent] or truncations[agent])
                assert rewards[agent] == 0.0 and not infos[agent]["needs_action"]
    assert departed_at is not None  # the fast fire destroyed a robot before the end
    assert terminations[departed_at] and infos[departed_at]["episode_over"]
    assert not np.any(obs[departed_at])


@pytest.mark.filterwarnings("ignore::UserWarning")
def test_flat_env_keeping_departed_agents_passes_pettingzoo_parallel_api_test() -> None:
    parallel_api_test(flatten_env(_small(sim=FAST_FIRE), keep_departed=True), num_cycles=100)


def test_supersuit_vector_path_runs_through_destroyed_robots_and_episode_ends() -> None:
    ss = pytest.importorskip("supersuit", reason="SuperSuit is not installed (pip install supersuit)")
    vec = ss.pettingzoo_env_to_vec_env_v1(flatten_env(_small(sim=FAST_FIRE), keep_departed=True))
    obs, _ = vec.reset(seed=0)
    assert obs.shape == (3, *vec.observation_space.shape)
    rng = np.random.default_rng(0)
    ended = 0
    for _ in range(120):
        actions = rng.uniform(-1, 1, size=(3, *vec.action_space.shape)).astype(np.float32)
        obs, rewards, terminations, truncations, infos = vec.step(actions)
        assert obs.shape[0] == 3 and np.all(np.isfinite(rewards))
        ended += int(np.all(terminations | truncations))
    assert ended >= 2  # whole episodes, auto-reset by SuperSuit


def test_supersuit_pads_the_adversarial_env_into_one_vector_env() -> None:
    ss = pytest.importorskip("supersuit", reason="SuperSuit is not installed (pip install supersuit)")
    env = ss.pad_observations_v0(flatten_env(_small(fire="adversary"), keep_departed=True))
    vec = ss.concat_vec_envs_v1(ss.pettingzoo_env_to_vec_env_v1(env), 2, base_class="gymnasium")
    obs, _ = vec.reset(seed=1)
    assert obs.shape[0] == 8  # 2 envs x 4 agents
    rng = np.random.default_rng(1)
    ended = 0
    for _ in range(80):
        actions = rng.uniform(-1, 1, size=(8, *vec.action_space.shape)).astype(np.float32)
        obs, rewards, terminations, truncations, _ = vec.step(actions)
        assert np.all(np.isfinite(rewards))
        ended += int(np.all((terminations | truncations).reshape(2, 4), axis=1).sum())
    assert ended >= 2


# ----------------------------------------------------------------------------------------------
# TorchRL
# ----------------------------------------------------------------------------------------------
@pytest.mark.filterwarnings("ignore::UserWarning")
@pytest.mark.filterwarnings("ignore::DeprecationWarning")
@pytest.mark.parametrize(("fire", "parallel"), [("random", True), ("adversary", True), ("adversary", False)])
def test_torchrl_rollout_runs_through_several_episodes(fire: str, parallel: bool) -> None:
    pytest.importorskip("torchrl", reason="TorchRL is not installed (pip install torchrl)")
    from torchrl.envs.libs.pettingzoo import PettingZooWrapper
    from torchrl.envs.utils import check_env_specs

    if parallel:
        base = _small(fire=fire)
    else:
        # TorchRL 0.15 steps an AEC agent that has left with an action where PettingZoo wants None,
        # so its AEC path needs every agent to stay until the end (robots destroyed stay, idle)
        from pettingzoo.utils.conversions import parallel_to_aec

        base = parallel_to_aec(flatten_env(_small(fire=fire), keep_departed=True))

    torch.manual_seed(0)  # the rollout's random actions come from torch's global generator
    env = PettingZooWrapper(env=base, use_mask=True, done_on_any=False, return_state=True, seed=0)
    check_env_specs(env)
    td = env.rollout(160 if parallel else 600, break_when_any_done=False)
    ends = td["next", "done"].squeeze(-1)
    assert int(ends.sum()) >= 3  # at least three whole episodes, with auto-resets between them
    # the parallel env groups the robots as "robot"; the AEC path makes a group per agent
    groups = [g for g in td["next"].keys(include_nested=False) if str(g).startswith("robot")]
    info = {
        k: torch.cat([td["next", g, "info", k].reshape(-1) for g in groups])
        for k in ("episode_over", "episode_population", "episode_survival_rate")
    }
    over = info["episode_over"].bool()
    assert over.any()
    assert (info["episode_population"][over] == 12).all()
    survival = info["episode_survival_rate"][over]
    assert ((survival >= 0) & (survival <= 1)).all()


# ----------------------------------------------------------------------------------------------
# RLlib
# ----------------------------------------------------------------------------------------------
@pytest.mark.filterwarnings("ignore::DeprecationWarning")
@pytest.mark.filterwarnings("ignore::UserWarning")
def test_rllib_pettingzoo_wrappers_step_the_env() -> None:
    pytest.importorskip(
        "ray.rllib",
        reason="RLlib is not installed: pip install 'ray[rllib]' "
        "(it pins gymnasium 1.2.2, so the test extra leaves it out)",
    )
    from ray.rllib.env.wrappers.pettingzoo_env import ParallelPettingZooEnv, PettingZooEnv

    for wrapped in (
        ParallelPettingZooEnv(_small(fire="adversary")),
        PettingZooEnv(_small_aec(fire="adversary")),
    ):
        obs, infos = wrapped.reset(seed=3)
        assert obs
        for _ in range(20):
            actions = {a: wrapped.action_space[a].sample() for a in obs}
            obs, rewards, terminations, truncations, infos = wrapped.step(actions)
            if terminations.get("__all__") or truncations.get("__all__"):
                obs, infos = wrapped.reset(seed=4)
