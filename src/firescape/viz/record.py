"""Run one episode of a strategy on a fire scenario and record it as a ``Trace``."""

from __future__ import annotations

from firescape.building.model import Building
from firescape.policies import make_strategy
from firescape.policies.fire_agent_names import is_fire_agent_level
from firescape.sim.config import SimConfig
from firescape.sim.fire import FireScenario, LevelError
from firescape.sim.recorder import Trace, TraceRecorder
from firescape.sim.simulation import Simulation


def record_episode(
    building: Building,
    strategy_name: str,
    level_name: str,
    seed: int,
    *,
    sample_every_ticks: int = 5,
    population: int | None = None,
    config: SimConfig | None = None,
) -> Trace:
    """Play ``strategy_name`` on ``level_name`` (L1..L5, random, none, a level file or
    ``fire-agent:NAME``, a trained fire agent) with ``seed``
    to the end of the episode and return its trace (the same episode the evaluation runner plays; a
    learned strategy, a policy path or a shipped policy's name, plays it through ``FirescapeEnv``)."""
    if level_name == "gwc" or level_name.startswith("gwc:"):
        raise LevelError(
            f"level '{level_name}': the greedy worst case is a search of many episodes; it plays in "
            "'firescape run' and the experiments, not in replay or render"
        )
    strategy = make_strategy(strategy_name)
    meta = {"strategy": strategy_name, "level": level_name, "seed": int(seed), "building": building.name}
    if hasattr(strategy, "bind"):  # a learned strategy plays through FirescapeEnv, as the runner does
        if not is_fire_agent_level(level_name):
            FireScenario.from_name(level_name)  # a bad level is reported as for the scripted strategies
        episodes = strategy.bind(building, level_name, population=population, config=config)
        return episodes.record(seed, sample_every_ticks=sample_every_ticks, meta=meta)
    if is_fire_agent_level(level_name):  # a trained fire agent: the env with the strategy as robot driver
        from firescape.policies.fire_agents import FireAgentEpisodes

        against = FireAgentEpisodes(strategy_name, building, level_name, population=population, config=config)
        return against.record(seed, sample_every_ticks=sample_every_ticks, meta=meta)
    sim = Simulation(
        building,
        config=config,
        fire=FireScenario.from_name(level_name),
        robots=strategy.robots_present,
        population=population,
    )
    sim.reset(int(seed))
    strategy.reset(sim)
    recorder = TraceRecorder(sim, sample_every_ticks=sample_every_ticks)
    recorder.start()
    while not sim.done:
        strategy.act(sim)
        sim.step()
        recorder.capture()
    return recorder.finish(meta)
