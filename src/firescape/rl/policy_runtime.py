"""Running a policy file: load it (a ``.pt`` policy file, checkpoint or run folder, or an ``.onnx``
export), step its actor (the deterministic step shared by torch inference and the ONNX export), and
sample its actions.

A loaded policy (:func:`load_learned`) is called with batched observations and LSTM states and
returns the target, the command logits, the new states and the unscaled Gaussian. :class:`PolicyActor`
plays it for a set of robots through an episode: each robot's LSTM state and the episode's action
noise, seeded by the episode's seed. As ML-Agents does at inference, the actions are *sampled* by
default: the target from the Gaussian (``clamp(mean + std * noise, -s, s) / s``), the command from
its categorical; ``deterministic`` plays the mean and the most likely command instead. Torch
inference runs on one thread inside ``session()``, onnxruntime with one thread, so a row does not
depend on where it was computed.

The learned strategies (:mod:`firescape.policies.learned`) and the trainer's tools (the ONNX export,
the demonstrations' driver) both run policies through this module.
"""

from __future__ import annotations

import contextlib
import json
import os
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from firescape.rl.policy_io import PolicyFileError, load_policy

ONNX_FORMAT = "firescape-onnx v1"
DETERMINISTIC_SUFFIX = ":deterministic"
_SAMPLE_SEED = 0x5EED  # mixed with the episode's seed for the action noise

__all__ = [
    "DETERMINISTIC_SUFFIX",
    "LearnedStrategyError",
    "ONNX_FORMAT",
    "OnnxActor",
    "PolicyActor",
    "TorchActor",
    "actor_step_module",
    "load_learned",
    "load_torch_policy",
]


class LearnedStrategyError(ValueError):
    """A learned strategy that cannot be used as asked; the message names the policy file."""


def actor_step_module(actor: Any):
    """An ``nn.Module`` ``(grid, vector[, h, c]) -> (target, command_logits[, h_out, c_out], mean,
    log_std)``: the actor's step (target = the Gaussian mean in env space, ``clamp(mean, -s, s) / s``;
    the raw command logits; the unscaled Gaussian mean and log-std, from which a sampled target is
    drawn)."""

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


class TorchActor:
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
        inputs = [torch.from_numpy(grid), torch.from_numpy(vector)]
        if self.memory_size:
            inputs += [torch.from_numpy(h), torch.from_numpy(c)]
        return _unpack([o.numpy() for o in self.step_module(*inputs)], self.memory_size)


class OnnxActor:
    """Runs an exported ``.onnx`` policy with onnxruntime (one thread); settings from its metadata."""

    def __init__(self, path: Path) -> None:
        try:
            import onnxruntime as ort  # an optional extra (firescape[export]), needed only for .onnx files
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


def load_learned(path: str | os.PathLike[str]) -> TorchActor | OnnxActor:
    """The policy at ``path`` (policy.pt, checkpoint, run folder or .onnx), ready to step."""
    file = Path(path)
    if file.suffix.lower() == ".onnx" and file.is_file():
        return OnnxActor(file)
    return TorchActor(load_torch_policy(file))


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
