"""The trace recorder: what it records, the file round trip and the load-time validation."""

from __future__ import annotations

import copy
import gzip
import json

import numpy as np
import pytest

from firescape.building import generate_building
from firescape.policies import make_strategy
from firescape.sim.fire import FireScenario
from firescape.sim.recorder import (
    EVENT_KINDS,
    PEOPLE_FIELDS,
    ROBOT_FIELDS,
    Trace,
    TraceError,
    TraceRecorder,
    load_trace,
    save_trace,
)
from firescape.sim.simulation import Simulation
from firescape.sim.state import PersonStatus
from firescape.viz.record import record_episode


@pytest.fixture(scope="module")
def building():
    return generate_building(3, rows=20, cols=24, population_per_floor=5)


def _run_recorded(building, strategy_name: str, seed: int, k: int = 5):
    """Record by hand, keeping the sim and its status counts at every sampled tick."""
    strategy = make_strategy(strategy_name)
    sim = Simulation(building, fire=FireScenario.from_name("random"), robots=strategy.robots_present)
    sim.reset(seed)
    strategy.reset(sim)
    rec = TraceRecorder(sim, sample_every_ticks=k)
    rec.start()
    counts = {0: _status_counts(sim)}
    all_events = []
    while not sim.done:
        strategy.act(sim)
        sim.step()
        rec.capture()
        if sim.had_events:
            ev = sim.events
            all_events.append((len(ev.evacuated), len(ev.died_smoke), len(ev.died_fire), len(ev.navigated)))
        if sim.tick % k == 0 or sim.done:
            counts[sim.tick] = _status_counts(sim)
    # capture itself sampled the final tick (finish only adds a frame for an unfinished episode)
    assert rec.n_frames == len(counts)
    trace = rec.finish({"strategy": strategy_name, "level": "random", "seed": seed})
    return sim, trace, counts, all_events


def _status_counts(sim) -> dict[str, int]:
    st = np.asarray(sim.people_status)
    return {
        "inside": int(((st == PersonStatus.ACTIVE) | (st == PersonStatus.IN_STAIRS)).sum()),
        "evacuated": int((st == PersonStatus.EVACUATED).sum()),
        "smoke_deaths": int((st == PersonStatus.DEAD_SMOKE).sum()),
        "fire_deaths": int((st == PersonStatus.DEAD_FIRE).sum()),
    }


@pytest.fixture(scope="module", params=["greedy", "none"])
def recorded(request, building):
    return (request.param, *_run_recorded(building, request.param, seed=3))


def test_shapes_and_sampling(recorded):
    name, sim, trace, counts, _ = recorded
    n = trace.n_frames
    assert n == len(counts)
    assert trace.t_s[0] == 0.0
    assert trace.t_s[-1] == pytest.approx(sim.t_s)
    dt = sim.config.dt_s
    # every 5th tick, plus the last tick when it is not a multiple of 5
    assert np.allclose(np.diff(trace.t_s)[:-1], 5 * dt)
    assert trace.t_s[-1] - trace.t_s[-2] <= 5 * dt + 1e-9
    for key in PEOPLE_FIELDS:
        assert trace.people[key].shape == (n, sim.n_people), key
    for key in ROBOT_FIELDS:
        assert trace.robots[key].shape == (n, sim.n_robots), key
    assert trace.meta["strategy"] == name and trace.meta["seed"] == 3
    assert trace.meta["population"] == sim.n_people == 15
    assert trace.meta["sample_every_ticks"] == 5
    assert trace.building["floors"] == sim.building.to_maps()
    assert (trace.robots["alive"].any()) == (name == "greedy")


def test_last_frame_counters_equal_metrics(recorded):
    _, sim, trace, _, _ = recorded
    assert sim.done
    res = sim.result()
    last = trace.counters_at(-1)
    assert last == {
        "inside": 0,
        "evacuated": res.evacuated,
        "smoke_deaths": res.smoke_deaths,
        "fire_deaths": res.fire_deaths,
    }
    assert trace.counters_at(trace.n_frames - 1) == last
    assert trace.result["evacuated"] == res.evacuated
    assert trace.result["population"] == res.population


def test_counters_at_every_frame_match_sim(recorded):
    _, _, trace, counts, _ = recorded
    ticks = sorted(counts)
    assert len(ticks) == trace.n_frames
    mid = trace.n_frames // 2
    assert trace.counters_at(mid) == counts[ticks[mid]]
    for k, tick in enumerate(ticks):
        assert trace.counters_at(k) == counts[tick], k
    # not a constant: something changes during the episode
    assert trace.counters_at(0) != trace.counters_at(-1)


