"""The fixed-horizon difficulty: C at 120 s of the fire alone and eq. 11's h with it."""

import dataclasses
import math

import pytest

from firescape.building import default_building
from firescape.sim.config import SimConfig
from firescape.sim.fire import FireScenario, difficulty, shipped_level
from firescape.sim.simulation import DIFFICULTY_HORIZON_S, Simulation, fire_alone_spread
from firescape.strategies.planner import PlannerStrategy


def _greedy_episode(sim: Simulation, seed: int) -> None:
    sim.reset(seed)
    greedy = PlannerStrategy()
    greedy.reset(sim)
    while not sim.done:
        greedy.act(sim)
        sim.advance(max_ticks=greedy.ticks_to_next_act(sim))


def test_the_fire_alone_counts_the_same_spread_as_the_episode_at_120_s() -> None:
    sim = Simulation(default_building(), fire=FireScenario.from_name("L3"), robots=False)
    sim.reset(1_000_000)
    while sim.t_s < DIFFICULTY_HORIZON_S - 1e-9:
        sim.step()
    assert sim.spread_fires > 0
    assert sim.result().spread_at_120_s == sim.spread_fires


def test_two_strategies_on_one_level_and_seed_have_the_same_fixed_horizon_difficulty() -> None:
    building = default_building()
    none = Simulation(building, fire=FireScenario.from_name("L2"), robots=False)
    none.reset(1_000_001)
    none_result = none.run()
    greedy = Simulation(building, fire=FireScenario.from_name("L2"), robots=True)
    _greedy_episode(greedy, 1_000_001)
    greedy_result = greedy.result()
    assert none_result.spread_at_120_s > 0
    assert greedy_result.spread_at_120_s == none_result.spread_at_120_s
    assert greedy_result.difficulty_h_120 == none_result.difficulty_h_120
    floors = [s.floor for s in shipped_level("L2").sources]
    assert none_result.difficulty_h_120 == pytest.approx(difficulty(floors, none_result.spread_at_120_s))


def test_an_episode_that_ends_before_120_s_still_has_its_fires_count_at_120_s() -> None:
    building = default_building()
    full = Simulation(building, fire=FireScenario.from_name("L4"), robots=False)
    full.reset(1_000_002)
    full_result = full.run()
    short = Simulation(
        building, config=SimConfig(max_duration_s=50.0), fire=FireScenario.from_name("L4"), robots=False
    )
    short.reset(1_000_002)
    short_result = short.run()
    assert short_result.duration_s < DIFFICULTY_HORIZON_S
    assert short_result.spread_fires < short_result.spread_at_120_s
    assert short_result.spread_at_120_s == full_result.spread_at_120_s


def test_the_fixed_horizon_spread_rises_with_the_spread_rate() -> None:
    building = default_building()
    level = shipped_level("L3")
    sources = [(s.time_s, s.floor, s.x_m, s.y_m) for s in level.sources]
    counts = []
    for rate in (0.02, 0.04, 0.06, 0.1):
        p_ignite = 1.0 - math.exp(-rate * 0.1)
        counts.append(fire_alone_spread(building.cells, sources, level.spread_seed, p_ignite, 0.1))
    assert counts == sorted(counts) and len(set(counts)) == len(counts)
    faster = dataclasses.replace(level, spread_rate_per_s=0.1)
    sim = Simulation(building, fire=FireScenario.from_name("L3"), robots=False)
    sim.reset(5)
    slow_h = sim.result().difficulty_h_120
    sim = Simulation(
        building, fire=dataclasses.replace(FireScenario.from_name("L3"), level=faster), robots=False
    )
    sim.reset(5)
    assert sim.result().difficulty_h_120 > slow_h
