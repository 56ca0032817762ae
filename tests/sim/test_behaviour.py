"""Behaviour of people, robots, stairs and fire on tiny hand-drawn buildings (docs/design.md §1)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from firescape.building import CellType, generate_building
from firescape.building.model import Building, Rect
from firescape.sim.config import SimConfig
from firescape.sim.fire import FireMode, FireScenario, FireSource, Level, LevelError, PlacementOutcome
from firescape.sim.simulation import Simulation
from firescape.sim.state import Command, LeaderKind, PersonMode, PersonStatus, TargetKind

DT = SimConfig().dt_s


def one_floor(text: str, population: int, spawn: list[Rect] | None = None) -> Building:
    return Building.from_maps(
        [text], stairwells=[], population_per_floor=[population], spawn_rects=[spawn] if spawn else None
    )


def run_until(sim: Simulation, cond, max_s: float) -> bool:
    """Step until ``cond(sim)`` holds after a tick (True) or ``max_s`` simulated seconds pass."""
    while sim.t_s < max_s - 1e-9 and not sim.done:
        sim.step()
        if cond(sim):
            return True
    return False


# ----------------------------------------------------------------------------------------------
# explorers, smoke and fire
# ----------------------------------------------------------------------------------------------
CORRIDOR = """
##############################
#............................E
##############################
"""


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_lone_explorer_finds_the_exit_of_a_corridor(seed: int) -> None:
    b = one_floor(CORRIDOR, 1, [Rect(1, 1, 1, 2)])  # spawned at the far (west) end
    sim = Simulation(b, fire=FireScenario(FireMode.NONE), robots=False)
    sim.reset(seed)
    assert sim.people_pos[0, 0] < 3.0
    res = sim.run()
    assert res.evacuated == 1 and res.smoke_deaths == 0 and res.fire_deaths == 0
    # 27 m to walk at 0.6..2 m/s, and some looking round: well under a minute
    assert 27.0 / sim.config.walk_speed_max_mps <= res.evacuation_time_s <= 60.0
    assert sim.people_status[0] == PersonStatus.EVACUATED


def test_health_is_frozen_at_evacuation() -> None:
    b = one_floor(CORRIDOR, 1, [Rect(1, 20, 1, 22)])
    sim = Simulation(
        b, fire=FireScenario(FireMode.NONE), robots=False, config=SimConfig(max_duration_s=120.0)
    )
    sim.reset(3)
    assert run_until(sim, lambda s: s.people_status[0] == PersonStatus.EVACUATED, 60.0)
    t_evac = float(sim.people_event_time[0])
    h = float(sim.people_health[0])
    assert t_evac == pytest.approx(sim.t_s)
    # 0.5 per second while inside (no damage is taken on the tick of leaving)
    assert abs(h - (100.0 - 0.5 * t_evac)) <= 0.5 * DT + 1e-6
    for _ in range(50):  # the clock runs on (a second, unrelated, person is not needed)
        sim.step()
    assert sim.people_health[0] == h
    assert sim.result().remaining_health == pytest.approx(h)
    assert sim.result().global_health == pytest.approx(h)


SEALED = """
###########
#....#....E
#....######
#....######
###########
"""


def test_smoke_alone_kills_at_200_s() -> None:
    b = one_floor(SEALED, 2, [Rect(1, 1, 3, 4)])  # a room with no way out; the exit lies elsewhere
    sim = Simulation(b, fire=FireScenario(FireMode.NONE), robots=False)
    sim.reset(0)
    health_at_100 = None
    while not sim.done:
        sim.step()
        if abs(sim.t_s - 100.0) < 1e-6:
            health_at_100 = sim.people_health.copy()
    np.testing.assert_allclose(health_at_100, 50.0, atol=1e-6)
    assert (sim.people_status == PersonStatus.DEAD_SMOKE).all()
    assert np.all(np.abs(sim.people_event_time - 200.0) <= DT + 1e-6)
    assert (sim.people_health == 0.0).all()
    res = sim.result()
    assert res.smoke_deaths == 2 and res.fire_deaths == 0 and res.evacuated == 0
    assert res.global_health == 0.0
    assert res.duration_s < 201.0  # the episode ends when nobody is left inside


def _walk_into_fire(seed: int, avoid_m: float) -> Simulation:
    """An explorer committed to the corridor's exit; a flame appears 2 m ahead of it (radiant heat
    off: these tests are about the burning cell itself)."""
    b = one_floor(CORRIDOR, 1, [Rect(1, 1, 1, 2)])
    cfg = SimConfig(
        heat_damage_per_s=0.0,
        flame_avoid_radius_m=avoid_m,
        fire_sources=1,
        first_fire_s=2.0,
        spread_rate_per_s=0.0,
        max_duration_s=80.0,
    )
    sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.EXTERNAL), robots=False)
    sim.reset(seed)
    assert run_until(sim, lambda s: s.fire_due and s.people_target_kind[0] == TargetKind.EXIT, 30.0)
    x = float(sim.people_pos[0, 0])
    p = sim.place_fire(0, x + 2.0, 1.5)
    assert p.outcome == PlacementOutcome.PLACED
    sim.run()
    return sim


@pytest.mark.parametrize("seed", [0, 1])
def test_walking_into_a_burning_cell_kills(seed: int) -> None:
    # flame avoidance off: the person keeps going for the exit and walks into the fire
    sim = _walk_into_fire(seed, avoid_m=0.0)
    assert sim.people_status[0] == PersonStatus.DEAD_FIRE
    assert sim.people_health[0] == 0.0
    x, y = sim.people_pos[0]
    assert sim.burning[0, int(y), int(x)], "a fire death happens on a burning cell"
    assert sim.result().fire_deaths == 1
    assert sim.people_event_time[0] < 30.0


def test_people_steer_clear_of_flames() -> None:
    # the same walk with flame avoidance on: the person never enters the burning cell
    sim = _walk_into_fire(0, avoid_m=1.5)
    assert sim.people_status[0] != PersonStatus.DEAD_FIRE


def test_spreading_flame_kills_the_person_it_reaches() -> None:
    room = """
