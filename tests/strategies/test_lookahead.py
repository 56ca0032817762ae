"""The planner's robots with decision-time rollouts: the oracle never ends below the planner and
ends where it planned to, sampled futures keep the present, and episodes are repeatable."""

from __future__ import annotations

import numpy as np
import pytest
from test_planner import cut_at, two_wells

from firescape.building import default_building
from firescape.policies import make_strategy
from firescape.sim.fire import FireScenario
from firescape.sim.simulation import Simulation
from firescape.strategies.lookahead import LookaheadSettings, LookaheadStrategy
from firescape.strategies.planner import PlannerStrategy


def _score(sim: Simulation) -> float:
    result = sim.result()
    return 100.0 * result.survival_rate + result.global_health


def _play(sim: Simulation, strategy, seed: int) -> float:
    sim.reset(seed)
    strategy.reset(sim)
    while not sim.done:
        strategy.act(sim)
        sim.advance(max_ticks=strategy.ticks_to_next_act(sim))
    return _score(sim)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_oracle_lookahead_never_ends_below_the_planner_and_ends_as_it_planned(seed: int) -> None:
    sim = Simulation(two_wells((6, 6)), fire=cut_at(15.0), robots=True)
    planner = _play(sim, PlannerStrategy(), seed)
    oracle = LookaheadStrategy(LookaheadSettings(futures=0, window_s=5.0))
    score = _play(sim, oracle, seed)
    assert oracle.decisions > 0
    assert score >= planner
    assert score == oracle.expected_score  # the true future is the one it scored


def test_lookahead_on_sampled_futures_is_repeatable() -> None:
    sim = Simulation(two_wells((6, 6)), fire=cut_at(15.0), robots=True)
    plays = [_play(sim, LookaheadStrategy(LookaheadSettings(futures=2, window_s=5.0)), 4) for _ in range(2)]
    assert plays[0] == plays[1]


def test_a_resampled_future_keeps_the_present_and_redraws_the_sources_to_come() -> None:
    sim = Simulation(default_building(), fire=FireScenario.from_name("L5"), robots=True)
    sim.reset(0)
    planner = PlannerStrategy()
    planner.reset(sim)
    while sim.t_s < 25.0:
        planner.act(sim)
        sim.advance(max_ticks=planner.ticks_to_next_act(sim))
    fork, _ = sim.fork(planner)
    fork.resample_future(7)
    assert np.array_equal(fork.people_pos, sim.people_pos) and np.array_equal(fork.burning, sim.burning)
    done = sim._slots_done
    past, future = sim.fire.level.sources, fork.fire.level.sources
    assert past[:done] == future[:done]
    assert [s.time_s for s in past] == [s.time_s for s in future]
    assert past[done:] != future[done:]
    while not fork.done and fork.t_s < 60.0:
        fork.step()
    assert fork.t_s > sim.t_s  # the fork runs on its own
    known, _ = sim.fork(planner)
    known.resample_future(7, sources=False)
    assert known.fire.level.sources == past


def test_lookahead_strategies_are_scripted_strategies_by_name() -> None:
    assert make_strategy("lookahead").settings.futures == 3
    assert make_strategy("lookahead-oracle").settings.futures == 0
    with pytest.raises(ValueError, match="window_s"):
        LookaheadStrategy(LookaheadSettings(window_s=0.0))
