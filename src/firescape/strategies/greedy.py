"""The paper's Greedy baseline (§V-B-1): "a simple greedy algorithm" whose robots "actively seek
nearby human followers" and are "less effective in avoiding fire hazards".

Robots with knowledge of the map and of today's flames (the cells burning now) and no forecast of
the fire: each robot drives to the nearest person on its floor who is not yet in a team (by its own
route, which never enters a burning cell), gathers followers, and leads them by the shortest route
that avoids the burning cells to the nearest way out of its floor: the exit on floor 1, the
stair-down doors above (a stair-up door only when no such way has a route left, the "up and over"
of docs/design.md §1.2); its team takes the matching command. It is the planner's machinery
(:mod:`firescape.strategies.planner`) with the planner's knowledge of the fire taken out:

- no timed routes and no door deadlines (``timed_routes`` / ``timed_fetch`` off): nothing is timed
  against a forecast fire front;
- no price near flames and no clearance (``fire_margin_m``, ``fire_penalty_per_m``,
  ``fire_clearance_m`` 0): only the burning cells are closed;
- no fire margin when fetching (``fire_margin_cells`` 0): people next to flames are fetched too;
- no judging of people's own ways out (``bad_target_margin_m`` -inf): every explorer not in a
  team is fetched, whether or not they are making for a door;
- the nearest way out (``price_onward_route`` off): a way is chosen by the team's route to it, not
  by the route onward from its door, among the ways whose onward route is open now.

The gathering knobs (team size, gather radius and time, hold time, skipping a person who does not
join) and the pace of acting are the planner's.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from firescape.strategies.planner import PlannerSettings, PlannerStrategy


def paper_greedy_settings(**overrides: Any) -> PlannerSettings:
    """The planner's settings with its knowledge of the fire taken out (the module's list), then
    ``overrides`` (``act_every_ticks=1`` to act whenever an env asks, say)."""
    greedy = PlannerSettings(
        timed_routes=False,
        timed_fetch=False,
        fire_margin_m=0.0,
        fire_penalty_per_m=0.0,
        fire_clearance_m=0.0,
        fire_margin_cells=0,
        bad_target_margin_m=-float("inf"),
        price_onward_route=False,
    )
    return replace(greedy, **overrides)


class PaperGreedyStrategy(PlannerStrategy):
    """The paper's greedy robots: fetch the nearest people not yet in a team and lead them to the
    nearest way out by the shortest route around today's flames, with no forecast of the fire."""

    name = "greedy"

    def __init__(self, settings: PlannerSettings | None = None) -> None:
        super().__init__(settings if settings is not None else paper_greedy_settings())


__all__ = ["PaperGreedyStrategy", "paper_greedy_settings"]
