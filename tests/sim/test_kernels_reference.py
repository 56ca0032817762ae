"""The compiled kernels against slow, plain reference implementations.

* ``cast_ray`` / ``line_of_sight`` against fine-step sampling along the ray (0.001 m steps);
* ``spread_fire`` against a cell-by-cell loop that draws with ``rng.uniform.py_func``;
* ``rng.uniform`` against a pure-integer splitmix64;
* the integer constants at the top of ``kernels`` against the IntEnums they mirror.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from firescape.building import default_building
from firescape.building.model import CellType
from firescape.sim import kernels as K
from firescape.sim.rng import uniform
from firescape.sim.simulation import Simulation
from firescape.sim.state import Command, LeaderKind, PersonEvent, PersonMode, PersonStatus, TargetKind

STEP = 1e-3  # reference sampling step along a ray (m)
CORNER_EPS = 2e-3  # rays passing this close to a grid corner are ambiguous at STEP resolution
KINDS = (CellType.DOOR, CellType.STAIR_UP, CellType.STAIR_DOWN, CellType.EXIT)


@pytest.fixture(scope="module")
def world():
    b = default_building()
    sim = Simulation(b)
    signs = np.ascontiguousarray(sim._signs)  # the sign grid the simulator passes to cast_ray
    return b, signs


# ----------------------------------------------------------------------------------------------
# ray casting
# ----------------------------------------------------------------------------------------------
def _sample(x0: float, y0: float, angle: float, max_dist: float, cs: float):
    """Cells visited by the ray, in order, as (entry distance, row, col), and for each the distance
    from the ray's samples to the nearest grid corner on the way into it (m)."""
    s = np.arange(0.0, max_dist + STEP, STEP)
    gx = (x0 + s * math.cos(angle)) / cs
    gy = (y0 + s * math.sin(angle)) / cs
    near = np.hypot(gx - np.round(gx), gy - np.round(gy)) * cs
    near[0] = np.inf
    col = np.floor(gx).astype(np.int64)
    row = np.floor(gy).astype(np.int64)
    change = np.nonzero((col[1:] != col[:-1]) | (row[1:] != row[:-1]))[0] + 1
    closest = np.minimum.accumulate(near)
    # the exact entry distance lies between two samples: take the midpoint (error <= STEP / 2)
    return [
        (float(s[k] - STEP / 2), int(row[k]), int(col[k]), float(closest[min(k + 1, len(s) - 1)]))
        for k in change
    ]


def reference_cast_ray(cells_f, burning_f, sign_f, x0, y0, angle, max_dist, cs):
    """Distance to the first wall (or the grid's edge, or max_dist) and the first sighting of each
    kind: {row of hits: (distance, flat cell)}, with rows as in ``kernels.cast_ray``. None when the
    ray passes so close to a grid corner before it stops that 1 mm sampling cannot tell which
    cells it crosses."""
    rows, cols = cells_f.shape
    hits: dict[int, tuple[float, int]] = {}
    for d, r, c, corner in _sample(x0, y0, angle, max_dist, cs):
        if d > max_dist:
            break
        if corner < CORNER_EPS:
            return None
        if not (0 <= r < rows and 0 <= c < cols) or cells_f[r, c] == CellType.WALL:
            return d, hits
        flat = r * cols + c
        if burning_f[r, c]:
            hits.setdefault(1, (d, flat))
        t = int(cells_f[r, c])
        if t >= CellType.DOOR:
            hits.setdefault(t, (d, flat))
        for k, row in ((0, CellType.STAIR_DOWN), (1, CellType.STAIR_UP), (2, CellType.EXIT)):
            if sign_f[r, c, k] >= 0:
                hits.setdefault(int(row), (d, int(sign_f[r, c, k])))
    return max_dist, hits


def _random_rays(b, n: int, seed: int):
    """Random rays from walkable points; a quarter of them start near an exit (there are few)."""
    rng = np.random.default_rng(seed)
    walk = np.argwhere(b.cells != CellType.WALL)
    exits = np.argwhere(b.cells == CellType.EXIT)
    near_exit = walk[
        np.min(
            np.abs(walk[:, None, :] - exits[None, :, :]).sum(-1)
            + 100 * (walk[:, None, 0] != exits[None, :, 0]),
            axis=1,
        )
        <= 6
    ]
    for k in range(n):
        pool = near_exit if k % 4 == 0 and len(near_exit) else walk
        f, r, c = pool[rng.integers(len(pool))]
        x0 = (c + rng.uniform(0.02, 0.98)) * b.cell_size_m
        y0 = (r + rng.uniform(0.02, 0.98)) * b.cell_size_m
        angle = float(rng.uniform(-math.pi, math.pi))
        yield int(f), float(x0), float(y0), angle, float(rng.choice([3.0, 10.0, 40.0]))


