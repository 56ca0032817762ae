"""Walking with bodies (the collision-free speed model): the standard egress figures on small rooms,
bodies apart and out of walls, exits that hold bodies, spawning several people per cell, and the
compiled step against a plain all-pairs reference."""

from __future__ import annotations

import math

import numpy as np
import pytest

from firescape.building import generate_building
from firescape.building.model import Building, CellType, Rect
from firescape.sim import kernels as K
from firescape.sim.config import SimConfig
from firescape.sim.fire import FireMode, FireScenario
from firescape.sim.simulation import Simulation
from firescape.sim.state import PersonStatus, TargetKind

RADIUS = SimConfig().body_radius_m
OVERLAP_TOLERANCE_M = 0.05  # two centres are never closer than 2 radii less this


def room(width: int = 8, depth: int = 5, door: int = 1, population: int = 100) -> Building:
    """A width x depth m room (IMO MSC.1/Circ.1238 test 4 by default) with an exit ``door`` m wide
    in the middle of its east wall line."""
    top = (depth - door) // 2
    lines = ["#" * (width + 2)]
    for r in range(depth):
        lines.append("#" + "." * width + ("E" if top <= r < top + door else "#"))
    lines.append("#" * (width + 2))
    return Building.from_maps(["\n".join(lines)], stairwells=[], population_per_floor=[population])


def wall_clearance(b: Building, f: int, x: float, y: float) -> float:
    """Distance from (x, y) to the nearest wall cell or the grid's edge round it."""
    cs = b.cell_size_m
    c, r = int(math.floor(x / cs)), int(math.floor(y / cs))
    best = math.inf
    for rr in range(r - 1, r + 2):
        for cc in range(c - 1, c + 2):
            if 0 <= rr < b.rows and 0 <= cc < b.cols and b.cells[f, rr, cc] != CellType.WALL:
                continue
            qx = min(max(x, cc * cs), (cc + 1) * cs)
            qy = min(max(y, rr * cs), (rr + 1) * cs)
            best = min(best, math.hypot(x - qx, y - qy))
    return best


def egress(b: Building, seed: int, max_s: float = 200.0) -> dict:
    """Run a room egress; the evacuation times, the closest two centres, the closest centre to a wall
    and the most bodies at once in exit cells."""
    sim = Simulation(
        b, config=SimConfig(max_duration_s=max_s), fire=FireScenario(FireMode.NONE), robots=False
    )
    sim.reset(seed)
    closest = math.inf
    to_wall = math.inf
    in_exit = 0
    while not sim.done:
        sim.step()
        active = sim.people_status == PersonStatus.ACTIVE
        p = sim.people_pos[active]
        if len(p) > 1:
            d = np.hypot(p[:, None, 0] - p[None, :, 0], p[:, None, 1] - p[None, :, 1])
            np.fill_diagonal(d, np.inf)
            closest = min(closest, float(d.min()))
        cells = b.cells[0, p[:, 1].astype(int), p[:, 0].astype(int)]
        in_exit = max(in_exit, int((cells == CellType.EXIT).sum()))
        for x, y in p:
            to_wall = min(to_wall, wall_clearance(b, 0, x, y))
    t = np.sort(sim.people_event_time[sim.people_status == PersonStatus.EVACUATED])
    return {"t": t, "closest": closest, "to_wall": to_wall, "in_exit": in_exit, "n": sim.n_people}


def steady_flow(t: np.ndarray) -> float:
    """Persons per second between the 10th and the 90th percent evacuee."""
    a, b = int(0.1 * len(t)), int(0.9 * len(t)) - 1
    return (b - a) / (t[b] - t[a])


@pytest.fixture(scope="module")
def imo4() -> list[dict]:
    return [egress(room(), seed) for seed in (0, 1)]


def test_imo_test_4_door_lets_0_9_to_1_33_persons_per_second_through(imo4) -> None:
    for run in imo4:
        assert len(run["t"]) == 100
        assert 0.9 <= steady_flow(run["t"]) <= 1.33


