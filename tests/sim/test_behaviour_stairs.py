"""Stairs (docs/design.md §1.2): transit time from the flight's length and each person's own stair speed, the
stair doors' flow limit and first-come-first-served queues, descenders passing the floors between in
the well, and the up-and-over route of a person a robot sends upstairs."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest

from firescape.building.model import Building, CellType, Rect
from firescape.sim.config import SimConfig
from firescape.sim.fire import FireMode, FireScenario
from firescape.sim.simulation import Simulation
from firescape.sim.state import Command, PersonStatus

DT = SimConfig().dt_s

# people start on floor 2 and walk down the west stairwell to floor 1's exit
DOWN = [
    """
#####################
#::^::###############
#:::::###############
###::################
#:::::::::::::::::::E
#:::::::::::::::::::#
#####################
""",
    """
#####################
#::v::###############
#:::::###############
###::################
#:::::::::::::::::::#
#:::::::::::::::::::#
#####################
""",
]


def _down_run(
    n: int,
    speed_mps: float,
    flight_m: float | None = None,
    flow: float = 1.2,
    seed: int = 0,
    speed_std_mps: float = 0.0,
) -> tuple[Simulation, dict[int, float], dict[int, float]]:
    """Step an episode of ``n`` people walking down; returns when each entered and left the stairs."""
    b = Building.from_maps(
        DOWN,
        stairwells=[("west", Rect(1, 1, 2, 5))],
        population_per_floor=[0, n],
        spawn_rects=[None, [Rect(4, 1, 5, 6)]],
        flight_lengths_m=None if flight_m is None else {"west": flight_m},
    )
    cfg = SimConfig(
        stair_flow_per_s=flow,
        walk_speed_mean_mps=speed_mps,
        walk_speed_std_mps=speed_std_mps,
        max_duration_s=200.0,
    )
    sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.NONE), robots=False)
    sim.reset(seed)
    entered: dict[int, float] = {}
    arrived: dict[int, float] = {}
    prev = sim.people_status.copy()
    while not sim.done:
        sim.step()
        st = sim.people_status
        for i in np.nonzero((st == PersonStatus.IN_STAIRS) & (prev != PersonStatus.IN_STAIRS))[0]:
            entered[int(i)] = sim.t_s
        for i in sim.events.arrived_by_stairs:
            arrived[int(i)] = sim.t_s
        prev = st.copy()
    assert sorted(entered) == sorted(arrived) == list(range(n))
    return sim, entered, arrived


def _transits(entered: dict[int, float], arrived: dict[int, float]) -> np.ndarray:
    return np.array([arrived[i] - entered[i] for i in sorted(entered)])


def test_a_flight_takes_its_length_at_each_persons_own_stair_speed() -> None:
    sim, entered, arrived = _down_run(3, speed_mps=1.2)
    cfg = sim.config
    expected = cfg.stair_flight_length_m / (1.2 * cfg.stair_down_speed_factor)
    np.testing.assert_allclose(sim.people_speed_mps, 1.2)
    for t in _transits(entered, arrived):
        assert expected - 1e-6 <= t <= expected + DT + 1e-6
    assert sim.result().evacuated == 3


def test_a_slow_walker_takes_longer_on_the_stairs_than_a_fast_one() -> None:
    _, e_slow, a_slow = _down_run(1, speed_mps=0.7)
    _, e_fast, a_fast = _down_run(1, speed_mps=1.6)
    slow, fast = _transits(e_slow, a_slow)[0], _transits(e_fast, a_fast)[0]
    assert slow > fast + 5.0
    assert slow / fast == pytest.approx(1.6 / 0.7, rel=0.03)


def test_a_longer_flight_takes_longer() -> None:
    _, e_short, a_short = _down_run(1, speed_mps=1.34, flight_m=5.0)
    _, e_long, a_long = _down_run(1, speed_mps=1.34, flight_m=15.0)
    short, long_ = _transits(e_short, a_short)[0], _transits(e_long, a_long)[0]
    assert long_ > short + 10.0
    assert long_ / short == pytest.approx(3.0, rel=0.03)


@pytest.mark.parametrize("flow", [1.2, 0.4])
def test_the_stairwell_lets_no_more_than_its_flow_limit_through(flow: float) -> None:
    _, entered, arrived = _down_run(6, speed_mps=1.34, flow=flow)
    for times, slack in ((entered, 0.0), (arrived, DT)):
        t = np.sort(np.array(list(times.values())))
        assert np.diff(t).min() >= 1.0 / flow - slack - 1e-9
        # in any window of w seconds at most flow * w + 1 people enter (or arrive)
        for w in (2.0, 5.0):
            most = max(int(np.sum((t >= t0) & (t < t0 + w))) for t0 in t)
            assert most <= flow * w + 1


@pytest.mark.parametrize("seed", [0, 1])
def test_people_come_out_of_a_flight_in_the_order_they_went_in_and_no_faster_than_the_flow_limit(
    seed: int,
) -> None:
    sim, entered, arrived = _down_run(8, speed_mps=1.2, speed_std_mps=0.4, seed=seed)
    assert np.ptp(sim.people_speed_mps) > 0.3  # fast walkers behind slow ones
    order_in = sorted(entered, key=entered.get)
    order_out = sorted(arrived, key=arrived.get)
    assert order_in == order_out
    gaps = np.diff(np.sort(np.array(list(arrived.values()))))
    assert gaps.min() >= 1.0 / sim.config.stair_flow_per_s - DT - 1e-9  # seen at the next tick
    cfg = sim.config
    for i in entered:  # nobody faster than their own stair speed
        own = cfg.stair_flight_length_m / (sim.people_speed_mps[i] * cfg.stair_down_speed_factor)
        assert arrived[i] - entered[i] >= own - 1e-6


# a robot on floor 1 sends its follower up the west stairwell, which floor 1's exit cannot be reached
# from; on floor 2 the person must take the east stairwell down (not the west one back) to the exit
UP_AND_OVER = [
    """
