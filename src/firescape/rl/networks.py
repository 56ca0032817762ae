"""Policy and value networks (docs/design.md §4, the paper's Fig. 3).

Observation path: every floor's grid ``(C, H, W)`` goes through its own :class:`GridEncoder` (ML-Agents'
"simple" visual encoder: conv 8x8 stride 4 -> 16 channels, conv 4x4 stride 2 -> 32 channels, dense to the
hidden width); the features of all floors are concatenated with the vector observation (optionally
normalised by a :class:`RunningNorm`) and fed to an MLP of ``layers`` x ``hidden`` units
(:class:`ObservationEncoder`). A :class:`Memory` (LSTM cell, the paper's "forget gate") follows, then the
action heads of :class:`HybridPolicy`: a Gaussian with a learned, state-independent log-std for the
continuous part and one categorical per discrete branch. Log-probabilities and entropies of all parts are
summed (:class:`HybridDistribution`). :class:`ValueHead` maps features to one value per reward stream.

Tensors may carry any leading batch dimensions (``(B, ...)`` or ``(T, B, ...)``); the encoders flatten
them internally. Actions come out unclipped: clipping the continuous part to ``[-1, 1]`` is the caller's
job when it sends the action to the env (the log-probability belongs to the unclipped sample).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import NamedTuple

import numpy as np
import torch
from torch import nn

__all__ = [
    "GridEncoder",
    "RunningNorm",
    "ObservationEncoder",
    "Memory",
    "MemoryState",
    "HybridAction",
    "HybridDistribution",
    "HybridPolicy",
    "ValueHead",
    "observations_to_tensors",
]


def _conv_out(size: int, kernel: int, stride: int) -> int:
    return (size - kernel) // stride + 1


class GridEncoder(nn.Module):
    """ML-Agents' "simple" visual encoder for one ``(C, H, W)`` grid.

    Conv2d(C, 16, 8, stride 4) -> LeakyReLU -> Conv2d(16, 32, 4, stride 2) -> LeakyReLU -> flatten ->
    Linear(-> ``out_dim``) -> LeakyReLU. A 40 x 40 input gives 9 x 9 x 16 then 3 x 3 x 32 = 288 features
    before the dense layer. Inputs smaller than 20 x 20 are rejected (the convolutions would not fit).
    """

    MIN_SIZE = 20

    def __init__(self, in_channels: int, height: int, width: int, out_dim: int = 256):
        super().__init__()
        if height < self.MIN_SIZE or width < self.MIN_SIZE:
            raise ValueError(
                f"GridEncoder needs at least {self.MIN_SIZE}x{self.MIN_SIZE} input, got {height}x{width}"
            )
        h = _conv_out(_conv_out(height, 8, 4), 4, 2)
        w = _conv_out(_conv_out(width, 8, 4), 4, 2)
        self.input_shape = (in_channels, height, width)
        self.out_dim = out_dim
        self.conv = nn.Sequential(
            nn.Conv2d(in_channels, 16, kernel_size=8, stride=4),
            nn.LeakyReLU(),
            nn.Conv2d(16, 32, kernel_size=4, stride=2),
            nn.LeakyReLU(),
            nn.Flatten(),
        )
        self.dense = nn.Sequential(nn.Linear(32 * h * w, out_dim), nn.LeakyReLU())

    def forward(self, grid: torch.Tensor) -> torch.Tensor:
        """``grid`` (..., C, H, W) -> features (..., out_dim)."""
        lead = grid.shape[:-3]
        if tuple(grid.shape[-3:]) != self.input_shape:
            raise ValueError(f"expected grid (..., {self.input_shape}), got {tuple(grid.shape)}")
        x = grid.reshape(-1, *self.input_shape)
        return self.dense(self.conv(x)).reshape(*lead, self.out_dim)


class RunningNorm(nn.Module):
    """Running normalisation of vector observations: ``clip((x - mean) / sqrt(var + eps), -clip, clip)``.

    Statistics (count, mean, sum of squared deviations) are buffers, so they travel with ``state_dict``.
    They are merged batch by batch with the parallel form of Welford's algorithm (Chan et al.), giving the
    exact population mean and variance of everything seen so far. ``forward`` updates them only when the
    module is in training mode (``update=None``), or as the explicit ``update`` argument says; ``update(x)``
    does it without normalising. Before any data the transform is the identity (mean 0, variance 1).
    """

    count: torch.Tensor
    mean: torch.Tensor
    m2: torch.Tensor

    def __init__(self, dim: int, clip: float = 5.0, eps: float = 1e-8):
        super().__init__()
        self.dim = dim
        self.clip = clip
        self.eps = eps
        self.register_buffer("count", torch.zeros((), dtype=torch.float64))
        self.register_buffer("mean", torch.zeros(dim, dtype=torch.float64))
        self.register_buffer("m2", torch.zeros(dim, dtype=torch.float64))

    @property
    def var(self) -> torch.Tensor:
        """Population variance of the data seen (ones before any data)."""
        if self.count.item() == 0:
            return torch.ones_like(self.m2)
        return self.m2 / self.count

    @torch.no_grad()
    def update(self, x: torch.Tensor) -> None:
        """Merge a batch ``x`` (..., dim) into the running statistics."""
        batch = x.detach().reshape(-1, self.dim).to(self.mean.dtype)
        n_b = batch.shape[0]
        if n_b == 0:
            return
        mean_b = batch.mean(dim=0)
        m2_b = ((batch - mean_b) ** 2).sum(dim=0)
        n_a = self.count.clone()
        n = n_a + n_b
        delta = mean_b - self.mean
        self.mean.add_(delta * (n_b / n))
        self.m2.add_(m2_b + delta**2 * (n_a * n_b / n))
        self.count.copy_(n)

    def forward(self, x: torch.Tensor, update: bool | None = None) -> torch.Tensor:
        if update is None:
            update = self.training
        if update:
            self.update(x)
        mean = self.mean.to(x.dtype)
        std = torch.sqrt(self.var + self.eps).to(x.dtype)
        return torch.clamp((x - mean) / std, -self.clip, self.clip)


class ObservationEncoder(nn.Module):
    """Per-floor grid encoders + (normalised) vector -> MLP of ``layers`` x ``hidden`` (Swish activations).

    ``grid_shape`` is one observation's ``(F, C, H, W)``; ``vector_dim`` its vector length (0 for none).
    ``normalize`` puts a :class:`RunningNorm` on the vector (docs/design.md §4: robots True, fire False).
    ``forward`` accepts an observation mapping ``{"grid", "vector"}`` or the two tensors.
    """

    def __init__(
        self,
        grid_shape: Sequence[int],
        vector_dim: int,
        hidden: int = 256,
        layers: int = 3,
        normalize: bool = True,
    ):
        super().__init__()
        if len(grid_shape) != 4:
            raise ValueError(f"grid_shape must be (floors, channels, height, width), got {tuple(grid_shape)}")
        if layers < 1:
            raise ValueError("layers must be >= 1")
        floors, channels, height, width = (int(s) for s in grid_shape)
        self.grid_shape = (floors, channels, height, width)
        self.vector_dim = int(vector_dim)
        self.hidden = hidden
        self.out_dim = hidden
        self.floor_encoders = nn.ModuleList(
            GridEncoder(channels, height, width, hidden) for _ in range(floors)
        )
        self.normalizer = RunningNorm(self.vector_dim) if normalize and self.vector_dim > 0 else None
        blocks: list[nn.Module] = []
        width_in = floors * hidden + self.vector_dim
        for _ in range(layers):
            blocks += [nn.Linear(width_in, hidden), nn.SiLU()]
            width_in = hidden
        self.body = nn.Sequential(*blocks)

    def forward(
        self, grid: torch.Tensor | Mapping[str, torch.Tensor], vector: torch.Tensor | None = None
    ) -> torch.Tensor:
        """(grid (..., F, C, H, W), vector (..., D)) -> features (..., hidden)."""
        if isinstance(grid, Mapping):
            grid, vector = grid["grid"], grid.get("vector")
        if tuple(grid.shape[-4:]) != self.grid_shape:
            raise ValueError(f"expected grid (..., {self.grid_shape}), got {tuple(grid.shape)}")
        lead = grid.shape[:-4]
        parts = [enc(grid[..., f, :, :, :]) for f, enc in enumerate(self.floor_encoders)]
        if self.vector_dim > 0:
            if vector is None or vector.shape[-1] != self.vector_dim or vector.shape[:-1] != lead:
                shape = None if vector is None else tuple(vector.shape)
                raise ValueError(f"expected vector (*{tuple(lead)}, {self.vector_dim}), got {shape}")
            if self.normalizer is not None:
                vector = self.normalizer(vector)
            parts.append(vector)
        return self.body(torch.cat(parts, dim=-1))

    def forward_shared_grid(self, grid: torch.Tensor, vector: torch.Tensor) -> torch.Tensor:
        """Agents that see the same grid: grid (..., F, C, H, W), vector (..., A, D) -> (..., A, hidden).

        The same as :meth:`forward` on the grid repeated for each of the A agents, with the
        convolutions run once per grid instead of A times.
        """
        if tuple(grid.shape[-4:]) != self.grid_shape:
            raise ValueError(f"expected grid (..., {self.grid_shape}), got {tuple(grid.shape)}")
        lead = grid.shape[:-4]
        if vector.shape[:-2] != lead or vector.shape[-1] != self.vector_dim:
            raise ValueError(
                f"expected vector (*{tuple(lead)}, A, {self.vector_dim}), got {tuple(vector.shape)}"
            )
        agents = vector.shape[-2]
        feats = torch.cat([enc(grid[..., f, :, :, :]) for f, enc in enumerate(self.floor_encoders)], dim=-1)
        feats = feats.unsqueeze(-2).expand(*lead, agents, feats.shape[-1])
        parts = [feats]
        if self.vector_dim > 0:
            parts.append(self.normalizer(vector) if self.normalizer is not None else vector)
        return self.body(torch.cat(parts, dim=-1))


class MemoryState(NamedTuple):
    """LSTM state ``(h, c)``, each (B, hidden_size)."""

    h: torch.Tensor
    c: torch.Tensor


class Memory(nn.Module):
    """LSTM memory cell carrying ``(h, c)`` across decisions.

    ``starts`` marks rows whose episode begins at this step: their state is zeroed before the cell runs, so
    nothing leaks across episode boundaries. ``forward`` takes one step (x (B, in)) or a sequence
    (x (T, B, in), ``starts`` (T, B)) and returns ``(outputs, final_state)``; the output is ``h``.
    """

    def __init__(self, input_dim: int, hidden_size: int = 128):
        super().__init__()
        self.input_dim = input_dim
        self.hidden_size = hidden_size
        self.out_dim = hidden_size
        self.cell = nn.LSTMCell(input_dim, hidden_size)

    def initial_state(self, batch: int, device: torch.device | str | None = None) -> MemoryState:
        z = torch.zeros(batch, self.hidden_size, device=device)
        return MemoryState(z, z.clone())

    @staticmethod
    def _reset(state: MemoryState, starts: torch.Tensor | None) -> MemoryState:
        if starts is None:
            return state
        keep = (~starts.to(torch.bool)).to(state.h.dtype).unsqueeze(-1)
        return MemoryState(state.h * keep, state.c * keep)

    def step(
        self, x: torch.Tensor, state: MemoryState | None = None, starts: torch.Tensor | None = None
    ) -> tuple[torch.Tensor, MemoryState]:
        """One decision: x (B, in), starts (B,) -> (h (B, hidden), new state)."""
        if state is None:
            state = self.initial_state(x.shape[0], x.device)
        state = self._reset(MemoryState(*state), starts)
        h, c = self.cell(x, (state.h, state.c))
        return h, MemoryState(h, c)

    def forward(
        self, x: torch.Tensor, state: MemoryState | None = None, starts: torch.Tensor | None = None
    ) -> tuple[torch.Tensor, MemoryState]:
        if x.dim() == 2:
            return self.step(x, state, starts)
        if x.dim() != 3:
            raise ValueError(f"Memory expects (B, in) or (T, B, in), got {tuple(x.shape)}")
        if state is None:
            state = self.initial_state(x.shape[1], x.device)
        outs = []
        for t in range(x.shape[0]):
            h, state = self.step(x[t], state, None if starts is None else starts[t])
            outs.append(h)
        return torch.stack(outs), state


class HybridAction(NamedTuple):
    """A hybrid action: ``continuous`` (..., n_cont) float, ``discrete`` (..., n_branches) long."""

    continuous: torch.Tensor
    discrete: torch.Tensor


class HybridDistribution:
    """Diagonal Gaussian x independent categoricals; log-probs and entropies summed over all parts.

    ``mean`` (..., n_cont), ``log_std`` broadcastable to ``mean``; ``logits`` one (..., n_i) tensor per
    discrete branch. Either part may be empty.
    """

    def __init__(self, mean: torch.Tensor, log_std: torch.Tensor, logits: Sequence[torch.Tensor]):
        self.mean = mean
        self.log_std = log_std.expand_as(mean)
        self.logits = [lg - torch.logsumexp(lg, dim=-1, keepdim=True) for lg in logits]
        self.batch_shape = mean.shape[:-1]

    @property
    def std(self) -> torch.Tensor:
        return self.log_std.exp()

    def sample(self, generator: torch.Generator | None = None) -> HybridAction:
        """A sample (no gradient); continuous part unclipped. ``generator`` (or the global RNG) seeds it."""
        with torch.no_grad():
            noise = torch.randn(
                self.mean.shape, generator=generator, dtype=self.mean.dtype, device=self.mean.device
            )
            cont = self.mean + self.std * noise
            picks = []
            for lg in self.logits:
                probs = lg.exp().reshape(-1, lg.shape[-1])
                picks.append(torch.multinomial(probs, 1, generator=generator).reshape(self.batch_shape))
            disc = self._stack(picks)
        return HybridAction(cont, disc)

    def _stack(self, picks: list[torch.Tensor]) -> torch.Tensor:
        if picks:
            return torch.stack(picks, dim=-1)
        return torch.zeros((*self.batch_shape, 0), dtype=torch.long, device=self.mean.device)

    def mode(self) -> HybridAction:
        """The most likely action: Gaussian mean and each branch's argmax."""
        return HybridAction(
            self.mean.detach(), self._stack([lg.argmax(dim=-1) for lg in self.logits]).detach()
        )

    def log_prob(self, action: HybridAction | tuple[torch.Tensor, torch.Tensor]) -> torch.Tensor:
        """Joint log-probability (...,) of ``action``: Gaussian dims plus discrete branches."""
        cont, disc = action
        z = (cont - self.mean) / self.std
        logp = (-0.5 * z**2 - self.log_std - 0.5 * math.log(2 * math.pi)).sum(dim=-1)
        disc = disc.long()
        for i, lg in enumerate(self.logits):
            logp = logp + lg.gather(-1, disc[..., i : i + 1]).squeeze(-1)
        return logp

    def entropy(self) -> torch.Tensor:
        """Joint entropy (...,): sum of the Gaussian dims' and the branches' entropies."""
        ent = (0.5 + 0.5 * math.log(2 * math.pi) + self.log_std).sum(dim=-1)
        for lg in self.logits:
            ent = ent - (lg.exp() * lg).sum(dim=-1)
        return ent


