"""Lookahead against external fire (a fire agent's): its sampled futures draw the sources to come at
random, or where a source sampler says; the oracle, which would need the agent's future, is refused."""

from __future__ import annotations

import numpy as np
import pytest

from firescape.building import default_building
from firescape.building.model import CellType
from firescape.sim.fire import FireMode, FireScenario
from firescape.sim.simulation import Simulation
from firescape.strategies import Lookahead, LookaheadOracle
from firescape.strategies.lookahead import LookaheadSettings, LookaheadStrategy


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


class _Cells:
    """A fake source sampler: floor cells of the ground floor in turn; every call recorded."""

    def __init__(self, sim: Simulation) -> None:
        cs = sim.building.cell_size_m
        rr, cc = np.nonzero(np.asarray(sim.building.cells[0]) == CellType.FLOOR)
        picks = range(0, len(rr), max(1, len(rr) // 25))
        self.cells = [(0, (cc[i] + 0.5) * cs, (rr[i] + 0.5) * cs) for i in picks]
        self.calls: list[tuple[Simulation, int]] = []

    def __call__(self, sim: Simulation, seed: int) -> tuple[int, float, float]:
        self.calls.append((sim, seed))
        return self.cells[len(self.calls) % len(self.cells)]


def _plan_once(sampler_of) -> tuple[Simulation, LookaheadStrategy, _Cells]:
    sim = _external()
    fake = sampler_of(sim)
    strategy = LookaheadStrategy(
        LookaheadSettings(futures=2, window_s=1000.0, fetch_candidates=0), source_sampler=fake
    )
    strategy.reset(sim)
    strategy.act(sim)  # one plan: every alternative scored on two rollouts to the end
    return sim, strategy, fake


def test_a_source_sampler_places_every_source_of_the_rollouts_and_the_real_episode_is_left_alone():
    sim, strategy, fake = _plan_once(_Cells)
    forks = {id(fork): fork for fork, _ in fake.calls}
    assert strategy.decisions == sim.n_robots and len(forks) > sim.n_robots  # several rollouts
    for fork in forks.values():
        assert fork.fire.mode == FireMode.EXTERNAL  # the sampler's future, not random fire
        assert fork.done and len(fork.sources) == sim.config.fire_sources
        assert all(p.requested in fake.cells for p in fork.sources)  # every source where it said
    assert len(fake.calls) == len(forks) * sim.config.fire_sources
    assert not sim.sources and sim.t_s == 0.0  # the episode itself: nothing placed, nothing run
    # repeatable: the same seeds for the sampler's draws; distinct within a rollout
    _, _, again = _plan_once(_Cells)
    assert [seed for _, seed in again.calls] == [seed for _, seed in fake.calls]
    by_fork: dict[int, list[int]] = {}
    for fork, seed in fake.calls:
        by_fork.setdefault(id(fork), []).append(seed)
    assert all(len(set(seeds)) == len(seeds) for seeds in by_fork.values())


def test_a_source_sampler_is_refused_off_external_fire_or_with_the_oracle():
    level = Simulation(default_building(), fire=FireScenario.from_name("L5"), population=12)
    level.reset(0)
    sampled = LookaheadStrategy(LookaheadSettings(futures=1), source_sampler=_Cells(level))
    with pytest.raises(ValueError, match="a source sampler places external fire's sources"):
        sampled.reset(level)
    oracle = LookaheadStrategy(LookaheadSettings(futures=0), source_sampler=_Cells(level))
    assert oracle.needs_fire_future
    with pytest.raises(ValueError, match="a source sampler"):
        oracle.reset(_external())
    kept = LookaheadStrategy(
        LookaheadSettings(futures=1, resample_sources=False), source_sampler=_Cells(level)
    )
    assert not kept.needs_fire_future  # the sampler draws the sources, so none need be known
    kept.reset(_external())
