"""Stairs and exits, the ways off a floor: walking out through an exit, entering a stairwell at a
stair door (one person per ``1 / stair_flow_per_s`` seconds and well), the transit, and the arrival
on the landing of the floor above or below.

A flight takes its plan length (the stairwell's ``flight_length_m``, metres walked per storey,
flights and landings, measured on the plan) at the person's own stair speed, their free flat speed
times a stair factor. The default factors are Weidmann's (1993) mean horizontal speeds on stairs
against his flat mean of 1.34 m/s: 0.610 m/s up (factor 0.455) and 0.694 m/s down (0.518); Fruin's
(1971) along-the-slope figures (down 0.60-1.01 m/s, up 0.49-0.67 m/s by age and sex) show the same
order. People come out at the other end of a flight in the order they went in, no closer together
than ``1 / stair_flow_per_s`` either (``book_arrival``).
"""

from __future__ import annotations

import math

from numba import njit

from firescape.sim.kernels.constants import (
    ACTIVE,
    E_EVACUATED,
    EVACUATED,
    EXIT,
    EXPLORER,
    IN_STAIRS,
    INF,
    L_NONE,
    P_ARRIVE_X,
    P_ARRIVE_Y,
    T_EXIT,
    T_NONE,
    T_STAIR_DOWN,
    T_STAIR_UP,
)
from firescape.sim.kernels.decisions import push_memory
from firescape.sim.kernels.walking import has_left
from firescape.sim.rng import uniform


@njit(cache=True, error_model="numpy")
def leave_by_exits(
    t_s,
    cs,
    cells,
    exit_dir,
    pos,
    floor,
    status,
    target_kind,
    nav_robot,
    event_time,
    person_event,
    nav_event_robot,
):
    """Walking people whose centre has passed the middle of an exit cell towards the outside
    (``walking.has_left``) are evacuated at ``t_s`` (``E_EVACUATED``); one who was heading for that
    exit on a robot's command credits the robot (``nav_event_robot``)."""
    _, rows, cols = cells.shape
    for i in range(pos.shape[0]):
        if status[i] != ACTIVE:
            continue
        f = floor[i]
        pc = min(cols - 1, max(0, int(pos[i, 0] / cs)))
        pr = min(rows - 1, max(0, int(pos[i, 1] / cs)))
        if cells[f, pr, pc] == EXIT and has_left(exit_dir, f, pr, pc, pos[i, 0], pos[i, 1], cs):
            status[i] = EVACUATED
            event_time[i] = t_s
            person_event[i] = E_EVACUATED
            if nav_robot[i] >= 0 and target_kind[i] == T_EXIT:
                nav_event_robot[i] = nav_robot[i]


@njit(cache=True, error_model="numpy")
def stair_transit_s(flight_length_m, speed_free_mps, going_down, down_factor, up_factor):
    """Seconds one person takes over one flight: its plan length at their own stair speed."""
    factor = down_factor if going_down else up_factor
    return flight_length_m / (speed_free_mps * factor)


@njit(cache=True, error_model="numpy")
def book_arrival(door_next_arrival, door, t_arrive_s, stair_flow_per_s):
    """When a person who would reach ``door`` at ``t_arrive_s`` comes out of the stairwell there:
    no earlier than ``1 / stair_flow_per_s`` after the one before (the flow limit holds at both
    ends of a flight, and nobody comes out on top of another). Books the door and returns the time."""
    t = max(t_arrive_s, door_next_arrival[door])
    door_next_arrival[door] = t + 1.0 / stair_flow_per_s
    return t


@njit(cache=True, error_model="numpy", no_cpython_wrapper=True, no_cfunc_wrapper=True)
def landing_taken(state, f, x, y):
    """Whether a body of the people walking on floor ``f`` (found through the tick's cell index) or
    of those who came off the stairs earlier in this tick stands closer than two radii to (x, y)."""
    cs = state.cs
    _, rows, cols = state.cells.shape
    min_d2 = 4.0 * state.radius * state.radius
    pc = min(cols - 1, max(0, int(x / cs)))
    pr = min(rows - 1, max(0, int(y / cs)))
    for rr in range(max(0, pr - 1), min(rows, pr + 2)):
        for cc in range(max(0, pc - 1), min(cols, pc + 2)):
            j = state.cell_head[(f * rows + rr) * cols + cc]
            while j >= 0:
                if state.status[j] == ACTIVE and state.floor[j] == f:
                    dx = state.pos[j, 0] - x
                    dy = state.pos[j, 1] - y
                    if dx * dx + dy * dy < min_d2:
                        return True
                j = state.cell_next[j]
    for j in range(state.pos.shape[0]):  # those who came off the stairs earlier in this tick
        if state.arrived[j] and state.floor[j] == f:
            dx = state.pos[j, 0] - x
            dy = state.pos[j, 1] - y
            if dx * dx + dy * dy < min_d2:
                return True
    return False


@njit(cache=True, error_model="numpy", no_cpython_wrapper=True, no_cfunc_wrapper=True)
def hold_flight(state, d, t_booked_s):
    """The landing at door ``d`` is taken for the person booked at ``t_booked_s``: they and everyone
    booked after them at that door wait one more tick, so people still leave the flight in the order
    they were booked and no faster than the flow limit."""
    dt = state.dt
    for j in range(state.pos.shape[0]):
        if state.status[j] == IN_STAIRS and state.door_partner[state.stair_door[j]] == d:
            if state.stair_arrive_t[j] >= t_booked_s:
                state.stair_arrive_t[j] += dt
    state.door_next_arrival[d] += dt


