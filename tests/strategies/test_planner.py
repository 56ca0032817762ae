"""The planner's scripted robots on small hand-drawn buildings: which way out they choose as fire
closes routes, whom they fetch, how many they gather, and that an episode is repeatable."""

from __future__ import annotations

import numpy as np
import pytest

from firescape.building import default_building
from firescape.building.model import Building, Rect
from firescape.sim.config import SimConfig
from firescape.sim.fire import FireMode, FireScenario, FireSource, Level
from firescape.sim.routes import fire_costs, route_costs, stair_partner_flat
from firescape.sim.simulation import Simulation
from firescape.sim.state import Command, PersonStatus, TargetKind
from firescape.strategies.planner import Phase, PlannerSettings, PlannerStrategy

# Two floors joined by a west and an east stairwell; the only exit is in floor 1's south wall near
# the west stairwell's foot, so the west stairwell is the cheaper way down until fire cuts floor
# 1's corridor between its foot and the exit (cells (3, 5) and (4, 5)).
TWO_WELLS = [
    """
##############################
#::^:################::^:#####
#::::################::::#####
#::::::::::::::::::::::::::::#
#::::::::::::::::::::::::::::#
#######E######################
""",
    """
##############################
#::v:################::v:#####
#::::################::::#####
#::::::::::::::::::::::::::::#
#::::::::::::::::::::::::::::#
##############################
""",
]
WEST, EAST = Rect(0, 1, 2, 4), Rect(0, 21, 2, 24)
CUT = ((3, 5), (4, 5))  # (row, col) of the flames that cut the west foot from the exit


def two_wells(pop: tuple[int, int], spawn: list[list[Rect] | None] | None = None) -> Building:
    return Building.from_maps(
        TWO_WELLS,
        stairwells=[("west", WEST), ("east", EAST)],
        population_per_floor=list(pop),
        spawn_rects=spawn,
        name="two wells",
    )


def cut_at(time_s: float) -> FireScenario:
    """Flames (that do not spread) cutting floor 1's corridor west of the exit at ``time_s``."""
    sources = tuple(FireSource(time_s, 0, c + 0.5, r + 0.5) for r, c in CUT)
    return FireScenario(FireMode.LEVEL, level=Level("cut", "two wells", 0.0, 0, sources))


def step_for(sim: Simulation, planner: PlannerStrategy, seconds: float) -> None:
    """Step ``seconds`` of simulated time (an empty building is ``done`` but still steps)."""
    end = sim.t_s + seconds - 1e-9
    while sim.t_s < end:
        planner.act(sim)
        sim.step()


def well_of_target(sim: Simulation, robot: int) -> str:
    x, y = sim.robot_target[robot]
    for name, rect in (("west", WEST), ("east", EAST)):
        if rect.contains(int(y), int(x)):
            return name
    return "elsewhere"


def test_route_costs_join_floors_by_their_stairs_and_close_at_flames() -> None:
    b = two_wells((0, 0))
    partner = stair_partner_flat(b)
    exits = np.array([5 * b.cols + 7], dtype=np.int64)
    out = np.empty(b.cells.shape)
    no_fire = np.zeros(b.cells.shape, dtype=bool)
    route_costs(fire_costs(b, no_fire, 4.0, 3.0, 1.0), partner, exits, 15.0, out)
    west_door, east_door = out[1, 1, 3], out[1, 1, 23]
    assert np.isfinite(west_door) and west_door < east_door
    assert out[1, 3, 3] < out[1, 3, 25]  # floor 2 people drain to the nearer stairwell
    assert np.isinf(out[0, 0, 0])  # walls have no route
    burning = no_fire.copy()
    for r, c in CUT:
        burning[0, r, c] = True
    route_costs(fire_costs(b, burning, 4.0, 3.0, 1.0), partner, exits, 15.0, out)
    assert np.isinf(out[0, 3, 5]) and np.isinf(out[0, 3, 4])  # flames and their clearance close
    # the west stairwell's foot now reaches the exit only up and over, through the east stairwell
    assert out[1, 1, 3] > out[1, 1, 23] + 2 * 15.0
    # a route that skirts the flames is charged for it: the east foot pays more than its metres
    assert out[0, 3, 23] > 16.0 + 2.0


def test_without_fire_the_upper_robot_leads_to_the_nearer_stairwell() -> None:
    sim = Simulation(two_wells((0, 0)), fire=FireScenario(FireMode.NONE))
    sim.reset(0)
    planner = PlannerStrategy()
    planner.reset(sim)
    step_for(sim, planner, 3.0)
    assert well_of_target(sim, 1) == "west"
    assert sim.robot_command[1] == Command.DOWNSTAIRS


