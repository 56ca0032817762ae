"""Scripted robot strategies, between the simulator and the env: ``none`` (no robots in the
building), ``greedy`` (the planner of :mod:`firescape.strategies.planner`, full map knowledge) and
``lookahead`` / ``lookahead-oracle`` (greedy with decision-time rollouts on sampled / true futures,
:mod:`firescape.strategies.lookahead`; slow: every window each robot plays its alternatives out to
the end of the episode). Each drives a ``Simulation`` through ``act(sim)`` before each tick
(:class:`~firescape.strategies.base.Strategy`); :data:`SCRIPTED` maps their names to their classes."""

from __future__ import annotations

from firescape.strategies.base import Strategy
from firescape.strategies.lookahead import Lookahead, LookaheadOracle
from firescape.strategies.none import NoRobots
from firescape.strategies.planner import GreedySettings, GreedyStrategy

SCRIPTED: dict[str, type[Strategy]] = {
    "none": NoRobots,
    "greedy": GreedyStrategy,
    "lookahead": Lookahead,
    "lookahead-oracle": LookaheadOracle,
}

__all__ = [
    "GreedySettings",
    "GreedyStrategy",
    "Lookahead",
    "LookaheadOracle",
    "NoRobots",
    "SCRIPTED",
    "Strategy",
]
