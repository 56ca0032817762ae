"""The env's contract: PettingZoo's API tests, spaces, strict configuration and actions, destroyed robots,
and the batched ``vector_env``'s shapes and live-agent bookkeeping."""

from __future__ import annotations

import math

import numpy as np
import pytest
from envtools import SMALL, batched_random_actions, sample_actions, seed_action_spaces
from pettingzoo.test import api_test, parallel_api_test

import firescape
from firescape.env import FirescapeEnv, VectorEnv, episode_metrics

FIRE_MODES = ["random", "adversary", "level"]
REWARD_VARIANTS = ["basic", "optimized"]
# a fast fire: robots get cut off within the first minute (used to see robots destroyed)
FAST_FIRE = {"spread_rate_per_s": 2.0}


# ----------------------------------------------------------------------------------------------
# PettingZoo's own tests
# ----------------------------------------------------------------------------------------------
@pytest.mark.filterwarnings("ignore::UserWarning:pettingzoo.test.api_test")
@pytest.mark.parametrize("reward", REWARD_VARIANTS)
@pytest.mark.parametrize("fire", FIRE_MODES)
def test_parallel_env_passes_pettingzoo_parallel_api_test(fire: str, reward: str) -> None:
    env = firescape.parallel_env(fire=fire, reward=reward, **SMALL)
    parallel_api_test(env, num_cycles=200)


@pytest.mark.filterwarnings("ignore::UserWarning:pettingzoo.test.api_test")
@pytest.mark.parametrize("reward", REWARD_VARIANTS)
@pytest.mark.parametrize("fire", FIRE_MODES)
def test_aec_env_passes_pettingzoo_api_test(fire: str, reward: str) -> None:
    env = firescape.env(fire=fire, reward=reward, **SMALL)
    api_test(env, num_cycles=200)


def test_agents_are_one_robot_per_floor_plus_fire_only_when_adversarial() -> None:
    assert firescape.parallel_env(fire="random", **SMALL).possible_agents == ["robot_0", "robot_1", "robot_2"]
    assert firescape.parallel_env(fire="level", **SMALL).possible_agents == ["robot_0", "robot_1", "robot_2"]
    assert firescape.parallel_env(fire="adversary", **SMALL).possible_agents == [
        "robot_0",
        "robot_1",
        "robot_2",
        "fire",
    ]


# ----------------------------------------------------------------------------------------------
# spaces
# ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("fire", FIRE_MODES)
def test_random_rollout_stays_inside_the_observation_and_state_spaces(fire: str) -> None:
    env = firescape.parallel_env(fire=fire, **SMALL)
    obs, infos = env.reset(seed=11)
    seed_action_spaces(env, 11)
    steps = 0
    while True:
        for agent, o in obs.items():
            space = env.observation_space(agent)
            assert o["grid"].dtype == np.float32 and o["vector"].dtype == np.float32
            assert space.contains(o), (agent, steps, o["vector"].min(), o["vector"].max())
        state = env.state()
        assert state.dtype == np.float32 and env.state_space.contains(state), steps
        assert set(infos) == set(obs)
        for info in infos.values():
            assert {"needs_action", "group_reward", "individual_reward"} <= set(info)
        if not env.agents:
            break
        actions = sample_actions(env)
        for agent, action in actions.items():
            assert env.action_space(agent).contains(action)
        obs, rewards, terminations, truncations, infos = env.step(actions)
        assert all(math.isfinite(r) for r in rewards.values())
        steps += 1
    assert steps >= 3  # a whole episode, not a single step
    assert env.sim.done or not any(a.startswith("robot") for a in env.agents)


def test_spaces_are_cached_objects() -> None:
    env = firescape.parallel_env(fire="adversary", **SMALL)
    for agent in env.possible_agents:
        assert env.observation_space(agent) is env.observation_space(agent)
        assert env.action_space(agent) is env.action_space(agent)
    venv = firescape.vector_env(2, fire="adversary", **SMALL)
    for agent in venv.possible_agents:
        assert venv.observation_space(agent) is venv.observation_space(agent)
        assert venv.action_space(agent) is venv.action_space(agent)
        assert venv.observation_space(agent) == env.observation_space(agent)
    venv.close()


def test_robot_observations_differ_only_by_the_floor_one_hot() -> None:
    env = firescape.parallel_env(fire="adversary", **SMALL)
    obs, _ = env.reset(seed=3)
    nf = env.n_floors
    world = obs["fire"]["vector"]
    for k in range(3):
        v = obs[f"robot_{k}"]["vector"]
        np.testing.assert_array_equal(v[:-nf], world)
        np.testing.assert_array_equal(v[-nf:], np.eye(nf, dtype=np.float32)[k])


