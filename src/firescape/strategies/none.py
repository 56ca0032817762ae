"""The no-robot baseline (§V-B-1): people find their own way out."""

from __future__ import annotations

from firescape.sim.simulation import Simulation


class NoRobots:
    """No robots in the building at all."""

    name = "none"
    robots_present = False

    def reset(self, sim: Simulation) -> None:
        pass

    def act(self, sim: Simulation) -> None:
        pass

    def ticks_to_next_act(self, sim: Simulation) -> int:
        """No robots to act for: the simulation may run on until it has something to report."""
        return 1 << 30
