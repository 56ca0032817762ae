"""``Simulation``: the world of docs/design.md §1 advanced one tick at a time, with no RL attached.

State lives in arrays (one entry per person, robot or cell); each tick runs the compiled kernels of
``firescape.sim.kernels``. Robots are driven from outside through ``set_robot_target`` and
``set_robot_command`` (a scripted strategy or the env); fire follows a ``FireScenario`` or, in
``FireMode.EXTERNAL``, ``place_fire`` calls whenever ``fire_due`` is true. ``advance`` runs the
ticks a ``step()`` loop would pass without looking in one compiled call (same results).
"""

from __future__ import annotations

import copy
import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from firescape.building.model import Building, CellType
from firescape.sim import kernels as K
from firescape.sim.config import SimConfig
from firescape.sim.fire import (
    FireMode,
    FireScenario,
    FireSource,
    PlacementOutcome,
    check_level_fits,
    difficulty,
    snap_to_cell_centre,
)
from firescape.sim.start import check_start_positions
from firescape.sim.state import Command, PersonEvent, PersonStatus


@dataclass(frozen=True)
class Placement:
    """One fire-source request and what came of it (floor 0-based, position as snapped)."""

    floor: int
    x_m: float
    y_m: float
    outcome: PlacementOutcome
    requested: tuple[int, float, float]


@dataclass(frozen=True)
class TickEvents:
    """What happened during the last tick (indices of people and robots)."""

    evacuated: np.ndarray
    died_smoke: np.ndarray
    died_fire: np.ndarray
    navigated: list[tuple[int, int]]  # (person, robot): a follower reached the door its robot named
    arrived_by_stairs: np.ndarray
    robot_reached_target: np.ndarray
    robot_encountered_fire: np.ndarray
    robot_destroyed: np.ndarray
    placements: list[Placement]


@dataclass(frozen=True)
class EventTally:
    """Where ``Simulation.advance`` adds each tick's event rewards (``kernels.tally_events``).

    ``weights``: float64 (``kernels.TW_SIZE``,), the reward weights by ``kernels.TW_*`` index;
    ``pending``: float64 (n_robots + 1, 2), each robot's (group, individual) and, last, the fire
    agent's; ``live``: bool (n_robots + 1,), which of them are still in the episode;
    ``group_total``: float64 (1,), the sum of the group reward; ``group_only``: credit the group
    terms alone. The arrays are updated in place.
    """

    weights: np.ndarray
    pending: np.ndarray
    live: np.ndarray
    group_total: np.ndarray
    group_only: bool = False


# The metrics of docs/design.md §5 of one episode, in the order of the results columns: the one list of their
# names (the env's infos add group_return; the runner's CSV adds seed, strategy, level and the inputs).
EPISODE_METRICS: tuple[str, ...] = (
    "smoke_deaths",
    "fire_deaths",
    "survival_rate",
    "evacuation_time_s",
    "remaining_health",
    "global_health",
    "duration_s",
    "spread_fires",
    "difficulty",
    "spread_at_120_s",
    "difficulty_h_120",
    "evacuated",
    "population",
)


@dataclass(frozen=True)
class EpisodeResult:
    """The metrics of docs/design.md §5 for one finished (or stopped) episode."""

    population: int
    evacuated: int
    smoke_deaths: int
    fire_deaths: int
    survival_rate: float
    evacuation_time_s: float  # mean over the evacuated (NaN if none)
    remaining_health: float  # mean health of the evacuated (NaN if none)
    global_health: float  # mean health of everyone, the dead counting 0
    duration_s: float
    spread_fires: int
    difficulty: float
    spread_at_120_s: int = 0  # C of the fire alone at DIFFICULTY_HORIZON_S (see fire_alone_spread)
    difficulty_h_120: float = 0.0  # eq. 11 with that C: a property of the fire, not of the strategy
    source_floors: tuple[int, ...] = field(default=())
    invalid_placements: int = 0

    def as_row(self) -> dict[str, float | int]:
        """The metrics named by :data:`EPISODE_METRICS`, in that order."""
        return {name: getattr(self, name) for name in EPISODE_METRICS}


# The fixed horizon of the fire-alone difficulty (ours): eq. 11's C counts spread until the episode
# ends, so a strategy that empties the building sooner lowers its own h; C at this horizon does not.
DIFFICULTY_HORIZON_S = 120.0
# The stream tag of a level's spread drawn per episode (``Level.spread == "drawn"``).
SPREAD_DRAW_TAG = 0x5D2A


def fire_alone_spread(
    cells: np.ndarray,
    sources: list[tuple[float, int, float, float]],
    fire_seed: int,
    p_ignite: float,
    dt_s: float,
    horizon_s: float = DIFFICULTY_HORIZON_S,
    cell_size_m: float = 1.0,
) -> int:
    """The spread fire count C after ``horizon_s`` of the fire alone, in the empty building.

    ``sources``: (time_s, floor 0-based, x_m, y_m). Fire does not depend on people, so this plays
    the episode's fire tick for tick as ``Simulation`` does (sources placed before the tick they
    are due at, the same counter RNG keyed by ``fire_seed`` and tick): a source whose cell is not
    FLOOR or already burns makes no fire (the simulation would relocate it at random).
    """
    n_floors, rows, cols = cells.shape
    burning = np.zeros(cells.shape, dtype=np.bool_)
    new_burning = np.zeros_like(burning)
    floor_on_fire = np.zeros(n_floors, dtype=np.bool_)
    exposure = np.zeros(cells.shape, dtype=np.int8)
    spread = np.zeros(n_floors, dtype=np.int64)
    pending = sorted(sources, key=lambda s: s[0])
    n_ticks = int(round(horizon_s / dt_s))
    for tick in range(n_ticks):
        t_s = tick * dt_s
        while pending and t_s + 1e-9 >= pending[0][0]:
            _, f, x_m, y_m = pending.pop(0)
            r, c = int(math.floor(y_m / cell_size_m)), int(math.floor(x_m / cell_size_m))
            inside = 0 <= f < n_floors and 0 <= r < rows and 0 <= c < cols
            if inside and cells[f, r, c] == CellType.FLOOR and not burning[f, r, c]:
                burning[f, r, c] = True
                floor_on_fire[f] = True
        if floor_on_fire.any():
            K.spread_fire(
                cells, burning, floor_on_fire, fire_seed, tick, p_ignite, new_burning, spread, exposure
            )
            burning, new_burning = new_burning, burning
    return int(spread.sum())


def _ro(a: np.ndarray) -> np.ndarray:
    v = a.view()
    v.flags.writeable = False
    return v


