"""``ray_vector_env`` (Ray actors): the same arrays as worker processes for the same seed, and a killed
actor replaced, its envs' episodes reported lost and restarted on the next seeds of their own sequence."""

from __future__ import annotations

import numpy as np
import pytest
from envtools import SMALL, batched_random_actions

import firescape
from firescape.env.ray_vector import ray_vector_env
from firescape.env.vector import SEED_STRIDE, episode_seed
from firescape.seeds import TRAINING_SEEDS

ray = pytest.importorskip("ray", reason="Ray is not installed (pip install 'firescape[cluster]')")

# short episodes (60 s), so that the steps below see auto-resets; 3 envs over 2 workers: slices [0, 1], [2]
SHORT = {**SMALL, "fire": "adversary", "sim": {"max_duration_s": 60.0}}
STEPS = 40
KILL_AT = 15
SEED = TRAINING_SEEDS.start + 21


@pytest.fixture(scope="module", autouse=True)
def local_ray():
    """One local Ray of 2 CPUs for the module (a batch uses a Ray it did not start and leaves it up)."""
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()


def rollout(backend: str, kill_at: int | None = None) -> list:
    """(reset, then (actions, step) x STEPS) of 3 envs over 2 workers; with ``kill_at``, the second Ray
    actor is killed before that step."""
    if backend == "ray":
        venv = ray_vector_env(3, workers=2, seed=SEED, **SHORT)
    else:
        venv = firescape.vector_env(3, workers=2, seed=SEED, **SHORT)
    rng = np.random.default_rng(99)
    try:
        out = [venv.reset()]
        for t in range(STEPS):
            if t == kill_at:
                ray.kill(venv.actors[1])
            actions = batched_random_actions(venv, rng)
            out.append((actions, *venv.step(actions)))
        if kill_at is not None:
            assert (venv.lost_episodes, venv.replaced_workers) == (1, 1)
    finally:
        venv.close()
    assert ray.is_initialized()  # a batch leaves up the Ray it did not start
    return out


@pytest.fixture(scope="module")
def on_ray() -> list:
    return rollout("ray")


def same(a, b) -> bool:
    """Deep equality of nested dicts/lists/tuples/arrays (dtypes included)."""
    if isinstance(a, dict):
        return isinstance(b, dict) and list(a) == list(b) and all(same(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return isinstance(b, (list, tuple)) and len(a) == len(b) and all(map(same, a, b))
    if isinstance(a, np.ndarray):
        return isinstance(b, np.ndarray) and a.dtype == b.dtype and np.array_equal(a, b)
    return a == b


def without_lost(steps: list) -> list:
    """The rollout with each step's ``infos["lost"]`` taken out (the process workers have no such key)."""
    out = [steps[0]]
    for actions, obs, rewards, terms, truncs, infos in steps[1:]:
        out.append((actions, obs, rewards, terms, truncs, {k: v for k, v in infos.items() if k != "lost"}))
    return out


def test_ray_workers_give_the_same_arrays_as_worker_processes_for_the_same_seed(on_ray: list) -> None:
    over_processes = rollout("process")
    assert sum(e is not None for step in on_ray[1:] for e in step[5]["episode"]) >= 2  # auto-resets seen
    assert not any(step[5]["lost"].any() for step in on_ray[1:])
    assert same(without_lost(on_ray), over_processes)


def test_a_killed_actor_is_replaced_and_only_its_envs_lose_their_episode(on_ray: list) -> None:
    killed = rollout("ray", kill_at=KILL_AT)
    lost = np.array([step[5]["lost"] for step in killed[1:]])
    expected = np.zeros((STEPS, 3), bool)
    expected[KILL_AT, 2] = True
    np.testing.assert_array_equal(lost, expected)
    # the other actor's envs never noticed: every array of theirs is the undisturbed run's
    for (_, *got), (_, *ref) in zip(killed[1:], on_ray[1:], strict=True):
        for g, r in zip(got[1:4], ref[1:4], strict=True):  # rewards, terminations, truncations
            np.testing.assert_array_equal(g[:2], r[:2])
        assert same(got[0]["robot_0"]["vector"][:2], ref[0]["robot_0"]["vector"][:2])
        assert got[4]["episode"][:2] == ref[4]["episode"][:2]
    # the step that lost env 2's episode: nothing of it came back, and a new episode began
    _, obs, rewards, terms, truncs, infos = killed[1 + KILL_AT]
    assert not rewards[2].any() and not terms[2].any() and not truncs[2].any()
    assert infos["episode"][2] is None and infos["final_obs"][2] is None
    before = int(killed[KILL_AT][5]["episode_seed"][2])
    k = before - episode_seed(SEED, 2, 0)
    assert 0 <= k < SEED_STRIDE
    assert int(infos["episode_seed"][2]) == episode_seed(SEED, 2, k + 1) == before + 1
    assert infos["episode_seed"][2] in TRAINING_SEEDS
    fresh, fresh_infos = firescape.parallel_env(**SHORT).reset(seed=before + 1)
    for agent, o in fresh.items():
        np.testing.assert_array_equal(obs[agent]["vector"][2], o["vector"])
        np.testing.assert_array_equal(obs[agent]["grid"][2], o["grid"])
    assert infos["t_s"][2] == 0.0


def test_a_ray_batch_needs_at_least_one_actor_and_a_string_address() -> None:
    with pytest.raises(ValueError, match="at least 1"):
        ray_vector_env(2, workers=0, **SMALL)
    with pytest.raises(ValueError, match="Ray address string"):
        ray_vector_env(2, workers=1, address="", **SMALL)
