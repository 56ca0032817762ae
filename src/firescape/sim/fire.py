"""Fire sources: snapping (eq. 8-9), validity of a placement, scenarios and level files."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from enum import Enum
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from firescape._strict import check_keys
from firescape._yaml import read_yaml
from firescape.building.model import Building, CellType

LEVEL_NAMES = ("L1", "L2", "L3", "L4", "L5")
# How a level's spread is drawn: "pinned" (the level's own spread_seed, the paper's Experiment 2) or
# "drawn" (from each episode's seed, the level's sources and times kept: Experiment 1, robustness).
# A level is named with the mode as a suffix, "L3:drawn"; a plain name (or ":pinned") is pinned.
SPREAD_MODES = ("pinned", "drawn")
# Table I: difficulty coefficient F per floor (1-based floor 1, 2, 3); above floor 3 we continue
# the table's step of 4 (ours).
FLOOR_DIFFICULTY = (1.5, 5.5, 9.5)


def floor_difficulty_coefficient(floor: int) -> float:
    """F for a 0-based floor index (Table I; +4 per floor above the third, ours)."""
    if floor < len(FLOOR_DIFFICULTY):
        return FLOOR_DIFFICULTY[floor]
    return FLOOR_DIFFICULTY[-1] + 4.0 * (floor - len(FLOOR_DIFFICULTY) + 1)


def difficulty(source_floors: list[int], spread_fires: int) -> float:
    """Eq. 11: h = (sum over sources of 1 / F_floor) * C."""
    return sum(1.0 / floor_difficulty_coefficient(f) for f in source_floors) * spread_fires


def snap_to_cell_centre(x_m: float, y_m: float, cell_size_m: float = 1.0) -> tuple[float, float]:
    """Eq. 8-9: a fire source goes to the centre of the cell that contains (x, y)."""
    return (
        (math.floor(x_m / cell_size_m) + 0.5) * cell_size_m,
        (math.floor(y_m / cell_size_m) + 0.5) * cell_size_m,
    )


class PlacementOutcome(Enum):
    """The result of asking for a fire source."""

    PLACED = "placed"
    RELOCATED = "relocated"  # outside training an invalid request goes to a random valid cell
    OUTSIDE = "outside the floor"
    WALL = "on a wall"
    DOOR = "on a door, stair door or exit"
    BURNING = "on a burning cell"
    OCCUPIED = "on a cell occupied by a person or robot"
    NO_FLOOR = "on a floor that does not exist"

    @property
    def made_fire(self) -> bool:
        return self in (PlacementOutcome.PLACED, PlacementOutcome.RELOCATED)


class FireMode(Enum):
    """Who decides where fire sources go."""

    LEVEL = "level"  # fixed sources, times and spread seed from a level file
    RANDOM = "random"  # uniformly random valid cells on uniformly random floors
    NONE = "none"  # no fire at all
    EXTERNAL = "external"  # the caller (the env's fire agent) places each due source


@dataclass(frozen=True)
class FireSource:
    """A scheduled source: time, 0-based floor and position in metres."""

    time_s: float
    floor: int
    x_m: float
    y_m: float


class LevelError(ValueError):
    """A malformed level file; the message names the file and key."""


@dataclass(frozen=True)
class Level:
    """A fixed fire scenario (Experiment 2)."""

    name: str
    building: str
    spread_rate_per_s: float
    spread_seed: int
    sources: tuple[FireSource, ...]
    description: str = ""
    source_file: str = ""
    spread: str = "pinned"  # one of SPREAD_MODES; "drawn": spread_seed unused, the episode's seed decides

    @property
    def spread_drawn(self) -> bool:
        return self.spread == "drawn"


def with_spread(level: Level, spread: str) -> Level:
    """``level`` with its spread ``pinned`` (unchanged) or ``drawn`` per episode (named "NAME:drawn")."""
    if spread not in SPREAD_MODES:
        raise LevelError(f"level '{level.name}': unknown spread '{spread}': expected pinned or drawn")
    if spread == "pinned":
        return level
    return dataclasses.replace(level, name=f"{level.name}:drawn", spread="drawn")


def split_spread(name: str) -> tuple[str, str]:
    """'L3:drawn' -> ('L3', 'drawn'); 'L3' and 'L3:pinned' -> ('L3', 'pinned')."""
    base, sep, mode = name.rpartition(":")
    if sep and mode in SPREAD_MODES and base:
        return base, mode
    return name, "pinned"


@dataclass(frozen=True)
class FireScenario:
    """A fire mode plus its level (for LEVEL) and, for RANDOM/EXTERNAL, the number of sources."""

    mode: FireMode
    level: Level | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_name(cls, name: str) -> FireScenario:
        """'L1'..'L5', 'random', 'none', or a path to a level file; a level may carry its spread
        mode as a suffix: 'L3:drawn' (spread from each episode's seed) or 'L3:pinned' (= 'L3')."""
        if name == "random":
            return cls(FireMode.RANDOM)
        if name == "none":
            return cls(FireMode.NONE)
        base, spread = split_spread(name)
        if base in LEVEL_NAMES:
            return cls(FireMode.LEVEL, level=with_spread(shipped_level(base), spread))
        path = Path(base)
        if path.suffix in (".yaml", ".yml") or path.exists():
            return cls(FireMode.LEVEL, level=with_spread(load_level(path), spread))
        raise LevelError(
            f"unknown level '{name}': expected one of {', '.join(LEVEL_NAMES)}, random, none, "
            "or the path of a level file, a level optionally with ':drawn' (its spread drawn per episode)"
        )

    @property
    def label(self) -> str:
        """The level's name, else ``extra["label"]`` (a fire agent's level name), else the mode's."""
        if self.level is not None:
            return self.level.name
        return str(self.extra.get("label", self.mode.value))


_LEVEL_KEYS = {
    "firescape_level",
    "name",
    "building",
    "description",
    "spread_rate_per_s",
    "spread_seed",
    "sources",
}
_SOURCE_KEYS = {"time_s", "floor", "x", "y"}


def parse_level(data: Any, source: str) -> Level:
    """Strictly convert a level mapping (floors 1-based in the file) into a Level."""

    def fail(msg: str) -> LevelError:
        return LevelError(f"{source}: {msg}")

    if not isinstance(data, dict):
        raise fail("expected a mapping at the top level")
    check_keys(data, _LEVEL_KEYS, source, LevelError)
    for key in ("firescape_level", "name", "spread_rate_per_s", "spread_seed", "sources"):
        if key not in data:
            raise fail(f"missing required key '{key}'")
    if data["firescape_level"] != 1:
        raise fail(f"key 'firescape_level': expected 1, got {data['firescape_level']!r}")
    rate = data["spread_rate_per_s"]
    if isinstance(rate, bool) or not isinstance(rate, (int, float)) or not 0 <= rate <= 10:
        raise fail(f"key 'spread_rate_per_s': expected a number in [0, 10], got {rate!r}")
    seed = data["spread_seed"]
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise fail(f"key 'spread_seed': expected a non-negative integer, got {seed!r}")
    sources_raw = data["sources"]
    if not isinstance(sources_raw, list) or not sources_raw:
        raise fail("key 'sources': expected a non-empty list of {time_s, floor, x, y}")
    sources = []
    for k, item in enumerate(sources_raw):
        where = f"sources[{k}]"
        if not isinstance(item, dict):
            raise fail(f"{where}: expected a mapping with keys time_s, floor, x, y")
        check_keys(item, _SOURCE_KEYS, f"{source}: {where}", LevelError)
        for key in _SOURCE_KEYS:
            if key not in item:
                raise fail(f"{where}: missing key '{key}'")
            v = item[key]
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise fail(f"{where}.{key}: expected a number, got {v!r}")
        if not isinstance(item["floor"], int) or item["floor"] < 1:
            raise fail(f"{where}.floor: expected a floor number >= 1, got {item['floor']!r}")
        if item["time_s"] < 0:
            raise fail(f"{where}.time_s: expected >= 0, got {item['time_s']!r}")
        sources.append(
            FireSource(float(item["time_s"]), int(item["floor"]) - 1, float(item["x"]), float(item["y"]))
        )
    sources.sort(key=lambda s: s.time_s)
    return Level(
        name=str(data["name"]),
        building=str(data.get("building", "default")),
        spread_rate_per_s=float(rate),
        spread_seed=int(seed),
        sources=tuple(sources),
        description=str(data.get("description", "")),
        source_file=source,
    )


def load_level(path: str | Path) -> Level:
    """Load a level file (YAML, read with safe_load)."""
    return parse_level(read_yaml(path, LevelError, "level file"), str(Path(path)))


def shipped_level(name: str) -> Level:
    """One of the shipped levels L1..L5 (for the default building)."""
    if name not in LEVEL_NAMES:
        raise LevelError(f"unknown shipped level '{name}': expected one of {', '.join(LEVEL_NAMES)}")
    ref = resources.files("firescape.levels").joinpath(f"{name}.yaml")
    return parse_level(yaml.safe_load(ref.read_text()), f"levels/{name}.yaml")


def check_level_fits(level: Level, building: Building) -> None:
    """A level names its building; its sources must lie on that building's floors."""
    for k, s in enumerate(level.sources):
        if s.floor >= building.n_floors or not (
            0 <= s.x_m < building.width_m and 0 <= s.y_m < building.depth_m
        ):
            raise LevelError(
                f"{level.source_file}: sources[{k}] (floor {s.floor + 1}, x {s.x_m}, y {s.y_m}) lies outside "
                f"building '{building.name}' ({building.n_floors} floors, {building.width_m} x "
                f"{building.depth_m} m); level '{level.name}' is made for building '{level.building}'. "
                "Use --level random, or write a level file for this building."
            )
        r, c = int(math.floor(s.y_m / building.cell_size_m)), int(math.floor(s.x_m / building.cell_size_m))
        kind = CellType(int(building.cells[s.floor, r, c]))
        if kind != CellType.FLOOR:
            raise LevelError(
                f"{level.source_file}: sources[{k}] (floor {s.floor + 1}, x {s.x_m}, y {s.y_m}) is on a "
                f"{kind.name.lower()} cell (row {r}, column {c}) of building '{building.name}'; a level's "
                "source must be on a floor cell, where it burns at its time whoever stands there."
            )
