"""People's routes to the way out: fire-aware walking costs through the whole building (floors
joined by their stair doors) and the Dijkstra searches over them. The scripted robots plan with
them (``firescape.strategies.planner``), and the env's route features (``firescape.env.route_features``)
show learned robots the same timing.

A cell's cost is the metres a person pays to step onto it: the cell size, times
``1 + fire_penalty_per_m`` within ``fire_margin_m`` of a flame; cells within ``fire_clearance_m``
of a flame (and flames themselves) are closed. A stair door is entered only to take it: its cost to
the way out is the cost from a cell next to its partner door on the adjacent floor plus
``stair_m`` for the flight.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from firescape.building.model import Building, CellType


def stair_partner_flat(b: Building) -> np.ndarray:
    """For every cell (flat index floor*rows*cols + row*cols + col) the flat index of the stair
    door it leads to when it is a stair door, else -1."""
    rows, cols = b.rows, b.cols
    out = np.full(b.n_floors * rows * cols, -1, dtype=np.int64)
    doors = b.stair_doors
    for d in doors:
        p = doors[d.partner]
        out[(d.floor * rows + d.row) * cols + d.col] = (p.floor * rows + p.row) * cols + p.col
    return out


def fire_costs(
    b: Building,
    burning: np.ndarray,
    fire_margin_m: float,
    fire_penalty_per_m: float,
    fire_clearance_m: float,
    out: np.ndarray | None = None,
) -> np.ndarray:
    """Per-cell step costs in metres (floors, rows, cols): inf on walls and near flames.

    Distances to flames are chamfer distances (steps of 1 and sqrt 2 cells), within 8 % of the
    straight-line distance.
    """
    if out is None:
        out = np.empty(b.cells.shape)
    walkable = np.ascontiguousarray(b.cells != CellType.WALL)
    _fire_costs(
        walkable,
        np.ascontiguousarray(burning),
        float(b.cell_size_m),
        float(fire_margin_m),
        float(fire_penalty_per_m),
        float(fire_clearance_m),
        out,
    )
    return out


@njit(cache=True)
def _fire_costs(walkable, burning, cs, margin_m, penalty, clearance_m, out):
    n_floors, rows, cols = walkable.shape
    diag = np.sqrt(2.0)
    dist = np.empty((rows, cols))
    for f in range(n_floors):
        any_fire = False
        for r in range(rows):
            for c in range(cols):
                if burning[f, r, c]:
                    dist[r, c] = 0.0
                    any_fire = True
                else:
                    dist[r, c] = np.inf
        if any_fire:
            for r in range(rows):  # forward chamfer pass
                for c in range(cols):
                    d = dist[r, c]
                    if c > 0:
                        d = min(d, dist[r, c - 1] + 1.0)
                    if r > 0:
                        d = min(d, dist[r - 1, c] + 1.0)
                        if c > 0:
                            d = min(d, dist[r - 1, c - 1] + diag)
                        if c < cols - 1:
                            d = min(d, dist[r - 1, c + 1] + diag)
                    dist[r, c] = d
            for r in range(rows - 1, -1, -1):  # backward pass
                for c in range(cols - 1, -1, -1):
                    d = dist[r, c]
                    if c < cols - 1:
                        d = min(d, dist[r, c + 1] + 1.0)
                    if r < rows - 1:
                        d = min(d, dist[r + 1, c] + 1.0)
                        if c < cols - 1:
                            d = min(d, dist[r + 1, c + 1] + diag)
                        if c > 0:
                            d = min(d, dist[r + 1, c - 1] + diag)
                    dist[r, c] = d
        for r in range(rows):
            for c in range(cols):
                if not walkable[f, r, c]:
                    out[f, r, c] = np.inf
                    continue
                d_m = dist[r, c] * cs
                if burning[f, r, c] or d_m <= clearance_m:
                    out[f, r, c] = np.inf
                elif d_m <= margin_m:
                    out[f, r, c] = cs * (1.0 + penalty)
                else:
                    out[f, r, c] = cs


@njit(cache=True, inline="always")
def _heap_push(keys, nodes, size, key, node):
    """Push onto the binary min-heap ``keys[:size]`` / ``nodes[:size]``; returns the new size."""
    i = size
    while i > 0:
        parent = (i - 1) >> 1
        parent_key = keys[parent]
        if parent_key <= key:
            break
        keys[i] = parent_key
        nodes[i] = nodes[parent]
        i = parent
    keys[i] = key
    nodes[i] = node
    return size + 1


@njit(cache=True, inline="always")
def _heap_pop(keys, nodes, size):
    """Pop the heap's smallest key: (key, node, new size)."""
    top_key, top_node = keys[0], nodes[0]
    size -= 1
    key, node = keys[size], nodes[size]
    i = 0
    while True:
        child = 2 * i + 1
        if child >= size:
            break
        if child + 1 < size and keys[child + 1] < keys[child]:
            child += 1
        child_key = keys[child]
        if key <= child_key:
            break
        keys[i] = child_key
        nodes[i] = nodes[child]
        i = child
    if size > 0:
        keys[i] = key
        nodes[i] = node
    return top_key, top_node, size


