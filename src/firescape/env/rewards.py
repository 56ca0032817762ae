"""The group reward of one tick's events (eq. 3 / eq. 5), shared by the env and the evaluation.

``group_reward`` is a pure function of the tick's events, the people's health after the tick and
the resolved reward weights; the evaluation runner sums it over an episode into the
``group_return`` column (R of eq. 12). ``FirescapeEnv`` gets the same sums, and the individual and
fire terms, from the simulator's compiled loop (``firescape.sim.kernels.tally_events``, given the
weights by the env); ``tests/env/test_compiled_parts.py`` checks the two agree bit for bit.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from firescape.env.config import RewardVariant, RewardWeights

if TYPE_CHECKING:
    from firescape.sim.simulation import TickEvents


def resolved_weights(reward: str | RewardVariant | RewardWeights = RewardVariant.OPTIMIZED) -> RewardWeights:
    """Fully resolved weights: of a variant (``"optimized"`` = ARLR-O, ``"basic"`` = ARLR-B) or the
    given ``RewardWeights`` (their ``None`` fields taking the optimized variant's values)."""
    if isinstance(reward, RewardWeights):
        return reward.resolved(RewardVariant.OPTIMIZED)
    try:
        variant = RewardVariant(reward) if not isinstance(reward, RewardVariant) else reward
    except ValueError:
        allowed = ", ".join(repr(v.value) for v in RewardVariant)
        raise ValueError(f"unknown reward variant {reward!r}: expected one of {allowed}") from None
    return RewardWeights().resolved(variant)


def group_reward(events: TickEvents, health: np.ndarray, weights: RewardWeights) -> float:
    """The group reward of one tick: per evacuee its health plus the evacuation bonus, per death
    the death penalty, per navigation event ``navigation_group`` x the navigated person's health.

    ``weights`` must be resolved (no ``None`` fields). The terms are added in this order, the
    order of ``kernels.tally_events`` too, so that both give the same sum bit for bit.
    """
    group = 0.0
    for i in events.evacuated:
        group += float(health[i]) + weights.evacuated_bonus
    deaths = len(events.died_smoke) + len(events.died_fire)
    group += deaths * weights.death_penalty
    for person, _robot in events.navigated:
        group += weights.navigation_group * float(health[person])
    return group
