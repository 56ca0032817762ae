"""One tick and runs of ticks: ``TickState`` (everything a tick reads and writes, as one structure),
``tick`` (the phases in order), ``advance`` (ticks in a loop until the caller must look) and
``tally_events`` (the rewards of a tick's events, for the learning interface).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from firescape.sim.kernels.constants import (
    ACTIVE,
    E_DIED_FIRE,
    E_DIED_SMOKE,
    E_EVACUATED,
    E_NONE,
    EVACUATED,
    IN_STAIRS,
    T_STAIR_DOWN,
    TW_DEATH_PENALTY,
    TW_DESTROYED,
    TW_ENCOUNTER_FIRE,
    TW_EVACUATED_BONUS,
    TW_FIRE_DEATH,
    TW_FIRE_HIGH_SLOPE,
    TW_FIRE_LOW_SLOPE,
    TW_FIRE_PEAK_HEALTH,
    TW_INITIAL_HEALTH,
    TW_NAVIGATION_GROUP,
    TW_NAVIGATION_INDIVIDUAL,
    TW_NAVIGATION_ONCE_TOWARD_EXIT,
)
from firescape.sim.kernels.decisions import think
from firescape.sim.kernels.fire import burn_people, choke_people, mark_heat, spread_fire_cells
from firescape.sim.kernels.robots import close_round_flame, move_robots
from firescape.sim.kernels.stairs import leave_by_exits, use_stairs
from firescape.sim.kernels.walking import build_cell_index, move_people


class TickState(NamedTuple):
    """Everything ``tick`` reads and writes besides the tick's index and times: the episode's arrays
    (changed in place, so one ``TickState`` serves a whole episode; ``Simulation._kernel_state``
    builds it) and its settings. Numba types it as one heterogeneous named tuple, and the kernels
    read its fields by name."""

    # the tick and the random seeds
    dt: float
    seed: int
    fire_seed: int
    think_every: int
    # the building
    cs: float
    cells: np.ndarray
    main_area: np.ndarray
    signs: np.ndarray
    way_out_in_range: np.ndarray  # where rays may see an exit or a stair door down (see keeps_course)
    sign_in_range: np.ndarray  # where rays may see an exit or a stair door (see look)
    floor_has_exit: np.ndarray
    # fire (see spread_fire_cells)
    burning: np.ndarray
    floor_on_fire: np.ndarray
    fire_cand: np.ndarray
    fire_new: np.ndarray
    burn_words: np.ndarray
    burn_dead: np.ndarray
    dead_words: np.ndarray
    exposure: np.ndarray
    p_ignite: float
    spread_count: np.ndarray
    fire_changed: np.ndarray
    flame_dist: np.ndarray  # the radiant-heat zone (see mark_heat)
    # stair doors and wells (see use_stairs)
    door_index: np.ndarray
    door_partner: np.ndarray
    door_floor: np.ndarray
    door_row: np.ndarray
    door_col: np.ndarray
    door_land_row: np.ndarray
    door_land_col: np.ndarray
    door_well: np.ndarray
    well_down_cell: np.ndarray
    door_next_free: np.ndarray  # when each stair door next lets someone into its flight
    door_next_arrival: np.ndarray
    door_first: np.ndarray  # scratch: the first in line at each stair door
    door_load: np.ndarray  # scratch: the people in each stair door's flight (on it or at its foot)
    well_flight_m: np.ndarray
    stair_flow_per_s: float
    stair_flight_capacity: int
    stair_down_factor: float
    stair_up_factor: float
    # people
    pos: np.ndarray
    new_pos: np.ndarray
    floor: np.ndarray
    status: np.ndarray
    health: np.ndarray
    mode: np.ndarray
    heading: np.ndarray
    speed_free: np.ndarray
    leader_kind: np.ndarray
    leader_id: np.ndarray
    team_robot: np.ndarray
    leader_seen_t: np.ndarray
    leader_last: np.ndarray
    target: np.ndarray
    target_kind: np.ndarray
    target_cell: np.ndarray
    memory: np.ndarray
    memory_head: np.ndarray
    progress_dist: np.ndarray
    progress_t: np.ndarray
    nav_robot: np.ndarray
    stair_door: np.ndarray
    stair_arrive_t: np.ndarray
    queue_door: np.ndarray  # the stair door each person waits to enter, or -1
    queue_since_t: np.ndarray  # since when they wait there
    event_time: np.ndarray
    person_event: np.ndarray
    nav_event_robot: np.ndarray
    arrived: np.ndarray
    # robots (see move_robots)
    robot_pos: np.ndarray
    robot_alive: np.ndarray
    robot_cmd: np.ndarray
    robot_goal: np.ndarray
    robot_field: np.ndarray
    robot_dirty: np.ndarray
    robot_plan_wait: np.ndarray
    robot_plan_cell: np.ndarray
    robot_open: np.ndarray
    robot_near_fire: np.ndarray
    robot_reached_prev: np.ndarray
    ev_reached: np.ndarray
    ev_fire: np.ndarray
    ev_destroyed: np.ndarray
    # the people's cell index (see build_cell_index) and scratch space
    cell_head: np.ndarray
    cell_count: np.ndarray
    cell_next: np.ndarray
    cell_key: np.ndarray
    scratch: np.ndarray
    near_solid: np.ndarray
    active_ticks: np.ndarray
    # settings: perception and decisions
    fov_rad: float
    n_rays: int
    view_range_m: float
    sign_range_m: float
    follow_radius_m: float
    leader_grace_s: float
    door_preference: float
    room_door_preference: float
    stuck_time_s: float
    trust_probability: float
    door_path_max_ratio: float
    team_release_m: float
    look_round_looks: int
    side_glances: bool
    # settings: walking, health and robots
    radius: float
    follow_distance_m: float
    flame_radius_m: float
    time_gap_s: float
    neighbour_repulsion: float
    neighbour_repulsion_range_m: float
    wall_repulsion: float
    wall_repulsion_range_m: float
    smoke_damage: float
    heat_damage: float
    heat_radius_m: float
    robot_speed: float
    robot_fire_radius_m: float
    robot_reach_m: float
    robot_fire_clearance: int
    # the exits' outward directions (see walking.exit_directions) and the walkers' scratch space
    exit_dir: np.ndarray
    nbr: np.ndarray


@njit(cache=True, error_model="numpy")
def tick(tick_index, t_s, t_end, state):
    """Advance the world by one tick: fire spread, perception and decisions, movement, then robots,
    then health (smoke, and radiant heat from ``flame_dist``), exits and stairs; then the heat zone
    round the new flames. Each phase reads the state from before the tick. Returns the
    number of people still inside (walking or on the stairs) and the number of events (people and
    robots) of this tick; adds each floor's count of walking people to ``active_ticks``.

    ``state``: the ``TickState``; the people's deaths, evacuations and stair moves are dated
    ``t_end``, the end of the tick."""
    cs = state.cs
    cells = state.cells
    burning = state.burning
    fire_new = state.fire_new
    fire_changed = state.fire_changed
    pos = state.pos
    new_pos = state.new_pos
    floor = state.floor
    status = state.status
    health = state.health
    mode = state.mode
    leader_kind = state.leader_kind
    leader_id = state.leader_id
    team_robot = state.team_robot
    target_kind = state.target_kind
    nav_robot = state.nav_robot
    event_time = state.event_time
    person_event = state.person_event
    nav_event_robot = state.nav_event_robot
    arrived = state.arrived
    robot_pos = state.robot_pos
    robot_field = state.robot_field
    robot_open = state.robot_open
    ev_reached = state.ev_reached
    ev_fire = state.ev_fire
    ev_destroyed = state.ev_destroyed
    active_ticks = state.active_ticks
    n_floors, rows, cols = cells.shape
    build_cell_index(
        pos, floor, status, n_floors, rows, cols, cs,
        state.cell_head, state.cell_count, state.cell_next, state.cell_key,
    )  # fmt: skip
    # fire: the next front, from the old one (the new cells are set once everyone has moved)
    n_new = spread_fire_cells(
        cells,
        burning,
        state.floor_on_fire,
        state.fire_seed,
        tick_index,
        state.p_ignite,
        state.spread_count,
        state.exposure,
        state.fire_cand,
        fire_new,
        state.burn_words,
        state.burn_dead,
        state.dead_words,
    )
    plane = rows * cols
    # people decide from the old state
    old_mode = mode.copy()
    old_team = team_robot.copy()
    old_status = status.copy()
    old_floor = floor.copy()
    think(
        tick_index,
        t_s,
        state,
        old_mode,
        old_team,
        old_status,
        old_floor,
        leader_kind.copy(),
        leader_id.copy(),
    )
    move_people(t_s, state)
    # apply
    for i in range(pos.shape[0]):
        pos[i, 0] = new_pos[i, 0]
        pos[i, 1] = new_pos[i, 1]
    burning_flat = burning.reshape(-1)
    for q in range(n_new):
        burning_flat[fire_new[q]] = True
        ff = fire_new[q] // plane
        rem = fire_new[q] - ff * plane
        level = 1
        if ff < robot_open.shape[0] and close_round_flame(
            robot_open[ff], robot_field[ff], state.robot_fire_clearance, rem // cols, rem % cols
        ):
            level = 2
        if level > fire_changed[ff]:
            fire_changed[ff] = level
    # robots plan round the fire as it now stands
    move_robots(state)
    # people: fire, exits, smoke, then stairs, each person in that order (dated at the tick's end)
    for i in range(pos.shape[0]):
        person_event[i] = E_NONE
        nav_event_robot[i] = -1
        arrived[i] = False
    burn_people(t_end, cs, burning, pos, floor, status, health, event_time, person_event)
    leave_by_exits(
        t_end,
        cs,
        cells,
        state.exit_dir,
        pos,
        floor,
        status,
        target_kind,
        nav_robot,
        event_time,
        person_event,
        nav_event_robot,
    )
    choke_people(
        t_end,
        state.smoke_damage,
        state.heat_damage,
        state.heat_radius_m,
        state.flame_dist,
        cs,
        pos,
        floor,
        status,
        health,
        event_time,
        person_event,
    )
    use_stairs(tick_index, t_end, state)
    # the heat zone of the next tick's start
    for q in range(n_new):
        ff = fire_new[q] // plane
        rem = fire_new[q] - ff * plane
        mark_heat(state.flame_dist, ff, rem // cols, rem % cols, cs, state.heat_radius_m)
    fire_changed[:] = 0
    inside = 0
    n_events = 0
    for i in range(status.shape[0]):
        st = status[i]
        if st == ACTIVE or st == IN_STAIRS:
            inside += 1
        if st == ACTIVE:
            active_ticks[floor[i]] += 1.0
        if person_event[i] != E_NONE or nav_event_robot[i] >= 0:
            n_events += 1
    for r in range(robot_pos.shape[0]):
        if ev_reached[r] or ev_fire[r] or ev_destroyed[r]:
            n_events += 1
    return inside, n_events


@njit(cache=True, error_model="numpy")
def tally_events(
    weights,
    pending,
    live,
    group_total,
    group_only,
    person_event,
    nav_event_robot,
    target_kind,
    nav_paid,
    health,
    status,
    team_robot,
    ev_fire,
    ev_destroyed,
):
    """Add the rewards of the last tick's events to the agents' pending rewards (docs/design.md §2.4).

    The learning interface's event terms (eq. 3-6 and 10) computed where the events are, so that
    ``advance`` need not stop at every evacuation or death. ``pending[k] = (group, individual)`` of
    robot k, row ``n_robots`` the fire agent's; ``live[k]``: whether that agent is still in the
    episode; ``group_total[0]`` sums the group reward (R); ``group_only`` credits the group terms
    alone (a robot's posthumous credit). The operations and their order are those of
    ``FirescapeEnv._collect_event_rewards`` with ``group_reward``, so the sums are the same bit
    for bit (tested against it).

    With ``weights[TW_NAVIGATION_ONCE_TOWARD_EXIT]`` set, a navigation is paid only when it moves
    the person toward the way out (out through an exit, or into a stairwell going down) and only the
    first time for that (person, robot) pair; ``nav_paid[i, r]`` (bool, updated in place) remembers
    it. ``target_kind``: the people's target kinds (``T_*``)."""
    n = person_event.shape[0]
    n_robots = ev_fire.shape[0]
    group = 0.0
    fire = 0.0
    deaths = 0
    any_nav = False
    for i in range(n):
        e = person_event[i]
        if e == E_EVACUATED:
            h = health[i]
            group += h + weights[TW_EVACUATED_BONUS]
            if h <= 0.0:
                fire += 0.0
            elif h <= weights[TW_FIRE_PEAK_HEALTH]:
                fire += weights[TW_FIRE_LOW_SLOPE] * h
            else:
                fire += weights[TW_FIRE_HIGH_SLOPE] * (weights[TW_INITIAL_HEALTH] - h)
        elif e == E_DIED_SMOKE or e == E_DIED_FIRE:
            deaths += 1
        if nav_event_robot[i] >= 0:
            any_nav = True
    group += deaths * weights[TW_DEATH_PENALTY]
    fire += deaths * weights[TW_FIRE_DEATH]
    individual = np.zeros(n_robots)
    if any_nav:
        teams = np.zeros(n_robots, dtype=np.int64)
        for i in range(n):
            if status[i] == ACTIVE and team_robot[i] >= 0:
                teams[team_robot[i]] += 1
        once = weights[TW_NAVIGATION_ONCE_TOWARD_EXIT] != 0.0
        for i in range(n):
            r = nav_event_robot[i]
            if r >= 0:
                if once:
                    toward_exit = status[i] == EVACUATED or target_kind[i] == T_STAIR_DOWN
                    if nav_paid[i, r] or not toward_exit:
                        continue
                    nav_paid[i, r] = True
                group += weights[TW_NAVIGATION_GROUP] * health[i]
                individual[r] += weights[TW_NAVIGATION_INDIVIDUAL] * health[i] * float(teams[r])
    for r in range(n_robots):
        if ev_fire[r]:
            individual[r] += weights[TW_ENCOUNTER_FIRE]
    for r in range(n_robots):
        if ev_destroyed[r]:
            individual[r] += weights[TW_DESTROYED]
    group_total[0] += group
    for r in range(n_robots):
        if live[r]:
            pending[r, 0] += group
            if not group_only:
                pending[r, 1] += individual[r]
    if live[n_robots]:
        pending[n_robots, 1] += fire


@njit(cache=True, error_model="numpy")
def advance(
    tick_index,
    max_ticks,
    max_duration_s,
    fire_due_t,
    scheduled_fire_t,
    last_decision_t,
    max_interval_s,
    tally,
    tally_weights,
    tally_pending,
    tally_live,
    tally_group,
    tally_group_only,
    tally_nav_paid,
    state,
):
    """Run ``tick`` again and again, stopping after the first tick that the caller has to look at.

    The tick at ``tick_index`` (time ``tick_index * dt``) always runs; the loop then stops after a
    tick with events, when the episode is done (nobody inside, or ``max_duration_s``), when an
    external fire source is due (``t + 1e-9 >= fire_due_t``), when a live robot ``r`` has gone
    ``max_interval_s`` since ``last_decision_t[r]``, after ``max_ticks`` ticks, and before a tick at
    which a scheduled source is due (``t + 1e-9 >= scheduled_fire_t``, placed by the caller).
    Returns (ticks run, people inside, events of the last tick). The time after k ticks is
    ``(tick_index + k) * dt``, exactly as ``Simulation.step`` computes it.

    ``state``: the ``TickState`` that each tick is given.

    With ``tally`` set, each tick's events are added to the pending rewards (``tally_events``, with
    the ``tally_*`` arrays) and only robot events stop the loop; the count returned is then of the
    last tick's robot events.
    """
    dt = state.dt
    robot_alive = state.robot_alive
    ev_reached = state.ev_reached
    ev_fire = state.ev_fire
    ev_destroyed = state.ev_destroyed
    n_ticks = 0
    inside = 0
    n_events = 0
    while True:
        t_s = tick_index * dt
        if n_ticks > 0 and t_s + 1e-9 >= scheduled_fire_t:
            break
        t_end = (tick_index + 1) * dt
        inside, n_events = tick(tick_index, t_s, t_end, state)
        tick_index += 1
        n_ticks += 1
        if tally and n_events > 0:
            tally_events(
                tally_weights,
                tally_pending,
                tally_live,
                tally_group,
                tally_group_only,
                state.person_event,
                state.nav_event_robot,
                state.target_kind,
                tally_nav_paid,
                state.health,
                state.status,
                state.team_robot,
                ev_fire,
                ev_destroyed,
            )
            n_events = 0
            for r in range(ev_reached.shape[0]):
                if ev_reached[r] or ev_fire[r] or ev_destroyed[r]:
                    n_events += 1
        if n_events > 0 or inside == 0 or t_end >= max_duration_s - 1e-9:
            break
        if t_end + 1e-9 >= fire_due_t or n_ticks >= max_ticks:
            break
        due = False
        for r in range(robot_alive.shape[0]):
            if robot_alive[r] and t_end - last_decision_t[r] >= max_interval_s - 1e-9:
                due = True
        if due:
            break
    return n_ticks, inside, n_events
