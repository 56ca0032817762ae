"""The validation suite's cases: they load, run, give finite figures, repeat exactly; verdict logic.

Criteria that today's movement model fails are marked ``xfail(strict=True)``: the day one passes,
its test fails, and whoever made it pass removes the mark.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from firescape.building.model import CellType
from firescape.evaluation import validation as V

CASES = [
    "hall_1000_four_exits",
    "hall_1000_two_exits",
    "hall_600_four_exits",
    "hall_600_two_exits",
    "hall_four_exits",
    "hall_two_exits",
    "rimea1_corridor",
    "rimea2_stairs_up",
    "rimea3_stairs_down",
    "rimea6_corner",
    "room_door_1m",
    "room_door_2m",
    "room_door_3m",
    "room_passage_door_1m_passage_2m",
    "room_passage_door_1m_passage_5m",
    "room_passage_door_2m_passage_2m",
    "room_passage_door_2m_passage_5m",
]


@pytest.fixture(scope="module")
def room_runs():
    return V.room_runs([0], V.DOOR_WIDTHS_M)


@pytest.fixture(scope="module")
def room_results(room_runs):
    return {r.case.split(":")[0]: r for r in V.rooms(room_runs)}


@pytest.fixture(scope="module")
def stair_results():
    return V.stairs([0])


def test_every_case_is_a_shipped_building_file_that_loads():
    assert V.case_names() == CASES
    for name in CASES:
        b = V.load_case(name)
        assert (b.cells == CellType.EXIT).any()


def test_the_door_cases_differ_only_in_the_width_of_the_exit():
    closed = []
    for w in V.DOOR_WIDTHS_M:
        b = V.load_case(f"room_door_{w}m")
        assert int((b.cells == CellType.EXIT).sum()) == w
        assert int((b.cells == CellType.FLOOR).sum()) == 40  # 8 m x 5 m
        closed.append(np.where(b.cells == CellType.EXIT, CellType.WALL, b.cells))
    assert all(np.array_equal(c, closed[0]) for c in closed)


@pytest.mark.parametrize(
    ("value", "lo", "hi", "verdict"),
    [(1.0, 0.9, 1.33, "PASS"), (0.9, 0.9, 1.33, "PASS"), (1.34, 0.9, 1.33, "FAIL"), (math.nan, 0, 1, "FAIL")],
)
def test_within_passes_inside_the_closed_range_and_fails_nan(value, lo, hi, verdict):
    assert V.within(value, lo, hi).value == verdict


def test_flow_must_rise_strictly_with_width():
    assert V.strictly_increasing([1.0, 1.5, 2.0]) == V.Verdict.PASS
    assert V.strictly_increasing([1.0, 1.0, 2.0]) == V.Verdict.FAIL
    assert V.strictly_increasing([1.0, math.nan]) == V.Verdict.FAIL
    assert V.at_least(3.0, 3.0) == V.Verdict.PASS and V.at_least(2.9, 3.0) == V.Verdict.FAIL


def test_steady_flow_counts_from_the_10th_to_the_90th_person():
    times = np.arange(1, 101, dtype=float)  # one person a second
    assert V.steady_flow_per_s(times) == pytest.approx(1.0)
    times[:9] = 0.0  # a rush before the 10th person does not count
    times[90:] = 1e3  # nor stragglers after the 90th
    assert V.steady_flow_per_s(times) == pytest.approx(1.0)
    assert math.isnan(V.steady_flow_per_s(np.array([1.0, np.nan, np.nan])))


def test_wall_clearance_is_the_distance_to_the_nearest_wall_cell():
    b = V.load_case("room_door_1m")
    pos = np.array([[1.25, 3.5], [1.1, 1.1], [4.5, 3.5]])
    d = V.wall_clearance_m(b, np.zeros(3, dtype=np.int64), pos)
    assert d[0] == pytest.approx(0.25)
    assert d[1] == pytest.approx(0.1)
    assert d[2] == pytest.approx(1.0)  # no wall in the 3 x 3 cells round it


def test_the_results_save_as_csv_and_markdown_and_refuse_other_suffixes(tmp_path):
    rows = [V.CaseResult("a case", "1.0 s", "26-34 s", V.Verdict.FAIL, 1.0)]
    V.save_results(rows, tmp_path / "r.csv")
    V.save_results(rows, tmp_path / "r.md")
    assert (tmp_path / "r.csv").read_text().splitlines() == [
        "case,measured,criterion,verdict,value",
        "a case,1.0 s,26-34 s,FAIL,1.0",
    ]
    assert "| a case | 1.0 s | 26-34 s | FAIL |" in (tmp_path / "r.md").read_text()
    with pytest.raises(ValueError, match="expected a .csv or .md file"):
        V.save_results(rows, tmp_path / "r.txt")
    table = V.format_table(rows).splitlines()
    assert table[0].split() == ["case", "measured", "criterion", "verdict"]


def test_rimea1_one_person_walks_the_40_m_corridor_in_26_to_34_s():
    (r,) = V.rimea1([0, 1])
    assert math.isfinite(r.details["mean_s"]) and r.details["sighted_s"] < 26.0
    assert r.verdict == V.Verdict.PASS, r.figure


def test_rimea2_and_3_the_stair_flight_is_slower_than_the_same_run_on_the_flat(stair_results):
    up, down, _ = stair_results
    for r in (up, down):
        assert math.isfinite(r.value) and r.value > 0
        assert r.verdict == V.Verdict.PASS, r.figure


def test_rimea2_and_3_going_up_the_stairs_is_slower_than_going_down(stair_results):
    assert stair_results[2].verdict == V.Verdict.PASS, stair_results[2].figure


def test_rimea6_no_body_centre_comes_within_a_radius_of_a_wall_and_all_20_get_out():
    (r,) = V.corner([0])
    assert r.details["evacuated"] == 20
    assert r.verdict == V.Verdict.PASS, r.figure


def test_every_room_run_gets_all_100_people_out_with_finite_figures(room_runs):
    for runs in room_runs.values():
        (run,) = runs
        assert np.isfinite(run.exit_times_s).all() and len(run.exit_times_s) == 100
        assert math.isfinite(run.flow_per_s) and run.agent_updates > 0


def test_door_widths_flow_rises_with_the_width_of_the_door(room_results):
    r = room_results["Door widths (RiMEA 12 style)"]
    assert r.verdict == V.Verdict.PASS, r.figure


def test_imo4_the_1_m_door_passes_0_9_to_1_33_people_a_second(room_results):
    r = room_results["IMO 4"]
    assert r.verdict == V.Verdict.PASS, r.figure


def test_imo9_style_closing_two_of_four_exits_takes_1_6_to_2_4_times_as_long():
    (r,) = V.hall([0])
    assert math.isfinite(r.details["four_exits_s"]) and math.isfinite(r.details["two_exits_s"])
    assert r.verdict == V.Verdict.PASS, r.figure


def test_the_same_seed_gives_the_same_figures(room_runs):
    again = V.room_runs([0], (1,))
    np.testing.assert_array_equal(again[1][0].exit_times_s, room_runs[1][0].exit_times_s)
    assert again[1][0].agent_updates == room_runs[1][0].agent_updates


def test_the_passage_cases_have_the_door_and_passage_their_names_give():
    for door, passage in V.PASSAGE_CASES:
        cells = V.load_case(V.passage_case(door, passage)).cells[0]
        assert int((cells[:, 11] == CellType.FLOOR).sum()) == door  # the door in the room's east wall
        assert int((cells[:, 12] == CellType.FLOOR).sum()) == passage  # the passage behind it
        assert int((cells == CellType.EXIT).sum()) == passage  # across the passage's far end
        assert int((cells[:, 1:11] == CellType.FLOOR).sum()) == 100  # the 10 x 10 m room


@pytest.fixture(scope="module")
def passage_results():
    return V.passages(V.passage_runs([0], cases=((1, 2),)))


def test_every_one_of_the_100_gets_through_the_1_m_door_and_the_passage(passage_results):
    (r,) = passage_results
    assert math.isfinite(r.details["evacuation_time_s"]) and math.isfinite(r.value)


@pytest.mark.xfail(
    strict=True,
    reason="known: 0.69 p/s, below IMO's 0.9-1.33; JuPedSim 0.64 in the same geometry (docs/validation.md)",
)
def test_imo4_with_a_passage_the_1_m_door_passes_0_9_to_1_33_people_a_second(passage_results):
    (r,) = passage_results
    assert r.verdict == V.Verdict.PASS, r.figure


def test_the_large_halls_hold_their_crowds_at_1_25_per_square_metre():
    for n in V.LARGE_HALLS:
        for kind, exits in (("four", 4), ("two", 2)):
            cells = V.load_case(f"hall_{n}_{kind}_exits").cells[0]
            assert int((cells == CellType.EXIT).sum()) == exits
            assert int((cells == CellType.FLOOR).sum()) == n / 1.25


@pytest.mark.slow
def test_imo9_style_at_600_and_1000_people_two_exits_take_1_6_to_2_4_times_as_long_as_four():
    for r in V.large_halls([0]):
        assert math.isfinite(r.details["four_exits_s"]) and math.isfinite(r.details["two_exits_s"])
        assert r.verdict == V.Verdict.PASS, r.figure
