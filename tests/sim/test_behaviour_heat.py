"""Radiant heat near flames (docs/design.md §1.4): health drains fast within the heat radius of a
burning cell, and a death from it is a fire death; smoke alone still kills at 200 s."""

from __future__ import annotations

import numpy as np
import pytest

from firescape.building import default_building
from firescape.building.model import Building, Rect
from firescape.sim.config import ConfigError, SimConfig
from firescape.sim.fire import FireMode, FireScenario, PlacementOutcome, shipped_level
from firescape.sim.simulation import Simulation
from firescape.sim.state import PersonStatus

DT = SimConfig().dt_s

# a flame at (row 1, col 1); person A shut in beside it (1 m between cell centres), person B shut in
# 3 m from it behind a wall; the exit is out of everyone's reach
POCKETS = """
#########
#..#.##.E
#########
"""


def _pockets(**config) -> Simulation:
    b = Building.from_maps(
        [POCKETS], stairwells=[], population_per_floor=[2], spawn_rects=[[Rect(1, 2, 1, 2), Rect(1, 4, 1, 4)]]
    )
    cfg = SimConfig(fire_sources=1, spread_rate_per_s=0.0, **config)
    sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.EXTERNAL), robots=False)
    sim.reset(0)
    assert sorted(int(x) for x in sim.people_pos[:, 0]) == [2, 4]
    assert sim.place_fire(0, 1.5, 1.5).outcome == PlacementOutcome.PLACED
    return sim


def _by_col(sim: Simulation) -> dict[int, int]:
    return {int(sim.people_pos[i, 0]): i for i in range(sim.n_people)}


def test_a_person_1_m_from_a_flame_dies_of_heat_and_counts_as_a_fire_death() -> None:
    sim = _pockets()
    near, far = _by_col(sim)[2], _by_col(sim)[4]
    res = sim.run()
    cfg = sim.config
    assert sim.people_status[near] == PersonStatus.DEAD_FIRE
    assert sim.people_health[near] == 0.0
    # smoke and heat together: 100 / (0.5 + 20) s, to the tick
    t_heat = cfg.initial_health / (cfg.smoke_damage_per_s + cfg.heat_damage_per_s)
    assert abs(sim.people_event_time[near] - t_heat) <= DT + 1e-6
    assert sim.people_event_time[near] < 10.0
    x, y = sim.people_pos[near]
    assert not sim.burning[0, int(y), int(x)], "killed by the heat, not by stepping into the flame"
    assert res.fire_deaths == 1 and res.smoke_deaths == 1
    # the person 3 m away lost only smoke: 0.5 per second until 200 s
    assert sim.people_status[far] == PersonStatus.DEAD_SMOKE
    assert abs(sim.people_event_time[far] - 200.0) <= DT + 1e-6


def test_a_person_3_m_from_a_flame_loses_only_smoke() -> None:
    sim = _pockets()
    far = _by_col(sim)[4]
    while sim.t_s < 100.0 - 1e-9:
        sim.step()
    assert sim.people_health[far] == pytest.approx(50.0, abs=1e-6)


def test_without_radiant_heat_the_person_beside_the_flame_dies_of_smoke() -> None:
    sim = _pockets(heat_damage_per_s=0.0)
    res = sim.run()
    assert res.fire_deaths == 0 and res.smoke_deaths == 2
    assert np.all(np.abs(sim.people_event_time - 200.0) <= DT + 1e-6)


def test_a_wider_heat_radius_reaches_further() -> None:
    sim = _pockets(heat_radius_m=3.0)
    far = _by_col(sim)[4]
    res = sim.run()
    assert res.fire_deaths == 2 and sim.people_status[far] == PersonStatus.DEAD_FIRE


def test_spreading_fire_heats_the_cells_round_its_new_flames() -> None:
    room = """
##########
#........#
##########
#E########
##########
"""
    b = Building.from_maps([room], stairwells=[], population_per_floor=[1], spawn_rects=[[Rect(1, 8, 1, 8)]])
    cfg = SimConfig(fire_sources=1, spread_rate_per_s=2.0)
    sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.EXTERNAL), robots=False)
    sim.reset(0)
    assert sim.place_fire(0, 1.5, 1.5).outcome == PlacementOutcome.PLACED
    res = sim.run()
    assert res.fire_deaths == 1 and res.smoke_deaths == 0
    assert res.duration_s < 30.0
    burning = sim.burning[0]
    rr, cc = np.nonzero(burning)
    field = sim._flame_dist[0]
    for r in range(burning.shape[0]):
        for c in range(burning.shape[1]):
            d = np.min(np.hypot(rr - r, cc - c))
            assert (field[r, c] <= sim.config.heat_radius_m) == (d <= sim.config.heat_radius_m)


@pytest.mark.parametrize("key", ["heat_damage_per_s", "heat_radius_m"])
def test_a_negative_heat_setting_is_an_error_naming_the_key(key: str) -> None:
    with pytest.raises(ConfigError, match=key):
        SimConfig(**{key: -1.0})


def test_heat_deaths_are_deterministic() -> None:
    runs = []
    for _ in range(2):
        sim = Simulation(default_building(), fire=FireScenario(FireMode.LEVEL, level=shipped_level("L5")))
        sim.reset(7)
        res = sim.run()
        runs.append(
            (res.as_row(), sim.people_status.copy(), sim.people_health.copy(), sim.people_event_time.copy())
        )
    assert runs[0][0] == runs[1][0]
    for a, b in zip(runs[0][1:], runs[1][1:], strict=True):
        np.testing.assert_array_equal(a, b)
    assert runs[0][0]["fire_deaths"] > 0
