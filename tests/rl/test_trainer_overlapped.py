"""collection: overlapped: the envs collect with the weights before while the learner updates; what
it guarantees (determinism, a lag of one update, exact resume) and how it is configured."""

from __future__ import annotations

import pytest
import torch
from test_trainer import _params, tiny

from firescape.rl.config import Collection, TrainConfig
from firescape.rl.policy_io import load_policy
from firescape.rl.trainer import run_report, train
from firescape.sim.config import ConfigError


def overlapped(fire: str = "random", **changes) -> TrainConfig:
    return tiny(fire, collection="overlapped", **changes)


def _scalars(run, tag: str) -> list[tuple[int, float]]:
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    logs = EventAccumulator(str(run / "tensorboard"))
    logs.Reload()
    return [(e.step, e.value) for e in logs.Scalars(tag)]


def test_collection_is_sync_unless_the_config_says_overlapped():
    assert tiny().collection is Collection.SYNC
    assert overlapped().collection is Collection.OVERLAPPED
    assert overlapped().to_dict()["collection"] == "overlapped"


def test_an_unknown_collection_is_an_error_naming_the_key_and_the_choices():
    with pytest.raises(ConfigError, match="collection.*'sync', 'overlapped'"):
        tiny(collection="async")


def test_overlapped_collection_with_its_own_update_threads_is_an_error_naming_the_key():
    with pytest.raises(ConfigError, match="update_threads"):
        overlapped(update_threads=2)


@pytest.mark.parametrize("fire", ["random", "adversary"])
def test_overlapped_runs_of_the_same_config_and_seed_train_the_same_weights(tmp_path, fire):
    cfg = overlapped(fire, max_steps=480, checkpoint_interval=10**6)
    runs = []
    for name in ("a", "b"):
        history: list[tuple[int, dict]] = []
        runs.append(history)
        train(
            cfg,
            tmp_path / name,
            progress=False,
            on_update=lambda t, h=history: h.append((t.step, _params(t))),
        )
    a, b = runs
    assert len(a) >= 3 and [s for s, _ in a] == [s for s, _ in b]
    for (_, pa), (_, pb) in zip(a, b, strict=True):
        assert all(torch.equal(pa[k], pb[k]) for k in pa)


def test_the_policy_lag_is_one_update_except_after_a_checkpoint_and_is_logged(tmp_path):
    # one checkpoint (the first update's): every later update learns from a buffer that the
    # weights before it collected
    cfg = overlapped(max_steps=640, checkpoint_interval=10**6)
    lags: list[int] = []
    run = train(cfg, tmp_path / "run", progress=False, on_update=lambda t: lags.append(t.last_policy_lag))
    assert len(lags) >= 4
    assert lags[0] == 0  # the first update ends in a checkpoint: it ran while the envs waited
    assert lags[1] == 0  # its buffer was collected with the checkpoint's weights
    assert set(lags[2:-1]) == {1}
    assert max(lags) == 1
    logged = [v for _, v in _scalars(run, "Policy/Lag")]
    assert logged == [float(x) for x in lags]
    report = run_report(run)
    assert "policy lag was at most 1 update" in report
    assert f"of {len(lags)} updates" in report


def test_while_the_learner_updates_the_rollouts_act_with_the_weights_before(tmp_path):
    cfg = overlapped(max_steps=640, checkpoint_interval=10**6)
    booked: list[dict] = []
    checked = []

    def check(t):
        acting = {f"actor.{k}": v for k, v in t.acting_actor.state_dict().items()}
        acting.update({f"critic.{k}": v for k, v in t.acting_critic.state_dict().items()})
        if t.last_policy_lag == 1:  # the rollouts now hold the weights the update before left
            before = booked[-1]
            assert all(torch.equal(acting[k], before[k]) for k in acting)
            learner = _params(t)
            assert any(not torch.equal(acting[k], learner[k]) for k in acting)
            checked.append(t.updates)
        booked.append(_params(t))

    train(cfg, tmp_path / "run", progress=False, on_update=check)
    assert len(checked) >= 2


def test_a_sync_run_reports_no_policy_lag(tmp_path):
    run = train(tiny(max_steps=64), tmp_path / "run", progress=False)
    assert "policy lag" not in run_report(run)


@pytest.mark.parametrize("fire", ["random", "adversary"])
def test_an_overlapped_run_resumed_from_a_checkpoint_gives_the_same_updates(tmp_path, fire):
    cfg = overlapped(fire, max_steps=800, checkpoint_interval=200)
    straight: list[tuple[int, dict]] = []
    train(cfg, tmp_path / "a", progress=False, on_update=lambda t: straight.append((t.step, _params(t))))
    lags_seen = []

    class Stop(Exception):
        pass

    def stop_after_checkpoint(t):
        lags_seen.append(t.last_policy_lag)
        if t.updates == 5:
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
    assert 1 in lags_seen, "no update overlapped collection before the stop"
    tail = straight[-len(resumed) :]
    assert [s for s, _ in tail] == [s for s, _ in resumed]
    for (_, a), (_, b) in zip(tail, resumed, strict=True):
        assert all(torch.equal(a[k], b[k]) for k in a)
    final_a = load_policy(tmp_path / "a" / "policy.pt").actor.state_dict()
    final_b = load_policy(tmp_path / "b" / "policy.pt").actor.state_dict()
    assert all(torch.equal(final_a[k], final_b[k]) for k in final_a)
