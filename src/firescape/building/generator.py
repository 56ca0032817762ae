"""A seeded procedural building generator.

``generate_building(seed, ...)`` lays out ``n_floors`` floors of a main structure ``rows`` x ``cols``
cells (outer walls included) with two stairwells outside it, one on the north and one on the south
side, so the grid is ``(rows + 8) x cols``. Each floor gets its own layout:

* a corridor network (``:``, 2 cells wide) made by binary space partitioning: a west-east corridor
  across the floor, a north-south corridor from it to each stairwell's opening, then corridors that
  split the remaining blocks, each one running between two corridors or a corridor and the outer wall,
  so the network is connected;
* rooms (``.``) in every block, split recursively with 1-cell walls, each reached by a door (``D``) on
  a corridor or through a neighbouring room;
* floor 1 has small rooms, middle floors larger ones; with three floors or more the top floor is an
  open hall with a few store rooms and pillars;
* one or more exits (``E``) on floor 1's outer wall, and, with two floors or more, a 2 m exit from
  each stairwell's ground-floor landing (beside where people come off the stairs).

The output goes through the same validation as a building file (:func:`building_from_data`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from firescape.building.loader import FORMAT_VERSION, building_from_data
from firescape.building.model import Building

WELL_DEPTH = 4  # rows of each stairwell outside the main structure (back wall + 3 landing rows)
CORRIDOR_W = 2
MIN_BLOCK = 5  # smallest block side: two walls around a 3-cell room
MIN_ROWS, MIN_COLS = 20, 24

WALL, ROOM, MAIN, DOOR, EXIT, UP, DOWN = (ord(ch) for ch in "#.:DE^v")

# a block of the floor: first/last row, first/last column, and whether its north, south, west and
# east sides are corridors (else the outer wall)
_Block = tuple[int, int, int, int, tuple[bool, bool, bool, bool]]


@dataclass(frozen=True)
class _Style:
    """How one floor is laid out."""

    block_max: int  # blocks larger than this are split by a corridor
    room_max: int  # rooms larger than this are split by a wall
    room_min: int
    door_w: int  # preferred door width (1 or 2)
    corridor_door_p: float  # chance that a room on a corridor gets its own door onto it
    extra_door_p: float  # chance of an extra door between two neighbouring rooms
    hall: bool = False


SMALL_ROOMS = _Style(block_max=14, room_max=7, room_min=3, door_w=1, corridor_door_p=0.75, extra_door_p=0.1)
LARGE_ROOMS = _Style(block_max=26, room_max=13, room_min=4, door_w=2, corridor_door_p=0.9, extra_door_p=0.2)
OPEN_HALL = _Style(
    block_max=0, room_max=8, room_min=3, door_w=2, corridor_door_p=1.0, extra_door_p=0.0, hall=True
)


@dataclass(frozen=True)
class _Geometry:
    """Where the main structure and the two stairwells lie on the grid (0-based)."""

    grid_rows: int
    cols: int
    top: int  # the main structure's north outer wall row
    bottom: int  # its south outer wall row
    xn: int  # first column of the north stairwell's 2-cell opening
    xs: int  # first column of the south stairwell's 2-cell opening


def generate_building(
    seed: int,
    *,
    n_floors: int = 3,
    rows: int = 40,
    cols: int = 60,
    population_per_floor: int = 20,
    name: str | None = None,
) -> Building:
    """A random, valid building; the same arguments always give the same building.

    ``rows`` x ``cols`` is the main structure (outer walls included); the grid adds four rows on the
    north and on the south side for the stairwells. Raises ValueError for impossible sizes.
    """
    data = generate_building_data(
        seed, n_floors=n_floors, rows=rows, cols=cols, population_per_floor=population_per_floor, name=name
    )
    return building_from_data(data, file=f"<generated seed={seed} floors={n_floors} size={rows}x{cols}>")


def generate_building_data(
    seed: int,
    *,
    n_floors: int = 3,
    rows: int = 40,
    cols: int = 60,
    population_per_floor: int = 20,
    name: str | None = None,
) -> dict[str, Any]:
    """The generated building as building-file data (what ``yaml.safe_load`` of its file gives)."""
    for label, value, low in (
        ("n_floors", n_floors, 1),
        ("rows", rows, MIN_ROWS),
        ("cols", cols, MIN_COLS),
        ("population_per_floor", population_per_floor, 0),
    ):
        if not isinstance(value, (int, np.integer)) or isinstance(value, bool) or value < low:
            raise ValueError(f"{label} must be a whole number >= {low}, got {value!r}")
    rng = np.random.default_rng(seed)
    half = cols // 2
    low_x = int(rng.integers(6, half - 3 + 1))
    high_x = int(rng.integers(half + 1, cols - 8 + 1))
    xn, xs = (high_x, low_x) if rng.random() < 0.5 else (low_x, high_x)
    geo = _Geometry(
        grid_rows=rows + 2 * WELL_DEPTH, cols=cols, top=WELL_DEPTH, bottom=WELL_DEPTH + rows - 1, xn=xn, xs=xs
    )

    floors = []
    for f in range(n_floors):
        if f == 0:
            style = SMALL_ROOMS
        elif n_floors >= 3 and f == n_floors - 1:
            style = OPEN_HALL
        else:
            style = LARGE_ROOMS
        grid = _hall_floor(rng, geo) if style.hall else _room_floor(rng, geo, style)
        if n_floors > 1:
            _stairwells(grid, geo, f, n_floors)
        if f == 0:
            if n_floors > 1:
                _landing_exits(grid, geo)
            _exits(rng, grid, geo)
        floors.append(
            {
                "name": f"Floor {f + 1}",
                "population": int(population_per_floor),
                "map": "\n".join(bytes(line).decode("ascii") for line in grid) + "\n",
            }
        )
    stairwells = []
    if n_floors > 1:
        g = geo.grid_rows
        stairwells = [
            {"name": "north", "rows": [1, WELL_DEPTH], "cols": [xn - 1, xn + 4]},
            {"name": "south", "rows": [g - WELL_DEPTH + 1, g], "cols": [xs - 1, xs + 4]},
        ]
    return {
        "firescape_building": FORMAT_VERSION,
        "name": name if name is not None else f"Generated building (seed {seed})",
        "cell_size_m": 1.0,
        "stairwells": stairwells,
        "floors": floors,
    }


# --------------------------------------------------------------------------------------------------
# floors


def _blank(geo: _Geometry) -> np.ndarray:
    return np.full((geo.grid_rows, geo.cols), WALL, dtype=np.uint8)


def _room_floor(rng: np.random.Generator, geo: _Geometry, style: _Style) -> np.ndarray:
    """Corridors by space partitioning, then rooms in every block."""
    grid = _blank(geo)
    r0, r1, c0, c1 = geo.top + 1, geo.bottom - 1, 1, geo.cols - 2
    margin = max(MIN_BLOCK, (r1 - r0 + 1) // 4)
    lo, hi = r0 + margin, r1 - margin - 1
    if lo > hi:
        lo, hi = r0 + MIN_BLOCK, r1 - MIN_BLOCK - 1
    yh = int(rng.integers(lo, hi + 1))
    grid[yh : yh + CORRIDOR_W, c0 : c1 + 1] = MAIN
    grid[r0:yh, geo.xn : geo.xn + CORRIDOR_W] = MAIN
    grid[yh + CORRIDOR_W : r1 + 1, geo.xs : geo.xs + CORRIDOR_W] = MAIN
    stack: list[_Block] = [
        (r0, yh - 1, c0, geo.xn - 1, (False, True, False, True)),
        (r0, yh - 1, geo.xn + CORRIDOR_W, c1, (False, True, True, False)),
        (yh + CORRIDOR_W, r1, c0, geo.xs - 1, (True, False, False, True)),
        (yh + CORRIDOR_W, r1, geo.xs + CORRIDOR_W, c1, (True, False, True, False)),
    ]
    leaves: list[_Block] = []
    while stack:
        b = stack.pop()
        split = _split_block(rng, grid, b, style)
        if split is None:
            leaves.append(b)
        else:
            stack.extend(split)
    for b in leaves:
        _rooms_in_block(rng, grid, b, style)
    return grid


def _split_block(
    rng: np.random.Generator, grid: np.ndarray, block: _Block, style: _Style
) -> list[_Block] | None:
    """Split a block by a corridor that ends on corridors, or None to keep it."""
    r0, r1, c0, c1, (n, s, w, e) = block
    h, wd = r1 - r0 + 1, c1 - c0 + 1
    if h <= style.block_max and wd <= style.block_max:
        return None
    need = 2 * MIN_BLOCK + CORRIDOR_W
    can_v = (n or s) and wd >= need and wd > style.block_max
    can_h = (w or e) and h >= need and h > style.block_max
    if not (can_v or can_h):
        return None
    vertical = can_v and (not can_h or rng.random() < wd * wd / (wd * wd + h * h))
    if vertical:
        k = int(rng.integers(c0 + MIN_BLOCK, c1 - MIN_BLOCK - CORRIDOR_W + 2))
        grid[r0 : r1 + 1, k : k + CORRIDOR_W] = MAIN
        return [(r0, r1, c0, k - 1, (n, s, w, True)), (r0, r1, k + CORRIDOR_W, c1, (n, s, True, e))]
    k = int(rng.integers(r0 + MIN_BLOCK, r1 - MIN_BLOCK - CORRIDOR_W + 2))
    grid[k : k + CORRIDOR_W, c0 : c1 + 1] = MAIN
    return [(r0, k - 1, c0, c1, (n, True, w, e)), (k + CORRIDOR_W, r1, c0, c1, (True, s, w, e))]


def _rooms_in_block(rng: np.random.Generator, grid: np.ndarray, block: _Block, style: _Style) -> None:
    """Fill a block with rooms; walls face its corridors, doors lead every room to a corridor."""
    r0, r1, c0, c1, (n, s, w, e) = block
    ir0, ir1, ic0, ic1 = r0 + n, r1 - s, c0 + w, c1 - e
    rooms: list[tuple[int, int, int, int]] = []
    todo = [(ir0, ir1, ic0, ic1)]
    while todo:
        a0, a1, b0, b1 = todo.pop()
        h, wd = a1 - a0 + 1, b1 - b0 + 1
        big = style.room_max
        can_h = h > big and h >= 2 * style.room_min + 1
        can_v = wd > big and wd >= 2 * style.room_min + 1
        if can_v and (not can_h or wd >= h):
            k = int(rng.integers(b0 + style.room_min, b1 - style.room_min + 1))
            todo += [(a0, a1, b0, k - 1), (a0, a1, k + 1, b1)]
        elif can_h:
            k = int(rng.integers(a0 + style.room_min, a1 - style.room_min + 1))
            todo += [(a0, k - 1, b0, b1), (k + 1, a1, b0, b1)]
        else:
            rooms.append((a0, a1, b0, b1))
    rooms.sort()
    for a0, a1, b0, b1 in rooms:
        grid[a0 : a1 + 1, b0 : b1 + 1] = ROOM

    # doors onto the corridors: (fixed coordinate, along-wall range, is the wall a row)
    def corridor_sides(room: tuple[int, int, int, int]) -> list[tuple[int, int, int, bool]]:
        a0, a1, b0, b1 = room
        sides = []
        if n and a0 == ir0:
            sides.append((r0, b0, b1, True))
        if s and a1 == ir1:
            sides.append((r1, b0, b1, True))
        if w and b0 == ic0:
            sides.append((c0, a0, a1, False))
        if e and b1 == ic1:
            sides.append((c1, a0, a1, False))
        return sides

    connected = [False] * len(rooms)
    on_corridor = [i for i, room in enumerate(rooms) if corridor_sides(room)]
    for i in on_corridor:
        if rng.random() < style.corridor_door_p:
            connected[i] = True
    if not any(connected):
        connected[on_corridor[int(rng.integers(len(on_corridor)))]] = True
    for i, room in enumerate(rooms):
        if connected[i]:
            sides = corridor_sides(room)
            fixed, lo, hi, is_row = sides[int(rng.integers(len(sides)))]
            _door(rng, grid, fixed, lo, hi, is_row, style.door_w)

    # doors between neighbouring rooms until every room is connected, plus a few extra ones
    pairs = _neighbour_walls(rooms)
    while not all(connected):
        progress = [p for p in pairs if connected[p[0]] != connected[p[1]]]
        i, j, fixed, lo, hi, is_row = progress[int(rng.integers(len(progress)))]
        _door(rng, grid, fixed, lo, hi, is_row, style.door_w)
        connected[i] = connected[j] = True
    for _, _, fixed, lo, hi, is_row in pairs:
        if rng.random() < style.extra_door_p:
            _door(rng, grid, fixed, lo, hi, is_row, style.door_w)


def _neighbour_walls(rooms: list[tuple[int, int, int, int]]) -> list[tuple[int, int, int, int, int, bool]]:
    """(room i, room j, wall coordinate, overlap first, overlap last, wall is a row) per shared wall."""
    out = []
    for i, (a0, a1, b0, b1) in enumerate(rooms):
        for j in range(i + 1, len(rooms)):
            p0, p1, q0, q1 = rooms[j]
            if q0 == b1 + 2 or b0 == q1 + 2:
                lo, hi = max(a0, p0), min(a1, p1)
                if lo <= hi:
                    out.append((i, j, b1 + 1 if q0 == b1 + 2 else q1 + 1, lo, hi, False))
            if p0 == a1 + 2 or a0 == p1 + 2:
                lo, hi = max(b0, q0), min(b1, q1)
                if lo <= hi:
                    out.append((i, j, a1 + 1 if p0 == a1 + 2 else p1 + 1, lo, hi, True))
    return out


def _door(
    rng: np.random.Generator, grid: np.ndarray, fixed: int, lo: int, hi: int, is_row: bool, width: int
) -> None:
    """A door of ``width`` cells (1 if the wall is short) in a wall at ``fixed``, within [lo, hi]."""
    width = width if hi - lo + 1 >= 4 else 1
    start = int(rng.integers(lo, hi - width + 2))
    if is_row:
        grid[fixed, start : start + width] = DOOR
    else:
        grid[start : start + width, fixed] = DOOR


def _hall_floor(rng: np.random.Generator, geo: _Geometry) -> np.ndarray:
    """An open hall (all main area) with a few store rooms on the outer walls and free pillars.

    Every obstacle keeps two free cells to every other one, and store rooms touch the outer wall
    only, so the hall stays connected.
    """
    grid = _blank(geo)
    t, b, cols = geo.top, geo.bottom, geo.cols
    grid[t + 1 : b, 1 : cols - 1] = MAIN
    taken = np.zeros(grid.shape, dtype=bool)  # obstacles grown by 2 cells, and stair approaches
    taken[t + 1 : t + 5, geo.xn - 3 : geo.xn + CORRIDOR_W + 3] = True
    taken[b - 4 : b, geo.xs - 3 : geo.xs + CORRIDOR_W + 3] = True

    def free(a0: int, a1: int, b0: int, b1: int) -> bool:
        return not taken[a0 : a1 + 1, b0 : b1 + 1].any()

    def occupy(a0: int, a1: int, b0: int, b1: int) -> None:
        taken[max(a0 - 2, 0) : a1 + 3, max(b0 - 2, 0) : b1 + 3] = True

    area = (b - t - 1) * (cols - 2)
    for _ in range(int(rng.integers(1, 4)) + area // 2000):
        for _attempt in range(30):
            side = int(rng.integers(4))
            depth, length = int(rng.integers(4, 8)), int(rng.integers(5, 11))
            if side < 2:  # on the north (0) or south (1) wall
                b0 = int(rng.integers(1, cols - 1 - length + 1))
                a0, a1 = (t + 1, t + depth) if side == 0 else (b - depth, b - 1)
                b1 = b0 + length - 1
            else:  # on the west (2) or east (3) wall
                a0 = int(rng.integers(t + 1, b - length + 1))
                a1 = a0 + length - 1
                b0, b1 = (1, depth) if side == 2 else (cols - 1 - depth, cols - 2)
            if not free(a0, a1, b0, b1):
                continue
            grid[a0 : a1 + 1, b0 : b1 + 1] = WALL
            # the outer wall is the room's wall on its own side; the door is in the opposite wall
            if side == 0:
                grid[a0:a1, b0 + 1 : b1] = ROOM
                _door(rng, grid, a1, b0 + 1, b1 - 1, True, 2)
            elif side == 1:
                grid[a0 + 1 : a1 + 1, b0 + 1 : b1] = ROOM
                _door(rng, grid, a0, b0 + 1, b1 - 1, True, 2)
            elif side == 2:
                grid[a0 + 1 : a1, b0:b1] = ROOM
                _door(rng, grid, b1, a0 + 1, a1 - 1, False, 2)
            else:
                grid[a0 + 1 : a1, b0 + 1 : b1 + 1] = ROOM
                _door(rng, grid, b0, a0 + 1, a1 - 1, False, 2)
            occupy(a0, a1, b0, b1)
            break
    for _ in range(int(rng.integers(2, 6)) + area // 1500):
        for _attempt in range(30):
            a0 = int(rng.integers(t + 3, b - 4 + 1))
            b0 = int(rng.integers(3, cols - 5 + 1))
            if free(a0, a0 + 1, b0, b0 + 1):
                grid[a0 : a0 + 2, b0 : b0 + 2] = WALL
                occupy(a0, a0 + 1, b0, b0 + 1)
                break
    return grid


def _stairwells(grid: np.ndarray, geo: _Geometry, floor: int, n_floors: int) -> None:
    """Carve both stairwells: landing, opening through the outer wall, stair doors in the back wall.

    Up doors alternate between the landing's two end columns, so the down door on floor k sits at
    the up door of floor k - 1 and a middle floor's two doors are at different cells.
    """
    g = geo.grid_rows
    for x, back, landing, opening in (
        (geo.xn, 0, slice(1, WELL_DEPTH), geo.top),
        (geo.xs, g - 1, slice(g - WELL_DEPTH, g - 1), geo.bottom),
    ):
        grid[landing, x - 1 : x + CORRIDOR_W + 1] = MAIN
        grid[opening, x : x + CORRIDOR_W] = MAIN
        ends = (x - 1, x + CORRIDOR_W)
        if floor < n_floors - 1:
            grid[back, ends[floor % 2]] = UP
        if floor > 0:
            grid[back, ends[(floor - 1) % 2]] = DOWN


def _landing_exits(grid: np.ndarray, geo: _Geometry) -> None:
    """A 2 m exit in the west side wall of each stairwell's ground-floor landing, beside the cell
    where people come off the stairs (the up door is at the landing's west end on floor 1): the
    stairwell lets out straight into the open, as a building's stairs discharge at ground level.
    Two cells pass at least the flow a flight delivers (``stair_flow_per_s``, 1.2 p/s, against
    0.9-1.33 p/s through 1 m by IMO's criterion), with the floor's own people on top."""
    g = geo.grid_rows
    for x, rows in ((geo.xn, (1, 2)), (geo.xs, (g - 3, g - 2))):
        for r in rows:
            grid[r, x - 2] = EXIT


def _exits(rng: np.random.Generator, grid: np.ndarray, geo: _Geometry) -> None:
    """Exits on the outer wall where a corridor meets it (away from the stairwells)."""
    t, b, cols = geo.top, geo.bottom, geo.cols
    cands: list[tuple[int, int, int, int]] = []  # (row, col, step along the wall: drow, dcol)
    for c in range(1, cols - 1):
        near_n = geo.xn - 3 <= c <= geo.xn + CORRIDOR_W + 2
        near_s = geo.xs - 3 <= c <= geo.xs + CORRIDOR_W + 2
        if not near_n and grid[t, c] == WALL and grid[t + 1, c] == MAIN:
            cands.append((t, c, 0, 1))
        if not near_s and grid[b, c] == WALL and grid[b - 1, c] == MAIN:
            cands.append((b, c, 0, 1))
    for r in range(t + 1, b):
        if grid[r, 0] == WALL and grid[r, 1] == MAIN:
            cands.append((r, 0, 1, 0))
        if grid[r, cols - 1] == WALL and grid[r, cols - 2] == MAIN:
            cands.append((r, cols - 1, 1, 0))
    order = rng.permutation(len(cands))
    n_exits = 1 + int(rng.random() < 0.5) + (b - t + 1) * cols // 8000
    spacing = (b - t + 1 + cols) // 3
    placed: list[tuple[int, int]] = []
    for i in order:
        r, c, dr, dc = cands[int(i)]
        if any(abs(r - pr) + abs(c - pc) < spacing for pr, pc in placed):
            continue
        grid[r, c] = EXIT
        wide = (r + dr, c + dc, dr, dc) in cands and rng.random() < 0.5
        if wide:
            grid[r + dr, c + dc] = EXIT
        placed.append((r, c))
        if len(placed) == n_exits:
            break