# ----------------------------------------------------------------------------------------------
# strict configuration
# ----------------------------------------------------------------------------------------------
BAD_CONFIGS = [
    ({"colour": "red"}, "colour"),
    ({"fire": "arson"}, "fire"),
    ({"reward": "generous"}, "reward"),
    ({"robot_command": "telepathy"}, "robot_command"),
    ({"population": 0}, "population"),
    ({"population": 2.5}, "population"),
    ({"render_mode": "window"}, "render_mode"),
    ({"max_cycles": 0}, "max_cycles"),
    ({"training": "yes"}, "training"),
    ({"max_decision_interval_s": 0.0}, "max_decision_interval_s"),
    ({"max_decision_interval_s": math.nan}, "max_decision_interval_s"),
    ({"grid_size": 4}, "grid_size"),
    ({"rewards": {"bonus": 1.0}}, "bonus"),
    ({"sim": {"dt_s": -0.1}}, "dt_s"),
    ({"sim": {"warp_factor": 2}}, "warp_factor"),
    ({"fire": "level", "level": "L9"}, "L9"),
]


@pytest.mark.parametrize(("config", "key"), BAD_CONFIGS, ids=[k for _, k in BAD_CONFIGS])
def test_bad_config_raises_and_names_the_key(config: dict, key: str) -> None:
    with pytest.raises(ValueError, match=key):
        firescape.parallel_env(**config)


@pytest.mark.parametrize(("config", "key"), BAD_CONFIGS[:3], ids=[k for _, k in BAD_CONFIGS[:3]])
def test_vector_env_rejects_a_bad_config_before_starting_workers(config: dict, key: str) -> None:
    with pytest.raises(ValueError, match=key):
        firescape.vector_env(2, workers=2, **config)


@pytest.mark.parametrize(
    ("kwargs", "word"),
    [
        ({"num_envs": 0}, "num_envs"),
        ({"num_envs": 2.0}, "num_envs"),
        ({"num_envs": 2, "workers": -1}, "workers"),
        ({"num_envs": 2, "seed": "zero"}, "seed"),
    ],
)
def test_vector_env_rejects_bad_batch_arguments(kwargs: dict, word: str) -> None:
    with pytest.raises(ValueError, match=word):
        firescape.vector_env(**kwargs)


def test_config_and_keywords_together_are_refused() -> None:
    env = firescape.parallel_env(**SMALL)
    with pytest.raises(ValueError, match="either"):
        FirescapeEnv(env.config, population=3)
    with pytest.raises(ValueError, match="either"):
        firescape.vector_env(1, config=env.config, population=3)


def test_an_env_built_from_a_building_object_plays_as_one_built_from_its_file(tmp_path) -> None:
    from firescape.building import default_building, save_building

    building = default_building()
    save_building(building, tmp_path / "b.yaml")
    from_object = FirescapeEnv(building=building, **SMALL)
    from_file = FirescapeEnv(building=str(tmp_path / "b.yaml"), **SMALL)
    assert from_object.building is building
    for env in (from_object, from_file):
        env.reset(seed=3)
        seed_action_spaces(env, 3)
    while from_object.agents:
        actions = sample_actions(from_object)
        a, _, _, _, _ = from_object.step(actions)
        b, _, _, _, _ = from_file.step(actions)
        assert a.keys() == b.keys()
        for agent in a:
            assert np.array_equal(a[agent]["vector"], b[agent]["vector"])


def test_a_vector_env_takes_an_env_config_object_as_it_is() -> None:
    config = firescape.parallel_env(**SMALL).config
    venv = firescape.vector_env(2, config=config)
    try:
        assert venv.config is config
    finally:
        venv.close()


# ----------------------------------------------------------------------------------------------
# actions
# ----------------------------------------------------------------------------------------------
def _good_actions(env) -> dict:
    actions = {a: {"target": np.zeros(2, np.float32), "command": 0} for a in env.agents if a != "fire"}
    if "fire" in env.agents:
        actions["fire"] = {"floor": 0, "position": np.zeros(2, np.float32)}
    return actions


BAD_ACTIONS = [
    ("robot_1", "target", np.zeros(3, np.float32), "shape"),
    ("robot_1", "target", np.array([0.0, np.nan]), "finite"),
    ("robot_1", "target", np.array([1.5, 0.0]), r"\[-1, 1\]"),
    ("robot_2", "command", 3, "0..2"),
    ("robot_2", "command", 1.0, "integer"),
    ("fire", "floor", 7, "0..2"),
    ("fire", "position", np.array([np.inf, 0.0]), "finite"),
    ("fire", "position", np.zeros((1, 2)), "shape"),
]