def test_bodies_in_a_crowded_room_egress_keep_two_radii_apart_within_the_tolerance(imo4) -> None:
    for run in imo4:
        assert run["closest"] >= 2 * RADIUS - OVERLAP_TOLERANCE_M


def test_nobody_enters_a_wall_during_a_crowded_egress(imo4) -> None:
    for run in imo4:
        assert run["to_wall"] >= RADIUS - 1e-9


def test_an_exit_in_a_wall_line_holds_bodies_and_limits_the_flow(imo4) -> None:
    # people are in the exit cell before they leave, and 100 people take far longer than the
    # 8 m walk alone (about 6 s) to get out through it
    for run in imo4:
        assert run["in_exit"] >= 1
        assert run["t"][-1] > 60.0


def test_a_wider_door_lets_more_people_through() -> None:
    one = steady_flow(egress(room(door=1, population=60), 3)["t"])
    two = steady_flow(egress(room(door=2, population=60), 3)["t"])
    three = steady_flow(egress(room(door=3, population=60), 3)["t"])
    assert one * 1.4 < two < three


def test_a_lone_walker_covers_a_40_m_corridor_in_26_to_34_s() -> None:
    # RiMEA test 1: 40 m x 2 m, 1.33 m/s
    line = "#" + ":" * 40 + "E"
    b = Building.from_maps(
        ["\n".join(["#" * 42, line, line, "#" * 42])], stairwells=[], population_per_floor=[1]
    )
    cfg = SimConfig(max_duration_s=60.0, walk_speed_mean_mps=1.33, walk_speed_std_mps=0.0)
    sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.NONE), robots=False)
    sim.reset(0)
    sim._pos[0] = (1.25, 1.5)
    sim._heading[0] = 0.0
    res = sim.run()
    assert res.evacuated == 1
    assert 26.0 <= sim.people_event_time[0] <= 34.0


def test_nobody_cuts_a_corner_through_the_wall() -> None:
    # RiMEA test 6: 20 people walk 12 m along a 2 m corridor, round a left-hand corner, 12 m on
    grid = [["#"] * 16 for _ in range(16)]
    for c in range(1, 15):
        grid[13][c] = grid[14][c] = ":"
    for r in range(1, 15):
        grid[r][13] = grid[r][14] = ":"
    grid[0][13] = grid[0][14] = "E"
    b = Building.from_maps(
        ["\n".join("".join(r) for r in grid)],
        stairwells=[],
        population_per_floor=[20],
        spawn_rects=[[Rect(13, 1, 14, 6)]],
    )
    run = egress(b, 0, max_s=120.0)
    assert len(run["t"]) == 20
    assert run["to_wall"] >= RADIUS - 1e-9
    assert run["closest"] >= 2 * RADIUS - OVERLAP_TOLERANCE_M


def test_a_crowded_room_spawns_several_people_per_cell_apart_and_clear_of_walls() -> None:
    b = room()
    sim = Simulation(b, fire=FireScenario(FireMode.NONE), robots=False)
    sim.reset(4)
    p = sim.people_pos.copy()
    per_cell = np.bincount((p[:, 1].astype(int) * b.cols + p[:, 0].astype(int)), minlength=b.rows * b.cols)
    assert per_cell.max() >= 3  # 100 people in 40 cells
    d = np.hypot(p[:, None, 0] - p[None, :, 0], p[:, None, 1] - p[None, :, 1])
    np.fill_diagonal(d, np.inf)
    assert d.min() >= 2 * RADIUS
    assert min(wall_clearance(b, 0, x, y) for x, y in p) >= RADIUS
    sim.reset(4)
    assert np.array_equal(sim.people_pos, p)
    sim.reset(5)
    assert not np.array_equal(sim.people_pos, p)


