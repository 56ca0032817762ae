"""No gridlock: a crowd with a way out always gets out (issue 29, step 1).

Rooms of 100 to 1,000 people with 1 to 4 exits of 1 to 3 m in long walls, short walls and corners,
the default building filled to several hundred people and generated buildings of several floors
(up to 8 floors and 2,000 people) with no fire: everyone leaves, and no exit goes 10 s without anyone
leaving through it while someone waits within 2 m of it. A few fixed small rooms and a small
generated building run in the default suite (each a few seconds); the full sweep is marked slow.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest

from firescape.building.generator import generate_building
from firescape.building.loader import default_building
from firescape.building.model import Building, CellType
from firescape.sim.config import SimConfig
from firescape.sim.fire import FireMode, FireScenario
from firescape.sim.simulation import Simulation
from firescape.sim.state import PersonStatus

WAIT_RADIUS_M = 2.0  # someone this near an exit is waiting at it
MAX_IDLE_EXIT_S = 10.0  # an exit with someone waiting at it lets someone out at least this often


@dataclass(frozen=True)
class Opening:
    """An exit in the room's outer wall: ``wall`` is N, S (the long walls), W or E (the short ones);
    ``at_m`` is where along that wall it starts (0: flush with the corner), ``width_m`` its width."""

    wall: str
    at_m: int
    width_m: int


def room(width_m: int, depth_m: int, openings: list[Opening], population: int) -> Building:
    """A ``width_m`` x ``depth_m`` room (1 m cells) with the given exits in its wall line."""
    grid = [["#"] * (width_m + 2) for _ in range(depth_m + 2)]
    for r in range(1, depth_m + 1):
        for c in range(1, width_m + 1):
            grid[r][c] = "."
    for o in openings:
        span = width_m if o.wall in "NS" else depth_m
        if not (o.at_m >= 0 and o.at_m + o.width_m <= span):
            raise ValueError(f"opening {o} does not fit a {span} m wall")
        for k in range(o.at_m + 1, o.at_m + o.width_m + 1):
            r, c = {"N": (0, k), "S": (depth_m + 1, k), "W": (k, 0), "E": (k, width_m + 1)}[o.wall]
            grid[r][c] = "E"
    text = "\n".join("".join(row) for row in grid)
    return Building.from_maps([text], stairwells=[], population_per_floor=[population])


@dataclass(frozen=True)
class Watch:
    """What an egress came to: how many of how many got out, when the last did, and the longest
    spell any exit went with someone within ``WAIT_RADIUS_M`` of it and no one leaving through it."""

    population: int
    evacuated: int
    last_out_s: float
    longest_idle_exit_s: float
    in_stairs_at_end: int = 0  # of those still inside, how many were on the stairs


def _exit_groups(b: Building) -> list[tuple[int, np.ndarray]]:
    """Per exit (4-connected group of exit cells on a floor): its floor and its cells' centres (m)."""
    from scipy.ndimage import label

    cs = b.cell_size_m
    out = []
    for f in range(b.n_floors):
        labels, n = label(b.cells[f] == CellType.EXIT)
        for g in range(1, n + 1):
            rr, cc = np.nonzero(labels == g)
            out.append((f, np.column_stack([(cc + 0.5) * cs, (rr + 0.5) * cs])))
    return out


def longest_idle_spell_s(times_s: np.ndarray, went: np.ndarray, near: np.ndarray) -> float:
    """The longest time any exit spent with someone near it (``near[k, g]`` at tick k) and no one
    leaving through it (``went[k, g]``); a departure or an empty neighbourhood ends a spell."""
    longest = 0.0
    for g in range(went.shape[1]):
        since = np.nan
        for t, w, n in zip(times_s, went[:, g], near[:, g], strict=True):
            if not np.isnan(since):
                longest = max(longest, t - since)
            if w or not n:
                since = t if (w and n) else np.nan
            elif np.isnan(since):
                since = t
    return longest


