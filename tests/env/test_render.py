"""render_mode='rgb_array': a picture of every floor, which changes as people move."""

from __future__ import annotations

import numpy as np
from envtools import SMALL

import firescape
from firescape.building.model import CellType


def test_rgb_array_render_is_an_h_by_w_by_3_uint8_frame() -> None:
    env = firescape.parallel_env(render_mode="rgb_array", **SMALL)
    env.reset(seed=0)
    frame = env.render()
    assert isinstance(frame, np.ndarray) and frame.dtype == np.uint8
    assert frame.ndim == 3 and frame.shape[2] == 3
    b = env.building
    assert frame.shape[0] >= b.rows and frame.shape[1] >= b.n_floors * b.cols
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 3  # walls, floor, people, robots...


def test_rgb_array_render_changes_when_people_move() -> None:
    # nothing else changes: no fire (the fire agent aims at a wall, in training: no source) and the
    # robots are told to stay where they are
    env = firescape.parallel_env(
        render_mode="rgb_array", fire="adversary", training=True, sim={"spread_rate_per_s": 0.0}, **SMALL
    )
    env.reset(seed=0)
    b = env.building
    scale = np.array([b.width_m, b.depth_m])
    rows, cols = np.nonzero(b.cells[0] == CellType.WALL)
    wall = (np.array([cols[0], rows[0]]) + 0.5) * b.cell_size_m / scale * 2 - 1
    before, people, robots = env.render(), env.sim.people_pos.copy(), env.sim.robot_pos.copy()
    actions = {
        f"robot_{k}": {"target": (robots[k] / scale * 2 - 1).astype(np.float32), "command": 0}
        for k in range(3)
    }
    actions["fire"] = {"floor": 0, "position": wall.astype(np.float32)}
    env.step(actions)
    after = env.render()
    assert not env.sim.burning.any()
    np.testing.assert_allclose(env.sim.robot_pos, robots, atol=0.5)
    assert not np.allclose(env.sim.people_pos, people)  # people walked
    assert before.shape == after.shape and not np.array_equal(before, after)


def test_render_of_the_same_state_is_the_same_frame() -> None:
    env = firescape.parallel_env(render_mode="rgb_array", **SMALL)
    env.reset(seed=1)
    np.testing.assert_array_equal(env.render(), env.render())


def test_without_render_mode_render_returns_none() -> None:
    env = firescape.parallel_env(**SMALL)
    env.reset(seed=0)
    assert env.render() is None
