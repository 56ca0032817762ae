"""Training configuration: a strict, typed schema read from YAML (``configs/train/*.yaml``).

Layout (every section and key optional except where noted; unknown keys are errors naming the file
and the key path)::

    env: {...}                 # firescape.parallel_env keyword arguments (EnvConfig)
    robots: {...}              # MA-POCA hyperparameters (TrainerSettings)
    fire: {...}                # PPO hyperparameters of the adversary (only used with env.fire: adversary)
    adversarial:
      solver_updates_per_generator_update: 4
    num_envs: 16               # envs stepped together (firescape.vector_env)
    workers: 2                 # env workers (0 = in the trainer's process)
    workers_backend: process   # process (worker processes) | ray (Ray actors: firescape.env.ray_vector)
    ray_address: null          # with ray: null = a local Ray of `workers` CPUs; else a cluster's address
    max_steps: 500000          # env steps summed over envs (one step = one decision of every live robot)
    checkpoint_interval: 20000 # steps between checkpoints (taken at the next update)
    keep_checkpoints: 5
    summary_freq: 5000         # steps between TensorBoard summaries
    seed: 0
    torch_threads: 1           # torch threads while collecting (the env workers use the other cores)
    update_threads: 1          # torch threads during an update
    collection: sync           # sync | overlapped (Collection)

Values the paper's Table II gives are the defaults here; everything else is ours, with its reason in
docs/design.md §4 and docs/learning.md. ``TrainConfig.to_dict()`` is what is saved as
``results/ID/config.yaml``.
"""

from __future__ import annotations

import dataclasses
import enum
import os
from dataclasses import dataclass, field
from enum import Enum
from typing import Any

from firescape._strict import load_dataclass
from firescape._yaml import read_yaml
from firescape.env.config import EnvConfig, FireControl
from firescape.rl.models import NetworkSettings
from firescape.seeds import MAX_TRAINING_ENVS
from firescape.sim.config import ConfigError

__all__ = [
    "WorkersBackend",
    "Collection",
    "BehavioralCloningSettings",
    "TrainerSettings",
    "AdversarialSettings",
    "TrainConfig",
    "load_train_config",
]


class WorkersBackend(Enum):
    """Where the env workers run: worker processes on this machine, or Ray actors (a local Ray or a
    cluster; same arrays, and a worker that dies is replaced: :mod:`firescape.env.ray_vector`)."""

    PROCESS = "process"
    RAY = "ray"
class Collection(enum.Enum):
    """How collection and update take turns (``collection`` in the train config).

    ``sync``: the env workers wait while the learner updates; the run is bit-exact from (config,
    seed) and across ``--resume``. ``overlapped`` (ours): the env workers collect the next buffer
    with the previous weights while the learner updates on the last one, so every update but those
    that end in a checkpoint learns from experience one update old (a policy lag of exactly one
    update, logged as ``Policy/Lag``); the PPO clip is then taken around the learner's policy at
    the update's start, each experience weighed by ``pi_learner / pi_behaviour`` (decoupled PPO,
    Hilton et al. 2021; docs/measured/throughput.md: the plain clip around the older policy learned
    slower). Deterministic from (config, seed) and across ``--resume``, but not the same run as
    ``sync``.
    """

    SYNC = "sync"
    OVERLAPPED = "overlapped"


