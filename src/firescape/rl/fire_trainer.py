"""Training a fire agent (the paper's adversary, PPO on eq. 10) against a fixed robot strategy.

``train_fire(config, run_dir, ...)`` (and ``firescape train-fire CONFIG --against NAME --run-id ID``)
steps ``num_envs`` envs with ``env.fire: adversary`` (:func:`firescape.vector_env`) in which the robots
do not learn: ``against`` names a scripted strategy (``none``, ``greedy``, ``planner``, ...), which then
drives the robots inside each env (``EnvConfig.robot_driver``, the fire agent being the env's only
agent), or a trained robot policy (a policy file, run folder or, through the caller's
``resolve_policy``, a shipped policy's name), whose robots act at every env step beside the fire agent
(sampled, with each episode's seed, as the learned strategies play). The fire agent's decisions go to a
:class:`~firescape.rl.buffer.DecisionLog` and are learned from with the robot trainer's
:class:`~firescape.rl.ppo.PPOOptimizer` whenever ``fire.buffer_size`` decisions are in. The run folder:

``config.yaml``                 the resolved configuration (:class:`FireTrainConfig`, every default)
``checkpoints/step-N.pt``       the last ``keep_checkpoints`` checkpoints (the network, optimiser, return
                                scaler, RNG, counters and the fire agent as a file's dict;
                                ``torch.load(weights_only=True)``)
``tensorboard/``                ``Policy/``, ``Losses/`` (every update), ``Environment/`` (the fire agent's
                                episode reward, episode length, steps and decisions per second) and
                                ``Evacuation/`` (survival, global health, deaths, h) every ``summary_freq``
                                steps
``fire_agent.pt``               the final fire agent (:mod:`firescape.rl.fire_agent`)

``stop: flat`` (``--until-flat``) ends the run at the first summary where the fire agent's reward curve
(the summaries' mean episode reward, eq. 10) is flat over the last fifth of the run by the plateau
test (:func:`firescape.rl.plateau.plateau`), ``max_steps`` staying the cap (and the end of the
learning-rate schedule); ``stop: max_steps`` (the default) always trains to ``max_steps``.

As in :mod:`firescape.rl.trainer`, a checkpoint is taken at an update (the first one, then every
``checkpoint_interval`` steps) and every env is then reset with a seed derived from (seed, checkpoint
count), always a training seed, so ``--resume`` continues exactly where the checkpoint left off.
"""

from __future__ import annotations

import dataclasses
import shutil
import sys
import time
from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from typing import Any

import numpy as np
import torch
import yaml
from torch.utils.tensorboard import SummaryWriter
from tqdm import tqdm

from firescape._atomic import write_text_atomic
from firescape._strict import load_dataclass
from firescape._yaml import read_yaml
from firescape.env.config import EnvConfig, FireControl
from firescape.env.vector import VectorEnv, vector_env
from firescape.rl.buffer import DecisionLog
from firescape.rl.config import FIRE_DEFAULTS, TrainerSettings, _settings_dict
from firescape.rl.fire_agent import FIRE_AGENT_FILE, fire_agent_dict, fire_env_settings, save_fire_agent
from firescape.rl.models import FireActorCritic, ObsSpec, env_action
from firescape.rl.plateau import plateau
from firescape.rl.poca import explained_variance
from firescape.rl.policy_io import CHECKPOINT_FORMAT, save_torch
from firescape.rl.policy_runtime import PolicyActor, load_learned
from firescape.rl.ppo import PPOOptimizer
from firescape.rl.returns import ReturnScaler
from firescape.rl.scalars import read_scalars
from firescape.rl.trainer import (
    RunFolderError,
    _scaler_state,
    _step_of,
    _stop_signals_raise,
    epoch_seed,
    latest_checkpoint,
)
from firescape.seeds import MAX_TRAINING_ENVS, check_training_envs
from firescape.sim.config import ConfigError
from firescape.strategies import SCRIPTED

__all__ = ["FireTrainConfig", "FireTrainer", "StopRule", "load_fire_train_config", "train_fire"]

_KIND = "fire-trainer"  # the checkpoints' ``kind``, so a robot run's checkpoint is not taken for one


class StopRule(Enum):
    """When a fire-agent run ends: at ``max_steps``, or at the first summary where its reward curve is
    flat over the last fifth of the run (the plateau test), ``max_steps`` then being the cap."""

    MAX_STEPS = "max_steps"
    FLAT = "flat"


