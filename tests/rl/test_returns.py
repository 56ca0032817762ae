"""GAE and lambda-returns against plain Python loops (docs/design.md §4)."""

from __future__ import annotations

import numpy as np
import pytest

from firescape.rl.returns import gae, lambda_returns


def loop_gae(r, v, nv, d, g, lam, cut=None):
    """Textbook GAE, one stream, scalar Python arithmetic."""
    T = len(r)
    adv = [0.0] * T
    running = 0.0
    for t in reversed(range(T)):
        nd = 0.0 if d[t] else 1.0
        nc = 0.0 if (cut is not None and cut[t]) else 1.0
        delta = float(r[t]) + g[t] * nd * float(nv[t]) - float(v[t])
        running = delta + g[t] * lam * nd * nc * running
        adv[t] = running
    return adv


def loop_lambda(r, nv, d, g, lam, cut=None):
    """lambda-return from its forward definition: a (1 - lam) lam^(n-1) mixture of n-step returns."""
    T = len(r)
    out = []
    for t in range(T):
        # n-step returns G_t^(n) until the trajectory ends (done, cut or last row)
        nstep = []
        acc, disc = 0.0, 1.0
        k = t
        while True:
            acc += disc * float(r[k])
            if d[k]:
                nstep.append(acc)
                end = True
            else:
                nstep.append(acc + disc * g[k] * float(nv[k]))
                end = k == T - 1 or (cut is not None and cut[k])
            if end:
                break
            disc *= g[k]
            k += 1
        total = sum((1 - lam) * lam**i * nstep[i] for i in range(len(nstep) - 1))
        total += lam ** (len(nstep) - 1) * nstep[-1]
        out.append(total)
    return out


def _random_case(rng, T, N=None):
    shape = (T,) if N is None else (T, N)
    r = rng.normal(size=shape)
    values = rng.normal(size=(T + 1,) if N is None else (T + 1, N))
    d = rng.random(shape) < 0.2
    return r, values[:-1], values[1:], d


@pytest.mark.parametrize("lam", [0.0, 0.5, 0.95, 1.0])
def test_gae_matches_python_loop_1d(lam):
    rng = np.random.default_rng(1)
    r, v, nv, d = _random_case(rng, 37)
    assert d.any()
    got = gae(r, v, nv, d, gamma=0.9, lam=lam)
    want = loop_gae(r, v, nv, d, [0.9] * 37, lam)
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)


def test_gae_matches_python_loop_2d():
    rng = np.random.default_rng(2)
    r, v, nv, d = _random_case(rng, 25, N=6)
    got = gae(r, v, nv, d, gamma=0.99, lam=0.95)
    assert got.shape == (25, 6)
    for n in range(6):
        want = loop_gae(r[:, n], v[:, n], nv[:, n], d[:, n], [0.99] * 25, 0.95)
        np.testing.assert_allclose(got[:, n], want, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("lam", [0.0, 0.3, 0.95, 1.0])
def test_lambda_returns_match_forward_definition_1d(lam):
    rng = np.random.default_rng(3)
    r, _, nv, d = _random_case(rng, 30)
    got = lambda_returns(r, nv, d, gamma=0.9, lam=lam)
    want = loop_lambda(r, nv, d, [0.9] * 30, lam)
    np.testing.assert_allclose(got, want, rtol=1e-10, atol=1e-10)


def test_lambda_returns_match_forward_definition_2d():
    rng = np.random.default_rng(4)
    r, _, nv, d = _random_case(rng, 20, N=5)
    got = lambda_returns(r, nv, d, gamma=0.95, lam=0.8)
    assert got.shape == (20, 5)
    for n in range(5):
        want = loop_lambda(r[:, n], nv[:, n], d[:, n], [0.95] * 20, 0.8)
        np.testing.assert_allclose(got[:, n], want, rtol=1e-10, atol=1e-10)


def test_gae_plus_values_equals_lambda_returns():
    rng = np.random.default_rng(5)
    r, v, nv, d = _random_case(rng, 40, N=3)
    np.testing.assert_allclose(
        gae(r, v, nv, d, 0.97, 0.9) + v, lambda_returns(r, nv, d, 0.97, 0.9), rtol=1e-10, atol=1e-10
    )


def test_semi_mdp_discounts_and_truncation():
    rng = np.random.default_rng(6)
    T = 33
    r, v, nv, d = _random_case(rng, T)
    durations = rng.integers(1, 5, size=T)
    disc = 0.9**durations
    cut = rng.random(T) < 0.15
    cut[-1] = False
    assert cut.any()
    got_a = gae(r, v, nv, d, None, 0.95, discounts=disc, truncated=cut)
    np.testing.assert_allclose(got_a, loop_gae(r, v, nv, d, list(disc), 0.95, cut), rtol=1e-12, atol=1e-12)
    got_g = lambda_returns(r, nv, d, None, 0.95, discounts=disc, truncated=cut)
    np.testing.assert_allclose(got_g, loop_lambda(r, nv, d, list(disc), 0.95, cut), rtol=1e-10, atol=1e-10)
    # discounts really replace gamma: constant discounts equal to gamma give the plain result
    np.testing.assert_allclose(
        gae(r, v, nv, d, None, 0.95, discounts=np.full(T, 0.9)), gae(r, v, nv, d, 0.9, 0.95), atol=1e-12
    )
    assert not np.allclose(got_a, gae(r, v, nv, d, 0.9, 0.95, truncated=cut))


def test_hand_computed_small_case():
    # two steps, gamma 0.5, lambda 0.5, no dones
    r, v, nv = [1.0, 2.0], [0.0, 4.0], [4.0, 8.0]
    # delta_1 = 2 + 0.5*8 - 4 = 2 ; delta_0 = 1 + 0.5*4 - 0 = 3 ; A_0 = 3 + 0.25*2 = 3.5
    np.testing.assert_allclose(gae(r, v, nv, [0, 0], 0.5, 0.5), [3.5, 2.0])
    # G_1 = 2 + 0.5*8 = 6 ; G_0 = 1 + 0.5*(0.5*4 + 0.5*6) = 3.5
    np.testing.assert_allclose(lambda_returns(r, nv, [0, 0], 0.5, 0.5), [3.5, 6.0])
    # terminal at step 0: no bootstrap, nothing flows back
    np.testing.assert_allclose(gae(r, v, nv, [1, 0], 0.5, 0.5), [1.0, 2.0])
    np.testing.assert_allclose(lambda_returns(r, nv, [1, 0], 0.5, 0.5), [1.0, 6.0])


def test_invalid_arguments():
    with pytest.raises(ValueError):
        gae([1.0], [0.0], [0.0], [0], gamma=None, lam=0.9)
    with pytest.raises(ValueError):
        lambda_returns([1.0], [0.0], [0], gamma=0.9, lam=1.5)
    with pytest.raises(ValueError):
        gae(np.zeros((2, 2, 2)), 0.0, 0.0, 0, 0.9, 0.9)