class Simulation:
    """One building, its people, robots and fire.

    Args:
        building: the building to simulate.
        config: world settings (defaults: docs/design.md §1.7).
        fire: where fire sources come from (default: random valid cells).
        robots: whether the building has its guidance robots (False for the no-robot baseline).
        population: total head count overriding the building's own (spread evenly over floors).
        training: in training an invalid external placement makes no fire (the env penalises it);
            otherwise it is relocated to a random valid cell.
        start_positions: rows (floor, x_m, y_m), one per person, used at every reset instead of
            random spawn cells (people keep the rows' order); the head count is the number of rows.
    """

    def __init__(
        self,
        building: Building,
        *,
        config: SimConfig | None = None,
        fire: FireScenario | None = None,
        robots: bool = True,
        population: int | None = None,
        training: bool = False,
        start_positions: np.ndarray | None = None,
    ) -> None:
        self.building = building
        self.config = config or SimConfig()
        self.fire = fire or FireScenario(FireMode.RANDOM)
        if self.fire.level is not None:
            check_level_fits(self.fire.level, building)
        self.robots_present = bool(robots)
        self.training = bool(training)
        self.start_positions: np.ndarray | None = None
        if start_positions is not None:
            self.start_positions = check_start_positions(building, start_positions)
            self.start_positions.flags.writeable = False
            floors = self.start_positions[:, 0].astype(np.int64)
            if population is not None and population != len(floors):
                raise ValueError(
                    f"population {population} differs from the {len(floors)} rows of start_positions"
                )
            self.population_per_floor = tuple(
                int(k) for k in np.bincount(floors, minlength=building.n_floors)
            )
        elif population is not None:
            if population < 0:
                raise ValueError(f"population must be >= 0, got {population}")
            base, extra = divmod(int(population), building.n_floors)
            self.population_per_floor = tuple(
                base + (1 if f < extra else 0) for f in range(building.n_floors)
            )
        else:
            self.population_per_floor = building.population_per_floor
        r = self.config.body_radius_m
        for f, n in enumerate(self.population_per_floor):
            area = float(building.spawn_mask[f].sum()) * building.cell_size_m**2
            room = int(area / (2.0 * math.sqrt(3.0) * r * r))  # hexagonal packing of the bodies
            if n > room and self.start_positions is None:
                raise ValueError(
                    f"floor {f + 1} has {area:g} m2 of spawn cells, room for at most {room} bodies of "
                    f"radius {r:g} m, too few for {n} people"
                )
        self._static()
        self._seed: int | None = None

    # ------------------------------------------------------------------ set-up
    def _static(self) -> None:
        b = self.building
        self._cells = np.ascontiguousarray(b.cells, dtype=np.int8)
        self._main = np.ascontiguousarray(b.main_area, dtype=np.bool_)
        self._door_index = b.stair_door_index()
        doors = b.stair_doors
        self._door_partner = np.array([d.partner for d in doors], dtype=np.int32)
        self._door_floor = np.array([d.floor for d in doors], dtype=np.int32)
        self._door_row = np.array([d.row for d in doors], dtype=np.int32)
        self._door_col = np.array([d.col for d in doors], dtype=np.int32)
        self._door_well = np.array([d.stairwell for d in doors], dtype=np.int32)
        land_r, land_c = [], []
        for d in doors:
            r, c = _landing_cell(b, d.floor, d.row, d.col)
            land_r.append(r)
            land_c.append(c)
        self._door_land_row = np.array(land_r, dtype=np.int32)
        self._door_land_col = np.array(land_c, dtype=np.int32)
        if not doors:
            for name in (
                "_door_partner",
                "_door_floor",
                "_door_row",
                "_door_col",
                "_door_well",
                "_door_land_row",
                "_door_land_col",
            ):
                setattr(self, name, np.zeros(1, dtype=np.int32))
        self._well_down_cell = np.full((max(1, len(b.stairwells)), b.n_floors), -1, dtype=np.int32)
        for d in doors:
            if d.kind == CellType.STAIR_DOWN:
                self._well_down_cell[d.stairwell, d.floor] = d.row * b.cols + d.col
        self._well_flight_m = np.array(
            [
                w.flight_length_m if w.flight_length_m is not None else self.config.stair_flight_length_m
                for w in b.stairwells
            ]
            or [self.config.stair_flight_length_m]
        )
        self._signs = _sign_grid(b, self.config.sign_reach_cells)
        reach_m = max(self.config.view_range_m, self.config.sign_range_m)  # the rays' reach
        self._way_out_in_range = _way_out_in_range(b, self._signs, reach_m)
        self._sign_in_range = _in_range(b, _sign_cells(b, self._signs), reach_m)
        self._floor_has_exit = (b.cells == CellType.EXIT).any(axis=(1, 2))
        self._fire_ok = b.cells == CellType.FLOOR
        self.n_people = int(sum(self.population_per_floor))
        self.n_robots = b.n_floors
        n_cells = b.n_floors * b.rows * b.cols
        self._n_cells = n_cells
        self._cell_next = np.zeros(max(1, self.n_people), dtype=np.int32)
        self._fire_cand = np.zeros(n_cells, dtype=np.int32)
        self._fire_new = np.zeros(n_cells, dtype=np.int32)
        # cells with a wall (or the grid's edge) in their 3 x 3 block: where bodies may need pushing
        solid = np.pad(b.cells == CellType.WALL, ((0, 0), (1, 1), (1, 1)), constant_values=True)
        near = np.zeros((b.n_floors, b.rows, b.cols), dtype=np.bool_)
        for dr in range(3):
            for dc in range(3):
                near |= solid[:, dr : dr + b.rows, dc : dc + b.cols]
        self._near_solid = near
        self._exit_dir = K.exit_directions(self._cells)
        self._nbr = np.zeros((max(1, self.n_people), 3))
        self._scratch = np.zeros((b.rows, b.cols), dtype=np.int32)
        self._snapped_targets: dict[tuple[int, float, float], tuple[int, int]] = {}
        self._robot_home = []
        for f in range(b.n_floors):
            rr, cc = np.nonzero(self._main[f])
            if len(rr) == 0:
                self._robot_home.append((0, 0))
                continue
            cy, cx = rr.mean(), cc.mean()
            k = int(np.argmin((rr - cy) ** 2 + (cc - cx) ** 2))
            self._robot_home.append((int(rr[k]), int(cc[k])))

    def reset(self, seed: int) -> None:
        """Start a new episode; the same building, config, scenario and seed give the same episode."""
        cfg, b = self.config, self.building
        self._seed = int(seed)
        self._rng = np.random.default_rng([int(seed), 0x5EED])
        n, nf, rows, cols = self.n_people, b.n_floors, b.rows, b.cols
        self.t_s = 0.0
        self.tick = 0
        # the burning cells, in a zero-padded buffer that the fire kernel also reads as uint64 words
        n_cells = nf * rows * cols
        buf = np.zeros(-(-n_cells // 8) * 8, dtype=np.bool_)
        self._tie_burning(buf, (nf, rows, cols))
        # burning cells with nothing left to ignite round them (found by the fire kernel)
        self._burn_dead = np.zeros(len(buf), dtype=np.bool_)
        self._dead_words = self._burn_dead.view(np.uint64)
        self._cell_head = np.full(self._n_cells, -1, dtype=np.int32)
        self._cell_count = np.zeros(self._n_cells, dtype=np.int32)
        self._cell_key = np.full(max(1, self.n_people), -1, dtype=np.int32)
        self._exposure = np.zeros((nf, rows, cols), dtype=np.int8)
        self._spread = np.zeros(nf, dtype=np.int64)
        self._fire_changed = np.zeros(nf, dtype=np.int8)
        self._floor_on_fire = np.zeros(nf, dtype=np.bool_)
        self._flame_dist = np.full((nf, rows, cols), K.INF)  # the radiant-heat zone (see kernels.fire)
        self.sources: list[Placement] = []
        self._source_times: list[float] = []  # when each of ``sources`` was placed
        # C at 120 s by the fire it was played for (kept across episodes: a level's fire is the same)
        self._spread_120_memo: dict[tuple, int] = getattr(self, "_spread_120_memo", {})
        self._placements: list[Placement] = []
        self._last_placements: list[Placement] = []
        self._slots_done = 0
        self._invalid_placements = 0
        level = self.fire.level
        self._spread_rate = level.spread_rate_per_s if level is not None else cfg.spread_rate_per_s
        if level is None:
            self._fire_seed = int(self._rng.integers(2**62))
        elif level.spread_drawn:
            # from the episode's seed, on a stream of its own: the people, robots and behaviour draw
            # as with the pinned spread (the same seed gives the same crowd in both modes)
            self._fire_seed = int(np.random.default_rng([int(seed), SPREAD_DRAW_TAG]).integers(2**62))
        else:
            self._fire_seed = level.spread_seed
        self._fire_seed &= 2**63 - 1
        self._kernel_seed = int(self._rng.integers(2**62))
        self._p_ignite = 1.0 - math.exp(-self._spread_rate * cfg.dt_s)
        # robots
        self._robot_pos = np.zeros((self.n_robots, 2))
        self._robot_alive = np.zeros(self.n_robots, dtype=np.bool_)
        self._robot_goal = np.zeros(self.n_robots, dtype=np.int32)
        self._robot_target_xy = np.zeros((self.n_robots, 2))
        self._robot_field = np.full((self.n_robots, rows, cols), -1, dtype=np.int32)
        self._robot_dirty = np.ones(self.n_robots, dtype=np.bool_)
        self._robot_plan_wait = np.full(self.n_robots, -1, dtype=np.int32)
        self._robot_plan_cell = np.full(self.n_robots, -1, dtype=np.int64)
        self._robot_open = self._main[: self.n_robots].copy()  # see kernels.close_round_flame
        self._robot_near_fire = np.zeros(self.n_robots, dtype=np.bool_)
        self._robot_reached_prev = np.zeros(self.n_robots, dtype=np.bool_)
        self._robot_cmd = np.zeros(self.n_robots, dtype=np.int8)
        self._ev_reached = np.zeros(self.n_robots, dtype=np.bool_)
        self._ev_fire = np.zeros(self.n_robots, dtype=np.bool_)
        self._ev_destroyed = np.zeros(self.n_robots, dtype=np.bool_)
        for f in range(self.n_robots):
            r, c = self._robot_home[f]
            self._robot_pos[f] = ((c + 0.5) * b.cell_size_m, (r + 0.5) * b.cell_size_m)
            self._robot_goal[f] = r * cols + c
            self._robot_target_xy[f] = self._robot_pos[f]
            self._robot_alive[f] = self.robots_present and bool(self._main[f].any())
            self._robot_cmd[f] = Command.EXIT if f == 0 else Command.DOWNSTAIRS
        # people: arrays first, so that occupancy checks of t = 0 fires see an empty building
        self._pos = np.zeros((n, 2))
        self._new_pos = np.zeros((n, 2))
        self._floor = np.zeros(n, dtype=np.int32)
        self._status = np.full(n, PersonStatus.EVACUATED, dtype=np.int8)
        self._health = np.full(n, cfg.initial_health)
        self._mode = np.zeros(n, dtype=np.int8)
        self._heading = np.zeros(n)
        self._speed = np.zeros(n)
        self._leader_kind = np.zeros(n, dtype=np.int8)
        self._leader_id = np.full(n, -1, dtype=np.int32)
        self._team = np.full(n, -1, dtype=np.int32)
        self._leader_seen = np.zeros(n)
        self._leader_last = np.zeros((n, 2))
        self._target = np.zeros((n, 2))
        self._target_kind = np.zeros(n, dtype=np.int8)
        self._target_cell = np.zeros(n, dtype=np.int32)
        self._memory = np.full((n, cfg.memory_size), -1, dtype=np.int32)
        self._memory_head = np.zeros(n, dtype=np.int32)
        self._progress_dist = np.full(n, K.INF)
        self._progress_t = np.zeros(n)
        self._nav_robot = np.full(n, -1, dtype=np.int32)
        self._stair_door = np.full(n, -1, dtype=np.int32)
        self._stair_arrive = np.zeros(n)
        self._event_time = np.full(n, np.nan)
        self._person_event = np.zeros(n, dtype=np.int8)
        self._nav_event = np.full(n, -1, dtype=np.int32)
        self._nav_paid = np.zeros((n, max(1, self.n_robots)), dtype=np.bool_)  # see kernels.tally_events
        self._arrived = np.zeros(n, dtype=np.bool_)
        self._door_next_free = np.zeros(max(1, len(b.stair_doors)))
        self._door_next_arrival = np.zeros(max(1, len(b.stair_doors)))
        self._door_first = np.full(max(1, len(b.stair_doors)), -1, dtype=np.int32)
        self._door_load = np.zeros(max(1, len(b.stair_doors)), dtype=np.int32)
        self._queue_door = np.full(n, -1, dtype=np.int32)
        self._queue_since = np.zeros(n)
        # fires due at t = 0 come before people, who then keep clear of them
        self._handle_scheduled_fire()
        self._spawn_people()
        self._views()
        self._events_cache: TickEvents | None = None
        self._active_ticks = np.zeros(nf)
        self._tick_state = self._kernel_state()
        self._n_inside = self.n_people
        self._n_events = 0
        self._n_robot_events = -1
        self._no_decisions = np.zeros(self.n_robots)
        self._no_tally = EventTally(
            np.zeros(K.TW_SIZE),
            np.zeros((self.n_robots + 1, 2)),
            np.zeros(self.n_robots + 1, np.bool_),
            np.zeros(1),
        )

    def _kernel_state(self) -> K.TickState:
        """Everything ``kernels.tick`` takes after (tick, t_s, t_end): the state arrays (updated in
        place, so the structure stays valid for the episode) and the settings."""
        cfg = self.config
        return K.TickState(
            dt=cfg.dt_s,
            seed=self._kernel_seed,
            fire_seed=self._fire_seed,
            think_every=cfg.think_every_ticks,
            cs=self.building.cell_size_m,
            cells=self._cells,
            main_area=self._main,
            signs=self._signs,
            way_out_in_range=self._way_out_in_range,
            sign_in_range=self._sign_in_range,
            floor_has_exit=self._floor_has_exit,
            burning=self._burning,
            floor_on_fire=self._floor_on_fire,
            fire_cand=self._fire_cand,
            fire_new=self._fire_new,
            burn_words=self._burn_words,
            burn_dead=self._burn_dead,
            dead_words=self._dead_words,
            exposure=self._exposure,
            p_ignite=self._p_ignite,
            spread_count=self._spread,
            fire_changed=self._fire_changed,
            flame_dist=self._flame_dist,
            door_index=self._door_index,
            door_partner=self._door_partner,
            door_floor=self._door_floor,
            door_row=self._door_row,
            door_col=self._door_col,
            door_land_row=self._door_land_row,
            door_land_col=self._door_land_col,
            door_well=self._door_well,
            well_down_cell=self._well_down_cell,
            door_next_free=self._door_next_free,
            door_next_arrival=self._door_next_arrival,
            door_first=self._door_first,
            door_load=self._door_load,
            well_flight_m=self._well_flight_m,
            stair_flow_per_s=cfg.stair_flow_per_s,
            stair_flight_capacity=cfg.stair_flight_capacity,
            stair_down_factor=cfg.stair_down_speed_factor,
            stair_up_factor=cfg.stair_up_speed_factor,
            pos=self._pos,
            new_pos=self._new_pos,
            floor=self._floor,
            status=self._status,
            health=self._health,
            mode=self._mode,
            heading=self._heading,
            speed_free=self._speed,
            leader_kind=self._leader_kind,
            leader_id=self._leader_id,
            team_robot=self._team,
            leader_seen_t=self._leader_seen,
            leader_last=self._leader_last,
            target=self._target,
            target_kind=self._target_kind,
            target_cell=self._target_cell,
            memory=self._memory,
            memory_head=self._memory_head,
            progress_dist=self._progress_dist,
            progress_t=self._progress_t,
            nav_robot=self._nav_robot,
            stair_door=self._stair_door,
            stair_arrive_t=self._stair_arrive,
            queue_door=self._queue_door,
            queue_since_t=self._queue_since,
            event_time=self._event_time,
            person_event=self._person_event,
            nav_event_robot=self._nav_event,
            arrived=self._arrived,
            robot_pos=self._robot_pos,
            robot_alive=self._robot_alive,
            robot_cmd=self._robot_cmd,
            robot_goal=self._robot_goal,
            robot_field=self._robot_field,
            robot_dirty=self._robot_dirty,
            robot_plan_wait=self._robot_plan_wait,
            robot_plan_cell=self._robot_plan_cell,
            robot_open=self._robot_open,
            robot_near_fire=self._robot_near_fire,
            robot_reached_prev=self._robot_reached_prev,
            ev_reached=self._ev_reached,
            ev_fire=self._ev_fire,
            ev_destroyed=self._ev_destroyed,
            cell_head=self._cell_head,
            cell_count=self._cell_count,
            cell_next=self._cell_next,
            cell_key=self._cell_key,
            scratch=self._scratch,
            near_solid=self._near_solid,
            active_ticks=self._active_ticks,
            fov_rad=math.radians(cfg.fov_deg),
            n_rays=cfg.n_rays,
            view_range_m=cfg.view_range_m,
            sign_range_m=max(cfg.view_range_m, cfg.sign_range_m),
            follow_radius_m=cfg.follow_radius_m,
            leader_grace_s=cfg.leader_grace_s,
            door_preference=cfg.door_preference,
            room_door_preference=cfg.room_door_preference,
            stuck_time_s=cfg.stuck_time_s,
            trust_probability=cfg.trust_probability,
            door_path_max_ratio=cfg.door_path_max_ratio,
            team_release_m=cfg.team_release_m,
            look_round_looks=cfg.look_round_looks,
            side_glances=cfg.side_glances,
            radius=cfg.body_radius_m,
            follow_distance_m=cfg.follow_distance_m,
            flame_radius_m=cfg.flame_avoid_radius_m,
            time_gap_s=cfg.time_gap_s,
            neighbour_repulsion=cfg.neighbour_repulsion,
            neighbour_repulsion_range_m=cfg.neighbour_repulsion_range_m,
            wall_repulsion=cfg.wall_repulsion,
            wall_repulsion_range_m=cfg.wall_repulsion_range_m,
            smoke_damage=cfg.smoke_damage_per_s * cfg.dt_s,
            heat_damage=cfg.heat_damage_per_s * cfg.dt_s,
            heat_radius_m=cfg.heat_radius_m,
            robot_speed=cfg.robot_speed_mps,
            robot_fire_radius_m=cfg.robot_fire_radius_m,
            robot_reach_m=cfg.robot_reach_m,
            robot_fire_clearance=cfg.robot_fire_clearance_cells,
            exit_dir=self._exit_dir,
            nbr=self._nbr,
        )

    def _spawn_people(self) -> None:
        cfg, b = self.config, self.building
        cs = b.cell_size_m
        clear = cfg.spawn_fire_clearance_m
        i = 0
        if self.start_positions is not None:
            self._pos[:] = self.start_positions[:, 1:]
            self._floor[:] = self.start_positions[:, 0].astype(np.int32)
        for f, count in enumerate(self.population_per_floor):
            if count == 0 or self.start_positions is not None:
                continue
            mask = b.spawn_mask[f].copy()
            if self._burning[f].any():
                br, bc = np.nonzero(self._burning[f])
                rr, cc = np.nonzero(mask)
                d2 = ((rr[:, None] + 0.5 - (br[None, :] + 0.5)) * cs) ** 2 + (
                    (cc[:, None] + 0.5 - (bc[None, :] + 0.5)) * cs
                ) ** 2
                too_close = (d2 < clear * clear).any(axis=1)
                mask[rr[too_close], cc[too_close]] = False
            rr, cc = np.nonzero(mask)
            out = np.zeros((count, 2))
            placed = False
            if len(rr) > 0:
                placed = K.spawn_positions(
                    self._cells,
                    self._near_solid,
                    f,
                    rr.astype(np.int64),
                    cc.astype(np.int64),
                    count,
                    cfg.body_radius_m,
                    cs,
                    int(self._rng.integers(2**62)),
                    cfg.spawn_tries,
                    out,
                )
            if not placed:
                raise ValueError(
                    f"floor {f + 1}: cannot place {count} people {2 * cfg.body_radius_m:g} m apart in "
                    f"its {len(rr)} spawn cells clear of fire"
                )
            self._pos[i : i + count] = out
            self._floor[i : i + count] = f
            i += count
        self._status[:] = PersonStatus.ACTIVE
        self._heading[:] = self._rng.uniform(-math.pi, math.pi, size=self.n_people)
        speeds = self._rng.normal(cfg.walk_speed_mean_mps, cfg.walk_speed_std_mps, size=self.n_people)
        self._speed[:] = np.clip(speeds, cfg.walk_speed_min_mps, cfg.walk_speed_max_mps)

    def _views(self) -> None:
        self.people_pos = _ro(self._pos)
        self.people_floor = _ro(self._floor)
        self.people_status = _ro(self._status)
        self.people_health = _ro(self._health)
        self.people_mode = _ro(self._mode)
        self.people_team = _ro(self._team)
        self.people_heading = _ro(self._heading)
        self.people_speed = _ro(self._speed)  # free walking speed, m/s
        self.people_leader_kind = _ro(self._leader_kind)
        self.people_leader_id = _ro(self._leader_id)
        self.people_target = _ro(self._target)
        self.people_target_kind = _ro(self._target_kind)
        self.people_event_time = _ro(self._event_time)
        self.people_speed_mps = _ro(self._speed)  # free walking speeds on the flat
        self.robot_pos = _ro(self._robot_pos)
        self.robot_alive = _ro(self._robot_alive)
        self.robot_command = _ro(self._robot_cmd)
        self.robot_target = _ro(self._robot_target_xy)
        self.burning = _ro(self._burning)
        self.spread_per_floor = _ro(self._spread)

    # ------------------------------------------------------------------ control
    def set_robot_target(self, robot: int, x_m: float, y_m: float) -> tuple[float, float]:
        """Send a robot towards (x, y) on its floor; returns the point it will actually go to.

        The target snaps into a stairwell when within ``snap_radius_m`` of its centre (eq. 2), then
        to the nearest cell of the robot's main area.
        """
        self._check_robot(robot)
        if not (math.isfinite(x_m) and math.isfinite(y_m)):
            raise ValueError(f"robot {robot}: target ({x_m}, {y_m}) is not finite")
        b = self.building
        cs = b.cell_size_m
        key = (robot, x_m, y_m)
        snapped = self._snapped_targets.get(key)
        if snapped is None:
            snapped = self._snap_target(robot, x_m, y_m)
            if len(self._snapped_targets) >= 65536:  # a scripted strategy sends few distinct points
                self._snapped_targets.clear()
            self._snapped_targets[key] = snapped
        r, c = snapped
        goal = r * b.cols + c
        if goal != self._robot_goal[robot]:
            self._robot_goal[robot] = goal
            self._robot_dirty[robot] = True
            self._robot_reached_prev[robot] = False
        self._robot_target_xy[robot] = ((c + 0.5) * cs, (r + 0.5) * cs)
        return float(self._robot_target_xy[robot, 0]), float(self._robot_target_xy[robot, 1])

    def _snap_target(self, robot: int, x_m: float, y_m: float) -> tuple[int, int]:
        """The cell a target (x, y) on the robot's floor goes to (``set_robot_target``): a function
        of the building and the config alone, so its answers are kept."""
        b = self.building
        cs = b.cell_size_m
        best = None
        for well in b.stairwells:
            cx, cy = well.rect.centre_xy
            cell = well.interior_cells[robot]
            if cell is None:
                continue
            d = math.hypot(x_m - cx * cs, y_m - cy * cs)
            if d < self.config.snap_radius_m and (best is None or d < best[0]):
                best = (d, cell)
        if best is not None:
            return int(best[1][0]), int(best[1][1])
        return self._nearest_main_cell(robot, x_m, y_m)

    def set_robot_command(self, robot: int, command: Command | int) -> None:
        """Set the instruction the robot gives its team."""
        self._check_robot(robot)
        self._robot_cmd[robot] = Command(int(command))

    def _check_robot(self, robot: int) -> None:
        if not 0 <= robot < self.n_robots:
            raise IndexError(f"robot index {robot} out of range 0..{self.n_robots - 1}")

    def _nearest_main_cell(self, floor: int, x_m: float, y_m: float) -> tuple[int, int]:
        cs = self.building.cell_size_m
        rr, cc = self._main_cells(floor)
        if len(rr) == 0:
            raise ValueError(
                f"floor {floor + 1} of building '{self.building.name}' has no main area (':') for its robot"
            )
        k = K.nearest_cell(rr, cc, cs, float(x_m), float(y_m))
        return int(rr[k]), int(cc[k])

    def _main_cells(self, floor: int) -> tuple[np.ndarray, np.ndarray]:
        cache = getattr(self, "_main_cells_cache", None)
        if cache is None:
            cache = self._main_cells_cache = [
                np.nonzero(self._main[f]) for f in range(self.building.n_floors)
            ]
        return cache[floor]

    # ------------------------------------------------------------------ fire
    @property
    def fire_slots(self) -> int:
        """Number of sources this episode places (RANDOM/EXTERNAL: config; LEVEL: the level's)."""
        if self.fire.mode == FireMode.LEVEL:
            return len(self.fire.level.sources)
        if self.fire.mode == FireMode.NONE:
            return 0
        return self.config.fire_sources

    def next_fire_time(self) -> float:
        """Simulated time of the next source (inf when all are placed)."""
        if self._slots_done >= self.fire_slots:
            return math.inf
        if self.fire.mode == FireMode.LEVEL:
            return self.fire.level.sources[self._slots_done].time_s
        return self.config.first_fire_s + self._slots_done * self.config.fire_interval_s

    @property
    def fire_due(self) -> bool:
        """In EXTERNAL mode: a source is due now and waits for ``place_fire``."""
        return self.fire.mode == FireMode.EXTERNAL and self.t_s + 1e-9 >= self.next_fire_time()

    def place_fire(
        self, floor: int, x_m: float, y_m: float, *, relocate_invalid: bool | None = None
    ) -> Placement:
        """Place the due source at (floor, x, y), snapped to the cell centre (eq. 8-9).

        An invalid request makes no fire in training and goes to a random valid cell otherwise.
        """
        if self.fire.mode != FireMode.EXTERNAL:
            raise RuntimeError("place_fire is for FireMode.EXTERNAL; other modes place their own sources")
        if not self.fire_due:
            raise RuntimeError(f"no fire source is due at t = {self.t_s:.2f} s")
        relocate = (not self.training) if relocate_invalid is None else relocate_invalid
        return self._place(int(floor), float(x_m), float(y_m), relocate)

    def placement_outcome(
        self, floor: int, x_m: float, y_m: float, *, occupied_ok: bool = False
    ) -> PlacementOutcome:
        """Whether a source could go at (floor, x, y) now, and if not, why (``occupied_ok``: a
        level's pinned source burns where it is pinned, whoever stands there)."""
        b = self.building
        if not 0 <= floor < b.n_floors:
            return PlacementOutcome.NO_FLOOR
        if not (math.isfinite(x_m) and math.isfinite(y_m)):
            return PlacementOutcome.OUTSIDE
        cs = b.cell_size_m
        c, r = int(math.floor(x_m / cs)), int(math.floor(y_m / cs))
        if not (0 <= r < b.rows and 0 <= c < b.cols):
            return PlacementOutcome.OUTSIDE
        t = b.cells[floor, r, c]
        if t == CellType.WALL:
            return PlacementOutcome.WALL
        if t != CellType.FLOOR:
            return PlacementOutcome.DOOR
        if self._burning[floor, r, c]:
            return PlacementOutcome.BURNING
        if not occupied_ok and self._occupied(floor, r, c):
            return PlacementOutcome.OCCUPIED
        return PlacementOutcome.PLACED

    def _occupied(self, floor: int, r: int, c: int) -> bool:
        cs = self.building.cell_size_m
        active = (self._status == PersonStatus.ACTIVE) & (self._floor == floor)
        if active.any():
            p = self._pos[active]
            if np.any((np.floor(p[:, 0] / cs) == c) & (np.floor(p[:, 1] / cs) == r)):
                return True
        if floor < self.n_robots and self._robot_alive[floor]:
            x, y = self._robot_pos[floor]
            if int(x / cs) == c and int(y / cs) == r:
                return True
        return False

    def _place(
        self, floor: int, x_m: float, y_m: float, relocate: bool, occupied_ok: bool = False
    ) -> Placement:
        cs = self.building.cell_size_m
        sx, sy = (
            snap_to_cell_centre(x_m, y_m, cs) if math.isfinite(x_m) and math.isfinite(y_m) else (x_m, y_m)
        )
        requested = (floor, x_m, y_m)
        outcome = self.placement_outcome(floor, sx, sy, occupied_ok=occupied_ok)
        if outcome != PlacementOutcome.PLACED and relocate:
            found = self._random_valid_cell()
            if found is not None:
                floor, sx, sy = found
                outcome = PlacementOutcome.RELOCATED
        placement = Placement(floor, sx, sy, outcome, requested)
        if outcome.made_fire:
            r, c = int(sy / cs), int(sx / cs)
            self._burning[floor, r, c] = True
            K.mark_heat(self._flame_dist, floor, r, c, cs, self.config.heat_radius_m)
            touched = floor < self.n_robots and K.close_round_flame(
                self._robot_open[floor],
                self._robot_field[floor],
                self.config.robot_fire_clearance_cells,
                r,
                c,
            )
            self._fire_changed[floor] = max(int(self._fire_changed[floor]), 2 if touched else 1)
            self._floor_on_fire[floor] = True
            self.sources.append(placement)
            self._source_times.append(self.t_s)
        else:
            self._invalid_placements += 1
        self._placements.append(placement)
        self._slots_done += 1
        return placement

    def _random_valid_cell(self) -> tuple[int, float, float] | None:
        b = self.building
        cs = b.cell_size_m
        floors = self._rng.permutation(b.n_floors)
        for f in floors:
            ok = self._fire_ok[f] & ~self._burning[f]
            rr, cc = np.nonzero(ok)
            order = self._rng.permutation(len(rr))
            for k in order[:64]:
                if not self._occupied(int(f), int(rr[k]), int(cc[k])):
                    return int(f), (cc[k] + 0.5) * cs, (rr[k] + 0.5) * cs
        return None

    def _handle_scheduled_fire(self) -> None:
        mode = self.fire.mode
        if mode in (FireMode.NONE, FireMode.EXTERNAL):
            return
        while self.t_s + 1e-9 >= self.next_fire_time():
            if mode == FireMode.LEVEL:
                # pinned: it burns where the level puts it, a person there or not, and a cell
                # already burning takes no second source, as in ``fire_alone_spread``
                s = self.fire.level.sources[self._slots_done]
                self._place(s.floor, s.x_m, s.y_m, relocate=False, occupied_ok=True)
            else:
                found = self._random_valid_cell()
                if found is None:
                    self._slots_done += 1
                    continue
                self._place(*found, relocate=True)

    # ------------------------------------------------------------------ stepping
    @property
    def done(self) -> bool:
        """All people evacuated or dead, or the time limit reached."""
        return self._n_inside == 0 or self.t_s >= self.config.max_duration_s - 1e-9

    def step(self) -> None:
        """Advance one tick of ``config.dt_s``."""
        if self._seed is None:
            raise RuntimeError("call reset(seed) before step()")
        cfg = self.config
        self._events_cache = None
        self._handle_scheduled_fire()
        t_end = (self.tick + 1) * cfg.dt_s
        self._n_inside, self._n_events = K.tick(self.tick, self.t_s, t_end, self._tick_state)
        self._n_robot_events = -1
        # placements requested since the last tick (scheduled or by place_fire) belong to this one
        self._last_placements, self._placements = self._placements, []
        self.t_s = t_end
        self.tick += 1

    def advance(
        self,
        last_decision_t: np.ndarray | None = None,
        max_interval_s: float = math.inf,
        max_ticks: int = 1 << 30,
        tally: EventTally | None = None,
    ) -> int:
        """Advance one or more ticks in one compiled call; returns how many ticks ran.

        The same as calling ``step()`` until the first tick after which the caller must look:
        one with events (``had_events``), ``done``, ``fire_due``, a live robot ``r`` with
        ``t_s - last_decision_t[r] >= max_interval_s - 1e-9``, or ``max_ticks`` ticks; it also stops
        before a tick at which a scheduled source is placed. Only the state after the last tick can
        be read (its ``events``, ``had_events``), so the ticks skipped over are exactly those a
        ``step()`` loop would have passed without looking. A tick that places fire, or any tick
        while ``step`` is replaced on the instance, runs through ``step()`` itself.

        With ``tally``, every tick's events are added to its pending rewards and only robot events
        (``had_robot_events``) stop the run; the other stops are the same.
        """
        if self._seed is None:
            raise RuntimeError("call reset(seed) before advance()")
        cfg = self.config
        mode = self.fire.mode
        scheduled = mode not in (FireMode.NONE, FireMode.EXTERNAL)
        next_fire = self.next_fire_time()
        if (
            self._placements
            or (scheduled and self.t_s + 1e-9 >= next_fire)
            or max_ticks <= 1
            or "step" in self.__dict__  # a hook on step() (tests, tools) sees every tick
        ):
            self.step()  # placements of this tick: the plain path
            if tally is not None and self._n_events > 0:
                self._tally(tally)
            return 1
        if last_decision_t is None:
            last_decision_t = self._no_decisions
        self._events_cache = None
        t = tally if tally is not None else self._no_tally
        n, self._n_inside, n_events = K.advance(
            self.tick,
            int(max_ticks),
            cfg.max_duration_s,
            next_fire if mode == FireMode.EXTERNAL else math.inf,
            next_fire if scheduled else math.inf,
            np.asarray(last_decision_t, dtype=np.float64),
            float(max_interval_s),
            tally is not None,
            t.weights,
            t.pending,
            t.live,
            t.group_total,
            bool(t.group_only),
            self._nav_paid,
            self._tick_state,
        )
        # with a tally the count is of the last tick's robot events only (-1: count on demand)
        self._n_events = n_events if tally is None else -1
        self._n_robot_events = n_events if tally is not None else -1
        self._last_placements = []
        self.tick += n
        self.t_s = self.tick * cfg.dt_s
        return n

    def tally_last_tick(self, tally: EventTally) -> None:
        """Add the last tick's event rewards to ``tally`` (``kernels.tally_events``), for a caller
        that advances without a tally (so that every event tick stops ``advance``, as the runner's
        loop does) and still needs the rewards; call it after each ``advance`` with ``had_events``."""
        self._tally(tally)

    def _tally(self, tally: EventTally) -> None:
        K.tally_events(
            tally.weights,
            tally.pending,
            tally.live,
            tally.group_total,
            bool(tally.group_only),
            self._person_event,
            self._nav_event,
            self._target_kind,
            self._nav_paid,
            self._health,
            self._status,
            self._team,
            self._ev_fire,
            self._ev_destroyed,
        )

    # ------------------------------------------------------------------ reading
    @property
    def had_robot_events(self) -> bool:
        """Whether a robot reached its target, came near fire or was destroyed in the last tick."""
        if self._n_robot_events >= 0:
            return self._n_robot_events > 0
        return bool(self._ev_reached.any() or self._ev_fire.any() or self._ev_destroyed.any())

    @property
    def had_events(self) -> bool:
        """Whether the last tick had any person or robot event (cheaper than building ``events``)."""
        if self._n_events < 0:
            self._n_events = int(
                np.count_nonzero(self._person_event)
                + np.count_nonzero(self._nav_event >= 0)
                + np.count_nonzero(self._ev_reached | self._ev_fire | self._ev_destroyed)
            )
        return self._n_events > 0 or bool(self._last_placements)

    @property
    def active_ticks_per_floor(self) -> np.ndarray:
        """Per floor, the sum over this episode's ticks of the people walking on it (read-only)."""
        return _ro(self._active_ticks)

    @property
    def events(self) -> TickEvents:
        """The events of the last tick."""
        if self._events_cache is None:
            pe = self._person_event
            nav = np.nonzero(self._nav_event >= 0)[0]
            self._events_cache = TickEvents(
                evacuated=np.nonzero(pe == PersonEvent.EVACUATED)[0],
                died_smoke=np.nonzero(pe == PersonEvent.DIED_SMOKE)[0],
                died_fire=np.nonzero(pe == PersonEvent.DIED_FIRE)[0],
                navigated=[(int(i), int(self._nav_event[i])) for i in nav],
                arrived_by_stairs=np.nonzero(self._arrived)[0],
                robot_reached_target=np.nonzero(self._ev_reached)[0],
                robot_encountered_fire=np.nonzero(self._ev_fire)[0],
                robot_destroyed=np.nonzero(self._ev_destroyed)[0],
                placements=list(self._last_placements),
            )
        return self._events_cache

    def team_sizes(self) -> np.ndarray:
        """Followers in each robot's team (int array, one per robot)."""
        inside = self._status == PersonStatus.ACTIVE
        teams = self._team[inside & (self._team >= 0)]
        return np.bincount(teams, minlength=self.n_robots)[: self.n_robots]

    def people_inside_per_floor(self) -> np.ndarray:
        """People still in the building (walking or on the stairs, by their current floor)."""
        inside = (self._status == PersonStatus.ACTIVE) | (self._status == PersonStatus.IN_STAIRS)
        return np.bincount(self._floor[inside], minlength=self.building.n_floors)

    @property
    def spread_fires(self) -> int:
        return int(self._spread.sum())

    def spread_at_horizon(self) -> int:
        """C at ``DIFFICULTY_HORIZON_S`` of this episode's fire alone (``fire_alone_spread``).

        A level's fire is its own sources at their times, placed or not yet (so an episode that
        ends early still has it, and every strategy the same one); random and external fire, the
        sources this episode placed, when it placed them (slots after its end are not drawn).
        """
        level = self.fire.level if self.fire.mode == FireMode.LEVEL else None
        if level is not None:
            sources = [(s.time_s, s.floor, s.x_m, s.y_m) for s in level.sources]
        else:
            sources = [
                (t, p.floor, p.x_m, p.y_m) for t, p in zip(self._source_times, self.sources, strict=True)
            ]
        key = (tuple(sources), self._fire_seed, self._p_ignite)
        if key not in self._spread_120_memo:
            if len(self._spread_120_memo) >= 64:
                self._spread_120_memo.clear()
            self._spread_120_memo[key] = fire_alone_spread(
                self.building.cells,
                sources,
                self._fire_seed,
                self._p_ignite,
                self.config.dt_s,
                DIFFICULTY_HORIZON_S,
                self.building.cell_size_m,
            )
        return self._spread_120_memo[key]

    def _horizon_floors(self) -> list[int]:
        """The source floors of ``spread_at_horizon``'s fire (0-based)."""
        if self.fire.mode == FireMode.LEVEL:
            return [s.floor for s in self.fire.level.sources]
        return [p.floor for p in self.sources]

    def result(self) -> EpisodeResult:
        """The episode's metrics so far (final once ``done``)."""
        st = self._status
        evac = st == PersonStatus.EVACUATED
        n = self.n_people
        n_evac = int(evac.sum())
        floors = [p.floor for p in self.sources]
        return EpisodeResult(
            population=n,
            evacuated=n_evac,
            smoke_deaths=int((st == PersonStatus.DEAD_SMOKE).sum()),
            fire_deaths=int((st == PersonStatus.DEAD_FIRE).sum()),
            survival_rate=n_evac / n if n else float("nan"),
            evacuation_time_s=float(self._event_time[evac].mean()) if n_evac else float("nan"),
            remaining_health=float(self._health[evac].mean()) if n_evac else float("nan"),
            global_health=float(self._health.mean()) if n else float("nan"),
            duration_s=float(self.t_s),
            spread_fires=self.spread_fires,
            difficulty=difficulty(floors, self.spread_fires),
            spread_at_120_s=(c_120 := self.spread_at_horizon()),
            difficulty_h_120=difficulty(self._horizon_floors(), c_120),
            source_floors=tuple(floors),
            invalid_placements=self._invalid_placements,
        )

    def _tie_burning(self, buf: np.ndarray, shape: tuple[int, ...]) -> None:
        """The burning cells as a (floor, row, col) view of the zero-padded ``buf``, which the fire
        kernel also reads as uint64 words."""
        self._burning = buf[: math.prod(shape)].reshape(shape)
        self._burn_words = buf.view(np.uint64)

    def fork(self, *holders: object) -> tuple[Simulation, ...]:
        """An independent copy of this simulation that goes on bit for bit as this one would, with
        copies of ``holders`` (a strategy, say) whose references into it point at the copy; the
        building is shared. Returns ``(sim, *holders)``. For lookahead (rollouts) from a state."""
        if self._seed is None:
            raise RuntimeError("call reset(seed) before fork()")
        copies = copy.deepcopy((self, *holders), {id(self.building): self.building})
        sim = copies[0]
        # re-tie the buffers the fire kernel reads through two views (a deep copy splits them)
        buf = np.zeros(len(sim._burn_dead), dtype=np.bool_)
        buf[: sim._burning.size] = sim._burning.reshape(-1)
        sim._tie_burning(buf, sim._burning.shape)
        sim._dead_words = sim._burn_dead.view(np.uint64)
        sim._views()
        sim._tick_state = sim._kernel_state()
        return copies

    def resample_future(self, seed: int, *, sources: bool = True) -> None:
        """Give this simulation (a fork, say) a future of its own from ``seed``: new fire-spread and
        behaviour draws and, for a level with ``sources``, its sources still to come at random valid
        cells of random floors (as random fire places them); with external fire (a fire agent's) and
        ``sources``, every source still to come is drawn so. The past and the present are kept."""
        rng = np.random.default_rng([int(seed), 0xF0F0])
        self._rng = rng
        self._fire_seed = int(rng.integers(2**62))
        self._kernel_seed = int(rng.integers(2**62))
        if sources and self.fire.mode == FireMode.EXTERNAL:
            # the sources still to come are a fire agent's, unknown ahead: drawn as random fire draws them
            # (at the same times); a fork in EXTERNAL mode would otherwise wait for place_fire forever
            self.fire = FireScenario(FireMode.RANDOM)
        level = self.fire.level
        if (
            sources
            and self.fire.mode == FireMode.LEVEL
            and level is not None
            and self._slots_done < len(level.sources)
        ):
            drawn = list(level.sources)
            for k in range(self._slots_done, len(drawn)):
                found = self._random_valid_cell()
                if found is not None:
                    drawn[k] = FireSource(drawn[k].time_s, *found)
            self.fire = dataclasses.replace(self.fire, level=dataclasses.replace(level, sources=tuple(drawn)))
        self._tick_state = self._kernel_state()

    def run(self, controller=None) -> EpisodeResult:
        """Step to the end, calling ``controller.act(self)`` before each tick if given."""
        while not self.done:
            if controller is not None:
                controller.act(self)
            self.step()
        return self.result()


def _landing_cell(b: Building, floor: int, row: int, col: int) -> tuple[int, int]:
    """The walkable, non-door cell next to a stair door where arriving people appear."""
    best = None
    for dr, dc in ((0, 1), (0, -1), (1, 0), (-1, 0), (1, 1), (1, -1), (-1, 1), (-1, -1)):
        r, c = row + dr, col + dc
        if 0 <= r < b.rows and 0 <= c < b.cols:
            t = b.cells[floor, r, c]
            if t == CellType.FLOOR:
                return r, c
            if best is None and t != CellType.WALL and t not in (CellType.STAIR_UP, CellType.STAIR_DOWN):
                best = (r, c)
    if best is None:
        raise ValueError(
            f"stair door at floor {floor + 1}, row {row + 1}, column {col + 1} has no walkable neighbour"
        )
    return best


def _in_range(b: Building, marked: np.ndarray, range_m: float) -> np.ndarray:
    """Per cell (floors, rows, cols), whether one of the ``marked`` cells of its floor lies within
    the rays' reach, ``range_m``, of a point in it (``kernels.march_ray`` reports only cells it
    enters within that distance of the ray's start). Taken with a cell's margin, so it errs only
    towards True."""
    cs = b.cell_size_m
    limit = range_m / cs  # in cells, as march_ray's limit
    reach = int(math.ceil(limit)) + 2
    gap = np.maximum(np.abs(np.arange(-reach, reach + 1)) - 1, 0)  # cells between two cells' edges
    disc = gap[:, None] ** 2 + gap[None, :] ** 2 <= (limit + 1.0) ** 2
    out = np.zeros(b.cells.shape, dtype=np.bool_)
    for f, r, c in zip(*np.nonzero(marked), strict=True):
        r0, r1 = max(0, r - reach), min(b.rows, r + reach + 1)
        c0, c1 = max(0, c - reach), min(b.cols, c + reach + 1)
        out[f, r0:r1, c0:c1] |= disc[r0 - r + reach : r1 - r + reach, c0 - c + reach : c1 - c + reach]
    return out


def _way_out_in_range(b: Building, signs: np.ndarray, range_m: float) -> np.ndarray:
    """Per cell, whether a ray cast from a point in it may report an exit (its cell or its sign) or,
    on an upper floor, a stair door down (its cell or its sign) (``_in_range``). Where it is False,
    ``kernels.keeps_course`` lets a person walk on without casting rays."""
    way_out = (b.cells == CellType.EXIT) | (signs[..., 2] >= 0)
    way_out[1:] |= (b.cells[1:] == CellType.STAIR_DOWN) | (signs[1:, :, :, 0] >= 0)
    return _in_range(b, way_out, range_m)


def _sign_cells(b: Building, signs: np.ndarray) -> np.ndarray:
    """The cells where a ray reports an exit or a stair door: those doors' cells and their signs'."""
    doors = (b.cells == CellType.EXIT) | (b.cells == CellType.STAIR_DOWN) | (b.cells == CellType.STAIR_UP)
    return doors | (signs[..., :3] >= 0).any(axis=-1)


def _sign_grid(b: Building, reach: int) -> np.ndarray:
    """Where each stair door's and exit's sign can be read (see ``kernels.cast_ray``).

    A stair door signs its stairwell's landing; every door and exit also signs the walkable cells
    within ``reach`` cells of it or of its landing, so a sign is seen from the corridor in front.
    Channel 3 marks plain floor cells (1) that carry no sign at all.
    """
    signs = np.full((b.n_floors, b.rows, b.cols, 4), -1, dtype=np.int32)
    walk = b.cells != CellType.WALL

    def mark(f: int, k: int, cells: np.ndarray, value: int) -> None:
        grown = cells.copy()
        for _ in range(reach):
            g = grown.copy()
            g[1:, :] |= grown[:-1, :]
            g[:-1, :] |= grown[1:, :]
            g[:, 1:] |= grown[:, :-1]
            g[:, :-1] |= grown[:, 1:]
            grown = g & walk[f]
        layer = signs[f, :, :, k]
        layer[grown & (layer < 0)] = value

    for d in b.stair_doors:
        k = 0 if d.kind == CellType.STAIR_DOWN else 1
        rect = b.stairwells[d.stairwell].rect
        area = np.zeros((b.rows, b.cols), dtype=bool)
        area[rect.row0 : rect.row1 + 1, rect.col0 : rect.col1 + 1] = True
        area &= b.cells[d.floor] == CellType.FLOOR
        area[d.row, d.col] = True
        mark(d.floor, k, area, d.row * b.cols + d.col)
    for f in range(b.n_floors):
        for r, c in zip(*np.nonzero(b.cells[f] == CellType.EXIT), strict=True):
            one = np.zeros((b.rows, b.cols), dtype=bool)
            one[r, c] = True
            mark(f, 2, one, int(r) * b.cols + int(c))
    plain = (b.cells == CellType.FLOOR) & (signs[..., :3] < 0).all(axis=-1)
    signs[..., 3] = np.where(plain, 1, 0)
    return signs
