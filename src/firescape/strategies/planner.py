"""The planner (ours): scripted robots with full knowledge of the map, the people and the fire, a
stronger reference than the paper's Greedy baseline (§V-B-1; :mod:`firescape.strategies.greedy`,
the same robots without the forecast).

Every few seconds (and whenever the fire has grown) the strategy prices every way out of each
robot's floor by the *people's* route to the building's exit (:mod:`firescape.sim.routes`):
walking metres through the building, floors joined by their stairs, closed near flames and charged
extra for every metre that passes close to one. A robot's candidates are the exits (floor 1) and the
stair-down doors of its floor, scored by the team's route from the robot to the door plus the
route onward from it; stair-up doors ("up and over", docs/design.md §1.2) count only when no exit or
stair-down door has a route left. A robot keeps its chosen way out until fire closes it or another
is cheaper by ``switch_margin_m``.

Each robot gathers: it drives to the nearest person on its floor who is not yet in a team and is
either not making for a way out or making for one whose onward route is cut or much worse than the
best from where they stand. With followers already in tow it only fetches people within
``gather_radius_m`` of its route and leads once the team reaches ``team_size_to_lead``, nobody is
near enough, or gathering has taken ``max_gather_s``. It then leads to its chosen way out with the
matching command ("exit", "downstairs", "upstairs") and holds at the landing or exit until its
followers have left for the door (or ``max_hold_s``).

With ``timed_routes`` a way out is also timed against the fire: the team walks from the robot to
the door and on to an exit at ``plan_walk_mps`` while the fire front advances from today's flames
along walking paths at ``fire_front_factor`` times the spread rate; a way whose route the front
would reach less than ``fire_safety_s`` before the team counts as cut (unless every way is), so
robots stop leading teams into a stairwell whose foot the fire is about to close, and re-plan as
the fire grows. With ``timed_fetch`` too, each stair door gets the latest time a team could take
it and still get out, and a person making for a door they would reach (at ``plan_walk_mps``) after
that time is fetched as if their door were cut.

``act(sim, apply=False)`` plans without moving the robots: ``plan_xy`` and ``plan_command`` then hold
what each robot would be told, which the env shows a learner with ``route_features="greedy_plan"``
(the planner's plan; the name predates the planner's).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from enum import Enum

import numpy as np
from numba import njit

from firescape.building.model import CellType
from firescape.sim.routes import (
    fire_costs,
    fire_walk_m,
    heap_scratch,
    latest_starts,
    route_costs,
    route_costs_with,
    stair_partner_flat,
    walking_cost,
)
from firescape.sim.simulation import Simulation
from firescape.sim.state import Command, PersonMode, PersonStatus, TargetKind


class Phase(Enum):
    GATHER = "gather"
    LEAD = "lead"
    HOLD = "hold"


@dataclass
class PlannerSettings:
    """Knobs of the planner's robots (ours)."""

    act_every_ticks: int = 10
    team_size_to_lead: int = 5
    gather_radius_m: float = 12.0  # with followers in tow, fetch only people this far along the route
    max_gather_s: float = 25.0
    max_hold_s: float = 20.0
    arrive_m: float = 1.5
    give_up_s: float = 4.0  # a fetched person who has not joined after this long is skipped ...
    skip_s: float = 20.0  # ... for this long
    up_and_over: bool = True  # with no exit or stair-down route left, lead up a stairwell instead
    fire_margin_cells: int = 2  # people this close to flames are not fetched (the team would follow)
    # route pricing (see firescape.sim.routes)
    fire_margin_m: float = 4.0  # a route within this distance of a flame is charged extra ...
    fire_penalty_per_m: float = 3.0  # ... this many metres for each metre walked there
    fire_clearance_m: float = 1.0  # cells this close to a flame are closed to routes
    stair_m: float = 15.0  # what one flight of stairs costs, in metres of walking
    reprice_every_s: float = 5.0  # routes are repriced when the fire has grown, at most this often
    switch_margin_m: float = 10.0  # a robot changes its way out for one this much cheaper
    bad_target_margin_m: float = 20.0  # a person's door is bad when its onward route costs this
    # much more than the best route from where the person stands (or is cut); -inf: every door is
    # bad, so every explorer not in a team is fetched
    # a way out is scored by the team's route to it plus the route onward from its door to an exit;
    # without price_onward_route by the team's route to it alone (the nearest way out), among the
    # ways whose onward route is open
    price_onward_route: bool = True
    # timing against the fire: a way out counts as cut when the team, walking from the robot to it
    # and on to an exit, would reach some cell of its route less than fire_safety_s before the fire
    timed_routes: bool = True
    plan_walk_mps: float = 1.0  # the team's pace (a lone walker's is 1.34 m/s); a flight is stair_m at it
    fire_front_factor: float = 1.5  # the front's speed, in cells per second per unit of spread rate
    # (a 1-cell-wide path burns at the spread rate; an open front, fed from several sides, faster)
    fire_safety_s: float = 10.0
    # with timed_routes, a person making for a stair door is also fetched when, walking there at
    # plan_walk_mps, they would reach it after the last moment a team could take it and get out
    timed_fetch: bool = True
    plan_horizon_s: float = 600.0  # a door still open for a team leaving it this late never counts as late


