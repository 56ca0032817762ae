"""Demonstrations for behavioural cloning (ML-Agents' ``behavioral_cloning``): recorded from
scripted robots (by default the planner's) through the learning env, so that the clone sees exactly
what a trained policy sees.

:func:`record_demos` (``firescape record-demos``) plays ``episodes`` episodes of
:class:`~firescape.env.firescape_env.FirescapeEnv` with the teacher's robots deciding at the env's
decision points (``act_every_ticks=1``: the teacher acts whenever the env asks), and writes one
``.npz`` file (atomically; read back with ``allow_pickle=False``):

==============  ===============================================================================
``grid``        (S, F, C, G, G) uint8: the robots' shared grids at each decision step
``vector``      (S, A, D) float32: each robot's vector observation
``alive``       (S, A) bool: the robots that acted at that step
``target``      (S, A, 2) float32: the teacher's target in env space ([-1, 1] over the floor)
``command``     (S, A) int64: the teacher's command
``starts``      (S,) bool: the first step of an episode
``meta``        a JSON string: format, env settings, episodes, seeds, the teacher's survival
==============  ===============================================================================

:class:`BehavioralCloning` is the BC step the trainer runs after every MA-POCA update, as ML-Agents
does: ``strength x (MSE(sampled unscaled target, demo target x action scale) + cross-entropy of the
demo command)`` over ``samples_per_update`` demonstration steps, the strength falling linearly to 0
over ``steps`` env steps; optionally (``warm_start_epochs``, ours) epochs of pure cloning before the
first rollout.
"""

from __future__ import annotations

import io
import json
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from firescape._atomic import write_bytes_atomic
from firescape.env import episode_metrics
from firescape.env.config import EnvConfig
from firescape.env.firescape_env import FirescapeEnv
from firescape.rl.config import TrainerSettings
from firescape.rl.models import RobotActor
from firescape.rl.policy_runtime import PolicyActor, load_learned
from firescape.rl.ppo_loss import LinearSchedule, masked_mean
from firescape.seeds import training_seed
from firescape.sim.config import ConfigError
from firescape.strategies import PaperGreedyStrategy, PlannerSettings, PlannerStrategy, paper_greedy_settings
from firescape.strategies.lookahead import LookaheadSettings, LookaheadStrategy

__all__ = ["DEMO_FORMAT", "DemoError", "Demos", "record_demos", "load_demos", "BehavioralCloning"]

DEMO_FORMAT = "firescape-demos v1"
TEACHERS = ("planner", "greedy", "lookahead")  # who may label the steps (record_demos' teacher)
_ARRAYS = ("grid", "vector", "alive", "target", "command", "starts")


class DemoError(ValueError):
    """A demonstrations file that cannot be used; the message names the file."""


@dataclass
class Demos:
    """Demonstration steps (see the module docstring) and their metadata."""

    grid: np.ndarray
    vector: np.ndarray
    alive: np.ndarray
    target: np.ndarray
    command: np.ndarray
    starts: np.ndarray
    meta: dict[str, Any]

    @property
    def steps(self) -> int:
        return int(self.grid.shape[0])

    def save(self, path: str | Path) -> Path:
        """Write the ``.npz`` atomically."""
        buf = io.BytesIO()
        arrays = {k: getattr(self, k) for k in _ARRAYS}
        np.savez_compressed(buf, meta=np.array(json.dumps(self.meta, sort_keys=True)), **arrays)
        out = Path(path)
        out.parent.mkdir(parents=True, exist_ok=True)
        write_bytes_atomic(out, buf.getvalue())
        return out


