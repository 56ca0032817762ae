"""The robots' route features (``route_features="door_deadlines"``): the planner's robots' timing of
each stair door, as observation values."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from firescape.building import default_building
from firescape.building.model import CellType
from firescape.env.firescape_env import FirescapeEnv
from firescape.env.route_features import DoorDeadlines, DoorDeadlineSettings
from firescape.sim.routes import timed_arrival_s
from firescape.strategies.planner import PlannerSettings


def _random_play(route_features: str, seed: int) -> list[tuple]:
    env = FirescapeEnv(fire="level", level="L3", route_features=route_features)
    rng = np.random.default_rng(seed)
    obs, _ = env.reset(seed=seed)
    out = []
    while env.agents:
        actions = {
            a: {"target": rng.uniform(-1, 1, 2).astype(np.float32), "command": int(rng.integers(3))}
            for a in env.agents
        }
        obs, rewards, _, _, infos = env.step(actions)
        out.append((sorted(rewards.items()), {a: obs[a]["vector"] for a in obs}, env.sim.t_s))
    return out


def test_door_deadlines_add_two_values_per_stair_door_and_change_nothing_else():
    plain, routed = _random_play("none", 3), _random_play("door_deadlines", 3)
    doors = len(default_building().stair_doors)
    assert len(plain) == len(routed) > 3
    for (r0, v0, t0), (r1, v1, t1) in zip(plain, routed, strict=True):
        assert r0 == r1 and t0 == t1
        for agent, vector in v0.items():
            assert v1[agent].shape == (vector.shape[0] + 2 * doors,)
            assert np.array_equal(v1[agent][: vector.shape[0]], vector)
            assert np.all(np.abs(v1[agent]) <= 1.0)


def test_with_no_fire_every_door_stays_worth_taking():
    env = FirescapeEnv(fire="none", route_features="door_deadlines")
    obs, _ = env.reset(seed=0)
    doors = env._door_deadlines.doors
    block = obs["robot_1"]["vector"][-2 * doors :]
    assert np.all(block[:doors] == 1.0)
    assert np.all((block[doors:] > 0.0) & (block[doors:] < 1.0))  # open routes, shorter ones higher


def test_a_stairwell_whose_landing_burns_reads_cut_and_the_other_does_not():
    b = default_building()
    deadlines = DoorDeadlines(b)
    deadlines.reset(0.05)
    burning = np.zeros(b.cells.shape, dtype=np.bool_)
    # the ground-floor cells around stairwell 0's door burn: its floor-2 stair-down door is cut
    ground = next(d for d in b.stair_doors if d.floor == 0 and d.stairwell == 0)
    burning[0, max(0, ground.row - 3) : ground.row + 4, max(0, ground.col - 3) : ground.col + 4] = True
    burning &= b.cells != CellType.WALL
    out = np.empty(deadlines.size, dtype=np.float32)
    deadlines.fill(out, burning, 0.0)
    down = {
        d.stairwell: k for k, d in enumerate(b.stair_doors) if d.floor == 1 and d.kind == CellType.STAIR_DOWN
    }
    assert out[down[0]] == -1.0 and out[deadlines.doors + down[0]] == -1.0
    assert out[down[1]] > 0.0 and out[deadlines.doors + down[1]] > -1.0


def test_a_door_deadline_is_when_the_forward_search_stops_getting_a_team_out():
    env = FirescapeEnv(fire="level", level="L3", route_features="door_deadlines")
    env.reset(seed=0)
    dd = env._door_deadlines
    s = dd.settings
    b = env.building
    checked = 0
    for k, d in enumerate(b.stair_doors):
        left = dd._deadline_s[k]
        if not (0.0 < left < 300.0):
            continue
        door = (d.floor * b.rows + d.row) * b.cols + d.col
        args = (dd._cost, dd._partner, dd._fire_m, door)
        rest = (b.cell_size_m, s.walk_mps, dd._stair_s, dd._front_mps)
        rest += (s.fire_clearance_m, s.safety_s, dd._is_exit)
        assert np.isfinite(timed_arrival_s(*args, left - 0.5, *rest))
        assert timed_arrival_s(*args, left + 0.5, *rest) == np.inf
        checked += 1
    assert checked >= 3


def test_the_door_deadlines_are_priced_as_the_planners_robots_price_routes():
    planner = PlannerSettings()
    s = DoorDeadlineSettings()
    pairs = {
        "fire_margin_m": "fire_margin_m",
        "fire_penalty_per_m": "fire_penalty_per_m",
        "fire_clearance_m": "fire_clearance_m",
        "stair_m": "stair_m",
        "walk_mps": "plan_walk_mps",
        "front_factor": "fire_front_factor",
        "safety_s": "fire_safety_s",
        "reprice_every_s": "reprice_every_s",
    }
    assert {f.name for f in dataclasses.fields(s)} - set(pairs) == {"horizon_s", "route_scale_m"}
    for ours, theirs in pairs.items():
        assert getattr(s, ours) == getattr(planner, theirs), ours


def test_an_unknown_route_features_value_is_refused_naming_the_key():
    with pytest.raises(ValueError, match="route_features.*'door_deadlines'"):
        FirescapeEnv(route_features="doors")


def test_the_plan_block_adds_the_door_deadlines_then_five_plan_values_and_changes_nothing_else():
    routed, planned = _random_play("door_deadlines", 4), _random_play("greedy_plan", 4)
    assert len(routed) == len(planned) > 3
    for (r0, v0, t0), (r1, v1, t1) in zip(routed, planned, strict=True):
        assert r0 == r1 and t0 == t1  # planning alongside moves no robot
        for agent, vector in v0.items():
            assert v1[agent].shape == (vector.shape[0] + 5,)
            assert np.array_equal(v1[agent][: vector.shape[0]], vector)
            plan = v1[agent][vector.shape[0] :]
            assert np.all(np.abs(plan[:2]) <= 1.0)
            assert sorted(plan[2:].tolist()) == [0.0, 0.0, 1.0]  # one command


def test_the_plan_block_is_what_the_planners_robots_then_do():
    from firescape.strategies.planner import PlannerStrategy

    env = FirescapeEnv(fire="level", level="L3", route_features="greedy_plan")
    b = env.sim.building
    obs, _ = env.reset(seed=2)
    planner = PlannerStrategy(PlannerSettings(act_every_ticks=1))
    planner.reset(env.sim)
    compared = commands = 0
    while env.agents:
        planner.act(env.sim)
        actions = {}
        for k, agent in enumerate(env.robot_agents):
            if agent not in env.agents:
                continue
            x, y = planner.plan_xy[k]
            target = np.array([2 * x / b.width_m - 1, 2 * y / b.depth_m - 1], dtype=np.float32)
            plan = obs[agent]["vector"][-5:]
            assert np.allclose(plan[:2], target, atol=1e-6)
            assert int(np.argmax(plan[2:])) == planner.plan_command[k]
            commands += int(planner.plan_command[k] != 0)
            compared += 1
            actions[agent] = {"target": target, "command": int(planner.plan_command[k])}
        obs, *_ = env.step(actions)
    assert compared > 20 and commands > 0
