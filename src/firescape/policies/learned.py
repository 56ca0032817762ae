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
thread, so a row does not depend on where it was computed.
"""

from __future__ import annotations

import contextlib
import json
import os
import tempfile
import weakref
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any

import numpy as np

from firescape.building.model import Building
from firescape.env import episode_metrics
from firescape.sim.config import SimConfig

ONNX_FORMAT = "firescape-onnx v1"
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


class LearnedStrategyError(ValueError):
    """A learned strategy that cannot be used as asked; the message names the policy file."""


DETERMINISTIC_SUFFIX = ":deterministic"
_SAMPLE_SEED = 0x5EED  # mixed with the episode's seed for the action noise


def split_learned_name(name: str) -> tuple[str, bool]:
    """``(path, deterministic)`` of a learned strategy's name (``PATH`` or ``PATH:deterministic``)."""
    if name.endswith(DETERMINISTIC_SUFFIX):
        return name[: -len(DETERMINISTIC_SUFFIX)], True
    return name, False


def is_learned_name(name: str) -> bool:
    """Whether ``name`` (not a scripted strategy's name) names a policy: a shipped policy's name
    (``rlr``, ``arlr``, ``rlr-b``, ..., :mod:`firescape.policies.shipped`, shipped in this release or
    not) or an existing path (a ``.pt`` or ``.onnx`` file, or a run folder; any other existing file is
    tried as a policy and refused), optionally followed by ``:deterministic``."""
    from firescape.policies.shipped import is_shipped_name

    if not isinstance(name, str) or name in ("none", "greedy", "planner"):
        return False
    if is_shipped_name(name):
        return True
    return Path(split_learned_name(name)[0]).exists()


# --------------------------------------------------------------------------------------------------
# the deterministic actor step (shared by torch inference and the ONNX export)


