"""MA-POCA critic: centralised value and per-agent counterfactual baselines (docs/design.md §4).

The critic follows the structure of ML-Agents' MA-POCA (Cohen et al., "On the Use and Misuse of
Absorbing States in Multi-agent Reinforcement Learning", 2021):

* every agent of the group contributes one *entity* to a residual self-attention block;
* the centralised value ``V(s)`` attends over the observation embeddings of all present agents;
* the counterfactual baseline of agent ``j`` attends over agent ``j``'s observation embedding and
  the observation-action embeddings of the other present agents, so it is conditioned on what the
  others did but never on agent ``j``'s own action;
* both paths share the attention block, the trunk MLP and the output head (as ML-Agents does); they
  differ only through the entity embeddings they feed in.

Absent agents (not yet spawned, destroyed, or padding for a smaller group) are masked: their
features are zeroed before anything touches them, they are excluded as attention keys and from the
pooled mean, so padding a group with absent agents - whatever is stored in their slots - leaves
every output unchanged.

The module is self-contained: it takes per-agent observation features that were already encoded
(``feat_dim``) and per-agent action vectors (``action_dim``; one-hot for discrete branches,
concatenated across branches, raw values for continuous actions).
"""

from __future__ import annotations

import math

import torch
from torch import Tensor, nn

__all__ = ["EntityEmbedding", "ResidualSelfAttention", "POCACritic"]

_NEG = -1e9  # finite "minus infinity": exp underflows to exactly 0, never NaN for all-masked rows


def _as_bool_mask(present: Tensor) -> Tensor:
    return present if present.dtype == torch.bool else present > 0.5


class EntityEmbedding(nn.Module):
    """Linear embedding of one entity type into the attention width ``d`` (linear + Swish, as
    ML-Agents' ``LinearEncoder`` with one layer)."""

    def __init__(self, in_dim: int, d: int) -> None:
        super().__init__()
        self.in_dim = int(in_dim)
        self.linear = nn.Linear(self.in_dim, d)
        nn.init.kaiming_normal_(self.linear.weight, nonlinearity="linear")
        nn.init.zeros_(self.linear.bias)

    def forward(self, x: Tensor) -> Tensor:
        return nn.functional.silu(self.linear(x))


class ResidualSelfAttention(nn.Module):
    """Multi-head self-attention over entities with a key padding mask, a residual connection and
    layer normalisation, then the mean over the present entities.

    ``forward(x (..., E, d), present (..., E) bool) -> (..., d)``. Absent entities are never used
    as keys, and contribute nothing to the pooled mean; a set with no present entity pools to zeros.
    """

    def __init__(self, d: int, heads: int = 4) -> None:
        super().__init__()
        if d % heads != 0:
            raise ValueError(f"embedding size {d} is not divisible by the number of heads {heads}")
        self.d = int(d)
        self.heads = int(heads)
        self.head_dim = self.d // self.heads
        self.embedding_norm = nn.LayerNorm(self.d)
        self.q = nn.Linear(self.d, self.d)
        self.k = nn.Linear(self.d, self.d)
        self.v = nn.Linear(self.d, self.d)
        self.fc_out = nn.Linear(self.d, self.d)
        self.residual_norm = nn.LayerNorm(self.d)

    def attend(self, x: Tensor, present: Tensor) -> Tensor:
        """Per-entity outputs ``(..., E, d)`` (values at absent positions are meaningless)."""
        present = _as_bool_mask(present)
        lead = x.shape[:-2]
        e = x.shape[-2]
        x = torch.where(present.unsqueeze(-1), x, torch.zeros((), dtype=x.dtype, device=x.device))
        inp = self.embedding_norm(x)

        def split(t: Tensor) -> Tensor:  # (..., E, d) -> (..., H, E, hd)
            return t.reshape(*lead, e, self.heads, self.head_dim).transpose(-3, -2)

        q, k, v = split(self.q(inp)), split(self.k(inp)), split(self.v(inp))
        scores = q @ k.transpose(-1, -2) / math.sqrt(self.head_dim)  # (..., H, E, E)
        key_ok = present.unsqueeze(-2).unsqueeze(-2)  # (..., 1, 1, E)
        scores = scores.masked_fill(~key_ok, _NEG)
        attn = torch.softmax(scores, dim=-1)
        attn = torch.where(key_ok, attn, torch.zeros((), dtype=attn.dtype, device=attn.device))
        out = (attn @ v).transpose(-3, -2).reshape(*lead, e, self.d)
        return self.residual_norm(self.fc_out(out) + inp)

    def forward(self, x: Tensor, present: Tensor) -> Tensor:
        present = _as_bool_mask(present)
        out = self.attend(x, present)
        keep = present.unsqueeze(-1)
        out = torch.where(keep, out, torch.zeros((), dtype=out.dtype, device=out.device))
        count = keep.sum(dim=-2).to(out.dtype)  # (..., 1)
        return out.sum(dim=-2) / count.clamp(min=1.0)