#######################
#::^::#######..^..#####
#:::::#######.....#####
#:::::#######........E#
#######################
""",
    """
#######################
#::v::#######..v..#####
#:::::::::::::::::#####
#:::::::::::::::::#####
#######################
""",
]


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_person_sent_upstairs_climbs_and_comes_down_the_other_stairwell(seed: int) -> None:
    b = Building.from_maps(
        UP_AND_OVER,
        stairwells=[("west", Rect(1, 1, 2, 5)), ("east", Rect(1, 13, 2, 17))],
        population_per_floor=[1, 0],
        spawn_rects=[[Rect(3, 1, 3, 5)], None],
    )
    cfg = SimConfig(walk_speed_std_mps=0.0, max_duration_s=200.0)
    sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.NONE), robots=True)
    sim.reset(seed)
    sim.set_robot_command(0, Command.UPSTAIRS)
    floors = [0]
    entered = arrived = None
    while not sim.done:
        was = int(sim.people_status[0])
        sim.step()
        if (
            was != PersonStatus.IN_STAIRS
            and sim.people_status[0] == PersonStatus.IN_STAIRS
            and entered is None
        ):
            entered = sim.t_s
        if 0 in sim.events.arrived_by_stairs:
            floors.append(int(sim.people_floor[0]))
            if arrived is None:
                arrived = sim.t_s
                x, y = sim.people_pos[0]
                assert b.stairwells[0].rect.contains(int(y), int(x))  # the west landing, floor 2
    assert floors == [0, 1, 0], "up the west stairwell, then down the east one"
    assert sim.people_status[0] == PersonStatus.EVACUATED
    up = arrived - entered
    expected = cfg.stair_flight_length_m / (cfg.walk_speed_mean_mps * cfg.stair_up_speed_factor)
    assert expected - 1e-6 <= up <= expected + DT + 1e-6
    assert up > cfg.stair_flight_length_m / (cfg.walk_speed_mean_mps * cfg.stair_down_speed_factor)


def test_stairs_are_deterministic() -> None:
    a = _down_run(5, speed_mps=1.1, seed=3)
    b = _down_run(5, speed_mps=1.1, seed=3)
    assert a[1] == b[1] and a[2] == b[2]
    np.testing.assert_array_equal(a[0].people_health, b[0].people_health)
    np.testing.assert_array_equal(a[0].people_pos, b[0].people_pos)


# --------------------------------------------------------------------------------------------------
# a tower of floors on one stairwell: each floor's stair door up is at the landing's other end from
# its stair door down (columns 1 and 5 alternate), the exit is on floor 1
def tower_maps(n_floors: int) -> list[str]:
    maps = []
    for f in range(n_floors):
        row = list("#:::::###############")
        if f < n_floors - 1:
            row[1 if f % 2 == 0 else 5] = "^"
        if f > 0:
            row[1 if (f - 1) % 2 == 0 else 5] = "v"
        last = "#:::::::::::::::::::E" if f == 0 else "#:::::::::::::::::::#"
        rows = ["#" * 21, "".join(row), "#:::::###############", "###::################", last]
        maps.append("\n".join([*rows, "#:::::::::::::::::::#", "#" * 21]) + "\n")
    return maps


TOWER_SPAWN = Rect(4, 6, 5, 19)


def tower(population_per_floor: list[int]) -> Building:
    n = len(population_per_floor)
    return Building.from_maps(
        tower_maps(n),
        stairwells=[("west", Rect(1, 1, 2, 5))],
        population_per_floor=population_per_floor,
        spawn_rects=[None if k == 0 else [TOWER_SPAWN] for k in population_per_floor],
    )


@dataclass
class TowerRun:
    sim: Simulation
    start_floor: np.ndarray
    entered: dict[int, float]  # when each person first went onto the stairs
    came_off: list[tuple[float, int, int]]  # (t, person, floor) of every arrival by stairs
    door_entries: dict[int, list[float]]  # per floor: when a walker there went onto the stairs
    at_door: dict[int, int]  # per person: the tick they first stood at floor 2's stair door down
    passed: dict[int, int]  # per person: the tick they came down past floor 2 in the well


def run_tower(
    population_per_floor: list[int], seed: int = 0, fire_cell: tuple[int, int, int] | None = None
) -> TowerRun:
    """Step an episode in ``tower`` with no fire (or one source at ``fire_cell``, floor, row, col,
    placed at t = 0 and not spreading), recording who goes onto and comes off the stairs where."""
    b = tower(population_per_floor)
    cfg = SimConfig(
        max_duration_s=400.0, smoke_damage_per_s=0.0, spread_rate_per_s=0.0, fire_sources=1, first_fire_s=0.0
    )
    mode = FireMode.NONE if fire_cell is None else FireMode.EXTERNAL
    sim = Simulation(b, config=cfg, fire=FireScenario(mode), robots=False)
    sim.reset(seed)
    if fire_cell is not None:
        f, r, c = fire_cell
        placed = sim.place_fire(f, c + 0.5, r + 0.5, relocate_invalid=False)
        assert placed.outcome.name == "PLACED"
    door_f2 = next(d for d in b.stair_doors if d.floor == 1 and d.kind == CellType.STAIR_DOWN)
    door_xy = np.array([door_f2.col + 0.5, door_f2.row + 0.5]) * b.cell_size_m
    run = TowerRun(sim, sim.people_floor.copy(), {}, [], {f: [] for f in range(b.n_floors)}, {}, {})
    prev_status, prev_floor = sim.people_status.copy(), sim.people_floor.copy()
    while not sim.done:
        sim.step()
        st, fl = sim.people_status, sim.people_floor
        for i in np.nonzero((st == PersonStatus.IN_STAIRS) & (prev_status == PersonStatus.ACTIVE))[0]:
            run.entered.setdefault(int(i), sim.t_s)
            run.door_entries[int(prev_floor[i])].append(sim.t_s)
        for i in sim.events.arrived_by_stairs:
            run.came_off.append((sim.t_s, int(i), int(fl[i])))
        walking = (st == PersonStatus.ACTIVE) | (
            (st == PersonStatus.IN_STAIRS) & (prev_status == PersonStatus.ACTIVE)
        )
        near = walking & (fl == 1)  # (one who went in this tick stands where they went in)
        near &= np.hypot(*(sim.people_pos - door_xy).T) < 0.75 * b.cell_size_m
        for i in np.nonzero(near)[0]:
            run.at_door.setdefault(int(i), sim.tick)
        down = (st == PersonStatus.IN_STAIRS) & (prev_status == PersonStatus.IN_STAIRS) & (fl == 1)
        for i in np.nonzero(down & (prev_floor == 2))[0]:
            run.passed[int(i)] = sim.tick
        prev_status, prev_floor = st.copy(), fl.copy()
    return run


def test_a_descender_passes_the_floors_between_in_the_well_and_comes_off_only_at_the_foot() -> None:
    run = run_tower([0, 0, 0, 1])
    sim, cfg = run.sim, run.sim.config
    assert [(i, f) for _, i, f in run.came_off] == [(0, 0)], "off the stairs on floor 1 only"
    assert sim.people_status[0] == PersonStatus.EVACUATED
    flight_s = cfg.stair_flight_length_m / (sim.people_speed_mps[0] * cfg.stair_down_speed_factor)
    down_s = run.came_off[0][0] - run.entered[0]
    assert 3 * flight_s - 1e-6 <= down_s <= 3 * flight_s + 3 * DT + 1e-6  # three flights, no landing walks


def test_a_descender_steps_out_where_flames_stand_between_the_landings_doors() -> None:
    b = tower([0, 0, 1])
    door = next(d for d in b.stair_doors if d.floor == 1 and d.kind == CellType.STAIR_DOWN)
    landing = next(
        (door.row + dr, door.col + dc)
        for dr, dc in ((0, 1), (0, -1), (1, 0))
        if b.cells[1, door.row + dr, door.col + dc] == CellType.FLOOR
    )
    run = run_tower([0, 0, 1], fire_cell=(1, *landing))
    assert run.came_off and run.came_off[0][1:] == (0, 1), "off the stairs on floor 2, by the flames"
    assert run_tower([0, 0, 1]).came_off[0][1:] == (0, 0)  # with no fire, straight to floor 1


def test_two_floors_queueing_at_one_stairwell_are_both_served() -> None:
    run = run_tower([0, 30, 30], seed=0)
    assert run.sim.result().evacuated == 60
    foot = [i for _, i, f in sorted(run.came_off) if f == 0]
    assert len(foot) == 60
    # neither floor waits for the other to empty (served by index, floor 3 went after floor 2)
    first_half = run.start_floor[foot[:30]]
    assert (first_half == 1).sum() >= 5 and (first_half == 2).sum() >= 5, first_half


@pytest.mark.parametrize("seed", [0, 1])
def test_a_stair_door_lets_in_whoever_set_out_for_the_stairs_first_of_those_waiting_at_it(seed: int) -> None:
    """At floor 2's door down, walkers of floor 2 and people coming down from floor 3 wait together;
    whoever is let in set out for the stairs (on their own floor) no later than anyone left waiting
    (ties by index). White-box: the queues are not in the public views."""
    b = tower([0, 20, 20])
    cfg = SimConfig(max_duration_s=400.0, smoke_damage_per_s=0.0)
    sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.NONE), robots=False)
    sim.reset(seed)
    d = next(
        k for k, door in enumerate(b.stair_doors) if door.floor == 1 and door.kind == CellType.STAIR_DOWN
    )
    door = b.stair_doors[d]
    centre = np.array([door.col + 0.5, door.row + 0.5]) * b.cell_size_m
    in_flight = np.zeros(sim.n_people, dtype=bool)
    checked = passed_by = 0
    while not sim.done:
        sim.step()
        st = sim.people_status
        now = (st == PersonStatus.IN_STAIRS) & (sim._stair_door == d) & (sim._queue_door < 0)
        entrants = np.nonzero(now & ~in_flight)[0]
        in_flight = now | ((st == PersonStatus.IN_STAIRS) & (sim._stair_door == d))
        if len(entrants) == 0:
            continue
        assert len(entrants) == 1, "one person per tick and door"
        (i,) = entrants
        waiting = sim._queue_door == d
        reach = np.hypot(*(sim.people_pos - centre).T) < 0.75 * b.cell_size_m
        waiting &= (st == PersonStatus.IN_STAIRS) | ((st == PersonStatus.ACTIVE) & reach)
        since = sim._queue_since
        for j in np.nonzero(waiting)[0]:
            assert (since[i], i) < (since[j], j), f"{i} (since {since[i]}) let in before {j} ({since[j]})"
        checked += int(waiting.sum())
        passed_by += int(sim.people_floor[i] == 1 and run_from(b, i) == 2)
    assert sim.result().evacuated == 40
    assert checked > 20 and passed_by > 5  # the door had a queue, and people from above in it


def run_from(b: Building, i: int) -> int:
    """The floor (0-based) person ``i`` starts on: people are numbered floor by floor."""
    return int(np.searchsorted(np.cumsum(b.population_per_floor), i, side="right"))


def test_each_stair_door_lets_no_more_than_the_flow_limit_into_its_flight() -> None:
    run = run_tower([0, 10, 10, 10], seed=1)
    flow = run.sim.config.stair_flow_per_s
    assert run.sim.result().evacuated == 30
    all_entries = []
    for f in (1, 2, 3):
        t = np.sort(np.array(run.door_entries[f]))
        assert len(t) >= 5
        assert np.diff(t).min() >= 1.0 / flow - 1e-9
        all_entries += list(t)
    foot = np.array(sorted(t for t, _, f in run.came_off if f == 0))
    assert np.diff(foot).min() >= 1.0 / flow - DT - 1e-9  # the bottom flight too, pass-throughs and all
    # the limit is each door's, not the well's: the doors of different floors let people in together
    t = np.sort(np.array(all_entries))
    assert np.diff(t).min() < 1.0 / flow


def test_a_full_flight_lets_nobody_else_in_until_someone_leaves_its_foot() -> None:
    """With room for 4 on a flight, the floor-3 door waits while 4 people are on its flight or
    waiting at its foot for floor 2's door, which floor 2's people share."""
    b = tower([0, 15, 15])
    cfg = SimConfig(max_duration_s=400.0, smoke_damage_per_s=0.0, stair_flight_capacity=4)
    sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.NONE), robots=False)
    sim.reset(0)
    doors = [k for k, door in enumerate(b.stair_doors) if door.kind == CellType.STAIR_DOWN]
    most = dict.fromkeys(doors, 0)
    while not sim.done:
        sim.step()
        on = sim.people_status == PersonStatus.IN_STAIRS
        for d in doors:
            most[d] = max(most[d], int((on & (sim._stair_door == d)).sum()))  # white-box
    assert sim.result().evacuated == 30
    assert max(most.values()) == 4


def test_a_queue_at_a_stairwell_is_deterministic() -> None:
    a = run_tower([0, 8, 8], seed=5)
    b = run_tower([0, 8, 8], seed=5)
    assert a.came_off == b.came_off and a.entered == b.entered
    np.testing.assert_array_equal(a.sim.people_pos, b.sim.people_pos)
    np.testing.assert_array_equal(a.sim.people_event_time, b.sim.people_event_time)