@pytest.mark.parametrize(
    ("agent", "key", "value", "why"), BAD_ACTIONS, ids=[f"{a}-{k}-{w}" for a, k, _, w in BAD_ACTIONS]
)
def test_bad_action_raises_value_error_naming_the_agent(agent: str, key: str, value, why: str) -> None:
    env = firescape.parallel_env(fire="adversary", **SMALL)
    env.reset(seed=0)  # the first fire source is due at t = 0, so the fire's action is used
    actions = _good_actions(env)
    actions[agent][key] = value
    with pytest.raises(ValueError, match=agent) as info:
        env.step(actions)
    assert info.match(why)


@pytest.mark.parametrize("agent", ["robot_0", "fire"])
def test_missing_agent_action_raises_value_error_naming_the_agent(agent: str) -> None:
    env = firescape.parallel_env(fire="adversary", **SMALL)
    env.reset(seed=0)
    actions = _good_actions(env)
    del actions[agent]
    with pytest.raises(ValueError, match=agent):
        env.step(actions)
    actions = _good_actions(env)
    actions[agent] = {"target": np.zeros(2)} if agent == "robot_0" else {"floor": 0}
    with pytest.raises(ValueError, match=agent):
        env.step(actions)


def test_a_refused_step_leaves_the_env_unchanged() -> None:
    env = firescape.parallel_env(fire="adversary", **SMALL)
    env.reset(seed=0)
    targets, commands = env.sim.robot_target.copy(), env.sim.robot_command.copy()
    actions = {a: {"target": np.array([0.9, 0.9], np.float32), "command": 2} for a in env.robot_agents}
    actions["fire"] = {"floor": 5, "position": np.zeros(2, np.float32)}
    with pytest.raises(ValueError, match="fire"):
        env.step(actions)
    np.testing.assert_array_equal(env.sim.robot_command, commands)
    np.testing.assert_array_equal(env.sim.robot_target, targets)


def _batched_good(venv) -> dict:
    n = venv.num_envs
    actions = {
        a: {"target": np.zeros((n, 2), np.float32), "command": np.zeros(n, np.int64)}
        for a in venv.possible_agents
        if a != "fire"
    }
    if "fire" in venv.possible_agents:
        actions["fire"] = {"floor": np.zeros(n, np.int64), "position": np.zeros((n, 2), np.float32)}
    return actions


def _spoil(actions: dict, agent: str, key: str, kind: str) -> None:
    value = np.array(actions[agent][key], copy=True)
    if kind == "shape":
        value = value[:-1]
    elif kind == "nan":
        value = value.astype(np.float64)
        value[1, 0] = np.nan
    elif kind == "range":
        value[1] = 3 if value.ndim == 1 else 1.5
    elif kind == "float":
        value = value.astype(np.float64)
    actions[agent][key] = value


BATCHED_BAD = [
    ("robot_0", "target", "shape"),
    ("robot_1", "target", "nan"),
    ("robot_2", "target", "range"),
    ("robot_0", "command", "range"),
    ("robot_1", "command", "float"),
    ("fire", "floor", "range"),
    ("fire", "position", "nan"),
]


@pytest.mark.parametrize(("agent", "key", "kind"), BATCHED_BAD, ids=["-".join(b) for b in BATCHED_BAD])
def test_vector_env_bad_action_raises_naming_the_agent_and_changes_nothing(
    agent: str, key: str, kind: str
) -> None:
    venv = firescape.vector_env(3, seed=5, fire="adversary", **SMALL)
    venv.reset()
    before = venv.state()
    actions = _batched_good(venv)
    _spoil(actions, agent, key, kind)
    with pytest.raises(ValueError, match=agent):
        venv.step(actions)
    np.testing.assert_array_equal(venv.state(), before)
    venv.step(_batched_good(venv))  # still usable
    venv.close()


def test_vector_env_missing_or_unknown_agent_raises_naming_it() -> None:
    venv = firescape.vector_env(2, fire="adversary", **SMALL)
    venv.reset()
    actions = _batched_good(venv)
    del actions["robot_2"]
    with pytest.raises(ValueError, match="robot_2"):
        venv.step(actions)
    actions = _batched_good(venv)
    actions["robot_9"] = actions["robot_0"]
    with pytest.raises(ValueError, match="robot_9"):
        venv.step(actions)
    venv.close()


