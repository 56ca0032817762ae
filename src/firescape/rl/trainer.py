"""The training loop: robots (MA-POCA) against an optional adversarial fire agent (PPO), §IV.

``train(config, run_dir, ...)`` (and ``firescape train CONFIG --run-id ID``) steps
``num_envs`` envs together (:func:`firescape.vector_env`), collects ``time_horizon`` steps at a
time, and updates the robots whenever ``buffer_size`` robot experiences are in. With
``env.fire: adversary`` the fire agent's decisions are kept apart and it is updated once for every
``solver_updates_per_generator_update`` robot updates (the solver-generator alternation). The
run folder holds:

``config.yaml``                 the resolved configuration (every default written out)
``checkpoints/step-N.pt``       the last ``keep_checkpoints`` checkpoints (networks, optimisers,
                                normalisers, RNG, counters; ``torch.load(weights_only=True)``)
``tensorboard/``                robot scalars with ML-Agents' names; ``tensorboard/fire/`` the adversary's
``policy.pt`` / ``policy.onnx`` the final robot policy (:mod:`firescape.rl.policy_io`)
``fire_agent.pt``               against the adversary, its co-trained fire agent (:mod:`.fire_agent`)

The env workers are processes (``workers_backend: process``) or Ray actors (``workers_backend: ray``,
``firescape train --backend ray [--ray-address ADDR]``: a local Ray of ``workers`` CPUs started and
stopped by the trainer, or a cluster; :mod:`firescape.env.ray_vector`); the run is the same, bit for
bit, as long as no worker dies. A Ray worker that dies is replaced; the episodes in flight on it are
lost: the step in flight is not learned from, the transition before it is cut as at a truncation
(bootstrapped from the last state observed), its envs start their next seeds, and the loss is
counted (``Environment/Lost Env Steps`` and ``Environment/Lost Episodes`` in TensorBoard, totals
since the run began; the checkpoint; the run report).

Checkpoints are taken at update boundaries (every robot update; against the adversary, every generator
update): at the first boundary (so that even a short run can be continued), then every
``checkpoint_interval`` steps; right after one, every env is reset with a seed
derived from (seed, checkpoint count) (:func:`epoch_seed`: always a training seed,
``firescape.seeds.TRAINING_SEEDS``, never a table's or a selection's), in an uninterrupted run
just as in a resumed one, so
``--resume`` continues exactly where the checkpoint left off: the next update is the same, bit for
bit. Ctrl-C or SIGTERM (KeyboardInterrupt) saves a checkpoint of the state as it is (the experiences of the
unfinished buffer are dropped) and the policy, so ``--resume`` goes on from there. The update
scalars are written at every update and the episode scalars every ``summary_freq`` steps and at the
end, so a run shorter than ``summary_freq`` has its TensorBoard logs too.
"""

from __future__ import annotations

import contextlib
import copy
import shutil
import signal
import sys
import threading
import time
from collections import defaultdict
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
import yaml
from torch.utils.tensorboard import SummaryWriter
from tqdm import tqdm

from firescape._atomic import write_text_atomic
from firescape.env.vector import VectorEnv, vector_env
from firescape.rl.buffer import DecisionLog, FireBatch, GroupSegment, RobotBuffer
from firescape.rl.config import Collection, TrainConfig, WorkersBackend, load_train_config
from firescape.rl.demos import BehavioralCloning
from firescape.rl.export import export_onnx
from firescape.rl.fire_agent import (
    CO_TRAINED,
    FIRE_AGENT_FILE,
    fire_agent_dict,
    fire_env_settings,
    save_fire_agent,
)
from firescape.rl.models import (
    FireActorCritic,
    ObsSpec,
    RobotActor,
    RobotCritic,
    env_action,
    robot_action_vector,
)
from firescape.rl.networks import HybridAction, MemoryState
from firescape.rl.poca import POCAOptimizer, UpdateStats
from firescape.rl.policy_io import CHECKPOINT_FORMAT, policy_dict, save_torch
from firescape.rl.ppo import PPOOptimizer
from firescape.rl.returns import ReturnScaler
from firescape.seeds import EPOCH_SEED_MODULUS, check_training_envs, training_seed
from firescape.sim.config import ConfigError

__all__ = ["Trainer", "train", "RunFolderError", "run_report", "epoch_seed"]

_EPOCH_SEED_STRIDE = 104_729
_UPDATE_SEED_OFFSET = 7_919  # collection: overlapped: the learner's generator is seeded seed + this


def epoch_seed(run_seed: int, env_epoch: int) -> int:
    """The base seed of a run's envs in env epoch ``env_epoch`` (env i's k-th episode then plays
    ``epoch_seed + i * SEED_STRIDE + k``): the run's seed moved by the epoch, modulo
    ``EPOCH_SEED_MODULUS``, into ``TRAINING_SEEDS``."""
    return training_seed((int(run_seed) + _EPOCH_SEED_STRIDE * int(env_epoch)) % EPOCH_SEED_MODULUS)


class RunFolderError(ValueError):
    """The run folder cannot be used as asked (exists without --resume/--force, or is damaged)."""


@dataclass
class _UpdateJob:
    """One update's inputs, fixed when its buffer is full, and its results once learned."""

    buffer: RobotBuffer
    step: int
    fire_batch: FireBatch | None
    boundary: bool  # a generator update is due (always True without the adversary)
    checkpoint: bool  # a checkpoint follows the update (then it runs while the envs wait)
    final: bool
    lag: int  # updates the learner is ahead of the policy that collected the buffer
    return_scale: float
    stats: UpdateStats | None = None
    fire_stats: UpdateStats | None = None


