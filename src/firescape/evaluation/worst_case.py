"""The greedy worst case (GWC, Oikarinen et al.) of a strategy, and ``gwc`` as a fire mode.

The search (:func:`worst_case_search`): with the fire placed from outside, for each fire slot in
turn K random candidate cells (FLOOR cells of any floor) are tried with the chosen prefix fixed and
the later slots filled with seeded random cells; each trial replays the episode from
``reset(seed)`` (the simulator is deterministic) and the candidate giving the lowest cumulative
group reward R is kept. The incumbent stays a candidate, so R never rises; the random filling and
the candidates are drawn from a generator keyed by the seed alone, so every strategy meets the same
candidates on a seed (pairs by seed). A search plays ``slots x K + 1`` episodes.

:func:`greedy_worst_case` is the search for a scripted strategy on a bare ``Simulation``, as the
calibration of E (eq. 12, R_w) uses it. :class:`GwcEpisodes` is the search against any strategy,
a learned one included, as a fire mode of the episode runner: the level ``gwc`` (K = 6, the
calibration's default) or ``gwc:K``. Its ``play(seed)`` searches the seed's worst fire sequence
against the strategy and returns the episode of that sequence (replayed once more), so a row of
``gwc`` is the strategy's own searched worst case. A scripted strategy plays on a ``Simulation``
with external fire, driven as the runner drives it; a learned one plays through its env with
``fire="adversary"``, the searched cells given as the fire agent's actions
(:class:`PlacementPlayer`). Outside training an invalid cell (a person standing on it) goes to a
random valid cell, as in every fire mode.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from firescape.building.model import Building, CellType
from firescape.env.rewards import group_reward, resolved_weights
from firescape.policies import make_strategy
from firescape.sim.config import SimConfig
from firescape.sim.fire import FireMode, FireScenario, LevelError
from firescape.sim.simulation import Simulation

GWC_LEVEL = "gwc"
DEFAULT_CANDIDATES = 6  # candidate cells per fire slot of the level "gwc" (the calibration's default)
_STREAM = 0x6C3C  # the search generator's tag: default_rng([seed, _STREAM])

Placement = tuple[int, float, float]  # (floor 0-based, x_m, y_m)

__all__ = [
    "DEFAULT_CANDIDATES",
    "GWC_LEVEL",
    "GwcEpisodes",
    "PlacementPlayer",
    "greedy_worst_case",
    "gwc_candidates",
    "gwc_scenario",
    "is_gwc_level",
    "play_with_fires",
    "worst_case_search",
]


# --------------------------------------------------------------------------------------------------
# the level name


def is_gwc_level(level: Any) -> bool:
    """Whether a level name names the greedy worst-case search (``gwc`` or ``gwc:K``)."""
    return isinstance(level, str) and (level == GWC_LEVEL or level.startswith(GWC_LEVEL + ":"))


def gwc_candidates(level: str) -> int:
    """K of ``gwc:K`` (``gwc``: :data:`DEFAULT_CANDIDATES`); a LevelError naming the level otherwise."""
    if level == GWC_LEVEL:
        return DEFAULT_CANDIDATES
    text = level[len(GWC_LEVEL) + 1 :] if is_gwc_level(level) else ""
    if not text.isdigit():
        raise LevelError(
            f"level '{level}': expected 'gwc' or 'gwc:K', K the candidate cells per fire slot "
            "(an integer >= 0)"
        )
    return int(text)


def gwc_scenario(level: str) -> FireScenario:
    """The scenario of a ``gwc`` level: external fire, labelled with the level's name; its digest
    holds the search's candidate count (so a resumed results file notices another K)."""
    extra = {"label": level, "search": "greedy worst case", "candidates": gwc_candidates(level)}
    return FireScenario(FireMode.EXTERNAL, extra=extra)


# --------------------------------------------------------------------------------------------------
# the search