def actor_step_module(actor: Any):
    """An ``nn.Module`` ``(grid, vector[, h, c]) -> (target, command_logits[, h_out, c_out], mean,
    log_std)``: the actor's step (target = the Gaussian mean in env space, ``clamp(mean, -s, s) / s``;
    the raw command logits; the unscaled Gaussian mean and log-std, from which a sampled target is
    drawn)."""
    import torch
    from torch import nn

    class ActorStep(nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.actor = actor

        def forward(self, grid: torch.Tensor, vector: torch.Tensor, *state: torch.Tensor):
            policy = self.actor.policy
            feats = policy.encoder(grid, vector)
            if policy.memory is not None:
                h, c = policy.memory.cell(feats, (state[0], state[1]))
                feats = h
            scale = float(self.actor.action_scale)
            mean = policy.mean_head(feats)
            target = torch.clamp(mean, -scale, scale) / scale
            logits = policy.branch_heads[0](feats)
            log_std = policy.log_std.expand_as(mean)
            if policy.memory is not None:
                return target, logits, h, c, mean, log_std
            return target, logits, mean, log_std

    return ActorStep().eval()


class _TorchActor:
    """Runs a :class:`~firescape.rl.policy_io.LoadedPolicy` step by step (numpy in, numpy out)."""

    def __init__(self, loaded: Any) -> None:
        self.path = Path(loaded.path)
        self.env = dict(loaded.env)
        self.grid_shape = tuple(loaded.actor.spec.grid_shape)
        self.vector_dim = int(loaded.actor.spec.vector_dim)
        self.memory_size = int(loaded.actor.memory_size)
        self.action_scale = float(loaded.actor.action_scale)
        self.step_module = actor_step_module(loaded.actor)

    @contextlib.contextmanager
    def session(self) -> Iterator[None]:
        import torch

        previous = torch.get_num_threads()
        if previous != 1:
            torch.set_num_threads(1)
        try:
            with torch.inference_mode():
                yield
        finally:
            if previous != 1:
                torch.set_num_threads(previous)

    def __call__(self, grid: np.ndarray, vector: np.ndarray, h: np.ndarray | None, c: np.ndarray | None):
        import torch

        inputs = [torch.from_numpy(grid), torch.from_numpy(vector)]
        if self.memory_size:
            inputs += [torch.from_numpy(h), torch.from_numpy(c)]
        return _unpack([o.numpy() for o in self.step_module(*inputs)], self.memory_size)


class _OnnxActor:
    """Runs an exported ``.onnx`` policy with onnxruntime (one thread); settings from its metadata."""

    def __init__(self, path: Path) -> None:
        try:
            import onnxruntime as ort
        except ImportError:
            raise LearnedStrategyError(
                f"{path}: running an .onnx policy needs onnxruntime (pip install 'firescape[export]')"
            ) from None
        options = ort.SessionOptions()
        options.intra_op_num_threads = 1
        options.inter_op_num_threads = 1
        try:
            self.session_ = ort.InferenceSession(str(path), options, providers=["CPUExecutionProvider"])
        except Exception as exc:  # noqa: BLE001 - onnxruntime raises its own error types
            raise LearnedStrategyError(f"{path}: not a readable ONNX model ({exc})") from None
        meta = self.session_.get_modelmeta().custom_metadata_map
        if meta.get("firescape_format") != ONNX_FORMAT:
            raise LearnedStrategyError(
                f"{path}: not a firescape policy export (no '{ONNX_FORMAT}' metadata; "
                "make one with 'firescape export')"
            )
        try:
            self.env = json.loads(meta["env"])
            obs = json.loads(meta["obs"])
            self.grid_shape = tuple(int(s) for s in obs["grid_shape"])
            self.vector_dim = int(obs["vector_dim"])
            self.memory_size = int(meta["memory_size"])
            self.action_scale = float(meta.get("action_scale", 1.0))
        except (KeyError, ValueError, TypeError) as exc:
            raise LearnedStrategyError(f"{path}: bad firescape metadata ({exc})") from None
        self.path = path
        self._inputs = ["grid", "vector"] + (["h", "c"] if self.memory_size else [])

    @contextlib.contextmanager
    def session(self) -> Iterator[None]:
        yield

    def __call__(self, grid: np.ndarray, vector: np.ndarray, h: np.ndarray | None, c: np.ndarray | None):
        feed = {"grid": grid, "vector": vector}
        if self.memory_size:
            feed.update(h=h, c=c)
        return _unpack(list(self.session_.run(None, feed)), self.memory_size)


def _unpack(out: list, memory_size: int) -> list:
    """``[target, logits, h, c, mean, log_std]`` (h, c None without memory; mean, log_std None for an
    export made before sampling was possible)."""
    target, logits = out[0], out[1]
    h, c = (out[2], out[3]) if memory_size else (None, None)
    rest = out[4:] if memory_size else out[2:]
    mean, log_std = (rest[0], rest[1]) if len(rest) >= 2 else (None, None)
    return [target, logits, h, c, mean, log_std]


def load_torch_policy(path: str | os.PathLike[str]):
    """:func:`firescape.rl.policy_io.load_policy` with its error cut to one line (it names the file);
    an existing file that is neither ``.pt`` nor a run folder is refused without being read."""
    from firescape.rl.policy_io import PolicyFileError, load_policy

    file = Path(path)
    if file.is_file() and file.suffix.lower() != ".pt":
        raise LearnedStrategyError(
            f"{file}: not a policy: expected a policy file or checkpoint (.pt), an ONNX export (.onnx) "
            "or a run folder"
        )
    try:
        return load_policy(file)
    except PolicyFileError as exc:
        lines = str(exc).strip().splitlines() or [f"{file}: not a firescape policy"]
        first = lines[0].rstrip(".")
        if len(lines) > 1 and first.count("(") > first.count(")"):
            first += " ...)"
        raise LearnedStrategyError(first) from None


def load_learned(path: str | os.PathLike[str]) -> _TorchActor | _OnnxActor:
    """The policy at ``path`` (policy.pt, checkpoint, run folder or .onnx), ready to step."""
    file = Path(path)
    if file.suffix.lower() == ".onnx" and file.is_file():
        return _OnnxActor(file)
    return _TorchActor(load_torch_policy(file))


# --------------------------------------------------------------------------------------------------
# the building as a file for the env (EnvConfig takes a path)

_BUILDING_FILES: dict[int, tuple[weakref.ref, str]] = {}
_TMP: list[tempfile.TemporaryDirectory] = []


def _building_file(building: Building) -> str:
    """A building file holding ``building`` (written once per process and building)."""
    from firescape.building import save_building

    entry = _BUILDING_FILES.get(id(building))
    if entry is not None and entry[0]() is building:
        return entry[1]
    if not _TMP:
        _TMP.append(tempfile.TemporaryDirectory(prefix="firescape-learned-"))
    path = os.path.join(_TMP[0].name, f"building-{len(_BUILDING_FILES)}.yaml")
    save_building(building, path)
    _BUILDING_FILES[id(building)] = (weakref.ref(building), path)
    return path


# --------------------------------------------------------------------------------------------------
# the strategy


class LearnedStrategy:
    """A trained robot policy as a strategy; ``name`` is the path or shipped policy's name as given
    (a shipped name plays its file in :func:`~firescape.policies.shipped.shipped_policy_dir`)."""

    robots_present = True

    def __init__(self, name: str) -> None:
        from firescape.policies.shipped import is_shipped_name, shipped_policy_path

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
    ) -> LearnedEpisodes:
        """The env of a run (see the module docstring), its observation shapes checked."""
        return LearnedEpisodes(self, building, level, population=population, config=config, reward=reward)


def _trained_people(policy: Any) -> int | None:
    """The head count the policy was trained with (its env's population, else its building's)."""
    env = policy.env
    if env.get("population") is not None:
        return int(env["population"])
    try:
        from firescape.building import default_building, load_building

        return (load_building(env["building"]) if env.get("building") else default_building()).population
    except (ValueError, OSError):
        return None


