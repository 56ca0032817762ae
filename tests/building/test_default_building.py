"""The shipped default building (docs/design.md §1.2)."""

from __future__ import annotations

import numpy as np

from firescape.building import Building, CellType, default_building
from firescape.building.loader import reachable_from_exits


def test_default_building_loads_with_three_floors_and_sixty_people():
    b = default_building()
    assert b.n_floors == 3
    assert (b.rows, b.cols) == (48, 60)
    assert b.population == 60 and b.population_per_floor == (20, 20, 20)
    assert b.floor_names == ("Floor 1", "Floor 2", "Floor 3")
    assert b.source.endswith("default.yaml")


def test_default_building_is_cached():
    assert default_building() is default_building()


def test_main_structure_is_sixty_by_forty_metres_with_the_stairwells_outside_it():
    b = default_building()
    well = b.stairwell_index()[0] >= 0
    walkable_outside_wells = b.walkable.any(axis=0) & ~well
    rows = np.nonzero(walkable_outside_wells.any(axis=1))[0]
    # walkable cells (openings included) lie in rows 5..44 (1-based), walls around them
    assert rows.min() == 4 and rows.max() == 43
    assert (b.cells[:, 4, :][:, [0, 59]] == CellType.WALL).all()
    names = {w.name: w.rect for w in b.stairwells}
    assert set(names) == {"north", "south"}
    assert names["north"].row1 < 4 and names["south"].row0 > 43


def test_floor_one_has_exactly_one_exit_on_its_outer_wall_and_no_other_floor_has_one():
    b = default_building()
    exits = np.argwhere(b.cells == CellType.EXIT)
    assert set(exits[:, 0]) == {0}
    # one opening: the exit cells form a single straight run on the outer wall
    rows, cols = set(exits[:, 1]), sorted(exits[:, 2])
    assert len(rows) == 1 and cols == list(range(cols[0], cols[0] + len(cols))) and len(cols) <= 2
    r = rows.pop()
    assert r in (4, 43)


def test_stair_doors_link_floor_one_to_two_and_two_to_three_in_both_stairwells():
    b = default_building()
    kinds = {(d.floor, b.stairwells[d.stairwell].name, d.kind) for d in b.stair_doors}
    up, down = CellType.STAIR_UP, CellType.STAIR_DOWN
    for well in ("north", "south"):
        assert {(0, well, up), (1, well, down), (1, well, up), (2, well, down)} <= kinds
    assert len(b.stair_doors) == 8
    for d in b.stair_doors:
        p = b.stair_doors[d.partner]
        assert (p.row, p.col, p.stairwell) == (d.row, d.col, d.stairwell)
        assert abs(p.floor - d.floor) == 1
    middle = [(d.row, d.col) for d in b.stair_doors if d.floor == 1]
    assert len(set(middle)) == len(middle)
    for w in b.stairwells:
        assert all(cell is not None for cell in w.interior_cells)


def test_every_walkable_cell_of_the_default_building_reaches_the_exit():
    b = default_building()
    assert (reachable_from_exits(b) == b.walkable).all()


def test_floor_one_has_many_small_rooms_floor_two_fewer_and_floor_three_is_mostly_open(count_rooms):
    b = default_building()
    rooms = [count_rooms(b, f) for f in range(3)]
    assert rooms[0] >= 25
    assert 3 <= rooms[1] < rooms[0] // 2
    hall = b.main_area[2].sum() / b.walkable[2].sum()
    assert hall > 0.8
    assert rooms[2] <= 3


def test_fire_in_the_floor_one_spine_cuts_the_north_stairwell_from_the_exit_but_floor_two_goes_around():
    b = default_building()
    maps = [m.split("\n") for m in b.to_maps()]
    # fill the central spine (rows 35-36, columns 30-31, 1-based) of floor 1 with "fire" (walls)
    for r in (34, 35):
        maps[0][r] = maps[0][r][:29] + "##" + maps[0][r][31:]
    wells = [(w.name, w.rect) for w in b.stairwells]
    burnt = Building.from_maps(["\n".join(m) for m in maps], stairwells=wells)
    north = next(w for w in b.stairwells if w.name == "north")
    landing = north.interior_cells[0]
    # with stairs: still reachable, up and over floor 2
    assert reachable_from_exits(burnt)[0][landing]
    # without stairs (a building that is only floor 1): cut off
    alone = Building.from_maps(["\n".join(maps[0]).replace("^", ":")], stairwells=[])
    assert not reachable_from_exits(alone)[0][landing]
    intact = Building.from_maps([b.to_maps()[0].replace("^", ":")], stairwells=[])
    assert reachable_from_exits(intact)[0][landing]