@njit(cache=True, inline="always")
def _grid_neighbours(u, per_floor, rows, cols, nbr):
    """The 4-connected neighbours of flat cell ``u`` on its floor, written to ``nbr``; returns how many."""
    rc = u % per_floor
    r = rc // cols
    c = rc % cols
    m = 0
    if r > 0:
        nbr[m] = u - cols
        m += 1
    if r < rows - 1:
        nbr[m] = u + cols
        m += 1
    if c > 0:
        nbr[m] = u - 1
        m += 1
    if c < cols - 1:
        nbr[m] = u + 1
        m += 1
    return m


_QUEUES = 13  # at most: the sources' queue, and one per (increment, onto a stair door or not): 6 x 2
_SCRATCH_PER_CELL = 8  # entries per cell of ``heap_scratch``: room for 7 queues (two costs with stairs)


def heap_scratch(n_cells: int) -> tuple[np.ndarray, np.ndarray]:
    """Scratch (keys, nodes) for the searches below over ``n_cells`` cells, to reuse between calls."""
    cap = _SCRATCH_PER_CELL * (n_cells + 1)  # the heap needs 5 x cells + sources
    return np.empty(cap), np.empty(cap, dtype=np.int64)


@njit(cache=True)
def route_costs(cost, partner, sources, stair_m, out):
    """Cheapest walking cost (metres) from every cell to the nearest source, inf where none.

    ``cost`` and ``out`` are C-contiguous (floors, rows, cols) arrays; ``partner`` and ``sources``
    hold flat indices. Neighbours are 4-connected within a floor; a step costs the mean of its two
    cells' costs. A cell with ``partner >= 0`` is a stair door: it is reached only from its
    partner's side (a cell next to the partner door, plus ``stair_m``) and leads only onto its
    own floor.
    """
    cap = _SCRATCH_PER_CELL * (cost.size + 1)
    route_costs_with(cost, partner, sources, stair_m, out, np.empty(cap), np.empty(cap, dtype=np.int64))


@njit(cache=True)
def route_costs_with(cost, partner, sources, stair_m, out, keys, nodes):
    """``route_costs`` with scratch arrays given (``heap_scratch(cost.size)``).

    Where the open cells take at most three distinct costs (on the people's routes: the cell size
    and the fire-margin price), a step adds one of a few increments, and one first-in-first-out
    queue per increment replaces the heap (``_route_costs_queues``); otherwise the heap's search
    (``route_costs_heap``) runs. Both settle cells in order of distance, and every such search gives
    the same distances, bit for bit (float addition is monotone and no step is negative); the tests
    check that the two agree.
    """
    if not _route_costs_queues(cost, partner, sources, stair_m, out, keys, nodes):
        route_costs_heap(cost, partner, sources, stair_m, out, keys, nodes)


