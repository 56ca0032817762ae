"""The fast paths against the plain ones: ``Simulation.advance`` (many ticks in one compiled call)
against ``step()`` tick by tick, the env with the fused loop against the env driven through
``step()``, and the compact grids of ``vector_env`` workers against in-process ones."""

from __future__ import annotations

import math

import numpy as np
import pytest

import firescape
from firescape.building import default_building
from firescape.env import batched_random_actions
from firescape.sim.fire import FireMode, FireScenario
from firescape.sim.simulation import Simulation

STATE = (
    "_pos",
    "_floor",
    "_status",
    "_health",
    "_mode",
    "_heading",
    "_team",
    "_target",
    "_target_kind",
    "_memory",
    "_event_time",
    "_robot_pos",
    "_robot_alive",
    "_robot_field",
    "_burning",
    "_spread",
    "_active_ticks",
    "_person_event",
    "_nav_event",
)


def _same_state(a: Simulation, b: Simulation) -> None:
    assert a.tick == b.tick and a.t_s == b.t_s
    for name in STATE:
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)


@pytest.mark.parametrize("fire", [FireScenario(FireMode.RANDOM), FireScenario.from_name("L3")])
def test_advance_is_step_until_something_happens(fire) -> None:
    b = default_building()
    fused = Simulation(b, fire=fire, population=45)
    plain = Simulation(b, fire=fire, population=45)
    fused.reset(11)
    plain.reset(11)
    last = np.zeros(fused.n_robots)
    calls = 0
    while not fused.done and calls < 400:
        n = fused.advance(last, 7.0)
        calls += 1
        for k in range(n):
            plain.step()
            if k < n - 1:  # every tick skipped over is one a step() loop would not stop at
                assert not plain.had_events and not plain.done
                assert not np.any(plain.robot_alive & (plain.t_s - last >= 7.0 - 1e-9))
        _same_state(fused, plain)
        assert fused.had_events == plain.had_events
        if fused.had_events:
            ev_a, ev_b = fused.events, plain.events
            for field in ("evacuated", "died_smoke", "died_fire", "robot_reached_target"):
                np.testing.assert_array_equal(getattr(ev_a, field), getattr(ev_b, field))
            assert ev_a.navigated == ev_b.navigated
        stop = fused.robot_alive & (fused.t_s - last >= 7.0 - 1e-9)
        last[stop] = fused.t_s
    assert calls > 3
    assert fused.result() == plain.result() or math.isnan(fused.result().evacuation_time_s)


def test_env_fused_loop_matches_env_through_step() -> None:
    def run(hook: bool) -> list:
        env = firescape.parallel_env(fire="adversary", population=30)
        out = []
        for seed in range(2):
            obs, _ = env.reset(seed=seed)
            if hook:
                env.sim.step = env.sim.step  # an instance hook: advance() goes tick by tick
            for agent in env.possible_agents:
                env.action_space(agent).seed(seed)
            while env.agents:
                obs, rewards, terms, truncs, infos = env.step(
                    {a: env.action_space(a).sample() for a in env.agents}
                )
                out.append(
                    (
                        sorted(rewards.items()),
                        sorted(terms.items()),
                        sorted(truncs.items()),
                        env.sim.tick,
                        {a: (o["grid"].tobytes(), o["vector"].tobytes()) for a, o in obs.items()},
                    )
                )
        return out

    assert run(False) == run(True)


def test_vector_workers_send_compact_grids_that_expand_to_the_same_arrays() -> None:
    def run(workers: int) -> list:
        venv = firescape.vector_env(3, workers=workers, seed=4, fire="adversary", population=30)
        rng = np.random.default_rng(0)
        obs, _ = venv.reset()
        out = [{a: o["grid"].copy() for a, o in obs.items()}]
        for _ in range(12):
            obs, *_ = venv.step(batched_random_actions(venv, rng))
            out.append({a: o["grid"].copy() for a, o in obs.items()})
        venv.close()
        return out

    local, remote = run(0), run(1)
    for a, b in zip(local, remote, strict=True):
        for agent in a:
            assert a[agent].dtype == np.float32
            np.testing.assert_array_equal(a[agent], b[agent])