@dataclass(frozen=True)
class _WayOut:
    goal: int  # flat (row*cols+col) main-area cell the robot drives to
    door: int  # flat (floor*rows*cols+...) cell whose onward route prices it
    command: Command
    up: bool  # a stair-up door: used only when nothing else has a route


class PlannerStrategy:
    """Scripted robots that fetch people and lead them out by the safest route."""

    name = "planner"
    robots_present = True

    def __init__(self, settings: PlannerSettings | None = None) -> None:
        self.settings = settings or PlannerSettings()
        self._building_id: int | None = None

    # ------------------------------------------------------------------ set-up
    def reset(self, sim: Simulation) -> None:
        b = sim.building
        if self._building_id != id(b):
            self._prepare(sim)
            self._building_id = id(b)
        n = sim.n_robots
        self._phase = [Phase.GATHER] * n
        self._since = [0.0] * n
        self._next_act_tick = 0  # the robots act at the first call, then every act_every_ticks ticks
        self._skip_until = np.zeros(sim.n_people)
        self._reached_at: list[float | None] = [None] * n
        self._chasing = [-1] * n
        self._chosen: list[_WayOut | None] = [None] * n
        self._priced_at = -np.inf
        self._priced_burning = -1
        self._out_m = np.full((b.n_floors, b.rows, b.cols), np.inf)
        self._cost = np.full((b.n_floors, b.rows, b.cols), np.inf)
        self._door_open_m = np.full(self._out_m.size, np.inf)  # 0 where the route onward is open
        self._robot_m = np.full((1, b.rows, b.cols), np.inf)
        self._robot_cost = np.empty((1, b.rows, b.cols))
        self._near_cache: list[tuple[int, np.ndarray] | None] = [None] * n
        self._fire_m = np.full((b.n_floors, b.rows, b.cols), np.inf)
        self._heap = heap_scratch(self._cost.size)
        self._floor_heap = heap_scratch(b.rows * b.cols)
        self._door_last_s = np.full(len(self._door_flat), np.inf)
        self._latest_start_s = np.full(self._cost.size, np.inf)
        self._stair_s = self.settings.stair_m / self.settings.plan_walk_mps  # a flight at the team's pace
        self.plan_xy = np.array(sim.robot_target, dtype=np.float64).reshape(n, 2)
        self.plan_command = np.array([int(c) for c in sim.robot_command], dtype=np.int64).reshape(n)
        self._apply = True
        self._no_deadline = np.full(len(self._door_flat), np.inf)
        level = sim.fire.level
        rate = level.spread_rate_per_s if level is not None else sim.config.spread_rate_per_s
        self._front_mps = rate * b.cell_size_m * self.settings.fire_front_factor

    def _prepare(self, sim: Simulation) -> None:
        b = sim.building
        rows, cols = b.rows, b.cols
        self._nearest_main = [self._nearest_main_cells(b, f) for f in range(b.n_floors)]
        self._partner = stair_partner_flat(b)
        self._no_partner = np.full(rows * cols, -1, dtype=np.int64)
        self._walk_cost = walking_cost(b)
        exits = np.argwhere(b.cells[0] == CellType.EXIT)
        self._exit_flat = np.array([r * cols + c for r, c in exits], dtype=np.int64)
        self._is_exit = np.zeros(b.cells.shape, dtype=np.bool_)
        self._is_exit[0] = b.cells[0] == CellType.EXIT
        self._door_flat, self._door_walk_m, self._door_index = self._door_fields(b)
        self._ways: list[list[_WayOut]] = []
        for f in range(b.n_floors):
            ways: list[_WayOut] = []
            if f == 0:
                seen: set[int] = set()
                for r, c in exits:
                    k = int(self._nearest_main[0][r, c])
                    if k >= 0 and k not in seen:
                        seen.add(k)
                        ways.append(_WayOut(k, int(r * cols + c), Command.EXIT, False))
            for d in b.stair_doors:
                cell = b.stairwells[d.stairwell].interior_cells[f]
                if d.floor != f or cell is None:
                    continue
                goal = cell[0] * cols + cell[1]
                door = (f * rows + d.row) * cols + d.col
                if d.kind == CellType.STAIR_DOWN and f > 0:
                    ways.append(_WayOut(goal, door, Command.DOWNSTAIRS, False))
                elif d.kind == CellType.STAIR_UP and self.settings.up_and_over:
                    ways.append(_WayOut(goal, door, Command.UPSTAIRS, True))
            self._ways.append(ways)
        self._way_arrays = [
            (
                np.array([w.goal for w in ways], dtype=np.int64),
                np.array([w.door for w in ways], dtype=np.int64),
                np.array([w.up for w in ways], dtype=np.bool_),
            )
            for ways in self._ways
        ]

    @staticmethod
    def _door_fields(b) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The stair doors' flat cells, the walking metres (no fire) from every cell of a door's
        floor to it, and for every cell the index of the door there (-1 elsewhere)."""
        rows, cols = b.rows, b.cols
        flat = np.array([(d.floor * rows + d.row) * cols + d.col for d in b.stair_doors], dtype=np.int64)
        walk_m = np.full((len(flat), rows, cols), np.inf)
        index = np.full(b.cells.shape, -1, dtype=np.int64)
        no_partner = np.full(rows * cols, -1, dtype=np.int64)
        out = np.empty((1, rows, cols))
        for k, d in enumerate(b.stair_doors):
            cost = np.where(b.cells[d.floor] != CellType.WALL, float(b.cell_size_m), np.inf)[None]
            cost[0, d.row, d.col] = float(b.cell_size_m)
            route_costs(cost, no_partner, np.array([d.row * cols + d.col], dtype=np.int64), 0.0, out)
            walk_m[k] = out[0]
            index[d.floor, d.row, d.col] = k
        return flat, walk_m, index

    @staticmethod
    def _nearest_main_cells(b, f: int) -> np.ndarray:
        """For every walkable cell, the flat index of the closest main-area cell by walking (-1 if none)."""
        walk = b.cells[f] != CellType.WALL
        main = b.main_area[f]
        out = np.full((b.rows, b.cols), -1, dtype=np.int64)
        queue: deque[tuple[int, int]] = deque()
        for r, c in zip(*np.nonzero(main), strict=True):
            out[r, c] = r * b.cols + c
            queue.append((int(r), int(c)))
        while queue:
            r, c = queue.popleft()
            for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                rr, cc = r + dr, c + dc
                if 0 <= rr < b.rows and 0 <= cc < b.cols and walk[rr, cc] and out[rr, cc] < 0:
                    out[rr, cc] = out[r, c]
                    queue.append((rr, cc))
        return out

    # ------------------------------------------------------------------ routes
    def _price(self, sim: Simulation) -> None:
        """Reprice the people's routes to the exit when the fire has grown (at most every
        ``reprice_every_s``)."""
        s = self.settings
        burning = int(np.count_nonzero(sim.burning))
        if burning == self._priced_burning or sim.t_s - self._priced_at < s.reprice_every_s:
            return
        self._priced_burning, self._priced_at = burning, sim.t_s
        fire_costs(
            sim.building,
            sim.burning,
            s.fire_margin_m,
            s.fire_penalty_per_m,
            s.fire_clearance_m,
            out=self._cost,
        )
        route_costs_with(self._cost, self._partner, self._exit_flat, s.stair_m, self._out_m, *self._heap)
        if not s.price_onward_route:
            self._door_open_m = np.where(np.isfinite(self._out_m), 0.0, np.inf).reshape(-1)
        if s.timed_routes:
            fire_walk_m(
                sim.building, sim.burning, out=self._fire_m, heap=self._heap, walk_cost=self._walk_cost
            )
            latest_starts(
                self._cost,
                self._partner,
                self._fire_m,
                sim.building.cell_size_m,
                s.plan_walk_mps,
                self._stair_s,
                self._front_mps,
                s.fire_clearance_m,
                s.fire_safety_s,
                self._is_exit,
                self._latest_start_s,
                *self._heap,
            )
            if s.timed_fetch:
                self._door_deadlines(sim.t_s)

    def _door_deadlines(self, now_s: float) -> None:
        """For every stair door, the latest episode time (seconds, to about a second) a team
        could take it and still reach an exit ahead of the fire: -inf when it is cut already,
        inf when it is open past ``plan_horizon_s`` from now."""
        s = self.settings
        for k, door in enumerate(self._door_flat):

            def in_time(t0_s: float, door: int = int(door)) -> bool:
                return self._reaches_in_time(door, t0_s)

            if not in_time(0.0):
                self._door_last_s[k] = -np.inf
                continue
            if in_time(s.plan_horizon_s):
                self._door_last_s[k] = np.inf
                continue
            lo, hi = 0.0, s.plan_horizon_s  # open at lo, cut at hi
            while hi - lo > 1.0:
                mid = 0.5 * (lo + hi)
                if in_time(mid):
                    lo = mid
                else:
                    hi = mid
            self._door_last_s[k] = now_s + lo

    def _reaches_in_time(self, door: int, t0_s: float) -> bool:
        """Whether a team at stair door or exit ``door`` (flat cell) at ``t0_s`` (seconds, on the clock
        of the fire front priced last) reaches an exit ahead of the front: the answer of
        ``timed_arrival_s``, read off the latest starts ``latest_starts`` found for every cell."""
        return bool(
            _team_in_time(
                door, t0_s, self._is_exit.reshape(-1), self._partner, self._stair_s, self._latest_start_s
            )
        )

    def _robot_field(self, sim: Simulation, robot: int) -> np.ndarray:
        """The team's walking cost (metres) from the robot to every main-area cell of its floor."""
        b = sim.building
        cs = b.cell_size_m
        near = cs * (1.0 + self.settings.fire_penalty_per_m)  # it may pass flames' clearance, at a price
        x, y = sim.robot_pos[robot]
        r0, c0 = min(b.rows - 1, int(y / cs)), min(b.cols - 1, int(x / cs))
        _robot_field_from(
            b.main_area[robot],
            sim.burning[robot],
            self._cost[robot],
            near,
            r0 * b.cols + c0,
            cs,
            self._no_partner,
            self._robot_cost,
            self._robot_m,
            *self._floor_heap,
        )
        return self._robot_m[0]

    def _way_out(self, robot: int, field: np.ndarray) -> _WayOut | None:
        """The robot's way out: its current one while it stays open and nearly the cheapest.
        With ``timed_routes``, ways the fire would cut ahead of the team count only when no other
        way is left."""
        goals, doors, ups = self._way_arrays[robot]
        current = self._chosen[robot]
        current_k = self._ways[robot].index(current) if current is not None else -1
        best_k, best_m, current_m = _best_way(
            field,
            self._out_m.reshape(-1) if self.settings.price_onward_route else self._door_open_m,
            goals,
            doors,
            ups,
            current_k,
            self.settings.timed_routes,
            self.settings.plan_walk_mps,
            self._is_exit.reshape(-1),
            self._partner,
            self._stair_s,
            self._latest_start_s,
        )
        best = self._ways[robot][best_k] if best_k >= 0 else None
        open_m = np.isfinite(current_m)  # an up door is priced only when it competes (else inf)
        if current is not None and open_m and current_m <= best_m + self.settings.switch_margin_m:
            return current
        self._chosen[robot] = best
        return best

    def way_targets(self, sim: Simulation, robot: int) -> list[tuple[float, float, int]]:
        """Every way out of the robot's floor as (x_m, y_m, command): where a robot leading there
        drives to and what it tells its team (exits, stair-down and, with ``up_and_over``, stair-up doors)."""
        return [(*_cell_centre(sim, way.goal), int(way.command)) for way in self._ways[robot]]

    # ------------------------------------------------------------------ acting
    def act(self, sim: Simulation, *, apply: bool = True) -> None:
        """Plan (every ``act_every_ticks`` ticks) and, with ``apply``, send the robots their targets and
        commands; the plan stays in ``plan_xy`` / ``plan_command`` either way."""
        if sim.tick < self._next_act_tick:
            return
        self._next_act_tick = sim.tick + self.settings.act_every_ticks
        self._apply = apply
        self._price(sim)
        self._teams = sim.team_sizes()
        for robot in range(sim.n_robots):
            if sim.robot_alive[robot]:
                self._act_robot(sim, robot)

    def ticks_to_next_act(self, sim: Simulation) -> int:
        """Ticks the simulation may run after ``act`` before the robots act again (``act_every_ticks``
        after they last acted), so that a runner can advance them in one compiled call."""
        return max(1, self._next_act_tick - sim.tick)

    def _act_robot(self, sim: Simulation, robot: int) -> None:
        b, s = sim.building, self.settings
        cs = b.cell_size_m
        x, y = sim.robot_pos[robot]
        field = self._robot_field(sim, robot)
        way = self._way_out(robot, field)
        command = way.command if way is not None else (Command.EXIT if robot == 0 else Command.DOWNSTAIRS)
        team = int(self._teams[robot])
        phase = self._phase[robot]
        elapsed = sim.t_s - self._since[robot]

        if phase == Phase.GATHER:
            radius = np.inf if team == 0 else s.gather_radius_m
            person, person_cell = self._nearest_to_fetch(sim, robot, field, radius)
            gathered = elapsed > s.max_gather_s or person_cell is None
            if team >= s.team_size_to_lead or (team > 0 and gathered):
                phase = self._switch(robot, Phase.LEAD, sim)
            elif person_cell is not None:
                self._chase(sim, robot, person, person_cell, command)
                return
            else:
                phase = self._switch(robot, Phase.LEAD, sim)
        if way is None:
            return
        gr, gc = divmod(way.goal, b.cols)
        at_goal = np.hypot((gc + 0.5) * cs - x, (gr + 0.5) * cs - y) <= s.arrive_m
        if phase == Phase.LEAD:
            self._go(sim, robot, way.goal, command)
            if at_goal:
                self._switch(robot, Phase.HOLD, sim)
            return
        if phase == Phase.HOLD:
            if team == 0 or elapsed > s.max_hold_s:
                self._switch(robot, Phase.GATHER, sim)
            else:
                self._go(sim, robot, way.goal, command)
                if not at_goal:  # the way out changed under the team: lead it to the new one
                    self._switch(robot, Phase.LEAD, sim)

    def _chase(self, sim: Simulation, robot: int, person: int, cell: int, command: Command) -> None:
        """Drive towards a person; one who does not join within a while is skipped for a while."""
        b, s = sim.building, self.settings
        if person != self._chasing[robot]:
            self._chasing[robot] = person
            self._reached_at[robot] = None
        r, c = divmod(cell, b.cols)
        x, y = sim.robot_pos[robot]
        near = np.hypot((c + 0.5) * b.cell_size_m - x, (r + 0.5) * b.cell_size_m - y) <= s.arrive_m
        if near and self._reached_at[robot] is None:
            self._reached_at[robot] = sim.t_s
        if self._reached_at[robot] is not None and sim.t_s - self._reached_at[robot] > s.give_up_s:
            self._skip_until[person] = sim.t_s + s.skip_s
            self._chasing[robot] = -1
        self._go(sim, robot, cell, command)

    def _switch(self, robot: int, phase: Phase, sim: Simulation) -> Phase:
        self._phase[robot] = phase
        self._since[robot] = sim.t_s
        return phase

    def _go(self, sim: Simulation, robot: int, cell: int, command: Command) -> None:
        x_m, y_m = _cell_centre(sim, cell)
        self.plan_xy[robot] = (x_m, y_m)
        self.plan_command[robot] = int(command)
        if self._apply:
            sim.set_robot_target(robot, x_m, y_m)
            sim.set_robot_command(robot, command)

    def _near_fire(self, sim: Simulation, robot: int) -> np.ndarray:
        """Cells within ``fire_margin_cells`` of a flame on the robot's floor: no fetching there (kept
        while the floor's flames are the same: flames never go out, so the same count is the same set)."""
        count = int(np.count_nonzero(sim.burning[robot]))
        cached = self._near_cache[robot]
        if cached is not None and cached[0] == count:
            return cached[1]
        near = self._grown(sim.burning[robot])
        self._near_cache[robot] = (count, near)
        return near

    def _grown(self, burning_f: np.ndarray) -> np.ndarray:
        """``burning_f`` grown by ``fire_margin_cells`` cells (4-neighbour steps)."""
        return _grow(np.ascontiguousarray(burning_f), self.settings.fire_margin_cells)

    def _nearest_to_fetch(
        self, sim: Simulation, robot: int, field: np.ndarray, radius_m: float
    ) -> tuple[int, int | None]:
        """The person to fetch on the robot's floor nearest by the robot's route (within
        ``radius_m``), and the main-area cell to drive to for them (-1, None if there is none)."""
        s = self.settings
        door_last_s = self._door_last_s if s.timed_routes and s.timed_fetch else self._no_deadline
        person, cell = _pick_person(
            sim.people_status,
            sim.people_floor,
            sim.people_mode,
            sim.people_target_kind,
            sim.people_pos,
            sim.people_target,
            self._skip_until,
            sim.t_s,
            robot,
            sim.building.cell_size_m,
            self._nearest_main[robot],
            field,
            self._near_fire(sim, robot),
            self._out_m,
            self.settings.bad_target_margin_m,
            radius_m,
            self._door_index,
            self._door_walk_m,
            door_last_s,
            self.settings.plan_walk_mps,
        )
        return (int(person), int(cell)) if person >= 0 else (-1, None)


