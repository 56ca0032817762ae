"""Shared fixtures of the experiment tests."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from firescape.building import generate_building, save_building
from firescape.building.model import CellType


@pytest.fixture(scope="module")
def small_level_world(tmp_path_factory) -> tuple[Path, Path]:
    """A small generated building (18 people) and a level for it (three sources on floor cells):
    the building file and the level file, in a folder of their own."""
    folder = tmp_path_factory.mktemp("small")
    building = generate_building(2, rows=20, cols=24, population_per_floor=6)
    path = folder / "small.yaml"
    save_building(building, path)
    sources = []
    for k, floor in enumerate((0, 1, 0)):
        rr, cc = np.nonzero(np.asarray(building.cells[floor]) == CellType.FLOOR)
        i = (len(rr) * (k + 1)) // 4
        sources.append(
            {"time_s": 10 * k, "floor": floor + 1, "x": float(cc[i]) + 0.5, "y": float(rr[i]) + 0.5}
        )
    level = {
        "firescape_level": 1,
        "name": "small",
        "building": "small",
        "spread_rate_per_s": 0.08,
        "spread_seed": 7,
        "sources": sources,
    }
    level_path = folder / "small_level.yaml"
    level_path.write_text(yaml.safe_dump(level))
    return path, level_path
