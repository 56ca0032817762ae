"""People's decisions (``kernels.decisions``): walking round a wall to a seen door, and nobody left
standing still without a reason (issue 11, step 4)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from firescape.building import CellType, default_building, generate_building
from firescape.building.loader import building_from_data
from firescape.sim import kernels as K
from firescape.sim.fire import FireMode, FireScenario
from firescape.sim.kernels.decisions import steer_to_door
from firescape.sim.kernels.sight import line_of_sight
from firescape.sim.simulation import Simulation
from firescape.sim.stalls import StallWatch
from firescape.sim.start import positions_in_rect


def _walk_by_steering(cells_f, x, y, door, max_ratio=2.0, step_m=0.4, max_steps=200):
    """Follow ``steer_to_door`` in small steps; the number of steps to the door's cell, or None."""
    rows, cols = cells_f.shape
    burning = np.zeros_like(cells_f, dtype=np.bool_)
    dist = np.empty(rows * cols, dtype=np.int32)
    queue = np.empty(rows * cols, dtype=np.int32)
    for k in range(max_steps):
        if int(y) * cols + int(x) == door:
            return k
        ok, wx, wy = steer_to_door(cells_f, burning, x, y, door, 1.0, max_ratio, dist, queue)
        assert ok
        assert line_of_sight(cells_f, x, y, wx, wy, 1.0), "the point to walk to is in sight"
        d = math.hypot(wx - x, wy - y)
        s = min(step_m, d)
        x, y = x + (wx - x) / d * s, y + (wy - y) / d * s
        assert cells_f[int(y), int(x)] != CellType.WALL
    return None


def test_a_person_beside_a_stairwell_opening_walks_round_the_corner_to_the_stair_door() -> None:
    b = default_building()
    cells = np.ascontiguousarray(b.cells[2], dtype=np.int8)
    door = 47 * b.cols + 9  # the south stairwell's stair-down door on floor 3
    x, y = 11.2, 42.8  # where the pinned stood: the door lies behind the wall corner
    assert not line_of_sight(cells, x, y, 9.5, 47.5, 1.0)
    steps = _walk_by_steering(cells, x, y, door)
    assert steps is not None and steps < 30


def _wall_with_far_gap() -> np.ndarray:
    """A 12 x 30 room split by a wall along row 6 with one gap at its east end (column 28)."""
    cells = np.full((12, 30), CellType.FLOOR, dtype=np.int8)
    cells[0, :] = cells[-1, :] = cells[:, 0] = cells[:, -1] = CellType.WALL
    cells[6, 1:28] = CellType.WALL
    cells[10, 2] = CellType.STAIR_DOWN
    return cells


def test_a_door_farther_round_than_the_detour_limit_is_given_up() -> None:
    cells = _wall_with_far_gap()
    burning = np.zeros_like(cells, dtype=np.bool_)
    dist = np.empty(cells.size, dtype=np.int32)
    queue = np.empty(cells.size, dtype=np.int32)
    door = 10 * 30 + 2
    ok, _, _ = steer_to_door(cells, burning, 2.5, 2.5, door, 1.0, 2.0, dist, queue)
    assert not ok  # about 60 cells round against a straight 8 m
    ok, wx, wy = steer_to_door(cells, burning, 2.5, 2.5, door, 1.0, 10.0, dist, queue)
    assert ok and wx > 2.5  # with a looser limit: east along the wall, towards the gap


def test_a_path_round_a_wall_avoids_burning_cells() -> None:
    cells = _wall_with_far_gap()
    burning = np.zeros_like(cells, dtype=np.bool_)
    burning[1:6, 27:29] = True  # flames fill the way to the gap
    dist = np.empty(cells.size, dtype=np.int32)
    queue = np.empty(cells.size, dtype=np.int32)
    ok, _, _ = steer_to_door(cells, burning, 2.5, 2.5, 10 * 30 + 2, 1.0, 10.0, dist, queue)
    assert not ok


# (building seed, rows, cols, people per floor): generated buildings of several sizes
GENERATED = [(1, 30, 40, 10), (2, 40, 60, 20), (3, 30, 40, 10), (5, 40, 60, 20), (8, 30, 28, 7),
             (13, 20, 24, 10), (21, 40, 60, 20), (34, 28, 36, 9)]  # fmt: skip


def _stalls(sim: Simulation, seed: int):
    sim.reset(seed)
    watch = StallWatch(sim)
    watch.sample()
    while not sim.done:
        sim.advance(max_ticks=10)
        watch.sample()
    return watch.stalls(), sim.result()


@pytest.mark.parametrize("case", GENERATED, ids=lambda c: f"b{c[0]}-{c[1]}x{c[2]}")
def test_nobody_not_queueing_stays_60_s_in_a_1_5_m_box_in_generated_buildings_without_fire(case) -> None:
    b_seed, rows, cols, pop = case
    building = generate_building(b_seed, rows=rows, cols=cols, population_per_floor=pop)
    sim = Simulation(building, fire=FireScenario(FireMode.NONE), robots=False)
    for seed in (0, 1):
        stalls, result = _stalls(sim, seed)
        assert result.evacuated > 0
        assert stalls == [], f"building {b_seed}, seed {seed}: {stalls}"


