"""``firescape validate``: the table, its exit status, saving, and the JuPedSim extra."""

from __future__ import annotations

import builtins
import math

import numpy as np
import pytest

from firescape.cli.main import main
from firescape.evaluation import validation as V


def test_validate_prints_the_table_saves_it_and_exits_0_while_criteria_fail(tmp_path, capsys):
    out = tmp_path / "validation.md"
    assert main(["validate", "--seeds", "1", "--no-progress", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    lines = text.splitlines()
    assert lines[0].split() == ["case", "measured", "criterion", "verdict"]
    cases = ("RiMEA 1", "RiMEA 2", "RiMEA 3", "RiMEA 6", "IMO 4", "Door widths", "IMO 9 style")
    for case in (*cases, "IMO 4 with a passage"):
        assert any(line.startswith(case) for line in lines), case
    assert "criteria pass (1 seeds)" in text
    saved = out.read_text()
    assert saved.startswith("| case | measured | criterion | verdict |")
    assert saved.count("\n") == 2 + 11  # header, rule, 11 criteria


def _fake(verdicts):
    return [V.CaseResult(f"case {k}", "1", "c", v, 1.0) for k, v in enumerate(verdicts)]


def test_strict_exits_1_when_a_criterion_fails_and_0_when_all_pass(monkeypatch, capsys):
    monkeypatch.setattr(V, "run_validation", lambda *a, **k: _fake([V.Verdict.PASS, V.Verdict.FAIL]))
    assert main(["validate", "--strict", "--no-progress"]) == 1
    assert main(["validate", "--no-progress"]) == 0
    monkeypatch.setattr(V, "run_validation", lambda *a, **k: _fake([V.Verdict.PASS]))
    assert main(["validate", "--strict", "--no-progress"]) == 0
    assert "1 of 1 criteria pass" in capsys.readouterr().out


def test_an_out_file_with_another_suffix_is_a_usage_error(capsys):
    assert main(["validate", "--out", "results.txt"]) == 2
    assert "--out 'results.txt': expected a name ending in .csv or .md" in capsys.readouterr().err


def test_jupedsim_without_the_extra_is_one_line_naming_the_pip_command(monkeypatch, capsys):
    real_import = builtins.__import__

    def no_jupedsim(name, *args, **kwargs):
        if name == "jupedsim":
            raise ImportError("No module named 'jupedsim'")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_jupedsim)
    assert main(["validate", "--jupedsim"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "pip install 'firescape[validation]'" in err


def test_jupedsim_runs_the_same_room_as_one_polygon_with_the_exits_outer_half_as_its_stage():
    # firescape counts a person out past the middle of the exit cell: JuPedSim's stage starts there
    pytest.importorskip("jupedsim", reason="the optional extra firescape[validation] is not installed")
    area, exits = V.walkable_polygon(V.load_case("room_door_2m"))
    assert area.geom_type == "Polygon" and area.area == pytest.approx(40 + 2)
    assert exits.area == pytest.approx(1) and exits.within(area)
    assert exits.bounds == pytest.approx((9.5, 3.0, 10.0, 5.0))


@pytest.fixture(scope="module")
def comparison():
    pytest.importorskip("jupedsim", reason="the optional extra firescape[validation] is not installed")
    return V.compare_jupedsim([0], doors_m=(2,))  # the 1 m door (slower in JuPedSim) runs in the CLI


def test_jupedsim_and_firescape_both_get_everyone_out_with_finite_figures(comparison):
    assert len(comparison) == 2
    for r in comparison:
        assert all(math.isfinite(v) and v > 0 for v in r.details.values()), r.figure


def test_firescape_updates_at_least_3_times_as_many_agents_a_second_as_jupedsim(comparison):
    speed = [r for r in comparison if "agent-updates" in r.case]
    assert [r.verdict for r in speed] == [V.Verdict.PASS] * len(speed), [r.figure for r in speed]


def test_firescape_room_egress_takes_0_8_to_1_25_times_jupedsims_time(comparison):
    times = [r for r in comparison if "room egress" in r.case]
    assert [r.verdict for r in times] == [V.Verdict.PASS] * len(times), [r.figure for r in times]


def test_a_2_m_door_into_a_2_m_passage_passes_0_8_to_1_25_times_jupedsims_flow():
    pytest.importorskip("jupedsim", reason="the optional extra firescape[validation] is not installed")
    results = V.passages(V.passage_runs([0], jupedsim=True, cases=((2, 2),)))
    (vs,) = [r for r in results if r.case.startswith("vs JuPedSim")]
    assert math.isfinite(vs.details["jupedsim_flow_per_s"]) and vs.details["jupedsim_flow_per_s"] > 0
    assert vs.verdict == V.Verdict.PASS, vs.figure


def test_jupedsim_gets_the_same_people_with_the_same_speeds():
    jps = pytest.importorskip("jupedsim", reason="the optional extra firescape[validation] is not installed")
    b = V.load_case("room_door_1m")
    start = V.room_positions(b, 10, 0, 0.25)
    run = V.run_jupedsim(b, start, np.full(10, 1.3), 0.25, 0.1)
    assert np.isfinite(run.exit_times_s).all() and run.agent_updates > 0
    assert jps is not None
