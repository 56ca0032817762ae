"""Learned strategies: a trained robot policy (``results/ID/policy.pt``, a checkpoint, a run folder
or an exported ``.onnx`` file) played through :class:`~firescape.env.firescape_env.FirescapeEnv`.

A learned strategy does not drive a bare ``Simulation`` tick by tick like the scripted ones: it plays
its episode through the learning environment itself, so that its observations and the timing of its
decisions are exactly those it was trained on. :meth:`LearnedStrategy.bind` builds the env for a run
(its building, population, simulator settings and fire, with ``training=False`` and the policy's own
``robot_command``, ``grid_size`` and ``max_decision_interval_s``) and checks that the policy's
observation shapes are the env's; :meth:`LearnedEpisodes.play` resets it with the episode's seed and,
at every step, batches the live robots' observations and runs the actor, carrying each robot's LSTM
state across its decisions. It returns the episode's result and the env's cumulative group reward.

As ML-Agents does at inference, the actions are *sampled* by default: the target from the Gaussian
(``clamp(mean + std * noise, -s, s) / s``, ML-Agents' action scaling), the command from its
categorical, with a NumPy generator seeded from the episode's seed, so a row is the same wherever and
whenever it is computed. ``PATH:deterministic`` (e.g. ``--strategy results/rlr/policy.pt:deterministic``)
plays the Gaussian mean and the most likely command instead.

The env's vector holds one slot per fire source of the episode (8 with random fire, the level's count
with a level file), so a policy trained on random fire sees a longer vector than L1's env gives: when
only that differs (same grid, same head count), the missing slots are filled with zeros, which is how
a source not yet placed looks in training. Any other mismatch is refused, naming the policy file.

Torch inference runs on one thread (``torch.set_num_threads(1)`` for the episode), onnxruntime with one
thread, so a row does not depend on where it was computed. Loading, stepping and sampling a policy file
live in :mod:`firescape.rl.policy_runtime` (the trainer's tools use them too); this module binds a
policy to the env of a run.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from firescape.building import default_building, load_building
from firescape.building.model import Building
from firescape.env import episode_metrics
from firescape.env.config import EnvConfig
from firescape.env.firescape_env import FirescapeEnv
from firescape.policies.fire_agents import _IDLE_FIRE, is_fire_agent_level
from firescape.policies.shipped import is_shipped_name, shipped_policy_path
from firescape.rl.policy_runtime import (
    DETERMINISTIC_SUFFIX,
    ONNX_FORMAT,
    LearnedStrategyError,
    PolicyActor,
    load_learned,
    load_torch_policy,
)
from firescape.sim.config import SimConfig
from firescape.sim.recorder import TraceRecorder

POLICY_SUFFIXES = (".pt", ".onnx")

__all__ = [
    "LearnedEpisodes",
    "LearnedStrategy",
    "LearnedStrategyError",
    "ONNX_FORMAT",
    "is_learned_name",
    "load_learned",
    "load_torch_policy",
]


def split_learned_name(name: str) -> tuple[str, bool]:
    """``(path, deterministic)`` of a learned strategy's name (``PATH`` or ``PATH:deterministic``)."""
    if name.endswith(DETERMINISTIC_SUFFIX):
        return name[: -len(DETERMINISTIC_SUFFIX)], True
    return name, False


def is_learned_name(name: str) -> bool:
    """Whether ``name`` (not a scripted strategy's name) names a policy: a shipped policy's name
    (``rlr``, ``arlr``, ``rlr-b``, ``rlr-o-clone``, ..., :mod:`firescape.policies.shipped`, shipped in
    this release or not) or an existing path (a ``.pt`` or ``.onnx`` file, or a run folder; any other
    existing file is tried as a policy and refused), optionally followed by ``:deterministic``."""
    if not isinstance(name, str) or name in ("none", "greedy", "planner"):
        return False
    if is_shipped_name(name):
        return True
    return Path(split_learned_name(name)[0]).exists()


# --------------------------------------------------------------------------------------------------
# the strategy


class LearnedStrategy:
    """A trained robot policy as a strategy; ``name`` is the path or shipped policy's name as given
    (a shipped name plays its file in :func:`~firescape.policies.shipped.shipped_policy_dir`)."""

    robots_present = True

    def __init__(self, name: str) -> None:
        self.name = name
        path, self.deterministic = split_learned_name(name)
        if is_shipped_name(path):
            path = str(shipped_policy_path(path))  # ShippedPolicyMissing (a ValueError) if not shipped
        self.policy = load_learned(path)

    def reset(self, sim: Any) -> None:
        raise LearnedStrategyError(
            f"{self.name}: a learned strategy plays its episodes through FirescapeEnv and cannot drive a "
            "bare Simulation; use it with run_episodes / 'firescape run' / 'firescape experiment exp2'"
        )

    def act(self, sim: Any) -> None:
        self.reset(sim)

    def bind(
        self,
        building: Building,
        level: str,
        *,
        population: int | None = None,
        config: SimConfig | None = None,
        reward: str = "optimized",
        fire_player: Any = None,
    ) -> LearnedEpisodes:
        """The env of a run (see the module docstring), its observation shapes checked; with
        ``fire_player`` (``reset(seed)``, ``act(fire observation)`` giving a fire action) the sources
        are placed by it (fire="adversary"), ``level`` being only the fire's name."""
        return LearnedEpisodes(
            self,
            building,
            level,
            population=population,
            config=config,
            reward=reward,
            fire_player=fire_player,
        )


def _trained_people(policy: Any) -> int | None:
    """The head count the policy was trained with (its env's population, else its building's)."""
    env = policy.env
    if env.get("population") is not None:
        return int(env["population"])
    try:
        return (load_building(env["building"]) if env.get("building") else default_building()).population
    except (ValueError, OSError):
        return None