class HybridPolicy(nn.Module):
    """Observation encoder -> optional memory -> Gaussian (state-independent log-std) + categorical heads.

    ``forward(obs, state, starts)`` takes one step (obs tensors (B, ...)) or, with a memory, a sequence
    (obs tensors (T, B, ...), ``starts`` (T, B)); it returns ``(HybridDistribution, new_state)``
    (``new_state`` is None without a memory). Heads start small (gains 0.2 / 0.1, as ML-Agents does) so the
    initial policy is close to mean 0 and uniform branches.
    """

    def __init__(
        self,
        encoder: ObservationEncoder,
        memory: Memory | None,
        continuous_dim: int,
        discrete_branches: Sequence[int] = (),
        log_std_init: float = 0.0,
    ):
        super().__init__()
        self.encoder = encoder
        self.memory = memory
        self.continuous_dim = int(continuous_dim)
        self.discrete_branches = tuple(int(n) for n in discrete_branches)
        if any(n < 1 for n in self.discrete_branches):
            raise ValueError("every discrete branch needs at least one choice")
        feat = memory.out_dim if memory is not None else encoder.out_dim
        if memory is not None and memory.input_dim != encoder.out_dim:
            raise ValueError(f"memory input {memory.input_dim} != encoder output {encoder.out_dim}")
        self.feature_dim = feat
        self.mean_head = nn.Linear(feat, self.continuous_dim)
        self.log_std = nn.Parameter(torch.full((self.continuous_dim,), float(log_std_init)))
        self.branch_heads = nn.ModuleList(nn.Linear(feat, n) for n in self.discrete_branches)
        _init_linear(self.mean_head, 0.2)
        for head in self.branch_heads:
            _init_linear(head, 0.1)

    def features(
        self,
        obs: Mapping[str, torch.Tensor],
        state: MemoryState | None = None,
        starts: torch.Tensor | None = None,
    ) -> tuple[torch.Tensor, MemoryState | None]:
        x = self.encoder(obs)
        if self.memory is None:
            return x, None
        return self.memory(x, state, starts)

    def distribution(self, features: torch.Tensor) -> HybridDistribution:
        mean = self.mean_head(features)
        return HybridDistribution(mean, self.log_std, [head(features) for head in self.branch_heads])

    def forward(
        self,
        obs: Mapping[str, torch.Tensor],
        state: MemoryState | None = None,
        starts: torch.Tensor | None = None,
    ) -> tuple[HybridDistribution, MemoryState | None]:
        feats, new_state = self.features(obs, state, starts)
        return self.distribution(feats), new_state


class ValueHead(nn.Module):
    """Linear value head: features (..., in) -> values (...,) (or (..., n_streams) for several streams)."""

    def __init__(self, input_dim: int, n_streams: int = 1):
        super().__init__()
        self.n_streams = n_streams
        self.linear = nn.Linear(input_dim, n_streams)
        _init_linear(self.linear, 1.0)

    def forward(self, features: torch.Tensor) -> torch.Tensor:
        v = self.linear(features)
        return v.squeeze(-1) if self.n_streams == 1 else v


def _init_linear(layer: nn.Linear, gain: float) -> None:
    nn.init.xavier_uniform_(layer.weight, gain=gain)
    nn.init.zeros_(layer.bias)


def observations_to_tensors(
    observations: Sequence[Mapping[str, np.ndarray]], device: torch.device | str | None = None
) -> dict[str, torch.Tensor]:
    """Stack per-agent env observations ``[{"grid", "vector"}, ...]`` into batched float32 tensors."""
    keys = observations[0].keys()
    return {
        k: torch.as_tensor(
            np.stack([np.asarray(o[k], dtype=np.float32) for o in observations]), device=device
        )
        for k in keys
    }
