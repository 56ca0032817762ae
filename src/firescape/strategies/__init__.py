"""Scripted robot strategies, between the simulator and the env: ``none`` (no robots in the
building), ``greedy`` (the paper's Greedy baseline, :mod:`firescape.strategies.greedy`: map
knowledge, no forecast of the fire), ``planner`` (ours, :mod:`firescape.strategies.planner`:
greedy's robots with routes timed against a forecast fire) and ``lookahead`` / ``lookahead-oracle``
(the planner with decision-time rollouts on sampled / true futures,
:mod:`firescape.strategies.lookahead`; slow: every window each robot plays its alternatives out to
the end of the episode). Each drives a ``Simulation`` through ``act(sim)`` before each tick
(:class:`~firescape.strategies.base.Strategy`); :data:`SCRIPTED` maps their names to their classes."""

from __future__ import annotations

from firescape.strategies.base import Strategy
from firescape.strategies.greedy import PaperGreedyStrategy, paper_greedy_settings
from firescape.strategies.lookahead import Lookahead, LookaheadOracle
from firescape.strategies.none import NoRobots
from firescape.strategies.planner import PlannerSettings, PlannerStrategy

SCRIPTED: dict[str, type[Strategy]] = {
    "none": NoRobots,
    "greedy": PaperGreedyStrategy,
    "planner": PlannerStrategy,
    "lookahead": Lookahead,
    "lookahead-oracle": LookaheadOracle,
}

__all__ = [
    "Lookahead",
    "LookaheadOracle",
    "NoRobots",
    "PaperGreedyStrategy",
    "PlannerSettings",
    "PlannerStrategy",
    "SCRIPTED",
    "Strategy",
    "paper_greedy_settings",
]
