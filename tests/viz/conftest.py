"""A small hand-made trace in the "firescape-trace" version 1 format, for the viewer's tests."""

from __future__ import annotations

import copy
from typing import Any

import pytest

FLOOR_1 = "\n".join(
    [
        "############",
        "#....D:::::E",
        "#....#:::::#",
        "#....#:::^:#",
        "############",
    ]
)
FLOOR_2 = "\n".join(
    [
        "############",
        "#..........#",
        "#....D:::::#",
        "#....#:::v:#",
        "############",
    ]
)

# status per frame (rows) and person (columns): 0 active, 1 in stairs, 2 evacuated, 3 smoke, 4 fire
STATUS = [
    [0, 0, 0, 0, 0],
    [0, 0, 0, 0, 0],
    [0, 0, 0, 1, 0],
    [0, 2, 0, 1, 0],
    [0, 2, 3, 0, 0],
    [0, 2, 3, 0, 4],
    [0, 2, 3, 2, 4],
]


def make_trace() -> dict[str, Any]:
    n_frames, n_people = len(STATUS), len(STATUS[0])
    t_s = [0.5 * k for k in range(n_frames)]
    xs = [[2.5 + 0.6 * k, 2.5 + 0.4 * k, 7.5, 8.5 - 0.2 * k, 3.5] for k in range(n_frames)]
    ys = [[2.5, 1.5, 2.5 + 0.1 * k, 3.5, 1.5 + 0.2 * k] for k in range(n_frames)]
    floor = [[0, 0, 0, 1 if k >= 3 else 0, 1] for k in range(n_frames)]
    mode = [[0, 1, 1, 0, 0] for _ in range(n_frames)]
    leader = [[-1, -2, 0, -1, -1] for _ in range(n_frames)]
    health = [[100 - 3 * k, 95 - k, 60 - 10 * k, 80, 50 - 5 * k] for k in range(n_frames)]
    heading = [[0.0, 1.57, 3.14, -1.57, 0.3 * k] for k in range(n_frames)]
    return {
        "format": "firescape-trace",
        "version": 1,
        "meta": {
            "strategy": "greedy",
            "level": "test",
            "seed": 7,
            "dt_s": 0.1,
            "sample_every_ticks": 5,
            "population": n_people,
            "n_robots": 2,
        },
        "building": {
            "name": "Test </script><b>house</b>",
            "cell_size_m": 1.0,
            "rows": 5,
            "cols": 12,
            "floors": [FLOOR_1, FLOOR_2],
            "floor_names": ["Ground", "Upper & attic"],
            "stairwells": [{"name": "east", "rows": [4, 4], "cols": [10, 10]}],
        },
        "frames": {
            "t_s": t_s,
            "people": {
                "x": xs,
                "y": ys,
                "floor": floor,
                "status": copy.deepcopy(STATUS),
                "mode": mode,
                "leader": leader,
                "team": [[-1, 0, 0, -1, -1] for _ in range(n_frames)],
                "health": health,
                "heading": heading,
            },
            "robots": {
                "x": [[7.0 + 0.2 * k, 6.5] for k in range(n_frames)],
                "y": [[2.0, 2.5] for _ in range(n_frames)],
                "target_x": [[11.5, 9.5] for _ in range(n_frames)],
                "target_y": [[1.5, 3.5] for _ in range(n_frames)],
                "command": [[0, 1] for _ in range(n_frames)],
                "alive": [[1, 1 if k < 5 else 0] for k in range(n_frames)],
            },
        },
        "fire": [[0.0, 0, 2, 2], [0.0, 1, 1, 3], [1.0, 0, 2, 3], [2.0, 0, 3, 3], [2.5, 1, 1, 4]],
        "events": [[1.5, "evacuated", 1, -1], [2.0, "smoke_death", 2, -1]],
        "result": {
            "smoke_deaths": 1,
            "fire_deaths": 1,
            "survival_rate": 0.4,
            "evacuated": 2,
            "population": 5,
        },
    }


def counts_at(trace: dict[str, Any], k: int) -> dict[str, int]:
    """The live counters the viewer should show at frame k, computed from the frame's status array."""
    status = trace["frames"]["people"]["status"][k]
    return {
        "inside": sum(s in (0, 1) for s in status),
        "evacuated": sum(s == 2 for s in status),
        "smoke": sum(s == 3 for s in status),
        "fire": sum(s == 4 for s in status),
    }


@pytest.fixture
def trace() -> dict[str, Any]:
    return make_trace()


@pytest.fixture
def expected_counts():
    """``expected_counts(trace, k)``: the counters the viewer should show at frame k."""
    return counts_at