@dataclass(frozen=True)
class BehavioralCloningSettings:
    """ML-Agents' ``behavioral_cloning``: imitate recorded demonstrations (``firescape record-demos``).

    ``strength`` weighs the BC loss against the PPO/POCA loss; it falls linearly to 0 over ``steps``
    env steps (0: kept for the whole run); each update draws ``samples_per_update`` demonstration
    steps (0: the whole file) in minibatches of ``batch_size``. ``warm_start_epochs`` (ours) epochs
    of pure cloning over the whole file before the first rollout lift a fresh policy above the
    "valley" of robots that gather people and lead them nowhere.
    """

    demo_path: str = ""
    strength: float = 1.0
    steps: int = 0
    samples_per_update: int = 0
    batch_size: int = 512
    warm_start_epochs: int = 0

    def validate(self, where: str) -> None:
        def need(cond: bool, key: str, what: str) -> None:
            if not cond:
                raise ConfigError(
                    f"{where}.behavioral_cloning.{key}: expected {what}, got {getattr(self, key)!r}"
                )

        need(
            isinstance(self.demo_path, str) and self.demo_path != "",
            "demo_path",
            "a demonstrations file (.npz)",
        )
        need(_num(self.strength) and self.strength >= 0, "strength", "a number >= 0")
        for key in ("steps", "samples_per_update", "warm_start_epochs"):
            need(_int(getattr(self, key)) and getattr(self, key) >= 0, key, "an integer >= 0")
        need(_int(self.batch_size) and self.batch_size >= 1, "batch_size", "a positive integer")


@dataclass(frozen=True)
class TrainerSettings:
    """One behaviour's hyperparameters, named as in ML-Agents' trainer config.

    Departures from ML-Agents (``docs/learning.md``): ``value_clipping`` off (ML-Agents clips the value
    and baseline losses to epsilon around the old estimate; here the critic could not follow returns
    of tens), ``reward_normalization`` on (rewards divided by the running std of the discounted
    return, so value targets are of unit scale), ``learning_rate_floor`` (the linear schedule ends at
    this fraction of ``learning_rate``, not at 1e-10, so that a short run still updates).
    """

    batch_size: int = 1024
    buffer_size: int = 20480
    learning_rate: float = 1.0e-4
    learning_rate_schedule: str = "linear"  # linear | constant
    learning_rate_floor: float = 0.1  # (ours) fraction of learning_rate a linear schedule ends at
    beta: float = 0.005
    beta_schedule: str = "linear"
    epsilon: float = 0.2
    epsilon_schedule: str = "linear"
    lambd: float = 0.95
    num_epoch: int = 3
    gamma: float = 0.90
    strength: float = 0.01  # reward scale seen by the learner (ours; logs show unscaled rewards)
    time_horizon: int = 64
    max_grad_norm: float = 0.5  # (ours)
    value_clipping: bool = False  # (ours; ML-Agents: true)
    reward_normalization: bool = True  # (ours; ML-Agents: none)
    network: NetworkSettings = field(default_factory=NetworkSettings)
    behavioral_cloning: BehavioralCloningSettings | None = None

    def validate(self, where: str) -> None:
        def need(cond: bool, key: str, what: str) -> None:
            if not cond:
                raise ConfigError(f"{where}.{key}: expected {what}, got {getattr(self, key)!r}")

        need(_int(self.batch_size) and self.batch_size >= 1, "batch_size", "a positive integer")
        need(_int(self.buffer_size) and self.buffer_size >= 1, "buffer_size", "a positive integer")
        need(_num(self.learning_rate) and self.learning_rate > 0, "learning_rate", "a positive number")
        for key in ("learning_rate_schedule", "beta_schedule", "epsilon_schedule"):
            need(getattr(self, key) in ("linear", "constant"), key, "'linear' or 'constant'")
        need(_num(self.beta) and self.beta >= 0, "beta", "a number >= 0")
        need(_num(self.epsilon) and 0 < self.epsilon < 1, "epsilon", "a number in (0, 1)")
        need(_num(self.lambd) and 0 <= self.lambd <= 1, "lambd", "a number in [0, 1]")
        need(_num(self.gamma) and 0 <= self.gamma <= 1, "gamma", "a number in [0, 1]")
        need(_int(self.num_epoch) and self.num_epoch >= 1, "num_epoch", "a positive integer")
        need(_num(self.strength) and self.strength > 0, "strength", "a positive number")
        need(_int(self.time_horizon) and self.time_horizon >= 1, "time_horizon", "a positive integer")
        need(_num(self.max_grad_norm) and self.max_grad_norm > 0, "max_grad_norm", "a positive number")
        need(
            _num(self.learning_rate_floor) and 0 <= self.learning_rate_floor <= 1,
            "learning_rate_floor",
            "a number in [0, 1]",
        )
        for key in ("value_clipping", "reward_normalization"):
            need(isinstance(getattr(self, key), bool), key, "true or false")
        if self.behavioral_cloning is not None:
            self.behavioral_cloning.validate(where)
        n = self.network
        for key in ("hidden_units", "num_layers", "sequence_length"):
            if not (_int(getattr(n, key)) and getattr(n, key) >= 1):
                raise ConfigError(
                    f"{where}.network.{key}: expected a positive integer, got {getattr(n, key)!r}"
                )
        if not (_int(n.memory_size) and n.memory_size >= 0):
            raise ConfigError(f"{where}.network.memory_size: expected an integer >= 0, got {n.memory_size!r}")
        if not isinstance(n.normalize, bool):
            raise ConfigError(f"{where}.network.normalize: expected true or false, got {n.normalize!r}")
        if self.time_horizon % n.sequence_length:
            raise ConfigError(
                f"{where}.time_horizon: expected a multiple of network.sequence_length "
                f"({n.sequence_length}), got {self.time_horizon}"
            )
        if n.hidden_units % 8:
            raise ConfigError(f"{where}.network.hidden_units: expected a multiple of 8, got {n.hidden_units}")