def load_demos(path: str | Path) -> Demos:
    """Read a demonstrations file (``allow_pickle=False``); errors name the file."""
    file = Path(path)
    if not file.is_file():
        raise DemoError(f"{file}: no such demonstrations file (record one with 'firescape record-demos')")
    try:
        with np.load(file, allow_pickle=False) as data:
            missing = [k for k in (*_ARRAYS, "meta") if k not in data.files]
            if missing:
                raise DemoError(f"{file}: not a firescape demonstrations file (missing {', '.join(missing)})")
            meta = json.loads(str(data["meta"]))
            arrays = {k: data[k] for k in _ARRAYS}
    except DemoError:
        raise
    except Exception as exc:  # noqa: BLE001 - any failure to read is a bad file
        raise DemoError(f"{file}: cannot read the demonstrations ({exc})") from None
    if meta.get("format") != DEMO_FORMAT:
        raise DemoError(f"{file}: expected format '{DEMO_FORMAT}', got {meta.get('format')!r}")
    s = arrays["grid"].shape[0]
    if any(arrays[k].shape[0] != s for k in _ARRAYS) or arrays["vector"].ndim != 3:
        raise DemoError(f"{file}: its arrays do not have one row per step")
    return Demos(**arrays, meta=meta)


def _robot_obs(obs: dict, robots: list[str]) -> tuple[np.ndarray, np.ndarray]:
    """The group's grid (what every robot sees, as the trainer builds it) and per-robot vectors
    (zeros for a robot no longer in the episode)."""
    present = [r for r in robots if r in obs]
    grid = np.max(np.stack([obs[r]["grid"] for r in present]), axis=0)
    dim = obs[present[0]]["vector"].shape
    vector = np.stack([obs[r]["vector"] if r in obs else np.zeros(dim, np.float32) for r in robots])
    return grid, vector


