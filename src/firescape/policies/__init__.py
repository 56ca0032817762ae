"""Robot strategies: ``none`` (no robots in the building), ``greedy`` (scripted, full map knowledge)
and, later, learned policies. A strategy drives a ``Simulation`` through ``act(sim)`` before each tick."""

from __future__ import annotations

from firescape.policies.base import Strategy
from firescape.policies.greedy import GreedyStrategy
from firescape.policies.none import NoRobots

SCRIPTED = {"none": NoRobots, "greedy": GreedyStrategy}


def make_strategy(name: str) -> Strategy:
    """A fresh strategy by name ('none' or 'greedy')."""
    try:
        return SCRIPTED[name]()
    except KeyError:
        raise ValueError(f"unknown strategy '{name}': expected one of {', '.join(SCRIPTED)}") from None


__all__ = ["GreedyStrategy", "NoRobots", "Strategy", "make_strategy", "SCRIPTED"]