def _policy_env(cfg: TrainConfig) -> dict[str, Any]:
    e = cfg.env
    return {
        "building": e.building,
        "robot_command": e.robot_command.value,
        "grid_size": e.grid_size,
        "max_decision_interval_s": e.max_decision_interval_s,
        "population": e.population,
        "route_features": e.route_features.value,
    }


def _make_vector_env(cfg: TrainConfig) -> VectorEnv:
    """The run's envs on the configured backend: worker processes, or Ray actors (a local Ray of
    ``workers`` CPUs started and stopped here, or the cluster at ``ray_address``)."""
    seed = epoch_seed(cfg.seed, 0)
    if cfg.workers_backend == WorkersBackend.RAY:
        try:
            import ray  # noqa: F401 - the optional cluster extra, imported only when asked
        except ImportError:
            raise ConfigError("workers_backend: ray needs Ray: pip install 'firescape[cluster]'") from None
        from firescape.env.ray_vector import ray_vector_env  # Ray (the cluster extra) only when asked

        return ray_vector_env(
            cfg.num_envs, workers=cfg.workers, seed=seed, address=cfg.ray_address, config=cfg.env
        )
    return vector_env(cfg.num_envs, workers=cfg.workers, seed=seed, config=cfg.env)


class Trainer:
    """One training run in ``run_dir``; see the module docstring."""

    def __init__(
        self,
        cfg: TrainConfig,
        run_dir: Path,
        *,
        progress: bool = True,
        on_update: Callable[[Trainer], None] | None = None,
    ) -> None:
        self.cfg = cfg
        self.run_dir = Path(run_dir)
        self.progress = progress
        self.on_update = on_update
        torch.set_num_threads(cfg.torch_threads)
        torch.manual_seed(cfg.seed)
        check_training_envs(cfg.num_envs)
        self.venv: VectorEnv = _make_vector_env(cfg)
        agents = self.venv.possible_agents
        self.robots = [a for a in agents if a != "fire"]
        self.n_robots = len(self.robots)
        space = self.venv.observation_space(self.robots[0])
        self.robot_spec = ObsSpec(tuple(space["grid"].shape), int(space["vector"].shape[0]))
        self.actor = RobotActor(self.robot_spec, cfg.robots.network)
        self.critic = RobotCritic(self.robot_spec, cfg.robots.network, max_agents=self.n_robots)
        self.actor.eval()
        self.critic.eval()
        self.poca = POCAOptimizer(self.actor, self.critic, cfg.robots, cfg.max_steps)
        self.fire_model: FireActorCritic | None = None
        self.ppo: PPOOptimizer | None = None
        if cfg.adversary:
            fspace = self.venv.observation_space("fire")
            fspec = ObsSpec(tuple(fspace["grid"].shape), int(fspace["vector"].shape[0]))
            if cfg.fire.network.memory_size:
                raise ConfigError(
                    "train config: fire.network.memory_size: the fire agent has no memory (use 0)"
                )
            self.fire_model = FireActorCritic(fspec, cfg.fire.network)
            self.fire_model.eval()
            self.ppo = PPOOptimizer(self.fire_model, cfg.fire, cfg.max_steps)
        self.generator = torch.Generator().manual_seed(cfg.seed)
        # collection: overlapped: the rollouts act with copies of the networks (the weights of the
        # update before) and draw from their own generator, so that collection and update never
        # share a tensor or a random stream; sync: one set of networks, one generator, as ever
        self.overlapped = cfg.collection is Collection.OVERLAPPED
        self.acting_actor, self.acting_critic = self.actor, self.critic
        self.acting_fire: FireActorCritic | None = self.fire_model
        self.update_generator = self.generator
        if self.overlapped:
            self.acting_actor = copy.deepcopy(self.actor)
            self.acting_critic = copy.deepcopy(self.critic)
            self.acting_fire = copy.deepcopy(self.fire_model)
            self.update_generator = torch.Generator().manual_seed(cfg.seed + _UPDATE_SEED_OFFSET)
        self.acting_version = 0  # updates behind the weights the rollouts act with
        self.buffer_version = 0  # acting_version when the buffer's first segment was collected
        self.last_policy_lag = 0  # of the last update booked
        self.max_policy_lag = 0
        self.lagged_updates = 0
        self._job: _UpdateJob | None = None  # the update in flight (overlapped)
        self._learner: threading.Thread | None = None
        self._learner_error: BaseException | None = None
        self.robot_scaler = ReturnScaler(cfg.num_envs * self.n_robots, cfg.robots.gamma)
        self.fire_scaler = ReturnScaler(cfg.num_envs, cfg.fire.gamma)
        self.bc = None
        if cfg.robots.behavioral_cloning is not None:
            try:
                self.bc = BehavioralCloning(
                    self.actor, cfg.robots, cfg.max_steps, normalizers=[self.critic.encoder.normalizer]
                )
            except BaseException:
                self.venv.close()
                raise
        self.buffer = RobotBuffer(cfg.robots.network.sequence_length)
        self.fire_log = DecisionLog(cfg.num_envs)
        self.step = 0
        self.updates = 0
        self.fire_updates = 0
        self.wall_time_s = 0.0  # training wall time of earlier sessions (saved in checkpoints)
        self._session_start = time.perf_counter()
        self.env_epoch = 0
        self.next_checkpoint = cfg.checkpoint_interval
        self.next_summary = cfg.summary_freq
        self.last_stats: UpdateStats | None = None
        self.last_fire_stats: UpdateStats | None = None
        # experience lost with env workers that died (the Ray backend replaces them): episodes in
        # flight, their env steps so far, and the robot experiences of the step in flight (dropped)
        self.lost = {"episodes": 0, "env_steps": 0, "experiences": 0}
        self.log = (lambda msg: print(msg, file=sys.stderr)) if progress else (lambda msg: None)
        self._episodes: dict[str, list[float]] = defaultdict(list)
        self._writers: dict[str, Any] = {}

    # ------------------------------------------------------------------ env handling
    def _reset_envs(self) -> None:
        self.obs, self.infos = self.venv.reset(seed=epoch_seed(self.cfg.seed, self.env_epoch))
        n, a = self.cfg.num_envs, self.n_robots
        self.starts = np.ones(n, dtype=bool)
        m = self.cfg.robots.network.memory_size
        self.memory = MemoryState(torch.zeros(n * a, m), torch.zeros(n * a, m)) if m else None
        self.fire_log.open = [None] * n
        self.robot_scaler.ret[:] = 0.0
        self.fire_scaler.ret[:] = 0.0
        self.ep_robot_reward = np.zeros((n, a))
        self.ep_fire_reward = np.zeros(n)
        self.ep_length = np.zeros(n, dtype=np.int64)

    def _robot_obs(self, obs: dict) -> tuple[np.ndarray, np.ndarray]:
        grid = np.max(np.stack([obs[r]["grid"] for r in self.robots]), axis=0)
        vector = np.stack([obs[r]["vector"] for r in self.robots], axis=1)
        return grid, vector

    @staticmethod
    def _group_tensors(grid: np.ndarray, vector: np.ndarray) -> dict[str, torch.Tensor]:
        """The group's observations: one grid per env (every robot sees it) and a vector per robot."""
        g = torch.from_numpy(np.ascontiguousarray(grid, dtype=np.float32))
        return {"grid": g, "vector": torch.from_numpy(np.ascontiguousarray(vector))}

    def _group_value(self, grid: np.ndarray, vector: np.ndarray, present: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            v = self.acting_critic.value(self._group_tensors(grid, vector), torch.from_numpy(present))
        return v.numpy().astype(np.float64)

    def _fire_value(self, grid: np.ndarray, vector: np.ndarray) -> np.ndarray:
        assert self.acting_fire is not None
        with torch.no_grad():
            obs = {"grid": torch.from_numpy(grid.astype(np.float32)), "vector": torch.from_numpy(vector)}
            return self.acting_fire.value(obs).numpy().astype(np.float64)

    # ------------------------------------------------------------------ collection
    def _collect(self) -> GroupSegment:
        cfg = self.cfg
        n, a = cfg.num_envs, self.n_robots
        t_max = cfg.robots.time_horizon
        m = cfg.robots.network.memory_size
        seg = GroupSegment(t_max, n, a, self.robot_spec.grid_shape, self.robot_spec.vector_dim, m)
        fire_col = a
        strength = cfg.robots.strength
        ended_rows = np.zeros((t_max, n), dtype=bool)
        for t in range(t_max):
            grid, vector = self._robot_obs(self.obs)
            alive = self.infos["needs_action"][:, :a].copy()
            group = self._group_tensors(grid, vector)
            starts = torch.from_numpy(np.repeat(self.starts, a))
            with torch.no_grad():
                if self.memory is not None:
                    seg.h[t] = self.memory.h.reshape(n, a, m).numpy()
                    seg.c[t] = self.memory.c.reshape(n, a, m).numpy()
                    # the state the policy acts from: zeroed where an episode starts
                    keep = (~starts).to(torch.float32).unsqueeze(-1)
                    seg.h[t] *= keep.reshape(n, a, 1).numpy()
                    seg.c[t] *= keep.reshape(n, a, 1).numpy()
                dist, self.memory = self.acting_actor.forward_group(
                    group["grid"], group["vector"], self.memory, starts
                )
                action = dist.sample(self.generator)
                logp = dist.log_prob(action)
                act = HybridAction(action.continuous.reshape(n, a, 2), action.discrete.reshape(n, a, 1))
                present = torch.from_numpy(alive)
                scale = self.acting_actor.action_scale
                value, baseline = self.acting_critic.value_and_baseline(
                    group, robot_action_vector(act, scale), present
                )
            seg.grid[t] = grid
            seg.vector[t] = vector
            seg.alive[t] = alive
            seg.starts[t] = self.starts
            seg.cont[t] = act.continuous.numpy()
            seg.disc[t] = act.discrete.numpy()
            seg.logp[t] = logp.reshape(n, a).numpy()
            seg.value[t] = value.numpy()
            seg.baseline[t] = baseline.numpy()
            target = env_action(act.continuous, scale).numpy()
            actions: dict[str, dict[str, np.ndarray]] = {
                r: {"target": target[:, k], "command": act.discrete[:, k, 0].numpy()}
                for k, r in enumerate(self.robots)
            }
            if self.fire_model is not None:
                actions["fire"] = self._fire_actions()
            obs, rewards, terms, truncs, infos = self.venv.step(actions)
            self.step += n
            self.ep_length += 1
            ended = np.array([e is not None for e in infos["episode"]])
            lost = infos.get("lost")  # envs whose worker died this step (Ray backend)
            lost = lost if lost is not None and lost.any() else None
            reward = rewards[:, :a] * strength
            if cfg.robots.reward_normalization:
                live = alive if lost is None else alive & ~lost[:, None]
                reward = self.robot_scaler.scale(reward.ravel(), live.ravel()).reshape(n, a)
                self.robot_scaler.reset(np.repeat(ended if lost is None else ended | lost, a))
            seg.reward[t] = reward
            self.ep_robot_reward += rewards[:, :a]
            ended_rows[t] = ended
            destroyed = terms[:, :a] & ~ended[:, None]
            seg.cut[t] = destroyed
            if self.fire_model is not None:
                self.ep_fire_reward += rewards[:, fire_col]
                for i in range(n):
                    self.fire_log.reward(i, rewards[i, fire_col])
            for i in np.nonzero(ended)[0]:
                timed_out = bool(truncs[i].any())
                final = infos["final_obs"][i]
                if timed_out:
                    fg, fv = self._robot_obs(
                        {r: {k: v[None] for k, v in final[r].items()} for r in self.robots}
                    )
                    still = alive[i] & ~terms[i, :a]
                    seg.next_value[t, i] = self._group_value(fg, fv, still[None])[0]
                    seg.cut[t, i] = True
                else:
                    seg.done[t, i] = alive[i]
                if self.fire_model is not None:
                    nv = 0.0
                    if timed_out:
                        fo = final["fire"]
                        nv = float(self._fire_value(fo["grid"][None], fo["vector"][None])[0])
                    self.fire_log.close(i, nv, done=not timed_out, cut=timed_out)
                self._record_episode(i, infos["episode"][i])
            if lost is not None:
                self._drop_lost(seg, t, alive, lost, ended_rows)
                ended = ended | lost
            self.obs, self.infos = obs, infos
            self.starts = ended
        # V(s_{t+1}) for steps that did not end their episode: the next row's group value
        grid, vector = self._robot_obs(self.obs)
        bootstrap = self._group_value(grid, vector, self.infos["needs_action"][:, :a])
        following = np.concatenate([seg.value[1:].astype(np.float64), bootstrap[None]], axis=0)
        cont_rows = ~ended_rows
        seg.next_value = np.where(cont_rows[:, :, None], following[:, :, None], seg.next_value)
        seg.rows = t_max
        seg.finish(cfg.robots.gamma, cfg.robots.lambd)
        return seg

    def _drop_lost(
        self, seg: GroupSegment, t: int, alive: np.ndarray, lost: np.ndarray, ended_rows: np.ndarray
    ) -> None:
        """Envs whose worker died at step ``t``: the step's transition never came back, so its row is
        not learned from (marked absent); the episode's last good transition (row ``t - 1``, when in
        this segment and not an episode's end) is cut there, bootstrapped from V(s_t), as at a
        truncation; the fire's open decision is dropped. The loss is counted (``self.lost``)."""
        rows = np.nonzero(lost)[0]
        self.lost["experiences"] += int(alive[rows].sum())
        self.lost["episodes"] += len(rows)
        self.lost["env_steps"] += int(self.ep_length[rows].sum())
        seg.alive[t, rows] = False
        seg.reward[t, rows] = 0.0
        if t > 0:
            going = rows[~ended_rows[t - 1, rows]]
            seg.cut[t - 1, going] = True
        for i in rows:
            self.fire_log.open[i] = None
            self.ep_robot_reward[i] = 0.0
            self.ep_fire_reward[i] = 0.0
            self.ep_length[i] = 0
        self.log(
            f"note: an env worker died at step {self.step:,}: {len(rows)} episode(s) in flight lost "
            f"(envs {rows.tolist()}), restarted on their next seeds"
        )

    def _fire_actions(self) -> dict[str, np.ndarray]:
        assert self.acting_fire is not None
        n = self.cfg.num_envs
        floors = np.zeros(n, dtype=np.int64)
        position = np.zeros((n, 2), dtype=np.float32)
        need = np.nonzero(self.infos["needs_action"][:, self.n_robots])[0]
        if len(need) == 0:
            return {"floor": floors, "position": position}
        fo = self.obs["fire"]
        grid = fo["grid"][need]
        vector = fo["vector"][need]
        value = self._fire_value(grid, vector)
        for j, i in enumerate(need):  # a decision waiting for its reward ends where the next one starts
            self.fire_log.close(int(i), float(value[j]), done=False, cut=False)
        with torch.no_grad():
            dist, _ = self.acting_fire(
                {"grid": torch.from_numpy(grid.astype(np.float32)), "vector": torch.from_numpy(vector)}
            )
            action = dist.sample(self.generator)
            logp = dist.log_prob(action).numpy()
        cont, disc = action.continuous.numpy(), action.discrete.numpy()
        for j, i in enumerate(need):
            self.fire_log.start(int(i), grid[j], vector[j], cont[j], disc[j], float(logp[j]), float(value[j]))
        position[need] = env_action(torch.from_numpy(cont), self.acting_fire.action_scale).numpy()
        floors[need] = disc[:, 0]
        return {"floor": floors, "position": position}

    def _record_episode(self, i: int, episode: dict[str, Any]) -> None:
        e = self._episodes
        e["Environment/Cumulative Reward"].append(float(self.ep_robot_reward[i].mean()))
        e["Environment/Group Cumulative Reward"].append(float(episode.get("group_return", 0.0)))
        e["Environment/Episode Length"].append(float(self.ep_length[i]))
        e["Evacuation/Survival Rate"].append(float(episode["survival_rate"]))
        e["Evacuation/Global Health"].append(float(episode["global_health"]))
        e["Evacuation/Remaining Health"].append(float(episode["remaining_health"]))
        e["Evacuation/Difficulty"].append(float(episode["difficulty"]))
        e["Evacuation/Deaths"].append(float(episode["smoke_deaths"] + episode["fire_deaths"]))
        if self.fire_model is not None:
            e["Fire/Cumulative Reward"].append(float(self.ep_fire_reward[i]))
        self.ep_robot_reward[i] = 0.0
        self.ep_fire_reward[i] = 0.0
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
            desc=f"train {self.run_dir.name}",
            dynamic_ncols=True,
        )
        self._summary_clock = (time.perf_counter(), self.step)
        self._session_start = time.perf_counter()
        self._announce_plan()
        with _stop_signals_raise():
            self._run(bar)

    def _run(self, bar: Any) -> None:
        cfg = self.cfg
        try:
            if self.bc is not None and self.updates == 0 and self.step == 0:
                torch.set_num_threads(cfg.update_threads)
                try:
                    self.bc.warm_start(self.update_generator, self.log)
                finally:
                    torch.set_num_threads(cfg.torch_threads)
                self._sync_acting(force=True)
            while self.step < cfg.max_steps:
                before = self.step
                if not self.buffer.segments:
                    self.buffer_version = self.acting_version
                seg = self._collect()
                self.buffer.add(seg)
                bar.update(min(self.step, cfg.max_steps) - min(before, cfg.max_steps))
                if self.buffer.experiences >= cfg.robots.buffer_size:
                    self._update()
                if self.step >= self.next_summary:
                    self._summarise(bar)
            if self.buffer.segments:  # what is left past max_steps still teaches
                self._update(final=True)
            self._wait_learner()
            self._summarise(bar, final=True)
            self.save_checkpoint()
            self.export()
        except KeyboardInterrupt:
            # Ctrl-C: keep what was learned (an update in flight is finished first); the next run
            # resets every env (a new env epoch)
            self._wait_learner(finish=True)
            self.buffer.clear()
            self.env_epoch += 1
            self.save_checkpoint()
            self.export()
            raise
        finally:
            self._join_learner()  # an error elsewhere: let an update in flight end before closing
            bar.close()
            for w in self._writers.values():
                w.close()
            self.venv.close()

    def _announce_plan(self) -> None:
        """Say when the run is too short for the updates its settings ask for."""
        cfg = self.cfg
        per_step = self.n_robots  # robot experiences per env step, at most
        left = cfg.max_steps - self.step
        if left <= 0:
            return
        if left * per_step < cfg.robots.buffer_size:
            self.log(
                f"note: {left:,} env steps give at most {left * per_step:,} robot experiences, less than one "
                f"buffer (robots.buffer_size {cfg.robots.buffer_size:,}): this run makes one update, at its "
                "end, on what it collected"
            )

    def _update(self, final: bool = False) -> None:
        """The buffer is full (or the run is over): update on it.

        ``sync``: the update runs now, while the envs wait. ``overlapped``: the update before is
        waited for, the rollouts take its weights, and this update starts in the learner thread
        while collection goes on, except an update that ends in a checkpoint or the run (it runs
        now, so that the checkpoint holds one set of weights and ``--resume`` continues exactly)."""
        cfg = self.cfg
        self._wait_learner()
        self._sync_acting()
        updates = self.updates + 1
        boundary = True
        fire_batch = None
        if self.ppo is not None:
            boundary = updates % cfg.adversarial.solver_updates_per_generator_update == 0 or final
            if boundary:
                scaler = self.fire_scaler if cfg.fire.reward_normalization else None
                fire_batch = self.fire_log.batch(cfg.fire.gamma, cfg.fire.lambd, cfg.fire.strength, scaler)
                self.fire_log.clear_closed()
        # the first boundary of a run checkpoints too (env_epoch 0: none taken yet), so even a short
        # run can be continued; against the adversary boundaries are its generator updates
        checkpoint = boundary and not final and (self.step >= self.next_checkpoint or self.env_epoch == 0)
        buffer = RobotBuffer(self.buffer.sequence_length)
        buffer.segments = list(self.buffer.segments)
        self.buffer.clear()
        job = _UpdateJob(
            buffer=buffer,
            step=self.step,
            fire_batch=fire_batch,
            boundary=boundary,
            checkpoint=checkpoint,
            final=final,
            lag=self.updates - self.buffer_version,
            return_scale=self.robot_scaler.std,
        )
        if self.overlapped and not checkpoint and not final:
            self._job = job
            self._learner_error = None
            self._learner = threading.Thread(target=self._learn_in_thread, name="firescape-learner")
            self._learner.start()
            return
        self._learn(job)
        self._finish(job)
        self._sync_acting()

    def _learn(self, job: _UpdateJob) -> None:
        """The update proper: MA-POCA on the robots' buffer (and BC), then PPO on the fire's
        decisions when a generator update is due. Touches only the learner's networks and
        generator."""
        cfg = self.cfg
        threads = cfg.torch_threads if self.overlapped else cfg.update_threads
        if not self.overlapped:  # the thread count is the whole process's: overlapped keeps one
            torch.set_num_threads(threads)
        try:
            # a buffer an older policy collected: clip around the learner's policy (decoupled PPO)
            decoupled = self.overlapped
            job.stats = self.poca.update(job.buffer, job.step, self.update_generator, decoupled)
            if self.bc is not None:
                job.stats.bc_loss, job.stats.bc_strength = self.bc.update(job.step, self.update_generator)
            if job.fire_batch is not None:
                assert self.ppo is not None
                job.fire_stats = self.ppo.update(job.fire_batch, job.step, self.update_generator, decoupled)
        finally:
            if not self.overlapped:
                torch.set_num_threads(cfg.torch_threads)

    def _learn_in_thread(self) -> None:
        assert self._job is not None
        try:
            self._learn(self._job)
        except BaseException as exc:  # noqa: BLE001 - raised again in the main thread
            self._learner_error = exc

    def _join_learner(self) -> None:
        if self._learner is not None:
            self._learner.join()
            self._learner = None

    def _wait_learner(self, finish: bool = True) -> None:
        """Wait for the update in flight (if any), raise its error, and book it (``finish``)."""
        if self._job is None:
            return
        self._join_learner()
        job, self._job = self._job, None
        if self._learner_error is not None:
            error, self._learner_error = self._learner_error, None
            raise error
        if finish:
            self._finish(job)

    def _sync_acting(self, force: bool = False) -> None:
        """The rollouts take the learner's weights (and normalisers) when they are behind (or
        ``force``); in sync mode they are the learner's networks, and only the count moves."""
        if self.overlapped and (force or self.acting_version != self.updates):
            self.acting_actor.load_state_dict(self.actor.state_dict())
            self.acting_critic.load_state_dict(self.critic.state_dict())
            if self.acting_fire is not None and self.fire_model is not None:
                self.acting_fire.load_state_dict(self.fire_model.state_dict())
        self.acting_version = self.updates

    def _finish(self, job: _UpdateJob) -> None:
        """Book a learned update: counters, scalars, the callback, and the checkpoint it ends in."""
        assert job.stats is not None
        self.last_stats = job.stats
        self.updates += 1
        self.last_policy_lag = job.lag
        self.max_policy_lag = max(self.max_policy_lag, job.lag)
        self.lagged_updates += int(job.lag > 0)
        self._write_update_stats("robots", job.stats, job.step, job.return_scale)
        if self.overlapped:
            self._writer("robots").add_scalar("Policy/Lag", job.lag, job.step)
        if job.fire_stats is not None:
            self.last_fire_stats = job.fire_stats
            self.fire_updates += 1
            self._write_update_stats("fire", job.fire_stats, job.step)
        if self.on_update is not None:
            self.on_update(self)
        if job.checkpoint:
            while self.next_checkpoint <= self.step:
                self.next_checkpoint += self.cfg.checkpoint_interval
            self.env_epoch += 1
            self.save_checkpoint()
            self._reset_envs()

    # ------------------------------------------------------------------ logging
    def _writer(self, name: str):
        if name not in self._writers:
            path = self.run_dir / "tensorboard" / (name if name != "robots" else "")
            self._writers[name] = SummaryWriter(str(path), purge_step=self.step or None)
        return self._writers[name]

    def _write_update_stats(
        self, name: str, stats: UpdateStats, step: int, return_scale: float | None = None
    ) -> None:
        """One update's losses, schedules and critic fit, at the step it was made."""
        sw = self._writer(name)
        sw.add_scalar("Losses/Policy Loss", stats.policy_loss, step)
        sw.add_scalar("Losses/Value Loss", stats.value_loss, step)
        if name == "robots":
            sw.add_scalar("Losses/Baseline Loss", stats.baseline_loss, step)
            sw.add_scalar("Policy/Baseline Explained Variance", stats.baseline_explained_variance, step)
            sw.add_scalar("Policy/Return Scale", return_scale, step)
            if self.bc is not None:
                sw.add_scalar("Losses/Pretraining Loss", stats.bc_loss, step)
                sw.add_scalar("Policy/BC Strength", stats.bc_strength, step)
        sw.add_scalar("Policy/Value Explained Variance", stats.value_explained_variance, step)
        sw.add_scalar("Policy/Extrinsic Value Estimate", stats.mean_value, step)
        sw.add_scalar("Policy/Entropy", stats.entropy, step)
        sw.add_scalar("Policy/Learning Rate", stats.learning_rate, step)
        sw.add_scalar("Policy/Beta", stats.beta, step)
        sw.add_scalar("Policy/Epsilon", stats.epsilon, step)

    def _summarise(self, bar: tqdm, final: bool = False) -> None:
        while self.next_summary <= self.step:
            self.next_summary += self.cfg.summary_freq
        now = time.perf_counter()
        t0, s0 = self._summary_clock
        if final and self.step == s0 and not any(self._episodes.values()):
            for w_ in self._writers.values():
                w_.flush()
            return
        sps = (self.step - s0) / max(1e-9, now - t0)
        self._summary_clock = (now, self.step)
        w = self._writer("robots")
        step = self.step
        w.add_scalar("Environment/Steps per Second", sps, step)
        if self.cfg.workers_backend == WorkersBackend.RAY:  # totals since the run began
            w.add_scalar("Environment/Lost Env Steps", self.lost["env_steps"], step)
            w.add_scalar("Environment/Lost Episodes", self.lost["episodes"], step)
        for key, values in self._episodes.items():
            if not values:
                continue
            if key.startswith("Fire/"):
                self._writer("fire").add_scalar("Environment/Cumulative Reward", float(np.mean(values)), step)
            else:
                w.add_scalar(key, float(np.mean(values)), step)
        group = self._episodes.get("Environment/Group Cumulative Reward") or []
        survival = self._episodes.get("Evacuation/Survival Rate") or []
        post = {"sps": f"{sps:,.0f}"}
        if group:
            post["R"] = f"{np.mean(group):,.0f}"
            post["surv"] = f"{100 * np.mean(survival):.1f}%"
        bar.set_postfix(post, refresh=False)
        for w_ in self._writers.values():
            w_.flush()
        self._episodes = defaultdict(list)

    # ------------------------------------------------------------------ persistence
    def checkpoint_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "format": CHECKPOINT_FORMAT,
            "step": self.step,
            "updates": self.updates,
            "fire_updates": self.fire_updates,
            "env_epoch": self.env_epoch,
            "next_checkpoint": self.next_checkpoint,
            "next_summary": self.next_summary,
            "wall_time_s": self.wall_time_s + (time.perf_counter() - self._session_start),
            "generator": self.generator.get_state(),
            "actor": self.actor.state_dict(),
            "critic": self.critic.state_dict(),
            "poca": self.poca.state_dict(),
            "robot_scaler": _scaler_state(self.robot_scaler),
            "fire_scaler": _scaler_state(self.fire_scaler),
            "policy": policy_dict(self.actor, _policy_env(self.cfg), self.step),
        }
        if self.bc is not None:
            out["bc"] = self.bc.state_dict()
        if any(self.lost.values()):  # only a run that lost experience to a dead worker has the entry
            out["lost"] = dict(self.lost)
        if self.fire_model is not None and self.ppo is not None:
            out["fire_model"] = self.fire_model.state_dict()
            out["ppo"] = self.ppo.state_dict()
        if self.overlapped:  # taken between updates: the rollouts act with the weights above
            out["collection"] = self.cfg.collection.value
            out["update_generator"] = self.update_generator.get_state()
            out["max_policy_lag"] = self.max_policy_lag
            out["lagged_updates"] = self.lagged_updates
        return out

    def save_checkpoint(self) -> Path:
        folder = self.run_dir / "checkpoints"
        path = folder / f"step-{self.step}.pt"
        save_torch(self.checkpoint_dict(), path)
        kept = sorted(folder.glob("step-*.pt"), key=_step_of)
        for old in kept[: -self.cfg.keep_checkpoints]:
            old.unlink(missing_ok=True)
        return path

    def load_checkpoint(self, path: Path) -> None:
        try:
            data = torch.load(path, map_location="cpu", weights_only=True)
        except Exception as exc:  # noqa: BLE001 - any failure to read is a damaged checkpoint
            raise RunFolderError(f"{path}: cannot read the checkpoint ({exc})") from None
        if not isinstance(data, dict) or data.get("format") != CHECKPOINT_FORMAT:
            raise RunFolderError(
                f"{path}: not a firescape checkpoint (expected format '{CHECKPOINT_FORMAT}')"
            )
        try:
            self.actor.load_state_dict(data["actor"])
            self.critic.load_state_dict(data["critic"])
            self.poca.load_state_dict(data["poca"])
            for key, scaler in (("robot_scaler", self.robot_scaler), ("fire_scaler", self.fire_scaler)):
                state = dict(data[key])
                state["ret"] = state["ret"].numpy()
                scaler.load_state_dict(state)
            if self.bc is not None:
                self.bc.load_state_dict(data["bc"])
            if self.fire_model is not None and self.ppo is not None:
                self.fire_model.load_state_dict(data["fire_model"])
                self.ppo.load_state_dict(data["ppo"])
            self.generator.set_state(data["generator"])
            if self.overlapped:
                self.update_generator.set_state(data["update_generator"])
                self.max_policy_lag = int(data["max_policy_lag"])
                self.lagged_updates = int(data["lagged_updates"])
            for key in ("step", "updates", "fire_updates", "env_epoch", "next_checkpoint", "next_summary"):
                setattr(self, key, int(data[key]))
            # wall time up to the checkpoint; checkpoints written before it was recorded count 0
            self.wall_time_s = float(data.get("wall_time_s", 0.0))
            self.lost = {key: int(data.get("lost", {}).get(key, 0)) for key in self.lost}
        except (KeyError, RuntimeError, ValueError) as exc:
            raise RunFolderError(f"{path}: checkpoint does not match this run's config ({exc})") from None
        self._sync_acting(force=True)

    def export(self) -> None:
        """Write ``policy.pt`` and, when ONNX export is installed, ``policy.onnx``; against the
        adversary also its co-trained fire agent, ``fire_agent.pt`` (:mod:`firescape.rl.fire_agent`)."""
        path = self.run_dir / "policy.pt"
        save_torch(policy_dict(self.actor, _policy_env(self.cfg), self.step), path)
        with contextlib.suppress(ImportError):  # onnx (the export extra) not installed
            export_onnx(path, self.run_dir / "policy.onnx")
        if self.fire_model is not None:
            fire = fire_agent_dict(
                self.fire_model, fire_env_settings(self.cfg.env), self.step, trained_against=CO_TRAINED
            )
            save_fire_agent(fire, self.run_dir / FIRE_AGENT_FILE)


