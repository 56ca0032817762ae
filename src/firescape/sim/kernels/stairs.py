"""Stairs and exits, the ways off a floor: walking out through an exit, entering a flight at a
stair door (one person per ``1 / stair_flow_per_s`` seconds and door, first come first served), the
transit, and the arrival on the landing of the floor above or below, or, coming down a well that
goes on down, straight on to the queue of the next flight.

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
        if (
            state.status[j] == IN_STAIRS
            and state.queue_door[j] < 0
            and state.door_partner[state.stair_door[j]] == d
        ):
            if state.stair_arrive_t[j] >= t_booked_s:
                state.stair_arrive_t[j] += dt
    state.door_next_arrival[d] += dt


@njit(cache=True, error_model="numpy", no_cpython_wrapper=True, no_cfunc_wrapper=True)
def landing_burns(state, d, q):
    """Whether flames stand on the landing between stair door ``d`` (where a person comes off a
    flight) and stair door ``q`` (the next flight down): on the landing cell of either."""
    f = state.door_floor[d]
    return (
        state.burning[f, state.door_land_row[d], state.door_land_col[d]]
        or state.burning[f, state.door_land_row[q], state.door_land_col[q]]
    )


@njit(cache=True, error_model="numpy", no_cpython_wrapper=True, no_cfunc_wrapper=True)
def step_off_stairs(tick_index, t_s, state, i, d):
    """Person ``i`` on the stairs steps out onto the landing of door ``d`` at ``t_s`` (somewhere on
    the landing cell, and only where no body stands: while the landing is taken they stay on the
    stairs and try another spot at the next tick, ``hold_flight``). One who came down a well that
    goes on down makes for its next stair door down. Returns whether they stepped out."""
    cs = state.cs
    cols = state.cells.shape[2]
    seed = state.seed
    ax = (state.door_land_col[d] + 0.25 + 0.5 * uniform(seed, tick_index, i, P_ARRIVE_X)) * cs
    ay = (state.door_land_row[d] + 0.25 + 0.5 * uniform(seed, tick_index, i, P_ARRIVE_Y)) * cs
    if landing_taken(state, state.door_floor[d], ax, ay):
        hold_flight(state, d, state.stair_arrive_t[i])
        return False
    went_down = state.door_floor[d] < state.floor[i] or state.queue_door[i] >= 0
    state.status[i] = ACTIVE
    state.queue_door[i] = -1
    state.floor[i] = state.door_floor[d]
    state.pos[i, 0] = ax
    state.pos[i, 1] = ay
    state.heading[i] = math.atan2(
        state.door_land_row[d] - state.door_row[d], state.door_land_col[d] - state.door_col[d]
    )
    state.mode[i] = EXPLORER
    state.target_kind[i] = T_NONE
    push_memory(state.memory, state.memory_head, i, state.door_row[d] * cols + state.door_col[d])
    nxt = state.well_down_cell[state.door_well[d], state.door_floor[d]]
    if went_down and nxt >= 0:
        # the stairs go on down: keep descending
        state.target_kind[i] = T_STAIR_DOWN
        state.target_cell[i] = nxt
        state.target[i, 0] = (nxt % cols + 0.5) * cs
        state.target[i, 1] = (nxt // cols + 0.5) * cs
        state.progress_dist[i] = INF
        state.progress_t[i] = t_s
    state.arrived[i] = True
    return True


@njit(cache=True, error_model="numpy", no_cpython_wrapper=True, no_cfunc_wrapper=True)
def use_stairs(tick_index, t_s, state):
    """Stair arrivals and entries at ``t_s`` (``state``: the ``TickState``).

    Each stair door admits one person into its flight per ``1 / stair_flow_per_s`` seconds
    (``door_next_free``) while the flight holds fewer than ``stair_flight_capacity`` people (on it
    or waiting at its foot), and serves its queue in order of arrival at the stairs
    (``queue_since_t``, ties by index): the walking people close to the centre of the door they make
    for, and the people coming down the well to its landing, each by the time they set out for the
    stair door of the floor they started down from (kept while they make for it and down the well:
    a floor's people and those from above are served alike, and no floor waits for another to
    empty). A person
    on the stairs whose flight is over reaches the landing of the door's partner. Coming down a
    well that goes on down, they stay in the well and join the queue of the next flight down
    (passing the floor by), unless flames stand on the
    landing between the two doors (``landing_burns``): then they step out onto the landing
    (``step_off_stairs``), as does everyone at the foot of the well or coming up. Entering a flight
    from a floor ends any team membership (a navigator robot is credited, ``nav_event_robot``)."""
    cs = state.cs
    cells = state.cells
    door_index = state.door_index
    door_partner = state.door_partner
    door_floor = state.door_floor
    door_row = state.door_row
    door_col = state.door_col
    door_well = state.door_well
    well_down_cell = state.well_down_cell
    door_next_free = state.door_next_free
    door_next_arrival = state.door_next_arrival
    door_first = state.door_first
    door_load = state.door_load
    well_flight_m = state.well_flight_m
    stair_flow_per_s = state.stair_flow_per_s
    pos = state.pos
    floor = state.floor
    status = state.status
    target_kind = state.target_kind
    target_cell = state.target_cell
    memory = state.memory
    memory_head = state.memory_head
    nav_robot = state.nav_robot
    stair_door = state.stair_door
    stair_arrive_t = state.stair_arrive_t
    queue_door = state.queue_door
    queue_since_t = state.queue_since_t
    n = pos.shape[0]
    cols = cells.shape[2]
    reach = 0.75 * cs
    # 1. arrivals at the ends of flights, and who joins or leaves which queue
    for i in range(n):
        st = status[i]
        if st == IN_STAIRS:
            q = queue_door[i]
            d = door_partner[stair_door[i]]  # the landing reached (or being reached)
            if q >= 0:  # waiting in the well for the next flight down
                if landing_burns(state, d, q):
                    step_off_stairs(tick_index, t_s, state, i, d)
                continue
            if t_s < stair_arrive_t[i]:
                continue
            nxt = well_down_cell[door_well[d], door_floor[d]]
            if door_floor[d] < floor[i] and nxt >= 0:
                nr = nxt // cols
                nc = nxt % cols
                if not landing_burns(state, d, door_index[door_floor[d], nr, nc]):
                    # the well goes on down: on past this floor, in the queue of the next flight
                    floor[i] = door_floor[d]
                    pos[i, 0] = (nc + 0.5) * cs
                    pos[i, 1] = (nr + 0.5) * cs
                    push_memory(memory, memory_head, i, door_row[d] * cols + door_col[d])
                    queue_door[i] = door_index[door_floor[d], nr, nc]  # keeping queue_since_t
                    continue
            step_off_stairs(tick_index, t_s, state, i, d)
        elif st == ACTIVE:
            tk = target_kind[i]
            dq = -1
            if tk == T_STAIR_DOWN or tk == T_STAIR_UP:
                tc = target_cell[i]
                dq = door_index[floor[i], tc // cols, tc % cols]
            if queue_door[i] != dq:  # set out for this stair door now (or for none)
                queue_door[i] = dq
                queue_since_t[i] = t_s
    # 2. the first in line at each door: arrived earliest, then lowest index; and each flight's load
    for d in range(door_first.shape[0]):
        door_first[d] = -1
        door_load[d] = 0
    for i in range(n):
        if status[i] == IN_STAIRS:
            door_load[stair_door[i]] += 1
        q = queue_door[i]
        if q < 0:
            continue
        st = status[i]
        if st == ACTIVE:
            # a walker is served only close to the door's centre
            cx = (door_col[q] + 0.5) * cs
            cy = (door_row[q] + 0.5) * cs
            if math.hypot(pos[i, 0] - cx, pos[i, 1] - cy) >= reach:
                continue
        elif st != IN_STAIRS:
            continue
        j = door_first[q]
        if j < 0 or queue_since_t[i] < queue_since_t[j]:
            door_first[q] = i
    # 3. each free door lets its first in line into the flight
    for d in range(door_first.shape[0]):
        i = door_first[d]
        if i < 0 or t_s < door_next_free[d] or door_load[d] >= state.stair_flight_capacity:
            continue
        door_next_free[d] = t_s + 1.0 / stair_flow_per_s
        w = door_well[d]
        out = door_partner[d]
        walked_in = status[i] == ACTIVE
        status[i] = IN_STAIRS
        queue_door[i] = -1
        stair_door[i] = d
        down = door_floor[out] < door_floor[d]
        transit = stair_transit_s(
            well_flight_m[w], state.speed_free[i], down, state.stair_down_factor, state.stair_up_factor
        )
        stair_arrive_t[i] = book_arrival(door_next_arrival, out, t_s + transit, stair_flow_per_s)
        push_memory(memory, memory_head, i, door_row[d] * cols + door_col[d])
        if walked_in:
            if nav_robot[i] >= 0:
                state.nav_event_robot[i] = nav_robot[i]
                nav_robot[i] = -1
            state.mode[i] = EXPLORER
            state.leader_kind[i] = L_NONE
            state.leader_id[i] = -1
            state.team_robot[i] = -1
