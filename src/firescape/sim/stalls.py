"""Finding people who stand still without a reason: the "pinned" (issue 11, step 4).

A person is *stalled* over a window of time when they were inside the building on one floor the
whole window, never left a ``box_m`` × ``box_m`` box, and were queueing (someone close ahead of
them, towards where they were going) in fewer than half of the window's samples. A person is
*pinned* when they were stalled over the last ``window_s`` of their time inside and did not get
out: they died where they stood (or were still standing there when the episode ended).

The watch samples a running ``Simulation`` every ``sample_s``; it only reads the simulation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from firescape.sim.simulation import Simulation
from firescape.sim.state import PersonStatus, TargetKind


@dataclass(frozen=True)
class Stall:
    """One person standing still for ``window_s`` without queueing."""

    person: int
    floor: int  # 0-based
    x_m: float
    y_m: float
    start_s: float
    end_s: float
    final_status: PersonStatus
    target_kind: TargetKind  # what they were making for at the window's end


@dataclass(frozen=True)
class StallRules:
    """What counts as standing still and as queueing (ours, from the issue's wording)."""

    window_s: float = 60.0
    box_m: float = 1.5
    sample_s: float = 1.0
    queue_gap_m: float = 1.2  # someone this close ...
    queue_cone_deg: float = 120.0  # ... within this cone towards one's target is a queue ahead


class StallWatch:
    """Samples a simulation's people and finds stalls and the pinned.

    Call :meth:`sample` after every ``sim.step()`` (it keeps one sample per ``rules.sample_s``) and
    :meth:`pinned` or :meth:`stalls` at the end.
    """

    def __init__(self, sim: Simulation, rules: StallRules | None = None) -> None:
        self.sim = sim
        self.rules = rules or StallRules()
        self._times: list[float] = []
        self._pos: list[np.ndarray] = []
        self._floor: list[np.ndarray] = []
        self._active: list[np.ndarray] = []
        self._queue: list[np.ndarray] = []
        self._kind: list[np.ndarray] = []
        self._next_s = 0.0

    def sample(self) -> None:
        sim = self.sim
        if sim.t_s + 1e-9 < self._next_s:
            return
        self._next_s = sim.t_s + self.rules.sample_s
        pos = np.array(sim.people_pos)
        floor = np.array(sim.people_floor)
        active = np.array(sim.people_status) == PersonStatus.ACTIVE
        self._times.append(sim.t_s)
        self._pos.append(pos)
        self._floor.append(floor)
        self._active.append(active)
        self._queue.append(self._queueing(pos, floor, active))
        self._kind.append(np.array(sim.people_target_kind))

    def _queueing(self, pos: np.ndarray, floor: np.ndarray, active: np.ndarray) -> np.ndarray:
        """Who has another active person close ahead, towards their target (or heading)."""
        sim, rules = self.sim, self.rules
        n = len(pos)
        out = np.zeros(n, dtype=bool)
        idx = np.nonzero(active)[0]
        if len(idx) < 2:
            return out
        target = np.array(sim.people_target)
        kind = np.array(sim.people_target_kind)
        heading = np.array(sim.people_heading)
        cos_half = math.cos(math.radians(0.5 * rules.queue_cone_deg))
        p = pos[idx]
        d = p[None, :, :] - p[:, None, :]  # d[a, b] = pos[b] - pos[a]
        dist = np.sqrt((d**2).sum(axis=-1))
        same = floor[idx][None, :] == floor[idx][:, None]
        close = same & (dist < rules.queue_gap_m) & (dist > 0.0)
        for a in np.nonzero(close.any(axis=1))[0]:
            i = idx[a]
            if kind[i] == TargetKind.NONE:
                wish = np.array([math.cos(heading[i]), math.sin(heading[i])])
            else:
                wish = target[i] - pos[i]
                norm = float(np.hypot(*wish))
                if norm < 1e-6:
                    continue
                wish = wish / norm
            for b in np.nonzero(close[a])[0]:
                if float(d[a, b] @ wish) >= cos_half * dist[a, b]:
                    out[i] = True
                    break
        return out

    def _stall_flags(self) -> tuple[np.ndarray, int]:
        """stalled[s, i]: person i was stalled over the window ending at sample s; and the window's
        length in samples."""
        rules = self.rules
        w = int(round(rules.window_s / rules.sample_s)) + 1
        times = np.array(self._times)
        n_s = len(times)
        n = self.sim.n_people
        stalled = np.zeros((n_s, n), dtype=bool)
        if n_s < w:
            return stalled, w
        pos = np.stack(self._pos)
        floor = np.stack(self._floor)
        active = np.stack(self._active)
        queue = np.stack(self._queue)
        for s in range(w - 1, n_s):
            lo = s - w + 1
            win_active = active[lo : s + 1].all(axis=0) & (floor[lo : s + 1] == floor[s]).all(axis=0)
            if not win_active.any():
                continue
            p = pos[lo : s + 1]
            span = p.max(axis=0) - p.min(axis=0)
            still = (span <= rules.box_m).all(axis=-1)
            queued = queue[lo : s + 1].mean(axis=0) >= 0.5
            stalled[s] = win_active & still & ~queued
        return stalled, w

    def stalls(self) -> list[Stall]:
        """Every person's first stall (one per person), in person order."""
        stalled, w = self._stall_flags()
        out = []
        status = np.array(self.sim.people_status)
        for i in range(stalled.shape[1]):
            hits = np.nonzero(stalled[:, i])[0]
            if len(hits) == 0:
                continue
            s = int(hits[0])
            out.append(self._stall(i, s, w, status))
        return out

    def pinned(self) -> list[Stall]:
        """The people stalled over their last ``window_s`` inside who did not get out."""
        stalled, w = self._stall_flags()
        out = []
        status = np.array(self.sim.people_status)
        active = np.stack(self._active) if self._times else np.zeros((0, self.sim.n_people), bool)
        for i in range(stalled.shape[1]):
            if status[i] == PersonStatus.EVACUATED:
                continue
            alive = np.nonzero(active[:, i])[0]
            if len(alive) == 0:
                continue
            last = int(alive[-1])
            if stalled[last, i]:
                out.append(self._stall(i, last, w, status))
        return out

    def _stall(self, i: int, s: int, w: int, status: np.ndarray) -> Stall:
        return Stall(
            person=i,
            floor=int(self._floor[s][i]),
            x_m=float(self._pos[s][i, 0]),
            y_m=float(self._pos[s][i, 1]),
            start_s=float(self._times[s - w + 1]),
            end_s=float(self._times[s]),
            final_status=PersonStatus(int(status[i])),
            target_kind=TargetKind(int(self._kind[s][i])),
        )
