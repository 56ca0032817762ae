"""The paper's Greedy baseline (§V-B-1) as a strategy: the robots live in
:mod:`firescape.sim.paper_greedy` (the planner's machinery without its forecast of the fire)."""

from firescape.sim.paper_greedy import PaperGreedyStrategy, paper_greedy_settings

__all__ = ["PaperGreedyStrategy", "paper_greedy_settings"]
