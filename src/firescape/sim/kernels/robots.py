"""Robots: distance fields over the fire-free main area (breadth-first search), planning round the
flames, and each robot's move along its field with its events (reached, near fire, destroyed).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from firescape.sim.kernels.constants import INF


@njit(cache=True, error_model="numpy")
def bfs_field(passable, start_r, start_c, field):
    """4-connected BFS distances (in cells) from one cell over ``passable``; -1 where unreached.

    Both arrays must be C-contiguous. Distances do not depend on the order of the search; cells
    are walked by flat index, ``field`` holding -2 for closed cells while it runs.
    """
    rows, cols = passable.shape
    n = rows * cols
    open_flat = passable.reshape(-1)
    dist = field.reshape(-1)
    start = start_r * cols + start_c
    if not open_flat[start]:
        dist[:] = -1
        return
    for k in range(n):
        dist[k] = -1 if open_flat[k] else -2
    queue = np.empty(n, dtype=np.int32)
    queue[0] = start
    dist[start] = 0
    head = 0
    tail = 1
    last_row = n - cols
    while head < tail:
        k = queue[head]
        head += 1
        d = dist[k] + 1
        c = k % cols
        if k < last_row and dist[k + cols] == -1:
            dist[k + cols] = d
            queue[tail] = k + cols
            tail += 1
        if k >= cols and dist[k - cols] == -1:
            dist[k - cols] = d
            queue[tail] = k - cols
            tail += 1
        if c + 1 < cols and dist[k + 1] == -1:
            dist[k + 1] = d
            queue[tail] = k + 1
            tail += 1
        if c > 0 and dist[k - 1] == -1:
            dist[k - 1] = d
            queue[tail] = k - 1
            tail += 1
    for k in range(n):
        if dist[k] == -2:
            dist[k] = -1


@njit(cache=True, error_model="numpy")
def _passable(main_f, burning_f, clearance, rr, rc):
    """Main-area cells clear of flames (and of cells within ``clearance`` cells of one), plus the
    robot's own cell (rr, rc)."""
    rows, cols = main_f.shape
    danger = burning_f.copy()
    for _ in range(clearance):
        grown = danger.copy()
        for r in range(rows):
            for c in range(cols):
                if danger[r, c]:
                    for r2 in range(max(0, r - 1), min(rows, r + 2)):
                        for c2 in range(max(0, c - 1), min(cols, c + 2)):
                            grown[r2, c2] = True
        danger = grown
    passable = np.empty((rows, cols), dtype=np.bool_)
    for r in range(rows):
        for c in range(cols):
            passable[r, c] = main_f[r, c] and not danger[r, c]
    passable[rr, rc] = True
    return passable


@njit(cache=True, error_model="numpy")
def close_round_flame(open_f, field_f, clearance, r, c):
    """A flame at (r, c): close the open planning cells within ``clearance`` cells of it.

    ``open_f`` holds the main-area cells with no flame within ``clearance`` cells (what
    ``_passable`` computes, without the robot's own cell forced open), kept up to date flame by
    flame. Returns whether a closed cell was reached by ``field_f`` (the robot's current field),
    i.e. whether the next replan can build a different field."""
    rows, cols = open_f.shape
    touched = False
    for rr in range(max(0, r - clearance), min(rows, r + clearance + 1)):
        for cc in range(max(0, c - clearance), min(cols, c + clearance + 1)):
            if open_f[rr, cc]:
                open_f[rr, cc] = False
                if field_f[rr, cc] >= 0:
                    touched = True
    return touched


@njit(cache=True, error_model="numpy")
def plan_robot(main_f, open_f, burning_f, robot_x, robot_y, goal_r, goal_c, cs, clearance, field, scratch):
    """Distance field towards the goal cell over fire-free main-area cells.

    Cells within ``clearance`` cells of a flame are avoided too while that still reaches the goal
    (``open_f``: the main-area cells clear of them, see ``close_round_flame``; the robot's own cell
    is opened for the plan and closed again after). If the goal cannot be reached from the robot's
    cell, the goal becomes the reachable cell nearest to it. Returns the flat index of the goal
    actually used (-1 if the robot is boxed in) and whether the field is the usual one: from the
    goal over the open cells with the robot's cell forced open, reaching the robot.
    """
    rows, cols = main_f.shape
    rr = min(rows - 1, max(0, int(robot_y / cs)))
    rc = min(cols - 1, max(0, int(robot_x / cs)))
    forced = not open_f[rr, rc]
    open_f[rr, rc] = True
    goal, usual = _plan_over(main_f, open_f, burning_f, rr, rc, goal_r, goal_c, clearance, field, scratch)
    if forced:
        open_f[rr, rc] = False
    return goal, usual


