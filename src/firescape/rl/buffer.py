"""Experience storage shared by the trainers: the robots' group rollouts and the adversary's decisions.

Robots (MA-POCA): a :class:`GroupSegment` is ``T`` consecutive env steps of ``N`` envs, each row
holding every robot of the group (``A`` of them, absent ones masked). All robots see the same three
floor grids, so the grid is stored once per env and step, as ``uint8`` (its cells are 0 or 1). The
segment computes each robot's TD(lambda) return from the group value (the value of the step that
followed, or, for a robot destroyed while others go on, the remaining group's value: posthumous
credit) and its advantage ``return - baseline``. Segments are cut into sequences of
``sequence_length`` steps for the memory (:class:`SequenceBatch`), whose first memory state is the
one the policy had when it acted.

Adversary (PPO): :class:`DecisionLog` keeps, per env, the fire agent's decisions in order; one
decision's reward is everything the env delivered up to the next one. GAE runs over each env's
decisions.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import torch

from firescape.rl.returns import ReturnScaler, gae, lambda_returns

__all__ = ["GroupSegment", "SequenceBatch", "RobotBuffer", "DecisionLog", "FireBatch"]


class GroupSegment:
    """``T`` steps x ``N`` envs x ``A`` robots of experience, filled row by row."""

    def __init__(self, t: int, n: int, a: int, grid_shape: tuple, vector_dim: int, memory: int) -> None:
        self.t, self.n, self.a = t, n, a
        self.rows = 0
        self.grid = np.zeros((t, n, *grid_shape), dtype=np.uint8)
        self.vector = np.zeros((t, n, a, vector_dim), dtype=np.float32)
        self.alive = np.zeros((t, n, a), dtype=bool)
        self.starts = np.zeros((t, n), dtype=bool)
        self.cont = np.zeros((t, n, a, 2), dtype=np.float32)
        self.disc = np.zeros((t, n, a, 1), dtype=np.int64)
        self.logp = np.zeros((t, n, a), dtype=np.float32)
        self.value = np.zeros((t, n), dtype=np.float32)
        self.baseline = np.zeros((t, n, a), dtype=np.float32)
        self.reward = np.zeros((t, n, a), dtype=np.float64)
        self.next_value = np.zeros((t, n, a), dtype=np.float64)
        self.done = np.zeros((t, n, a), dtype=bool)
        self.cut = np.zeros((t, n, a), dtype=bool)
        self.memory = memory
        self.h = np.zeros((t, n, a, memory), dtype=np.float32)
        self.c = np.zeros((t, n, a, memory), dtype=np.float32)
        self.returns: np.ndarray | None = None
        self.advantages: np.ndarray | None = None

    @property
    def experiences(self) -> int:
        return int(self.alive[: self.rows].sum())

    def finish(self, gamma: float, lambd: float) -> None:
        """Compute returns and advantages (rows must all be filled)."""
        if self.rows != self.t:
            raise RuntimeError(f"segment has {self.rows} of {self.t} rows")
        cut = self.cut | ~self.alive
        reward = np.where(self.alive, self.reward, 0.0)
        shape = (self.t, self.n * self.a)
        ret = lambda_returns(
            reward.reshape(shape),
            self.next_value.reshape(shape),
            self.done.reshape(shape),
            gamma,
            lambd,
            truncated=cut.reshape(shape),
        ).reshape(self.t, self.n, self.a)
        self.returns = np.where(self.alive, ret, 0.0).astype(np.float32)
        self.advantages = np.where(self.alive, ret - self.baseline, 0.0).astype(np.float32)


@dataclass
class SequenceBatch:
    """Time-major sequences: every tensor is ``(L, B, ...)``; ``h0``/``c0`` are ``(B, A, M)``."""

    grid: torch.Tensor
    vector: torch.Tensor
    alive: torch.Tensor
    starts: torch.Tensor
    cont: torch.Tensor
    disc: torch.Tensor
    logp: torch.Tensor
    value: torch.Tensor
    baseline: torch.Tensor
    returns: torch.Tensor
    advantages: torch.Tensor
    h0: torch.Tensor
    c0: torch.Tensor
    prox_logp: torch.Tensor | None = None  # the learner's log-probs at the update's start (decoupled)


_SEQ_FIELDS = ("grid", "vector", "alive", "starts", "cont", "disc", "logp", "value", "baseline")


class RobotBuffer:
    """Finished :class:`GroupSegment`s until ``buffer_size`` robot experiences are in."""

    def __init__(self, sequence_length: int) -> None:
        self.sequence_length = sequence_length
        self.segments: list[GroupSegment] = []

    @property
    def experiences(self) -> int:
        return sum(s.experiences for s in self.segments)

    def add(self, segment: GroupSegment) -> None:
        if segment.returns is None:
            raise RuntimeError("finish() the segment before adding it")
        if segment.t % self.sequence_length:
            raise ValueError(f"time horizon {segment.t} is not a multiple of the sequence length")
        self.segments.append(segment)

    def clear(self) -> None:
        self.segments = []

    def columns(self) -> dict[str, np.ndarray]:
        """Every segment cut into sequences: arrays ``(L, C, ...)`` with C = number of sequences."""
        seq = self.sequence_length
        out: dict[str, list[np.ndarray]] = {
            k: [] for k in (*_SEQ_FIELDS, "returns", "advantages", "h0", "c0")
        }
        for s in self.segments:
            k = s.t // seq
            for name in (*_SEQ_FIELDS, "returns", "advantages"):
                arr = getattr(s, name)
                arr = arr.reshape(k, seq, *arr.shape[1:])  # (k, L, N, ...)
                arr = np.moveaxis(arr, 0, 1)  # (L, k, N, ...)
                out[name].append(arr.reshape(seq, k * s.n, *arr.shape[3:]))
            for name, src in (("h0", s.h), ("c0", s.c)):
                first = src[::seq]  # (k, N, A, M)
                out[name].append(first.reshape(k * s.n, *first.shape[2:]))
        joined = {}
        for name, parts in out.items():
            joined[name] = np.concatenate(parts, axis=0 if name in ("h0", "c0") else 1)
        return joined

    @staticmethod
    def minibatches(
        columns: dict[str, np.ndarray], sequences_per_batch: int, generator: torch.Generator
    ) -> list[SequenceBatch]:
        """The columns shuffled (with ``generator``) into batches of ``sequences_per_batch`` sequences."""
        total = columns["alive"].shape[1]
        order = torch.randperm(total, generator=generator).numpy()
        return [
            RobotBuffer.batch(columns, order[start : start + sequences_per_batch])
            for start in range(0, total, sequences_per_batch)
        ]

    @staticmethod
    def batch(columns: dict[str, np.ndarray], idx: np.ndarray) -> SequenceBatch:
        """The sequences ``idx`` of the columns as tensors."""
        parts: dict[str, Any] = {}
        for name, arr in columns.items():
            picked = arr[idx] if name in ("h0", "c0") else arr[:, idx]
            t = torch.from_numpy(np.ascontiguousarray(picked))
            if name == "grid":
                t = t.to(torch.float32)
            parts[name] = t
        return SequenceBatch(**parts)


@dataclass
class _Decision:
    grid: np.ndarray
    vector: np.ndarray
    cont: np.ndarray
    disc: np.ndarray
    logp: float
    value: float
    reward: float = 0.0
    next_value: float = 0.0
    done: bool = False
    cut: bool = False


@dataclass
class FireBatch:
    grid: torch.Tensor
    vector: torch.Tensor
    cont: torch.Tensor
    disc: torch.Tensor
    logp: torch.Tensor
    value: torch.Tensor
    returns: torch.Tensor
    advantages: torch.Tensor


@dataclass
class DecisionLog:
    """The adversary's decisions per env: ``open`` ones wait for their reward, ``closed`` are done."""

    n_envs: int
    open: list[_Decision | None] = field(default_factory=list)
    closed: list[list[_Decision]] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.open = [None] * self.n_envs
        self.closed = [[] for _ in range(self.n_envs)]

    @property
    def decisions(self) -> int:
        return sum(len(c) for c in self.closed)

    def start(self, env: int, grid, vector, cont, disc, logp: float, value: float) -> None:
        if self.open[env] is not None:
            raise RuntimeError(f"env {env}: a fire decision is still open")
        self.open[env] = _Decision(
            grid.astype(np.uint8), vector.copy(), cont.copy(), disc.copy(), logp, value
        )

    def reward(self, env: int, reward: float) -> None:
        if self.open[env] is not None:
            self.open[env].reward += float(reward)

    def close(self, env: int, next_value: float, done: bool, cut: bool) -> None:
        d = self.open[env]
        if d is None:
            return
        d.next_value, d.done, d.cut = float(next_value), bool(done), bool(cut)
        self.closed[env].append(d)
        self.open[env] = None

    def clear_closed(self) -> None:
        self.closed = [[] for _ in range(self.n_envs)]

    def batch(
        self, gamma: float, lambd: float, strength: float, scaler: ReturnScaler | None = None
    ) -> FireBatch | None:
        """Every closed decision with its GAE advantage and return (None when there are none).

        With ``scaler``, each env's discounted return runs on over its decisions (zeroed after a
        terminal one), is merged into the scaler, and the rewards are divided by its std."""
        rows: list[_Decision] = []
        advs: list[np.ndarray] = []
        scaled: dict[int, np.ndarray] = {}
        if scaler is not None:
            seen = []
            for env, seq in enumerate(self.closed):
                for d in seq:
                    scaler.ret[env] = gamma * scaler.ret[env] + d.reward * strength
                    seen.append(scaler.ret[env])
                    if d.done:
                        scaler.ret[env] = 0.0
            scaler.update(np.array(seen))
            for env, seq in enumerate(self.closed):
                scaled[env] = np.array([d.reward for d in seq]) * strength / scaler.std
        for env, seq in enumerate(self.closed):
            if not seq:
                continue
            r = scaled[env] if scaler is not None else np.array([d.reward for d in seq]) * strength
            v = np.array([d.value for d in seq])
            nv = np.array([d.next_value for d in seq])
            done = np.array([d.done for d in seq])
            cut = np.array([d.cut for d in seq])
            cut[-1] = True
            advs.append(gae(r, v, nv, done, gamma, lambd, truncated=cut))
            rows.extend(seq)
        if not rows:
            return None
        adv = np.concatenate(advs)
        value = np.array([d.value for d in rows])
        return FireBatch(
            grid=torch.from_numpy(np.stack([d.grid for d in rows])).to(torch.float32),
            vector=torch.from_numpy(np.stack([d.vector for d in rows])),
            cont=torch.from_numpy(np.stack([d.cont for d in rows])),
            disc=torch.from_numpy(np.stack([d.disc for d in rows])),
            logp=torch.tensor([d.logp for d in rows], dtype=torch.float32),
            value=torch.from_numpy(value.astype(np.float32)),
            returns=torch.from_numpy((adv + value).astype(np.float32)),
            advantages=torch.from_numpy(adv.astype(np.float32)),
        )
