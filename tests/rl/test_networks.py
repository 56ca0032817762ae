"""Networks on the env's real observation shapes (docs/design.md §4, Fig. 3)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

import firescape
from firescape.rl.networks import (
    GridEncoder,
    HybridAction,
    HybridDistribution,
    HybridPolicy,
    Memory,
    ObservationEncoder,
    RunningNorm,
    ValueHead,
    observations_to_tensors,
)


@pytest.fixture(scope="module")
def real_obs():
    env = firescape.parallel_env(population=12, fire="adversary")
    obs, _ = env.reset(seed=0)
    robots = [obs[a] for a in env.possible_agents if a.startswith("robot")]
    fire = obs["fire"]
    space = env.action_space("robot_0")
    fire_space = env.action_space("fire")
    env.close()
    return robots, fire, space, fire_space


def _robot_policy(grid_shape, vector_dim, memory=True, hidden=64):
    enc = ObservationEncoder(grid_shape, vector_dim, hidden=hidden, layers=3, normalize=True)
    mem = Memory(enc.out_dim, hidden_size=32) if memory else None
    return HybridPolicy(enc, mem, continuous_dim=2, discrete_branches=[3])


def test_grid_encoder_shapes():
    enc = GridEncoder(3, 40, 40, out_dim=256)
    convs = [m for m in enc.conv if isinstance(m, torch.nn.Conv2d)]
    assert [(c.in_channels, c.out_channels, c.kernel_size, c.stride) for c in convs] == [
        (3, 16, (8, 8), (4, 4)),
        (16, 32, (4, 4), (2, 2)),
    ]
    assert enc.dense[0].in_features == 32 * 3 * 3
    assert enc(torch.zeros(5, 3, 40, 40)).shape == (5, 256)
    assert enc(torch.zeros(2, 4, 3, 40, 40)).shape == (2, 4, 256)
    with pytest.raises(ValueError):
        GridEncoder(3, 10, 10)


def test_observation_encoder_on_real_obs(real_obs):
    robots, fire, _, _ = real_obs
    grid_shape, vdim = robots[0]["grid"].shape, robots[0]["vector"].shape[0]
    enc = ObservationEncoder(grid_shape, vdim)  # defaults: 256 x 3
    assert len(enc.floor_encoders) == grid_shape[0]
    linears = [m for m in enc.body if isinstance(m, torch.nn.Linear)]
    assert [lin.out_features for lin in linears] == [256, 256, 256]
    assert linears[0].in_features == grid_shape[0] * 256 + vdim
    batch = observations_to_tensors(robots)
    assert batch["grid"].shape == (3, *grid_shape) and batch["vector"].dtype == torch.float32
    out = enc(batch)
    assert out.shape == (3, 256) and torch.isfinite(out).all()
    # the fire agent's observation (different vector length, no normalisation)
    fenc = ObservationEncoder(fire["grid"].shape, fire["vector"].shape[0], normalize=False)
    assert fenc.normalizer is None
    assert fenc(observations_to_tensors([fire])).shape == (1, 256)
    # floors have their own encoders: changing one floor's grid changes the features
    g = batch["grid"].clone()
    g[:, 1] = 1.0 - g[:, 1]
    assert not torch.allclose(enc(g, batch["vector"]), enc(batch["grid"], batch["vector"]))
    with pytest.raises(ValueError):
        enc(batch["grid"], batch["vector"][:, :-1])


def test_running_norm_matches_numpy_and_freezes_in_eval():
    rng = np.random.default_rng(0)
    norm = RunningNorm(4)
    x0 = torch.zeros(2, 4)
    assert torch.equal(norm(x0, update=False), x0)  # identity before data
    batches = [rng.normal(loc=[1, -2, 0, 5], scale=[1, 3, 0.5, 2], size=(n, 4)) for n in (7, 1, 30, 12)]
    for b in batches:
        norm(torch.as_tensor(b, dtype=torch.float32))
    data = np.concatenate(batches).astype(np.float32).astype(np.float64)
    np.testing.assert_allclose(norm.mean.numpy(), data.mean(axis=0), rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(norm.var.numpy(), data.var(axis=0), rtol=1e-6, atol=1e-6)
    assert norm.count.item() == len(data)
    # eval: statistics frozen
    norm.eval()
    before = {k: v.clone() for k, v in norm.state_dict().items()}
    y = norm(torch.full((3, 4), 100.0))
    assert all(torch.equal(before[k], v) for k, v in norm.state_dict().items())
    assert torch.all(y <= 5.0) and torch.all(y >= -5.0)
    assert torch.allclose(y, torch.full_like(y, 5.0))  # far outside: clipped
    z = torch.as_tensor(data[:3], dtype=torch.float32)
    want = (data[:3] - data.mean(axis=0)) / np.sqrt(data.var(axis=0) + 1e-8)
    np.testing.assert_allclose(norm(z).numpy(), np.clip(want, -5, 5), rtol=1e-5, atol=1e-5)
    # saved with state_dict
    other = RunningNorm(4)
    other.load_state_dict(norm.state_dict())
    assert torch.equal(other.mean, norm.mean) and other.count.item() == len(data)


def test_observation_encoder_normalizer_updates_only_in_training(real_obs):
    robots, _, _, _ = real_obs
    enc = ObservationEncoder(robots[0]["grid"].shape, robots[0]["vector"].shape[0], hidden=32)
    batch = observations_to_tensors(robots)
    enc.eval()
    enc(batch)
    assert enc.normalizer.count.item() == 0
    enc.train()
    enc(batch)
    assert enc.normalizer.count.item() == 3
    assert "normalizer.mean" in enc.state_dict()


def test_memory_resets_where_masks_say():
    torch.manual_seed(0)
    mem = Memory(6, hidden_size=5)
    x = torch.randn(4, 3, 6)
    starts = torch.zeros(4, 3, dtype=torch.bool)
    starts[2, 1] = True  # stream 1 starts a new episode at t = 2
    state0 = mem.initial_state(3)
    state0 = type(state0)(torch.randn(3, 5), torch.randn(3, 5))  # a non-trivial carried state
    out, final = mem(x, state0, starts)
    assert out.shape == (4, 3, 5) and final.h.shape == (3, 5) and final.c.shape == (3, 5)
    # stream 1 from t = 2 equals a fresh run from zeros on x[2:, 1]
    fresh, _ = mem(x[2:, 1:2], mem.initial_state(1), None)
    torch.testing.assert_close(out[2:, 1], fresh[:, 0])
    # streams 0 and 2 were not reset: they equal a run without any starts
    nores, _ = mem(x, state0, None)
    torch.testing.assert_close(out[:, [0, 2]], nores[:, [0, 2]])
    assert not torch.allclose(out[2:, 1], nores[2:, 1])
    # single step API agrees with the sequence API
    h, st = mem(x[0], state0, starts[0])
    torch.testing.assert_close(h, out[0])
    assert isinstance(st.h, torch.Tensor)


def test_hybrid_policy_on_real_obs(real_obs):
    robots, _, space, _ = real_obs
    torch.manual_seed(0)
    pol = _robot_policy(robots[0]["grid"].shape, robots[0]["vector"].shape[0])
    batch = observations_to_tensors(robots)
    dist, state = pol(batch, None, torch.ones(3, dtype=torch.bool))
    assert isinstance(dist, HybridDistribution) and state.h.shape == (3, 32)
    act = dist.sample()
    assert act.continuous.shape == (3, 2) and act.discrete.shape == (3, 1)
    assert act.discrete.dtype == torch.long and ((act.discrete >= 0) & (act.discrete < 3)).all()
    logp = dist.log_prob(act)
    assert logp.shape == (3,) and torch.isfinite(logp).all()
    ent = dist.entropy()
    assert ent.shape == (3,) and (ent > 0).all()
    mode = dist.mode()
    assert (dist.log_prob(mode) >= logp - 1e-6).all()  # the mode is at least as likely as a sample
    # actions are valid env actions after the caller clips the continuous part
    for i in range(3):
        env_action = {
            "target": np.clip(act.continuous[i].numpy(), -1, 1).astype(np.float32),
            "command": int(act.discrete[i, 0]),
        }
        assert space.contains(env_action)
    # sequence mode (T, B)
    seq = {k: v.unsqueeze(0).expand(4, *v.shape) for k, v in batch.items()}
    sdist, _ = pol(seq, None, torch.zeros(4, 3, dtype=torch.bool))
    assert sdist.log_prob(sdist.sample()).shape == (4, 3)
    # gradients reach the encoder, memory, heads and log-std
    (-(dist.log_prob(act)).mean() - dist.entropy().mean()).backward()
    for name in ("log_std", "mean_head.weight", "branch_heads.0.weight", "memory.cell.weight_ih"):
        assert pol.get_parameter(name).grad is not None, name
    assert pol.encoder.floor_encoders[0].conv[0].weight.grad is not None


def test_same_seed_same_samples(real_obs):
    robots, _, _, _ = real_obs
    torch.manual_seed(1)
    pol = _robot_policy(robots[0]["grid"].shape, robots[0]["vector"].shape[0], memory=False)
    pol.eval()
    batch = observations_to_tensors(robots)
    dist, state = pol(batch)
    assert state is None
    torch.manual_seed(7)
    a = dist.sample()
    torch.manual_seed(7)
    b = dist.sample()
    torch.manual_seed(8)
    c = dist.sample()
    assert torch.equal(a.continuous, b.continuous) and torch.equal(a.discrete, b.discrete)
    assert not torch.equal(a.continuous, c.continuous)
    g1, g2 = torch.Generator().manual_seed(3), torch.Generator().manual_seed(3)
    x, y = dist.sample(g1), dist.sample(g2)
    assert torch.equal(x.continuous, y.continuous) and torch.equal(x.discrete, y.discrete)


def test_hybrid_distribution_against_torch_distributions():
    torch.manual_seed(2)
    mean = torch.randn(5, 2)
    log_std = torch.tensor([-0.5, 0.3])
    logits = [torch.randn(5, 3), torch.randn(5, 4)]
    dist = HybridDistribution(mean, log_std, logits)
    act = HybridAction(
        torch.randn(5, 2), torch.stack([torch.randint(0, 3, (5,)), torch.randint(0, 4, (5,))], -1)
    )
    normal = torch.distributions.Normal(mean, log_std.exp())
    cats = [torch.distributions.Categorical(logits=lg) for lg in logits]
    want_logp = normal.log_prob(act.continuous).sum(-1) + sum(
        c.log_prob(act.discrete[:, i]) for i, c in enumerate(cats)
    )
    want_ent = normal.entropy().sum(-1) + sum(c.entropy() for c in cats)
    torch.testing.assert_close(dist.log_prob(act), want_logp)
    torch.testing.assert_close(dist.entropy(), want_ent)
    # empirical branch frequencies follow the probabilities
    big = HybridDistribution(
        torch.zeros(20000, 1), torch.zeros(1), [torch.log(torch.tensor([[0.2, 0.3, 0.5]])).expand(20000, 3)]
    )
    torch.manual_seed(0)
    s = big.sample()
    freq = torch.bincount(s.discrete[:, 0], minlength=3).float() / 20000
    torch.testing.assert_close(freq, torch.tensor([0.2, 0.3, 0.5]), atol=0.015, rtol=0)
    assert abs(s.continuous.std().item() - 1.0) < 0.03
    # a learned state-independent log-std: shared by all rows
    torch.testing.assert_close(dist.std, log_std.exp().expand(5, 2))


def test_fire_policy_and_value_head(real_obs):
    _, fire, _, fire_space = real_obs
    enc = ObservationEncoder(fire["grid"].shape, fire["vector"].shape[0], hidden=64, normalize=False)
    n_floors = fire_space["floor"].n
    pol = HybridPolicy(enc, Memory(64, 16), continuous_dim=2, discrete_branches=[n_floors])
    head = ValueHead(enc.out_dim)
    obs = observations_to_tensors([fire])
    dist, _ = pol(obs)
    act = dist.sample()
    assert fire_space.contains(
        {
            "floor": int(act.discrete[0, 0]),
            "position": np.clip(act.continuous[0].numpy(), -1, 1).astype(np.float32),
        }
    )
    v = head(enc(obs))
    assert v.shape == (1,)
    assert ValueHead(64, n_streams=2)(torch.zeros(3, 64)).shape == (3, 2)


def test_a_grid_shared_by_agents_encodes_as_if_repeated_for_each():
    from firescape.rl.models import NetworkSettings, ObsSpec, RobotActor, RobotCritic

    torch.manual_seed(0)
    spec = ObsSpec((2, 3, 20, 20), 7)
    settings = NetworkSettings(hidden_units=16, num_layers=2, memory_size=8, sequence_length=4)
    actor, critic = RobotActor(spec, settings), RobotCritic(spec, settings, max_agents=3)
    grid = (torch.rand(5, 2, 3, 20, 20) > 0.5).float()
    vector = torch.randn(5, 3, 7)
    repeated = {"grid": grid.unsqueeze(1).expand(5, 3, 2, 3, 20, 20), "vector": vector}
    enc = actor.policy.encoder
    assert torch.allclose(enc.forward_shared_grid(grid, vector), enc(repeated), atol=1e-6)
    flat = {"grid": repeated["grid"].reshape(15, 2, 3, 20, 20), "vector": vector.reshape(15, 7)}
    d_shared, s_shared = actor.forward_group(grid, vector)
    d_flat, s_flat = actor(flat)
    assert torch.allclose(d_shared.mean, d_flat.mean, atol=1e-6)
    assert torch.allclose(s_shared.h, s_flat.h, atol=1e-6)
    present = torch.tensor([[1, 1, 0]] * 5, dtype=torch.bool)
    assert torch.allclose(
        critic.value({"grid": grid, "vector": vector}, present), critic.value(repeated, present), atol=1e-5
    )
