"""Training with the env workers on Ray actors (``workers_backend: ray``): the same run as worker processes
for the same config and seed, and a worker killed mid-run replaced, its lost experience counted,
reported and not learned from."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from firescape.rl.config import TrainConfig, WorkersBackend
from firescape.rl.trainer import latest_checkpoint, run_report, train
from firescape.sim.config import ConfigError

ray = pytest.importorskip("ray", reason="Ray is not installed (pip install 'firescape[cluster]')")

CLOCK_KEYS = ("wall_time_s",)


def tiny(**changes) -> TrainConfig:
    """A few updates in seconds: 12 people, small networks, 2 envs on 2 workers."""
    data = {
        "env": {"fire": "random", "population": 12},
        "robots": {
            "batch_size": 64,
            "buffer_size": 96,
            "time_horizon": 8,
            "network": {"hidden_units": 32, "num_layers": 1, "memory_size": 16, "sequence_length": 4},
        },
        "num_envs": 2,
        "workers": 2,
        "max_steps": 192,
        "checkpoint_interval": 10**6,
        "summary_freq": 64,
        "seed": 5,
    }
    data.update(changes)
    return TrainConfig.from_dict(data)


def same(a, b) -> bool:
    """Deep equality of checkpoint contents (tensors, arrays, dicts, lists, numbers)."""
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return isinstance(b, (list, tuple)) and len(a) == len(b) and all(map(same, a, b))
    if isinstance(a, torch.Tensor):
        return isinstance(b, torch.Tensor) and a.dtype == b.dtype and torch.equal(a, b)
    if isinstance(a, np.ndarray):
        return np.array_equal(a, b)
    if isinstance(a, float) and math.isnan(a):
        return isinstance(b, float) and math.isnan(b)
    return a == b


def checkpoint(run) -> dict:
    data = torch.load(latest_checkpoint(run), map_location="cpu", weights_only=True)
    for key in CLOCK_KEYS:
        data.pop(key)
    return data


def scalars(run) -> dict[str, list[tuple[int, float]]]:
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    logs = EventAccumulator(str(run / "tensorboard"))
    logs.Reload()
    return {tag: [(e.step, e.value) for e in logs.Scalars(tag)] for tag in logs.Tags()["scalars"]}


def test_a_run_on_a_local_ray_trains_exactly_what_worker_processes_train(tmp_path):
    local = train(tiny(), tmp_path / "local", progress=False)
    on_ray = train(tiny(), tmp_path / "ray", backend="ray", progress=False)
    assert not ray.is_initialized()  # the trainer started its own Ray and shut it down
    a, b = checkpoint(local), checkpoint(on_ray)
    assert a["updates"] >= 2
    assert same(a, b)
    logs_a, logs_b = scalars(local), scalars(on_ray)
    assert logs_b["Environment/Lost Env Steps"][-1][1] == 0.0
    for tag, values in logs_a.items():
        if tag != "Environment/Steps per Second":
            assert values == logs_b[tag], tag


def test_a_worker_killed_mid_segment_is_replaced_and_its_lost_experience_is_counted(tmp_path):
    cfg = tiny(max_steps=256)
    kill_at_step = 3  # within the third segment after the second update
    seen: dict = {}

    def kill_during_the_next_segment(trainer) -> None:
        if trainer.updates != 2:
            return
        real_step, real_collect = trainer.venv.step, trainer._collect
        calls = {"n": 0}

        def step(actions):
            if calls["n"] == kill_at_step:
                i = trainer.venv.slices()[1]  # the second actor's envs: [1]
                seen["envs"] = i
                seen["env_steps"] = int(trainer.ep_length[i].sum()) + len(i)  # the step in flight too
                seen["experiences"] = int(trainer.infos["needs_action"][i, : trainer.n_robots].sum())
                ray.kill(trainer.venv.actors[1])
            calls["n"] += 1
            return real_step(actions)

        def collect():
            seg = real_collect()
            if "segment" not in seen and "envs" in seen:
                seen["segment"] = seg
            return seg

        trainer.venv.step, trainer._collect = step, collect

    run = train(cfg, tmp_path / "run", backend="ray", progress=False, on_update=kill_during_the_next_segment)
    assert (run / "policy.pt").is_file()
    data = checkpoint(run)
    assert data["step"] >= cfg.max_steps
    expected = {"episodes": 1, "env_steps": seen["env_steps"], "experiences": seen["experiences"]}
    assert data["lost"] == expected
    assert seen["experiences"] >= 1 and seen["env_steps"] >= 1
    # the broken row is not learned from; the row before it ends as a truncation; a new episode starts
    seg, env = seen["segment"], seen["envs"][0]
    t = kill_at_step
    assert not seg.alive[t, env].any() and seg.returns[t, env].tolist() == [0.0] * seg.a
    assert seg.cut[t - 1, env].all() or seg.done[t - 1, env].any()
    assert seg.starts[t + 1, env]
    assert seg.alive[t, 0].any()  # the other actor's env went on
    assert np.isfinite(seg.returns).all() and np.isfinite(seg.advantages).all()
    # reported: TensorBoard (totals) and the run report
    lost_steps = scalars(run)["Environment/Lost Env Steps"]
    assert lost_steps[-1][1] == seen["env_steps"]
    assert f"1 episodes in flight, {seen['env_steps']} env steps" in run_report(run)
    assert not ray.is_initialized()


def test_the_workers_backend_is_checked_and_a_cluster_address_needs_ray():
    assert tiny(workers_backend="ray").workers_backend == WorkersBackend.RAY
    with pytest.raises(ConfigError, match="workers_backend.*expected one of 'process', 'ray'"):
        tiny(workers_backend="dask")
    with pytest.raises(ConfigError, match="ray_address: a Ray cluster needs workers_backend: ray"):
        tiny(ray_address="auto")
    with pytest.raises(ConfigError, match="the ray backend needs at least 1 worker"):
        tiny(workers_backend="ray", workers=0)
    cfg = tiny(workers_backend="ray", ray_address="ray://head:10001")
    assert cfg.to_dict()["workers_backend"] == "ray"
    assert TrainConfig.from_dict(cfg.to_dict()) == cfg
