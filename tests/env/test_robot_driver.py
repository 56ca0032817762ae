"""A scripted robot driver inside the env: the fire agent alone, playing the runner's episode."""

from __future__ import annotations

import numpy as np
import pytest

from firescape.building import default_building
from firescape.env.firescape_env import FirescapeEnv
from firescape.env.rewards import group_reward, resolved_weights
from firescape.policies import make_strategy
from firescape.sim.config import ConfigError
from firescape.sim.fire import FireMode, FireScenario
from firescape.sim.simulation import Simulation

PEOPLE = 12


def _fire_moves(seed: int, n: int = 16) -> list[tuple[int, float, float]]:
    """Seeded fire actions (floor, x, y in [-1, 1]), one per source."""
    rng = np.random.default_rng(seed)
    return [(int(rng.integers(3)), *rng.uniform(-1, 1, 2)) for _ in range(n)]


def _play_env(strategy: str, seed: int, moves) -> tuple[object, float, float, int]:
    env = FirescapeEnv(
        fire="adversary", robot_driver=strategy, population=PEOPLE, training=False, navigation_credit="paper"
    )
    obs, infos = env.reset(seed=seed)
    fire_return, placed, steps = 0.0, 0, 0
    while env.agents:
        assert env.agents == ["fire"]
        if infos["fire"]["needs_action"]:
            floor, x, y = moves[placed]
            placed += 1
        else:
            floor, x, y = 0, 0.0, 0.0
        obs, rewards, _, _, infos = env.step({"fire": {"floor": floor, "position": np.array([x, y])}})
        fire_return += rewards["fire"]
        steps += 1
    return env.sim.result(), env._group_return, fire_return, placed


def _play_runner_loop(strategy: str, seed: int, moves) -> tuple[object, float, int]:
    """The evaluation runner's loop (``play_episode``) on external fire, placing ``moves`` when due."""
    building = default_building()
    made = make_strategy(strategy)
    sim = Simulation(
        building, fire=FireScenario(FireMode.EXTERNAL), robots=made.robots_present, population=PEOPLE
    )
    sim.reset(seed)
    made.reset(sim)
    weights = resolved_weights("optimized")
    width, depth = building.width_m, building.depth_m
    placed, group = 0, 0.0
    next_act = getattr(made, "ticks_to_next_act", None)
    while not sim.done:
        if sim.fire_due:
            floor, x, y = moves[placed]
            placed += 1
            sim.place_fire(
                floor, min((x + 1) * 0.5 * width, width - 1e-6), min((y + 1) * 0.5 * depth, depth - 1e-6)
            )
            continue
        made.act(sim)
        sim.advance(max_ticks=next_act(sim) if next_act is not None else 1)
        if sim.had_events:
            group += group_reward(sim.events, sim.people_health, weights)
    return sim.result(), group, placed


def test_a_scripted_robot_driver_leaves_fire_as_the_only_agent_with_the_adversary_observation():
    driven = FirescapeEnv(fire="adversary", robot_driver="greedy", population=PEOPLE)
    plain = FirescapeEnv(fire="adversary", population=PEOPLE)
    assert driven.possible_agents == ["fire"]
    assert driven.observation_space("fire")["vector"].shape == plain.observation_space("fire")["vector"].shape
    assert driven.observation_space("fire")["grid"].shape == plain.observation_space("fire")["grid"].shape
    none = FirescapeEnv(fire="adversary", robot_driver="none", population=PEOPLE)
    none.reset(seed=1)
    assert not none.sim.robot_alive.any()
    assert none.observation_space("fire")["vector"].shape == plain.observation_space("fire")["vector"].shape


@pytest.mark.parametrize("strategy", ["none", "greedy", "planner"])
def test_the_driven_env_plays_the_runner_episode_of_its_strategy_with_the_same_sources(strategy):
    moves = _fire_moves(7)
    result, group, fire_return, placed = _play_env(strategy, 11, moves)
    expected, expected_group, expected_placed = _play_runner_loop(strategy, 11, moves)
    assert repr(result) == repr(expected)
    assert placed == expected_placed == len(result.source_floors) + result.invalid_placements
    assert group == pytest.approx(expected_group, rel=1e-12, abs=1e-9)
    # eq. 10 over the episode: -200 per death, no reward for the alive, the evacuees' health terms
    deaths = result.smoke_deaths + result.fire_deaths
    assert fire_return <= -200.0 * deaths + 1.25 * 100 * result.evacuated + 1e-6


def test_each_driven_step_places_one_source_and_plays_on_to_the_next():
    env = FirescapeEnv(fire="adversary", robot_driver="greedy", population=PEOPLE)
    obs, infos = env.reset(seed=3)
    cfg = env.sim.config
    times = []
    while env.agents:
        if infos["fire"]["needs_action"]:
            times.append(infos["fire"]["t_s"])
        obs, _, _, _, infos = env.step({"fire": {"floor": 1, "position": np.array([0.1, -0.2])}})
    due = [cfg.first_fire_s + k * cfg.fire_interval_s for k in range(cfg.fire_sources)]
    assert times == pytest.approx(due[: len(times)])
    assert len(times) >= 1


def test_a_robot_driver_needs_adversary_fire_and_a_scripted_strategy_name():
    with pytest.raises(ConfigError, match="robot_driver.*fire: adversary"):
        FirescapeEnv(fire="random", robot_driver="greedy")
    with pytest.raises(ConfigError, match="robot_driver.*'gredy'.*greedy"):
        FirescapeEnv(fire="adversary", robot_driver="gredy")