@njit(cache=True, error_model="numpy")
def _plan_over(main_f, passable, burning_f, rr, rc, goal_r, goal_c, clearance, field, scratch):
    rows, cols = main_f.shape
    # the usual case first: the goal's field reaches the robot (reachability is symmetric), and is
    # then the field that the full search below would build
    if passable[goal_r, goal_c]:
        bfs_field(passable, goal_r, goal_c, field)
        if field[rr, rc] >= 0:
            return goal_r * cols + goal_c, True
    bfs_field(passable, rr, rc, scratch)
    if clearance > 0 and not (passable[goal_r, goal_c] and scratch[goal_r, goal_c] >= 0):
        passable = _passable(main_f, burning_f, 0, rr, rc)
        bfs_field(passable, rr, rc, scratch)
    if not (passable[goal_r, goal_c] and scratch[goal_r, goal_c] >= 0):
        best = -1
        best_d = INF
        for r in range(rows):
            for c in range(cols):
                if scratch[r, c] >= 0:
                    d = (r - goal_r) ** 2 + (c - goal_c) ** 2
                    if d < best_d:
                        best_d = d
                        best = r * cols + c
        if best < 0:
            field[:] = -1
            return -1, False
        goal_r = best // cols
        goal_c = best % cols
    bfs_field(passable, goal_r, goal_c, field)
    return goal_r * cols + goal_c, False