def record_demos(
    episodes: int,
    out: str | Path,
    *,
    env: dict[str, Any] | None = None,
    seed: int = 0,
    progress: Callable[[int], None] | None = None,
    driver: str | Path | None = None,
    merge: str | Path | None = None,
    teacher: str = "planner",
) -> tuple[Demos, float]:
    """Record ``episodes`` teacher episodes (training seeds ``10^9 + seed``, ``10^9 + seed + 1``, ...,
    :data:`firescape.seeds.TRAINING_SEEDS`: demonstrations are training data) through the env built
    from ``env`` (``firescape.parallel_env`` keywords; ``training`` defaults to True, as in training)
    and write them to ``out``; returns the demonstrations and the wall time in seconds.

    With ``driver`` (a learned policy: policy.pt, checkpoint or run folder) that policy moves the
    robots, its actions sampled and seeded by the episode's seed, while every step is labelled with
    what the teacher would do there (DAgger's aggregation step, ours): the clone then learns to recover
    from the states its own mistakes lead to. ``merge`` prepends the steps of an earlier
    demonstrations file recorded on the same env. ``teacher`` is who labels (and, without a driver,
    moves) the robots: ``planner`` (:mod:`firescape.strategies.planner`), ``greedy`` (the paper's,
    :mod:`firescape.strategies.greedy`) or ``lookahead`` (the planner with decision-time rollouts on
    three sampled futures, :mod:`firescape.strategies.lookahead`; about 100x slower to record)."""
    first_seed = training_seed(seed)
    training_seed(seed + episodes - 1)  # the last one is in range too
    if teacher not in TEACHERS:
        raise ConfigError(f"record-demos: unknown teacher '{teacher}': expected {', '.join(TEACHERS)}")
    kwargs = {"training": True, **(env or {})}
    config = EnvConfig.from_kwargs(**kwargs)
    if config.fire.value == "adversary":
        raise ConfigError("record-demos: fire 'adversary' needs a trained fire agent; use random or a level")
    t0 = time.perf_counter()
    env_meta = {k: (v.value if hasattr(v, "value") else v) for k, v in kwargs.items()}
    earlier = load_demos(merge) if merge is not None else None
    if earlier is not None:
        theirs = earlier.meta.get("env") or {}
        if theirs != env_meta:
            keys = sorted(k for k in {*theirs, *env_meta} if theirs.get(k) != env_meta.get(k))
            raise DemoError(
                f"{merge}: recorded on another env (it differs in {', '.join(keys)}): merge only "
                "demonstrations of the same training env"
            )
    e = FirescapeEnv(config)
    robots = list(e.robot_agents)
    drive = _Driver(driver, e) if driver is not None else None
    w, d = e.sim.building.width_m, e.sim.building.depth_m
    rows: dict[str, list[np.ndarray]] = {k: [] for k in _ARRAYS}
    survival = []
    for k in range(episodes):
        obs, infos = e.reset(seed=first_seed + k)
        if teacher == "lookahead":
            labeller = LookaheadStrategy(
                LookaheadSettings(futures=3),
                planner=PlannerSettings(act_every_ticks=1),
                rollout_planner=PlannerSettings(),
            )
        elif teacher == "greedy":
            labeller = PaperGreedyStrategy(paper_greedy_settings(act_every_ticks=1))
        else:
            labeller = PlannerStrategy(PlannerSettings(act_every_ticks=1))
        labeller.reset(e.sim)
        first = True
        episode = None
        if drive is not None:
            drive.reset(first_seed + k)
        while e.agents:
            labeller.act(e.sim)
            sim = e.sim
            grid, vector = _robot_obs(obs, robots)
            alive = np.array([r in e.agents for r in robots])
            xy = np.asarray(sim.robot_target, dtype=np.float64)
            target = np.stack([2.0 * xy[:, 0] / w - 1.0, 2.0 * xy[:, 1] / d - 1.0], axis=1)
            target = np.clip(target, -1.0, 1.0).astype(np.float32)
            command = np.asarray(sim.robot_command, dtype=np.int64)
            rows["grid"].append(grid.astype(np.uint8))
            rows["vector"].append(vector.astype(np.float32))
            rows["alive"].append(alive)
            rows["target"].append(target)
            rows["command"].append(command)
            rows["starts"].append(np.array(first))
            first = False
            if drive is not None:
                actions = drive.act(obs)
            else:
                actions = {
                    r: {"target": target[i], "command": int(command[i])}
                    for i, r in enumerate(robots)
                    if r in e.agents
                }
            obs, _, _, _, infos = e.step(actions)
            ended = (episode_metrics(i) for i in infos.values())
            episode = next((m for m in ended if m is not None), episode)
        survival.append(float(episode["survival_rate"]) if episode else float("nan"))
        if progress is not None:
            progress(k + 1)
    arrays = {k: np.stack(v) for k, v in rows.items()}
    part = {
        "episodes": int(episodes),
        "seeds": [first_seed, first_seed + episodes - 1],
        "survival": float(np.nanmean(survival)) if survival else float("nan"),
        "driver": str(driver) if driver is not None else teacher,
        "teacher": teacher,
    }
    parts = [part]
    if earlier is not None:
        shapes = {k: (getattr(earlier, k).shape[1:], arrays[k].shape[1:]) for k in _ARRAYS}
        bad = [k for k, (a, b) in shapes.items() if a != b]
        if bad:
            raise DemoError(f"{merge}: its {', '.join(bad)} rows have other shapes than this env's")
        arrays = {k: np.concatenate([getattr(earlier, k), arrays[k]]) for k in _ARRAYS}
        parts = [*earlier.meta.get("parts", [_legacy_part(earlier.meta)]), part]
    meta = {
        "format": DEMO_FORMAT,
        "env": env_meta,
        "episodes": int(sum(p["episodes"] for p in parts)),
        "seeds": [first_seed, first_seed + episodes - 1] if earlier is None else earlier.meta["seeds"],
        "teacher_survival": _teacher_survival(parts),
        "strategy": f"{teacher} (at the env's decision points)",
        "parts": parts,
    }
    demos = Demos(**arrays, meta=meta)
    demos.save(out)
    return demos, time.perf_counter() - t0


def _legacy_part(meta: dict[str, Any]) -> dict[str, Any]:
    """The ``parts`` entry of a file recorded before files could be merged."""
    return {
        "episodes": int(meta.get("episodes", 0)),
        "seeds": meta.get("seeds"),
        "survival": meta.get("greedy_survival"),
        "driver": "planner",  # what was called greedy then
    }


