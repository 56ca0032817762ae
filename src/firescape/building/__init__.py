"""Buildings: the data model, the YAML file format, the default building and a generator."""

from firescape.building.generator import generate_building
from firescape.building.loader import BuildingError, default_building, load_building, save_building
from firescape.building.model import Building, CellType, Rect, StairDoor, Stairwell

__all__ = [
    "Building",
    "BuildingError",
    "CellType",
    "Rect",
    "StairDoor",
    "Stairwell",
    "default_building",
    "generate_building",
    "load_building",
    "save_building",
]
