"""The paper's greedy robots (``greedy``) on small buildings: they lead people out, never route
through a burning cell, fetch whoever is not in a team, part from the planner where a forecast of
the fire matters, and repeat an episode bit for bit."""

from __future__ import annotations

import numpy as np
from test_planner import EAST, TWO_WELLS, WEST, step_for, two_wells, well_of_target

from firescape.building import default_building
from firescape.building.model import Building, CellType, Rect
from firescape.policies import make_strategy
from firescape.sim.config import SimConfig
from firescape.sim.fire import FireMode, FireScenario, FireSource, Level
from firescape.sim.simulation import Simulation
from firescape.sim.state import Command, PersonMode, PersonStatus, TargetKind
from firescape.strategies.greedy import PaperGreedyStrategy, paper_greedy_settings
from firescape.strategies.planner import PlannerSettings, PlannerStrategy


def two_exits() -> Building:
    """``two_wells`` with a second exit below the east stairwell's foot: each stairwell has its own
    exit, and the east one is the nearer way down from where the upper robot starts."""
    floor_1 = TWO_WELLS[0].replace("#######E######################", "#######E##############E#######")
    return Building.from_maps(
        [floor_1, TWO_WELLS[1]],
        stairwells=[("west", WEST), ("east", EAST)],
        population_per_floor=[0, 0],
        name="two exits",
    )


def _spreading_behind_the_east_foot() -> FireScenario:
    """A flame on floor 1 east of the east stairwell's foot, off its route to the east exit for
    now, spreading at 0.1 per second: its front reaches that route before a team from floor 2."""
    source = FireSource(0.0, 0, 27.5, 3.5)
    return FireScenario(FireMode.LEVEL, level=Level("spreading", "two exits", 0.1, 0, (source,)))


def test_the_strategy_names_give_the_papers_greedy_and_the_planner() -> None:
    greedy, planner = make_strategy("greedy"), make_strategy("planner")
    assert type(greedy) is PaperGreedyStrategy and greedy.name == "greedy" and greedy.robots_present
    assert type(planner) is PlannerStrategy and planner.name == "planner"
    s = greedy.settings
    assert not s.timed_routes and not s.timed_fetch and not s.price_onward_route
    assert s.fire_margin_m == s.fire_penalty_per_m == s.fire_clearance_m == 0.0 and s.fire_margin_cells == 0
    assert paper_greedy_settings(act_every_ticks=1).act_every_ticks == 1


def test_the_greedy_robots_gather_people_and_lead_them_out_of_a_two_floor_building() -> None:
    b = two_wells((2, 4), spawn=[[Rect(3, 20, 4, 27)], [Rect(3, 12, 4, 18)]])
    sim = Simulation(b, fire=FireScenario(FireMode.NONE))
    sim.reset(0)
    greedy = PaperGreedyStrategy()
    greedy.reset(sim)
    followed = np.zeros(sim.n_people, dtype=bool)
    commands = set()
    while not sim.done and sim.t_s < 240.0:
        greedy.act(sim)
        sim.step()
        followed |= np.asarray(sim.people_team) >= 0
        commands |= {int(c) for c in sim.robot_command}
    assert followed.sum() >= 3  # people joined the robots' teams ...
    assert (np.asarray(sim.people_status) == PersonStatus.EVACUATED).all()  # ... and everyone got out
    assert int(Command.DOWNSTAIRS) in commands and int(Command.EXIT) in commands


