"""Simulation.fork: a copy that goes on as the original would, leaving the original untouched."""

import numpy as np
import pytest

from firescape.building import default_building
from firescape.sim.fire import FireScenario
from firescape.sim.simulation import Simulation
from firescape.strategies.planner import PlannerStrategy


def _play(sim: Simulation, planner: PlannerStrategy, until_s: float = np.inf) -> None:
    while not sim.done and sim.t_s < until_s:
        planner.act(sim)
        sim.advance(max_ticks=planner.ticks_to_next_act(sim))


def _state(sim: Simulation) -> tuple:
    r = sim.result()
    return (
        sim.tick,
        sim.people_pos.tobytes(),
        sim.people_health.tobytes(),
        sim.people_status.tobytes(),
        sim.burning.tobytes(),
        sim.robot_pos.tobytes(),
        r.survival_rate,
        r.global_health,
    )


@pytest.mark.parametrize("fire", ["L4", "random"])
def test_a_fork_mid_episode_ends_as_the_unforked_episode_does(fire: str) -> None:
    building = default_building()

    def fresh() -> tuple[Simulation, PlannerStrategy]:
        sim = Simulation(building, fire=FireScenario.from_name(fire), robots=True)
        sim.reset(3)
        planner = PlannerStrategy()
        planner.reset(sim)
        return sim, planner

    reference, ref_planner = fresh()
    _play(reference, ref_planner)

    sim, planner = fresh()
    _play(sim, planner, until_s=40.0)
    fork, fork_planner = sim.fork(planner)
    assert fork is not sim and fork.building is sim.building
    _play(fork, fork_planner)  # the fork runs first: the original must not feel it
    assert _state(fork) == _state(reference)
    _play(sim, planner)
    assert _state(sim) == _state(reference)


def test_fork_before_reset_is_an_error() -> None:
    with pytest.raises(RuntimeError, match="reset"):
        Simulation(default_building(), robots=True).fork()