def test_the_upper_robot_avoids_the_stairwell_whose_foot_fire_cuts_from_the_exit() -> None:
    sim = Simulation(two_wells((0, 0)), fire=cut_at(0.0))
    sim.reset(0)
    planner = PlannerStrategy()
    planner.reset(sim)
    step_for(sim, planner, 3.0)
    assert well_of_target(sim, 1) == "east"
    assert sim.robot_command[1] == Command.DOWNSTAIRS


def test_a_route_that_fire_closes_mid_episode_makes_the_robot_switch() -> None:
    sim = Simulation(two_wells((0, 0)), fire=cut_at(12.0))
    sim.reset(0)
    planner = PlannerStrategy()
    planner.reset(sim)
    step_for(sim, planner, 11.0)
    assert well_of_target(sim, 1) == "west"
    step_for(sim, planner, 4.0)
    assert sim.burning[0][CUT[0]]
    assert well_of_target(sim, 1) == "east"


@pytest.mark.parametrize("timed", [False, True])
def test_the_upper_robot_leaves_a_stairwell_whose_foot_a_spreading_fire_will_reach_first(timed: bool) -> None:
    # a flame behind the west foot, not yet on its route to the exit: priced by metres the west
    # stairwell is still the cheaper, but the front reaches the foot before a team from floor 2 does
    source = FireSource(0.0, 0, 1.5, 4.5)
    fire = FireScenario(FireMode.LEVEL, level=Level("spreading", "two wells", 0.05, 0, (source,)))
    sim = Simulation(two_wells((0, 0)), fire=fire)
    sim.reset(0)
    planner = PlannerStrategy(PlannerSettings(timed_routes=timed))
    planner.reset(sim)
    step_for(sim, planner, 3.0)
    assert well_of_target(sim, 1) == ("east" if timed else "west")


@pytest.mark.parametrize("seed", [0, 1])
def test_people_making_for_a_cut_off_stairwell_are_fetched(seed: int) -> None:
    # two people next to the west stairwell on floor 2: they read its sign and make for it
    b = two_wells((0, 2), spawn=[None, [Rect(3, 2, 4, 6)]])
    sim = Simulation(b, fire=cut_at(0.0))
    sim.reset(seed)
    planner = PlannerStrategy()
    planner.reset(sim)
    heading_west = set()
    fetched = set()
    while sim.t_s < 30.0 and not sim.done:
        planner.act(sim)
        sim.step()
        for i in range(sim.n_people):
            if sim.people_target_kind[i] == TargetKind.STAIR_DOWN and sim.people_target[i, 0] < 10.0:
                heading_west.add(i)
        if planner._chasing[1] >= 0:
            fetched.add(planner._chasing[1])
    assert heading_west, "the set-up needs someone making for the west stairwell"
    assert heading_west & fetched


@pytest.mark.parametrize("timed_fetch", [False, True])
def test_people_making_for_a_stairwell_the_fire_will_cut_before_they_arrive_are_fetched(
    timed_fetch: bool,
) -> None:
    # people next to the west stairwell on floor 2 make for it on their own; a flame behind its
    # foot has not reached their route yet (by metres the west way is fine), but its front will
    # have closed the foot before they could get down and out
    b = two_wells((0, 2), spawn=[None, [Rect(3, 5, 4, 9)]])
    source = FireSource(0.0, 0, 1.5, 4.5)
    fire = FireScenario(FireMode.LEVEL, level=Level("spreading", "two wells", 0.05, 0, (source,)))
    # they start 5-6 m from the robot and walk west, away from it: with a 6 m call nobody joins its
    # team before it acts (a longer call would take them into the team the test wants them out of)
    sim = Simulation(b, fire=fire, config=SimConfig(follow_radius_m=6.0))
    sim.reset(0)
    planner = PlannerStrategy(PlannerSettings(timed_fetch=timed_fetch))
    planner.reset(sim)
    while sim.t_s < 3.5:
        sim.step()  # the robots stand still: nobody joins a team
    heading_west = [
        i
        for i in range(sim.n_people)
        if sim.people_status[i] == PersonStatus.ACTIVE
        and sim.people_target_kind[i] == TargetKind.STAIR_DOWN
        and sim.people_target[i, 0] < 10.0
    ]
    assert heading_west, "the set-up needs someone making for the west stairwell"
    planner.act(sim)
    person, _ = planner._nearest_to_fetch(sim, 1, planner._robot_field(sim, 1), np.inf)
    assert (person in heading_west) == timed_fetch


