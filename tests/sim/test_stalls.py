"""Finding stalls and the pinned (``sim.stalls``) on scripted positions."""

from __future__ import annotations

import numpy as np

from firescape.sim.stalls import StallWatch
from firescape.sim.state import PersonStatus, TargetKind


class _Scripted:
    """Just what StallWatch reads of a Simulation, moved by hand."""

    def __init__(self, n: int) -> None:
        self.n_people = n
        self.t_s = 0.0
        self.people_pos = np.zeros((n, 2))
        self.people_floor = np.zeros(n, dtype=np.int32)
        self.people_status = np.full(n, PersonStatus.ACTIVE, dtype=np.int8)
        self.people_target = np.zeros((n, 2))
        self.people_target_kind = np.full(n, TargetKind.STAIR_DOWN, dtype=np.int8)
        self.people_heading = np.zeros(n)


def _run(sim: _Scripted, seconds: int, move) -> StallWatch:
    watch = StallWatch(sim)  # type: ignore[arg-type]
    for t in range(seconds + 1):
        sim.t_s = float(t)
        move(t)
        watch.sample()
    return watch


def test_a_person_standing_alone_for_their_last_60_s_is_pinned_and_a_walker_is_not() -> None:
    sim = _Scripted(2)
    sim.people_pos[0] = (5.0, 5.0)
    sim.people_target[0] = (5.0, 9.0)  # the door behind the wall

    def move(t: int) -> None:
        sim.people_pos[0] = (5.0 + 0.3 * (t % 2), 5.0)  # shuffling on the spot
        sim.people_pos[1] = (20.0 + 0.5 * t, 5.0)
        sim.people_target[1] = sim.people_pos[1] + (1.0, 0.0)
        if t == 70:
            sim.people_status[0] = PersonStatus.DEAD_SMOKE

    watch = _run(sim, 80, move)
    pinned = watch.pinned()
    assert [p.person for p in pinned] == [0]
    assert pinned[0].final_status == PersonStatus.DEAD_SMOKE and pinned[0].end_s == 69.0
    assert [s.person for s in watch.stalls()] == [0]


def test_standing_behind_someone_on_the_way_to_the_door_is_queueing_not_a_stall() -> None:
    sim = _Scripted(2)
    sim.people_pos[0] = (5.0, 5.0)
    sim.people_pos[1] = (5.0, 5.8)  # in front, towards the door
    sim.people_target[:] = (5.0, 9.0)
    watch = _run(sim, 80, lambda t: None)
    assert [s.person for s in watch.stalls()] == [1]  # only the one at the front stands for nothing


def test_someone_beside_or_behind_does_not_make_a_queue() -> None:
    sim = _Scripted(2)
    sim.people_pos[0] = (5.0, 5.0)
    sim.people_pos[1] = (5.8, 5.0)
    sim.people_target[0] = (5.0, 9.0)  # the other one is beside
    sim.people_target[1] = (9.0, 5.0)  # the other one is behind
    watch = _run(sim, 80, lambda t: None)
    assert [s.person for s in watch.stalls()] == [0, 1]