########
#......#
#......#
########
#E######
########
"""
    b = one_floor(room, 3, [Rect(1, 3, 2, 6)])
    cfg = SimConfig(fire_sources=1, spread_rate_per_s=20.0)
    sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.EXTERNAL), robots=False)
    sim.reset(0)
    assert sim.place_fire(0, 1.5, 1.5).outcome == PlacementOutcome.PLACED
    res = sim.run()
    assert res.fire_deaths == 3 and res.smoke_deaths == 0
    assert res.duration_s < 10.0
    assert (sim.people_health == 0).all()
    # nobody spawns in the source's cell: the flames that killed them had spread (at most to all 11 others)
    assert 1 <= res.spread_fires <= 11


# ----------------------------------------------------------------------------------------------
# robots and teams
# ----------------------------------------------------------------------------------------------
HALL = """
####################
#::::::::::::::::::#
#::::::::::::::::::#
#::::::::::::::::::#
#::::::::######::::#
#::::::::######::::E
#::::::::######::::#
#::::::::::::::::::#
#::::::::::::::::::#
####################
"""


def _led_to_exit(seed: int, command: Command) -> tuple[Simulation, list[tuple[float, int, int, int]]]:
    """A person west of a block that hides the exit; the robot waits beside the block until the
    person follows, then goes round the block to a point from which the exit can be seen."""
    b = one_floor(HALL, 1, [Rect(4, 1, 6, 3)])
    sim = Simulation(b, fire=FireScenario(FireMode.NONE), robots=True, config=SimConfig(max_duration_s=60.0))
    sim.reset(seed)
    sim.set_robot_command(0, command)
    log = []
    sent = False
    navigated = []
    while not sim.done:
        if not sent and sim.people_mode[0] == PersonMode.FOLLOWER:
            sim.set_robot_target(0, 17.5, 2.5)
            sent = True
        sim.step()
        navigated.extend(sim.events.navigated)
        log.append(
            (sim.t_s, int(sim.people_mode[0]), int(sim.people_team[0]), int(sim.people_target_kind[0]))
        )
    sim.navigated_log = navigated
    return sim, log


@pytest.mark.parametrize("seed", [0, 2, 5])
def test_follower_leaves_its_robot_for_a_visible_matching_door(seed: int) -> None:
    sim, log = _led_to_exit(seed, Command.EXIT)
    # it followed robot 0, then left the team with the exit as its target, in one tick
    leave = [
        k
        for k in range(1, len(log))
        if log[k - 1][1:3] == (PersonMode.FOLLOWER, 0) and log[k][1] == PersonMode.EXPLORER
    ]
    assert leave, "the person never followed the robot"
    k = leave[-1]
    assert log[k][2] == -1 and log[k][3] == TargetKind.EXIT
    assert sim.people_status[0] == PersonStatus.EVACUATED
    assert (0, 0) in sim.navigated_log
    # the exit was out of sight at the start: the person did not find it before following
    assert log[0][3] != TargetKind.EXIT


def test_follower_ignores_an_exit_its_robot_did_not_name() -> None:
    # same walk, but the robot says "upstairs" (there is no floor above): the exit in view does not
    # make the follower leave, so it stays with the robot
    sim, log = _led_to_exit(0, Command.UPSTAIRS)
    followed = [row for row in log if row[1] == PersonMode.FOLLOWER]
    assert followed
    assert all(row[3] == TargetKind.LEADER for row in followed)
    assert sim.people_mode[0] == PersonMode.FOLLOWER and sim.people_team[0] == 0
    assert sim.people_status[0] == PersonStatus.ACTIVE
    assert not sim.navigated_log


TEAM_CORRIDOR = """
###########################
#..........:::::::::::::::#
#..........:::::::::::::::#
###########################
#E#########################
###########################
"""


def test_team_forms_a_tree() -> None:
    """Person A starts near the robot, person B far down the corridor (out of the robot's follow
    radius). A joins the robot; B, seeing A, joins A: B's leader is a human, both are in team 0."""
    b = one_floor(TEAM_CORRIDOR, 2, [Rect(1, 1, 1, 1), Rect(1, 14, 1, 14)])
    trees = 0
    for seed in range(10):
        sim = Simulation(b, fire=FireScenario(FireMode.NONE), robots=True)
        sim.reset(seed)
        sim._pos[:] = ((1.5, 1.5), (14.5, 1.5))  # one in each spawn cell (a cell holds two bodies)
        west, east = 0, 1
        while sim.t_s < 40.0:
            sim.step()
            kind = sim._leader_kind  # white-box: who leads whom is not in the public views
            lead = sim._leader_id
            for i in (west, east):
                if sim.people_mode[i] == PersonMode.FOLLOWER:
                    assert sim.people_team[i] == 0
                    if kind[i] == LeaderKind.HUMAN:
                        j = int(lead[i])
                        assert j != i and sim.people_mode[j] == PersonMode.FOLLOWER
                else:
                    assert sim.people_team[i] == -1 and kind[i] == LeaderKind.NONE
            if sim.people_mode[west] == PersonMode.FOLLOWER:
                break
        if kind[west] == LeaderKind.HUMAN:
            assert lead[west] == east
            assert kind[east] == LeaderKind.ROBOT and lead[east] == 0
            assert sim.people_team[west] == sim.people_team[east] == 0
            assert sim.team_sizes()[0] == 2
            trees += 1
    assert trees >= 8  # measured: 10 of 10


