"""One episode of the runner: the ``Simulation`` (or a learned strategy's env) a (strategy, level)
pair plays on, and one episode played on it into a row. Both the runner (:mod:`.runner`) and its
process-pool workers (:mod:`._worker`) play episodes through this module.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from firescape.building.model import Building
from firescape.env.rewards import group_reward, resolved_weights
from firescape.policies import make_strategy
from firescape.policies.fire_agent_names import is_fire_agent_level
from firescape.sim.config import SimConfig
from firescape.sim.fire import FireScenario, LevelError
from firescape.sim.simulation import Simulation


@dataclass(frozen=True)
class Episode:
    """One requested episode; ``index`` is its place in the requested order."""

    index: int
    strategy: str
    level: str  # the level as given (a name or a path)
    label: str  # the level's label as written in the CSV
    seed: int
    reward: str = "optimized"  # the reward variant of the group_return column
    inputs: str = ""  # the fingerprint of what the row is made from (firescape.evaluation.fingerprint)

    @property
    def key(self) -> tuple[int, str, str]:
        return (self.seed, self.strategy, self.label)


def level_scenario(level: str) -> FireScenario:
    """``FireScenario.from_name`` with an unreadable shipped level reported as a LevelError; a
    ``fire-agent:NAME`` level (:mod:`firescape.policies.fire_agents`) is external fire placed by that
    trained fire agent; ``gwc`` / ``gwc:K`` is external fire placed by the greedy worst-case search
    against the episode's strategy (:mod:`firescape.evaluation.worst_case`)."""
    from firescape.evaluation.worst_case import gwc_scenario, is_gwc_level

    if is_gwc_level(level):
        return gwc_scenario(level)
    if is_fire_agent_level(level):
        from firescape.policies.fire_agents import fire_agent_scenario  # brings torch

        return fire_agent_scenario(level)
    try:
        return FireScenario.from_name(level)
    except LevelError:
        raise
    except OSError as exc:
        raise LevelError(f"level '{level}': cannot read its level file ({exc})") from None


def check_level_building(scenario: FireScenario, building: Building) -> None:
    """A level file's ``building:`` must name the building it is used on: its name, or its file's
    stem (``default`` for the shipped building); a LevelError naming both otherwise."""
    level = scenario.level
    if level is None:
        return
    stem = Path(building.source).stem if building.source and not building.source.startswith("<") else ""
    if level.building in (building.name, stem):
        return
    where = level.source_file or level.name
    suggestion = stem or building.name
    raise LevelError(
        f"{where}: level '{level.name}' is made for building '{level.building}', not '{building.name}'; "
        f"set its 'building:' to '{suggestion}' if it fits, or use --level random"
    )


def new_simulation(
    building: Building,
    strategy: str,
    level: str,
    population: int | None,
    config: SimConfig | None,
    reward: str = "optimized",
) -> Any:
    """The ``Simulation`` a scripted strategy's episodes run on, or, for a learned strategy, its
    ``LearnedEpisodes`` (the policy bound to a ``FirescapeEnv`` of this run; checks its shapes); against
    a fire agent (a ``fire-agent:NAME`` level) a scripted strategy's ``FireAgentEpisodes`` (the env with
    the strategy as its robot driver and the fire agent as its only agent); on a ``gwc`` level, for
    any strategy, its ``GwcEpisodes`` (each episode the seed's searched worst case)."""
    from firescape.evaluation.worst_case import GwcEpisodes, is_gwc_level

    if is_gwc_level(level):
        return GwcEpisodes(strategy, building, level, population=population, config=config, reward=reward)
    made = make_strategy(strategy)
    if hasattr(made, "bind"):  # a learned strategy plays through FirescapeEnv
        level_scenario(level)  # a bad level is reported as for the scripted strategies
        return made.bind(building, level, population=population, config=config, reward=reward)
    if is_fire_agent_level(level):
        from firescape.policies.fire_agents import FireAgentEpisodes

        return FireAgentEpisodes(
            strategy, building, level, population=population, config=config, reward=reward
        )
    robots = made.robots_present
    return Simulation(
        building, config=config, fire=level_scenario(level), robots=robots, population=population
    )


def play_episode(sim: Any, episode: Episode, building_name: str) -> dict[str, Any]:
    """Run one episode on ``sim`` with a fresh strategy and return its row (the runner puts its keys in
    the order of the CSV's columns; with R, the
    cumulative group reward under ``episode.reward``'s weights, summed after every tick with events).
    A learned strategy's ``LearnedEpisodes`` plays the episode through its env (R: the env's
    cumulative group reward, under the same weights)."""
    if not isinstance(sim, Simulation):
        result, group_return = sim.play(episode.seed)
    else:
        weights = resolved_weights(episode.reward)
        strategy = make_strategy(episode.strategy)
        sim.reset(episode.seed)
        strategy.reset(sim)
        group_return = 0.0
        next_act = getattr(strategy, "ticks_to_next_act", None)
        while not sim.done:  # Simulation.run, with the group reward summed as it goes
            strategy.act(sim)
            # the ticks until the strategy acts again in one compiled call; it stops after any tick
            # with events, so every event tick is still seen
            sim.advance(max_ticks=next_act(sim) if next_act is not None else 1)
            if sim.had_events:
                group_return += group_reward(sim.events, sim.people_health, weights)
        result = sim.result()
    row: dict[str, Any] = {"seed": episode.seed, "strategy": episode.strategy, "level": episode.label}
    row.update(result.as_row())
    row["building"] = building_name
    row["group_return"] = group_return
    row["inputs"] = episode.inputs
    # beyond the CSV's columns (the runner keeps only those): everyone's health and status at the end
    health, status = people_at_end(sim)
    row["people_health"], row["people_status"] = health, status
    return row


def people_at_end(sim: Any) -> tuple[np.ndarray, np.ndarray]:
    """Copies of every person's health and status (``PersonStatus``) at the end of the episode just
    played on ``sim`` (a ``Simulation``, or what ``new_simulation`` gave for a learned strategy, a
    fire agent or a worst-case search)."""
    if hasattr(sim, "people_at_end"):
        return sim.people_at_end()
    inner = sim if isinstance(sim, Simulation) else sim.env.sim
    return np.array(inner.people_health, dtype=float), np.array(inner.people_status, dtype=np.int64)