def fire_cells(building: Building) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(floors, rows, cols) of the cells a source may go on (FLOOR cells); a ValueError if none."""
    ff, rr, cc = np.nonzero(np.asarray(building.cells) == CellType.FLOOR)
    if len(ff) == 0:
        raise ValueError(f"building '{building.name}' has no floor cell for a fire source")
    return ff, rr, cc


def worst_case_search(
    play: Callable[[list[Placement]], float],
    building: Building,
    slots: int,
    seed: int,
    *,
    candidates: int = DEFAULT_CANDIDATES,
) -> tuple[float, list[Placement]]:
    """GWC on one seed (see the module docstring): the lowest R found and its fire sequence.

    ``play(placements)`` plays the seed's episode with the sources at ``placements`` in turn and
    returns its R."""
    ff, rr, cc = fire_cells(building)
    cs = building.cell_size_m
    rng = np.random.default_rng([int(seed), _STREAM])

    def cell(k: int) -> Placement:
        return int(ff[k]), float((cc[k] + 0.5) * cs), float((rr[k] + 0.5) * cs)

    chosen = [cell(k) for k in rng.integers(len(ff), size=slots)]  # the random filling
    best = play(chosen)
    for slot in range(slots):
        # the incumbent (this slot's current cell) stays a candidate, so R never rises
        for k in rng.integers(len(ff), size=candidates):
            trial = chosen[:slot] + [cell(int(k))] + chosen[slot + 1 :]
            R = play(trial)
            if best > R:
                best, chosen = R, trial
    return best, chosen


def play_with_fires(sim: Any, strategy_name: str, seed: int, placements: list, weights: Any) -> float:
    """R of one episode whose fire sources go, in turn, to ``placements`` [(floor, x_m, y_m), ...]
    (``sim`` in FireMode.EXTERNAL, not training: an invalid cell is relocated by the simulator);
    the strategy acts before every tick."""
    strategy = make_strategy(strategy_name)
    sim.reset(int(seed))
    strategy.reset(sim)
    slot = 0
    R = 0.0
    while not sim.done:
        while sim.fire_due:
            floor, x, y = placements[slot]
            sim.place_fire(floor, x, y)
            slot += 1
        strategy.act(sim)
        sim.step()
        if sim.had_events:
            R += group_reward(sim.events, sim.people_health, weights)
    return R


def greedy_worst_case(
    sim: Any, strategy_name: str, seed: int, weights: Any, *, candidates: int = DEFAULT_CANDIDATES
) -> tuple[float, list[Placement]]:
    """GWC on one seed for a scripted strategy on ``sim`` (FireMode.EXTERNAL): the R of the greedily
    worst fire sequence, and that sequence."""
    return worst_case_search(
        lambda fires: play_with_fires(sim, strategy_name, seed, fires, weights),
        sim.building,
        sim.fire_slots,
        seed,
        candidates=candidates,
    )


# --------------------------------------------------------------------------------------------------
# the fire mode


class PlacementPlayer:
    """Given fire cells as a fire agent's actions: ``act`` returns the next of ``placements``
    [(floor, x_m, y_m), ...] as the env's fire action (floor, position in [-1, 1] over the floor)."""

    def __init__(self, building: Building) -> None:
        self.width_m, self.depth_m = float(building.width_m), float(building.depth_m)
        self.placements: list[Placement] = []
        self._next = 0

    def reset(self, seed: int) -> None:
        self._next = 0

    def act(self, obs: Any) -> dict[str, Any]:
        if self._next >= len(self.placements):
            raise RuntimeError(f"a fire source is due but only {len(self.placements)} placements were given")
        floor, x, y = self.placements[self._next]
        self._next += 1
        position = np.array([2.0 * x / self.width_m - 1.0, 2.0 * y / self.depth_m - 1.0], dtype=np.float64)
        return {"floor": int(floor), "position": position}


class GwcEpisodes:
    """One strategy against its own greedy worst case (the level ``gwc`` / ``gwc:K``):
    ``play(seed)`` searches the seed's worst fire sequence and returns that episode's
    ``(EpisodeResult, group_return)``; :meth:`people_at_end` gives its people's health and status."""

    def __init__(
        self,
        strategy: str,
        building: Building,
        level: str,
        *,
        population: int | None = None,
        config: SimConfig | None = None,
        reward: str = "optimized",
    ) -> None:
        self.strategy = strategy
        self.level = level
        self.candidates = gwc_candidates(level)
        self.building = building
        self.weights = resolved_weights(reward)
        made = make_strategy(strategy)
        self._learned = None
        self._player = None
        if hasattr(made, "bind"):  # a learned strategy: its env, the searched cells as fire actions
            self._player = PlacementPlayer(building)
            self._learned = made.bind(
                building, level, population=population, config=config, reward=reward, fire_player=self._player
            )
            self.sim = self._learned.env.sim
        else:
            self.sim = Simulation(
                building,
                config=config,
                fire=gwc_scenario(level),
                robots=made.robots_present,
                population=population,
                training=False,
            )
        fire_cells(building)  # a building without a floor cell is refused now, not at the first episode
        self.n_people = self.sim.n_people
        self.placements: list[Placement] = []  # the worst sequence of the last episode played
        self.searched_R: float | None = None

    @property
    def episodes_per_search(self) -> int:
        """Episodes one ``play`` plays: the search's ``slots x K + 1`` and the replay of the worst."""
        return self.sim.fire_slots * self.candidates + 2

    def _play(self, seed: int, placements: list[Placement]) -> tuple[float, Any]:
        """R and the result of the seed's episode with the sources at ``placements``."""
        if self._learned is not None:
            assert self._player is not None
            self._player.placements = list(placements)
            result, R = self._learned.play(seed)
            return float(R), result
        sim = self.sim
        strategy = make_strategy(self.strategy)
        sim.reset(int(seed))
        strategy.reset(sim)
        next_act = getattr(strategy, "ticks_to_next_act", None)
        slot, R = 0, 0.0
        while not sim.done:  # the runner's loop (evaluation.episode.play_episode), sources placed when due
            while sim.fire_due:
                floor, x, y = placements[slot]
                sim.place_fire(floor, x, y)
                slot += 1
            strategy.act(sim)
            sim.advance(max_ticks=next_act(sim) if next_act is not None else 1)
            if sim.had_events:
                R += group_reward(sim.events, sim.people_health, self.weights)
        return R, None

    def play(self, seed: int):
        """Search the seed's worst case and play it; returns ``(EpisodeResult, group_return)``."""
        best, chosen = worst_case_search(
            lambda fires: self._play(seed, fires)[0],
            self.building,
            self.sim.fire_slots,
            seed,
            candidates=self.candidates,
        )
        R, result = self._play(seed, chosen)
        if best != R:
            raise RuntimeError(
                f"{self.strategy} on {self.level}, seed {seed}: the worst fire sequence gave R {best!r} in "
                f"the search and {R!r} when replayed; the episode is not deterministic"
            )
        self.placements, self.searched_R = chosen, best
        return (result if result is not None else self.sim.result()), R

    def people_at_end(self) -> tuple[np.ndarray, np.ndarray]:
        """The health and status of every person at the end of the last episode played."""
        return np.array(self.sim.people_health, dtype=float), np.array(self.sim.people_status, dtype=np.int64)
