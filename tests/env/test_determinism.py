"""Same seed and actions, same episode: two single envs, different seeds, and ``vector_env`` in one process,
over worker processes and against single envs stepped by hand."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from envtools import SMALL, batched_random_actions, row_action, sample_actions, seed_action_spaces

import firescape
from firescape.env.vector import SEED_STRIDE, episode_seed

# short episodes (60 s), so that ~50 batched steps see several auto-resets
SHORT = {**SMALL, "fire": "adversary", "sim": {"max_duration_s": 60.0}}
VECTOR_STEPS = 50


def rollout(seed: int, action_seed: int, **config) -> list:
    """Every output of one whole episode with sampled actions."""
    env = firescape.parallel_env(**{**SMALL, **config})
    obs, infos = env.reset(seed=seed)
    seed_action_spaces(env, action_seed)
    out = [(obs, infos, env.state())]
    while env.agents:
        step = env.step(sample_actions(env))
        out.append((*step, env.state()))
    return out


def assert_same(a, b, where: str = "") -> None:
    """Deep equality of nested dicts/lists/tuples/arrays/floats (NaN equal to NaN)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and list(a) == list(b), where
        for key in a:
            assert_same(a[key], b[key], f"{where}/{key}")
    elif isinstance(a, (list, tuple)):
        assert isinstance(b, (list, tuple)) and len(a) == len(b), where
        for k, (x, y) in enumerate(zip(a, b, strict=True)):
            assert_same(x, y, f"{where}[{k}]")
    elif isinstance(a, np.ndarray):
        assert isinstance(b, np.ndarray) and a.dtype == b.dtype, where
        np.testing.assert_array_equal(a, b, err_msg=where)
    elif isinstance(a, float) and math.isnan(a):
        assert isinstance(b, float) and math.isnan(b), where
    else:
        assert a == b, where


@pytest.mark.parametrize("fire", ["random", "adversary", "level"])
def test_same_seed_and_actions_give_identical_episodes(fire: str) -> None:
    first = rollout(7, 3, fire=fire)
    second = rollout(7, 3, fire=fire)
    assert len(first) > 3
    assert_same(first, second)


def test_different_seeds_give_different_episodes() -> None:
    a = rollout(7, 3, fire="random")
    b = rollout(8, 3, fire="random")
    assert not np.array_equal(a[0][0]["robot_0"]["vector"], b[0][0]["robot_0"]["vector"])
    assert not np.array_equal(a[0][2], b[0][2])  # state
    rewards_a = [sum(s[1].values()) for s in a[1:]]
    rewards_b = [sum(s[1].values()) for s in b[1:]]
    assert rewards_a != rewards_b


def test_different_actions_give_different_episodes() -> None:
    a = rollout(7, 3, fire="adversary")
    b = rollout(7, 4, fire="adversary")
    assert_same(a[0], b[0])  # the same start
    assert any(
        not np.array_equal(x[0]["robot_0"]["vector"], y[0]["robot_0"]["vector"])
        for x, y in zip(a[1:], b[1:], strict=False)
    )


def vector_rollout(workers: int, num_envs: int = 3, seed: int = 21) -> list:
    venv = firescape.vector_env(num_envs, workers=workers, seed=seed, **SHORT)
    rng = np.random.default_rng(99)
    try:
        out = [(*venv.reset(), venv.state())]
        for _ in range(VECTOR_STEPS):
            actions = batched_random_actions(venv, rng)
            out.append((actions, *venv.step(actions), venv.state()))
    finally:
        venv.close()
    return out


@pytest.fixture(scope="module")
def in_process() -> list:
    return vector_rollout(workers=0)


def test_vector_rollout_sees_auto_resets(in_process: list) -> None:
    ended = sum(e is not None for step in in_process[1:] for e in step[5]["episode"])
    assert ended >= 3


def test_vector_env_in_one_process_and_over_two_workers_give_identical_arrays(in_process: list) -> None:
    over_workers = vector_rollout(workers=2)  # 3 envs over 2 workers: slices of 2 and 1
    assert_same(in_process, over_workers)


def test_vector_env_rows_equal_single_envs_stepped_by_hand(in_process: list) -> None:
    venv = firescape.vector_env(3, seed=21, **SHORT)
    agents = venv.possible_agents
    venv.close()
    for i in range(3):
        env = firescape.parallel_env(**SHORT)
        episode = 0
        obs, infos = env.reset(seed=episode_seed(21, i, episode))
        assert episode_seed(21, i, 0) == 21 + i * SEED_STRIDE
        batch_obs, batch_infos = in_process[0][0], in_process[0][1]
        _compare_row(agents, i, obs, infos, env, batch_obs, batch_infos)
        for n, step in enumerate(in_process[1:], start=1):
            actions, batch_obs, rewards, terminations, truncations, batch_infos, state = step
            live = {a: row_action(actions, a, i) for a in env.agents}
            obs, r, te, tr, infos = env.step(live)
            for k, a in enumerate(agents):
                assert rewards[i, k] == np.float32(r.get(a, 0.0)), (i, n, a)
                assert terminations[i, k] == te.get(a, False) and truncations[i, k] == tr.get(a, False)
                if a in infos:
                    assert batch_infos["group_reward"][i, k] == np.float32(infos[a]["group_reward"])
            if not env.agents:
                assert batch_infos["episode"][i] is not None
                _compare_final(agents, batch_infos["final_obs"][i], obs)
                episode += 1
                obs, infos = env.reset(seed=episode_seed(21, i, episode))
            else:
                assert batch_infos["episode"][i] is None
            _compare_row(agents, i, obs, infos, env, batch_obs, batch_infos)
            np.testing.assert_array_equal(state[i], env.state())
        assert episode >= 1  # the comparison crossed an auto-reset


def _compare_row(agents, i, obs, infos, env, batch_obs, batch_infos) -> None:
    for k, a in enumerate(agents):
        if a in obs:
            np.testing.assert_array_equal(batch_obs[a]["grid"][i], obs[a]["grid"])
            np.testing.assert_array_equal(batch_obs[a]["vector"][i], obs[a]["vector"])
        else:
            assert not batch_obs[a]["vector"][i].any() and not batch_obs[a]["grid"][i].any()
        assert batch_infos["alive"][i, k] == (a in env.agents)
        assert batch_infos["needs_action"][i, k] == (a in env.agents and infos[a]["needs_action"])


def _compare_final(agents, final, obs) -> None:
    for a in agents:
        if a in obs:
            np.testing.assert_array_equal(final[a]["vector"], obs[a]["vector"])
            np.testing.assert_array_equal(final[a]["grid"], obs[a]["grid"])
        else:
            assert not final[a]["vector"].any()


def test_workers_own_contiguous_slices_run_numba_single_threaded_and_stop_on_close() -> None:
    venv = firescape.vector_env(5, workers=2, **SMALL)
    info = venv.worker_info()
    processes = [remote.process for remote in venv._remotes]
    venv.close()
    assert [w["envs"] for w in info] == [[0, 1, 2], [3, 4]]
    assert [w["numba_threads"] for w in info] == [1, 1]
    assert len({w["pid"] for w in info}) == 2 and os.getpid() not in {w["pid"] for w in info}
    assert not any(p.is_alive() for p in processes)
    venv.close()  # closing twice is harmless