@njit(cache=True, error_model="numpy", no_cpython_wrapper=True, no_cfunc_wrapper=True)
def move_robots(state):
    """Move each live robot one tick along its distance field and raise its events.

    ``fire_changed[f]``: 0 no new flame on floor f this tick, 1 new flames, 2 new flames that closed
    a cell robot f's field reached. ``robot_plan_cell[r]``: the cell robot r's field was planned
    from (forced open), or -1 when its next replan must run (before the first plan, after one that
    was not the usual one, after flames closed a cell its field reached). A replan that would build
    the same field is skipped: the open cells have only lost cells the field did not reach, the
    robot's planning cell is the same or open anyway, and the field reaches the robot where it is
    now. (The cells a field reaches are exactly the cells its shortest paths use.)"""
    dt = state.dt
    cs = state.cs
    cells = state.cells
    main_area = state.main_area
    burning = state.burning
    robot_pos = state.robot_pos
    robot_alive = state.robot_alive
    robot_goal = state.robot_goal
    robot_field = state.robot_field
    robot_dirty = state.robot_dirty
    robot_plan_wait = state.robot_plan_wait
    robot_plan_cell = state.robot_plan_cell
    robot_open = state.robot_open
    robot_near_fire = state.robot_near_fire
    robot_reached_prev = state.robot_reached_prev
    speed = state.robot_speed
    fire_radius_m = state.robot_fire_radius_m
    reach_m = state.robot_reach_m
    clearance = state.robot_fire_clearance
    fire_changed = state.fire_changed
    ev_reached = state.ev_reached
    ev_fire = state.ev_fire
    ev_destroyed = state.ev_destroyed
    scratch = state.scratch
    n_robots = robot_pos.shape[0]
    n_floors, rows, cols = cells.shape
    for r in range(n_robots):
        ev_reached[r] = False
        ev_fire[r] = False
        ev_destroyed[r] = False
        if not robot_alive[r]:
            continue
        f = r
        x = robot_pos[r, 0]
        y = robot_pos[r, 1]
        pr = min(rows - 1, max(0, int(y / cs)))
        pc = min(cols - 1, max(0, int(x / cs)))
        # destroyed: its cell burns, or every main-area neighbour burns
        trapped = burning[f, pr, pc]
        if not trapped:
            n_open = 0
            n_main = 0
            for dr in range(-1, 2):
                for dc in range(-1, 2):
                    if dr == 0 and dc == 0:
                        continue
                    rr = pr + dr
                    cc = pc + dc
                    if 0 <= rr < rows and 0 <= cc < cols and main_area[f, rr, cc]:
                        n_main += 1
                        if not burning[f, rr, cc]:
                            n_open += 1
            trapped = n_main > 0 and n_open == 0
        if trapped:
            robot_alive[r] = False
            ev_destroyed[r] = True
            continue
        # a new target plans at once; new flames replan within a few ticks, at once if close by
        if fire_changed[f] and robot_plan_wait[r] < 0:
            robot_plan_wait[r] = 4
        if fire_changed[f] == 2:
            robot_plan_cell[r] = -1
        if robot_plan_wait[r] > 0:
            robot_plan_wait[r] -= 1
            for dr in range(-1, 2):
                for dc in range(-1, 2):
                    if 0 <= pr + dr < rows and 0 <= pc + dc < cols and burning[f, pr + dr, pc + dc]:
                        robot_plan_wait[r] = 0
        if robot_dirty[r] or robot_plan_wait[r] == 0:
            robot_plan_wait[r] = -1
            here_cell = pr * cols + pc
            last = robot_plan_cell[r]
            same = (
                not robot_dirty[r]
                and last >= 0
                and robot_field[r, pr, pc] >= 0
                and (last == here_cell or robot_open[f, last // cols, last % cols])
            )
            if not same:
                goal = robot_goal[r]
                _, usual = plan_robot(
                    main_area[f],
                    robot_open[f],
                    burning[f],
                    x,
                    y,
                    goal // cols,
                    goal % cols,
                    cs,
                    clearance,
                    robot_field[r],
                    scratch,
                )
                robot_plan_cell[r] = here_cell if usual else -1
            robot_dirty[r] = False
        field = robot_field[r]
        goal_x = x
        goal_y = y
        here = field[pr, pc]
        if here == 0:
            # in the goal cell: head for its centre
            goal_x = (pc + 0.5) * cs
            goal_y = (pr + 0.5) * cs
        elif here > 0:
            best = here
            br = pr
            bc = pc
            for dr in range(-1, 2):
                for dc in range(-1, 2):
                    if dr == 0 and dc == 0:
                        continue
                    rr = pr + dr
                    cc = pc + dc
                    if not (0 <= rr < rows and 0 <= cc < cols):
                        continue
                    v = field[rr, cc]
                    if v < 0:
                        continue
                    if dr != 0 and dc != 0 and (field[pr + dr, pc] < 0 or field[pr, pc + dc] < 0):
                        continue
                    if v < best:
                        best = v
                        br = rr
                        bc = cc
            goal_x = (bc + 0.5) * cs
            goal_y = (br + 0.5) * cs
        dxg = goal_x - x
        dyg = goal_y - y
        dist = math.hypot(dxg, dyg)
        step = speed * dt
        if dist > 1e-9:
            if step >= dist:
                x = goal_x
                y = goal_y
            else:
                x += dxg / dist * step
                y += dyg / dist * step
        robot_pos[r, 0] = x
        robot_pos[r, 1] = y
        nr = min(rows - 1, max(0, int(y / cs)))
        nc = min(cols - 1, max(0, int(x / cs)))
        if field[nr, nc] == 0:
            reached = math.hypot(x - (nc + 0.5) * cs, y - (nr + 0.5) * cs) <= reach_m
        else:
            reached = here < 0 and field[nr, nc] < 0  # boxed in: nothing to do until a new target
        if reached and not robot_reached_prev[r]:
            ev_reached[r] = True
        robot_reached_prev[r] = reached
        # a flame within fire_radius_m of the robot
        near = False
        reach = int(math.ceil(fire_radius_m / cs))
        pr = min(rows - 1, max(0, int(y / cs)))
        pc = min(cols - 1, max(0, int(x / cs)))
        for rr in range(max(0, pr - reach), min(rows, pr + reach + 1)):
            for cc in range(max(0, pc - reach), min(cols, pc + reach + 1)):
                if burning[f, rr, cc]:
                    qx = min(max(x, cc * cs), (cc + 1) * cs)
                    qy = min(max(y, rr * cs), (rr + 1) * cs)
                    if math.hypot(x - qx, y - qy) <= fire_radius_m:
                        near = True
        if near and not robot_near_fire[r]:
            ev_fire[r] = True
        robot_near_fire[r] = near
