"""The robots' route features (ours): how long each stair door stays worth taking.

With ``EnvConfig.route_features = "door_deadlines"`` every robot's vector ends with two values per
stair door of the building (in ``Building.stair_doors`` order). First, for every door, the time left
(from now) in which a team standing at that door may take it and still reach an exit ahead of the
fire front, by the
rules the planner's robots plan with (``firescape.sim.routes.latest_starts``: routes priced as
``fire_costs`` prices them, the front advancing from today's flames at ``front_factor`` x the spread
rate cells per second, every cell passed ``safety_s`` ahead of it, a team walking ``walk_mps``, a
flight costing ``stair_m`` at that pace). The value is ``min(1, left / horizon_s)`` while the door
is still worth taking and -1 once it is not (its onward route is cut, or will be before a team gets
through). Then, for every door, its onward route under today's flames alone (``route_costs``, what
the planner's robots price a way out by): ``1 - min(1, metres / route_scale_m)``, -1 where no route is
left, so that a policy can still rank the doors once the front has outrun every team.

Why (ours): the paper's robots learn which stairwell the fire will cut from the flame grid over
many GPU hours; on two cores that lesson is the gap between the learned and the scripted robots
(docs/learning.md). These values are what the planner's robots see of the same flames, so a policy
cloned from them can see why they chose a stairwell.

The routes are repriced when the number of burning cells has changed and ``reprice_every_s`` has
passed since the last pricing (as the planner's robots do); between pricings the deadlines stand and
only the clock moves.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from firescape.building.model import Building, CellType
from firescape.sim.routes import (
    fire_costs,
    fire_walk_m,
    heap_scratch,
    latest_starts,
    route_costs_with,
    stair_partner_flat,
    walking_cost,
)


@dataclass(frozen=True)
class DoorDeadlineSettings:
    """The pricing of the door deadlines: the planner's robots' values (``PlannerSettings``)."""

    fire_margin_m: float = 4.0
    fire_penalty_per_m: float = 3.0
    fire_clearance_m: float = 1.0
    stair_m: float = 15.0
    walk_mps: float = 1.0
    front_factor: float = 1.5
    safety_s: float = 10.0
    reprice_every_s: float = 5.0
    horizon_s: float = 300.0
    route_scale_m: float = 200.0


class DoorDeadlines:
    """The door-deadline block of the robots' vectors for one building (see the module docstring)."""

    def __init__(self, building: Building, settings: DoorDeadlineSettings | None = None) -> None:
        self.settings = settings or DoorDeadlineSettings()
        b = building
        self.building = b
        rows, cols = b.rows, b.cols
        self.doors = len(b.stair_doors)
        self.size = 2 * self.doors
        self._partner = stair_partner_flat(b)
        self._door_partner = np.array(
            [self._partner[(d.floor * rows + d.row) * cols + d.col] for d in b.stair_doors], dtype=np.int64
        )
        self._is_exit = np.zeros(b.cells.shape, dtype=np.bool_)
        self._is_exit[0] = b.cells[0] == CellType.EXIT
        self._exit_flat = np.flatnonzero(self._is_exit).astype(np.int64)
        self._out_m = np.empty(b.cells.shape)
        self._cost = np.empty(b.cells.shape)
        self._fire_m = np.empty(b.cells.shape)
        self._latest = np.empty(b.cells.size)
        self._heap = heap_scratch(b.cells.size)
        self._walk_cost = walking_cost(b)
        self._stair_s = self.settings.stair_m / self.settings.walk_mps
        self.reset(0.0)

    def reset(self, spread_rate_per_s: float) -> None:
        """Forget the last pricing (a new episode, whose fire spreads at ``spread_rate_per_s``)."""
        self._front_mps = spread_rate_per_s * self.building.cell_size_m * self.settings.front_factor
        self._priced_at_s = -np.inf
        self._priced_burning = -1
        self._deadline_s = np.full(self.doors, np.inf)  # episode time; -inf: not worth taking
        self._onward = np.zeros(self.doors)

    def _price(self, burning: np.ndarray, t_s: float) -> None:
        s = self.settings
        b = self.building
        fire_costs(b, burning, s.fire_margin_m, s.fire_penalty_per_m, s.fire_clearance_m, out=self._cost)
        route_costs_with(self._cost, self._partner, self._exit_flat, s.stair_m, self._out_m, *self._heap)
        onward_m = self._out_m.reshape(-1)[self._door_partner]
        near = 1.0 - np.minimum(1.0, onward_m / s.route_scale_m)
        self._onward = np.where(np.isfinite(onward_m), near, -1.0)
        fire_walk_m(b, burning, out=self._fire_m, heap=self._heap, walk_cost=self._walk_cost)
        latest_starts(
            self._cost,
            self._partner,
            self._fire_m,
            b.cell_size_m,
            s.walk_mps,
            self._stair_s,
            self._front_mps,
            s.fire_clearance_m,
            s.safety_s,
            self._is_exit,
            self._latest,
            *self._heap,
        )
        # a team at door d at t0 gets out in time exactly when t0 + stair_s < latest[partner[d]]
        self._deadline_s = t_s + self._latest[self._door_partner] - self._stair_s

    def fill(self, out: np.ndarray, burning: np.ndarray, t_s: float) -> None:
        """Write the block (float32, ``(size,)``) for the fire ``burning`` at episode time ``t_s``."""
        n_burning = int(np.count_nonzero(burning))
        if n_burning != self._priced_burning and t_s - self._priced_at_s >= self.settings.reprice_every_s:
            self._priced_burning, self._priced_at_s = n_burning, t_s
            self._price(burning, t_s)
        left = self._deadline_s - t_s
        out[: self.doors] = np.where(left > 0.0, np.minimum(1.0, left / self.settings.horizon_s), -1.0)
        out[self.doors :] = self._onward
