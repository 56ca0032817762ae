"""Fingerprints of what a results row was made from, so that a resumed run never mixes inputs.

Every row of a results file carries ``inputs``: four short digests, ``building:… level:… strategy:…
config:…``, of

- the building's content (cells, main areas, spawn areas, head counts, stairwells, floor names,
  cell size and name: what the simulator reads, so re-saving the same building gives the same digest),
- the level's content (its sources, spread rate, spread seed and building field; ``random`` and
  ``none`` digest their name),
- the strategy (a scripted strategy's name; a learned one's policy file, byte for byte),
- the run's settings (the simulator config, the population override and the reward variant of
  ``group_return``).

``--resume`` compares each stored row's ``inputs`` with this run's and refuses, in one line naming the
part that changed, to continue a file whose rows were made from other inputs.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from pathlib import Path
from typing import Any

import numpy as np

from firescape.building.model import Building
from firescape.sim.config import SimConfig

PARTS: tuple[str, ...] = ("building", "level", "strategy", "config")
_DIGITS = 12  # hex digits kept of each SHA-256


def _digest(*chunks: bytes) -> str:
    h = hashlib.sha256()
    for chunk in chunks:
        h.update(len(chunk).to_bytes(8, "little"))
        h.update(chunk)
    return h.hexdigest()[:_DIGITS]


def _json(value: Any) -> bytes:
    return json.dumps(value, sort_keys=True, default=str).encode()


def building_digest(building: Building) -> str:
    """The digest of everything the simulator reads from the building."""
    arrays = [np.ascontiguousarray(a) for a in (building.cells, building.main_area, building.spawn_mask)]
    meta = {
        "name": building.name,
        "cell_size_m": building.cell_size_m,
        "population_per_floor": list(building.population_per_floor),
        "floor_names": list(building.floor_names),
        "stairwells": [dataclasses.astuple(s) for s in building.stairwells],
        "stair_doors": [
            (d.floor, d.row, d.col, int(d.kind), d.stairwell, d.partner) for d in building.stair_doors
        ],
        "shape": list(building.cells.shape),
    }
    return _digest(_json(meta), *(a.tobytes() for a in arrays))


def level_digest(scenario: Any) -> str:
    """The digest of a ``FireScenario``: its level's content, or its mode's name."""
    level = scenario.level
    if level is None:
        return _digest(_json({"mode": scenario.mode.value, "extra": scenario.extra}))
    content = {
        "name": level.name,
        "building": level.building,
        "spread_rate_per_s": level.spread_rate_per_s,
        "spread_seed": level.spread_seed,
        "sources": [dataclasses.astuple(s) for s in level.sources],
    }
    if level.spread_drawn:  # only then: a pinned level's digest is the one it always had
        content["spread"] = level.spread
    return _digest(_json(content))


def strategy_digest(name: str, strategy: Any) -> str:
    """A scripted strategy's name, or the bytes of a learned strategy's policy file."""
    policy = getattr(strategy, "policy", None)
    path = getattr(policy, "path", None)
    if path is None:
        return _digest(name.encode())
    return _digest(Path(path).read_bytes())


def config_digest(config: SimConfig | None, population: int | None, reward: str) -> str:
    """The digest of the run's settings that change a row."""
    sim = dataclasses.asdict(config or SimConfig())
    return _digest(_json({"sim": sim, "population": population, "reward": reward}))


def fingerprint(parts: dict[str, str]) -> str:
    """The ``inputs`` column: ``building:… level:… strategy:… config:…``."""
    return " ".join(f"{part}:{parts[part]}" for part in PARTS)


def parse_fingerprint(text: str) -> dict[str, str] | None:
    """The parts of an ``inputs`` value, or None if it is not one."""
    parts = {}
    for item in text.split():
        key, _, value = item.partition(":")
        parts[key] = value
    return parts if set(parts) == set(PARTS) else None


def changed_parts(stored: str, current: str) -> list[str]:
    """The parts that differ between two ``inputs`` values (all of them if ``stored`` is malformed)."""
    old, new = parse_fingerprint(stored), parse_fingerprint(current)
    if old is None or new is None:
        return list(PARTS)
    return [part for part in PARTS if old[part] != new[part]]