# ----------------------------------------------------------------------------------------------
# stairwells: snapping robots, taking the stairs
# ----------------------------------------------------------------------------------------------
TWO_FLOORS = [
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
WELL = Rect(1, 1, 2, 5)  # centre (3.5, 2.0) m; the main cell nearest it is (row 2, col 3)


def two_floors(pop: tuple[int, int], spawn: list[list[Rect] | None] | None = None) -> Building:
    return Building.from_maps(
        TWO_FLOORS, stairwells=[("west", WELL)], population_per_floor=list(pop), spawn_rects=spawn
    )


def test_stairwell_snap_radius() -> None:
    b = two_floors((1, 0))
    assert b.stairwells[0].interior_cells == ((2, 3), (2, 3))
    sim = Simulation(b, fire=FireScenario(FireMode.NONE), robots=True)
    sim.reset(0)
    assert sim.config.snap_radius_m == 5.0
    # near the stairwell's centre (3.9 m and 4.9 m away): the stairwell's interior point
    assert sim.set_robot_target(0, 6.5, 4.5) == (3.5, 2.5)
    assert sim.set_robot_target(1, 8.4, 2.0) == (3.5, 2.5)
    # beyond the snap radius (5.1 m, 12 m): the nearest main-area cell
    assert sim.set_robot_target(0, 8.6, 2.0) == (8.5, 4.5)
    assert sim.set_robot_target(0, 15.2, 4.9) == (15.5, 4.5)
    # and a snapped robot really drives into the stairwell
    assert sim.set_robot_target(0, 5.0, 3.0) == (3.5, 2.5)
    reached = run_until(sim, lambda s: 0 in s.events.robot_reached_target, 30.0)
    assert reached
    np.testing.assert_allclose(sim.robot_pos[0], (3.5, 2.5), atol=sim.config.robot_reach_m)
    assert WELL.contains(int(sim.robot_pos[0, 1]), int(sim.robot_pos[0, 0]))


def _stair_run(flow: float, n: int, seed: int = 0) -> tuple[Simulation, dict[int, float], dict[int, float]]:
    b = two_floors((0, n), [None, [Rect(4, 1, 5, 6)]])
    cfg = SimConfig(stair_flow_per_s=flow, max_duration_s=200.0)
    sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.NONE), robots=False)
    sim.reset(seed)
    assert (sim.people_floor == 1).all()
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
            assert sim.people_floor[i] == 0
            # on the landing cell beside the partner stair door (floor 1, row 1, col 3)
            x, y = sim.people_pos[i]
            assert (int(x), int(y)) == (4, 1)  # somewhere on the landing cell next to the door
        prev = st.copy()
    return sim, entered, arrived