def _teacher_survival(parts: list[dict[str, Any]]) -> float:
    """Survival over the episodes a teacher itself drove, no learned driver (NaN if none)."""
    own = [p for p in parts if p["driver"] in TEACHERS and p["episodes"]]
    if not own:
        return float("nan")
    return float(sum(p["survival"] * p["episodes"] for p in own) / sum(p["episodes"] for p in own))


class _Driver:
    """A learned policy moving the robots of a recording env (sampled, as at inference)."""

    def __init__(self, path: str | Path, env: Any) -> None:
        policy = load_learned(path)
        space = env.observation_space(env.robot_agents[0])
        grid, vector = tuple(space["grid"].shape), int(space["vector"].shape[0])
        if grid != tuple(policy.grid_shape) or vector != policy.vector_dim:
            raise DemoError(
                f"{path}: the policy sees grids {tuple(policy.grid_shape)} and vectors "
                f"({policy.vector_dim},) but the recording env gives {grid} and ({vector},)"
            )
        self.env = env
        self.actor = PolicyActor(policy, name=str(path))

    def reset(self, seed: int) -> None:
        self.actor.reset(self.env.robot_agents, seed)

    def act(self, obs: dict[str, Any]) -> dict[str, Any]:
        with self.actor.policy.session():
            return self.actor.act(obs, [a for a in self.env.agents if a in obs])