def _cell_centre(sim: Simulation, cell: int) -> tuple[float, float]:
    """The centre (x_m, y_m) of a floor's flat (row * cols + col) cell."""
    cs = sim.building.cell_size_m
    r, c = divmod(int(cell), sim.building.cols)
    return (c + 0.5) * cs, (r + 0.5) * cs


@njit(cache=True)
def _robot_field_from(main_f, burning_f, cost_f, near_m, start, cs, no_partner, cost, out, keys, nodes):
    """The robot's walking costs from flat cell ``start`` of its floor into ``out`` (1, rows, cols):
    its step costs (``cost``) are the people's capped at ``near_m`` (it may pass flames' clearance,
    at a price) on main-area cells that are not burning, inf elsewhere, and ``cs`` where it stands."""
    rows, cols = main_f.shape
    step = cost[0]
    for r in range(rows):
        for c in range(cols):
            step[r, c] = min(cost_f[r, c], near_m) if main_f[r, c] and not burning_f[r, c] else np.inf
    r0, c0 = start // cols, start % cols
    if not np.isfinite(step[r0, c0]):
        step[r0, c0] = cs
    route_costs_with(cost, no_partner, np.array([start], dtype=np.int64), 0.0, out, keys, nodes)


@njit(cache=True)
def _pick_person(
    status,
    floor,
    mode,
    target_kind,
    pos,
    target,
    skip_until,
    t_s,
    robot,
    cs,
    nearest_main,
    field,
    near_fire,
    out_m,
    bad_margin_m,
    radius_m,
    door_index,
    door_walk_m,
    door_last_s,
    walk_mps,
):
    rows, cols = field.shape
    best, best_cell, best_d = -1, -1, np.inf
    for i in range(status.shape[0]):
        if status[i] != PersonStatus.ACTIVE or floor[i] != robot or mode[i] != PersonMode.EXPLORER:
            continue
        if skip_until[i] > t_s:
            continue
        r = min(rows - 1, max(0, int(pos[i, 1] / cs)))
        c = min(cols - 1, max(0, int(pos[i, 0] / cs)))
        if near_fire[r, c]:
            continue
        tk = target_kind[i]
        if tk == TargetKind.EXIT or tk == TargetKind.STAIR_DOWN or tk == TargetKind.STAIR_UP:
            tr = min(rows - 1, max(0, int(target[i, 1] / cs)))
            tc = min(cols - 1, max(0, int(target[i, 0] / cs)))
            onward = out_m[robot, tr, tc]
            here = out_m[robot, r, c]
            k = door_index[robot, tr, tc]
            late = k >= 0 and t_s + door_walk_m[k, r, c] / walk_mps > door_last_s[k]
            if not late and onward < np.inf and onward <= here + bad_margin_m:
                continue  # already making for a good way out, in time
        k = nearest_main[r, c]
        if k < 0:
            continue
        d = field[k // cols, k % cols]
        if d <= radius_m and d < best_d:
            best, best_cell, best_d = i, k, d
    return best, best_cell


@njit(cache=True)
def _grow(burning_f, margin_cells):
    """``burning_f`` (rows, cols) grown by ``margin_cells`` 4-neighbour steps (a new array)."""
    rows, cols = burning_f.shape
    near = burning_f.copy()
    if not near.any():
        return near
    grown = np.empty_like(near)
    for _ in range(margin_cells):
        for r in range(rows):
            for c in range(cols):
                g = near[r, c]
                if not g:
                    g = (
                        (r > 0 and near[r - 1, c])
                        or (r < rows - 1 and near[r + 1, c])
                        or (c > 0 and near[r, c - 1])
                        or (c < cols - 1 and near[r, c + 1])
                    )
                grown[r, c] = g
        near, grown = grown, near
    return near


@njit(cache=True)
def _best_way(
    field, out_m, goals, doors, ups, current, timed, walk_mps, is_exit, partner, stair_s, latest_start_s
):
    """The cheapest way (index into the floor's ways, -1 if none) by the team's route from the robot
    (``field`` metres) plus what its door adds (``out_m``: the route onward, or 0 / inf); stair-up
    ways only when no other has a route; with ``timed``, ways the fire would cut ahead of the team
    only when no way is in time. Returns (best, its metres, the metres of way ``current`` in the
    round that chose)."""
    cols = field.shape[1]
    best, best_m, current_m = -1, np.inf, np.inf
    for check_time in (True, False):
        if check_time and not timed:
            continue
        best = -1
        best_m = np.inf
        current_m = np.inf
        for up in (False, True):
            for k in range(goals.shape[0]):
                if ups[k] != up:
                    continue
                goal = goals[k]
                m = field[goal // cols, goal % cols] + out_m[doors[k]]
                if check_time and np.isfinite(m):  # the walk to the goal is finite too
                    t0_s = field[goal // cols, goal % cols] / walk_mps
                    if not _team_in_time(doors[k], t0_s, is_exit, partner, stair_s, latest_start_s):
                        m = np.inf
                if k == current:
                    current_m = m
                if m < best_m:
                    best, best_m = k, m
            if best >= 0:
                break
        if best >= 0:
            break
    return best, best_m, current_m


@njit(cache=True)
def _team_in_time(door, t0_s, is_exit, partner, stair_s, latest_start_s):
    """Whether a team at stair door or exit ``door`` (flat cell) at ``t0_s`` reaches an exit ahead of
    the fire front, read off ``latest_starts``' latest start of every cell (``latest_start_s``)."""
    if is_exit[door]:
        return True
    q = partner[door]
    if q >= 0:
        return t0_s + stair_s < latest_start_s[q]
    return t0_s < latest_start_s[door]
