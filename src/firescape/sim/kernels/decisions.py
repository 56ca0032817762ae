"""People's decisions: perception (rays, seeing leaders), memory of the doors and places already seen,
and the choice of mode (explorer or follower) and target.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from firescape.sim.kernels.constants import (
    ACTIVE,
    C_DOWN,
    C_EXIT,
    C_UP,
    DOOR,
    EXPLORER,
    FLOOR,
    FOLLOWER,
    INF,
    L_HUMAN,
    L_NONE,
    L_ROBOT,
    P_DIRECTION,
    P_DOOR_OR_DIR,
    P_GAZE,
    P_TRUST,
    P_TURN,
    T_DOOR,
    T_EXIT,
    T_LEADER,
    T_LEADER_LAST,
    T_NONE,
    T_STAIR_DOWN,
    T_STAIR_UP,
    T_WAYPOINT,
    WALL,
)
from firescape.sim.kernels.sight import line_of_sight, march_ray
from firescape.sim.rng import uniform


@njit(cache=True, error_model="numpy")
def in_memory(memory, i, cell):
    for k in range(memory.shape[1]):
        if memory[i, k] == cell:
            return True
    return False


@njit(cache=True, error_model="numpy")
def near_memory(memory, i, x, y, cols, cs, radius):
    for k in range(memory.shape[1]):
        m = memory[i, k]
        if m >= 0:
            mx = (m % cols + 0.5) * cs
            my = (m // cols + 0.5) * cs
            if (mx - x) ** 2 + (my - y) ** 2 < radius * radius:
                return True
    return False


@njit(cache=True, error_model="numpy")
def push_memory(memory, memory_head, i, cell):
    if in_memory(memory, i, cell):
        return
    memory[i, memory_head[i]] = cell
    memory_head[i] = (memory_head[i] + 1) % memory.shape[1]


@njit(cache=True, error_model="numpy")
def chain_reaches_robot(old_leader_kind, old_leader_id, j, i):
    """Whether following person ``j`` would put ``i`` in a robot-led tree (no loop back to ``i``)."""
    for _ in range(old_leader_kind.shape[0] + 1):
        if j == i:
            return False
        k = old_leader_kind[j]
        if k == L_ROBOT:
            return True
        if k != L_HUMAN:
            return False
        j = old_leader_id[j]
    return False


@njit(cache=True, error_model="numpy")
def direction_ok(free, new, angle, heading, bar, tier):
    """Whether a ray is a candidate exploration direction in the given preference tier."""
    return candidate_ray(free, new, abs(angle_diff(angle, heading)) <= 0.55 * math.pi, bar, tier)


@njit(cache=True, error_model="numpy", inline="always")
def candidate_ray(free, new, ahead, bar, tier):
    """``direction_ok`` with its angle test already made: ``ahead``, whether the ray points within
    0.55 pi of the heading."""
    if free < 1.5 or free < bar:
        return False
    if tier == 2:
        return True
    if not new:
        return False
    return tier == 1 or ahead


@njit(cache=True, error_model="numpy")
def steer_to_door(cells_f, burning_f, x, y, door, cs, max_ratio, dist, queue):
    """Where to walk now to reach the seen door (flat cell ``door``) from (x, y): its centre if it is in
    plain sight, else the farthest cell in sight along a short path round the walls (a 4-connected
    breadth-first search from the door, over floor and plain doors, avoiding flames and other stair
    doors and exits). The path may be at most ``max_ratio`` times the straight distance plus 10
    cells; returns (False, x, y) when there is none that short, and the door is to be given up.

    ``dist`` and ``queue`` are scratch arrays of one floor's cell count.
    """
    rows, cols = cells_f.shape
    dr = door // cols
    dc = door % cols
    cx = (dc + 0.5) * cs
    cy = (dr + 0.5) * cs
    if line_of_sight(cells_f, x, y, cx, cy, cs):
        return True, cx, cy
    pr = min(rows - 1, max(0, int(y / cs)))
    pc = min(cols - 1, max(0, int(x / cs)))
    start = pr * cols + pc
    budget = int(max_ratio * math.hypot(x - cx, y - cy) / cs) + 10
    dist[:] = -1
    dist[door] = 0
    queue[0] = door
    head = 0
    tail = 1
    found = door == start
    kinds = cells_f.reshape(-1)
    burn = burning_f.reshape(-1)
    plane = rows * cols
    while head < tail and not found:
        k = queue[head]
        head += 1
        dk = dist[k]
        if dk >= budget:
            break
        kc = k % cols
        # the four neighbours in the order row + 1, row - 1, column + 1, column - 1 (flat indices)
        for m in range(4):
            if m == 0:
                q = k + cols
                if q >= plane:
                    continue
            elif m == 1:
                q = k - cols
                if q < 0:
                    continue
            elif m == 2:
                if kc + 1 >= cols:
                    continue
                q = k + 1
            else:
                if kc == 0:
                    continue
                q = k - 1
            if dist[q] >= 0:
                continue
            ct = kinds[q]
            if q != start and (ct == WALL or (ct != FLOOR and ct != DOOR) or burn[q]):
                continue
            dist[q] = dk + 1
            if q == start:
                found = True
                break
            queue[tail] = q
            tail += 1
    if not found:
        return False, x, y
    # down the distances from the person's cell; aim at the farthest step still in sight
    k = start
    wx = cx
    wy = cy
    for _ in range(12):
        if k == door:
            break
        kr = k // cols
        kc = k % cols
        nxt = -1
        for m in range(4):
            nr = kr + (1 if m == 0 else (-1 if m == 1 else 0))
            nc = kc + (1 if m == 2 else (-1 if m == 3 else 0))
            if nr < 0 or nc < 0 or nr >= rows or nc >= cols:
                continue
            q = nr * cols + nc
            if dist[q] >= 0 and dist[q] == dist[k] - 1:
                nxt = q
                break
        if nxt < 0:
            break
        px = (nxt % cols + 0.5) * cs
        py = (nxt // cols + 0.5) * cs
        if k != start and not line_of_sight(cells_f, x, y, px, py, cs):
            break
        wx = px
        wy = py
        k = nxt
    return True, wx, wy


@njit(cache=True, error_model="numpy")
def door_in_reach(door, door_mem, gx, gy, rx, ry, cols, cs, reach_m):
    """The first of the seen doors ``door`` and ``door_mem`` (flat cells, -1 for none) that lies
    within ``reach_m`` of (gx, gy) (the robot's goal) or of (rx, ry) (the robot); -1 if neither."""
    for k in range(2):
        d = door if k == 0 else door_mem
        if d < 0:
            continue
        dx = (d % cols + 0.5) * cs
        dy = (d // cols + 0.5) * cs
        if math.hypot(dx - gx, dy - gy) <= reach_m or math.hypot(dx - rx, dy - ry) <= reach_m:
            return d
    return -1


@njit(cache=True, error_model="numpy")
def angle_diff(a, b):
    d = (a - b) % (2.0 * math.pi)
    if d > math.pi:
        d -= 2.0 * math.pi
    return d


_PHASE = dict(cache=True, error_model="numpy", no_cpython_wrapper=True, no_cfunc_wrapper=True)


@njit(cache=True, error_model="numpy")
def look(
    i, tick_index, t_s, f, x, y, burning_f, seed, cs, cols, rows, plane, looks, n_rays, fov_rad,
    view_range_m, sign_range_m, stuck_time_s, side_glances, sign_near,
    mode, target_kind, target_cell, progress_t, heading, memory, kinds_all, burn_all, signs_all,
    ray_free, ray_angle, ray_cos, ray_sin,
):  # fmt: skip
    """What person ``i`` sees (think's first phase; its arrays come as arguments: a phase per person
    that read them from the TickState made the simulator about a third slower): rays over its field
    of view (round about, ``looks`` looks, for an explorer at a decision point), their free distances
    and angles written to ``ray_free`` and ``ray_angle`` (the angles' cosines and sines to ``ray_cos``
    and ``ray_sin``), and glances to either side for signs. ``sign_near``: whether an exit, a stair
    door or a sign of one lies within ``sign_range_m`` (``TickState.sign_in_range``); where none does,
    the rays end a cell past the view range and no glances are taken, which changes nothing they
    report: beyond the view range only those doors and signs would count.
    Returns (rays cast, the nearest exit, the nearest unremembered stair door down and up, a
    remembered stair door up, the unremembered and the remembered door with the longest view through
    it), cells or -1."""
    # --- rays: what lies in the field of view --------------------------------------------
    best_exit_d = INF
    best_exit = -1
    best_down_d = INF
    best_down = -1
    best_up_d = INF
    best_up = -1
    best_up_mem = -1
    best_door_d = INF
    best_door = -1
    best_old_door_d = INF
    best_old_door = -1
    # an explorer at a decision point looks round (``look_round_looks`` looks, evenly round);
    # otherwise one look ahead
    n_cones = 1
    if mode[i] == EXPLORER:
        tk = target_kind[i]
        if tk == T_NONE or tk == T_LEADER or tk == T_LEADER_LAST:
            n_cones = looks
        elif tk == T_WAYPOINT or tk == T_DOOR:
            tc = target_cell[i]
            patience = stuck_time_s * (3.0 if tk == T_DOOR else 1.0)  # queueing at a door takes time
            if burning_f[tc // cols, tc % cols] or t_s - progress_t[i] >= patience:
                n_cones = looks
    n_all = n_rays * n_cones
    # what every ray of this person shares (as cast_ray_flat computes it)
    gx = x / cs
    gy = y / cs
    gcx = int(math.floor(gx))
    gcy = int(math.floor(gy))
    limit = sign_range_m / cs
    reach_m = sign_range_m
    if not sign_near and view_range_m / cs + 1.0 < limit:
        # the free distance is capped at the view range, a door counts only within it, and a
        # flame only before what it hides: past it a ray here would report nothing that counts
        limit = view_range_m / cs + 1.0
        reach_m = view_range_m + cs
    base = f * plane
    # the gaze wanders by up to half a ray's spacing, so that what falls between two rays (a door
    # at a slant in a room's corner) is seen at one look or another
    gaze = 0.0
    if n_rays > 1:
        gaze = (uniform(seed, tick_index, i, P_GAZE) - 0.5) * fov_rad / (n_rays - 1)
    for k in range(n_all):
        cone = k // n_rays
        kk = k % n_rays
        a = heading[i] + gaze + cone * (2.0 * math.pi / n_cones)
        if n_rays > 1:
            a += -0.5 * fov_rad + fov_rad * kk / (n_rays - 1)
        ray_angle[k] = a
        ca = math.cos(a)
        sa = math.sin(a)
        ray_cos[k] = ca
        ray_sin[k] = sa
        free, flame_d, _, exit_d, exit_c, down_d, down_c, up_d, up_c, door_d, door_c = march_ray(
            kinds_all, burn_all, signs_all, base, rows, cols,
            gx, gy, gcx, gcy, ca, sa, limit, reach_m, cs,
        )  # fmt: skip
        if flame_d >= 0 and flame_d < free:
            free = flame_d
        if free > view_range_m:
            free = view_range_m
        ray_free[k] = free
        # a door counts as seen only if no flame lies before it
        d = exit_d
        if d >= 0 and (flame_d < 0 or d < flame_d) and d < best_exit_d:
            best_exit_d = d
            best_exit = exit_c
        d = down_d
        if d >= 0 and (flame_d < 0 or d < flame_d):
            cell = down_c
            if not in_memory(memory, i, cell) and d < best_down_d:
                best_down_d = d
                best_down = cell
        d = up_d
        if d >= 0 and (flame_d < 0 or d < flame_d):
            cell = up_c
            if not in_memory(memory, i, cell):
                if d < best_up_d:
                    best_up_d = d
                    best_up = cell
            else:
                best_up_mem = cell
        d = door_d
        if d >= 0 and (flame_d < 0 or d < flame_d):
            cell = door_c
            if d > 0.6 and d <= view_range_m:
                # the door with the longest view through it (a corridor rather than a cupboard)
                beyond = d - free
                if not in_memory(memory, i, cell):
                    if beyond < best_door_d:
                        best_door_d = beyond
                        best_door = cell
                elif beyond < best_old_door_d:
                    best_old_door_d = beyond
                    best_old_door = cell

    if n_cones == 1 and side_glances and sign_near:
        # glances to either side: exit and stair signs in the corner of one's eye
        for g in range(2):
            a = heading[i] + (0.5 * math.pi if g == 0 else -0.5 * math.pi)
            _, flame_d, _, exit_d, exit_c, down_d, down_c, up_d, up_c, _, _ = march_ray(
                kinds_all, burn_all, signs_all, base, rows, cols,
                gx, gy, gcx, gcy, math.cos(a), math.sin(a), limit, sign_range_m, cs,
            )  # fmt: skip
            d = exit_d
            if d >= 0 and (flame_d < 0 or d < flame_d) and d < best_exit_d:
                best_exit_d = d
                best_exit = exit_c
            d = down_d
            if d >= 0 and (flame_d < 0 or d < flame_d):
                cell = down_c
                if not in_memory(memory, i, cell) and d < best_down_d:
                    best_down_d = d
                    best_down = cell
            d = up_d
            if d >= 0 and (flame_d < 0 or d < flame_d):
                cell = up_c
                if not in_memory(memory, i, cell) and d < best_up_d:
                    best_up_d = d
                    best_up = cell

    return n_all, best_exit, best_down, best_up, best_up_mem, best_door, best_old_door


@njit(cache=True, error_model="numpy", inline="always")
def keeps_course(
    i, f, x, y, t_s, cs, cols, rows, stuck_time_s, burning_f, way_out_in_range,
    mode, target_kind, target_cell, progress_t,
):  # fmt: skip
    """Whether person ``i`` (at (x, y) on floor f, due to think) keeps its course whatever its rays
    would show, so that ``look`` can be skipped: an explorer walking to a waypoint or door that is
    neither burning nor stalled (it then looks ahead only, and keeps that target unless it sees an
    exit, or on an upper floor a stair door down, or finds a leader, which needs no rays), from a
    cell with no exit or exit sign (on an upper floor, no stair door down or its sign) within the
    rays' reach (``way_out_in_range``, ``Simulation``'s ``_way_out_in_range``). ``look`` has no
    other effect than its scratch arrays, so skipping it leaves every result as it was."""
    if mode[i] != EXPLORER:
        return False
    tk = target_kind[i]
    if tk != T_WAYPOINT and tk != T_DOOR:
        return False
    tc = target_cell[i]
    patience = stuck_time_s * (3.0 if tk == T_DOOR else 1.0)  # as ``look`` and ``think`` take it
    if burning_f[tc // cols, tc % cols] or t_s - progress_t[i] >= patience:
        return False
    pc = min(cols - 1, max(0, int(math.floor(x / cs))))
    pr = min(rows - 1, max(0, int(math.floor(y / cs))))
    return not way_out_in_range[f, pr, pc]


@njit(**_PHASE)
def leader_boxes(state, old_mode, old_team):
    """The cells that hold a possible human leader (a walking member of a robot-led team at the tick's
    start), per floor as a box of rows and columns: rows (r0, r1, c0, c1), columns floors; the leader
    search scans only its part of that."""
    n_floors, rows, cols = state.cells.shape
    plane = rows * cols
    lead_box = np.empty((4, n_floors), dtype=np.int64)
    lead_r0 = lead_box[0]
    lead_r1 = lead_box[1]
    lead_c0 = lead_box[2]
    lead_c1 = lead_box[3]
    lead_r0[:] = rows
    lead_r1[:] = -1
    lead_c0[:] = cols
    lead_c1[:] = -1
    for j in range(state.pos.shape[0]):
        k = state.cell_key[j]
        if k < 0 or old_mode[j] != FOLLOWER or old_team[j] < 0:
            continue
        fj = k // plane
        rj = (k - fj * plane) // cols
        cj = k % cols
        lead_r0[fj] = min(lead_r0[fj], rj)
        lead_r1[fj] = max(lead_r1[fj], rj)
        lead_c0[fj] = min(lead_c0[fj], cj)
        lead_c1[fj] = max(lead_c1[fj], cj)
    return lead_box


@njit(**_PHASE)
def steer_round_to_doors(state, tick_index):
    """A person making for a seen exit or stair door walks round what stands in the way (or gives the
    door up and explores on), rather than pressing against a wall in front of it."""
    cells = state.cells
    burning = state.burning
    pos = state.pos
    target = state.target
    target_kind = state.target_kind
    cs = state.cs
    # steer_to_door's distances and queue: the robots' planning scratch and the fire's candidate list
    # (spread_fire_cells), which hold nothing from one of their uses to the next
    path_dist = state.scratch.reshape(-1)
    path_queue = state.fire_cand[: cells.shape[1] * cells.shape[2]]
    for i in range(pos.shape[0]):
        if (
            state.status[i] != ACTIVE
            or (tick_index + i) % state.think_every != 0
            or state.mode[i] != EXPLORER
        ):
            continue
        tk = target_kind[i]
        if tk != T_EXIT and tk != T_STAIR_DOWN and tk != T_STAIR_UP:
            continue
        f = state.floor[i]
        tc = state.target_cell[i]
        ok, wx, wy = steer_to_door(
            cells[f],
            burning[f],
            pos[i, 0],
            pos[i, 1],
            tc,
            cs,
            state.door_path_max_ratio,
            path_dist,
            path_queue,
        )
        if not ok:
            push_memory(state.memory, state.memory_head, i, tc)
            target_kind[i] = T_NONE
            state.nav_robot[i] = -1
            continue
        if abs(wx - target[i, 0]) + abs(wy - target[i, 1]) > 0.5 * cs:
            state.progress_dist[i] = INF  # a new point to walk to: progress is measured afresh
        target[i, 0] = wx
        target[i, 1] = wy


@njit(**_PHASE)
def think(tick_index, t_s, state, old_mode, old_team, old_status, old_floor, old_leader_kind, old_leader_id):
    """Perception (ray casting, seeing leaders) and mode/target decisions for people due this tick.

    ``state``: the ``TickState``. Other people's mode, team, status, floor and leader are read from
    the ``old_*`` copies of those arrays, so every decision is made from the state at the start of
    the tick.
    """
    seed = state.seed
    think_every = state.think_every
    cs = state.cs
    cells = state.cells
    main_area = state.main_area
    burning = state.burning
    signs = state.signs
    pos = state.pos
    floor = state.floor
    status = state.status
    mode = state.mode
    heading = state.heading
    leader_kind = state.leader_kind
    leader_id = state.leader_id
    team_robot = state.team_robot
    leader_seen_t = state.leader_seen_t
    leader_last = state.leader_last
    target = state.target
    target_kind = state.target_kind
    target_cell = state.target_cell
    memory = state.memory
    progress_dist = state.progress_dist
    progress_t = state.progress_t
    nav_robot = state.nav_robot
    robot_pos = state.robot_pos
    robot_alive = state.robot_alive
    robot_cmd = state.robot_cmd
    cell_head = state.cell_head
    cell_next = state.cell_next
    way_out_in_range = state.way_out_in_range
    sign_in_range = state.sign_in_range
    fov_rad = state.fov_rad
    n_rays = state.n_rays
    view_range_m = state.view_range_m
    sign_range_m = state.sign_range_m
    follow_radius_m = state.follow_radius_m
    leader_grace_s = state.leader_grace_s
    door_preference = state.door_preference
    room_door_preference = state.room_door_preference
    stuck_time_s = state.stuck_time_s
    trust_probability = state.trust_probability
    team_release_m = state.team_release_m
    robot_goal = state.robot_goal
    robot_reached_prev = state.robot_reached_prev
    n = pos.shape[0]
    n_floors, rows, cols = cells.shape
    n_robots = robot_pos.shape[0]
    looks = max(1, state.look_round_looks)
    side_glances = state.side_glances
    # scratch space, in few allocations: the rays' free distances and angles and the remembered
    # cells' centres share one
    n_look = looks * n_rays
    mem_size = memory.shape[1]
    fbuf = np.empty(4 * n_look + 2 * mem_size)
    ray_free = fbuf[:n_look]
    ray_angle = fbuf[n_look : 2 * n_look]
    ray_cos = fbuf[2 * n_look : 3 * n_look]
    ray_sin = fbuf[3 * n_look : 4 * n_look]
    mem_x = fbuf[4 * n_look : 4 * n_look + mem_size]
    mem_y = fbuf[4 * n_look + mem_size :]
    ray_new = np.empty(2 * n_look, dtype=np.bool_)
    ray_ahead = ray_new[n_look:]
    kinds_all = cells.reshape(-1)
    burn_all = burning.reshape(-1)
    signs_all = signs.reshape(-1)
    plane = rows * cols
    # the cells that may hold a human leader, per floor as a box (leader_boxes)
    lead_box = leader_boxes(state, old_mode, old_team)
    lead_r0 = lead_box[0]
    lead_r1 = lead_box[1]
    lead_c0 = lead_box[2]
    lead_c1 = lead_box[3]
    for i in range(n):
        if status[i] != ACTIVE or (tick_index + i) % think_every != 0:
            continue
        f = floor[i]
        cells_f = cells[f]
        burning_f = burning[f]
        x = pos[i, 0]
        y = pos[i, 1]
        if mode[i] == EXPLORER and target_kind[i] == T_EXIT:
            # heading for an exit: nothing in view would change that while the door stays clear
            tc = target_cell[i]
            if not burning_f[tc // cols, tc % cols] and t_s - progress_t[i] < stuck_time_s:
                continue
        if keeps_course(i, f, x, y, t_s, cs, cols, rows, stuck_time_s, burning_f, way_out_in_range,
                        mode, target_kind, target_cell, progress_t):  # fmt: skip
            # walking on to a waypoint or door with no way out in sign range: nothing the rays could
            # see would change the decision (see ``keeps_course``), so none are cast
            n_all = 0
            best_exit = -1
            best_down = -1
            best_up = -1
            best_up_mem = -1
            best_door = -1
            best_old_door = -1
        else:
            pr = min(rows - 1, max(0, int(math.floor(y / cs))))
            pc = min(cols - 1, max(0, int(math.floor(x / cs))))
            n_all, best_exit, best_down, best_up, best_up_mem, best_door, best_old_door = look(
                i, tick_index, t_s, f, x, y, burning_f, seed, cs, cols, rows, plane, looks, n_rays, fov_rad,
                view_range_m, sign_range_m, stuck_time_s, side_glances, sign_in_range[f, pr, pc],
                mode, target_kind, target_cell, progress_t, heading, memory, kinds_all, burn_all, signs_all,
                ray_free, ray_angle, ray_cos, ray_sin,
            )  # fmt: skip
        if mode[i] == FOLLOWER:
            # --- follower: keep sight of the leader, obey the team's command ----------------
            r = team_robot[i]
            cmd = robot_cmd[r] if r >= 0 else -1
            match = -1
            match_kind = T_NONE
            if r >= 0 and robot_alive[r]:
                # the team stays with its robot until the door the robot leads to is in reach: near
                # the robot's goal or the robot itself, or anywhere in view once the robot is at its goal
                gx_m = (robot_goal[r] % cols + 0.5) * cs
                gy_m = (robot_goal[r] // cols + 0.5) * cs
                door_seen = -1
                door_seen_mem = -1
                if cmd == C_EXIT:
                    door_seen = best_exit
                    match_kind = T_EXIT
                elif cmd == C_DOWN and f > 0:
                    # never back down a remembered stair door: the one just come up by
                    door_seen = best_down
                    match_kind = T_STAIR_DOWN
                elif cmd == C_UP and f < n_floors - 1:
                    door_seen = best_up
                    door_seen_mem = best_up_mem
                    match_kind = T_STAIR_UP
                rx = robot_pos[r, 0]
                ry = robot_pos[r, 1]
                # a robot standing at its goal leads nowhere else: any matching door in view will do
                release_m = INF if robot_reached_prev[r] else team_release_m
                match = door_in_reach(door_seen, door_seen_mem, gx_m, gy_m, rx, ry, cols, cs, release_m)
            if match >= 0:
                mode[i] = EXPLORER
                leader_kind[i] = L_NONE
                leader_id[i] = -1
                team_robot[i] = -1
                nav_robot[i] = r
                target_kind[i] = match_kind
                target_cell[i] = match
                target[i, 0] = (match % cols + 0.5) * cs
                target[i, 1] = (match // cols + 0.5) * cs
                progress_dist[i] = INF
                progress_t[i] = t_s
                continue
            valid = False
            lx = 0.0
            ly = 0.0
            j = leader_id[i]
            if leader_kind[i] == L_ROBOT:
                if robot_alive[j] and j == f:
                    valid = True
                    lx = robot_pos[j, 0]
                    ly = robot_pos[j, 1]
            elif leader_kind[i] == L_HUMAN:
                if (
                    old_status[j] == ACTIVE
                    and old_mode[j] == FOLLOWER
                    and old_team[j] >= 0
                    and old_floor[j] == f
                    and chain_reaches_robot(old_leader_kind, old_leader_id, j, i)
                ):
                    valid = True
                    lx = pos[j, 0]
                    ly = pos[j, 1]
                    team_robot[i] = old_team[j]
            seen = False
            if valid:
                dl = math.hypot(lx - x, ly - y)
                if dl <= view_range_m and line_of_sight(cells_f, x, y, lx, ly, cs):
                    seen = True
                    leader_seen_t[i] = t_s
                    leader_last[i, 0] = lx
                    leader_last[i, 1] = ly
            # the grace period runs once the follower stands where the leader was last seen
            # (or after three grace periods of pursuit, if it cannot get there)
            lost_for = t_s - leader_seen_t[i]
            if seen or math.hypot(leader_last[i, 0] - x, leader_last[i, 1] - y) >= 0.5:
                progress_t[i] = t_s  # still on the leader's trail
            if t_s - max(leader_seen_t[i], progress_t[i]) > leader_grace_s or lost_for > 3.0 * leader_grace_s:
                mode[i] = EXPLORER
                leader_kind[i] = L_NONE
                leader_id[i] = -1
                team_robot[i] = -1
                target_kind[i] = T_NONE
            else:
                # in sight: keep a little behind; out of sight: walk to where it was last seen
                target_kind[i] = T_LEADER if seen else T_LEADER_LAST
                target[i, 0] = leader_last[i, 0]
                target[i, 1] = leader_last[i, 1]
                heading[i] = math.atan2(leader_last[i, 1] - y, leader_last[i, 0] - x)
                continue

        # --- explorer ------------------------------------------------------------------------
        if best_exit >= 0:
            if target_kind[i] != T_EXIT:
                progress_dist[i] = INF
                progress_t[i] = t_s
            target_kind[i] = T_EXIT
            target_cell[i] = best_exit
            target[i, 0] = (best_exit % cols + 0.5) * cs
            target[i, 1] = (best_exit // cols + 0.5) * cs
            continue
        # a robot or a member of a robot-led team within the follow radius; the robot's word counts
        # even for one making for a door chosen from a sign (not for one a robot sent to its door)
        best_leader_d = INF
        best_kind = L_NONE
        best_id = -1
        half_fov = 0.5 * fov_rad
        for r in range(n_robots if nav_robot[i] < 0 else 0):
            if robot_alive[r] and r == f:
                dxr = robot_pos[r, 0] - x
                dyr = robot_pos[r, 1] - y
                d = math.hypot(dxr, dyr)
                # a robot calls out to the people around it, so it is noticed from any side
                if d <= follow_radius_m:
                    if line_of_sight(cells_f, x, y, robot_pos[r, 0], robot_pos[r, 1], cs):
                        best_leader_d = d
                        best_kind = L_ROBOT
                        best_id = r
        if best_kind == L_NONE and nav_robot[i] < 0:
            reach = int(math.ceil(follow_radius_m / cs))
            pc = int(x / cs)
            pr = int(y / cs)
            for rr in range(max(lead_r0[f], pr - reach), min(lead_r1[f] + 1, pr + reach + 1)):
                for cc in range(max(lead_c0[f], pc - reach), min(lead_c1[f] + 1, pc + reach + 1)):
                    k = (f * rows + rr) * cols + cc
                    jn = cell_head[k]
                    while jn >= 0:
                        j = jn
                        jn = cell_next[j]
                        if j == i or old_mode[j] != FOLLOWER or old_team[j] < 0:
                            continue
                        if not chain_reaches_robot(old_leader_kind, old_leader_id, j, i):
                            continue
                        dxj = pos[j, 0] - x
                        dyj = pos[j, 1] - y
                        d = math.hypot(dxj, dyj)
                        if d > follow_radius_m or d >= best_leader_d:
                            continue
                        if abs(angle_diff(math.atan2(dyj, dxj), heading[i])) > half_fov:
                            continue
                        if line_of_sight(cells_f, x, y, pos[j, 0], pos[j, 1], cs):
                            best_leader_d = d
                            best_kind = L_HUMAN
                            best_id = j
        # whether this person trusts robots is drawn once for the episode
        trusts = trust_probability >= 1.0 or uniform(seed, 0, i, P_TRUST) < trust_probability
        if best_kind != L_NONE and trusts:
            mode[i] = FOLLOWER
            leader_kind[i] = best_kind
            leader_id[i] = best_id
            if best_kind == L_ROBOT:
                team_robot[i] = best_id
                leader_last[i, 0] = robot_pos[best_id, 0]
                leader_last[i, 1] = robot_pos[best_id, 1]
            else:
                team_robot[i] = old_team[best_id]
                leader_last[i, 0] = pos[best_id, 0]
                leader_last[i, 1] = pos[best_id, 1]
            leader_seen_t[i] = t_s
            nav_robot[i] = -1
            target_kind[i] = T_LEADER
            target[i, 0] = leader_last[i, 0]
            target[i, 1] = leader_last[i, 1]
            continue
        if target_kind[i] == T_EXIT or target_kind[i] == T_STAIR_DOWN or target_kind[i] == T_STAIR_UP:
            # committed to a door; keep it unless it has burnt off or progress stalled
            tc = target_cell[i]
            if not burning_f[tc // cols, tc % cols] and t_s - progress_t[i] < stuck_time_s:
                continue
            target_kind[i] = T_NONE
            nav_robot[i] = -1
        if f > 0 and best_down >= 0:
            target_kind[i] = T_STAIR_DOWN
            target_cell[i] = best_down
            target[i, 0] = (best_down % cols + 0.5) * cs
            target[i, 1] = (best_down // cols + 0.5) * cs
            progress_dist[i] = INF
            progress_t[i] = t_s
            continue
        # explore: keep a current waypoint/door unless reached, burnt or stalled
        if target_kind[i] == T_WAYPOINT or target_kind[i] == T_DOOR:
            tc = target_cell[i]
            patience = stuck_time_s * (3.0 if target_kind[i] == T_DOOR else 1.0)
            if not burning_f[tc // cols, tc % cols] and t_s - progress_t[i] < patience:
                continue
        # open directions whose end is not remembered, ahead rather than back where one came
        # from; if every one is remembered, memory is ignored
        longest_new = 0.0
        longest_new_ahead = 0.0
        longest = 0.0
        # the remembered cells' centres, once (as near_memory computes them)
        n_mem = 0
        for q in range(memory.shape[1]):
            m = memory[i, q]
            if m >= 0:
                mem_x[n_mem] = (m % cols + 0.5) * cs
                mem_y[n_mem] = (m // cols + 0.5) * cs
                n_mem += 1
        mem_radius = 2.5 * cs
        mem_r2 = mem_radius * mem_radius
        for k in range(n_all):
            if ray_free[k] < 1.5:
                ray_new[k] = False
                continue
            d = ray_free[k] - 0.7
            ex = x + d * ray_cos[k]
            ey = y + d * ray_sin[k]
            near = False
            for q in range(n_mem):
                if (mem_x[q] - ex) ** 2 + (mem_y[q] - ey) ** 2 < mem_r2:
                    near = True
                    break
            ray_new[k] = not near
            # pointing ahead: the angle test of ``direction_ok``, made once per ray
            ray_ahead[k] = abs(angle_diff(ray_angle[k], heading[i])) <= 0.55 * math.pi
            if ray_free[k] > longest:
                longest = ray_free[k]
            if ray_new[k]:
                if ray_free[k] > longest_new:
                    longest_new = ray_free[k]
                if ray_ahead[k] and ray_free[k] > longest_new_ahead:
                    longest_new_ahead = ray_free[k]
        # 0: ahead and new, 1: new, 2: anything open
        tier = 0 if longest_new_ahead > 0.0 else (1 if longest_new > 0.0 else 2)
        bar = 0.8 * (longest_new_ahead if tier == 0 else (longest_new if tier == 1 else longest))
        chosen = -1
        if longest > 0.0:
            n_ok = 0
            for k in range(n_all):
                if candidate_ray(ray_free[k], ray_new[k], ray_ahead[k], bar, tier):
                    n_ok += 1
            pick = int(uniform(seed, tick_index, i, P_DIRECTION) * n_ok)
            for k in range(n_all):
                if candidate_ray(ray_free[k], ray_new[k], ray_ahead[k], bar, tier):
                    if pick == 0:
                        chosen = k
                        break
                    pick -= 1
        # in a room one looks for the door out; in a corridor or hall, side doors lead into rooms
        p_door = room_door_preference if not main_area[f, int(y / cs), int(x / cs)] else door_preference
        if best_door >= 0 and uniform(seed, tick_index, i, P_DOOR_OR_DIR) < p_door:
            target_kind[i] = T_DOOR
            target_cell[i] = best_door
            target[i, 0] = (best_door % cols + 0.5) * cs
            target[i, 1] = (best_door // cols + 0.5) * cs
            progress_dist[i] = INF
            progress_t[i] = t_s
            continue
        if longest_new < 6.0 and best_old_door >= 0:
            # an enclosed space with nothing new in it: go back out through a known door
            target_kind[i] = T_DOOR
            target_cell[i] = best_old_door
            target[i, 0] = (best_old_door % cols + 0.5) * cs
            target[i, 1] = (best_old_door // cols + 0.5) * cs
            progress_dist[i] = INF
            progress_t[i] = t_s
            continue
        if chosen >= 0:
            d = ray_free[chosen] - 0.7
            ex = x + d * ray_cos[chosen]
            ey = y + d * ray_sin[chosen]
            target_kind[i] = T_WAYPOINT
            target[i, 0] = ex
            target[i, 1] = ey
            target_cell[i] = int(ey / cs) * cols + int(ex / cs)
            progress_dist[i] = INF
            progress_t[i] = t_s
        elif best_door >= 0:
            target_kind[i] = T_DOOR
            target_cell[i] = best_door
            target[i, 0] = (best_door % cols + 0.5) * cs
            target[i, 1] = (best_door // cols + 0.5) * cs
            progress_dist[i] = INF
            progress_t[i] = t_s
        else:
            # nothing new in view: look left, right or behind, and decide again at the next look
            target_kind[i] = T_NONE
            u = uniform(seed, tick_index, i, P_TURN)
            turn = 0.5 * math.pi if u < 0.4 else (-0.5 * math.pi if u < 0.8 else math.pi)
            heading[i] = heading[i] + turn
    steer_round_to_doors(state, tick_index)