def test_fire_replays_to_final_burning(recorded):
    _, sim, trace, _, _ = recorded
    assert np.array_equal(trace.burning_at(trace.t_s[-1]), np.asarray(sim.burning))
    assert len(trace.fire) == int(np.asarray(sim.burning).sum())
    cells = {(f, r, c) for _, f, r, c in trace.fire}
    assert len(cells) == len(trace.fire)  # each cell once
    times = [e[0] for e in trace.fire]
    assert times == sorted(times)
    n_sources = len(sim.sources)
    assert len(trace.fire) == n_sources + sim.spread_fires
    # the sources come first at their tick: the first is burning at frame 0
    assert trace.burning_at(0.0).sum() >= 1
    assert trace.burning_at(0.0).sum() < trace.burning_at(trace.t_s[-1]).sum()


def test_every_tick_events_recorded(recorded):
    _, sim, trace, _, all_events = recorded
    kinds = [e[1] for e in trace.events]
    assert set(kinds) <= set(EVENT_KINDS)
    res = sim.result()
    assert kinds.count("evacuated") == res.evacuated == sum(e[0] for e in all_events)
    assert kinds.count("died_smoke") == res.smoke_deaths
    assert kinds.count("died_fire") == res.fire_deaths
    assert kinds.count("navigated") == sum(e[3] for e in all_events)
    # events on ticks that were not sampled are kept (times not on the 5-tick grid)
    dt = sim.config.dt_s
    off_grid = [e for e in trace.events if abs(e[0] / (5 * dt) - round(e[0] / (5 * dt))) > 1e-6]
    assert off_grid
    for _t, kind, person, robot in trace.events:
        if kind in ("evacuated", "died_smoke", "died_fire"):
            assert person >= 0 and robot == -1
        elif kind == "navigated":
            assert person >= 0 and robot >= 0
        else:
            assert person == -1 and robot >= 0


def test_leader_encoding(building):
    _, trace, _, _ = _run_recorded(building, "greedy", seed=3, k=1)
    mode, leader, team = trace.people["mode"], trace.people["leader"], trace.people["team"]
    follow = (mode == 1) & (trace.people["status"] == 0)
    assert follow.any()
    assert np.all(leader[follow] != -1)
    robot_led = follow & (leader <= -2)
    assert robot_led.any()
    assert np.array_equal(-2 - leader[robot_led], team[robot_led])
    assert np.all(leader[~follow & (trace.people["status"] == 0)] == -1)


def test_recording_does_not_change_the_episode(building):
    trace = record_episode(building, "greedy", "random", 5)
    strategy = make_strategy("greedy")
    sim = Simulation(building, fire=FireScenario.from_name("random"), robots=True)
    sim.reset(5)
    strategy.reset(sim)
    res = sim.run(strategy).as_row()
    for key, value in res.items():
        got = trace.result[key]
        if isinstance(value, float) and np.isnan(value):
            assert got is None
        else:
            assert got == value, key


@pytest.mark.parametrize("suffix", [".json", ".json.gz"])
def test_save_load_round_trip(recorded, tmp_path, suffix):
    _, _, trace, _, _ = recorded
    path = save_trace(trace, tmp_path / f"trace{suffix}")
    raw = path.read_bytes()
    assert (raw[:2] == b"\x1f\x8b") == (suffix == ".json.gz")
    back = load_trace(path)
    assert isinstance(back, Trace)
    assert np.array_equal(back.t_s, trace.t_s)
    for group in ("people", "robots"):
        for key, arr in getattr(trace, group).items():
            other = getattr(back, group)[key]
            assert other.dtype == arr.dtype, (group, key)
            assert np.array_equal(other, arr), (group, key)
    assert back.fire == trace.fire
    assert back.events == trace.events
    assert back.meta == trace.meta
    assert back.result == trace.result
    assert back.building["floors"] == trace.building["floors"]
    assert back.to_dict() == trace.to_dict()
    assert not list(tmp_path.glob("*.tmp"))  # the temporary file was renamed away


def test_json_is_strict(recorded, tmp_path):
    _, _, trace, _, _ = recorded
    path = save_trace(trace, tmp_path / "t.json")
    text = path.read_text()
    assert "NaN" not in text and "Infinity" not in text
    json.loads(text, parse_constant=lambda c: pytest.fail(f"non-standard constant {c}"))


def test_save_rejects_other_suffix(recorded, tmp_path):
    with pytest.raises(ValueError, match="json"):
        save_trace(recorded[2], tmp_path / "t.pkl")


@pytest.fixture(scope="module")
def good_dict(building):
    return record_episode(building, "greedy", "random", 1, sample_every_ticks=50).to_dict()


def _write(tmp_path, data, name="bad.json"):
    path = tmp_path / name
    path.write_text(json.dumps(data))
    return path


