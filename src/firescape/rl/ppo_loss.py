"""PPO loss terms (the paper's eq. 7) and linear hyperparameter schedules.

Every term is a loss to *minimise*; an optional ``mask`` (1 = real step, 0 = padding, e.g. for LSTM
sequences) turns the means into masked means. ML-Agents combines them as
``clipped_surrogate + 0.5 * value_loss + entropy_bonus`` (the last already carries the minus sign).
"""

from __future__ import annotations

import torch

__all__ = ["clipped_surrogate", "value_loss", "entropy_bonus", "LinearSchedule", "masked_mean"]


def masked_mean(x: torch.Tensor, mask: torch.Tensor | None = None) -> torch.Tensor:
    """Mean of ``x``, over the entries where ``mask`` is non-zero when a mask is given."""
    if mask is None:
        return x.mean()
    m = mask.to(x.dtype)
    return (x * m).sum() / m.sum().clamp_min(1.0)


def clipped_surrogate(
    new_logp: torch.Tensor,
    old_logp: torch.Tensor,
    advantages: torch.Tensor,
    epsilon: float,
    mask: torch.Tensor | None = None,
) -> torch.Tensor:
    """``-mean(min(r A, clip(r, 1 - eps, 1 + eps) A))`` with ``r = exp(new_logp - old_logp)`` (eq. 7)."""
    ratio = torch.exp(new_logp - old_logp.detach())
    adv = advantages.detach()
    surrogate = torch.min(ratio * adv, torch.clamp(ratio, 1.0 - epsilon, 1.0 + epsilon) * adv)
    return -masked_mean(surrogate, mask)


def value_loss(
    values: torch.Tensor,
    returns: torch.Tensor,
    old_values: torch.Tensor | None = None,
    epsilon: float | None = None,
    mask: torch.Tensor | None = None,
) -> torch.Tensor:
    """Squared error to ``returns``, averaged; clipped like ML-Agents given ``old_values`` and ``epsilon``.

    Clipped: ``mean(max((R - V)^2, (R - V_clip)^2))`` with ``V_clip = V_old + clip(V - V_old, -eps, eps)``.
    """
    target = returns.detach()
    loss = (target - values) ** 2
    if old_values is not None and epsilon is not None:
        old = old_values.detach()
        clipped = old + torch.clamp(values - old, -epsilon, epsilon)
        loss = torch.max(loss, (target - clipped) ** 2)
    elif (old_values is None) != (epsilon is None):
        raise ValueError("value clipping needs both old_values and epsilon")
    return masked_mean(loss, mask)


def entropy_bonus(entropy: torch.Tensor, beta: float, mask: torch.Tensor | None = None) -> torch.Tensor:
    """The entropy regulariser as a loss term: ``-beta * mean(entropy)``."""
    return -beta * masked_mean(entropy, mask)


class LinearSchedule:
    """``initial`` at step 0 moving linearly to ``final`` at ``total_steps``, constant afterwards.

    For the learning rate, beta and epsilon of Table II ("linear"); ``LinearSchedule(x, x, n)`` is constant.
    """

    def __init__(self, initial: float, final: float, total_steps: int):
        if total_steps <= 0:
            raise ValueError(f"total_steps must be positive, got {total_steps}")
        self.initial = float(initial)
        self.final = float(final)
        self.total_steps = int(total_steps)

    def value(self, step: int | float) -> float:
        frac = min(max(float(step) / self.total_steps, 0.0), 1.0)
        return self.initial + (self.final - self.initial) * frac

    __call__ = value

    def __repr__(self) -> str:
        return f"LinearSchedule({self.initial}, {self.final}, {self.total_steps})"
