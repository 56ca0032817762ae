"""MA-POCA critic: masking, permutation invariance, counterfactual baseline, gradients, fitting."""

from __future__ import annotations

import pytest

torch = pytest.importorskip("torch")

from firescape.rl.poca_critic import POCACritic, ResidualSelfAttention  # noqa: E402

F, A, D = 10, 4, 32


def _critic(seed: int = 0, **kw) -> POCACritic:
    torch.manual_seed(seed)
    return POCACritic(F, A, d=D, heads=4, hidden=64, num_layers=2, max_agents=kw.pop("max_agents", 5), **kw)


def _data(b: int = 6, n: int = 3, seed: int = 1):
    g = torch.Generator().manual_seed(seed)
    obs = torch.randn(b, n, F, generator=g)
    act = torch.randn(b, n, A, generator=g)
    return obs, act, torch.ones(b, n, dtype=torch.bool)


def _pad(obs, act, present, extra: int, seed: int = 7, garbage: float = 1e3):
    """Insert `extra` absent agents with garbage contents at random slots; return padded tensors and
    the index of each original agent in the padded layout."""
    g = torch.Generator().manual_seed(seed)
    b, n, _ = obs.shape
    m = n + extra
    perm = torch.randperm(m, generator=g)
    slots = perm[:n].sort().values  # original agents keep their relative order
    obs_p = garbage * torch.randn(b, m, F, generator=g)
    act_p = garbage * torch.randn(b, m, A, generator=g)
    pres_p = torch.zeros(b, m, dtype=torch.bool)
    obs_p[:, slots] = obs
    act_p[:, slots] = act
    pres_p[:, slots] = present
    # put NaN/inf into some absent slots too: masking must not let them leak
    absent = perm[n:]
    obs_p[:, absent[0], 0] = float("nan")
    act_p[:, absent[-1], -1] = float("inf")
    return obs_p, act_p, pres_p, slots


def test_attention_padding_invariance():
    torch.manual_seed(0)
    rsa = ResidualSelfAttention(D, heads=4)
    x = torch.randn(5, 3, D)
    pres = torch.ones(5, 3, dtype=torch.bool)
    pres[1, 2] = False
    pres[3, 0] = False
    out = rsa(x, pres)
    xp = torch.cat([x, 1e4 * torch.randn(5, 4, D)], dim=1)
    xp[:, 4, :] = float("nan")
    pp = torch.cat([pres, torch.zeros(5, 4, dtype=torch.bool)], dim=1)
    outp = rsa(xp, pp)
    assert torch.isfinite(outp).all()
    torch.testing.assert_close(outp, out, atol=1e-6, rtol=0)
    # changing what sits in an absent slot inside the original width changes nothing either
    x2 = x.clone()
    x2[1, 2] = 1e5
    torch.testing.assert_close(rsa(x2, pres), out, atol=1e-6, rtol=0)
    # sanity: changing a present entity does change the output
    x3 = x.clone()
    x3[1, 1] += torch.randn(D)  # not a constant shift: the input layer norm removes those
    assert (rsa(x3, pres)[1] - out[1]).abs().max() > 1e-4


def test_attention_all_absent_is_zero():
    torch.manual_seed(0)
    rsa = ResidualSelfAttention(D, heads=2)
    out = rsa(torch.randn(2, 4, D), torch.zeros(2, 4, dtype=torch.bool))
    assert torch.equal(out, torch.zeros(2, D))
    critic = _critic()
    obs, act, _ = _data(b=2, n=3)
    none = torch.zeros(2, 3, dtype=torch.bool)
    assert torch.equal(critic.value(obs, none), torch.zeros(2))
    assert torch.equal(critic.baseline(obs, act, none), torch.zeros(2, 3))


@pytest.mark.parametrize("extra", [1, 2])
def test_critic_padding_invariance(extra):
    critic = _critic()
    obs, act, present = _data(b=8, n=3)
    present[2, 1] = False  # a destroyed robot inside the original group, too
    present[5, 0] = False
    v = critic.value(obs, present)
    b = critic.baseline(obs, act, present)
    obs_p, act_p, pres_p, slots = _pad(obs, act, present, extra)
    v_p = critic.value(obs_p, pres_p)
    b_p = critic.baseline(obs_p, act_p, pres_p)
    assert torch.isfinite(v_p).all() and torch.isfinite(b_p).all()
    torch.testing.assert_close(v_p, v, atol=1e-6, rtol=0)
    torch.testing.assert_close(b_p[:, slots], b, atol=1e-6, rtol=0)
    absent = torch.ones(obs_p.shape[1], dtype=torch.bool)
    absent[slots] = False
    assert torch.equal(b_p[:, absent], torch.zeros_like(b_p[:, absent]))
    assert b[2, 1] == 0 and b[5, 0] == 0


def test_destroyed_agent_contents_are_ignored():
    critic = _critic()
    obs, act, present = _data(b=4, n=3)
    present[:, 2] = False
    v, b = critic(obs, act, present)
    obs2, act2 = obs.clone(), act.clone()
    obs2[:, 2] = 123.0
    act2[:, 2] = -55.0
    v2, b2 = critic(obs2, act2, present)
    torch.testing.assert_close(v2, v, atol=1e-6, rtol=0)
    torch.testing.assert_close(b2, b, atol=1e-6, rtol=0)
    # and the result is not the same as with the agent present
    v3, _ = critic(obs, act, torch.ones_like(present))
    assert (v3 - v).abs().max() > 1e-4


