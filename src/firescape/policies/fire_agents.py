"""Trained fire agents as a fire mode: ``fire-agent:NAME`` wherever a level is named.

``--level fire-agent:NAME`` (``firescape run``, ``replay``, ``render``, the experiments' ``levels``)
plays every episode's fire sources with a trained fire agent (the paper's adversary, eq. 7-10,
:mod:`firescape.rl.fire_agent`) instead of a level file or random cells. ``NAME`` is a shipped fire
agent's name (a folder ``<shipped_fire_agent_dir()>/NAME/`` holding ``fire_agent.pt``, ``card.yaml``
and ``card.md``) or a path: a fire-agent file, a checkpoint, or a run folder of ``firescape train``
with ``env.fire: adversary`` (ARLR: its co-trained adversary) or of ``firescape train-fire``.
``fire-agent:NAME:deterministic`` plays the agent's mean position and most likely floor; by default its
actions are sampled with a generator seeded from the episode's seed, so a seed gives the same episode
bit for bit either way.

The episode is played through :class:`~firescape.env.firescape_env.FirescapeEnv` with
``fire="adversary"`` and ``training=False`` (an invalid placement goes to a random valid cell, as on
the levels): a scripted strategy drives the robots inside the env (``robot_driver``), the fire agent
being the env's only agent (:class:`FireAgentEpisodes`); a learned strategy plays its robots beside the
fire agent (:class:`~firescape.policies.learned.LearnedEpisodes`). The fire agent acts at the env's
source times (``SimConfig.first_fire_s``, every ``fire_interval_s``, ``fire_sources`` of them), as in
its training. Its observation must have the shape it was trained on (same building, head count,
source slots and grid size); any other is refused, naming its file.

:class:`FireAgentSources` lends a fire agent to a lookahead's rollouts
(:class:`~firescape.strategies.lookahead.SourceSampler`): each rollout samples the agent's policy
wherever a source is due in it, so the rollouts foresee that agent's fire.

``shipped_fire_agent_dir()`` is the package's ``data/fire_agents/`` unless ``FIRESCAPE_FIRE_AGENT_DIR``
names another folder (tests). The shipped names are the folders that hold a ``fire_agent.pt``.
"""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from firescape.building.model import Building
from firescape.env import episode_metrics
from firescape.env.config import EnvConfig
from firescape.env.firescape_env import FirescapeEnv
from firescape.policies.fire_agent_names import (
    FIRE_AGENT_PREFIX,
    is_fire_agent_level,
    shipped_fire_agent_dir,
    shipped_fire_agents,
    split_fire_agent_level,
)
from firescape.rl.fire_agent import (
    FIRE_AGENT_FILE,
    FireAgentFileError,
    FireAgentPlayer,
    LoadedFireAgent,
    load_fire_agent,
)
from firescape.rl.fire_agent import _resolve as _resolve_file
from firescape.sim.config import SimConfig
from firescape.sim.fire import FireMode, FireScenario, LevelError
from firescape.sim.recorder import TraceRecorder

CARD_FILE = "card.yaml"
CARD_MD_FILE = "card.md"

__all__ = [
    "FIRE_AGENT_PREFIX",
    "FireAgentEpisodes",
    "FireAgentSources",
    "fire_agent_scenario",
    "is_fire_agent_level",
    "load_fire_agent_card",
    "resolve_fire_agent",
    "shipped_fire_agent_dir",
    "shipped_fire_agents",
]


def resolve_fire_agent(level: str) -> tuple[Path, bool]:
    """The fire-agent file a ``fire-agent:NAME`` level plays, and whether deterministically; a
    LevelError naming the level and the shipped fire agents when ``NAME`` is neither a shipped fire
    agent nor an existing file or run folder."""
    name, deterministic = split_fire_agent_level(level)
    shipped = shipped_fire_agents()
    if name in shipped:
        return shipped_fire_agent_dir() / name / FIRE_AGENT_FILE, deterministic
    if name and Path(name).exists():
        try:
            return _resolve_file(Path(name)), deterministic
        except FireAgentFileError as exc:
            raise LevelError(f"level '{level}': {exc}") from None
    known = ", ".join(shipped) if shipped else f"none in {shipped_fire_agent_dir()}"
    raise LevelError(
        f"level '{level}': no shipped fire agent '{name}' and no such file or run folder; shipped fire "
        f"agents: {known} (or give the path of a fire_agent.pt, a checkpoint or a run folder of "
        "'firescape train-fire' or of an ARLR 'firescape train')"
    )


def _load(level: str) -> tuple[LoadedFireAgent, bool]:
    path, deterministic = resolve_fire_agent(level)
    try:
        return load_fire_agent(path), deterministic
    except FireAgentFileError as exc:
        raise LevelError(f"level '{level}': {exc}") from None


def fire_agent_scenario(level: str) -> FireScenario:
    """The scenario of a ``fire-agent:NAME`` level: external fire, labelled with the level's name,
    its digest that of the fire agent's file (so a resumed results file notices a changed agent)."""
    path, deterministic = resolve_fire_agent(level)
    digest = hashlib.sha256(path.read_bytes()).hexdigest()[:12]
    extra = {"label": level, "fire_agent": digest, "deterministic": deterministic}
    return FireScenario(FireMode.EXTERNAL, extra=extra)


def load_fire_agent_card(name: str) -> dict[str, Any]:
    """The card (``card.yaml``) of the shipped fire agent ``name``."""
    if name not in shipped_fire_agents():
        raise ValueError(
            f"no shipped fire agent '{name}' (shipped: {', '.join(shipped_fire_agents()) or 'none'})"
        )
    path = shipped_fire_agent_dir() / name / CARD_FILE
    try:
        card = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: cannot read the fire agent's card ({exc})") from None
    if not isinstance(card, dict):
        raise ValueError(f"{path}: expected a mapping of card keys")
    return card


