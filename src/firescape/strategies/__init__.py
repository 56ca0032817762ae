"""Scripted robot strategies, between the simulator and the env: ``none`` (no robots), the greedy
planner (:mod:`firescape.strategies.planner`) and greedy with decision-time rollouts
(:mod:`firescape.strategies.lookahead`). Each drives a ``Simulation`` through ``act(sim)``
(:class:`~firescape.strategies.base.Strategy`)."""