class LearnedEpisodes:
    """A learned strategy bound to one run's env: ``play(seed)`` plays one episode."""

    def __init__(
        self,
        strategy: LearnedStrategy,
        building: Building,
        level: str,
        *,
        population: int | None,
        config: SimConfig | None,
        reward: str,
        fire_player: Any = None,
    ) -> None:
        self.strategy = strategy
        policy = strategy.policy
        self.fire_agent = None
        if fire_player is not None:  # the sources come from the caller's player (e.g. a worst-case search)
            fire: dict[str, Any] = {"fire": "adversary"}
        elif is_fire_agent_level(level):
            # a trained fire agent places the sources (firescape.policies.fire_agents)
            from firescape.policies.fire_agents import _load, fire_env_kwargs

            self.fire_agent, fire_deterministic = _load(level)
            fire = fire_env_kwargs(self.fire_agent)
            if "grid_size" in fire and policy.env.get("grid_size") not in (None, fire["grid_size"]):
                raise LearnedStrategyError(
                    f"{policy.path}: grid size {policy.env.get('grid_size')} differs from the fire agent's "
                    f"({fire['grid_size']}, {self.fire_agent.path})"
                )
            fire.pop("grid_size", None)
        elif level == "random":
            fire = {"fire": "random"}
        elif level == "none":
            fire = {"fire": "none"}
        else:
            fire = {"fire": "level", "level": level}
        settings = {
            k: policy.env[k]
            for k in ("robot_command", "grid_size", "max_decision_interval_s", "route_features")
            if policy.env.get(k) is not None
        }
        try:
            env_config = EnvConfig.from_kwargs(
                building=building,
                population=population,
                training=False,
                reward=reward,
                navigation_credit="paper",  # R as the runner sums it for the scripted strategies
                sim=config or SimConfig(),
                **fire,
                **settings,
            )
        except ValueError as exc:
            raise LearnedStrategyError(f"{policy.path}: its env settings cannot be used ({exc})") from None
        self.env = FirescapeEnv(env_config)
        space = self.env.observation_space(self.env.robot_agents[0])
        grid, vector = tuple(space["grid"].shape), int(space["vector"].shape[0])
        sim = self.env.sim
        self._pad_at, self._pad = 0, 0
        extra = policy.vector_dim - vector
        if (
            grid == policy.grid_shape
            and extra > 0
            and extra % 4 == 0
            and _trained_people(policy) == sim.n_people
        ):
            # the policy saw more fire-source slots (e.g. trained on random fire, 8 slots) than this level
            # has: the missing slots are absent sources, zeros, as before a source is placed in training
            self._pad_at = 4 * sim.n_people + 5 * sim.n_robots + 1 + 4 * self.env.source_slots
            self._pad = extra
        elif grid != policy.grid_shape or vector != policy.vector_dim:
            trained = ", ".join(f"{k} {policy.env.get(k)!r}" for k in ("building", "population"))
            raise LearnedStrategyError(
                f"{policy.path}: the policy expects observations grid {policy.grid_shape} and vector "
                f"({policy.vector_dim},), but building '{building.name}' with {sim.n_people} people and "
                f"fire '{level}' ({self.env.source_slots} source slots) gives grid {grid} and vector "
                f"({vector},) "
                f"(the policy was trained with {trained})"
            )
        self.n_people = sim.n_people
        self.fire_player = fire_player
        if self.fire_agent is not None:
            from firescape.policies.fire_agents import check_fire_shape
            from firescape.rl.fire_agent import FireAgentPlayer

            check_fire_shape(self.fire_agent, self.env, level)
            self.fire_player = FireAgentPlayer(self.fire_agent, deterministic=fire_deterministic)

    def play(self, seed: int):
        """Play one episode; returns ``(EpisodeResult, group_return)``."""
        return self._play(seed, None)

    def record(self, seed: int, *, sample_every_ticks: int = 5, meta: dict[str, Any] | None = None):
        """Play one episode (the same as :meth:`play`) and return its ``Trace``, every tick captured.

        While it records, ``step`` is replaced on the episode's ``Simulation``, so ``advance`` runs each
        tick through it (the simulator's hook for tools) and the recorder sees every tick."""
        recorders: list[TraceRecorder] = []

        def started(sim: Any) -> None:
            recorder = TraceRecorder(sim, sample_every_ticks=sample_every_ticks)
            recorder.start()
            plain = sim.step

            def step() -> None:
                plain()
                recorder.capture()

            sim.step = step
            recorders.append(recorder)

        try:
            self._play(seed, started)
        finally:
            self.env.sim.__dict__.pop("step", None)
        return recorders[0].finish(meta)

    def _play(self, seed: int, started: Any):
        env, policy = self.env, self.strategy.policy
        obs, infos = env.reset(seed=int(seed))
        if started is not None:
            started(env.sim)
        actor = PolicyActor(
            policy,
            deterministic=self.strategy.deterministic,
            name=self.strategy.name,
            pad_at=self._pad_at,
            pad=self._pad,
        )
        actor.reset(env.robot_agents, seed)
        fire = self.fire_player
        if fire is not None:
            fire.reset(seed)
        with policy.session():
            while env.agents:
                robots = [a for a in env.agents if a != "fire"]
                actions = actor.act(obs, robots) if robots else {}
                if "fire" in env.agents:
                    need = infos["fire"]["needs_action"]
                    actions["fire"] = fire.act(obs["fire"]) if need else dict(_IDLE_FIRE)
                obs, _, _, _, infos = env.step(actions)
        episode = next((m for m in map(episode_metrics, infos.values()) if m is not None), None)
        group_return = float(episode["group_return"]) if episode is not None else float(env._group_return)
        return env.sim.result(), group_return