@njit(cache=True)
def _route_costs_queues(cost, partner, sources, stair_m, out, keys, nodes):
    """``route_costs`` with one FIFO queue per step increment (Dial's idea for few edge lengths): a
    queue's keys are appended in rising order, so the smallest head is the next cell to settle, and
    a cell enters each queue at most once, so each needs room for every cell. False (``out`` not
    final) when the open cells take more than three costs or the scratch cannot hold that many
    queues (``heap_scratch`` holds 7: two costs with stairs, three without)."""
    n_floors, rows, cols = cost.shape
    flat = cost.reshape(-1)
    dist = out.reshape(-1)
    n = flat.shape[0]
    per_floor = rows * cols
    v0 = v1 = v2 = np.inf
    for i in range(n):
        x = flat[i]
        if x == np.inf or x in (v0, v1, v2):
            continue
        if v0 == np.inf:
            v0 = x
        elif v1 == np.inf:
            v1 = x
        elif v2 == np.inf:
            v2 = x
        else:
            return False
    n_costs = (v0 < np.inf) + (v1 < np.inf) + (v2 < np.inf)
    stairs = False
    for i in range(partner.shape[0]):
        if partner[i] >= 0:
            stairs = True
            break
    needed = 1 + (n_costs * (n_costs + 1) // 2) * (2 if stairs else 1)
    cap = min(keys.shape[0], nodes.shape[0]) // needed
    if cap < n:
        return False
    increments = np.empty(_QUEUES)
    onto_door = np.empty(_QUEUES, dtype=np.bool_)
    head = np.zeros(_QUEUES, dtype=np.int64)
    tail = np.zeros(_QUEUES, dtype=np.int64)
    increments[0] = -1.0  # queue 0 holds the sources, all at 0
    onto_door[0] = False
    n_queues = 1
    dist[:] = np.inf
    for s in sources:
        if flat[s] < np.inf and dist[s] > 0.0:
            dist[s] = 0.0
            keys[tail[0]] = 0.0
            nodes[tail[0]] = s
            tail[0] += 1
    while True:
        best_q = -1
        du = np.inf
        for q in range(n_queues):
            if head[q] < tail[q]:
                key = keys[q * cap + head[q]]
                if best_q < 0 or key < du:
                    best_q, du = q, key
        if best_q < 0:
            break
        u = nodes[best_q * cap + head[best_q]]
        head[best_q] += 1
        if du > dist[u]:
            continue  # improved since it was queued
        rc = u % per_floor
        r = rc // cols
        c = rc - r * cols
        cost_u = flat[u]
        u_door = partner[u] >= 0
        # the step is route_costs_heap's, written out again: a shared inlined helper ran twice as slow
        for j in range(4):  # the 4-connected neighbours on u's floor
            if j == 0:
                if r == 0:
                    continue
                v = u - cols
            elif j == 1:
                if r == rows - 1:
                    continue
                v = u + cols
            elif j == 2:
                if c == 0:
                    continue
                v = u - 1
            else:
                if c == cols - 1:
                    continue
                v = u + 1
            cost_v = flat[v]
            if cost_v == np.inf:
                continue
            step = 0.5 * (cost_u + cost_v)
            w = partner[v]
            door = w >= 0
            if door:
                if u_door or flat[w] == np.inf:
                    continue
                nd = du + step + stair_m  # someone at door w takes it, arrives at door v, steps onto u
            else:
                w = v
                nd = du + step
            if nd < dist[w]:
                dist[w] = nd
                q = 1
                while q < n_queues and not (increments[q] == step and onto_door[q] == door):
                    q += 1
                if q == n_queues:  # never more than ``needed`` queues
                    increments[q] = step
                    onto_door[q] = door
                    n_queues += 1
                e = q * cap + tail[q]
                keys[e] = nd
                nodes[e] = w
                tail[q] += 1
    return True


@njit(cache=True)
def route_costs_heap(cost, partner, sources, stair_m, out, keys, nodes):
    """Dijkstra's search with a binary heap: ``route_costs_with`` for any costs and stair doors."""
    n_floors, rows, cols = cost.shape
    flat = cost.reshape(-1)
    dist = out.reshape(-1)
    per_floor = rows * cols
    dist[:] = np.inf
    size = 0
    for s in sources:
        if flat[s] < np.inf and dist[s] > 0.0:
            dist[s] = 0.0
            size = _heap_push(keys, nodes, size, 0.0, s)
    while size > 0:
        du, u, size = _heap_pop(keys, nodes, size)
        if du > dist[u]:
            continue
        rc = u % per_floor
        r = rc // cols
        c = rc - r * cols
        cost_u = flat[u]
        u_door = partner[u] >= 0
        for j in range(4):  # the 4-connected neighbours on u's floor
            if j == 0:
                if r == 0:
                    continue
                v = u - cols
            elif j == 1:
                if r == rows - 1:
                    continue
                v = u + cols
            elif j == 2:
                if c == 0:
                    continue
                v = u - 1
            else:
                if c == cols - 1:
                    continue
                v = u + 1
            cost_v = flat[v]
            if cost_v == np.inf:
                continue
            step = 0.5 * (cost_u + cost_v)
            q = partner[v]
            if q >= 0:
                if u_door or flat[q] == np.inf:
                    continue
                nd = du + step + stair_m  # someone at door q takes it, arrives at door v, steps onto u
                if nd < dist[q]:
                    dist[q] = nd
                    size = _heap_push(keys, nodes, size, nd, q)
                continue
            nd = du + step
            if nd < dist[v]:
                dist[v] = nd
                size = _heap_push(keys, nodes, size, nd, v)


def fire_walk_m(
    b: Building,
    burning: np.ndarray,
    out: np.ndarray | None = None,
    heap: tuple[np.ndarray, np.ndarray] | None = None,
    walk_cost: np.ndarray | None = None,
) -> np.ndarray:
    """Walking distance (metres, floors, rows, cols) from every cell to the nearest flame of its
    floor, round walls as the fire itself must spread (inf where no flame can reach). ``heap``:
    scratch from ``heap_scratch(b.cells.size)``, and ``walk_cost``: ``walking_cost(b)``, for callers
    that search often."""
    if out is None:
        out = np.empty(b.cells.shape)
    if heap is None:
        heap = heap_scratch(b.cells.size)
    cost = walking_cost(b) if walk_cost is None else walk_cost
    sources = np.flatnonzero(burning).astype(np.int64)
    no_partner = np.full(cost.size, -1, dtype=np.int64)
    route_costs_with(cost, no_partner, sources, 0.0, out, *heap)
    return out


def walking_cost(b: Building) -> np.ndarray:
    """Step costs of plain walking: the cell size on every cell that is not a wall, inf on walls."""
    return np.where(b.cells != CellType.WALL, float(b.cell_size_m), np.inf)


@njit(cache=True)
def timed_arrival_s(
    cost, partner, fire_m, start, t0_s, cs, walk_mps, stair_s, front_mps, clearance_m, safety_s, is_exit
):
    """Earliest time (seconds from now) a team standing at ``start`` at ``t0_s`` reaches an exit
    when every cell must be passed ``safety_s`` before the fire is expected there (inf if none).

    The fire is expected at a cell once its front, moving ``front_mps`` from today's flames along
    the walking distance ``fire_m``, is within ``clearance_m`` of it. Steps take ``cs / walk_mps``;
    a stair door (``partner >= 0``) is taken at once and costs ``stair_s``. With ``front_mps`` 0
    the fire does not spread and only the closures already in ``cost`` count.

    The plain forward search from one start: the reference that ``latest_starts`` (what the planner's
    robots use, for every start at once) is tested against.
    """
    n_floors, rows, cols = cost.shape
    flat = cost.reshape(-1)
    fire = fire_m.reshape(-1)
    exits = is_exit.reshape(-1)
    per_floor = rows * cols
    best = np.full(flat.shape[0], np.inf)
    keys, nodes = np.empty(6 * flat.shape[0] + 8), np.empty(6 * flat.shape[0] + 8, dtype=np.int64)
    size = 0
    step_s = cs / walk_mps
    slow = 1.0 / front_mps if front_mps > 0.0 else 0.0  # no spread: only today's flames count
    if partner[start] >= 0:
        q = partner[start]
        best[q] = t0_s + stair_s
        size = _heap_push(keys, nodes, size, best[q], q)
    else:
        best[start] = t0_s
        size = _heap_push(keys, nodes, size, t0_s, start)
    nbr = np.empty(4, dtype=np.int64)
    while size > 0:
        tu, u, size = _heap_pop(keys, nodes, size)
        if tu > best[u]:
            continue
        if exits[u]:
            return tu
        m = _grid_neighbours(u, per_floor, rows, cols, nbr)
        u_door = partner[u] >= 0
        for j in range(m):
            v = nbr[j]
            if flat[v] == np.inf:
                continue
            tv = tu + step_s
            if slow > 0.0 and (fire[v] - clearance_m) * slow <= tv + safety_s:
                continue
            if partner[v] >= 0:
                if u_door:
                    continue
                q = partner[v]
                tq = tv + stair_s
                if flat[q] == np.inf or (slow > 0.0 and (fire[q] - clearance_m) * slow <= tq + safety_s):
                    continue
                if tq < best[q]:
                    best[q] = tq
                    size = _heap_push(keys, nodes, size, tq, q)
                continue
            if tv < best[v]:
                best[v] = tv
                size = _heap_push(keys, nodes, size, tv, v)
    return np.inf


@njit(cache=True)
def latest_starts(
    cost, partner, fire_m, cs, walk_mps, stair_s, front_mps, clearance_m, safety_s, is_exit, cont, keys, nodes
):
    """For every cell, the latest start (seconds from now) from which a team still reaches an exit
    ahead of the fire front, under the rules of ``timed_arrival_s``: one backward search for all
    starts, where ``timed_arrival_s`` searches forward from one.

    Writes ``cont`` (a flat array of ``cost.size``): a team standing at cell ``u`` at ``t0`` gets
    out in time exactly when ``t0 < cont[u]`` (the start cell itself is not checked against the
    front, as in ``timed_arrival_s``); ``-inf`` where no route is left, ``inf`` where the front never
    closes one. Starting at a stair door ``d``, the condition is ``t0 + stair_s < cont[partner[d]]``;
    at an exit, always true. ``keys`` and ``nodes``: the heap's scratch (``heap_scratch``).
    """
    n_floors, rows, cols = cost.shape
    flat = cost.reshape(-1)
    fire = fire_m.reshape(-1)
    exits = is_exit.reshape(-1)
    n = flat.shape[0]
    per_floor = rows * cols
    step_s = cs / walk_mps
    slow = 1.0 / front_mps if front_mps > 0.0 else 0.0
    # deadline[v]: a team may enter v only while t + safety_s < (the front's arrival at v)
    deadline = np.empty(n)
    for v in range(n):
        deadline[v] = (fire[v] - clearance_m) * slow - safety_s if slow > 0.0 else np.inf
    latest = np.full(n, -np.inf)  # the latest time one may stand at v, having entered it
    cont[:] = -np.inf
    size = 0
    for e in range(n):
        if exits[e] and flat[e] < np.inf:
            latest[e] = deadline[e]
            size = _heap_push(keys, nodes, size, -latest[e], e)
    nbr = np.empty(4, dtype=np.int64)
    while size > 0:
        neg, u, size = _heap_pop(keys, nodes, size)
        lu = -neg
        if lu < latest[u]:
            continue
        if partner[u] >= 0:
            # u was reached by the stairs from its partner door w: whoever steps onto w from a
            # plain neighbour p at t is at w at t + step_s and at u at t + step_s + stair_s
            w = partner[u]
            if flat[w] == np.inf or flat[u] == np.inf:
                continue
            around, via, plain_only = w, min(deadline[w], lu - stair_s) - step_s, True
        else:
            around, via, plain_only = u, lu - step_s, False
        m = _grid_neighbours(around, per_floor, rows, cols, nbr)
        for j in range(m):
            p = nbr[j]
            if plain_only and partner[p] >= 0:
                continue
            if via > cont[p]:
                cont[p] = via
                if flat[p] < np.inf and not exits[p]:
                    lp = min(deadline[p], via)
                    if lp > latest[p]:
                        latest[p] = lp
                        size = _heap_push(keys, nodes, size, -lp, p)
