"""PPO loss terms on hand-made numbers and the linear schedules (docs/design.md §4, eq. 7)."""

from __future__ import annotations

import math

import pytest
import torch

from firescape.rl.ppo_loss import LinearSchedule, clipped_surrogate, entropy_bonus, value_loss


def test_clipped_surrogate_hand_made():
    # ratios 1.5, 0.5, 1.1, 0.7 with advantages +2, +1, -1, -3 and epsilon 0.2
    ratios = torch.tensor([1.5, 0.5, 1.1, 0.7], dtype=torch.float64)
    old = torch.tensor([-1.0, -2.0, -0.5, -0.3], dtype=torch.float64)
    new = old + torch.log(ratios)
    adv = torch.tensor([2.0, 1.0, -1.0, -3.0], dtype=torch.float64)
    # per sample min(r A, clip(r) A):
    #   r=1.5, A=2 : min(3.0, 1.2*2=2.4)      = 2.4  (clipped, gain capped)
    #   r=0.5, A=1 : min(0.5, 0.8*1=0.8)      = 0.5  (unclipped, pessimistic)
    #   r=1.1, A=-1: min(-1.1, 1.1*-1=-1.1)   = -1.1 (inside the band)
    #   r=0.7, A=-3: min(-2.1, 0.8*-3=-2.4)   = -2.4 (clipped)
    expected = -(2.4 + 0.5 - 1.1 - 2.4) / 4  # = 0.15
    loss = clipped_surrogate(new, old, adv, epsilon=0.2)
    assert loss.item() == pytest.approx(expected, abs=1e-12)
    assert expected == pytest.approx(0.15)


def test_clipped_surrogate_gradient_zero_where_clipped():
    old = torch.zeros(2, dtype=torch.float64)
    new = torch.log(torch.tensor([1.5, 0.9], dtype=torch.float64)).requires_grad_()
    adv = torch.tensor([1.0, 1.0], dtype=torch.float64)
    clipped_surrogate(new, old, adv, 0.2).backward()
    # first sample clipped (r > 1 + eps with A > 0): no gradient; second: d(-r A / 2)/d logp = -0.9/2
    assert new.grad[0].item() == 0.0
    assert new.grad[1].item() == pytest.approx(-0.45)


def test_clipped_surrogate_mask():
    old = torch.zeros(3)
    new = torch.log(torch.tensor([1.0, 1.0, 1.0]))
    adv = torch.tensor([1.0, 2.0, 100.0])
    loss = clipped_surrogate(new, old, adv, 0.2, mask=torch.tensor([1.0, 1.0, 0.0]))
    assert loss.item() == pytest.approx(-1.5)


def test_value_loss_plain_and_clipped():
    values = torch.tensor([1.0, 0.0, 3.0])
    returns = torch.tensor([2.0, 1.0, 0.0])
    # plain MSE: (1 + 1 + 9) / 3
    assert value_loss(values, returns).item() == pytest.approx(11 / 3)
    old = torch.tensor([0.0, 0.5, 0.5])
    # eps 0.2: V_clip = 0.2, 0.3, 0.7 -> (R - V_clip)^2 = 3.24, 0.49, 0.49
    # max with unclipped (1, 1, 9) -> 3.24, 1, 9
    assert value_loss(values, returns, old, 0.2).item() == pytest.approx((3.24 + 1.0 + 9.0) / 3)
    with pytest.raises(ValueError):
        value_loss(values, returns, old_values=old)


def test_entropy_bonus():
    ent = torch.tensor([1.0, 3.0])
    assert entropy_bonus(ent, 0.005).item() == pytest.approx(-0.01)


@pytest.mark.parametrize(("initial", "final"), [(3e-4, 1e-10), (0.005, 1e-5), (0.2, 0.1), (0.2, 0.2)])
def test_linear_schedule_endpoints(initial, final):
    s = LinearSchedule(initial, final, 1000)
    assert s(0) == initial
    assert s(1000) == pytest.approx(final, abs=1e-15)
    assert s(5000) == pytest.approx(final, abs=1e-15)
    assert s(500) == pytest.approx((initial + final) / 2)
    assert s(-1) == initial
    assert math.isclose(s.value(250), initial + 0.25 * (final - initial))


def test_linear_schedule_rejects_zero_steps():
    with pytest.raises(ValueError):
        LinearSchedule(1.0, 0.0, 0)
