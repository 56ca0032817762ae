"""Stairs (docs/design.md §1.2): transit time from the flight's length and each person's own stair speed, the
stairwell's flow limit, and the up-and-over route of a person a robot sends upstairs."""

from __future__ import annotations

import numpy as np
import pytest

from firescape.building.model import Building, Rect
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