def test_stairs_take_transit_time_to_the_floor_below() -> None:
    sim, entered, arrived = _stair_run(flow=1.2, n=4)
    assert sorted(entered) == sorted(arrived) == [0, 1, 2, 3]
    cfg = sim.config
    booked = -math.inf
    for i in sorted(entered, key=entered.get):
        # the flight's plan length at the person's own speed down stairs, out in the order they went in
        transit = cfg.stair_flight_length_m / (sim.people_speed_mps[i] * cfg.stair_down_speed_factor)
        booked = max(entered[i] + transit, booked + 1.0 / cfg.stair_flow_per_s)
        assert booked - 1e-6 <= arrived[i] <= booked + DT + 1e-6
    res = sim.result()
    assert res.evacuated == 4  # and floor 1's exit is found after the stairs


# limits below what the one-cell stair door passes on its own (about 1.06 people/s, IMO test 4),
# so that the stairwell's limit is what binds
@pytest.mark.parametrize("flow", [0.6, 0.25])
def test_stair_flow_limit_spaces_entries(flow: float) -> None:
    sim, entered, _ = _stair_run(flow=flow, n=5)
    assert len(entered) == 5
    times = np.sort(np.array(list(entered.values())))
    gaps = np.diff(times)
    assert gaps.min() >= 1.0 / flow - 1e-9
    # the limit binds: people queued, so some entry came as soon as the stairwell allowed
    assert gaps.min() <= 1.0 / flow + DT + 1e-6


# ----------------------------------------------------------------------------------------------
# fire placement
# ----------------------------------------------------------------------------------------------
PLACE = """
############
#::..D.....#
#::..#....E#
############
"""


def _placement_sim(training: bool) -> Simulation:
    b = Building.from_maps([PLACE], stairwells=[], population_per_floor=[1], spawn_rects=[[Rect(2, 7, 2, 7)]])
    cfg = SimConfig(fire_sources=4, fire_interval_s=0.0)  # all four sources due at t = 0
    sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.EXTERNAL), robots=True, training=training)
    sim.reset(0)
    return sim