def _scaler_state(scaler: ReturnScaler) -> dict[str, Any]:
    state = scaler.state_dict()
    state["ret"] = torch.from_numpy(state["ret"])
    return state


def run_report(run_dir: str | Path, interrupted: bool = False) -> str:
    """What a run folder holds now, in a line or two (the final message of ``firescape train``)."""
    run_dir = Path(run_dir)
    ckpt = latest_checkpoint(run_dir)
    policy = run_dir / "policy.pt"
    logs = run_dir / "tensorboard"
    lines = []
    if interrupted:
        if ckpt is not None:
            lines.append(f"interrupted at step {_step_of(ckpt):,}; checkpoint {ckpt}; continue with --resume")
        else:
            lines.append(f"interrupted before any checkpoint was written in {run_dir}; nothing to resume")
    elif policy.is_file():
        lines.append(
            f"trained policy: {policy}"
            + (" (and policy.onnx)" if (run_dir / "policy.onnx").is_file() else "")
        )
    if not interrupted and ckpt is not None:
        lines.append(f"newest checkpoint: {ckpt}")
    lost = _lost_in(ckpt) if ckpt is not None else None
    if lost:
        lines.append(
            f"lost to env workers that died (replaced): {lost['episodes']:,} episodes in flight, "
            f"{lost['env_steps']:,} env steps of them; {lost['experiences']:,} robot experiences of the "
            "steps in flight not learned from"
        )
    if logs.is_dir() and any(logs.rglob("events.out.tfevents.*")):
        lines.append(f"TensorBoard: tensorboard --logdir {logs}")
    if ckpt is not None:
        lag = _policy_lag_line(ckpt)
        if lag:
            lines.append(lag)
    return "\n".join(lines) if lines else f"{run_dir}: no policy, checkpoint or logs were written"


