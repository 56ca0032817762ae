"""Lookahead against external fire (a fire agent's): its sampled futures draw the sources to come at
random; the oracle, which would need the agent's future, is refused."""

from __future__ import annotations

import pytest

from firescape.building import default_building
from firescape.sim.fire import FireMode, FireScenario
from firescape.sim.simulation import Simulation
from firescape.strategies import Lookahead, LookaheadOracle


def _external() -> Simulation:
    sim = Simulation(default_building(), fire=FireScenario(FireMode.EXTERNAL), population=12)
    sim.reset(3)
    return sim


def test_a_resampled_future_of_external_fire_places_every_source_still_to_come_at_random():
    sim = _external()
    (fork,) = sim.fork()
    fork.resample_future(5)
    assert fork.fire.mode == FireMode.RANDOM and sim.fire.mode == FireMode.EXTERNAL
    while not fork.done:
        fork.advance()
    assert len(fork.sources) + fork.result().invalid_placements == sim.config.fire_sources
    assert sim.t_s == 0.0 and not sim.sources


def test_the_lookahead_oracle_is_refused_against_external_fire_and_lookahead_is_not():
    sim = _external()
    with pytest.raises(ValueError, match="lookahead-oracle: against external fire"):
        LookaheadOracle().reset(sim)
    Lookahead().reset(sim)