def test_placement_outcomes() -> None:
    sim = _placement_sim(training=True)
    assert tuple(np.floor(sim.people_pos[0]).astype(int)) == (7, 2)
    rx, ry = sim.robot_pos[0]
    assert sim.robot_alive[0]
    O = PlacementOutcome
    assert sim.placement_outcome(0, 0.5, 0.5) == O.WALL
    assert sim.placement_outcome(0, 5.5, 1.5) == O.DOOR  # regular door
    assert sim.placement_outcome(0, 10.5, 2.5) == O.DOOR  # exit
    assert sim.placement_outcome(0, 7.9, 2.1) == O.OCCUPIED  # the person's cell
    assert sim.placement_outcome(0, rx, ry) == O.OCCUPIED  # the robot's cell
    assert sim.placement_outcome(0, -0.5, 1.5) == O.OUTSIDE
    assert sim.placement_outcome(1, 3.5, 1.5) == O.NO_FLOOR
    assert sim.placement_outcome(0, 3.5, 1.5) == O.PLACED
    p = sim.place_fire(0, 3.5, 1.5)
    assert p.outcome == O.PLACED
    assert sim.placement_outcome(0, 3.2, 1.8) == O.BURNING
    assert sim.place_fire(0, 3.7, 1.2).outcome == O.BURNING
    stairs = Simulation(two_floors((1, 1)), fire=FireScenario(FireMode.EXTERNAL), training=True)
    stairs.reset(0)
    assert stairs.placement_outcome(0, 3.5, 1.5) == O.DOOR  # stair-up door
    assert stairs.placement_outcome(1, 3.5, 1.5) == O.DOOR  # stair-down door


def test_placement_snaps_to_the_cell_centre() -> None:
    sim = _placement_sim(training=True)
    p = sim.place_fire(0, 8.93, 1.07)
    assert (p.floor, p.x_m, p.y_m) == (0, 8.5, 1.5)
    assert p.requested == (0, 8.93, 1.07)
    assert sim.burning[0, 1, 8] and sim.burning.sum() == 1
    assert sim.sources == [p]
    q = sim.place_fire(0, 6.0, 2.999)  # on a cell's corner edge: the cell containing the point
    assert (q.x_m, q.y_m) == (6.5, 2.5) and sim.burning[0, 2, 6]


def test_invalid_placement_in_training_makes_no_fire() -> None:
    sim = _placement_sim(training=True)
    for x, y in ((0.5, 0.5), (5.5, 1.5), (7.5, 2.5)):  # wall, door, occupied
        p = sim.place_fire(0, x, y)
        assert not p.outcome.made_fire
    assert not sim.burning.any()
    assert sim.sources == []
    assert sim.result().invalid_placements == 3
    assert sim.fire_due  # one of the four slots is left
    sim.place_fire(0, 3.5, 2.5)
    assert not sim.fire_due
    with pytest.raises(RuntimeError):
        sim.place_fire(0, 4.5, 2.5)


def test_invalid_placement_outside_training_is_relocated() -> None:
    sim = _placement_sim(training=False)
    cells = sim.building.cells
    for x, y in ((0.5, 0.5), (5.5, 1.5), (7.5, 2.5)):
        before = sim.burning.copy()
        p = sim.place_fire(0, x, y)
        assert p.outcome == PlacementOutcome.RELOCATED
        new = np.argwhere(sim.burning & ~before)
        assert len(new) == 1
        f, r, c = new[0]
        assert (f, c + 0.5, r + 0.5) == (p.floor, p.x_m, p.y_m)
        assert cells[f, r, c] == CellType.FLOOR
        assert (r, c) != (2, 7)  # not the person's cell
    assert sim.result().invalid_placements == 0
    assert len(sim.sources) == 3


def test_a_relocated_placement_keeps_the_floor_it_was_asked_for() -> None:
    cfg = SimConfig(fire_sources=8, fire_interval_s=0.0)  # all eight due at t = 0
    sim = Simulation(two_floors((1, 1)), config=cfg, fire=FireScenario(FireMode.EXTERNAL), training=False)
    sim.reset(0)
    asked = [0, 1] * 4
    moved = [sim.place_fire(floor, 3.5, 1.5) for floor in asked]  # stair doors: invalid, relocated
    assert [p.outcome for p in moved] == [PlacementOutcome.RELOCATED] * 8
    assert any(p.floor != floor for p, floor in zip(moved, asked, strict=True))  # some moved floor
    assert [p.requested for p in moved] == [(floor, 3.5, 1.5) for floor in asked]