def test_the_greedy_robots_never_route_through_a_burning_cell_and_price_no_cell_near_one() -> None:
    b = default_building()
    sim = Simulation(b, fire=FireScenario.from_name("L5"))
    sim.reset(3)
    greedy = PaperGreedyStrategy()
    greedy.reset(sim)
    walkable = b.cells != CellType.WALL
    cs = b.cell_size_m
    checked = 0
    while not sim.done and sim.t_s < 150.0:
        greedy.act(sim)
        acted = greedy._priced_at == sim.t_s  # the routes were priced on this tick's flames
        if acted:
            burning = np.asarray(sim.burning)
            # the people's routes: closed exactly at walls and flames, every other cell at its metres
            np.testing.assert_array_equal(np.isinf(greedy._cost), ~walkable | burning)
            assert (greedy._cost[walkable & ~burning] == cs).all()
            for robot in range(sim.n_robots):
                if not sim.robot_alive[robot]:
                    continue
                field = greedy._robot_field(sim, robot)
                r, c = (int(v / cs) for v in sim.robot_pos[robot][::-1])
                if not burning[robot, r, c]:  # (a robot caught by flames has no route left)
                    assert np.isinf(field[burning[robot]]).all()
                tx, ty = greedy.plan_xy[robot]
                assert not burning[robot, int(ty / cs), int(tx / cs)]
                checked += 1
        sim.advance(max_ticks=greedy.ticks_to_next_act(sim))
    assert checked >= 10 and sim.spread_fires > 20


def test_the_greedy_robots_fetch_people_already_making_for_a_good_way_out_where_the_planner_leaves_them() -> (
    None
):
    # people next to the west stairwell on floor 2 read its sign and make for it: nothing burns
    b = two_wells((0, 2), spawn=[None, [Rect(3, 5, 4, 9)]])
    picks = {}
    for name in ("greedy", "planner"):
        sim = Simulation(b, fire=FireScenario(FireMode.NONE), config=SimConfig(follow_radius_m=6.0))
        sim.reset(0)
        strategy = make_strategy(name)
        strategy.reset(sim)
        while sim.t_s < 3.5:
            sim.step()  # the robots stand still: nobody joins a team
        heading = [
            i
            for i in range(sim.n_people)
            if sim.people_status[i] == PersonStatus.ACTIVE
            and sim.people_mode[i] == PersonMode.EXPLORER
            and sim.people_target_kind[i] == TargetKind.STAIR_DOWN
        ]
        assert heading, "the set-up needs someone making for a stairwell"
        strategy.act(sim)
        person, _ = strategy._nearest_to_fetch(sim, 1, strategy._robot_field(sim, 1), np.inf)
        picks[name] = person in heading
    assert picks == {"greedy": True, "planner": False}


def test_where_the_fire_will_reach_a_stairwells_foot_first_greedy_keeps_it_and_the_planner_leaves() -> None:
    def well(strategy, fire: FireScenario) -> str:
        sim = Simulation(two_exits(), fire=fire)
        sim.reset(0)
        strategy.reset(sim)
        step_for(sim, strategy, 3.0)
        assert sim.robot_command[1] == Command.DOWNSTAIRS
        return well_of_target(sim, 1)

    untimed = PlannerSettings(timed_routes=False)
    no_fire = FireScenario(FireMode.NONE)
    assert well(PaperGreedyStrategy(), no_fire) == well(PlannerStrategy(), no_fire) == "east"
    fire = _spreading_behind_the_east_foot()
    # no forecast: the east stairwell stays the nearest way out, as nothing on its route burns yet;
    # the planner times the route against the fire's front and takes the west one
    assert well(PaperGreedyStrategy(), fire) == "east"
    assert well(PlannerStrategy(), fire) == "west"
    assert well(PlannerStrategy(untimed), fire) == "east"  # it is the forecast that parts them


def test_greedy_episodes_repeat_bit_for_bit_and_are_not_the_planners() -> None:
    b = default_building()
    played = []
    for name in ("greedy", "greedy", "planner"):
        sim = Simulation(b, fire=FireScenario.from_name("L3"))
        sim.reset(7)
        strategy = make_strategy(name)
        strategy.reset(sim)
        row = sim.run(strategy).as_row()
        played.append((row, np.array(sim.people_health), np.array(sim.robot_pos)))
    (row_a, health_a, robots_a), (row_b, health_b, robots_b), (_, health_p, robots_p) = played
    assert row_a == row_b
    np.testing.assert_array_equal(health_a, health_b)
    np.testing.assert_array_equal(robots_a, robots_b)
    assert not (np.array_equal(health_a, health_p) and np.array_equal(robots_a, robots_p))