def test_an_error_inside_a_worker_is_raised_here_with_the_workers_traceback() -> None:
    venv = firescape.vector_env(2, workers=1, **SMALL)
    try:
        with pytest.raises(AttributeError, match="no_such_command") as info:
            venv._call("no_such_command")
        assert "worker 0" in str(info.value.__cause__) and "Traceback" in str(info.value.__cause__)
        venv.reset()  # the worker is still serving
    finally:
        venv.close()


# ----------------------------------------------------------------------------------------------
# robots destroyed by fire
# ----------------------------------------------------------------------------------------------
def _play_until_a_robot_is_destroyed(env, seeds=range(6)):
    """(seed, step's outputs, the destroyed robot, agents before) of the first destruction found."""
    for seed in seeds:
        env.reset(seed=seed)
        seed_action_spaces(env, seed)
        while env.agents:
            before = list(env.agents)
            out = env.step(sample_actions(env))
            gone = [a for a in before if a.startswith("robot") and not env.sim.robot_alive[int(a[-1])]]
            if gone and not env.sim.done:
                return seed, out, gone[0], before
    raise RuntimeError("no robot was destroyed in the seeds tried")  # an error, not an expected failure


def test_robot_destroyed_by_fire_terminates_alone_and_leaves_agents() -> None:
    env = firescape.parallel_env(fire="adversary", sim=FAST_FIRE, **SMALL)
    _, (obs, rewards, terminations, truncations, infos), robot, before = _play_until_a_robot_is_destroyed(env)
    assert terminations[robot] and not truncations[robot]
    assert robot not in env.agents
    assert [a for a in before if a != robot and not terminations[a]] == env.agents
    assert "fire" in env.agents and not terminations["fire"]
    assert infos[robot]["needs_action"] is False
    # the others play on without it
    obs, rewards, terminations, truncations, infos = env.step(sample_actions(env))
    assert robot not in obs and robot not in rewards


def test_vector_env_gives_a_departed_robot_zero_observation_and_reward() -> None:
    venv = firescape.vector_env(2, seed=1, fire="adversary", sim=FAST_FIRE, **SMALL)
    _, infos = venv.reset()
    rng = np.random.default_rng(1)
    left_early = absent_seen = 0
    for _ in range(80):
        was_alive = infos["alive"]
        obs, rewards, terminations, truncations, infos = venv.step(batched_random_actions(venv, rng))
        same_episode = np.array([e is None for e in infos["episode"]])[:, None]
        # leaving mid-episode: a termination, and not alive afterwards
        left = was_alive & ~infos["alive"] & same_episode
        assert terminations[left].all()
        assert not (infos["alive"] & terminations & same_episode).any()
        left_early += int(left.sum())
        gone = ~was_alive & same_episode  # absent for the whole step
        for i, k in zip(*np.nonzero(gone), strict=True):
            absent_seen += 1
            agent = venv.possible_agents[k]
            assert not obs[agent]["grid"][i].any() and not obs[agent]["vector"][i].any()
            assert rewards[i, k] == 0 and not terminations[i, k] and not truncations[i, k]
            assert not infos["needs_action"][i, k] and not infos["alive"][i, k]
        if absent_seen >= 3:
            break
    venv.close()
    assert left_early >= 1 and absent_seen >= 1, "no robot left an episode early"


def test_episode_whose_robots_all_burn_is_played_out_to_its_end() -> None:
    # with fire="random" there is no fire agent: when the last robot burns nobody is left to act,
    # and the env plays the rest of the episode out within that last step
    env = firescape.parallel_env(fire="random", sim=FAST_FIRE, **SMALL)
    sim = env.sim
    inner = sim.step
    inside_when_last_robot_burned = []

    def step() -> None:
        was_alive = sim.robot_alive.any()
        inner()
        if was_alive and not sim.robot_alive.any():
            inside_when_last_robot_burned.append(int(sim.people_inside_per_floor().sum()))

    sim.step = step
    for seed in range(6):
        inside_when_last_robot_burned.clear()
        env.reset(seed=seed)
        seed_action_spaces(env, seed)
        while env.agents:
            obs, rewards, terminations, truncations, infos = env.step(sample_actions(env))
        if inside_when_last_robot_burned and inside_when_last_robot_burned[0] > 0:
            break
    else:
        raise RuntimeError("no episode tried had all its robots burn with people inside")
    assert sim.done
    episode = next(episode_metrics(info) for info in infos.values())
    accounted = episode["evacuated"] + episode["smoke_deaths"] + episode["fire_deaths"]
    assert accounted == episode["population"] or episode["duration_s"] >= 300.0 - 1e-6
    assert all(terminations[a] or truncations[a] for a in infos)