def check_fire_shape(agent: LoadedFireAgent, env: FirescapeEnv, level: str) -> None:
    """Refuse, naming the agent's file, an env whose ``fire`` observation is not the agent's."""
    space = env.observation_space("fire")
    grid, vector = tuple(space["grid"].shape), int(space["vector"].shape[0])
    if grid != agent.grid_shape or vector != agent.vector_dim:
        trained = ", ".join(f"{k} {agent.env.get(k)!r}" for k in ("building", "population", "fire_sources"))
        raise LevelError(
            f"level '{level}': {agent.path}: the fire agent expects observations grid {agent.grid_shape} "
            f"and vector ({agent.vector_dim},), but building '{env.building.name}' with {env.sim.n_people} "
            f"people and {env.source_slots} source slots gives grid {grid} and vector ({vector},) (it was "
            f"trained with {trained})"
        )


def fire_env_kwargs(agent: LoadedFireAgent) -> dict[str, Any]:
    """The env settings a fire agent plays with: ``fire="adversary"`` and its grid size."""
    out: dict[str, Any] = {"fire": "adversary"}
    if agent.env.get("grid_size") is not None:
        out["grid_size"] = int(agent.env["grid_size"])
    return out


_IDLE_FIRE = {"floor": 0, "position": np.zeros(2, dtype=np.float32)}  # sent while no source is due


class FireAgentEpisodes:
    """A scripted strategy against a fire agent on one run's env: ``play(seed)`` plays one episode.
    ``driver``: a strategy object that drives the robots in place of a fresh ``strategy`` by name (a
    lookahead with settings of its own, say; ``strategy`` must name one with the same robots)."""

    def __init__(
        self,
        strategy: str,
        building: Building,
        level: str,
        *,
        population: int | None = None,
        config: SimConfig | None = None,
        reward: str = "optimized",
        driver: Any | None = None,
    ) -> None:
        self.strategy = strategy
        self.level = level
        agent, deterministic = _load(level)
        self.agent = agent
        env_config = EnvConfig.from_kwargs(
            building=building,
            population=population,
            training=False,
            reward=reward,
            navigation_credit="paper",  # R as the runner sums it for the scripted strategies
            sim=config or SimConfig(),
            robot_driver=strategy,
            **fire_env_kwargs(agent),
        )
        self.env = FirescapeEnv(env_config)
        check_fire_shape(agent, self.env, level)
        if driver is not None:
            self.env.set_robot_driver(driver)
        self.player = FireAgentPlayer(agent, deterministic=deterministic)
        self.n_people = self.env.sim.n_people

    def source_sampler(self) -> FireAgentSources:
        """This fire agent as a lookahead's source sampler (:class:`FireAgentSources`), on this env."""
        return FireAgentSources(self.agent, self.env, deterministic=self.player.deterministic)

    def play(self, seed: int):
        """Play one episode; returns ``(EpisodeResult, group_return)``."""
        return self._play(seed, None)

    def record(self, seed: int, *, sample_every_ticks: int = 5, meta: dict[str, Any] | None = None):
        """Play one episode (the same as :meth:`play`) and return its ``Trace``, every tick captured."""
        recorders: list[TraceRecorder] = []

        def started(sim: Any) -> None:
            recorders.append(hook_recorder(sim, sample_every_ticks))

        try:
            self._play(seed, started)
        finally:
            self.env.sim.__dict__.pop("step", None)
        return recorders[0].finish(meta)

    def _play(self, seed: int, started: Any):
        env = self.env
        obs, infos = env.reset(seed=int(seed))
        if started is not None:
            started(env.sim)
        self.player.reset(seed)
        while env.agents:
            need = infos["fire"]["needs_action"]
            action = self.player.act(obs["fire"]) if need else _IDLE_FIRE
            obs, _, _, _, infos = env.step({"fire": action})
        episode = next((m for m in map(episode_metrics, infos.values()) if m is not None), None)
        group_return = float(episode["group_return"]) if episode is not None else float(env._group_return)
        return env.sim.result(), group_return


class FireAgentSources:
    """A fire agent placing the sources of a lookahead's rollouts (a ``SourceSampler``): called with
    a rollout's fork and a seed, it samples the agent's policy on the fork's ``fire`` observation
    (``env.fire_observation``) with a generator seeded from that seed, and returns the cell asked
    for, as the env would place it; ``deterministic``: the agent's most likely action instead."""

    def __init__(self, agent: LoadedFireAgent, env: FirescapeEnv, *, deterministic: bool = False) -> None:
        self.env = env
        self.player = FireAgentPlayer(agent, deterministic=deterministic)
        self.calls = 0  # sources placed, over all rollouts

    def __call__(self, sim: Any, seed: int) -> tuple[int, float, float]:
        self.player.reset(seed)
        self.calls += 1
        return self.env.fire_request(self.player.act(self.env.fire_observation(sim)))


def hook_recorder(sim: Any, sample_every_ticks: int) -> TraceRecorder:
    """A started ``TraceRecorder`` that captures every tick: ``step`` is replaced on ``sim`` (the
    simulator's hook for tools; ``advance`` then runs each tick through it). The caller removes it."""
    recorder = TraceRecorder(sim, sample_every_ticks=sample_every_ticks)
    recorder.start()
    plain = sim.step

    def step() -> None:
        plain()
        recorder.capture()

    sim.step = step
    return recorder
