"""The Greedy baseline (§V-B-1): scripted robots with full knowledge of the map and the people.

Each robot gathers: it drives to the nearest person on its floor who is not yet in a team (to the
robot's main-area cell nearest that person). Once its team is big enough, gathering has gone on
long enough, or nobody is left to fetch, it leads: it drives by the shortest fire-free route to
the nearest stairwell with a stair-down door (floors above the first) or to the exit (first floor),
commanding "downstairs" or "exit", and waits there while its followers leave for the door. If fire
has cut every exit off, the first-floor robot leads to a stairwell instead and commands "upstairs".
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from enum import Enum

import numpy as np
from numba import njit

from firescape.building.model import CellType
from firescape.sim.kernels import bfs_field
from firescape.sim.simulation import Simulation
from firescape.sim.state import Command, PersonMode, PersonStatus, TargetKind


class Phase(Enum):
    GATHER = "gather"
    LEAD = "lead"
    HOLD = "hold"


@dataclass
class GreedySettings:
    """Knobs of the scripted robots (ours)."""

    act_every_ticks: int = 10
    team_size_to_lead: int = 3
    max_gather_s: float = 20.0
    max_hold_s: float = 8.0
    arrive_m: float = 1.5
    give_up_s: float = 4.0  # a fetched person who has not joined after this long is skipped ...
    skip_s: float = 20.0  # ... for this long
    up_and_over: bool = True  # with every exit cut off, the first-floor robot leads upstairs
    fire_margin_cells: int = 2  # people this close to flames are not fetched (the team would follow)


class GreedyStrategy:
    """Scripted robots that fetch people and lead them out."""

    name = "greedy"
    robots_present = True

    def __init__(self, settings: GreedySettings | None = None) -> None:
        self.settings = settings or GreedySettings()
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
        self._tick = 0
        self._skip_until = np.zeros(sim.n_people)
        self._reached_at: list[float | None] = [None] * n
        self._chasing = [-1] * n
        self._field = np.full((b.rows, b.cols), -1, dtype=np.int32)

    def _prepare(self, sim: Simulation) -> None:
        b = sim.building
        self._nearest_main = [self._nearest_main_cells(b, f) for f in range(b.n_floors)]
        self._goals_down: list[list[int]] = []
        self._goals_up: list[list[int]] = []
        self._goal_well: dict[tuple[int, int], int] = {}
        for f in range(b.n_floors):
            down, up = [], []
            for w, well in enumerate(b.stairwells):
                cell = well.interior_cells[f]
                if cell is None:
                    continue
                kinds = {d.kind for d in b.stair_doors if d.floor == f and d.stairwell == w}
                k = cell[0] * b.cols + cell[1]
                if CellType.STAIR_DOWN in kinds:
                    down.append(k)
                    self._goal_well[(f, k)] = w
                if CellType.STAIR_UP in kinds:
                    up.append(k)
            if f == 0:
                exits = []
                for r, c in zip(*np.nonzero(b.cells[0] == CellType.EXIT), strict=True):
                    k = self._nearest_main[0][r, c]
                    if k >= 0:
                        exits.append(int(k))
                down = sorted(set(exits))
            self._goals_down.append(down)
            self._goals_up.append(up)
        exits = np.argwhere(b.cells[0] == CellType.EXIT)
        self._exit_cell = (int(exits[0][0]), int(exits[0][1])) if len(exits) else None
        self._ground_field = np.full((b.rows, b.cols), -1, dtype=np.int32)

    def _wells_leading_out(self, sim: Simulation) -> np.ndarray:
        """Which stairwells' ground-floor landings still have a fire-free walk to an exit."""
        b = sim.building
        out = np.zeros(len(b.stairwells), dtype=bool)
        if self._exit_cell is None:
            return out
        passable = (b.cells[0] != CellType.WALL) & ~sim.burning[0]
        bfs_field(passable, self._exit_cell[0], self._exit_cell[1], self._ground_field)
        for w, well in enumerate(b.stairwells):
            cell = well.interior_cells[0]
            out[w] = cell is not None and self._ground_field[cell] >= 0
        return out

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

    # ------------------------------------------------------------------ acting
    def act(self, sim: Simulation) -> None:
        self._tick += 1
        if (self._tick - 1) % self.settings.act_every_ticks:
            return
        self._teams = sim.team_sizes()
        self._leads_out = self._wells_leading_out(sim)
        for robot in range(sim.n_robots):
            if sim.robot_alive[robot]:
                self._act_robot(sim, robot)

    def _act_robot(self, sim: Simulation, robot: int) -> None:
        b, s = sim.building, self.settings
        cs = b.cell_size_m
        x, y = sim.robot_pos[robot]
        passable = b.main_area[robot] & ~sim.burning[robot]
        r0, c0 = min(b.rows - 1, int(y / cs)), min(b.cols - 1, int(x / cs))
        passable = passable.copy()
        passable[r0, c0] = True
        bfs_field(passable, r0, c0, self._field)
        team = int(self._teams[robot])
        phase = self._phase[robot]
        elapsed = sim.t_s - self._since[robot]

        if phase == Phase.GATHER:
            person, person_cell = self._nearest_unteamed(sim, robot)
            if team >= s.team_size_to_lead or (
                team > 0 and (elapsed > s.max_gather_s or person_cell is None)
            ):
                phase = self._switch(robot, Phase.LEAD, sim)
            elif person_cell is not None:
                self._chase(sim, robot, person, person_cell)
                return
            else:
                phase = self._switch(robot, Phase.LEAD, sim)
        if phase == Phase.LEAD:
            command, goal = self._lead_command(sim, robot)
            if goal is None:
                return
            self._go(sim, robot, goal, command)
            gr, gc = divmod(goal, b.cols)
            if np.hypot((gc + 0.5) * cs - x, (gr + 0.5) * cs - y) <= s.arrive_m:
                self._switch(robot, Phase.HOLD, sim)
            return
        if phase == Phase.HOLD and (team == 0 or elapsed > s.max_hold_s):
            self._switch(robot, Phase.GATHER, sim)

    def _chase(self, sim: Simulation, robot: int, person: int, cell: int) -> None:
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
        self._go(sim, robot, cell, self._lead_command(sim, robot)[0])

    def _switch(self, robot: int, phase: Phase, sim: Simulation) -> Phase:
        self._phase[robot] = phase
        self._since[robot] = sim.t_s
        return phase

    def _go(self, sim: Simulation, robot: int, cell: int, command: Command) -> None:
        cs = sim.building.cell_size_m
        r, c = divmod(int(cell), sim.building.cols)
        sim.set_robot_target(robot, (c + 0.5) * cs, (r + 0.5) * cs)
        sim.set_robot_command(robot, command)

    def _lead_command(self, sim: Simulation, robot: int) -> tuple[Command, int | None]:
        goals = self._goals_down[robot]
        if robot > 0:
            # full knowledge: prefer stairs that come down where the way to the exit is clear
            good = [k for k in goals if self._leads_out[self._goal_well[(robot, k)]]]
            goals = good or goals
        goal = self._closest(goals)
        if goal is not None:
            return (Command.EXIT if robot == 0 else Command.DOWNSTAIRS), goal
        goal = self._closest(self._goals_up[robot]) if robot == 0 and self.settings.up_and_over else None
        if goal is not None:
            return Command.UPSTAIRS, goal
        return (Command.EXIT if robot == 0 else Command.DOWNSTAIRS), None

    def _closest(self, cells: list[int]) -> int | None:
        best, best_d = None, None
        cols = self._field.shape[1]
        for k in cells:
            d = self._field[k // cols, k % cols]
            if d >= 0 and (best_d is None or d < best_d):
                best, best_d = k, d
        return best

    def _near_fire(self, sim: Simulation, robot: int) -> np.ndarray:
        """Cells within ``fire_margin_cells`` of a flame on the robot's floor: no fetching there."""
        near = sim.burning[robot].copy()
        if not near.any():
            return near
        for _ in range(self.settings.fire_margin_cells):
            grown = near.copy()
            grown[1:, :] |= near[:-1, :]
            grown[:-1, :] |= near[1:, :]
            grown[:, 1:] |= near[:, :-1]
            grown[:, :-1] |= near[:, 1:]
            near = grown
        return near

    def _nearest_unteamed(self, sim: Simulation, robot: int) -> tuple[int, int | None]:
        """The unteamed person on the robot's floor nearest by the robot's route, and the main-area
        cell to drive to for them (-1, None if there is none to fetch)."""
        person, cell = _pick_person(
            sim.people_status,
            sim.people_floor,
            sim.people_mode,
            sim.people_target_kind,
            sim.people_pos,
            self._skip_until,
            sim.t_s,
            robot,
            sim.building.cell_size_m,
            self._nearest_main[robot],
            self._field,
            self._near_fire(sim, robot),
        )
        return (int(person), int(cell)) if person >= 0 else (-1, None)


@njit(cache=True)
def _pick_person(
    status, floor, mode, target_kind, pos, skip_until, t_s, robot, cs, nearest_main, field, near_fire
):
    rows, cols = field.shape
    best, best_cell, best_d = -1, -1, np.iinfo(np.int32).max
    for i in range(status.shape[0]):
        if status[i] != PersonStatus.ACTIVE or floor[i] != robot or mode[i] != PersonMode.EXPLORER:
            continue
        if skip_until[i] > t_s:
            continue
        tk = target_kind[i]
        if tk == TargetKind.EXIT or (robot > 0 and tk == TargetKind.STAIR_DOWN):
            continue  # already making for a way out
        r = min(rows - 1, max(0, int(pos[i, 1] / cs)))
        c = min(cols - 1, max(0, int(pos[i, 0] / cs)))
        if near_fire[r, c]:
            continue
        k = nearest_main[r, c]
        if k < 0:
            continue
        d = field[k // cols, k % cols]
        if 0 <= d < best_d:
            best, best_cell, best_d = i, k, d
    return best, best_cell
