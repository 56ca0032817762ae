"""The planner (ours) as a strategy: the scripted robots live in :mod:`firescape.sim.planner`,
below the env, so that the env can show a learner what they would do (``route_features="greedy_plan"``)."""

from firescape.sim.planner import Phase, PlannerSettings, PlannerStrategy

__all__ = ["Phase", "PlannerSettings", "PlannerStrategy"]