def _int(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _num(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


@dataclass(frozen=True)
class AdversarialSettings:
    """The solver (robots) is updated this many times for each generator (fire) update (ours: 4)."""

    solver_updates_per_generator_update: int = 4


ROBOT_DEFAULTS = TrainerSettings()
FIRE_DEFAULTS = TrainerSettings(
    buffer_size=10240,
    learning_rate=3.0e-4,
    gamma=0.99,
    network=NetworkSettings(normalize=False, memory_size=0),
)


@dataclass(frozen=True)
class TrainConfig:
    """Everything a training run needs; see the module docstring."""

    env: EnvConfig = field(default_factory=EnvConfig)
    robots: TrainerSettings = ROBOT_DEFAULTS
    fire: TrainerSettings = FIRE_DEFAULTS
    adversarial: AdversarialSettings = field(default_factory=AdversarialSettings)
    num_envs: int = 16
    workers: int = 2
    workers_backend: WorkersBackend = WorkersBackend.PROCESS
    ray_address: str | None = None  # with workers_backend ray: None = a local Ray, else a cluster
    max_steps: int = 500_000
    checkpoint_interval: int = 20_000
    keep_checkpoints: int = 5
    summary_freq: int = 5_000
    seed: int = 0
    torch_threads: int = 1
    update_threads: int = 1  # (ours) torch threads during updates (2 can use the idle workers' core)
    collection: Collection = Collection.SYNC  # (ours) see Collection

    @property
    def adversary(self) -> bool:
        return self.env.fire == FireControl.ADVERSARY

    def validate(self, where: str = "train config") -> None:
        self.robots.validate(f"{where}: robots")
        self.fire.validate(f"{where}: fire")
        for key, low in (
            ("num_envs", 1),
            ("workers", 0),
            ("max_steps", 1),
            ("checkpoint_interval", 1),
            ("keep_checkpoints", 1),
            ("summary_freq", 1),
            ("seed", 0),
            ("torch_threads", 1),
            ("update_threads", 1),
        ):
            v = getattr(self, key)
            if not (_int(v) and v >= low):
                raise ConfigError(f"{where}: {key}: expected an integer >= {low}, got {v!r}")
        k = self.adversarial.solver_updates_per_generator_update
        if not (_int(k) and k >= 1):
            raise ConfigError(
                f"{where}: adversarial.solver_updates_per_generator_update: "
                f"expected a positive integer, got {k!r}"
            )
        if self.num_envs > MAX_TRAINING_ENVS:
            raise ConfigError(
                f"{where}: num_envs: at most {MAX_TRAINING_ENVS} envs keep every training seed in range "
                f"(firescape.seeds), got {self.num_envs}"
            )
        if self.workers > self.num_envs:
            raise ConfigError(f"{where}: workers ({self.workers}) exceeds num_envs ({self.num_envs})")
        if not isinstance(self.workers_backend, WorkersBackend):
            allowed = ", ".join(repr(b.value) for b in WorkersBackend)
            raise ConfigError(
                f"{where}: workers_backend: expected one of {allowed}, got {self.workers_backend!r}"
            )
        if self.workers_backend == WorkersBackend.RAY and self.workers < 1:
            raise ConfigError(f"{where}: workers: the ray backend needs at least 1 worker (Ray actor), got 0")
        if self.ray_address is not None:
            if not isinstance(self.ray_address, str) or not self.ray_address:
                raise ConfigError(
                    f"{where}: ray_address: expected a Ray address string, got {self.ray_address!r}"
                )
            if self.workers_backend != WorkersBackend.RAY:
                raise ConfigError(f"{where}: ray_address: a Ray cluster needs workers_backend: ray")
        if self.env.render_mode is not None:
            raise ConfigError(f"{where}: env.render_mode: training does not render; leave it unset")
        if self.fire.behavioral_cloning is not None:
            raise ConfigError(f"{where}: fire.behavioral_cloning: only the robots clone demonstrations")
        if not isinstance(self.collection, Collection):
            allowed = ", ".join(repr(c.value) for c in Collection)
            raise ConfigError(f"{where}: collection: expected one of {allowed}, got {self.collection!r}")
        if self.collection is Collection.OVERLAPPED and self.update_threads != self.torch_threads:
            raise ConfigError(
                f"{where}: update_threads: with collection 'overlapped' the learner updates while the "
                f"rollouts run, and torch's thread count is one for the whole process: set "
                f"update_threads to torch_threads ({self.torch_threads}), got {self.update_threads}"
            )

    def replace(self, **changes: Any) -> TrainConfig:
        cfg = dataclasses.replace(self, **changes)
        cfg.validate()
        return cfg

    def to_dict(self) -> dict[str, Any]:
        env = self.env.to_dict()
        env.pop("render_mode", None)
        return {
            "env": env,
            "robots": _settings_dict(self.robots),
            "fire": _settings_dict(self.fire),
            "adversarial": dataclasses.asdict(self.adversarial),
            "num_envs": self.num_envs,
            "workers": self.workers,
            "workers_backend": self.workers_backend.value,
            "ray_address": self.ray_address,
            "max_steps": self.max_steps,
            "checkpoint_interval": self.checkpoint_interval,
            "keep_checkpoints": self.keep_checkpoints,
            "summary_freq": self.summary_freq,
            "seed": self.seed,
            "torch_threads": self.torch_threads,
            "update_threads": self.update_threads,
            "collection": self.collection.value,
        }

    @classmethod
    def from_dict(cls, data: Any, where: str = "train config") -> TrainConfig:
        if data is None:
            data = {}
        if not isinstance(data, dict):
            raise ConfigError(f"{where}: expected a mapping at the top level, got {type(data).__name__}")

        def env(value: Any) -> EnvConfig:
            if not isinstance(value, dict):
                raise ConfigError(f"{where}: env: expected a mapping")
            try:
                return EnvConfig.from_kwargs(**value)
            except ConfigError as exc:
                raise ConfigError(f"{where}: {exc}") from None
            except TypeError as exc:
                raise ConfigError(f"{where}: env: {exc}") from None

        # base: the defaults, so that a robots or fire section changes ROBOT_DEFAULTS or FIRE_DEFAULTS
        cfg = load_dataclass(cls, data, where=where, error=ConfigError, base=cls(), convert={"env": env})
        cfg.validate(where)
        return cfg


def _settings_dict(s: TrainerSettings) -> dict[str, Any]:
    out = dataclasses.asdict(s)
    out["network"] = s.network.as_dict()
    if s.behavioral_cloning is None:
        out.pop("behavioral_cloning")
    return out


def load_train_config(path: str | os.PathLike[str]) -> TrainConfig:
    """Read a training config YAML (``yaml.safe_load``); errors name the file and the key."""
    data = read_yaml(path, ConfigError, "the training config")
    return TrainConfig.from_dict(data, where=str(path))