def test_nobody_is_pinned_beside_the_default_buildings_stairwells_without_fire() -> None:
    sim = Simulation(default_building(), fire=FireScenario(FireMode.NONE), robots=False)
    for seed in (0, 2):  # before the fix: 2 and 2 people pinned on floor 3 at the south and north wells
        stalls, result = _stalls(sim, seed)
        assert result.evacuated >= 50
        assert stalls == [], f"seed {seed}: {stalls}"


def _open_room(width_m: int, depth_m: int, exit_m: int):
    """One walled room of 1 m cells with an exit mid-way along its east wall."""
    rows = ["#" * (width_m + 2)] + ["#" + "." * width_m + "#" for _ in range(depth_m)] + ["#" * (width_m + 2)]
    mid = (depth_m + 2) // 2
    for r in range(mid - exit_m // 2, mid - exit_m // 2 + exit_m):
        rows[r] = rows[r][:-1] + "E"
    data = {
        "firescape_building": 1,
        "name": "open room",
        "cell_size_m": 1.0,
        "floors": [{"name": "Room", "population": 1, "map": "\n".join(rows) + "\n"}],
    }
    return building_from_data(data, file="<open room>")


def _run_to(sim: Simulation, seed: int, ticks: int, rays_everywhere: bool) -> Simulation:
    if rays_everywhere:  # every person due to think casts its rays, as far as they reach, as before
        sim._way_out_in_range[:] = True
        sim._sign_in_range[:] = True
    sim.reset(seed)
    while not sim.done and sim.tick < ticks:
        sim.advance(max_ticks=ticks - sim.tick)
    return sim


@pytest.mark.parametrize("case", ["open room", "generated building"])
def test_rays_skipped_or_cut_short_where_no_way_out_or_sign_is_in_range_change_no_result(case) -> None:
    def make() -> Simulation:
        if case == "open room":
            room = _open_room(70, 40, 2)
            start = positions_in_rect(300, (1.25, 70.75), (1.25, 40.75), min_distance_m=0.5, seed=3)
            return Simulation(room, fire=FireScenario(FireMode.NONE), robots=False, start_positions=start)
        building = generate_building(0, n_floors=3, population_per_floor=80)
        return Simulation(building, fire=FireScenario(FireMode.RANDOM), robots=True)

    skipping = _run_to(make(), 1, 900, rays_everywhere=False)
    casting = _run_to(make(), 1, 900, rays_everywhere=True)
    assert (~skipping._way_out_in_range).any()  # somewhere the rays are skipped
    assert (~skipping._sign_in_range).any()  # and somewhere they stop a cell past the view range
    assert skipping.tick == casting.tick
    state = ("_pos", "_status", "_mode", "_heading", "_target", "_target_kind", "_target_cell", "_memory")
    for name in (*state, "_progress_t", "_event_time", "_burning", "_robot_pos", "_active_ticks"):
        np.testing.assert_array_equal(getattr(skipping, name), getattr(casting, name), err_msg=name)


def test_no_ray_from_a_cell_without_a_way_out_or_sign_in_range_reports_one() -> None:
    building = generate_building(0, n_floors=3, population_per_floor=50)
    for b in (building, _open_room(100, 60, 2)):
        sim = Simulation(b)
        reach_m = max(sim.config.view_range_m, sim.config.sign_range_m)
        blind = ~sim._way_out_in_range & (b.cells != CellType.WALL)
        unsigned = ~sim._sign_in_range & (b.cells != CellType.WALL)
        assert blind.any() and unsigned.any()
        assert not (unsigned & ~blind).any()  # no sign in range: no way out either
        burning = np.zeros(b.cells.shape, dtype=np.bool_)
        hits = np.empty((6, 2))
        rng = np.random.default_rng(8)
        cs = b.cell_size_m
        for where in (blind, unsigned):
            ff, rr, cc = np.nonzero(where)
            for k in rng.choice(len(ff), size=min(300, len(ff)), replace=False):
                f, r, c = int(ff[k]), int(rr[k]), int(cc[k])
                for _ in range(8):
                    x0 = (c + rng.uniform(0.0, 1.0)) * cs
                    y0 = (r + rng.uniform(0.0, 1.0)) * cs
                    angle = float(rng.uniform(-math.pi, math.pi))
                    K.cast_ray(b.cells[f], burning[f], sim._signs[f], x0, y0, angle, reach_m, cs, hits)
                    assert hits[CellType.EXIT, 0] < 0, (f, r, c, angle)
                    if f > 0 or where is unsigned:
                        assert hits[CellType.STAIR_DOWN, 0] < 0, (f, r, c, angle)
                    if where is unsigned:
                        assert hits[CellType.STAIR_UP, 0] < 0, (f, r, c, angle)