class BehavioralCloning:
    """ML-Agents' BC module on :class:`Demos` for the robots' actor (see the module docstring)."""

    def __init__(
        self,
        actor: RobotActor,
        settings: TrainerSettings,
        max_steps: int,
        normalizers: list[Any] | None = None,
    ) -> None:
        bc = settings.behavioral_cloning
        if bc is None:
            raise ValueError("BehavioralCloning needs robots.behavioral_cloning settings")
        self.actor = actor
        self.settings = bc
        self.normalizers = normalizers or []
        self.sequence_length = settings.network.sequence_length
        self.num_epoch = settings.num_epoch
        self.max_grad_norm = settings.max_grad_norm
        self.learning_rate = settings.learning_rate
        self.demos = load_demos(bc.demo_path)
        self._check(self.demos, bc.demo_path)
        self._sequences = self._cut(self.demos.starts, self.sequence_length)
        self.optimizer = torch.optim.Adam(actor.parameters(), lr=settings.learning_rate)
        floor = settings.learning_rate * settings.learning_rate_floor
        self.lr = LinearSchedule(settings.learning_rate, floor, max_steps)
        if bc.steps > 0:
            self.strength = LinearSchedule(bc.strength, 0.0, bc.steps)
        else:
            self.strength = LinearSchedule(bc.strength, bc.strength, 1)

    def _check(self, demos: Demos, path: str) -> None:
        spec = self.actor.spec
        grid, vector = tuple(demos.grid.shape[1:]), demos.vector.shape[1:]
        if grid != tuple(spec.grid_shape) or vector[1] != spec.vector_dim:
            raise DemoError(
                f"{path}: the demonstrations hold grids {grid} and vectors ({vector[1]},) but the policy "
                f"sees {tuple(spec.grid_shape)} and ({spec.vector_dim},): record them on the training env"
            )

    @staticmethod
    def _cut(starts: np.ndarray, length: int) -> np.ndarray:
        """Index windows (C, L) of ``length`` steps that never cross an episode start; -1 pads."""
        bounds = [*np.nonzero(starts)[0].tolist(), len(starts)]
        if not bounds or bounds[0] != 0:
            bounds = [0, *bounds]
        windows = []
        for a, b in zip(bounds[:-1], bounds[1:], strict=True):
            for s in range(a, b, length):
                idx = np.arange(s, s + length)
                idx[idx >= b] = -1
                windows.append(idx)
        return np.array(windows, dtype=np.int64).reshape(-1, length)

    def _batch(self, windows: np.ndarray) -> dict[str, torch.Tensor]:
        d = self.demos
        idx = windows.T  # (L, B)
        valid = idx >= 0
        safe = np.where(valid, idx, 0)
        alive = d.alive[safe] & valid[..., None]
        starts = np.zeros(idx.shape, dtype=bool)
        starts[0] = True
        return {
            "grid": torch.from_numpy(d.grid[safe]).to(torch.float32),
            "vector": torch.from_numpy(np.ascontiguousarray(d.vector[safe])),
            "alive": torch.from_numpy(alive),
            "target": torch.from_numpy(np.ascontiguousarray(d.target[safe])),
            "command": torch.from_numpy(np.ascontiguousarray(d.command[safe])),
            "starts": torch.from_numpy(starts),
        }

    def loss(self, batch: dict[str, torch.Tensor], generator: torch.Generator) -> torch.Tensor:
        """ML-Agents' BC loss: MSE of the reparameterised unscaled sample to the demo target (scaled
        into the same units) plus the command's cross-entropy, over the live robots."""
        seq, b, a = batch["alive"].shape
        starts = batch["starts"].unsqueeze(-1).expand(seq, b, a).reshape(seq, b * a)
        state = None
        if self.actor.policy.memory is not None:
            state = self.actor.initial_state(b * a)
        dist, _ = self.actor.forward_group(batch["grid"], batch["vector"], state, starts)
        noise = torch.randn(dist.mean.shape, generator=generator)
        sample = dist.mean + dist.std * noise
        target = batch["target"].reshape(seq, b * a, 2) * self.actor.action_scale
        mse = ((sample - target) ** 2).mean(dim=-1)
        command = batch["command"].reshape(seq, b * a, 1)
        logp = dist.logits[0].gather(-1, command).squeeze(-1)
        mask = batch["alive"].reshape(seq, b * a)
        return masked_mean(mse, mask) + masked_mean(-logp, mask)

    def _epochs(
        self, windows: np.ndarray, epochs: int, weight: float, lr: float, gen: torch.Generator
    ) -> float:
        for group in self.optimizer.param_groups:
            group["lr"] = lr
        per_batch = max(1, self.settings.batch_size // self.sequence_length)
        total, count = 0.0, 0
        for _ in range(epochs):
            order = torch.randperm(len(windows), generator=gen).numpy()
            for s in range(0, len(order), per_batch):
                loss = self.loss(self._batch(windows[order[s : s + per_batch]]), gen)
                self.optimizer.zero_grad(set_to_none=True)
                (weight * loss).backward()
                torch.nn.utils.clip_grad_norm_(self.actor.parameters(), self.max_grad_norm)
                self.optimizer.step()
                total += float(loss.detach())
                count += 1
        return total / max(1, count)

    def warm_start(self, generator: torch.Generator, log: Callable[[str], None]) -> None:
        """Before the first rollout: the vector normalisers see the demonstrations, then
        ``warm_start_epochs`` epochs of pure cloning over every demonstration."""
        data = torch.from_numpy(self.demos.vector[self.demos.alive])
        for norm in [self.actor.policy.encoder.normalizer, *self.normalizers]:
            if norm is not None:
                norm.update(data)
        epochs = self.settings.warm_start_epochs
        if epochs <= 0:
            return
        t0 = time.perf_counter()
        loss = self._epochs(self._sequences, epochs, 1.0, self.learning_rate, generator)
        log(
            f"behavioral cloning warm start: {epochs} epochs over {self.demos.steps:,} demonstration steps, "
            f"loss {loss:.3f}, {time.perf_counter() - t0:.0f} s"
        )

    def update(self, step: int, generator: torch.Generator) -> tuple[float, float]:
        """One BC step after a policy update; returns (mean loss, strength used)."""
        strength = float(self.strength(step))
        if strength <= 0.0:
            return float("nan"), 0.0
        windows = self._sequences
        n = self.settings.samples_per_update // self.sequence_length
        if 0 < n < len(windows):
            pick = torch.randperm(len(windows), generator=generator)[:n].numpy()
            windows = windows[np.sort(pick)]
        loss = self._epochs(windows, self.num_epoch, strength, self.lr(step), generator)
        return loss, strength

    def state_dict(self) -> dict:
        return {"optimizer": self.optimizer.state_dict()}

    def load_state_dict(self, state: dict) -> None:
        self.optimizer.load_state_dict(state["optimizer"])
