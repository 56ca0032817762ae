"""The Greedy baseline (§V-B-1) as a strategy: the scripted robots live in
:mod:`firescape.strategies.planner`, below the env, so that the env can show a learner what they
would do (``route_features="greedy_plan"``)."""

from firescape.strategies.planner import GreedySettings, GreedyStrategy, Phase

__all__ = ["GreedySettings", "GreedyStrategy", "Phase"]