def test_random_fire_at_start_keeps_clear_of_people() -> None:
    b = generate_building(4, rows=24, cols=30, population_per_floor=10)
    sim = Simulation(b, fire=FireScenario(FireMode.RANDOM))
    clear = sim.config.spawn_fire_clearance_m
    for seed in range(5):
        sim.reset(seed)
        fires = np.argwhere(sim.burning)
        assert len(fires) == 1  # the first source is placed at t = 0
        f, r, c = fires[0]
        on = sim.people_floor == f
        d = np.hypot(sim.people_pos[on, 0] - (c + 0.5), sim.people_pos[on, 1] - (r + 0.5))
        # the spawn rule works on cell centres; the jitter is at most 0.2 m per axis
        assert np.all(d >= clear - 0.2 * math.sqrt(2) - 1e-9)


# ----------------------------------------------------------------------------------------------
# determinism
# ----------------------------------------------------------------------------------------------
def _episode_state(sim: Simulation, seed: int, ticks: int) -> dict[str, np.ndarray]:
    sim.reset(seed)
    rng = np.random.default_rng(seed)
    b = sim.building
    for t in range(ticks):
        if t % 25 == 0:
            for r in range(sim.n_robots):
                sim.set_robot_target(r, float(rng.uniform(0, b.width_m)), float(rng.uniform(0, b.depth_m)))
                sim.set_robot_command(r, Command(int(rng.integers(3))))
        sim.step()
    return {
        "pos": sim.people_pos.copy(),
        "health": sim.people_health.copy(),
        "status": sim.people_status.copy(),
        "burning": sim.burning.copy(),
        "robots": sim.robot_pos.copy(),
    }


def test_same_seed_same_episode_different_seed_different_episode() -> None:
    b = generate_building(9, rows=26, cols=34, population_per_floor=8)
    first = _episode_state(Simulation(b, fire=FireScenario(FireMode.RANDOM)), 7, 300)
    sim = Simulation(b, fire=FireScenario(FireMode.RANDOM))
    _episode_state(sim, 123, 50)  # a used simulation, reset, replays the episode exactly
    again = _episode_state(sim, 7, 300)
    for key in first:
        assert first[key].tobytes() == again[key].tobytes(), key
    other = _episode_state(Simulation(b, fire=FireScenario(FireMode.RANDOM)), 8, 300)
    assert not np.array_equal(first["pos"], other["pos"])
    assert not np.array_equal(first["burning"], other["burning"])


L_CORRIDOR = """
################
#::::::::::::::#
#::::::::::::::#
############::##
############::##
############::##
############::##
############::##
############::##
############::##
################
#E##############
################
"""


def test_follower_keeps_its_robot_round_a_corner() -> None:
    """A robot at its normal speed leads a follower round the 90-degree turn of a 2 m wide corridor
    (the generator's corridor width); the follower should stay in the team all the way."""
    b = one_floor(L_CORRIDOR, 1, [Rect(1, 1, 2, 2)])
    dropped = []
    for seed in range(3):
        sim = Simulation(b, fire=FireScenario(FireMode.NONE), robots=True)
        sim.reset(seed)
        sim.set_robot_command(0, Command.EXIT)
        assert run_until(sim, lambda s: s.people_mode[0] == PersonMode.FOLLOWER, 20.0)
        sim.set_robot_target(0, 12.5, 9.5)  # round the corner and down the side corridor
        lost = []
        reached_at = math.inf
        while sim.t_s < min(reached_at + 5.0, 40.0):
            sim.step()
            if 0 in sim.events.robot_reached_target:
                reached_at = sim.t_s
            if sim.people_mode[0] != PersonMode.FOLLOWER:
                lost.append(sim.t_s)
        assert reached_at < 30.0
        if lost:
            dropped.append((seed, round(lost[0], 1)))
    assert not dropped, f"(seed, time the follower left its team): {dropped}"


# ----------------------------------------------------------------------------------------------
# the robot's word counts (issue 11, step 6)
# ----------------------------------------------------------------------------------------------
def _making_for_the_stairs(trust: float) -> Simulation:
    """One person on floor 2, east of the robot, already making for the stair-down door (as if they
    had read its sign); robot 1 waits on the person's side of the floor."""
    b = two_floors((0, 1), [None, [Rect(4, 16, 5, 18)]])
    cfg = SimConfig(trust_probability=trust, max_duration_s=120.0)
    sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.NONE), robots=True)
    sim.reset(0)
    door = 1 * b.cols + 3
    sim._target_kind[0] = TargetKind.STAIR_DOWN  # white-box: the door chosen from a sign
    sim._target_cell[0] = door
    sim._target[0] = (3.5, 1.5)
    sim._progress_t[0] = 0.0
    sim.set_robot_target(1, 13.5, 4.5)
    sim.set_robot_command(1, Command.DOWNSTAIRS)
    return sim