def test_value_permutation_invariant_and_baseline_equivariant():
    critic = _critic()
    obs, act, present = _data(b=5, n=4)
    present[1, 3] = False
    perm = torch.tensor([2, 0, 3, 1])
    v = critic.value(obs, present)
    b = critic.baseline(obs, act, present)
    torch.testing.assert_close(critic.value(obs[:, perm], present[:, perm]), v, atol=1e-6, rtol=0)
    torch.testing.assert_close(
        critic.baseline(obs[:, perm], act[:, perm], present[:, perm]), b[:, perm], atol=1e-6, rtol=0
    )


def test_baseline_ignores_own_action_but_not_others():
    critic = _critic()
    obs, act, present = _data(b=6, n=3)
    b0 = critic.baseline(obs, act, present)
    for j in range(3):
        act2 = act.clone()
        act2[:, j] += 3.0 * torch.randn(6, A)
        b2 = critic.baseline(obs, act2, present)
        torch.testing.assert_close(b2[:, j], b0[:, j], atol=1e-6, rtol=0)
        for i in range(3):
            if i != j:
                assert (b2[:, i] - b0[:, i]).abs().min() > 1e-6, (i, j)
    # gradient check: d b_j / d a_j is exactly zero, d b_j / d a_i is not
    act_g = act.clone().requires_grad_(True)
    critic.baseline(obs, act_g, present)[:, 0].sum().backward()
    assert torch.equal(act_g.grad[:, 0], torch.zeros(6, A))
    assert act_g.grad[:, 1:].abs().sum() > 0


def test_baseline_depends_on_own_observation():
    critic = _critic()
    obs, act, present = _data(b=6, n=3)
    b0 = critic.baseline(obs, act, present)
    obs2 = obs.clone()
    obs2[:, 1] += torch.randn(6, F)
    b2 = critic.baseline(obs2, act, present)
    assert (b2[:, 1] - b0[:, 1]).abs().min() > 1e-6
    assert (critic.value(obs2, present) - critic.value(obs, present)).abs().min() > 1e-6


def test_baseline_differs_from_value():
    # with own obs embedded without action and others with action, b_j != V in general
    critic = _critic()
    obs, act, present = _data()
    v, b = critic(obs, act, present)
    assert (b - v.unsqueeze(1)).abs().min() > 1e-6


def test_gradients_reach_shared_attention_from_both_heads():
    critic = _critic()
    obs, act, present = _data()
    attn_params = list(critic.attention.parameters())

    critic.zero_grad()
    critic.value(obs, present).sum().backward()
    assert all(p.grad is not None and p.grad.abs().sum() > 0 for p in attn_params)
    assert critic.obs_embed.linear.weight.grad.abs().sum() > 0
    assert critic.obs_action_embed.linear.weight.grad is None  # value never uses actions

    critic.zero_grad(set_to_none=True)
    critic.baseline(obs, act, present).sum().backward()
    assert all(p.grad is not None and p.grad.abs().sum() > 0 for p in attn_params)
    assert critic.obs_embed.linear.weight.grad.abs().sum() > 0
    assert critic.obs_action_embed.linear.weight.grad.abs().sum() > 0


def test_bad_shapes_raise():
    critic = _critic()
    obs, act, present = _data()
    with pytest.raises(ValueError):
        critic.value(obs[..., :-1], present)
    with pytest.raises(ValueError):
        critic.baseline(obs, act[..., :-1], present)
    with pytest.raises(ValueError):
        critic.value(obs, present[:, :-1])


def test_value_fits_target():
    critic = _critic(seed=3)
    g = torch.Generator().manual_seed(11)
    obs = torch.randn(64, 3, F, generator=g)
    present = torch.rand(64, 3, generator=g) > 0.2
    present[:, 0] = True
    # a permutation-invariant target: mean over present agents of a fixed function of obs
    w = torch.randn(F, generator=g)
    per_agent = torch.tanh(obs @ w)
    target = (per_agent * present).sum(1) / present.sum(1)
    opt = torch.optim.Adam(critic.parameters(), lr=3e-3)
    losses = []
    for _ in range(300):
        loss = ((critic.value(obs, present) - target) ** 2).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(loss.item())
    assert losses[-1] < 0.1 * losses[0], (losses[0], losses[-1])


def test_gradients_finite_with_garbage_in_absent_slots():
    critic = _critic()
    obs, act, present = _data(b=4, n=3)
    obs_p, act_p, pres_p, _ = _pad(obs, act, present, extra=2)
    v, b = critic(obs_p, act_p, pres_p)
    (v.sum() + b.sum()).backward()
    for name, p in critic.named_parameters():
        assert p.grad is not None and torch.isfinite(p.grad).all(), name


def test_attention_is_residual():
    # with the attention's output projection zeroed, only the residual path is left
    torch.manual_seed(0)
    rsa = ResidualSelfAttention(D, heads=4)
    with torch.no_grad():
        rsa.fc_out.weight.zero_()
        rsa.fc_out.bias.zero_()
    x = torch.randn(3, 4, D)
    pres = torch.ones(3, 4, dtype=torch.bool)
    expected = rsa.residual_norm(rsa.embedding_norm(x)).mean(dim=1)
    torch.testing.assert_close(rsa(x, pres), expected, atol=1e-6, rtol=0)