class POCACritic(nn.Module):
    """Centralised value ``V(s)`` and counterfactual baselines ``b_j(o_j, {(o_i, a_i)}_{i!=j})``.

    Parameters
    ----------
    feat_dim: size of each agent's encoded observation features.
    action_dim: size of each agent's action vector.
    d: attention width.
    heads: attention heads.
    hidden: width of the trunk MLP after pooling.
    num_layers: hidden layers of the trunk MLP.
    max_agents: group size used to normalise the count of present agents, which is appended to
        the pooled encoding (ML-Agents feeds the agent count to the critic so that the value can
        scale with the group); ``None`` disables the count feature.
    """

    def __init__(
        self,
        feat_dim: int,
        action_dim: int,
        d: int = 128,
        heads: int = 4,
        hidden: int = 256,
        num_layers: int = 2,
        max_agents: int | None = 3,
    ) -> None:
        super().__init__()
        self.feat_dim = int(feat_dim)
        self.action_dim = int(action_dim)
        self.max_agents = None if max_agents is None else int(max_agents)
        self.obs_embed = EntityEmbedding(self.feat_dim, d)
        self.obs_action_embed = EntityEmbedding(self.feat_dim + self.action_dim, d)
        self.attention = ResidualSelfAttention(d, heads)
        layers: list[nn.Module] = []
        width = d + (0 if self.max_agents is None else 1)
        for _ in range(num_layers):
            layers += [nn.Linear(width, hidden), nn.SiLU()]
            width = hidden
        self.trunk = nn.Sequential(*layers)
        self.head = nn.Linear(width, 1)

    # -- helpers -------------------------------------------------------------------------------
    def _check(self, obs_feats: Tensor, present: Tensor, actions: Tensor | None = None) -> Tensor:
        if obs_feats.dim() != 3 or obs_feats.shape[-1] != self.feat_dim:
            raise ValueError(f"obs_feats must be (B, N, {self.feat_dim}), got {tuple(obs_feats.shape)}")
        if present.shape != obs_feats.shape[:2]:
            raise ValueError(f"present must be {tuple(obs_feats.shape[:2])}, got {tuple(present.shape)}")
        if actions is not None and (
            actions.shape[:2] != obs_feats.shape[:2] or actions.shape[-1] != self.action_dim
        ):
            raise ValueError(
                f"actions must be (B, N, {self.action_dim}) matching obs_feats, got {tuple(actions.shape)}"
            )
        return _as_bool_mask(present)

    @staticmethod
    def _zero_absent(x: Tensor, present: Tensor) -> Tensor:
        return torch.where(present.unsqueeze(-1), x, torch.zeros((), dtype=x.dtype, device=x.device))

    def _head(self, pooled: Tensor, n_present: Tensor) -> Tensor:
        if self.max_agents is not None:
            count = n_present.to(pooled.dtype).unsqueeze(-1) * (2.0 / self.max_agents) - 1.0
            pooled = torch.cat([pooled, count], dim=-1)
        return self.head(self.trunk(pooled)).squeeze(-1)

    # -- public API ----------------------------------------------------------------------------
    def value(self, obs_feats: Tensor, present: Tensor) -> Tensor:
        """Centralised value ``(B,)`` over the present agents; 0 for a group with none present."""
        present = self._check(obs_feats, present)
        obs = self._zero_absent(obs_feats, present)
        pooled = self.attention(self.obs_embed(obs), present)
        v = self._head(pooled, present.sum(dim=-1))
        return torch.where(present.any(dim=-1), v, torch.zeros_like(v))

    def baseline(self, obs_feats: Tensor, actions: Tensor, present: Tensor) -> Tensor:
        """Counterfactual baselines ``(B, N)``: ``b_j`` sees ``o_j`` and the other present agents'
        ``(o_i, a_i)``, never ``a_j``. Absent agents get 0."""
        present = self._check(obs_feats, present, actions)
        b, n, _ = obs_feats.shape
        obs = self._zero_absent(obs_feats, present)
        act = self._zero_absent(actions.to(obs.dtype), present)
        self_emb = self.obs_embed(obs)  # (B, N, d)
        other_emb = self.obs_action_embed(torch.cat([obs, act], dim=-1))  # (B, N, d)
        eye = torch.eye(n, dtype=torch.bool, device=obs.device)  # [j, i]: entity i of agent j's set
        # entities[b, j, i] = obs_embed(o_j) if i == j else obs_action_embed(o_i, a_i)
        entities = torch.where(
            eye.view(1, n, n, 1), self_emb.unsqueeze(2).expand(b, n, n, -1), other_emb.unsqueeze(1)
        )
        ent_present = present.unsqueeze(1).expand(b, n, n)  # (B, N_j, N_i)
        pooled = self.attention(entities, ent_present)  # (B, N, d)
        out = self._head(pooled, present.sum(dim=-1, keepdim=True).expand(b, n))
        return torch.where(present, out, torch.zeros_like(out))

    def forward(self, obs_feats: Tensor, actions: Tensor, present: Tensor) -> tuple[Tensor, Tensor]:
        """``(value (B,), baselines (B, N))``."""
        return self.value(obs_feats, present), self.baseline(obs_feats, actions, present)
