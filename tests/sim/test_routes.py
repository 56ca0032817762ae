"""The routes' searches: the backward search for every start agrees with the forward one per start."""

from __future__ import annotations

import numpy as np
import pytest

from firescape.building import default_building
from firescape.building.model import CellType
from firescape.sim.fire import FireScenario
from firescape.sim.routes import (
    fire_costs,
    fire_walk_m,
    heap_scratch,
    latest_starts,
    stair_partner_flat,
    timed_arrival_s,
)
from firescape.sim.simulation import Simulation


@pytest.mark.parametrize(("level", "fire_s"), [("L3", 40.0), ("L5", 25.0), ("L4", 0.0)])
def test_latest_starts_give_the_forward_searchs_answer_for_every_start_and_time(
    level: str, fire_s: float
) -> None:
    b = default_building()
    sim = Simulation(b, fire=FireScenario.from_name(level))
    sim.reset(3)
    while sim.t_s < fire_s:
        sim.step()
    assert sim.burning.any()
    cost = fire_costs(b, sim.burning, 4.0, 3.0, 1.0)
    partner = stair_partner_flat(b)
    fire_m = fire_walk_m(b, sim.burning)
    is_exit = np.zeros(b.cells.shape, dtype=np.bool_)
    is_exit[0] = b.cells[0] == CellType.EXIT
    cs, walk, stair_s, front, clear, safety = b.cell_size_m, 1.0, 7.0, 0.05 * b.cell_size_m * 1.5, 1.0, 10.0
    cont = np.empty(cost.size)
    latest_starts(
        cost,
        partner,
        fire_m,
        cs,
        walk,
        stair_s,
        front,
        clear,
        safety,
        is_exit,
        cont,
        *heap_scratch(cost.size),
    )
    rng = np.random.default_rng(0)
    walkable = np.flatnonzero(b.cells.reshape(-1) != CellType.WALL)
    starts = list(rng.choice(walkable, 60, replace=False)) + list(np.flatnonzero(partner >= 0))
    agree = both_ways = 0
    for start in starts:
        start = int(start)
        q = int(partner[start])
        bound = cont[q] - stair_s if q >= 0 else cont[start]
        times = [0.0, 5.0, 30.0, 120.0, 600.0]
        if np.isfinite(bound):
            times += [bound - 1e-6, bound + 1e-6, max(0.0, bound - 3.0)]
        for t0 in times:
            forward = np.isfinite(
                timed_arrival_s(
                    cost, partner, fire_m, start, t0, cs, walk, stair_s, front, clear, safety, is_exit
                )
            )
            at_exit = bool(is_exit.reshape(-1)[start])  # an exit start is out already
            backward = at_exit or bool(t0 + (stair_s if q >= 0 else 0.0) < cont[q if q >= 0 else start])
            assert forward == backward, (start, t0, bound)
            agree += 1
        both_ways += np.isfinite(bound) and bound > 0.0
    assert agree > 300
    assert both_ways > 5, "the set-up needs starts that are open now and cut later"
