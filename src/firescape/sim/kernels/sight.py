"""Rays and sight: what a person at a point sees along a direction (DDA march through one floor's
grid) and whether two points see each other.
"""

from __future__ import annotations

import math

from numba import njit

from firescape.sim.kernels.constants import DOOR, EXIT, INF, STAIR_DOWN, STAIR_UP, WALL


@njit(cache=True, error_model="numpy")
def cast_ray(cells_f, burning_f, sign_f, x0, y0, angle, max_dist, cs, hits):
    """March a ray through one floor's grid (DDA) from (x0, y0) metres.

    Returns the distance to the first wall (or ``max_dist``). Fills ``hits`` (float64[6, 2]) with
    the distance and flat cell index of the first cell of each kind passed before that wall:
    rows DOOR, STAIR_UP, STAIR_DOWN, EXIT as their CellType, row 1 = first flame; -1 when none.
    Stairwells and exits are signposted: ``sign_f[r, c, k]`` for k = 0, 1, 2 gives the stair-down
    door, stair-up door or exit whose sign is seen from cell (r, c) (-1 if none); a ray through
    such a cell reports a sighting of that door. ``sign_f[r, c, 3] == 1`` marks plain floor (no door,
    no sign), which lets the march skip the other checks there.
    """
    rows, cols = cells_f.shape
    return cast_ray_flat(
        cells_f.reshape(-1),
        burning_f.reshape(-1),
        sign_f.reshape(-1),
        0,
        rows,
        cols,
        x0,
        y0,
        angle,
        max_dist,
        cs,
        hits,
    )


@njit(cache=True, error_model="numpy")
def cast_ray_flat(kinds, burn, sign, base, rows, cols, x0, y0, angle, max_dist, cs, hits):
    """``cast_ray`` on flattened grids: the floor's cells are ``kinds[base : base + rows * cols]`` (and
    the same for ``burn``; ``sign`` holds 4 entries per cell from ``4 * base``). Flat indices in
    ``hits`` are within the floor, as ``cast_ray`` reports them."""
    gx = x0 / cs
    gy = y0 / cs
    free, flame_d, flame_c, exit_d, exit_c, down_d, down_c, up_d, up_c, door_d, door_c = march_ray(
        kinds,
        burn,
        sign,
        base,
        rows,
        cols,
        gx,
        gy,
        int(math.floor(gx)),
        int(math.floor(gy)),
        math.cos(angle),
        math.sin(angle),
        max_dist / cs,
        max_dist,
        cs,
    )
    for k in range(6):
        hits[k, 0] = -1.0
        hits[k, 1] = -1.0
    hits[1, 0] = flame_d
    hits[1, 1] = flame_c
    hits[EXIT, 0] = exit_d
    hits[EXIT, 1] = exit_c
    hits[STAIR_DOWN, 0] = down_d
    hits[STAIR_DOWN, 1] = down_c
    hits[STAIR_UP, 0] = up_d
    hits[STAIR_UP, 1] = up_c
    hits[DOOR, 0] = door_d
    hits[DOOR, 1] = door_c
    return free


