"""The routes' searches: the backward search for every start agrees with the forward one per start;
the breadth-first search gives the heap's distances bit for bit where every step costs the same."""

from __future__ import annotations

import numpy as np
import pytest

from firescape.building import default_building
from firescape.building.model import CellType
from firescape.sim.fire import FireScenario
from firescape.sim.routes import (
    _route_costs_queues,
    fire_costs,
    fire_walk_m,
    heap_scratch,
    latest_starts,
    route_costs_heap,
    route_costs_with,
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


@pytest.mark.parametrize("n_costs", [1, 2, 3, 4])
@pytest.mark.parametrize("stairs", [False, True])
def test_the_queue_search_gives_the_heaps_distances_bit_for_bit(n_costs: int, stairs: bool) -> None:
    b = default_building()
    rng = np.random.default_rng(n_costs)
    partner = stair_partner_flat(b) if stairs else np.full(b.cells.size, -1, dtype=np.int64)
    walls = b.cells == CellType.WALL
    climbed = 0
    for trial in range(8):
        values = rng.choice([1.0, 0.3, 0.7, 4.0, 2.5, np.pi], size=n_costs, replace=False)
        cost = np.where(walls | (rng.random(b.cells.shape) < 0.03), np.inf, rng.choice(values, b.cells.shape))
        ground = np.flatnonzero(np.isfinite(cost[0]))  # flat indices of floor 1 are those of its cells
        sources = rng.choice(ground, size=1 + trial % 5).astype(np.int64)
        queued, plain = np.empty(cost.shape), np.empty(cost.shape)
        stair_m = 15.0 if trial % 2 else 0.7
        took_queues = _route_costs_queues(cost, partner, sources, stair_m, queued, *heap_scratch(cost.size))
        route_costs_heap(cost, partner, sources, stair_m, plain, *heap_scratch(cost.size))
        assert took_queues == (n_costs <= (2 if stairs else 3))  # else route_costs_with takes the heap
        if took_queues:
            assert np.array_equal(queued, plain)
        route_costs_with(cost, partner, sources, stair_m, queued, *heap_scratch(cost.size))
        assert np.array_equal(queued, plain)
        assert np.isfinite(queued).sum() > 20
        assert stairs or not np.isfinite(queued[1:]).any()  # floors join only by their stairs
        climbed += bool(np.isfinite(queued[2]).any())
    assert climbed >= (4 if stairs else 0)


def test_fire_walk_metres_are_the_heaps_distances_from_the_flames() -> None:
    b = default_building()
    rng = np.random.default_rng(2)
    walls = b.cells == CellType.WALL
    burning = (rng.random(b.cells.shape) < 0.01) & ~walls
    fire_m = fire_walk_m(b, burning)
    plain = np.empty(b.cells.shape)
    cost = np.where(walls, np.inf, float(b.cell_size_m))
    no_partner = np.full(b.cells.size, -1, dtype=np.int64)
    flames = np.flatnonzero(burning).astype(np.int64)
    route_costs_heap(cost, no_partner, flames, 0.0, plain, *heap_scratch(cost.size))
    assert np.array_equal(fire_m, plain)
    assert (fire_m[burning] == 0.0).all() and np.isfinite(fire_m).sum() > 1000
