"""World invariants checked at every tick of random episodes on small generated buildings.

Each episode: a generated building (small, a few seeds), random fire (FireMode.RANDOM), robots sent
to seeded random points with random commands every 20 ticks, 600 ticks (60 s) or until done. After
every tick the state is compared with the state before it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pytest

from firescape.building import CellType, generate_building
from firescape.sim.config import SimConfig
from firescape.sim.fire import FireMode, FireScenario
from firescape.sim.simulation import Simulation
from firescape.sim.state import Command, PersonStatus

TICKS = 600
RETARGET_EVERY = 20
# Bodies (radius 0.25 m, contact at 0.5 m) are soft: separation is two Jacobi passes, walls are hard,
# so a person pinned in a wall corner by another can be pushed well inside the other's radius.
# Measured minimum distance between two active people on one floor: 0.265 m over the episodes
# below; 0.176 m over 100 further random episodes of the same kind (a corner jam). The bound
# leaves room for that and still catches a broken separation step (which gives ~0 m).
MIN_BODY_DISTANCE_M = 0.15

# (building seed, rows, cols, people per floor, episode seed)
CASES = [
    (1, 20, 24, 5, 11),
    (2, 24, 32, 8, 12),
    (3, 30, 40, 10, 13),
    (5, 26, 36, 10, 14),
    (8, 30, 28, 7, 15),
    (13, 20, 24, 10, 16),
    (21, 22, 30, 10, 17),
    (34, 28, 36, 9, 18),
]

DEAD = (PersonStatus.DEAD_SMOKE, PersonStatus.DEAD_FIRE)


@dataclass
class Record:
    """What an episode did, so the test can also check that the invariants were exercised."""

    ticks: int = 0
    min_body_distance: float = np.inf
    min_wall_clearance: float = np.inf
    floor_changes: int = 0
    deaths: int = 0
    evacuations: int = 0
    new_burning: int = 0
    failures: list[str] = field(default_factory=list)


def _min_body_distance(pos: np.ndarray, floor: np.ndarray, active: np.ndarray, n_floors: int) -> float:
    best = np.inf
    for f in range(n_floors):
        p = pos[active & (floor == f)]
        if len(p) < 2:
            continue
        d = np.sqrt(((p[:, None, :] - p[None, :, :]) ** 2).sum(axis=-1))
        d[np.diag_indices(len(p))] = np.inf
        best = min(best, float(d.min()))
    return best


_NEIGHBOURS = np.array([(dr, dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1)])


def _min_wall_clearance(building, pos: np.ndarray, floor: np.ndarray) -> float:
    """Smallest distance from a person's centre to a wall cell (or the grid's edge) around it."""
    if len(pos) == 0:
        return np.inf
    cs = building.cell_size_m
    rr = np.floor(pos[:, 1] / cs).astype(int)[:, None] + _NEIGHBOURS[None, :, 0]
    cc = np.floor(pos[:, 0] / cs).astype(int)[:, None] + _NEIGHBOURS[None, :, 1]
    inside = (rr >= 0) & (cc >= 0) & (rr < building.rows) & (cc < building.cols)
    ff = np.broadcast_to(floor[:, None], rr.shape)
    solid = ~inside
    solid[inside] = building.cells[ff[inside], rr[inside], cc[inside]] == CellType.WALL
    qx = np.clip(pos[:, 0:1], cc * cs, (cc + 1) * cs)
    qy = np.clip(pos[:, 1:2], rr * cs, (rr + 1) * cs)
    d = np.hypot(pos[:, 0:1] - qx, pos[:, 1:2] - qy)
    return float(np.min(np.where(solid, d, np.inf)))


def run_episode(b_seed: int, rows: int, cols: int, pop: int, seed: int) -> Record:
    building = generate_building(b_seed, rows=rows, cols=cols, population_per_floor=pop)
    sim = Simulation(building, config=SimConfig(), fire=FireScenario(FireMode.RANDOM), robots=True)
    sim.reset(seed)
    rng = np.random.default_rng([b_seed, seed])
    cs = building.cell_size_m
    n = sim.n_people
    rec = Record()
    cells = building.cells
    main = building.main_area

    prev_status = sim.people_status.copy()
    prev_health = sim.people_health.copy()
    prev_floor = sim.people_floor.copy()
    prev_burning = sim.burning.copy()
    prev_alive = sim.robot_alive.copy()

    def fail(msg: str) -> None:
        rec.failures.append(f"building {b_seed} ({rows}x{cols}), seed {seed}, tick {sim.tick}: {msg}")

    for t in range(TICKS):
        if sim.done:
            break
        if t % RETARGET_EVERY == 0:
            for r in range(sim.n_robots):
                x, y = rng.uniform(0, building.width_m), rng.uniform(0, building.depth_m)
                sim.set_robot_target(r, float(x), float(y))
                sim.set_robot_command(r, Command(int(rng.integers(3))))
        sim.step()
        rec.ticks += 1
        ev = sim.events
        status = sim.people_status
        health = sim.people_health
        pos = sim.people_pos
        floor = sim.people_floor
        burning = sim.burning
        active = status == PersonStatus.ACTIVE

        # 1. no active person's centre inside a wall cell (or off the grid)
        ia = np.nonzero(active)[0]
        col = np.floor(pos[ia, 0] / cs).astype(int)
        row = np.floor(pos[ia, 1] / cs).astype(int)
        off = (col < 0) | (row < 0) | (col >= building.cols) | (row >= building.rows)
        if off.any():
            fail(f"people {ia[off].tolist()} are off the grid")
        else:
            in_wall = cells[floor[ia], row, col] == CellType.WALL
            if in_wall.any():
                fail(f"people {ia[in_wall].tolist()} stand in wall cells")

        # 2. health never rises, and never leaves [0, initial]
        if np.any(health > prev_health):
            fail(f"health rose for {np.nonzero(health > prev_health)[0].tolist()}")
        if np.any(health < 0) or np.any(health > sim.config.initial_health):
            fail("health out of [0, initial_health]")

        # 3. the head count is conserved
        counts = {s: int((status == s).sum()) for s in PersonStatus}
        if sum(counts.values()) != n:
            fail(f"status counts {counts} do not add up to {n}")
        res = sim.result()
        if (res.evacuated, res.smoke_deaths, res.fire_deaths) != (
            counts[PersonStatus.EVACUATED],
            counts[PersonStatus.DEAD_SMOKE],
            counts[PersonStatus.DEAD_FIRE],
        ):
            fail("result() disagrees with people_status")

        # 4. the dead stay dead (same cause), the evacuated stay out; both keep their health
        for s in (*DEAD, PersonStatus.EVACUATED):
            was = prev_status == s
            if np.any(status[was] != s):
                fail(f"people {np.nonzero(was & (status != s))[0].tolist()} left status {s.name}")
            if np.any(health[was] != prev_health[was]):
                fail(f"health changed after {s.name}")
        # status changes to DEAD_*/EVACUATED are exactly the tick's events
        for s, got in (
            (PersonStatus.DEAD_SMOKE, ev.died_smoke),
            (PersonStatus.DEAD_FIRE, ev.died_fire),
            (PersonStatus.EVACUATED, ev.evacuated),
        ):
            became = np.nonzero((status == s) & (prev_status != s))[0]
            if not np.array_equal(np.sort(got), became):
                fail(f"{s.name}: events {got.tolist()} vs status changes {became.tolist()}")
        dead_now = np.isin(status, DEAD)
        if np.any(health[dead_now] != 0.0):
            fail("a dead person has health above 0")
        rec.deaths = int(dead_now.sum())
        rec.evacuations = counts[PersonStatus.EVACUATED]

        # 5. a person's floor changes only when the tick reports an arrival by stairs, or on the
        # stairs (coming down past a landing to the next flight: down, staying in the well), by one
        # floor
        changed = np.nonzero(floor != prev_floor)[0]
        arrived = set(ev.arrived_by_stairs.tolist())
        passing = changed[
            (prev_status[changed] == PersonStatus.IN_STAIRS) & (status[changed] == PersonStatus.IN_STAIRS)
        ]
        if np.any(floor[passing] != prev_floor[passing] - 1):
            fail(f"people {passing.tolist()} passed a landing other than the one below")
        if not set(changed.tolist()) <= arrived | set(passing.tolist()):
            odd = sorted(set(changed.tolist()) - arrived - set(passing.tolist()))
            fail(f"floors of {odd} changed without an arrival event")
        if np.any(np.abs(floor[changed] - prev_floor[changed]) != 1):
            fail("a floor change skipped a floor")
        for i in arrived:
            if prev_status[i] != PersonStatus.IN_STAIRS or status[i] not in (PersonStatus.ACTIVE,):
                fail(f"person {i} arrived by stairs from status {prev_status[i]} to {status[i]}")
        rec.floor_changes += len(changed)

        # 6. every live robot is on a main-area cell of its own floor; the dead stay dead
        for r in range(sim.n_robots):
            if sim.robot_alive[r]:
                if not prev_alive[r]:
                    fail(f"robot {r} came back to life")
                x, y = sim.robot_pos[r]
                rc, rr = int(np.floor(x / cs)), int(np.floor(y / cs))
                if not (0 <= rr < building.rows and 0 <= rc < building.cols and main[r, rr, rc]):
                    fail(f"robot {r} at ({x:.3f}, {y:.3f}) is off its main area")

        # 7. burning cells never go out, and fire only burns on walkable non-stair cells
        if np.any(prev_burning & ~burning):
            fail("a burning cell went out")
        if np.any(burning & (cells == CellType.WALL)):
            fail("a wall cell burns")
        rec.new_burning += int((burning & ~prev_burning).sum())

        # 8. bodies
        closest = _min_body_distance(pos, floor, active, building.n_floors)
        rec.min_body_distance = min(rec.min_body_distance, closest)
        if not off.any():
            clearance = _min_wall_clearance(building, pos[ia], floor[ia])
            rec.min_wall_clearance = min(rec.min_wall_clearance, clearance)

        if len(rec.failures) > 10:
            break
        prev_status = status.copy()
        prev_health = health.copy()
        prev_floor = floor.copy()
        prev_burning = burning.copy()
        prev_alive = sim.robot_alive.copy()
    return rec


@pytest.fixture(scope="module")
def episodes() -> list[Record]:
    return [run_episode(*case) for case in CASES]


def test_invariants_hold_at_every_tick(episodes: list[Record]) -> None:
    failures = [f for rec in episodes for f in rec.failures]
    assert not failures, "\n".join(failures[:20])


def test_bodies_keep_apart(episodes: list[Record]) -> None:
    worst = min(rec.min_body_distance for rec in episodes)
    assert worst >= MIN_BODY_DISTANCE_M, f"two active people came {worst:.3f} m apart"


def test_bodies_keep_out_of_walls(episodes: list[Record]) -> None:
    """Walls are hard: no body (radius 0.25 m) overlaps a wall cell (measured: 0.25 m to within 4e-15)."""
    worst = min(rec.min_wall_clearance for rec in episodes)
    assert worst >= SimConfig().body_radius_m - 1e-6, f"a body came {worst:.6f} m from a wall"


def test_episodes_exercise_the_invariants(episodes: list[Record]) -> None:
    """The episodes are long and eventful enough for the checks above to mean something."""
    assert all(rec.ticks >= 300 for rec in episodes)
    assert sum(rec.new_burning for rec in episodes) > 50
    assert sum(rec.floor_changes for rec in episodes) > 0
    assert sum(rec.evacuations for rec in episodes) > 0
    # people do meet: bodies have been within touching distance (two radii and 5 cm) somewhere
    assert min(rec.min_body_distance for rec in episodes) < 2 * SimConfig().body_radius_m + 0.05