@dataclass(frozen=True)
class FireTrainConfig:
    """Everything a fire-agent training run needs (``configs/train/fire_*.yaml``); strict, typed.

    ``against``: a scripted strategy's name or a robot policy's (its shipped name or path). ``env``:
    the env's settings; ``fire`` must stay ``adversary``, ``robot_driver`` is set from ``against``.
    ``max_steps`` counts env steps summed over envs (against a scripted strategy one step is one fire
    decision; against a policy one step is one robot decision, several per fire decision). ``stop``:
    :class:`StopRule`."""

    against: str = "greedy"
    env: EnvConfig = field(default_factory=lambda: EnvConfig(fire=FireControl.ADVERSARY))
    fire: TrainerSettings = FIRE_DEFAULTS
    num_envs: int = 8
    workers: int = 0
    max_steps: int = 20_000
    stop: StopRule = StopRule.MAX_STEPS
    checkpoint_interval: int = 5_000
    keep_checkpoints: int = 3
    summary_freq: int = 1_000
    seed: int = 0
    torch_threads: int = 1

    @property
    def scripted(self) -> bool:
        return self.against in SCRIPTED

    def env_config(self) -> EnvConfig:
        """The env of the run: ``env`` with the scripted robot driver, if ``against`` is one."""
        return dataclasses.replace(self.env, robot_driver=self.against if self.scripted else None)

    def validate(self, where: str = "fire train config") -> None:
        if not isinstance(self.against, str) or not self.against:
            raise ConfigError(
                f"{where}: against: expected a strategy's name or a policy, got {self.against!r}"
            )
        if self.env.fire != FireControl.ADVERSARY:
            raise ConfigError(
                f"{where}: env.fire: a fire agent trains with fire: adversary, got {self.env.fire.value}"
            )
        if self.env.robot_driver is not None:
            raise ConfigError(f"{where}: env.robot_driver: leave it unset; 'against' names the robots")
        if self.env.render_mode is not None:
            raise ConfigError(f"{where}: env.render_mode: training does not render; leave it unset")
        self.fire.validate(f"{where}: fire")
        if self.fire.network.memory_size:
            raise ConfigError(f"{where}: fire.network.memory_size: the fire agent has no memory (use 0)")
        if self.fire.behavioral_cloning is not None:
            raise ConfigError(f"{where}: fire.behavioral_cloning: the fire agent clones no demonstrations")
        for key, low in (
            ("num_envs", 1),
            ("workers", 0),
            ("max_steps", 1),
            ("checkpoint_interval", 1),
            ("keep_checkpoints", 1),
            ("summary_freq", 1),
            ("seed", 0),
            ("torch_threads", 1),
        ):
            v = getattr(self, key)
            if not (isinstance(v, int) and not isinstance(v, bool) and v >= low):
                raise ConfigError(f"{where}: {key}: expected an integer >= {low}, got {v!r}")
        if self.num_envs > MAX_TRAINING_ENVS:
            raise ConfigError(f"{where}: num_envs: at most {MAX_TRAINING_ENVS}, got {self.num_envs}")
        if self.workers > self.num_envs:
            raise ConfigError(f"{where}: workers ({self.workers}) exceeds num_envs ({self.num_envs})")

    def replace(self, **changes: Any) -> FireTrainConfig:
        cfg = dataclasses.replace(self, **changes)
        cfg.validate()
        return cfg

    def to_dict(self) -> dict[str, Any]:
        env = self.env.to_dict()
        env.pop("render_mode", None)
        env.pop("robot_driver", None)
        out: dict[str, Any] = {"against": self.against, "env": env, "fire": _settings_dict(self.fire)}
        for key in (
            "num_envs",
            "workers",
            "max_steps",
            "stop",
            "checkpoint_interval",
            "keep_checkpoints",
            "summary_freq",
            "seed",
            "torch_threads",
        ):
            value = getattr(self, key)
            out[key] = value.value if isinstance(value, Enum) else value
        return out

    @classmethod
    def from_dict(cls, data: Any, where: str = "fire train config") -> FireTrainConfig:
        if data is None:
            data = {}
        if not isinstance(data, dict):
            raise ConfigError(f"{where}: expected a mapping at the top level, got {type(data).__name__}")

        def env(value: Any) -> EnvConfig:
            if not isinstance(value, dict):
                raise ConfigError(f"{where}: env: expected a mapping")
            try:
                return EnvConfig.from_kwargs(**{"fire": "adversary", **value})
            except ConfigError as exc:
                raise ConfigError(f"{where}: {exc}") from None
            except TypeError as exc:
                raise ConfigError(f"{where}: env: {exc}") from None

        cfg = load_dataclass(cls, data, where=where, error=ConfigError, base=cls(), convert={"env": env})
        cfg.validate(where)
        return cfg