def test_load_bad_version(good_dict, tmp_path):
    data = copy.deepcopy(good_dict)
    data["version"] = 2
    path = _write(tmp_path, data)
    with pytest.raises(TraceError, match=r"bad\.json.*'version'"):
        load_trace(path)


def test_load_bad_format(good_dict, tmp_path):
    data = copy.deepcopy(good_dict)
    data["format"] = "something-else"
    with pytest.raises(TraceError, match=r"bad\.json.*'format'"):
        load_trace(_write(tmp_path, data))


@pytest.mark.parametrize(
    "drop, field",
    [
        (("frames", "people", "health"), "frames.people.health"),
        (("meta", "dt_s"), "meta.dt_s"),
        (("building", "floors"), "building.floors"),
        (("fire",), "fire"),
    ],
)
def test_load_missing_key(good_dict, tmp_path, drop, field):
    data = copy.deepcopy(good_dict)
    d = data
    for key in drop[:-1]:
        d = d[key]
    del d[drop[-1]]
    with pytest.raises(TraceError, match=rf"bad\.json.*'{field}'.*missing"):
        load_trace(_write(tmp_path, data))


def test_load_wrong_length(good_dict, tmp_path):
    data = copy.deepcopy(good_dict)
    data["frames"]["robots"]["x"].pop()
    with pytest.raises(TraceError, match=r"bad\.json.*'frames\.robots\.x'.*frames"):
        load_trace(_write(tmp_path, data))
    data = copy.deepcopy(good_dict)
    data["frames"]["people"]["y"][1].pop()
    with pytest.raises(TraceError, match=r"'frames\.people\.y\[1\]'"):
        load_trace(_write(tmp_path, data, "bad2.json.gz"))


def test_load_bad_values(good_dict, tmp_path):
    data = copy.deepcopy(good_dict)
    data["events"].append([1.0, "teleported", 0, -1])
    with pytest.raises(TraceError, match=r"'events\[\d+\]\[1\]'.*teleported"):
        load_trace(_write(tmp_path, data))
    data = copy.deepcopy(good_dict)
    data["fire"].append([1.0, 9, 0, 0])
    with pytest.raises(TraceError, match=r"'fire\[\d+\]'.*outside"):
        load_trace(_write(tmp_path, data))
    data = copy.deepcopy(good_dict)
    data["building"]["floors"][0] = data["building"]["floors"][0].replace("#", "@", 1)
    with pytest.raises(TraceError, match=r"building\.floors.*unknown character"):
        load_trace(_write(tmp_path, data))


def test_load_not_json_and_gzip_mismatch(tmp_path, good_dict):
    path = tmp_path / "broken.json"
    path.write_text("{not json")
    with pytest.raises(TraceError, match=r"broken\.json.*not valid JSON"):
        load_trace(path)
    gz = tmp_path / "ok.json.gz"
    gz.write_bytes(gzip.compress(json.dumps(good_dict).encode()))
    assert load_trace(gz).n_frames == len(good_dict["frames"]["t_s"])
    with pytest.raises(TraceError, match="missing.json"):
        load_trace(tmp_path / "missing.json")


def test_finish_of_unfinished_episode_samples_current_tick(building):
    sim = Simulation(building, fire=FireScenario.from_name("random"), robots=False)
    sim.reset(0)
    rec = TraceRecorder(sim, sample_every_ticks=5)
    rec.start()
    for _ in range(7):
        sim.step()
        rec.capture()
    assert rec.n_frames == 2  # ticks 0 and 5
    trace = rec.finish({})
    assert trace.n_frames == 3
    assert trace.t_s[-1] == pytest.approx(0.7)
    assert trace.meta["strategy"] == "unknown" and trace.meta["seed"] == 0


def test_recorder_demands_every_tick(building):
    sim = Simulation(building, fire=FireScenario.from_name("random"), robots=False)
    rec = TraceRecorder(sim)
    with pytest.raises(RuntimeError, match="reset"):
        rec.start()
    sim.reset(0)
    rec.start()
    sim.step()
    sim.step()
    with pytest.raises(RuntimeError, match="every sim.step"):
        rec.capture()
    with pytest.raises(ValueError):
        TraceRecorder(sim, sample_every_ticks=0)


def test_burning_at_is_monotone_and_partial(recorded):
    _, _, trace, _, _ = recorded
    mid = trace.t_s[trace.n_frames // 2]
    a, b, c = trace.burning_at(0.0), trace.burning_at(mid), trace.burning_at(trace.t_s[-1])
    assert np.all(a <= b) and np.all(b <= c)
    assert a.sum() < b.sum() < c.sum()