def test_a_person_making_for_a_stair_door_from_a_sign_joins_a_robot_and_stays_until_its_landing() -> None:
    sim = _making_for_the_stairs(trust=1.0)
    assert run_until(sim, lambda s: s.people_mode[0] == PersonMode.FOLLOWER, 15.0)
    assert sim.people_team[0] == 1
    # the stair door is in view, but the robot is leading elsewhere (to and fro in the east): the
    # team stays with it
    t_joined = sim.t_s
    ends = [(18.5, 4.5), (12.5, 4.5)]

    def to_and_fro(s: Simulation) -> bool:
        gx, gy = s.robot_target[1]
        if math.hypot(s.robot_pos[1, 0] - gx, s.robot_pos[1, 1] - gy) < 0.5:
            s.set_robot_target(1, *ends[0 if gx < 15.0 else 1])
        return s.people_mode[0] != PersonMode.FOLLOWER

    assert not run_until(sim, to_and_fro, t_joined + 10.0)
    # the robot leads to its stairwell: the person leaves the team there and takes the stairs
    sim.set_robot_target(1, 4.0, 2.5)
    navigated = []

    def down(s: Simulation) -> bool:
        navigated.extend(s.events.navigated)
        return s.people_status[0] == PersonStatus.IN_STAIRS

    assert run_until(sim, down, sim.t_s + 30.0)
    assert (0, 1) in navigated  # person 0 was navigated by robot 1


def test_a_person_who_does_not_trust_robots_keeps_to_the_door_from_the_sign() -> None:
    sim = _making_for_the_stairs(trust=0.0)

    def down(s: Simulation) -> bool:
        assert s.people_mode[0] == PersonMode.EXPLORER
        return s.people_status[0] == PersonStatus.IN_STAIRS

    assert run_until(sim, down, 30.0)


def _level_on_the_person(x_m: float, y_m: float) -> Level:
    return Level(
        name="on-the-person",
        building="test",
        spread_rate_per_s=0.0,
        spread_seed=1,
        sources=(FireSource(0.1, 0, x_m, y_m), FireSource(0.1, 0, x_m, y_m)),
        source_file="on_the_person.yaml",
    )


def test_a_level_source_burns_where_it_is_pinned_even_on_a_person() -> None:
    b = Building.from_maps([PLACE], stairwells=[], population_per_floor=[1], spawn_rects=[[Rect(2, 7, 2, 7)]])
    level = FireScenario(FireMode.LEVEL, _level_on_the_person(7.5, 2.5))
    sim = Simulation(b, fire=level, robots=False, start_positions=np.array([[0, 7.5, 2.5]]))
    sim.reset(0)
    sim.step()
    assert not sim.burning.any()
    sim.step()  # the sources are due at 0.1 s, with the person still on their cell
    assert tuple(np.floor(sim.people_pos[0]).astype(int)) == (7, 2)
    first, second = sim.events.placements
    assert first.outcome == PlacementOutcome.PLACED and (first.x_m, first.y_m) == (7.5, 2.5)
    assert second.outcome == PlacementOutcome.BURNING  # the same cell: no second source, no relocation
    assert sim.burning[0, 2, 7] and sim.burning.sum() == 1


def test_a_level_source_off_a_floor_cell_is_an_error_naming_the_source() -> None:
    b = Building.from_maps([PLACE], stairwells=[], population_per_floor=[1], spawn_rects=[[Rect(2, 7, 2, 7)]])
    expected = r"on_the_person.yaml: sources\[0\] .* door cell \(row 1, column 5\)"
    with pytest.raises(LevelError, match=expected):
        Simulation(b, fire=FireScenario(FireMode.LEVEL, _level_on_the_person(5.5, 1.5)), robots=False)