def test_a_robot_gathers_two_people_on_one_trip_when_both_are_near() -> None:
    # floor 1 only, people spawned in the hall's far east, the exit round the corner in the west
    b = Building.from_maps(
        [
            """
##############################
#::::::::::::::::::::::::::::#
#::::::::::::::::::::::::::::#
#::::::::::::::::::::::::::::#
#::###########################
#::###########################
#::###########################
#::###########################
#E############################
"""
        ],
        stairwells=[],
        population_per_floor=[2],
        spawn_rects=[[Rect(1, 20, 3, 28)]],
    )
    sim = Simulation(b, fire=FireScenario(FireMode.NONE))
    sim.reset(0)
    planner = PlannerStrategy()
    planner.reset(sim)
    most = 0
    while not sim.done and sim.t_s < 120.0:
        planner.act(sim)
        sim.step()
        most = max(most, int(sim.team_sizes()[0]))
    assert most >= 2
    assert (np.asarray(sim.people_status) == PersonStatus.EVACUATED).all()


def test_the_robot_holds_at_its_landing_until_its_team_has_left() -> None:
    b = two_wells((0, 3), spawn=[None, [Rect(3, 12, 4, 16)]])
    sim = Simulation(b, fire=FireScenario(FireMode.NONE))
    sim.reset(0)
    planner = PlannerStrategy()
    planner.reset(sim)
    left_hold_with_team = False
    while not sim.done and sim.t_s < 60.0:
        was_holding = planner._phase[1] == Phase.HOLD
        planner.act(sim)
        if was_holding and planner._phase[1] == Phase.GATHER and sim.team_sizes()[1] > 0:
            left_hold_with_team = sim.t_s - planner._since[1] < planner.settings.max_hold_s
        sim.step()
    assert not left_hold_with_team


def test_planner_episodes_are_repeatable_on_the_default_building() -> None:
    b = default_building()
    rows = []
    for _ in range(2):
        sim = Simulation(b, fire=FireScenario.from_name("L3"))
        sim.reset(7)
        planner = PlannerStrategy()
        planner.reset(sim)
        rows.append((sim.run(planner).as_row(), np.array(sim.people_health), np.array(sim.robot_pos)))
    assert rows[0][0] == rows[1][0]
    np.testing.assert_array_equal(rows[0][1], rows[1][1])
    np.testing.assert_array_equal(rows[0][2], rows[1][2])


def test_the_no_fetch_zone_near_flames_grows_with_the_fire_through_an_episode() -> None:
    sim = Simulation(default_building(), fire=FireScenario.from_name("L3"))
    sim.reset(3)
    planner = PlannerStrategy()
    planner.reset(sim)
    checked = grown = 0
    before = [0] * sim.n_robots
    while not sim.done and sim.t_s < 120.0:
        planner.act(sim)
        sim.advance(max_ticks=planner.ticks_to_next_act(sim))
        for robot in range(sim.n_robots):
            zone = planner._near_fire(sim, robot)  # kept from an earlier act while the flames are the same
            np.testing.assert_array_equal(zone, planner._grown(sim.burning[robot]))
            assert not (sim.burning[robot] & ~zone).any()
            grown += int(zone.sum()) > before[robot]
            before[robot] = int(zone.sum())
            checked += 1
    assert checked > 100 and grown >= 3  # the fire spread on several floors while it was checked


def test_planner_planning_without_applying_moves_no_robot_and_plans_what_acting_would_do():
    def play(apply: bool) -> tuple[list, list]:
        sim = Simulation(default_building(), fire=FireScenario.from_name("L3"), population=30)
        sim.reset(5)
        planner = PlannerStrategy()
        planner.reset(sim)
        plans, targets = [], []
        for _ in range(150):
            planner.act(sim, apply=apply)
            plans.append((planner.plan_xy.copy(), planner.plan_command.copy()))
            targets.append(np.array(sim.robot_target))
            sim.step()
        return plans, targets

    planned, idle = play(apply=False)
    acted, moved = play(apply=True)
    assert all(np.array_equal(t, idle[0]) for t in idle)  # nobody moved the robots
    assert not all(np.array_equal(t, moved[0]) for t in moved)
    assert np.array_equal(planned[0][0], acted[0][0]) and np.array_equal(planned[0][1], acted[0][1])
    assert any(not np.array_equal(p[0], planned[0][0]) for p in planned)  # the plan follows the crowd