def watch_egress(b: Building, seed: int, max_s: float, population: int | None = None) -> Watch:
    """Run an egress with no fire and smoke off (no one dies of waiting), tick by tick, and watch
    every exit."""
    cfg = SimConfig(fire_sources=0, max_duration_s=max_s, smoke_damage_per_s=0.0)
    sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.NONE), robots=False, population=population)
    sim.reset(seed)
    groups = _exit_groups(b)
    times, went_rows, near_rows = [], [], []
    status = sim.people_status.copy()
    while not sim.done:
        sim.step()
        now = sim.people_status
        left = np.flatnonzero((now == PersonStatus.EVACUATED) & (status != PersonStatus.EVACUATED))
        status = now.copy()
        active = now == PersonStatus.ACTIVE
        went = np.zeros(len(groups), dtype=bool)
        near = np.zeros(len(groups), dtype=bool)
        for g, (f, centres) in enumerate(groups):
            for i in left:  # left through this exit: last seen in one of its cells
                if sim.people_floor[i] == f:
                    went[g] |= np.hypot(*(centres - sim.people_pos[i]).T).min() <= b.cell_size_m
            p = sim.people_pos[active & (sim.people_floor == f)]
            if len(p):
                d = np.hypot(p[:, None, 0] - centres[None, :, 0], p[:, None, 1] - centres[None, :, 1])
                near[g] = bool((d.min(axis=1) <= WAIT_RADIUS_M).any())
        times.append(sim.t_s)
        went_rows.append(went)
        near_rows.append(near)
    out = sim.people_status == PersonStatus.EVACUATED
    last = float(sim.people_event_time[out].max()) if out.any() else 0.0
    idle = longest_idle_spell_s(np.array(times), np.array(went_rows), np.array(near_rows))
    in_stairs = int((sim.people_status == PersonStatus.IN_STAIRS).sum())
    return Watch(sim.n_people, int(out.sum()), last, idle, in_stairs)


def assert_no_gridlock(w: Watch) -> None:
    assert w.evacuated == w.population, (
        f"{w.evacuated} of {w.population} got out (last at {w.last_out_s:.1f} s)"
    )
    assert w.longest_idle_exit_s <= MAX_IDLE_EXIT_S, (
        f"an exit went {w.longest_idle_exit_s:.1f} s with someone waiting at it and no one leaving"
    )


# ---------------------------------------------------------------------------------------------- fast
# small fixed rooms (each a few seconds): crowds dense at a narrow exit, where arches froze the old model
FAST = [
    # the old model let 18 and 138 of the 300 out, then froze the rest for good
    ("300 people, 20 x 15 m, one 1 m exit mid long wall, seed 0", (20, 15, [Opening("N", 9, 1)], 300, 0)),
    ("300 people, 20 x 15 m, one 1 m exit mid long wall, seed 1", (20, 15, [Opening("N", 9, 1)], 300, 1)),
    ("200 people, 15 x 15 m, one 1 m exit in a corner", (15, 15, [Opening("N", 0, 1)], 200, 1)),
    (
        "250 people, 20 x 15 m, 1 m exits in both short walls",
        (20, 15, [Opening("W", 7, 1), Opening("E", 3, 1)], 250, 0),
    ),
]


@pytest.mark.parametrize("case", [c for _, c in FAST], ids=[name for name, _ in FAST])
def test_a_dense_room_with_a_narrow_exit_empties_without_a_stalled_exit(case) -> None:
    width, depth, openings, population, seed = case
    assert_no_gridlock(watch_egress(room(width, depth, openings, population), seed, max_s=1500.0))


def test_the_600_person_room_of_the_issue_empties_through_two_1_m_exits() -> None:
    """30 x 20 m, 600 people (one per m²), two 1 m exits in one long wall, seed 0: the old walking
    model let 353 out and froze the other 247 for good."""
    b = room(30, 20, [Opening("N", 4, 1), Opening("N", 24, 1)], 600)
    assert_no_gridlock(watch_egress(b, seed=0, max_s=1500.0))