def test_a_floor_too_small_for_its_bodies_is_refused() -> None:
    with pytest.raises(ValueError, match="room for at most"):
        Simulation(room(width=2, depth=2, population=19), fire=FireScenario(FireMode.NONE), robots=False)


# ----------------------------------------------------------------------------------------------
# the compiled step against a plain all-pairs reference
# ----------------------------------------------------------------------------------------------
def reference_step(b: Building, sim: Simulation, cfg: SimConfig) -> np.ndarray:
    """The collision-free speed model of ``kernels.walking`` for one tick, over all pairs (no cell
    index), for people whose targets the step does not change (exits, leaders, far waypoints)."""
    cs = b.cell_size_m
    pos = sim._pos
    n = len(pos)
    l2 = 2 * cfg.body_radius_m
    r = cfg.body_radius_m
    new = pos.copy()
    active = [i for i in range(n) if sim._status[i] == PersonStatus.ACTIVE]
    for i in active:
        x, y = pos[i]
        tk = sim._target_kind[i]
        gx, gy = sim._target[i]
        if tk == TargetKind.EXIT:
            tc = sim._target_cell[i]
            gx += sim._exit_dir[0, tc // b.cols, tc % b.cols, 0] * 0.5 * cs
            gy += sim._exit_dir[0, tc // b.cols, tc % b.cols, 1] * 0.5 * cs
        stop = cfg.follow_distance_m if tk == TargetKind.LEADER else (0.0 if tk == TargetKind.EXIT else 0.05)
        dist = math.hypot(gx - x, gy - y)
        want = tk != TargetKind.NONE and dist > stop
        ux, uy = ((gx - x) / dist, (gy - y) / dist) if want else (0.0, 0.0)
        v0 = sim._speed[i]
        horizon = l2 + v0 * cfg.time_gap_s
        rx = ry = 0.0
        overlap = False
        near = []
        for j in active:
            if j == i:
                continue
            dx, dy = x - pos[j, 0], y - pos[j, 1]
            d = math.hypot(dx, dy)
            if d >= horizon:
                continue
            overlap |= d < l2
            w = cfg.neighbour_repulsion * math.exp((l2 - d) / cfg.neighbour_repulsion_range_m)
            rx += w * dx / d
            ry += w * dy / d
            near.append((-dx, -dy, d))
        c0, r0 = int(x // cs), int(y // cs)
        wx = wy = 0.0
        for rr in range(r0 - 1, r0 + 2):
            for cc in range(c0 - 1, c0 + 2):
                if 0 <= rr < b.rows and 0 <= cc < b.cols and b.cells[0, rr, cc] != CellType.WALL:
                    continue
                qx = min(max(x, cc * cs), (cc + 1) * cs)
                qy = min(max(y, rr * cs), (rr + 1) * cs)
                d = math.hypot(x - qx, y - qy)
                if d < 1e-9:
                    continue
                overlap |= d < r
                w = cfg.wall_repulsion * math.exp((r - d) / cfg.wall_repulsion_range_m)
                wx += w * (x - qx) / d
                wy += w * (y - qy) / d
        if not want and not overlap:
            continue
        ex, ey = ux + rx + wx, uy + ry + wy
        back = ex * ux + ey * uy
        if want and (wx, wy) != (0.0, 0.0) and back < 0 and (ux + rx) * ux + (uy + ry) * uy >= 0:
            ex, ey = ex - back * ux, ey - back * uy  # walls stop, they do not throw back
        norm = math.hypot(ex, ey)
        if norm < 1e-9:
            continue
        ex, ey = ex / norm, ey / norm

        def in_way(dx: float, dy: float, x=x, y=y, gx=gx, gy=gy, dist=dist, want=want) -> bool:
            # right of way: only a neighbour nearer to the goal than the walker stops it
            return not want or math.hypot(gx - x - dx, gy - y - dy) < dist

        gaps = [
            d - l2
            for (dx, dy, d) in near
            if dx * ex + dy * ey >= 0 and abs(dx * ey - dy * ex) <= l2 and in_way(dx, dy)
        ]
        v = min(v0, max(0.0, min(gaps, default=math.inf) / cfg.time_gap_s))
        step = v * cfg.dt_s
        if want and tk != TargetKind.EXIT:
            step = min(step, dist - stop)
        if step <= 0:
            continue
        nx, ny = K.push_out_of_walls.py_func(b.cells, sim._near_solid, 0, x + ex * step, y + ey * step, r, cs)
        if b.cells[0, int(ny // cs), int(nx // cs)] == CellType.WALL:
            continue
        mx, my = nx - x, ny - y
        if any(math.hypot(dx - mx, dy - my) < min(l2, d) and in_way(dx, dy) for (dx, dy, d) in near):
            continue
        new[i] = nx, ny
    disp = np.zeros_like(new)
    for i in active:
        for j in active:
            d = math.hypot(*(new[i] - new[j]))
            if j != i and d < l2:
                disp[i] += (new[i] - new[j]) / d * 0.5 * (l2 - d)
    for i in active:
        if disp[i].any():
            x, y = K.push_out_of_walls.py_func(b.cells, sim._near_solid, 0, *(new[i] + disp[i]), r, cs)
            if b.cells[0, int(y // cs), int(x // cs)] != CellType.WALL:
                new[i] = x, y
    return new


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_compiled_step_matches_the_all_pairs_reference(seed: int) -> None:
    b = room(door=2, population=90)
    cfg = SimConfig()
    sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.NONE), robots=False)
    sim.reset(seed)
    rng = np.random.default_rng(seed)
    exit_cells = np.flatnonzero(b.cells[0].reshape(-1) == CellType.EXIT)
    for _ in range(25):  # into a crowd at the door
        sim.step()
    n = sim.n_people
    kinds = rng.choice([TargetKind.EXIT, TargetKind.LEADER, TargetKind.NONE, TargetKind.WAYPOINT], size=n)
    for i in range(n):
        sim._target_kind[i] = kinds[i]
        if kinds[i] == TargetKind.EXIT:
            k = int(rng.choice(exit_cells))
            sim._target_cell[i] = k
            sim._target[i] = ((k % b.cols + 0.5), (k // b.cols + 0.5))
        else:
            sim._target[i] = rng.uniform([1.0, 1.0], [9.0, 6.0])
            while math.hypot(*(sim._target[i] - sim._pos[i])) < 1.0:  # not arrived (the step would retarget)
                sim._target[i] = rng.uniform([1.0, 1.0], [9.0, 6.0])
            sim._target_cell[i] = int(sim._target[i, 1]) * b.cols + int(sim._target[i, 0])
    sim._progress_dist[:] = 0.0  # no progress bookkeeping in the comparison
    if seed == 2:
        sim._pos[1] = sim._pos[0] + (0.1, 0.05)  # an overlap to resolve
    expected = reference_step(b, sim, cfg)
    K.build_cell_index(
        sim._pos, sim._floor, sim._status, b.n_floors, b.rows, b.cols, b.cell_size_m,
        sim._cell_head, sim._cell_count, sim._cell_next, sim._cell_key,
    )  # fmt: skip
    new = np.zeros_like(sim._pos)
    K.walk_people(
        cfg.dt_s, sim.t_s, b.cell_size_m, sim._cells, sim._burning, sim._exit_dir, sim._pos, sim._floor,
        sim._status, sim._heading, sim._speed, sim._target, sim._target_kind, sim._target_cell,
        sim._memory, sim._memory_head, sim._progress_dist, sim._progress_t, sim._cell_head,
        sim._cell_count, sim._cell_next, sim._near_solid, cfg.body_radius_m, cfg.follow_distance_m,
        cfg.flame_avoid_radius_m, cfg.time_gap_s, cfg.neighbour_repulsion,
        cfg.neighbour_repulsion_range_m, cfg.wall_repulsion, cfg.wall_repulsion_range_m, sim._nbr, new,
    )  # fmt: skip
    moved = np.hypot(*(new - sim._pos).T) > 1e-6
    assert moved.sum() >= 20
    np.testing.assert_allclose(new, expected, atol=1e-9)


def test_a_wall_corner_stops_a_step_into_it_but_does_not_throw_the_walker_back() -> None:
    """A person pressed against the wall corner beside a 1 m exit, aiming at the exit's middle (where
    two people once swung back and forth for 100 s in an IMO 9 hall): the wall's push may turn the
    step sideways, never back against the wish, so each step slides them into the opening."""
    b = room(width=20, depth=12, door=1, population=1)
    cfg = SimConfig()
    r_exit = (12 - 1) // 2 + 1  # the exit's row (the room starts below the top wall row)
    sim = Simulation(
        b, config=cfg, fire=FireScenario(FireMode.NONE), robots=False,
        start_positions=np.array([[0, 20.73, r_exit + 0.95]]),
    )  # fmt: skip
    sim.reset(0)
    k = r_exit * b.cols + 21
    assert b.cells[0, r_exit, 21] == CellType.EXIT
    sim._target_kind[0] = TargetKind.EXIT
    sim._target_cell[0] = k
    sim._target[0] = (21.5, r_exit + 0.5)
    gx, gy = 21.5 + sim._exit_dir[0, r_exit, 21, 0] * 0.5, r_exit + 0.5
    for _ in range(20):
        K.build_cell_index(
            sim._pos, sim._floor, sim._status, b.n_floors, b.rows, b.cols, b.cell_size_m,
            sim._cell_head, sim._cell_count, sim._cell_next, sim._cell_key,
        )  # fmt: skip
        new = np.zeros_like(sim._pos)
        K.walk_people(
            cfg.dt_s, sim.t_s, b.cell_size_m, sim._cells, sim._burning, sim._exit_dir, sim._pos,
            sim._floor, sim._status, sim._heading, sim._speed, sim._target, sim._target_kind,
            sim._target_cell, sim._memory, sim._memory_head, sim._progress_dist, sim._progress_t,
            sim._cell_head, sim._cell_count, sim._cell_next, sim._near_solid, cfg.body_radius_m,
            cfg.follow_distance_m, cfg.flame_avoid_radius_m, cfg.time_gap_s, cfg.neighbour_repulsion,
            cfg.neighbour_repulsion_range_m, cfg.wall_repulsion, cfg.wall_repulsion_range_m, sim._nbr, new,
        )  # fmt: skip
        x, y = sim._pos[0]
        wish = np.array([gx - x, gy - y])
        assert float(np.dot(new[0] - sim._pos[0], wish)) >= -1e-12
        sim._pos[:] = new
    assert sim._pos[0, 0] > 21.0  # in the exit cell


def test_floors_burning_marks_exactly_the_floors_with_a_burning_cell_read_by_word_or_by_cell() -> None:
    b = generate_building(0, n_floors=4, population_per_floor=10)
    sim = Simulation(b, fire=FireScenario(FireMode.NONE), robots=False)
    sim.reset(0)
    plane = b.rows * b.cols
    rng = np.random.default_rng(3)
    for case in range(6):
        sim._burning[:] = False
        for f in rng.choice(b.n_floors, size=case % b.n_floors, replace=False):
            r, c = rng.integers(b.rows), rng.integers(b.cols)
            sim._burning[f, r, c] = True
        expected = sim._burning.any(axis=(1, 2))
        by_word = K.floors_burning(sim._burning, sim._burn_words, b.n_floors, plane)
        by_cell = K.floors_burning(sim._burning, np.empty(0, np.uint64), b.n_floors, plane)
        np.testing.assert_array_equal(by_cell, expected)
        # a word across two floors may count for both; a floor with a flame is never missed
        assert (by_word >= expected).all()
        if not expected.any():
            assert not by_word.any()