@pytest.mark.parametrize("with_fire", [False, True])
def test_cast_ray_matches_fine_sampling(world, with_fire: bool) -> None:
    b, signs = world
    cs = b.cell_size_m
    rng = np.random.default_rng(5)
    burning = np.zeros(b.cells.shape, dtype=np.bool_)
    if with_fire:
        burning = (rng.random(b.cells.shape) < 0.05) & (b.cells == CellType.FLOOR)
    if not with_fire:
        signs = np.full_like(signs, -1)  # pure geometry first
    hits = np.empty((6, 2))
    checked = ambiguous = 0
    seen_kinds: set[int] = set()
    for f, x0, y0, angle, max_dist in _random_rays(b, 400, seed=17 + with_fire):
        ref = reference_cast_ray(b.cells[f], burning[f], signs[f], x0, y0, angle, max_dist, cs)
        if ref is None:
            ambiguous += 1
            continue
        checked += 1
        got = K.cast_ray(b.cells[f], burning[f], signs[f], x0, y0, angle, max_dist, cs, hits)
        where = f"floor {f}, from ({x0:.4f}, {y0:.4f}), angle {angle:.5f}, max {max_dist}"
        ref_d, ref_hits = ref
        assert got == pytest.approx(ref_d, abs=1e-3), where
        for row in (1, *KINDS):
            if row in ref_hits:
                seen_kinds.add(int(row))
                assert hits[row, 1] == ref_hits[row][1], f"{where}: row {row} cell"
                assert hits[row, 0] == pytest.approx(ref_hits[row][0], abs=1e-3), f"{where}: row {row} dist"
            else:
                assert hits[row, 0] == -1.0 and hits[row, 1] == -1.0, f"{where}: row {row} unexpected"
    assert checked >= 0.95 * (checked + ambiguous)
    assert CellType.DOOR in seen_kinds
    if with_fire:
        assert {1, int(CellType.STAIR_DOWN), int(CellType.STAIR_UP), int(CellType.EXIT)} <= seen_kinds


def reference_line_of_sight(cells_f, x0, y0, x1, y1, cs):
    """No wall in any cell the segment crosses strictly between its end cells."""
    dist = math.hypot(x1 - x0, y1 - y0)
    end = (int(math.floor(y1 / cs)), int(math.floor(x1 / cs)))
    rows, cols = cells_f.shape
    for d, r, c, corner in _sample(x0, y0, math.atan2(y1 - y0, x1 - x0), dist, cs):
        if corner < CORNER_EPS:
            return None
        if d > dist or (r, c) == end:
            return True
        if not (0 <= r < rows and 0 <= c < cols) or cells_f[r, c] == CellType.WALL:
            return False
    return True


def test_line_of_sight_matches_fine_sampling(world) -> None:
    b, _ = world
    cs = b.cell_size_m
    rng = np.random.default_rng(3)
    results = []
    for f in range(b.n_floors):
        walk = np.argwhere(b.cells[f] != CellType.WALL)
        for _ in range(150):
            (r0, c0), (r1, c1) = walk[rng.integers(len(walk), size=2)]
            x0, y0 = (c0 + rng.uniform(0.05, 0.95)) * cs, (r0 + rng.uniform(0.05, 0.95)) * cs
            x1, y1 = (c1 + rng.uniform(0.05, 0.95)) * cs, (r1 + rng.uniform(0.05, 0.95)) * cs
            if math.hypot(x1 - x0, y1 - y0) > 25.0:  # keep the segments in one neighbourhood
                x1, y1 = x0 + (x1 - x0) * 0.2, y0 + (y1 - y0) * 0.2
                if b.cells[f, int(y1 // cs), int(x1 // cs)] == CellType.WALL:
                    continue
            ref = reference_line_of_sight(b.cells[f], x0, y0, x1, y1, cs)
            if ref is None:
                continue
            got = K.line_of_sight(b.cells[f], x0, y0, x1, y1, cs)
            assert got == ref, f"floor {f}: ({x0:.4f}, {y0:.4f}) -> ({x1:.4f}, {y1:.4f})"
            results.append(got)
    assert len(results) > 300
    assert 0.1 < np.mean(results) < 0.9  # both answers occur


# ----------------------------------------------------------------------------------------------
# random numbers and fire spread
# ----------------------------------------------------------------------------------------------
_MASK = (1 << 64) - 1


def _splitmix64(x: int) -> int:
    z = (x + 0x9E3779B97F4A7C15) & _MASK
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & _MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & _MASK
    return z ^ (z >> 31)


def _uniform_int(seed: int, a: int, b: int, c: int) -> float:
    h = _splitmix64(seed ^ _splitmix64(a ^ _splitmix64(b ^ _splitmix64(c))))
    return (h >> 11) / 2.0**53


def test_uniform_matches_pure_integer_splitmix() -> None:
    rng = np.random.default_rng(0)
    draws = []
    for _ in range(300):
        seed = int(rng.integers(2**62))
        a, b, c = (int(v) for v in rng.integers(0, 2**31, size=3))
        u = uniform(seed, a, b, c)
        assert u == _uniform_int(seed, a, b, c)
        assert uniform.py_func(seed, a, b, c) == u
        draws.append(u)
    draws = np.array(draws)
    assert draws.min() >= 0.0 and draws.max() < 1.0
    assert 0.4 < draws.mean() < 0.6


def call_spread_fire(cells, burning, seed, tick, p_ignite, new_burning, spread_count):
    """``kernels.spread_fire`` with the per-floor "has fire" mask and a zeroed exposure scratch,
    which must come back all zero."""
    exposure = np.zeros(cells.shape, dtype=np.int8)
    made = K.spread_fire(
        cells, burning, burning.any(axis=(1, 2)), seed, tick, p_ignite, new_burning, spread_count, exposure
    )
    assert not exposure.any()
    return made


def reference_spread(cells, burning, seed, tick, p_ignite):
    """New burning cells (set of (f, r, c)) and the count per floor."""
    n_floors, rows, cols = cells.shape
    new = set()
    for f in range(n_floors):
        for r in range(rows):
            for c in range(cols):
                if burning[f, r, c] or cells[f, r, c] not in (CellType.FLOOR, CellType.DOOR):
                    continue
                n = sum(
                    1
                    for rr, cc in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1))
                    if 0 <= rr < rows and 0 <= cc < cols and burning[f, rr, cc]
                )
                if n == 0:
                    continue
                p = 1.0 - (1.0 - p_ignite) ** n
                if uniform.py_func(seed, tick, (f * rows + r) * cols + c, K.P_FIRE) < p:
                    new.add((f, r, c))
    counts = np.bincount([f for f, _, _ in new], minlength=n_floors)
    return new, counts