def _sample(
    rng: np.random.Generator, mean: np.ndarray, log_std: np.ndarray, logits: np.ndarray, scale: float
) -> tuple[np.ndarray, np.ndarray]:
    """A sampled env-space target and command per row (ML-Agents' scaling of the Gaussian sample)."""
    noise = rng.standard_normal(mean.shape)
    target = (np.clip(mean + np.exp(log_std) * noise, -scale, scale) / scale).astype(np.float32)
    z = logits.astype(np.float64) - logits.max(axis=-1, keepdims=True)
    p = np.exp(z)
    cdf = np.cumsum(p / p.sum(axis=-1, keepdims=True), axis=-1)
    u = rng.random((logits.shape[0], 1))
    command = np.minimum((u > cdf).sum(axis=-1), logits.shape[-1] - 1)
    return target, command


class PolicyActor:
    """One policy acting for a set of robots through an episode: each robot's LSTM state and the
    episode's action noise (seeded by the episode's seed, so rows stay reproducible). Call it
    inside ``policy.session()``. ``pad`` zeros are inserted at ``pad_at`` in every vector (the
    fire-source slots a policy saw in training that this env lacks)."""

    def __init__(
        self, policy: Any, *, deterministic: bool = False, name: str = "", pad_at: int = 0, pad: int = 0
    ) -> None:
        self.policy, self.deterministic, self.name = policy, deterministic, name
        self.pad_at, self.pad = pad_at, pad
        self.rng = np.random.default_rng()
        self.state: dict[str, tuple[np.ndarray, np.ndarray]] = {}

    def reset(self, agents: Iterable[str], seed: int) -> None:
        m = self.policy.memory_size
        self.rng = np.random.default_rng([_SAMPLE_SEED, int(seed)])
        self.state = {a: (np.zeros(m, np.float32), np.zeros(m, np.float32)) for a in agents}

    def act(self, obs: dict[str, Any], agents: list[str]) -> dict[str, dict[str, Any]]:
        """The actions of ``agents`` for their observations in ``obs``."""
        policy, m = self.policy, self.policy.memory_size
        grid = np.stack([obs[a]["grid"] for a in agents]).astype(np.float32, copy=False)
        vector = np.stack([obs[a]["vector"] for a in agents]).astype(np.float32, copy=False)
        if self.pad:
            vector = np.insert(vector, [self.pad_at] * self.pad, 0.0, axis=1)
        h = np.stack([self.state[a][0] for a in agents]) if m else None
        c = np.stack([self.state[a][1] for a in agents]) if m else None
        target, logits, h, c, mean, log_std = policy(grid, vector, h, c)
        if not self.deterministic:
            if mean is None:
                raise LearnedStrategyError(
                    f"{policy.path}: this export cannot sample actions (re-export it, or play "
                    f"'{self.name}{DETERMINISTIC_SUFFIX}')"
                )
            target, command = _sample(self.rng, mean, log_std, logits, policy.action_scale)
        else:
            command = np.argmax(logits, axis=-1)
        if m:
            for i, a in enumerate(agents):
                self.state[a] = (h[i], c[i])
        return {a: {"target": target[i], "command": int(command[i])} for i, a in enumerate(agents)}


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
    ) -> None:
        from firescape.env.config import EnvConfig
        from firescape.env.firescape_env import FirescapeEnv

        self.strategy = strategy
        policy = strategy.policy
        if level == "random":
            fire: dict[str, Any] = {"fire": "random"}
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
                building=_building_file(building),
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

    def play(self, seed: int):
        """Play one episode; returns ``(EpisodeResult, group_return)``."""
        return self._play(seed, None)

    def record(self, seed: int, *, sample_every_ticks: int = 5, meta: dict[str, Any] | None = None):
        """Play one episode (the same as :meth:`play`) and return its ``Trace``, every tick captured.

        While it records, ``step`` is replaced on the episode's ``Simulation``, so ``advance`` runs each
        tick through it (the simulator's hook for tools) and the recorder sees every tick."""
        from firescape.sim.recorder import TraceRecorder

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
        obs, _ = env.reset(seed=int(seed))
        if started is not None:
            started(env.sim)
        actor = PolicyActor(
            policy,
            deterministic=self.strategy.deterministic,
            name=self.strategy.name,
            pad_at=self._pad_at,
            pad=self._pad,
        )
        actor.reset(env.agents, seed)
        infos: dict[str, Any] = {}
        with policy.session():
            while env.agents:
                obs, _, _, _, infos = env.step(actor.act(obs, list(env.agents)))
        episode = next((m for m in map(episode_metrics, infos.values()) if m is not None), None)
        group_return = float(episode["group_return"]) if episode is not None else float(env._group_return)
        return env.sim.result(), group_return
