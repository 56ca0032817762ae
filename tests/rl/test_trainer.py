"""The training loop: exact resume, run folders, checkpoints, logs, and the bookkeeping of returns."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import torch

from firescape.rl.buffer import DecisionLog, GroupSegment
from firescape.rl.config import TrainConfig, load_train_config
from firescape.rl.policy_io import load_policy
from firescape.rl.trainer import RunFolderError, train
from firescape.sim.config import ConfigError

CONFIGS = Path(__file__).resolve().parents[2] / "configs" / "train"


def tiny(fire: str = "random", **changes) -> TrainConfig:
    """A config that trains a few updates in seconds: 12 people, small networks, 4 envs."""
    data = {
        "env": {"fire": fire, "population": 12},
        "robots": {
            "batch_size": 64,
            "buffer_size": 192,
            "time_horizon": 8,
            "network": {"hidden_units": 32, "num_layers": 1, "memory_size": 16, "sequence_length": 4},
        },
        "fire": {"batch_size": 16, "network": {"hidden_units": 16, "num_layers": 1}},
        "adversarial": {"solver_updates_per_generator_update": 2},
        "num_envs": 4,
        "workers": 0,
        "max_steps": 640,
        "checkpoint_interval": 100,
        "summary_freq": 100,
        "seed": 3,
    }
    data.update(changes)
    return TrainConfig.from_dict(data)


def _params(trainer) -> dict[str, torch.Tensor]:
    out = {f"actor.{k}": v.clone() for k, v in trainer.actor.state_dict().items()}
    out.update({f"critic.{k}": v.clone() for k, v in trainer.critic.state_dict().items()})
    if trainer.fire_model is not None:
        out.update({f"fire.{k}": v.clone() for k, v in trainer.fire_model.state_dict().items()})
    return out


@pytest.mark.parametrize("fire", ["random", "adversary"])
def test_resume_gives_the_same_updates_as_an_uninterrupted_run(tmp_path, fire):
    cfg = tiny(fire)
    straight: list[tuple[int, dict]] = []
    train(cfg, tmp_path / "a", progress=False, on_update=lambda t: straight.append((t.step, _params(t))))

    class Stop(Exception):
        pass

    def stop_after_checkpoint(t):
        if t.updates == 4:  # past the first checkpoint (taken at an earlier update)
            raise Stop

    with pytest.raises(Stop):
        train(cfg, tmp_path / "b", progress=False, on_update=stop_after_checkpoint)
    resumed: list[tuple[int, dict]] = []
    train(
        cfg,
        tmp_path / "b",
        resume=True,
        progress=False,
        on_update=lambda t: resumed.append((t.step, _params(t))),
    )
    assert resumed, "the resumed run made no update"
    tail = straight[-len(resumed) :]
    assert [s for s, _ in tail] == [s for s, _ in resumed]
    for (_, a), (_, b) in zip(tail, resumed, strict=True):
        assert a.keys() == b.keys()
        for key in a:
            assert torch.equal(a[key], b[key]), key
    final_a = load_policy(tmp_path / "a" / "policy.pt").actor.state_dict()
    final_b = load_policy(tmp_path / "b" / "policy.pt").actor.state_dict()
    assert all(torch.equal(final_a[k], final_b[k]) for k in final_a)


def test_same_config_and_seed_train_the_same_policy(tmp_path):
    cfg = tiny(max_steps=256)
    train(cfg, tmp_path / "a", progress=False)
    train(cfg, tmp_path / "b", progress=False)
    a = load_policy(tmp_path / "a").actor.state_dict()
    b = load_policy(tmp_path / "b").actor.state_dict()
    assert all(torch.equal(a[k], b[k]) for k in a)


def test_a_run_folder_holds_config_checkpoints_logs_and_policy(tmp_path):
    # 60 s episodes: every env ends some within the run, whatever its training seeds
    env = {"fire": "adversary", "population": 12, "sim": {"max_duration_s": 60.0}}
    cfg = tiny(fire="adversary", keep_checkpoints=2, env=env)
    run = train(cfg, tmp_path / "run", progress=False)
    saved = load_train_config(run / "config.yaml")
    assert saved == cfg
    ckpts = sorted((run / "checkpoints").glob("step-*.pt"))
    assert 1 <= len(ckpts) <= 2
    assert (run / "policy.pt").is_file()
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    robots = EventAccumulator(str(run / "tensorboard"))
    robots.Reload()
    tags = set(robots.Tags()["scalars"])
    for tag in (
        "Environment/Cumulative Reward",
        "Environment/Group Cumulative Reward",
        "Environment/Steps per Second",
        "Policy/Entropy",
        "Losses/Policy Loss",
        "Losses/Value Loss",
        "Losses/Baseline Loss",
        "Evacuation/Survival Rate",
        "Evacuation/Global Health",
        "Evacuation/Difficulty",
    ):
        assert tag in tags, tag
    fire = EventAccumulator(str(run / "tensorboard" / "fire"))
    fire.Reload()
    assert {"Environment/Cumulative Reward", "Losses/Policy Loss"} <= set(fire.Tags()["scalars"])


def test_an_existing_run_folder_needs_resume_or_force(tmp_path):
    cfg = tiny(max_steps=64)
    train(cfg, tmp_path / "run", progress=False)
    with pytest.raises(RunFolderError, match="--resume"):
        train(cfg, tmp_path / "run", progress=False)
    before = (tmp_path / "run" / "policy.pt").stat().st_mtime_ns
    train(cfg, tmp_path / "run", resume=True, progress=False)  # finished: nothing to do
    assert (tmp_path / "run" / "policy.pt").stat().st_mtime_ns == before
    train(cfg, tmp_path / "run", force=True, progress=False)


def test_an_unknown_config_key_is_an_error_naming_file_and_key(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("robots:\n  batch_size: 64\n  learnin_rate: 0.1\n")
    with pytest.raises(ConfigError, match=r"bad\.yaml.*robots\.learnin_rate"):
        load_train_config(path)
    path.write_text("robots:\n  network:\n    hidden_units: -4\n")
    with pytest.raises(ConfigError, match=r"robots\.network\.hidden_units"):
        load_train_config(path)
    path.write_text("env:\n  fire: sometimes\n")
    with pytest.raises(ConfigError, match=r"fire"):
        load_train_config(path)


def test_shipped_configs_hold_table_ii_values_and_the_measured_departures():
    for name, fire, reward in (
        ("rlr_basic", "random", "basic"),
        ("rlr_optimized", "random", "optimized"),
        ("arlr_basic", "adversary", "basic"),
        ("arlr_optimized", "adversary", "optimized"),
    ):
        cfg = load_train_config(CONFIGS / f"{name}.yaml")
        assert cfg.env.fire.value == fire and cfg.env.reward.value == reward
        r, f = cfg.robots, cfg.fire
        # departures written down in docs/learning.md: a smaller buffer and batch, ML-Agents' lr
        assert (r.batch_size, r.buffer_size, f.buffer_size) == (512, 5120, 10240)
        assert (r.learning_rate, f.learning_rate) == (3e-4, 3e-4)
        assert not r.value_clipping and r.reward_normalization and r.learning_rate_floor == 0.1
        assert cfg.env.navigation_credit.value == "once_toward_exit"
        assert r.learning_rate_schedule == f.learning_rate_schedule == "linear"
        assert r.beta == f.beta == 0.005 and r.epsilon == f.epsilon == 0.2 and r.lambd == f.lambd == 0.95
        assert r.num_epoch == f.num_epoch == 3 and r.time_horizon == 64
        assert (r.gamma, f.gamma) == (0.90, 0.99)
        assert (r.network.hidden_units, r.network.num_layers) == (256, 3)
        assert (r.network.normalize, f.network.normalize) == (True, False)


def test_the_shipped_policies_configs_are_their_base_configs_with_cloning_route_features_and_a_budget():
    import yaml

    for name in ("rlr_basic", "rlr_optimized", "arlr_basic", "arlr_optimized"):
        base = yaml.safe_load((CONFIGS / f"{name}.yaml").read_text())
        shipped = yaml.safe_load((CONFIGS / "shipped" / f"{name}.yaml").read_text())
        bc = shipped["robots"].pop("behavioral_cloning")
        features = "greedy_plan" if name.endswith("optimized") else "door_deadlines"
        demos = "greedy_plan_600" if name.endswith("optimized") else "greedy_routes_600"
        assert bc["demo_path"] == f"results/demos/{demos}.npz" and bc["warm_start_epochs"] > 0
        assert shipped["env"].pop("route_features") == features
        assert "route_features" not in base["env"]  # the base configs keep the paper's observations
        for key in ("workers", "max_steps"):
            base.pop(key), shipped.pop(key)
        assert shipped == base
        cfg = load_train_config(CONFIGS / "shipped" / f"{name}.yaml")
        assert cfg.robots.behavioral_cloning is not None


def test_a_destroyed_robot_bootstraps_from_the_remaining_groups_value():
    seg = GroupSegment(3, 1, 2, (1, 1, 2, 2), 1, 0)
    seg.alive[:] = [[[True, True]], [[True, True]], [[True, False]]]
    seg.reward[:, 0] = [[1.0, 1.0], [2.0, 2.0], [4.0, 0.0]]
    seg.value[:, 0] = [10.0, 20.0, 30.0]
    seg.baseline[:, 0] = [[1.0, 2.0], [3.0, 4.0], [5.0, 0.0]]
    seg.cut[1, 0, 1] = True  # robot 1 destroyed at step 1, robot 0 goes on
    seg.next_value[:, 0] = [[20.0, 20.0], [30.0, 30.0], [40.0, 40.0]]
    seg.rows = 3
    gamma, lam = 0.9, 0.5
    seg.finish(gamma, lam)
    # robot 1's last return: its reward plus the discounted value of the group that remains
    assert seg.returns[1, 0, 1] == pytest.approx(2.0 + gamma * 30.0)
    g2 = 4.0 + gamma * 40.0
    g1 = 2.0 + gamma * ((1 - lam) * 30.0 + lam * g2)
    assert seg.returns[1, 0, 0] == pytest.approx(g1)
    assert seg.returns[0, 0, 1] == pytest.approx(
        1.0 + gamma * ((1 - lam) * 20.0 + lam * (2.0 + gamma * 30.0))
    )
    assert seg.advantages[1, 0, 1] == pytest.approx(2.0 + gamma * 30.0 - 4.0)
    assert seg.returns[2, 0, 1] == 0.0 and seg.advantages[2, 0, 1] == 0.0  # absent: masked


def test_a_fire_decision_earns_everything_until_the_next_one():
    log = DecisionLog(2)
    grid, vec = np.zeros((1, 1, 2, 2)), np.zeros(3, dtype=np.float32)
    cont, disc = np.zeros(2, dtype=np.float32), np.zeros(1, dtype=np.int64)
    log.start(0, grid, vec, cont, disc, -1.0, 5.0)
    for r in (1.0, 0.0, 2.5):
        log.reward(0, r)
        log.reward(1, 100.0)  # env 1 has no open decision: nothing to credit
    log.close(0, next_value=7.0, done=False, cut=False)
    log.start(0, grid, vec, cont, disc, -1.0, 7.0)
    log.reward(0, -200.0)
    log.close(0, next_value=0.0, done=True, cut=False)
    assert [d.reward for d in log.closed[0]] == [3.5, -200.0] and log.closed[1] == []
    batch = log.batch(gamma=0.5, lambd=1.0, strength=1.0)
    assert batch is not None
    # GAE with lambda 1: the Monte-Carlo return minus the value
    assert batch.returns.tolist() == pytest.approx([3.5 + 0.5 * -200.0, -200.0])
    assert batch.advantages.tolist() == pytest.approx([3.5 + 0.5 * -200.0 - 5.0, -207.0])


def test_checkpoint_interval_and_keep_are_checked():
    with pytest.raises(ConfigError, match="keep_checkpoints"):
        dataclasses.replace(tiny(), keep_checkpoints=0).validate()
    with pytest.raises(ConfigError, match="time_horizon"):
        TrainConfig.from_dict({"robots": {"time_horizon": 10, "network": {"sequence_length": 4}}})


def _heads(state: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    return {k: v for k, v in state.items() if k.startswith("policy.") and "normalizer" not in k}


def test_a_short_training_run_changes_the_actors_weights(tmp_path):
    cfg = tiny(max_steps=256)
    from firescape.rl.trainer import Trainer

    fresh = Trainer(cfg, tmp_path / "fresh", progress=False)
    before = _heads({k: v.clone() for k, v in fresh.actor.state_dict().items()})
    fresh.venv.close()
    run = train(cfg, tmp_path / "run", progress=False)
    after = _heads(load_policy(run).actor.state_dict())
    moved = {k: float((after[k] - before[k]).abs().max()) for k in before}
    assert all(v > 1e-6 for v in moved.values()), moved  # every layer of the actor learned something


def test_ctrl_c_leaves_a_checkpoint_that_resume_continues(tmp_path):
    import os
    import signal

    cfg = tiny(max_steps=640, checkpoint_interval=10**6)
    seen = []

    def ctrl_c(t):
        seen.append(t.step)
        if t.updates == 2:
            os.kill(os.getpid(), signal.SIGINT)

    with pytest.raises(KeyboardInterrupt):
        train(cfg, tmp_path / "run", progress=False, on_update=ctrl_c)
    from firescape.rl.trainer import latest_checkpoint, run_report

    interrupted_at = load_policy(tmp_path / "run" / "policy.pt").step
    assert interrupted_at >= seen[1]
    assert latest_checkpoint(tmp_path / "run").name == f"step-{interrupted_at}.pt"

    assert "--resume" in run_report(tmp_path / "run", interrupted=True)
    resumed = []
    train(cfg, tmp_path / "run", resume=True, progress=False, on_update=lambda t: resumed.append(t.updates))
    assert resumed and resumed[0] == 3  # the counters went on from the checkpoint
    assert load_policy(tmp_path / "run").step >= cfg.max_steps


@pytest.mark.parametrize(
    ("signal_name", "handler_before"),
    [("SIGINT", "SIG_IGN"), ("SIGTERM", "SIG_DFL")],
    ids=["kill-INT-with-SIGINT-ignored", "SIGTERM"],
)
def test_a_stop_signal_leaves_a_checkpoint_and_gives_the_handler_back(tmp_path, signal_name, handler_before):
    """A shell starts background jobs (``firescape train ... &``) with SIGINT ignored, and ``kill``,
    ``timeout`` and batch schedulers send SIGTERM: either must stop the run with a checkpoint, as
    Ctrl-C does, and the handler from before comes back afterwards."""
    import os
    import signal

    from firescape.rl.trainer import latest_checkpoint

    signum, before = getattr(signal, signal_name), getattr(signal, handler_before)
    cfg = tiny(max_steps=640, checkpoint_interval=10**6)

    def send(t):
        if t.updates == 2:
            os.kill(os.getpid(), signum)

    original = signal.signal(signum, before)
    try:
        with pytest.raises(KeyboardInterrupt):
            train(cfg, tmp_path / "run", progress=False, on_update=send)
        assert signal.getsignal(signum) is before
    finally:
        signal.signal(signum, original)
    interrupted_at = load_policy(tmp_path / "run" / "policy.pt").step
    assert latest_checkpoint(tmp_path / "run").name == f"step-{interrupted_at}.pt"


@pytest.mark.parametrize("fire", ["random", "adversary"])
def test_the_first_update_leaves_a_checkpoint(tmp_path, fire):
    # against the adversary checkpoints fall on generator updates (every 2nd robot update here), so
    # the first of those leaves one
    cfg = tiny(fire, max_steps=2000, checkpoint_interval=10**6)
    first = 1 if fire == "random" else cfg.adversarial.solver_updates_per_generator_update

    class Stop(Exception):
        pass

    def stop(t):
        if t.updates == first + 1:
            raise Stop

    with pytest.raises(Stop):
        train(cfg, tmp_path / "run", progress=False, on_update=stop)
    assert len(list((tmp_path / "run" / "checkpoints").glob("step-*.pt"))) == 1


def test_a_run_shorter_than_summary_freq_writes_its_tensorboard_logs_and_says_so(tmp_path):
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    from firescape.rl.trainer import run_report

    run = train(tiny(max_steps=64, summary_freq=10**6), tmp_path / "run", progress=False)
    logs = EventAccumulator(str(run / "tensorboard"))
    logs.Reload()
    tags = set(logs.Tags()["scalars"])
    for tag in (
        "Environment/Steps per Second",
        "Losses/Value Loss",
        "Policy/Value Explained Variance",
        "Policy/Baseline Explained Variance",
        "Policy/Learning Rate",
    ):
        assert tag in tags, tag
    report = run_report(run)
    assert "policy.pt" in report and "tensorboard --logdir" in report
    assert run_report(tmp_path / "nothing").endswith("no policy, checkpoint or logs were written")


def test_a_linear_learning_rate_ends_at_its_floor_so_a_short_run_still_updates(tmp_path):
    from firescape.rl.trainer import Trainer

    cfg = tiny(max_steps=64)
    t = Trainer(cfg, tmp_path / "run", progress=False)
    t.venv.close()
    lr = cfg.robots.learning_rate
    assert t.poca.lr(0) == pytest.approx(lr)
    assert t.poca.lr(cfg.max_steps) == pytest.approx(lr * cfg.robots.learning_rate_floor)
    assert t.poca.lr(10 * cfg.max_steps) == pytest.approx(lr * 0.1)


def test_rewards_divided_by_the_running_std_of_the_discounted_return_have_unit_scale():
    from firescape.rl.returns import ReturnScaler

    rng = np.random.default_rng(0)
    scaler = ReturnScaler(4, 0.9)
    live = np.ones(4, dtype=bool)
    scaled, ret, raw_ret = [], np.zeros(4), np.zeros(4)
    for _ in range(4000):
        r = 300.0 * rng.random(4) + 50.0
        s = scaler.scale(r, live)
        ret = 0.9 * ret + s
        raw_ret = 0.9 * raw_ret + r
        scaled.append(ret.copy())
    tail = np.array(scaled[2000:])
    assert raw_ret.mean() > 1000 and 0.8 < tail.std() < 1.25, (raw_ret.mean(), tail.std())
    assert scaler.std == pytest.approx(np.sqrt(scaler.m2 / scaler.count + scaler.eps))
    # the saved state restores the same scale
    other = ReturnScaler(4, 0.9)
    other.load_state_dict(scaler.state_dict())
    assert other.std == scaler.std and np.array_equal(other.ret, scaler.ret)


def test_the_env_gets_ml_agents_scaled_actions_and_old_policies_keep_their_clip():
    from firescape.rl.models import ACTION_SCALE, RobotActor, env_action

    a = torch.tensor([-5.0, -1.5, 0.0, 0.3, 3.0, 7.0])
    assert torch.allclose(env_action(a), torch.tensor([-1.0, -0.5, 0.0, 0.1, 1.0, 1.0]))
    cfg = tiny()
    obs = {"grid_shape": [3, 3, 40, 40], "vector_dim": 10}
    new = RobotActor.from_config({"obs": obs, "network": cfg.robots.network.as_dict(), "action_scale": 3.0})
    old = RobotActor.from_config({"obs": obs, "network": cfg.robots.network.as_dict()})
    assert new.action_scale == ACTION_SCALE == 3.0 and old.action_scale == 1.0