@pytest.mark.parametrize("p_ignite", [0.005, 0.3, 0.9])
def test_spread_fire_matches_reference(world, p_ignite: float) -> None:
    b, _ = world
    cells = np.ascontiguousarray(b.cells, dtype=np.int8)
    rng = np.random.default_rng(int(p_ignite * 1000))
    made_total = 0
    for trial in range(6):
        density = (0.01, 0.05, 0.2)[trial % 3]
        burning = (rng.random(cells.shape) < density) & (cells != CellType.WALL)
        seed = int(rng.integers(2**62))
        tick = int(rng.integers(0, 3000))
        new_burning = np.zeros_like(burning)
        counts = np.full(b.n_floors, 7, dtype=np.int64)  # the kernel adds to what is there
        made = call_spread_fire(cells, burning, seed, tick, p_ignite, new_burning, counts)
        ref_new, ref_counts = reference_spread(cells, burning, seed, tick, p_ignite)
        got_new = {tuple(int(v) for v in idx) for idx in np.argwhere(new_burning & ~burning)}
        assert got_new == ref_new
        assert np.array_equal(new_burning, burning | _mask(cells.shape, ref_new))
        assert made == len(ref_new)
        assert np.array_equal(counts - 7, ref_counts)
        made_total += made
    assert made_total > 0


def test_spread_fire_never_ignites_walls_or_stair_doors_and_depends_on_the_tick(world) -> None:
    b, _ = world
    cells = np.ascontiguousarray(b.cells, dtype=np.int8)
    burning = cells != CellType.WALL  # everything walkable burns except a hole per floor
    burning = burning & (np.random.default_rng(1).random(cells.shape) < 0.5)
    outs = []
    for tick in (10, 11):
        new_burning = np.zeros_like(burning)
        call_spread_fire(cells, burning, 99, tick, 0.5, new_burning, np.zeros(b.n_floors, dtype=np.int64))
        fresh = new_burning & ~burning
        assert not np.any(fresh & ~np.isin(cells, (CellType.FLOOR, CellType.DOOR)))
        outs.append(fresh)
    assert not np.array_equal(outs[0], outs[1])


def _mask(shape, cells) -> np.ndarray:
    m = np.zeros(shape, dtype=np.bool_)
    for f, r, c in cells:
        m[f, r, c] = True
    return m


# ----------------------------------------------------------------------------------------------
# constants
# ----------------------------------------------------------------------------------------------
CONSTANTS = {
    CellType: {m.name: m.name for m in CellType},
    PersonStatus: {m.name: m.name for m in PersonStatus},
    PersonMode: {m.name: m.name for m in PersonMode},
    LeaderKind: {"NONE": "L_NONE", "ROBOT": "L_ROBOT", "HUMAN": "L_HUMAN"},
    TargetKind: {m.name: f"T_{m.name}" for m in TargetKind},
    Command: {"EXIT": "C_EXIT", "DOWNSTAIRS": "C_DOWN", "UPSTAIRS": "C_UP"},
    PersonEvent: {m.name: f"E_{m.name}" for m in PersonEvent},
}


@pytest.mark.parametrize("enum", list(CONSTANTS), ids=lambda e: e.__name__)
def test_kernel_constants_mirror_the_enums(enum) -> None:
    names = CONSTANTS[enum]
    assert set(names) == {m.name for m in enum}, "every member needs a kernel constant"
    for member in enum:
        const = names[member.name]
        assert hasattr(K, const), f"kernels lacks {const} for {enum.__name__}.{member.name}"
        value = getattr(K, const)
        assert isinstance(value, int) and value == int(member), f"kernels.{const} = {value}, {member!r}"
    values = [getattr(K, names[m.name]) for m in enum]
    assert len(set(values)) == len(values)