def _lost_in(ckpt: Path) -> dict[str, int] | None:
    """The counts of experience lost with dead env workers that a checkpoint holds (None: nothing lost)."""
    try:
        data = torch.load(ckpt, map_location="cpu", weights_only=True)
    except Exception:  # noqa: BLE001 - a damaged checkpoint says nothing here; resuming reports it
        return None
    lost = data.get("lost") if isinstance(data, dict) else None
    return {key: int(value) for key, value in lost.items()} if isinstance(lost, dict) else None


def _policy_lag_line(ckpt: Path) -> str:
    """What an overlapped run's newest checkpoint says of its policy lag ('' for a sync run)."""
    try:
        data = torch.load(ckpt, map_location="cpu", weights_only=True)
    except Exception:  # noqa: BLE001 - a damaged checkpoint says nothing here
        return ""
    if not isinstance(data, dict) or data.get("collection") != Collection.OVERLAPPED.value:
        return ""
    most, lagged, updates = int(data["max_policy_lag"]), int(data["lagged_updates"]), int(data["updates"])
    return (
        f"collection overlapped: the policy lag was at most {most} update{'' if most == 1 else 's'} "
        f"({lagged} of {updates} updates learned from a buffer the weights before collected; "
        "Policy/Lag in TensorBoard)"
    )