@njit(cache=True, error_model="numpy", no_cpython_wrapper=True, no_cfunc_wrapper=True)
def use_stairs(tick_index, t_s, state):
    """Stair arrivals and entries at ``t_s`` (``state``: the ``TickState``).

    A person on the stairs whose transit is over appears on the landing of the door's partner (and
    keeps descending if the well goes on down; ``arrived``). A walking person close to the centre of
    the stair door it targets enters the well if the well is free, ending any team membership (a
    navigator robot is credited, ``nav_event_robot``). People are taken in index order, so the
    well's queue does not depend on anything else."""
    cs = state.cs
    cells = state.cells
    seed = state.seed
    door_index = state.door_index
    door_partner = state.door_partner
    door_floor = state.door_floor
    door_row = state.door_row
    door_col = state.door_col
    door_land_row = state.door_land_row
    door_land_col = state.door_land_col
    door_well = state.door_well
    well_down_cell = state.well_down_cell
    well_next_free = state.well_next_free
    door_next_arrival = state.door_next_arrival
    well_flight_m = state.well_flight_m
    stair_flow_per_s = state.stair_flow_per_s
    stair_down_factor = state.stair_down_factor
    stair_up_factor = state.stair_up_factor
    speed_free = state.speed_free
    pos = state.pos
    floor = state.floor
    status = state.status
    mode = state.mode
    heading = state.heading
    leader_kind = state.leader_kind
    leader_id = state.leader_id
    team_robot = state.team_robot
    target = state.target
    target_kind = state.target_kind
    target_cell = state.target_cell
    memory = state.memory
    memory_head = state.memory_head
    progress_dist = state.progress_dist
    progress_t = state.progress_t
    nav_robot = state.nav_robot
    stair_door = state.stair_door
    stair_arrive_t = state.stair_arrive_t
    nav_event_robot = state.nav_event_robot
    arrived = state.arrived
    n = pos.shape[0]
    n_floors, rows, cols = cells.shape
    for i in range(n):
        st = status[i]
        if st != ACTIVE and st != IN_STAIRS:
            continue
        f = floor[i]
        if st == IN_STAIRS:
            if t_s >= stair_arrive_t[i]:
                d = door_partner[stair_door[i]]
                # somewhere on the landing cell, and only where no body stands: a person stays on
                # the stairs while the landing is taken, and tries another spot at the next tick
                ax = (door_land_col[d] + 0.25 + 0.5 * uniform(seed, tick_index, i, P_ARRIVE_X)) * cs
                ay = (door_land_row[d] + 0.25 + 0.5 * uniform(seed, tick_index, i, P_ARRIVE_Y)) * cs
                if landing_taken(state, door_floor[d], ax, ay):
                    hold_flight(state, d, stair_arrive_t[i])
                    continue
                went_down = door_floor[d] < f
                status[i] = ACTIVE
                floor[i] = door_floor[d]
                pos[i, 0] = ax
                pos[i, 1] = ay
                heading[i] = math.atan2(door_land_row[d] - door_row[d], door_land_col[d] - door_col[d])
                mode[i] = EXPLORER
                target_kind[i] = T_NONE
                push_memory(memory, memory_head, i, door_row[d] * cols + door_col[d])
                nxt = well_down_cell[door_well[d], door_floor[d]]
                if went_down and nxt >= 0:
                    # the stairs go on down: keep descending
                    target_kind[i] = T_STAIR_DOWN
                    target_cell[i] = nxt
                    target[i, 0] = (nxt % cols + 0.5) * cs
                    target[i, 1] = (nxt // cols + 0.5) * cs
                    progress_dist[i] = INF
                    progress_t[i] = t_s
                arrived[i] = True
            continue
        tk = target_kind[i]
        if tk == T_STAIR_DOWN or tk == T_STAIR_UP:
            tc = target_cell[i]
            tr = tc // cols
            tcc = tc % cols
            cx = (tcc + 0.5) * cs
            cy = (tr + 0.5) * cs
            if math.hypot(pos[i, 0] - cx, pos[i, 1] - cy) < 0.75 * cs:
                d = door_index[f, tr, tcc]
                if d >= 0:
                    w = door_well[d]
                    if t_s >= well_next_free[w]:
                        well_next_free[w] = t_s + 1.0 / stair_flow_per_s
                        status[i] = IN_STAIRS
                        stair_door[i] = d
                        out = door_partner[d]
                        down = door_floor[out] < f
                        transit = stair_transit_s(
                            well_flight_m[w], speed_free[i], down, stair_down_factor, stair_up_factor
                        )
                        stair_arrive_t[i] = book_arrival(
                            door_next_arrival, out, t_s + transit, stair_flow_per_s
                        )
                        push_memory(memory, memory_head, i, tc)
                        if nav_robot[i] >= 0:
                            nav_event_robot[i] = nav_robot[i]
                            nav_robot[i] = -1
                        mode[i] = EXPLORER
                        leader_kind[i] = L_NONE
                        leader_id[i] = -1
                        team_robot[i] = -1