def load_fire_train_config(path: str | Path) -> FireTrainConfig:
    """Read a fire-agent training config YAML; errors name the file and the key."""
    return FireTrainConfig.from_dict(
        read_yaml(path, ConfigError, "the fire training config"), where=str(path)
    )


class _Robots:
    """A trained robot policy acting for the robots of every env (its episode noise and memory per env,
    reset with each episode's seed)."""

    def __init__(self, policy: Any, venv: VectorEnv, name: str) -> None:
        self.policy = policy
        self.robots = [a for a in venv.possible_agents if a != "fire"]
        space = venv.observation_space(self.robots[0])
        grid, vector = tuple(space["grid"].shape), int(space["vector"].shape[0])
        if grid != tuple(policy.grid_shape) or vector != policy.vector_dim:
            raise ConfigError(
                f"against: {policy.path}: the policy expects grid {policy.grid_shape} and vector "
                f"({policy.vector_dim},); this run's env gives grid {grid} and vector ({vector},)"
            )
        self.actors = [PolicyActor(policy, name=name) for _ in range(venv.num_envs)]

    def reset(self, i: int, seed: int) -> None:
        self.actors[i].reset(self.robots, int(seed))

    def actions(self, obs: dict, infos: dict) -> dict[str, dict[str, np.ndarray]]:
        n = len(self.actors)
        target = np.zeros((n, len(self.robots), 2), dtype=np.float32)
        command = np.zeros((n, len(self.robots)), dtype=np.int64)
        with self.policy.session():
            for i, actor in enumerate(self.actors):
                live = [r for k, r in enumerate(self.robots) if infos["alive"][i, k]]
                if not live:
                    continue
                single = {r: {"grid": obs[r]["grid"][i], "vector": obs[r]["vector"][i]} for r in live}
                for r, a in actor.act(single, live).items():
                    k = self.robots.index(r)
                    target[i, k], command[i, k] = a["target"], a["command"]
        return {r: {"target": target[:, k], "command": command[:, k]} for k, r in enumerate(self.robots)}


