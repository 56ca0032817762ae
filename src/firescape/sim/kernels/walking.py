"""Walking, bodies and walls: the grid-cell index of the people, each person's step (the
collision-free speed model of Tordeux, Chraibi and Seyfried 2016, with flame avoidance), the exits'
outward directions, and placing bodies apart at the start.

Each walking person i with a goal has a desired direction e0 (towards the goal, bent away from
flames). Its direction of motion is

    e = normalised(e0 + sum_j a exp((l - d_ij) / D) n_ji + sum_walls b exp((r - d_iw) / Dw) n_wi)

with l = 2 r (two body radii), n_ji the unit vector from neighbour j to i and n_wi from the nearest
point of a wall cell to i; its speed is

    v = min(v0_i, max(0, s / T))

where s is the free gap (centre distance less l) to the nearest neighbour ahead whose centre lies
within l of the line of motion, T the time gap and v0_i the person's free walking speed: the speed
falls with the local density through the spacing itself (in a queue of spacing d, v = (d - l) / T),
so no separate density-speed law is applied. A person never walks into the gap it needs, nor takes
a step that ends closer than l to a body it was not already closer to; two people who step towards
one another in the same tick and end closer than l are pushed apart once (``separate_overlaps``).
Walls stay hard (``push_out_of_walls``).

Right of way: only a neighbour nearer to the walker's goal than the walker itself is in its way
(counts for the gap ahead and the no-step-into-a-body test; ``nearer_goal``). Without it two people
converging on one gap each found the other in their corridor and each waited for the other; in a
crowd pressed against a narrow exit such waits closed into arches from wall to wall across the
opening, every member waiting on a neighbour that waited on it, and the crowd behind froze for good
(600 people, 30 x 20 m, two 1 m exits: 90-400 out). With it, in a ring of waits among people
making for one goal the member nearest to it waits on no one: it steps, the one it presses is
pushed aside (``separate_overlaps``), and the arch gives. Walking behind someone is unchanged: the
one ahead is nearer the goal.

Neighbours are the people within l + v0_i T (beyond that a neighbour neither changes the speed nor,
to any measurable extent, the direction). People with no goal, or at their goal, stand still unless
a body or wall overlaps theirs; then they step out along the repulsion.

Exits: a person leaves the building once their centre has passed the middle of an exit cell
towards the outside (``exit_dir``), so an exit in a wall line holds bodies like a door.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from firescape.sim.kernels.constants import (
    ACTIVE,
    EXIT,
    INF,
    P_SPAWN_CELL,
    P_SPAWN_X,
    P_SPAWN_Y,
    T_DOOR,
    T_EXIT,
    T_LEADER,
    T_NONE,
    T_WAYPOINT,
    WALL,
)
from firescape.sim.kernels.decisions import push_memory
from firescape.sim.rng import uniform


@njit(cache=True, error_model="numpy")
def nearest_cell(rows, cols, cs, x, y):
    """The index k of the cell (rows[k], cols[k]) whose centre is nearest to (x, y); the first one
    of equally near cells."""
    best = 0
    best_d = INF
    for k in range(rows.shape[0]):
        dx = (cols[k] + 0.5) * cs - x
        dy = (rows[k] + 0.5) * cs - y
        d = dx * dx + dy * dy
        if d < best_d:
            best_d = d
            best = k
    return best


@njit(cache=True, error_model="numpy")
def build_cell_index(
    pos, floor, status, n_floors, rows, cols, cs, cell_head, cell_count, cell_next, cell_key
):
    """ACTIVE people by grid cell: the people in flat cell k are ``j = cell_head[k]``, then
    ``j = cell_next[j]`` until -1, in increasing index order; ``cell_count[k]`` counts them.

    ``cell_head`` (all -1) and ``cell_count`` (all 0) persist between calls: ``cell_key[i]`` (the
    cell person i was filed under, -1 if none) lets only the cells used last time be cleared.
    """
    n = pos.shape[0]
    for i in range(n):
        k = cell_key[i]
        if k >= 0:
            cell_head[k] = -1
            cell_count[k] = 0
    # walking backwards, so that each cell's list runs in increasing index order
    for i in range(n - 1, -1, -1):
        if status[i] != ACTIVE:
            cell_key[i] = -1
            continue
        c = min(cols - 1, max(0, int(pos[i, 0] / cs)))
        r = min(rows - 1, max(0, int(pos[i, 1] / cs)))
        k = (floor[i] * rows + r) * cols + c
        cell_key[i] = k
        cell_next[i] = cell_head[k]
        cell_head[k] = i
        cell_count[k] += 1


@njit(cache=True, error_model="numpy", no_cpython_wrapper=True, no_cfunc_wrapper=True)
def move_people(t_s, state):
    """Walk every active person one tick (``walk_people`` with the ``TickState``'s arrays and
    settings). Reads ``pos``; writes ``new_pos``."""
    n_floors, rows, cols = state.cells.shape
    walk_people_on(
        state.dt, t_s, state.cs, state.cells, state.burning, state.exit_dir, state.pos, state.floor,
        state.status, state.heading, state.speed_free, state.target, state.target_kind,
        state.target_cell, state.memory, state.memory_head, state.progress_dist, state.progress_t,
        state.cell_head, state.cell_count, state.cell_next, state.near_solid, state.radius,
        state.follow_distance_m, state.flame_radius_m, state.time_gap_s, state.neighbour_repulsion,
        state.neighbour_repulsion_range_m, state.wall_repulsion, state.wall_repulsion_range_m,
        state.nbr, state.new_pos, floors_burning(state.burning, state.burn_words, n_floors, rows * cols),
    )  # fmt: skip


@njit(cache=True, error_model="numpy")
def floors_burning(burning, burn_words, n_floors, plane):
    """Per floor, whether a cell of it may burn: False only where none does. ``burn_words``: the
    burning cells' bytes as uint64 words (``spread_fire_cells``), read eight cells at a time (a word
    across two floors counts for both); an empty array reads ``burning`` cell by cell."""
    out = np.zeros(n_floors, dtype=np.bool_)
    flat = burning.reshape(-1)
    use_words = burn_words.size * 8 >= n_floors * plane
    for f in range(n_floors):
        if use_words:
            for w in range((f * plane) // 8, ((f + 1) * plane + 7) // 8):
                if burn_words[w] != 0:
                    out[f] = True
                    break
        else:
            for k in range(f * plane, (f + 1) * plane):
                if flat[k]:
                    out[f] = True
                    break
    return out


@njit(cache=True, error_model="numpy")
def push_out_of_walls(cells, near_solid, f, x, y, radius, cs):
    """Move a body of ``radius`` at (x, y) on floor f out of the wall cells (and the grid's edge)
    around it.

    ``near_solid[f, r, c]``: some cell of the 3 x 3 block round (r, c) is a wall or off the grid
    (nothing to push from otherwise; a pass that moves nothing ends the loop, as the rest would
    repeat it).
    """
    _, rows, cols = cells.shape
    for _ in range(3):
        pc = int(math.floor(x / cs))
        pr = int(math.floor(y / cs))
        if 0 <= pr < rows and 0 <= pc < cols and not near_solid[f, pr, pc]:
            break
        moved = False
        for rr in range(pr - 1, pr + 2):
            for cc in range(pc - 1, pc + 2):
                solid = rr < 0 or cc < 0 or rr >= rows or cc >= cols
                if not solid:
                    solid = cells[f, rr, cc] == WALL
                if not solid:
                    continue
                qx = min(max(x, cc * cs), (cc + 1) * cs)
                qy = min(max(y, rr * cs), (rr + 1) * cs)
                ddx = x - qx
                ddy = y - qy
                if ddx * ddx + ddy * ddy > radius * radius * (1.0 + 1e-6):
                    continue  # certainly clear of this wall, whatever hypot's rounding
                d = math.hypot(ddx, ddy)
                if d < radius and d > 1e-9:
                    x += ddx / d * (radius - d)
                    y += ddy / d * (radius - d)
                    moved = True
        if not moved:
            break
    return x, y


@njit(cache=True, error_model="numpy")
def touching(i, x, y, f, pr, pc, pos, cells, near_solid, cell_head, cell_next, l2, hz2, reach, radius, cs):
    """Whether a body (closer than ``l2``, among the neighbours within ``sqrt(hz2)`` in the cells
    within ``reach`` of (pr, pc)) or a wall or the grid's edge (closer than ``radius``) overlaps that
    of person i at (x, y) on floor f: ``walk_people``'s overlap test, with its arithmetic, without the
    repulsions."""
    _, rows, cols = cells.shape
    for rr in range(max(0, pr - reach), min(rows, pr + reach + 1)):
        for cc in range(max(0, pc - reach), min(cols, pc + reach + 1)):
            jn = cell_head[(f * rows + rr) * cols + cc]
            while jn >= 0:
                j = jn
                jn = cell_next[j]
                if j == i:
                    continue
                ddx = x - pos[j, 0]
                ddy = y - pos[j, 1]
                d2 = ddx * ddx + ddy * ddy
                if d2 >= hz2:
                    continue
                if math.sqrt(d2) < l2:
                    return True
    if near_solid[f, pr, pc]:
        for rr in range(pr - 1, pr + 2):
            for cc in range(pc - 1, pc + 2):
                solid = rr < 0 or cc < 0 or rr >= rows or cc >= cols
                if not solid:
                    solid = cells[f, rr, cc] == WALL
                if not solid:
                    continue
                qx = min(max(x, cc * cs), (cc + 1) * cs)
                qy = min(max(y, rr * cs), (rr + 1) * cs)
                d = math.hypot(x - qx, y - qy)
                if d >= 1e-9 and d < radius:
                    return True
    return False


@njit(cache=True, error_model="numpy")
def nearer_goal(rel_x, rel_y, x, y, gx, gy, dist):
    """Whether the neighbour at (x + rel_x, y + rel_y) is nearer to the goal (gx, gy) than the
    walker at (x, y), ``dist`` from it: only such a neighbour is in the walker's way."""
    return math.hypot(gx - x - rel_x, gy - y - rel_y) < dist


@njit(cache=True, error_model="numpy", inline="always")
def walk_wish(
    i, x, y, f, tk, t_s, cs, cells, exit_dir, heading, target, target_kind, target_cell, memory,
    memory_head, progress_dist, progress_t, follow_distance_m,
):  # fmt: skip
    """``walk_people``'s first phase for person i at (x, y) on floor f with target kind ``tk``:
    the wish, before the flames bend it. Returns ``(want, ux, uy, dist, stop_at, gx, gy)``: whether
    it wants to walk, the unit direction to its goal (gx, gy) ``dist`` away, and the distance it stops
    short at. Arriving at a waypoint or door updates the target bookkeeping."""
    _, rows, cols = cells.shape
    want = False
    ux = 0.0
    uy = 0.0
    dist = 0.0
    stop_at = 0.0
    gx = x
    gy = y
    if tk != T_NONE:
        gx = target[i, 0]
        gy = target[i, 1]
        if tk == T_EXIT:
            # walk on through the exit, towards its outer edge
            tc = target_cell[i]
            gx += exit_dir[f, tc // cols, tc % cols, 0] * 0.5 * cs
            gy += exit_dir[f, tc // cols, tc % cols, 1] * 0.5 * cs
        dxt = gx - x
        dyt = gy - y
        dist = math.hypot(dxt, dyt)
        stop_at = follow_distance_m if tk == T_LEADER else (0.0 if tk == T_EXIT else 0.05)
        arrived = False
        if tk == T_WAYPOINT or tk == T_DOOR:
            if dist < 0.45 * cs:
                arrived = True
                push_memory(memory, memory_head, i, target_cell[i])
                if tk == T_DOOR:
                    # walk on through the doorway instead of stopping in it
                    ahead = 1.2 * cs
                    target_kind[i] = T_WAYPOINT
                    hx = math.cos(heading[i])
                    hy = math.sin(heading[i])
                    nx = target[i, 0] + hx * ahead
                    ny = target[i, 1] + hy * ahead
                    nc = int(nx / cs)
                    nr = int(ny / cs)
                    if 0 <= nr < rows and 0 <= nc < cols and cells[f, nr, nc] != WALL:
                        target[i, 0] = nx
                        target[i, 1] = ny
                        target_cell[i] = nr * cols + nc
                        progress_dist[i] = INF
                        progress_t[i] = t_s
                    else:
                        target_kind[i] = T_NONE
                else:
                    target_kind[i] = T_NONE
        if not arrived:
            if dist + 0.25 < progress_dist[i]:
                progress_dist[i] = dist
                progress_t[i] = t_s
            if dist > stop_at and dist > 1e-9:
                want = True
                ux = dxt / dist
                uy = dyt / dist
    return want, ux, uy, dist, stop_at, gx, gy


@njit(cache=True, error_model="numpy", inline="always")
def steer_round_flames(x, y, f, pr, pc, ux, uy, cs, burning, flame_radius_m, flame_far2):
    """The wish (ux, uy) of a walker at (x, y) in cell (pr, pc) of floor f, bent away from the
    burning cells within ``flame_radius_m`` (``flame_far2``: its square, a little widened); the unit
    direction, unchanged where no flame is that near."""
    _, rows, cols = burning.shape
    fx = 0.0
    fy = 0.0
    reach = int(math.ceil(flame_radius_m / cs))
    for rr in range(max(0, pr - reach), min(rows, pr + reach + 1)):
        for cc in range(max(0, pc - reach), min(cols, pc + reach + 1)):
            if burning[f, rr, cc]:
                qx = min(max(x, cc * cs), (cc + 1) * cs)
                qy = min(max(y, rr * cs), (rr + 1) * cs)
                ddx = x - qx
                ddy = y - qy
                if ddx * ddx + ddy * ddy > flame_far2:
                    continue  # certainly outside the radius, whatever hypot's rounding
                dd = math.hypot(ddx, ddy)
                if dd < flame_radius_m:
                    w = (flame_radius_m - dd) / flame_radius_m
                    if dd > 1e-6:
                        fx += w * ddx / dd
                        fy += w * ddy / dd
    if fx != 0.0 or fy != 0.0:
        # steer round the flames: keep the part of the wish that does not point into them
        ux += 1.5 * fx
        uy += 1.5 * fy
        norm = math.hypot(ux, uy)
        if norm > 1e-9:
            ux /= norm
            uy /= norm
    return ux, uy


@njit(cache=True, error_model="numpy", inline="always")
def neighbour_repulsion(
    i, x, y, f, pr, pc, pos, cells, cell_head, cell_next, l2, hz2, reach, nb_strength, nb_range_m, nbr
):  # fmt: skip
    """``walk_people``'s second phase, the people: the summed repulsion (rx, ry) on person i at
    (x, y) from the neighbours closer than ``sqrt(hz2)`` in the cells within ``reach`` of (pr, pc),
    whether one overlaps (closer than ``l2``), and how many there are, ``k_n``. Writes
    ``nbr[:k_n]``: each neighbour's vector from i and distance. Returns ``(rx, ry, overlap, k_n)``."""
    _, rows, cols = cells.shape
    rx = 0.0
    ry = 0.0
    overlap = False
    k_n = 0
    for rr in range(max(0, pr - reach), min(rows, pr + reach + 1)):
        for cc in range(max(0, pc - reach), min(cols, pc + reach + 1)):
            jn = cell_head[(f * rows + rr) * cols + cc]
            while jn >= 0:
                j = jn
                jn = cell_next[j]
                if j == i:
                    continue
                ddx = x - pos[j, 0]
                ddy = y - pos[j, 1]
                d2 = ddx * ddx + ddy * ddy
                if d2 >= hz2:
                    continue
                d = math.sqrt(d2)
                if d < 1e-9:
                    # coincident: apart along a direction fixed by the pair's order
                    ang = 0.7 * (i - j)
                    ddx = math.cos(ang)
                    ddy = math.sin(ang)
                else:
                    ddx /= d
                    ddy /= d
                if d < l2:
                    overlap = True
                w = nb_strength * math.exp((l2 - d) / nb_range_m)
                rx += w * ddx
                ry += w * ddy
                # kept for the gap ahead: the vector from i to j and the distance
                nbr[k_n, 0] = -ddx * d
                nbr[k_n, 1] = -ddy * d
                nbr[k_n, 2] = d
                k_n += 1
    return rx, ry, overlap, k_n


@njit(cache=True, error_model="numpy", inline="always")
def wall_repulsion(x, y, f, pr, pc, cells, near_solid, radius, cs, wall_strength, wall_range_m):
    """``walk_people``'s second phase, the walls: the summed repulsion (wx, wy) on a body of
    ``radius`` at (x, y) in cell (pr, pc) of floor f from the wall cells (and the grid's edge)
    around it, and whether one overlaps it. Returns ``(wx, wy, overlap)``."""
    _, rows, cols = cells.shape
    overlap = False
    wx = 0.0
    wy = 0.0
    if near_solid[f, pr, pc]:
        for rr in range(pr - 1, pr + 2):
            for cc in range(pc - 1, pc + 2):
                solid = rr < 0 or cc < 0 or rr >= rows or cc >= cols
                if not solid:
                    solid = cells[f, rr, cc] == WALL
                if not solid:
                    continue
                qx = min(max(x, cc * cs), (cc + 1) * cs)
                qy = min(max(y, rr * cs), (rr + 1) * cs)
                ddx = x - qx
                ddy = y - qy
                d = math.hypot(ddx, ddy)
                if d < 1e-9:
                    continue
                if d < radius:
                    overlap = True
                w = wall_strength * math.exp((radius - d) / wall_range_m)
                wx += w * ddx / d
                wy += w * ddy / d
    return wx, wy, overlap


@njit(cache=True, error_model="numpy", inline="always")
def gap_ahead(nbr, k_n, ex, ey, want, x, y, gx, gy, dist, l2):
    """``walk_people``'s third phase: the free gap (centre distance less ``l2``) to the nearest of
    the ``k_n`` neighbours in ``nbr`` ahead along the unit direction (ex, ey) whose centre lies
    within ``l2`` of the line of motion; for a walker (``want``) at (x, y) with goal (gx, gy)
    ``dist`` away, only neighbours nearer that goal count. ``INF`` where there is none."""
    gap = INF
    for q in range(k_n):
        along = nbr[q, 0] * ex + nbr[q, 1] * ey
        if along < 0.0:
            continue
        side = nbr[q, 0] * ey - nbr[q, 1] * ex
        if abs(side) > l2:
            continue
        s = nbr[q, 2] - l2
        if s >= gap:
            continue  # no nearer than one already found: it cannot lower the gap
        # (the tests are filters, so their order does not change the result: the cheap ones first)
        if want and not nearer_goal(nbr[q, 0], nbr[q, 1], x, y, gx, gy, dist):
            continue  # right of way: one farther from the goal gives way (see ``nearer_goal``)
        gap = s
    return gap


@njit(cache=True, error_model="numpy", inline="always")
def step_into_body(nbr, k_n, mx, my, want, x, y, gx, gy, dist, l2):
    """Whether the step (mx, my) of the person at (x, y) ends closer than ``l2`` to one of the
    ``k_n`` neighbours in ``nbr`` that it was not already closer to (for a walker, ``want``, with
    goal (gx, gy) ``dist`` away: only one nearer that goal)."""
    for q in range(k_n):
        ddx = nbr[q, 0] - mx
        ddy = nbr[q, 1] - my
        d2 = ddx * ddx + ddy * ddy
        if d2 < l2 * l2 and d2 < nbr[q, 2] * nbr[q, 2]:
            if want and not nearer_goal(nbr[q, 0], nbr[q, 1], x, y, gx, gy, dist):
                continue
            return True
    return False


@njit(cache=True, error_model="numpy")
def walk_people(
    dt,
    t_s,
    cs,
    cells,
    burning,
    exit_dir,
    pos,
    floor,
    status,
    heading,
    speed_free,
    target,
    target_kind,
    target_cell,
    memory,
    memory_head,
    progress_dist,
    progress_t,
    cell_head,
    cell_count,
    cell_next,
    near_solid,
    radius,
    follow_distance_m,
    flame_radius_m,
    time_gap_s,
    nb_strength,
    nb_range_m,
    wall_strength,
    wall_range_m,
    nbr,
    new_pos,
):
    """One step of the collision-free speed model for every active person. Reads ``pos`` (and the
    cell index built from it); writes ``new_pos``, ``heading`` and the target bookkeeping.
    ``nbr`` is scratch space (n x 3) for one person's neighbours. (``walk_people_on``, each
    floor's flames looked up here.)"""
    n_floors, rows, cols = cells.shape
    walk_people_on(
        dt,
        t_s,
        cs,
        cells,
        burning,
        exit_dir,
        pos,
        floor,
        status,
        heading,
        speed_free,
        target,
        target_kind,
        target_cell,
        memory,
        memory_head,
        progress_dist,
        progress_t,
        cell_head,
        cell_count,
        cell_next,
        near_solid,
        radius,
        follow_distance_m,
        flame_radius_m,
        time_gap_s,
        nb_strength,
        nb_range_m,
        wall_strength,
        wall_range_m,
        nbr,
        new_pos,
        floors_burning(burning, np.empty(0, np.uint64), n_floors, rows * cols),
    )


@njit(cache=True, error_model="numpy")
def walk_people_on(
    dt,
    t_s,
    cs,
    cells,
    burning,
    exit_dir,
    pos,
    floor,
    status,
    heading,
    speed_free,
    target,
    target_kind,
    target_cell,
    memory,
    memory_head,
    progress_dist,
    progress_t,
    cell_head,
    cell_count,
    cell_next,
    near_solid,
    radius,
    follow_distance_m,
    flame_radius_m,
    time_gap_s,
    nb_strength,
    nb_range_m,
    wall_strength,
    wall_range_m,
    nbr,
    new_pos,
    floor_burns,
):
    """``walk_people`` given ``floor_burns`` (``floors_burning``): the flames are steered round only
    on a floor where some may burn (elsewhere ``steer_round_flames`` would find none)."""
    n = pos.shape[0]
    n_floors, rows, cols = cells.shape
    l2 = 2.0 * radius
    flame_far2 = flame_radius_m * flame_radius_m * (1.0 + 1e-6)
    for i in range(n):
        new_pos[i, 0] = pos[i, 0]
        new_pos[i, 1] = pos[i, 1]
        if status[i] != ACTIVE:
            continue
        x = pos[i, 0]
        y = pos[i, 1]
        f = floor[i]
        tk = target_kind[i]
        pc = min(cols - 1, max(0, int(x / cs)))
        pr = min(rows - 1, max(0, int(y / cs)))
        # --- the wish: a unit direction (ux, uy), or none ------------------------------------
        want, ux, uy, dist, stop_at, gx, gy = walk_wish(
            i, x, y, f, tk, t_s, cs, cells, exit_dir, heading, target, target_kind, target_cell,
            memory, memory_head, progress_dist, progress_t, follow_distance_m,
        )  # fmt: skip
        if want and floor_burns[f]:
            ux, uy = steer_round_flames(x, y, f, pr, pc, ux, uy, cs, burning, flame_radius_m, flame_far2)
        # --- neighbours within l + v0 T: repulsion, overlap, local density -------------------
        v0 = speed_free[i]
        horizon = l2 + v0 * time_gap_s
        hz2 = horizon * horizon
        reach = int(math.ceil(horizon / cs))
        if not want and not touching(
            i, x, y, f, pr, pc, pos, cells, near_solid, cell_head, cell_next, l2, hz2, reach, radius, cs
        ):
            continue  # standing, and nothing overlaps: no step (the overlap test below, made first)
        rx, ry, overlap, k_n = neighbour_repulsion(
            i, x, y, f, pr, pc, pos, cells, cell_head, cell_next, l2, hz2, reach, nb_strength, nb_range_m, nbr
        )  # fmt: skip
        wx, wy, wall_overlap = wall_repulsion(
            x, y, f, pr, pc, cells, near_solid, radius, cs, wall_strength, wall_range_m
        )
        if not want and not overlap and not wall_overlap:
            continue
        ex = ux + rx + wx
        ey = uy + ry + wy
        if want and (wx != 0.0 or wy != 0.0):
            back = ex * ux + ey * uy
            if back < 0.0 and (ux + rx) * ux + (uy + ry) * uy >= 0.0:
                # a wall stops a step into it but does not throw one back: what is left is the slide
                # along it (a stiff wall term with a 0.1 s tick would otherwise swing a person at a
                # door's corner back and forth for ever)
                ex -= back * ux
                ey -= back * uy
        norm = math.hypot(ex, ey)
        if norm < 1e-9:
            continue
        ex /= norm
        ey /= norm
        # --- speed: the gap to the nearest body ahead within the corridor of width 2 l --------
        gap = gap_ahead(nbr, k_n, ex, ey, want, x, y, gx, gy, dist, l2)
        v = min(v0, max(0.0, gap / time_gap_s))
        step = v * dt
        if want and tk != T_EXIT:
            step = min(step, dist - stop_at)
        if want:
            heading[i] = math.atan2(uy, ux)
        if step <= 0.0:
            continue
        nx, ny = push_out_of_walls(cells, near_solid, f, x + ex * step, y + ey * step, radius, cs)
        qc = int(math.floor(nx / cs))
        qr = int(math.floor(ny / cs))
        if qc < 0 or qr < 0 or qc >= cols or qr >= rows or cells[f, qr, qc] == WALL:
            continue
        # no step into a body that stood apart (a wall's push can turn a step sideways)
        if step_into_body(nbr, k_n, nx - x, ny - y, want, x, y, gx, gy, dist, l2):
            continue
        new_pos[i, 0] = nx
        new_pos[i, 1] = ny
    separate_overlaps(new_pos, floor, status, cells, near_solid, cell_head, cell_next, radius, cs, nbr)


@njit(cache=True, error_model="numpy")
def separate_overlaps(new_pos, floor, status, cells, near_solid, cell_head, cell_next, radius, cs, disp):
    """One Jacobi pass over the stepped positions: every pair closer than two radii (people who
    stepped towards one another in the same tick) is pushed apart, each by half the overlap, then
    out of the walls. Neighbours come from the cell index of the old positions (a step is far
    shorter than a cell). ``disp`` is scratch space (n x 2 or wider)."""
    n = new_pos.shape[0]
    _, rows, cols = cells.shape
    l2 = 2.0 * radius
    far2 = l2 * l2
    any_overlap = False
    for i in range(n):
        disp[i, 0] = 0.0
        disp[i, 1] = 0.0
        if status[i] != ACTIVE:
            continue
        f = floor[i]
        pc = min(cols - 1, max(0, int(new_pos[i, 0] / cs)))
        pr = min(rows - 1, max(0, int(new_pos[i, 1] / cs)))
        for rr in range(max(0, pr - 1), min(rows, pr + 2)):
            for cc in range(max(0, pc - 1), min(cols, pc + 2)):
                jn = cell_head[(f * rows + rr) * cols + cc]
                while jn >= 0:
                    j = jn
                    jn = cell_next[j]
                    if j == i:
                        continue
                    ddx = new_pos[i, 0] - new_pos[j, 0]
                    ddy = new_pos[i, 1] - new_pos[j, 1]
                    d2 = ddx * ddx + ddy * ddy
                    if d2 >= far2:
                        continue
                    d = math.sqrt(d2)
                    if d < 1e-9:
                        ang = 0.7 * (i - j)
                        ddx = math.cos(ang)
                        ddy = math.sin(ang)
                    else:
                        ddx /= d
                        ddy /= d
                    push = 0.5 * (l2 - d)
                    disp[i, 0] += ddx * push
                    disp[i, 1] += ddy * push
                    any_overlap = True
    if not any_overlap:
        return
    for i in range(n):
        if status[i] != ACTIVE or (disp[i, 0] == 0.0 and disp[i, 1] == 0.0):
            continue
        x, y = push_out_of_walls(
            cells, near_solid, floor[i], new_pos[i, 0] + disp[i, 0], new_pos[i, 1] + disp[i, 1], radius, cs
        )
        qc = int(math.floor(x / cs))
        qr = int(math.floor(y / cs))
        if 0 <= qr < rows and 0 <= qc < cols and cells[floor[i], qr, qc] != WALL:
            new_pos[i, 0] = x
            new_pos[i, 1] = y


@njit(cache=True, error_model="numpy")
def exit_directions(cells):
    """For every exit cell, the unit vector pointing away from the walkable floor beside it (the
    outside), from its four neighbours that are neither wall nor exit; zero elsewhere and for an
    exit with no such side (it is left the moment one enters it)."""
    n_floors, rows, cols = cells.shape
    out = np.zeros((n_floors, rows, cols, 2))
    for f in range(n_floors):
        for r in range(rows):
            for c in range(cols):
                if cells[f, r, c] != EXIT:
                    continue
                ix = 0.0
                iy = 0.0
                for k in range(4):
                    dr = (-1, 1, 0, 0)[k]
                    dc = (0, 0, -1, 1)[k]
                    rr = r + dr
                    cc = c + dc
                    if 0 <= rr < rows and 0 <= cc < cols:
                        t = cells[f, rr, cc]
                        if t != WALL and t != EXIT:
                            ix += dc
                            iy += dr
                norm = math.hypot(ix, iy)
                if norm > 0.0:
                    out[f, r, c, 0] = -ix / norm
                    out[f, r, c, 1] = -iy / norm
    return out


@njit(cache=True, error_model="numpy")
def has_left(exit_dir, f, r, c, x, y, cs):
    """Whether a body with its centre at (x, y) in exit cell (r, c) has passed the cell's middle
    towards the outside."""
    ox = exit_dir[f, r, c, 0]
    oy = exit_dir[f, r, c, 1]
    if ox == 0.0 and oy == 0.0:
        return True
    return (x - (c + 0.5) * cs) * ox + (y - (r + 0.5) * cs) * oy >= 0.0


@njit(cache=True, error_model="numpy")
def _far_from_placed(out, head, nxt, r, c, rows, cols, reach, x, y, min_d2, skip):
    for rr in range(max(0, r - reach), min(rows, r + reach + 1)):
        for cc in range(max(0, c - reach), min(cols, c + reach + 1)):
            j = head[rr * cols + cc]
            while j >= 0:
                if j != skip and (out[j, 0] - x) ** 2 + (out[j, 1] - y) ** 2 < min_d2:
                    return False
                j = nxt[j]
    return True


@njit(cache=True, error_model="numpy")
def spawn_positions(cells, near_solid, f, cand_rows, cand_cols, count, radius, cs, seed, max_tries, out):
    """``count`` body centres in the candidate cells of floor f, each at least ``radius`` from walls
    and 2 ``radius`` from every other, drawn from ``seed``. Writes ``out[:count]``; returns whether
    that worked.

    Random sequential addition first (the cell uniformly among the candidates, then the point
    uniformly in it; ``max_tries`` draws per body). Where the floor is too crowded for that, the rest
    are dropped at random points and every body is then pushed apart from its neighbours and out of
    the walls, pass after pass (Jacobi), until no two overlap.
    """
    _, rows, cols = cells.shape
    n_cand = cand_rows.shape[0]
    head = np.full(rows * cols, -1, dtype=np.int64)
    nxt = np.full(count, -1, dtype=np.int64)
    min_d = 2.0 * radius
    min_d2 = min_d * min_d
    reach = int(math.ceil(min_d / cs))
    draw = 0
    placed = 0
    for k in range(count):
        ok = False
        for _ in range(max_tries):
            q = min(n_cand - 1, int(uniform(seed, draw, k, P_SPAWN_CELL) * n_cand))
            r = cand_rows[q]
            c = cand_cols[q]
            x = (c + uniform(seed, draw, k, P_SPAWN_X)) * cs
            y = (r + uniform(seed, draw, k, P_SPAWN_Y)) * cs
            draw += 1
            px, py = push_out_of_walls(cells, near_solid, f, x, y, radius, cs)
            if px != x or py != y:
                continue
            if _far_from_placed(out, head, nxt, r, c, rows, cols, reach, x, y, min_d2, -1):
                out[k, 0] = x
                out[k, 1] = y
                nxt[k] = head[r * cols + c]
                head[r * cols + c] = k
                ok = True
                break
        if not ok:
            break
        placed += 1
    if placed == count:
        return True
    for k in range(placed, count):
        q = min(n_cand - 1, int(uniform(seed, draw, k, P_SPAWN_CELL) * n_cand))
        x = (cand_cols[q] + uniform(seed, draw, k, P_SPAWN_X)) * cs
        y = (cand_rows[q] + uniform(seed, draw, k, P_SPAWN_Y)) * cs
        out[k, 0], out[k, 1] = push_out_of_walls(cells, near_solid, f, x, y, radius, cs)
    push_d = 1.02 * min_d  # push a little beyond contact, so that the passes end
    disp = np.zeros((count, 2))
    for _ in range(2000):
        head[:] = -1
        for k in range(count):
            ck = (int(out[k, 1] / cs)) * cols + int(out[k, 0] / cs)
            nxt[k] = head[ck]
            head[ck] = k
        worst = 0.0
        for k in range(count):
            disp[k, 0] = 0.0
            disp[k, 1] = 0.0
            r = int(out[k, 1] / cs)
            c = int(out[k, 0] / cs)
            for rr in range(max(0, r - reach), min(rows, r + reach + 1)):
                for cc in range(max(0, c - reach), min(cols, c + reach + 1)):
                    j = head[rr * cols + cc]
                    while j >= 0:
                        if j != k:
                            ddx = out[k, 0] - out[j, 0]
                            ddy = out[k, 1] - out[j, 1]
                            d = math.hypot(ddx, ddy)
                            if d < push_d:
                                if min_d - d > worst:
                                    worst = min_d - d
                                if d < 1e-9:
                                    ang = 0.7 * (k - j)
                                    ddx = math.cos(ang)
                                    ddy = math.sin(ang)
                                    d = 1.0
                                disp[k, 0] += ddx / d * 0.5 * (push_d - d)
                                disp[k, 1] += ddy / d * 0.5 * (push_d - d)
                        j = nxt[j]
        if worst <= 0.0:
            return True
        for k in range(count):
            x, y = push_out_of_walls(
                cells, near_solid, f, out[k, 0] + disp[k, 0], out[k, 1] + disp[k, 1], radius, cs
            )
            c = int(math.floor(x / cs))
            r = int(math.floor(y / cs))
            if 0 <= r < rows and 0 <= c < cols and cells[f, r, c] != WALL:
                out[k, 0] = x
                out[k, 1] = y
    return False
