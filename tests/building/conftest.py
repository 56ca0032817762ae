"""Helpers for writing small building files in tests."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from firescape.building import Building, CellType

FLOOR_1 = """\
#^######
#::....E
#::....#
########
"""
FLOOR_2 = """\
#v######
#::....#
#::....#
########
"""


@pytest.fixture
def building_data() -> dict[str, Any]:
    """A valid two-floor building: a stairwell in the north-west corner, an exit on floor 1."""
    return copy.deepcopy(
        {
            "firescape_building": 1,
            "name": "Small",
            "cell_size_m": 1.0,
            "stairwells": [{"name": "west", "rows": [1, 3], "cols": [1, 3]}],
            "floors": [
                {"name": "Ground", "population": 3, "map": FLOOR_1},
                {"name": "Upper", "population": 2, "map": FLOOR_2},
            ],
        }
    )


@pytest.fixture
def write_building(tmp_path: Path):
    """``write_building(data_or_text, name=...)`` writes a building file and returns its path."""

    def write(data: dict[str, Any] | str, name: str = "building.yaml") -> Path:
        path = tmp_path / name
        text = data if isinstance(data, str) else yaml.safe_dump(data, sort_keys=False)
        path.write_text(text, encoding="utf-8")
        return path

    return write


def _components(mask: np.ndarray) -> int:
    """Number of 4-connected groups of True cells."""
    seen = np.zeros_like(mask)
    count = 0
    rows, cols = mask.shape
    for r0, c0 in zip(*np.nonzero(mask), strict=True):
        if seen[r0, c0]:
            continue
        count += 1
        stack = [(r0, c0)]
        seen[r0, c0] = True
        while stack:
            r, c = stack.pop()
            for rr, cc in ((r + 1, c), (r - 1, c), (r, c + 1), (r, c - 1)):
                if 0 <= rr < rows and 0 <= cc < cols and mask[rr, cc] and not seen[rr, cc]:
                    seen[rr, cc] = True
                    stack.append((rr, cc))
    return count


@pytest.fixture
def count_rooms():
    """``count_rooms(building, floor)``: the number of rooms ('.' areas) on a floor (0-based)."""

    def count(building: Building, floor: int) -> int:
        return _components((building.cells[floor] == CellType.FLOOR) & ~building.main_area[floor])

    return count