class FireTrainer:
    """One fire-agent training run in ``run_dir``; see the module docstring."""

    def __init__(
        self,
        cfg: FireTrainConfig,
        run_dir: Path,
        *,
        progress: bool = True,
        resolve_policy: Callable[[str], str] | None = None,
        on_update: Callable[[FireTrainer], None] | None = None,
    ) -> None:
        self.cfg = cfg
        self.run_dir = Path(run_dir)
        self.progress = progress
        self.on_update = on_update
        torch.set_num_threads(cfg.torch_threads)
        torch.manual_seed(cfg.seed)
        check_training_envs(cfg.num_envs)
        env_cfg = cfg.env_config()
        policy = None
        if not cfg.scripted:
            path = resolve_policy(cfg.against) if resolve_policy is not None else cfg.against
            if not Path(path).exists():
                raise ConfigError(
                    f"against: '{cfg.against}' is neither a scripted strategy ({', '.join(SCRIPTED)}) nor a "
                    "robot policy (a shipped policy's name, a policy file or a run folder)"
                )
            policy = load_learned(path)
            settings = {
                k: policy.env[k]
                for k in ("robot_command", "grid_size", "max_decision_interval_s", "route_features")
                if policy.env.get(k) is not None
            }
            env_cfg = EnvConfig.from_kwargs(**{**env_cfg.to_dict(), **settings, "robot_driver": None})
        self.env_cfg = env_cfg
        self.venv: VectorEnv = vector_env(
            cfg.num_envs, workers=cfg.workers, seed=epoch_seed(cfg.seed, 0), config=env_cfg
        )
        try:
            self.robots = _Robots(policy, self.venv, cfg.against) if policy is not None else None
        except BaseException:
            self.venv.close()
            raise
        self.col = self.venv.possible_agents.index("fire")
        space = self.venv.observation_space("fire")
        self.model = FireActorCritic(
            ObsSpec(tuple(space["grid"].shape), int(space["vector"].shape[0])), cfg.fire.network
        )
        self.model.eval()
        self.ppo = PPOOptimizer(self.model, cfg.fire, cfg.max_steps)
        self.generator = torch.Generator().manual_seed(cfg.seed)
        self.scaler = ReturnScaler(cfg.num_envs, cfg.fire.gamma)
        self.log_book = DecisionLog(cfg.num_envs)
        self.step = 0
        self.decisions = 0
        self.updates = 0
        self.env_epoch = 0
        self.next_checkpoint = cfg.checkpoint_interval
        self.next_summary = cfg.summary_freq
        self.wall_time_s = 0.0
        self.reward_curve: list[tuple[int, float]] = []  # (step, mean episode reward) per summary
        self._session_start = time.perf_counter()
        self._episodes: dict[str, list[float]] = defaultdict(list)
        self._writer: SummaryWriter | None = None

    # ------------------------------------------------------------------ envs
    def _reset_envs(self) -> None:
        self.obs, self.infos = self.venv.reset(seed=epoch_seed(self.cfg.seed, self.env_epoch))
        n = self.cfg.num_envs
        self.log_book.open = [None] * n
        self.scaler.ret[:] = 0.0
        self.ep_reward = np.zeros(n)
        self.ep_length = np.zeros(n, dtype=np.int64)
        if self.robots is not None:
            for i in range(n):
                self.robots.reset(i, int(self.infos["episode_seed"][i]))

    def _value(self, grid: np.ndarray, vector: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            obs = {"grid": torch.from_numpy(grid.astype(np.float32)), "vector": torch.from_numpy(vector)}
            return self.model.value(obs).numpy().astype(np.float64)

    def _fire_actions(self) -> dict[str, np.ndarray]:
        n = self.cfg.num_envs
        floors = np.zeros(n, dtype=np.int64)
        position = np.zeros((n, 2), dtype=np.float32)
        need = np.nonzero(self.infos["needs_action"][:, self.col])[0]
        if len(need) == 0:
            return {"floor": floors, "position": position}
        grid = self.obs["fire"]["grid"][need]
        vector = self.obs["fire"]["vector"][need]
        value = self._value(grid, vector)
        for j, i in enumerate(need):  # a decision waiting for its reward ends where the next one starts
            self.log_book.close(int(i), float(value[j]), done=False, cut=False)
        with torch.no_grad():
            dist, _ = self.model(
                {"grid": torch.from_numpy(grid.astype(np.float32)), "vector": torch.from_numpy(vector)}
            )
            action = dist.sample(self.generator)
            logp = dist.log_prob(action).numpy()
        cont, disc = action.continuous.numpy(), action.discrete.numpy()
        for j, i in enumerate(need):
            self.log_book.start(int(i), grid[j], vector[j], cont[j], disc[j], float(logp[j]), float(value[j]))
        self.decisions += len(need)
        position[need] = env_action(torch.from_numpy(cont), self.model.action_scale).numpy()
        floors[need] = disc[:, 0]
        return {"floor": floors, "position": position}

    def _collect_step(self) -> None:
        actions = {"fire": self._fire_actions()}
        if self.robots is not None:
            actions.update(self.robots.actions(self.obs, self.infos))
        obs, rewards, terms, truncs, infos = self.venv.step(actions)
        n = self.cfg.num_envs
        self.step += n
        self.ep_length += 1
        self.ep_reward += rewards[:, self.col]
        for i in range(n):
            self.log_book.reward(i, rewards[i, self.col])
        for i, episode in enumerate(infos["episode"]):
            if episode is None:
                continue
            timed_out = bool(truncs[i].any())
            nv = 0.0
            if timed_out:
                fo = infos["final_obs"][i]["fire"]
                nv = float(self._value(fo["grid"][None], fo["vector"][None])[0])
            self.log_book.close(i, nv, done=not timed_out, cut=timed_out)
            self._record_episode(i, episode)
            if self.robots is not None:
                self.robots.reset(i, int(infos["episode_seed"][i]))
        self.obs, self.infos = obs, infos

    def _record_episode(self, i: int, episode: dict[str, Any]) -> None:
        e = self._episodes
        e["Environment/Cumulative Reward"].append(float(self.ep_reward[i]))
        e["Environment/Episode Length"].append(float(self.ep_length[i]))
        e["Evacuation/Survival Rate"].append(float(episode["survival_rate"]))
        e["Evacuation/Global Health"].append(float(episode["global_health"]))
        e["Evacuation/Deaths"].append(float(episode["smoke_deaths"] + episode["fire_deaths"]))
        e["Evacuation/Fire Deaths"].append(float(episode["fire_deaths"]))
        e["Evacuation/Smoke Deaths"].append(float(episode["smoke_deaths"]))
        e["Evacuation/Difficulty"].append(float(episode["difficulty"]))
        e["Evacuation/Remaining Health"].append(float(episode["remaining_health"]))
        self.ep_reward[i] = 0.0
        self.ep_length[i] = 0

    # ------------------------------------------------------------------ loop
    def run(self) -> None:
        """Train until ``max_steps`` (resuming from the counters as they are)."""
        cfg = self.cfg
        self._reset_envs()
        bar = tqdm(
            total=cfg.max_steps,
            initial=min(self.step, cfg.max_steps),
            unit="step",
            disable=not self.progress,
            desc=f"train-fire {self.run_dir.name}",
            dynamic_ncols=True,
        )
        self._clock = (time.perf_counter(), self.step, self.decisions)
        self._session_start = time.perf_counter()
        with _stop_signals_raise():
            try:
                while self.step < cfg.max_steps:
                    before = self.step
                    self._collect_step()
                    bar.update(min(self.step, cfg.max_steps) - min(before, cfg.max_steps))
                    if self.log_book.decisions >= cfg.fire.buffer_size:
                        self._update()
                    if self.step >= self.next_summary:
                        self._summarise(bar)
                        if cfg.stop is StopRule.FLAT and self._is_flat():
                            break
                if self.log_book.decisions:  # what is left past max_steps still teaches
                    self._update(final=True)
                self._summarise(bar)
                self.save_checkpoint()
                self.export()
            except KeyboardInterrupt:
                self.env_epoch += 1  # the next run resets every env (a new env epoch)
                self.save_checkpoint()
                self.export()
                raise
            finally:
                bar.close()
                if self._writer is not None:
                    self._writer.close()
                self.venv.close()

    def _is_flat(self) -> bool:
        """Is the reward curve, as summarised so far, flat over the last fifth of the run?"""
        verdict = plateau([{"step": step, "fire_reward": value} for step, value in self.reward_curve])
        if not verdict["flat"]:
            return False
        print(
            f"train-fire: the reward curve is flat over the last fifth at step {self.step:,} "
            f"(change {verdict['change']:+,.0f}, 95 % {verdict['change_ci95'][0]:+,.0f} to "
            f"{verdict['change_ci95'][1]:+,.0f}, of a rise of {verdict['rise']:+,.0f}); stopping",
            file=sys.stderr,
        )
        return True

    def _update(self, final: bool = False) -> None:
        cfg = self.cfg
        scaler = self.scaler if cfg.fire.reward_normalization else None
        batch = self.log_book.batch(cfg.fire.gamma, cfg.fire.lambd, cfg.fire.strength, scaler)
        self.log_book.clear_closed()
        if batch is None:
            return
        stats = self.ppo.update(batch, self.step, self.generator)
        self.updates += 1
        w = self.writer
        w.add_scalar("Losses/Policy Loss", stats.policy_loss, self.step)
        w.add_scalar("Losses/Value Loss", stats.value_loss, self.step)
        ev = explained_variance(batch.value.numpy(), batch.returns.numpy())
        w.add_scalar("Policy/Value Explained Variance", ev, self.step)
        w.add_scalar("Policy/Extrinsic Value Estimate", float(batch.value.mean()), self.step)
        w.add_scalar("Policy/Return Scale", self.scaler.std, self.step)
        w.add_scalar("Policy/Entropy", stats.entropy, self.step)
        w.add_scalar("Policy/Learning Rate", stats.learning_rate, self.step)
        w.add_scalar("Policy/Beta", stats.beta, self.step)
        w.add_scalar("Policy/Epsilon", stats.epsilon, self.step)
        if self.on_update is not None:
            self.on_update(self)
        if not final and (self.step >= self.next_checkpoint or self.env_epoch == 0):
            while self.next_checkpoint <= self.step:
                self.next_checkpoint += cfg.checkpoint_interval
            self.env_epoch += 1
            self.save_checkpoint()
            self._reset_envs()

    @property
    def writer(self) -> SummaryWriter:
        if self._writer is None:
            self._writer = SummaryWriter(str(self.run_dir / "tensorboard"), purge_step=self.step or None)
        return self._writer

    def _summarise(self, bar: Any) -> None:
        while self.next_summary <= self.step:
            self.next_summary += self.cfg.summary_freq
        now = time.perf_counter()
        t0, s0, d0 = self._clock
        elapsed = max(1e-9, now - t0)
        if self.step == s0:
            return
        self._clock = (now, self.step, self.decisions)
        w = self.writer
        w.add_scalar("Environment/Steps per Second", (self.step - s0) / elapsed, self.step)
        w.add_scalar("Environment/Decisions per Second", (self.decisions - d0) / elapsed, self.step)
        w.add_scalar("Environment/Decisions", self.decisions, self.step)
        for key, values in self._episodes.items():
            if values:
                w.add_scalar(key, float(np.mean(values)), self.step)
        reward = self._episodes.get("Environment/Cumulative Reward") or []
        survival = self._episodes.get("Evacuation/Survival Rate") or []
        post = {"sps": f"{(self.step - s0) / elapsed:,.1f}"}
        if reward:
            self.reward_curve.append((self.step, float(np.mean(reward))))
            post["R_fire"] = f"{np.mean(reward):,.0f}"
            post["surv"] = f"{100 * np.mean(survival):.1f}%"
        bar.set_postfix(post, refresh=False)
        w.flush()
        self._episodes = defaultdict(list)

    # ------------------------------------------------------------------ persistence
    def fire_agent(self) -> dict[str, Any]:
        """The fire agent as it is now, as a fire-agent file's dict."""
        return fire_agent_dict(
            self.model,
            fire_env_settings(self.env_cfg),
            self.step,
            trained_against=self.cfg.against,
            decisions=self.decisions,
        )

    def checkpoint_dict(self) -> dict[str, Any]:
        return {
            "format": CHECKPOINT_FORMAT,
            "kind": _KIND,
            "step": self.step,
            "decisions": self.decisions,
            "updates": self.updates,
            "env_epoch": self.env_epoch,
            "next_checkpoint": self.next_checkpoint,
            "next_summary": self.next_summary,
            "wall_time_s": self.wall_time_s + (time.perf_counter() - self._session_start),
            "reward_curve": [[int(step), float(value)] for step, value in self.reward_curve],
            "generator": self.generator.get_state(),
            "fire_model": self.model.state_dict(),
            "ppo": self.ppo.state_dict(),
            "fire_scaler": _scaler_state(self.scaler),
            "fire_agent": self.fire_agent(),
        }

    def save_checkpoint(self) -> Path:
        folder = self.run_dir / "checkpoints"
        path = folder / f"step-{self.step}.pt"
        save_torch(self.checkpoint_dict(), path)
        for old in sorted(folder.glob("step-*.pt"), key=_step_of)[: -self.cfg.keep_checkpoints]:
            old.unlink(missing_ok=True)
        return path

    def load_checkpoint(self, path: Path) -> None:
        try:
            data = torch.load(path, map_location="cpu", weights_only=True)
        except Exception as exc:  # noqa: BLE001 - any failure to read is a damaged checkpoint
            raise RunFolderError(f"{path}: cannot read the checkpoint ({exc})") from None
        if not isinstance(data, dict) or data.get("format") != CHECKPOINT_FORMAT or data.get("kind") != _KIND:
            raise RunFolderError(f"{path}: not a checkpoint of 'firescape train-fire'")
        try:
            self.model.load_state_dict(data["fire_model"])
            self.ppo.load_state_dict(data["ppo"])
            state = dict(data["fire_scaler"])
            state["ret"] = state["ret"].numpy()
            self.scaler.load_state_dict(state)
            self.generator.set_state(data["generator"])
            for key in ("step", "decisions", "updates", "env_epoch", "next_checkpoint", "next_summary"):
                setattr(self, key, int(data[key]))
            self.wall_time_s = float(data.get("wall_time_s", 0.0))
            if "reward_curve" in data:
                self.reward_curve = [(int(step), float(value)) for step, value in data["reward_curve"]]
            else:  # a checkpoint from before the curve was kept: the run's own summaries up to it
                self.reward_curve = _logged_reward_curve(self.run_dir, self.step)
        except (KeyError, RuntimeError, ValueError) as exc:
            raise RunFolderError(f"{path}: checkpoint does not match this run's config ({exc})") from None

    def export(self) -> Path:
        """Write ``fire_agent.pt``."""
        return save_fire_agent(self.fire_agent(), self.run_dir / FIRE_AGENT_FILE)


def _logged_reward_curve(run_dir: Path, up_to_step: int) -> list[tuple[int, float]]:
    """(step, mean episode reward) of the summaries in ``run_dir/tensorboard`` up to ``up_to_step``."""
    tag = "Environment/Cumulative Reward"
    found = read_scalars(run_dir, [tag])
    if tag not in found:
        return []
    steps, values = found[tag]
    return [(int(x), float(y)) for x, y in zip(steps, values, strict=True) if x <= up_to_step]


def train_fire(
    config: str | Path | FireTrainConfig,
    run_dir: str | Path,
    *,
    against: str | None = None,
    seed: int | None = None,
    max_steps: int | None = None,
    num_envs: int | None = None,
    stop: StopRule | str | None = None,
    resume: bool = False,
    force: bool = False,
    progress: bool = True,
    resolve_policy: Callable[[str], str] | None = None,
    on_update: Callable[[FireTrainer], None] | None = None,
) -> Path:
    """Train a fire agent from ``config`` (a YAML path or a :class:`FireTrainConfig`) into ``run_dir``.

    ``against``, ``seed``, ``max_steps``, ``num_envs`` and ``stop`` override the config. An existing run
    folder needs ``resume`` (continue from its newest checkpoint with its saved config; only
    ``max_steps`` and ``stop`` may change) or ``force`` (start again). ``resolve_policy`` maps a robot
    policy's name (a shipped one) to its path; ``on_update(trainer)`` is called after every update
    (tests, tools)."""
    if resume and force:
        raise RunFolderError("choose --resume or --force, not both")
    run_dir = Path(run_dir)
    saved = run_dir / "config.yaml"
    cfg = config if isinstance(config, FireTrainConfig) else load_fire_train_config(config)
    if run_dir.exists() and any(run_dir.iterdir()):
        if force:
            shutil.rmtree(run_dir)
        elif not resume:
            raise RunFolderError(
                f"{run_dir}: this run folder already exists; "
                "pass --resume to continue it or --force to start over"
            )
    if resume and saved.is_file():
        cfg = load_fire_train_config(saved)
        if against is not None and against != cfg.against:
            raise RunFolderError(f"{run_dir}: this run trains against '{cfg.against}', not '{against}'")
        if max_steps is not None:
            cfg = cfg.replace(max_steps=int(max_steps))
        if stop is not None:
            cfg = cfg.replace(stop=StopRule(stop))
    else:
        changes: dict[str, Any] = {}
        if against is not None:
            changes["against"] = str(against)
        for key, value in (("seed", seed), ("max_steps", max_steps), ("num_envs", num_envs)):
            if value is not None:
                changes[key] = int(value)
        if stop is not None:
            changes["stop"] = StopRule(stop)
        if changes:
            if "num_envs" in changes:
                changes["workers"] = min(cfg.workers, changes["num_envs"])
            cfg = cfg.replace(**changes)
    run_dir.mkdir(parents=True, exist_ok=True)
    write_text_atomic(saved, yaml.safe_dump(cfg.to_dict(), sort_keys=False))
    trainer = FireTrainer(cfg, run_dir, progress=progress, resolve_policy=resolve_policy, on_update=on_update)
    ckpt = latest_checkpoint(run_dir) if resume else None
    if ckpt is not None:
        trainer.load_checkpoint(ckpt)
        if trainer.step >= cfg.max_steps and (run_dir / FIRE_AGENT_FILE).is_file():
            trainer.venv.close()
            return run_dir
    if progress:
        print(
            f"train-fire: against {cfg.against}, {cfg.num_envs} envs, to {cfg.max_steps:,} steps"
            + (" or until the reward curve is flat" if cfg.stop is StopRule.FLAT else ""),
            file=sys.stderr,
        )
    trainer.run()
    return run_dir