def _step_of(path: Path) -> int:
    try:
        return int(path.stem.split("-", 1)[1])
    except (IndexError, ValueError):
        return -1


def latest_checkpoint(run_dir: Path) -> Path | None:
    ckpts = sorted((Path(run_dir) / "checkpoints").glob("step-*.pt"), key=_step_of)
    return ckpts[-1] if ckpts else None


@contextlib.contextmanager
def _stop_signals_raise() -> Iterator[None]:
    """SIGINT and SIGTERM raise KeyboardInterrupt while training, so Ctrl-C, ``kill -INT``, ``kill``
    or a scheduler's or ``timeout``'s SIGTERM leave a checkpoint, also when the run was started in the
    background by a shell (which starts background jobs with SIGINT ignored). A SIGTERM handler someone
    else installed is kept. Restores the previous handlers afterwards; only in the main thread."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    replaced = []  # (signal, the handler it had)
    if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        replaced.append((signal.SIGINT, signal.signal(signal.SIGINT, signal.default_int_handler)))
    if signal.getsignal(signal.SIGTERM) is signal.SIG_DFL:
        replaced.append((signal.SIGTERM, signal.signal(signal.SIGTERM, _raise_keyboard_interrupt)))
    try:
        yield
    finally:
        for signum, previous in replaced:
            signal.signal(signum, previous)


def _raise_keyboard_interrupt(signum: int, frame: object) -> None:
    raise KeyboardInterrupt(f"signal {signal.Signals(signum).name}")


def train(
    config: str | Path | TrainConfig,
    run_dir: str | Path,
    *,
    seed: int | None = None,
    max_steps: int | None = None,
    num_envs: int | None = None,
    workers: int | None = None,
    summary_freq: int | None = None,
    backend: str | None = None,
    ray_address: str | None = None,
    collection: str | Collection | None = None,
    resume: bool = False,
    force: bool = False,
    progress: bool = True,
    on_update: Callable[[Trainer], None] | None = None,
) -> Path:
    """Train from ``config`` (a YAML path or a :class:`TrainConfig`) into ``run_dir``; returns it.

    ``seed``, ``max_steps``, ``num_envs``, ``workers``, ``summary_freq``, ``backend`` (the env workers'
    ``workers_backend``: "process" or "ray"), ``ray_address`` and ``collection`` ('sync' or
    'overlapped') override the config. An existing run folder needs ``resume`` (continue from its
    newest checkpoint, with its saved config; only ``max_steps``, ``backend`` and ``ray_address`` may
    change: where the workers run changes no result) or ``force`` (start again, deleting it).
    """
    if resume and force:
        raise RunFolderError("choose --resume or --force, not both")
    run_dir = Path(run_dir)
    saved = run_dir / "config.yaml"
    cfg = config if isinstance(config, TrainConfig) else load_train_config(config)
    if run_dir.exists() and any(run_dir.iterdir()):
        if force:
            shutil.rmtree(run_dir)
        elif not resume:
            raise RunFolderError(
                f"{run_dir}: this run folder already exists; "
                "pass --resume to continue it or --force to start over"
            )
    where: dict[str, Any] = {}
    if backend is not None:
        try:
            where["workers_backend"] = WorkersBackend(backend)
        except ValueError:
            allowed = ", ".join(b.value for b in WorkersBackend)
            raise ConfigError(f"backend: expected one of {allowed}, got {backend!r}") from None
    if ray_address is not None:
        where["ray_address"] = ray_address
    elif where.get("workers_backend") == WorkersBackend.PROCESS:
        where["ray_address"] = None  # back on this machine's processes: no cluster
    if resume and saved.is_file():
        cfg = load_train_config(saved)
        if max_steps is not None:
            cfg = cfg.replace(max_steps=int(max_steps))
        if where:
            cfg = cfg.replace(**where)
    else:
        changes: dict[str, Any] = {}
        for key, value in (
            ("seed", seed),
            ("max_steps", max_steps),
            ("num_envs", num_envs),
            ("workers", workers),
            ("summary_freq", summary_freq),
        ):
            if value is not None:
                changes[key] = int(value)
        if collection is not None:
            try:
                changes["collection"] = Collection(collection)
            except ValueError:
                allowed = ", ".join(repr(c.value) for c in Collection)
                raise ConfigError(f"collection: expected one of {allowed}, got {collection!r}") from None
        if changes or where:
            if "num_envs" in changes and "workers" not in changes:
                changes["workers"] = min(cfg.workers, changes["num_envs"])
            cfg = cfg.replace(**changes, **where)
    run_dir.mkdir(parents=True, exist_ok=True)
    write_text_atomic(saved, yaml.safe_dump(cfg.to_dict(), sort_keys=False))
    trainer = Trainer(cfg, run_dir, progress=progress, on_update=on_update)
    ckpt = latest_checkpoint(run_dir) if resume else None
    if ckpt is not None:
        trainer.load_checkpoint(ckpt)
        if trainer.step >= cfg.max_steps and (run_dir / "policy.pt").is_file():
            trainer.venv.close()
            return run_dir
    trainer.run()
    return run_dir