@njit(cache=True, error_model="numpy", inline="always")
def march_ray(kinds, burn, sign, base, rows, cols, gx, gy, cx, cy, dx, dy, limit, max_dist, cs):
    """The DDA march of ``cast_ray_flat`` from grid point (gx, gy) in cell (cx, cy) along the unit
    direction (dx, dy), up to ``limit`` cells (``max_dist`` metres), with the per-person parts
    computed by the caller once for all its rays.

    Returns (free distance, first flame, its cell, exit, its cell, stair-down, its cell, stair-up,
    its cell, door, its cell): distances in metres, -1 (and cell -1) for what the ray did not pass.

    Inlined into its callers (``inline="always"``, in Numba's IR: the same operations), which spares
    each ray a call that counts references to the three grids.
    """
    flame_d = -1.0
    flame_c = -1
    exit_d = -1.0
    exit_c = -1
    down_d = -1.0
    down_c = -1
    up_d = -1.0
    up_c = -1
    door_d = -1.0
    door_c = -1
    if dx > 0:
        step_x = 1
        t_max_x = (cx + 1 - gx) / dx
        t_dx = 1.0 / dx
    elif dx < 0:
        step_x = -1
        t_max_x = (gx - cx) / -dx
        t_dx = -1.0 / dx
    else:
        step_x = 0
        t_max_x = INF
        t_dx = INF
    if dy > 0:
        step_y = 1
        t_max_y = (cy + 1 - gy) / dy
        t_dy = 1.0 / dy
    elif dy < 0:
        step_y = -1
        t_max_y = (gy - cy) / -dy
        t_dy = -1.0 / dy
    else:
        step_y = 0
        t_max_y = INF
        t_dy = INF
    t = 0.0
    # flat indexing: ``flat = cy * cols + cx`` follows the steps
    flat = cy * cols + cx
    step_flat_y = step_y * cols
    free = 0.0
    while True:
        if t_max_x < t_max_y:
            cx += step_x
            flat += step_x
            t = t_max_x
            t_max_x += t_dx
        else:
            cy += step_y
            flat += step_flat_y
            t = t_max_y
            t_max_y += t_dy
        if t > limit:
            free = max_dist
            break
        if cx < 0 or cy < 0 or cx >= cols or cy >= rows:
            free = t * cs
            break
        g = base + flat
        s4 = 4 * g
        if sign[s4 + 3] == 1:
            # plain floor with no sign: only a flame can be reported here
            if flame_d < 0 and burn[g]:
                flame_d = t * cs
                flame_c = flat
            continue
        ct = kinds[g]
        if ct == WALL:
            free = t * cs
            break
        if flame_d < 0 and burn[g]:
            flame_d = t * cs
            flame_c = flat
        if ct == DOOR:
            if door_d < 0:
                door_d = t * cs
                door_c = flat
        elif ct == EXIT:
            if exit_d < 0:
                exit_d = t * cs
                exit_c = flat
        elif ct == STAIR_DOWN:
            if down_d < 0:
                down_d = t * cs
                down_c = flat
        elif ct == STAIR_UP:
            if up_d < 0:
                up_d = t * cs
                up_c = flat
        if sign[s4] >= 0 and down_d < 0:
            down_d = t * cs
            down_c = sign[s4]
        if sign[s4 + 1] >= 0 and up_d < 0:
            up_d = t * cs
            up_c = sign[s4 + 1]
        if sign[s4 + 2] >= 0 and exit_d < 0:
            exit_d = t * cs
            exit_c = sign[s4 + 2]
    return free, flame_d, flame_c, exit_d, exit_c, down_d, down_c, up_d, up_c, door_d, door_c


@njit(cache=True, error_model="numpy")
def line_of_sight(cells_f, x0, y0, x1, y1, cs):
    """True if no wall cell lies on the segment between the two points (metres)."""
    dist = math.hypot(x1 - x0, y1 - y0)
    if dist < 1e-9:
        return True
    rows, cols = cells_f.shape
    gx = x0 / cs
    gy = y0 / cs
    cx = int(math.floor(gx))
    cy = int(math.floor(gy))
    tx = int(math.floor(x1 / cs))
    ty = int(math.floor(y1 / cs))
    dx = (x1 - x0) / dist
    dy = (y1 - y0) / dist
    if dx > 0:
        step_x = 1
        t_max_x = (cx + 1 - gx) / dx
        t_dx = 1.0 / dx
    elif dx < 0:
        step_x = -1
        t_max_x = (gx - cx) / -dx
        t_dx = -1.0 / dx
    else:
        step_x = 0
        t_max_x = INF
        t_dx = INF
    if dy > 0:
        step_y = 1
        t_max_y = (cy + 1 - gy) / dy
        t_dy = 1.0 / dy
    elif dy < 0:
        step_y = -1
        t_max_y = (gy - cy) / -dy
        t_dy = -1.0 / dy
    else:
        step_y = 0
        t_max_y = INF
        t_dy = INF
    limit = dist / cs
    while not (cx == tx and cy == ty):
        if t_max_x < t_max_y:
            if t_max_x > limit:
                break
            cx += step_x
            t_max_x += t_dx
        else:
            if t_max_y > limit:
                break
            cy += step_y
            t_max_y += t_dy
        if cx < 0 or cy < 0 or cx >= cols or cy >= rows:
            return False
        if cells_f[cy, cx] == WALL:
            return False
    return True