# ----------------------------------------------------------------------------------------------
# the batched env's layout
# ----------------------------------------------------------------------------------------------
def test_vector_env_arrays_have_the_documented_shapes_and_types() -> None:
    n = 3
    venv = firescape.vector_env(n, seed=2, fire="adversary", **SMALL)
    assert isinstance(venv, VectorEnv) and venv.num_envs == n
    agents = venv.possible_agents
    obs, infos = venv.reset()
    single = firescape.parallel_env(fire="adversary", **SMALL)

    def check_obs(obs):
        assert list(obs) == agents
        for a in agents:
            space = single.observation_space(a)
            for key in ("grid", "vector"):
                assert obs[a][key].shape == (n, *space[key].shape) and obs[a][key].dtype == np.float32

    def check_infos(infos):
        for key in ("needs_action", "alive"):
            assert infos[key].shape == (n, len(agents)) and infos[key].dtype == np.bool_
        for key in ("group_reward", "individual_reward"):
            assert infos[key].shape == (n, len(agents)) and infos[key].dtype == np.float32

    check_obs(obs)
    check_infos(infos)
    assert infos["alive"].all() and infos["needs_action"].all()  # fire is due at t = 0
    assert venv.state().shape == (n, single.state_space.shape[0]) and venv.state().dtype == np.float32
    actions = batched_random_actions(venv, np.random.default_rng(0))
    obs, rewards, terminations, truncations, infos = venv.step(actions)
    check_obs(obs)
    check_infos(infos)
    assert rewards.shape == (n, len(agents)) and rewards.dtype == np.float32
    assert terminations.dtype == np.bool_ and truncations.shape == (n, len(agents))
    assert len(infos["episode"]) == n and len(infos["final_obs"]) == n
    parts = infos["group_reward"] + infos["individual_reward"]
    np.testing.assert_allclose(rewards, parts, rtol=1e-6, atol=1e-3)
    venv.close()
    with pytest.raises(RuntimeError, match="closed"):
        venv.reset()


def test_vector_env_auto_resets_with_the_next_seed_and_keeps_the_final_observation() -> None:
    venv = firescape.vector_env(2, seed=40, fire="random", sim={"max_duration_s": 30.0}, **SMALL)
    obs, infos = venv.reset()
    np.testing.assert_array_equal(infos["episode_seed"], [40, 40 + 1_000_003])
    rng = np.random.default_rng(4)
    episodes = np.zeros(2, np.int64)
    for _ in range(40):
        obs, rewards, terminations, truncations, infos = venv.step(batched_random_actions(venv, rng))
        for i, episode in enumerate(infos["episode"]):
            if episode is None:
                assert infos["final_obs"][i] is None
                continue
            episodes[i] += 1
            assert (terminations[i] | truncations[i]).any()
            assert infos["alive"][i].all() and infos["t_s"][i] == 0.0  # the row is the new episode
            final = infos["final_obs"][i]
            assert set(final) == set(venv.possible_agents)
            assert not np.array_equal(final["robot_0"]["vector"], obs["robot_0"]["vector"][i])
            assert {"survival_rate", "global_health", "group_return"} <= set(episode)
        np.testing.assert_array_equal(infos["episode_seed"], 40 + np.arange(2) * 1_000_003 + episodes)
        if episodes.min() >= 2:
            break
    assert episodes.min() >= 2
    _, infos = venv.reset(seed=40)  # back to each env's first episode
    np.testing.assert_array_equal(infos["episode_seed"], [40, 40 + 1_000_003])
    venv.close()


def test_observations_have_the_same_shape_on_every_level_and_fire_mode():
    import firescape

    shapes = set()
    for fire, level in (("random", "L3"), ("adversary", "L3"), ("none", "L3")) + tuple(
        ("level", f"L{k}") for k in range(1, 6)
    ):
        env = firescape.parallel_env(fire=fire, level=level, population=12)
        shapes.add(env.observation_space("robot_0")["vector"].shape)
        obs, _ = env.reset(seed=0)
        assert obs["robot_0"]["vector"].shape in shapes
    assert len(shapes) == 1, shapes


def test_actions_of_an_agent_live_in_no_env_are_not_checked():
    import gymnasium

    from firescape.env.vector import _check_part

    box = gymnasium.spaces.Box(-1.0, 1.0, (2,), np.float32)
    nowhere = np.zeros(3, dtype=bool)
    out = _check_part("robot_0", "target", box, np.full((3, 2), np.nan), 3, nowhere)
    assert out.shape == (3, 2)
    with pytest.raises(ValueError, match="robot_0.*not finite"):
        _check_part("robot_0", "target", box, np.full((3, 2), np.nan), 3, np.array([False, True, False]))
