"""The seeded procedural building generator."""

from __future__ import annotations

import time

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from firescape.building import Building, BuildingError, CellType, generate_building
from firescape.building.generator import generate_building_data
from firescape.building.loader import building_from_data, reachable_from_exits
from firescape.sim.config import SimConfig

SIZES = [(3, 40, 60), (1, 20, 24), (2, 23, 31), (4, 35, 80), (6, 60, 40)]


def check_structure(b: Building, n_floors: int, rows: int, cols: int) -> None:
    assert b.cells.shape == (n_floors, rows + 8, cols)
    assert (reachable_from_exits(b) == b.walkable).all()
    # the main structure is walled in; the stairwells lie outside it, north and south
    top, bottom = 4, rows + 3
    for f in range(n_floors):
        wall_ring = np.concatenate([b.cells[f, top + 1 : bottom, 0], b.cells[f, top + 1 : bottom, cols - 1]])
        assert set(np.unique(wall_ring)) <= {CellType.WALL, CellType.EXIT}
    exits = np.argwhere(b.cells == CellType.EXIT)
    assert len(exits) >= 1 and (exits[:, 0] == 0).all()
    for _, r, c in exits:  # in the outer wall, or in the side wall of a stairwell's landing
        assert r in (top, bottom) or c in (0, cols - 1) or any(w.rect.contains(r, c) for w in b.stairwells)
    if n_floors > 1:
        wells = {w.name: w.rect for w in b.stairwells}
        assert set(wells) == {"north", "south"}
        assert wells["north"].row1 < top and wells["south"].row0 > bottom
        assert len(b.stair_doors) == 4 * (n_floors - 1)
        for d in b.stair_doors:
            p = b.stair_doors[d.partner]
            assert (p.row, p.col) == (d.row, d.col) and abs(p.floor - d.floor) == 1
    else:
        assert b.stairwells == () and b.stair_doors == ()


@pytest.mark.parametrize(("n_floors", "rows", "cols"), SIZES)
def test_generated_buildings_are_valid_over_several_seeds_and_sizes(n_floors, rows, cols):
    for seed in range(8):
        b = generate_building(seed, n_floors=n_floors, rows=rows, cols=cols)
        check_structure(b, n_floors, rows, cols)
        assert b.population == 20 * n_floors


@settings(max_examples=40, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    n_floors=st.integers(1, 5),
    rows=st.integers(20, 70),
    cols=st.integers(24, 100),
)
def test_any_seed_and_size_gives_a_valid_building(seed, n_floors, rows, cols):
    check_structure(generate_building(seed, n_floors=n_floors, rows=rows, cols=cols), n_floors, rows, cols)


def _walk_m(b: Building, f: int, start: tuple[int, int]) -> np.ndarray:
    """Metres walked (4-neighbour steps of a cell) from ``start`` to every walkable cell of floor
    ``f``; inf where it cannot be reached."""
    dist = np.full(b.cells.shape[1:], np.inf)
    dist[start] = 0.0
    frontier = [start]
    while frontier:
        nxt = []
        for r, c in frontier:
            for rr, cc in ((r + 1, c), (r - 1, c), (r, c + 1), (r, c - 1)):
                if 0 <= rr < b.rows and 0 <= cc < b.cols and b.walkable[f, rr, cc] and dist[rr, cc] == np.inf:
                    dist[rr, cc] = dist[r, c] + b.cell_size_m
                    nxt.append((rr, cc))
        frontier = nxt
    return dist


@pytest.mark.parametrize(("n_floors", "rows", "cols"), [s for s in SIZES if s[0] > 1] + [(8, 40, 60)])
def test_every_stairwell_lets_out_through_a_wide_exit_in_sign_range_of_its_ground_landing(
    n_floors: int, rows: int, cols: int
) -> None:
    """People coming down to floor 1 see a way out: an exit of two cells or more within the sign
    range of the cell where they come off the stairs, by a walk no longer than that range."""
    sign_range_m = SimConfig().sign_range_m
    for seed in range(6):
        b = generate_building(seed, n_floors=n_floors, rows=rows, cols=cols)
        for w, well in enumerate(b.stairwells):
            (door,) = [d for d in b.stair_doors if d.stairwell == w and d.floor == 0]
            assert door.kind == CellType.STAIR_UP
            landing = [
                (door.row + dr, door.col + dc)
                for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1))
                if 0 <= door.row + dr < b.rows and b.cells[0, door.row + dr, door.col + dc] == CellType.FLOOR
            ]
            assert landing, f"seed {seed}: the {well.name} door on floor 1 has no landing"
            walk = _walk_m(b, 0, landing[0])
            near = (b.cells[0] == CellType.EXIT) & (walk <= sign_range_m)
            assert near.sum() >= 2, f"seed {seed}: under 2 m of exit within {sign_range_m} m of {well.name}"
            rr, cc = np.nonzero(near)
            straight = np.hypot(rr - landing[0][0], cc - landing[0][1]) * b.cell_size_m
            assert straight.min() <= sign_range_m


def test_generated_data_passes_the_loader_validation():
    data = generate_building_data(4)
    b = building_from_data(data, file="generated.yaml")
    assert b.source == "generated.yaml"
    assert data["firescape_building"] == 1 and len(data["floors"]) == 3


def test_same_seed_gives_the_same_building():
    a, b = generate_building(17), generate_building(17)
    assert a.to_maps() == b.to_maps()
    assert a.stairwells == b.stairwells and a.stair_doors == b.stair_doors
    assert np.array_equal(a.spawn_mask, b.spawn_mask)


def test_different_seeds_give_different_buildings():
    maps = {tuple(generate_building(seed).to_maps()) for seed in range(10)}
    assert len(maps) == 10


def test_floor_one_has_more_rooms_than_the_floors_above_and_the_top_floor_is_open(count_rooms):
    for seed in range(5):
        b = generate_building(seed)
        rooms = [count_rooms(b, f) for f in range(3)]
        assert rooms[0] > rooms[1] > rooms[2] >= 1
        assert b.main_area[2].sum() > 0.8 * b.walkable[2].sum()


def test_big_building_with_six_thousand_people_is_generated_quickly():
    start = time.perf_counter()
    b = generate_building(1, rows=120, cols=200, population_per_floor=2000)
    elapsed = time.perf_counter() - start
    assert b.population == 6000 and b.cells.shape == (3, 128, 200)
    assert elapsed < 3.0
    assert (reachable_from_exits(b) == b.walkable).all()


def test_name_and_population_are_used():
    b = generate_building(2, name="Test tower", population_per_floor=7, n_floors=2)
    assert b.name == "Test tower" and b.population_per_floor == (7, 7)
    assert generate_building(2).name == "Generated building (seed 2)"


@pytest.mark.parametrize(
    "kwargs", [{"rows": 10}, {"cols": 12}, {"n_floors": 0}, {"population_per_floor": -1}, {"rows": 30.5}]
)
def test_impossible_parameters_are_rejected(kwargs):
    with pytest.raises(ValueError):
        generate_building(0, **kwargs)


def test_too_many_people_for_the_floor_is_a_building_error():
    with pytest.raises(BuildingError, match="population"):
        generate_building(0, rows=20, cols=24, population_per_floor=10_000)