def test_an_exit_with_someone_waiting_and_no_one_leaving_counts_as_idle() -> None:
    t = np.arange(0.0, 30.0, 1.0)
    near = np.ones((30, 2), dtype=bool)
    went = np.zeros((30, 2), dtype=bool)
    went[::5, 0] = True  # exit 0 lets someone out every 5 s; exit 1 from 25 s only
    went[25, 1] = True
    near[:3, 1] = False  # and nobody waits at exit 1 for the first 3 s
    assert longest_idle_spell_s(t, went[:, :1], near[:, :1]) == 5.0
    assert longest_idle_spell_s(t, went, near) == 22.0


def test_a_room_left_too_soon_fails_the_check() -> None:
    w = watch_egress(room(10, 6, [Opening("E", 2, 1)], 20), seed=0, max_s=3.0)
    assert w.evacuated < w.population  # 3 s is too short for 20 people through 1 m
    with pytest.raises(AssertionError, match="got out"):
        assert_no_gridlock(w)


def test_a_generated_four_floor_building_of_240_people_empties_down_its_stairwells() -> None:
    """Four floors of 60 people on two stairwells: the upper floors' people come down past the
    floors between and out beside the stairwells' ground landings."""
    b = generate_building(0, n_floors=4, population_per_floor=60)
    assert_no_gridlock(watch_egress(b, seed=0, max_s=1500.0))


# ---------------------------------------------------------------------------------------------- slow
SWEEP = [
    # (width, depth, openings, population)
    (10, 10, [Opening("N", 4, 1)], 100),
    (10, 10, [Opening("W", 0, 1)], 100),
    (20, 10, [Opening("N", 0, 2), Opening("S", 17, 3)], 200),
    (20, 15, [Opening("W", 7, 1)], 300),
    (20, 15, [Opening("N", 5, 1), Opening("N", 14, 1)], 300),
    (30, 20, [Opening("N", 9, 1), Opening("N", 19, 1)], 450),
    (30, 20, [Opening("N", 9, 1), Opening("N", 19, 1)], 600),
    (30, 20, [Opening("S", 9, 1), Opening("S", 19, 1)], 600),
    (30, 20, [Opening("N", 0, 1), Opening("N", 29, 1)], 600),
    (30, 20, [Opening("W", 9, 2), Opening("E", 9, 2)], 600),
    (30, 20, [Opening("N", 9, 1), Opening("N", 19, 1), Opening("S", 9, 1), Opening("S", 19, 1)], 600),
    (30, 20, [Opening("N", 14, 3)], 600),
    (40, 25, [Opening("N", 10, 1), Opening("N", 28, 2), Opening("W", 0, 1), Opening("E", 12, 3)], 1000),
    (40, 25, [Opening("S", 19, 2)], 1000),
]


@pytest.mark.slow
@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("case", SWEEP, ids=[f"{w}x{d}-{len(o)}exits-{n}" for w, d, o, n in SWEEP])
def test_every_room_of_the_sweep_empties_without_a_stalled_exit(case, seed: int) -> None:
    width, depth, openings, population = case
    assert_no_gridlock(watch_egress(room(width, depth, openings, population), seed, max_s=2400.0))


@pytest.mark.slow
@pytest.mark.parametrize("population", [300, 600])
@pytest.mark.parametrize("seed", [0, 1])
def test_the_default_building_with_hundreds_of_people_and_no_fire_empties(population: int, seed: int) -> None:
    w = watch_egress(default_building(), seed, max_s=1500.0, population=population)
    assert_no_gridlock(w)


@pytest.mark.slow
def test_the_generated_eight_floor_building_of_2000_people_with_no_fire_empties() -> None:
    """``generate_building(0, n_floors=8, population_per_floor=250)``: with one admission per
    stairwell for all its floors, index-order service and an exit out of sight of the landings,
    458 of the 2,000 got out in 1,500 s (docs/measured/large-buildings.md, section (c))."""
    b = generate_building(0, n_floors=8, population_per_floor=250)
    w = watch_egress(b, seed=0, max_s=1500.0)
    assert w.in_stairs_at_end == 0
    assert_no_gridlock(w)
