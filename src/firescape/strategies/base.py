"""The interface every strategy implements."""

from __future__ import annotations

from typing import Protocol

from firescape.sim.simulation import Simulation


class Strategy(Protocol):
    """Drives a simulation's robots. ``robots_present`` False means the building has no robots."""

    name: str
    robots_present: bool

    def reset(self, sim: Simulation) -> None:
        """Called after ``sim.reset``; forget the last episode."""

    def act(self, sim: Simulation) -> None:
        """Called before each tick; set robot targets and commands.

        A strategy may also define ``ticks_to_next_act(sim) -> int``: how many ticks the runner may
        advance after ``act`` in one compiled call (``Simulation.advance``) before calling it again;
        without it the runner calls ``act`` before every tick."""
