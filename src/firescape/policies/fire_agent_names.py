"""The names of the fire agents (``fire-agent:NAME`` levels) without loading any: what a level name
says and which fire agents ship (:mod:`firescape.policies.fire_agents` plays them; this module imports
no torch, so that naming a level costs nothing)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

FIRE_AGENT_PREFIX = "fire-agent:"
FIRE_AGENT_DIR_ENV = "FIRESCAPE_FIRE_AGENT_DIR"
FIRE_AGENT_FILE = "fire_agent.pt"  # the name firescape.rl.fire_agent writes
_DETERMINISTIC = ":deterministic"

__all__ = [
    "FIRE_AGENT_DIR_ENV",
    "FIRE_AGENT_PREFIX",
    "is_fire_agent_level",
    "shipped_fire_agent_dir",
    "shipped_fire_agents",
    "split_fire_agent_level",
]


def shipped_fire_agent_dir() -> Path:
    """``$FIRESCAPE_FIRE_AGENT_DIR`` if set, else the package's ``data/fire_agents/``."""
    override = os.environ.get(FIRE_AGENT_DIR_ENV)
    if override:
        return Path(override)
    return Path(__file__).resolve().parents[1] / "data" / "fire_agents"


def shipped_fire_agents() -> list[str]:
    """The names of the shipped fire agents (folders holding a ``fire_agent.pt``), sorted."""
    folder = shipped_fire_agent_dir()
    if not folder.is_dir():
        return []
    return sorted(p.name for p in folder.iterdir() if (p / FIRE_AGENT_FILE).is_file())


def is_fire_agent_level(level: Any) -> bool:
    """Whether a level name names a fire agent (``fire-agent:NAME``)."""
    return isinstance(level, str) and level.startswith(FIRE_AGENT_PREFIX)


def split_fire_agent_level(level: str) -> tuple[str, bool]:
    """``(NAME, deterministic)`` of ``fire-agent:NAME[:deterministic]``."""
    name = level[len(FIRE_AGENT_PREFIX) :]
    if name.endswith(_DETERMINISTIC):
        return name[: -len(_DETERMINISTIC)], True
    return name, False
