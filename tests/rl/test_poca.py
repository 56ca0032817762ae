"""MA-POCA's update: the decoupled clip's proximal log-probabilities."""

from __future__ import annotations

import numpy as np
import torch

from firescape.rl.buffer import RobotBuffer
from firescape.rl.config import TrainConfig
from firescape.rl.trainer import Trainer


def _tiny() -> TrainConfig:
    return TrainConfig.from_dict(
        {
            "env": {"fire": "random", "population": 12},
            "robots": {
                "batch_size": 64,
                "buffer_size": 192,
                "time_horizon": 8,
                "network": {"hidden_units": 32, "num_layers": 1, "memory_size": 16, "sequence_length": 4},
            },
            "num_envs": 4,
            "workers": 0,
            "max_steps": 640,
            "seed": 5,
        }
    )


def test_the_proximal_log_probs_of_a_fresh_buffer_are_those_the_policy_acted_with(tmp_path):
    trainer = Trainer(_tiny(), tmp_path / "run", progress=False)
    try:
        trainer._reset_envs()
        buffer = RobotBuffer(trainer.cfg.robots.network.sequence_length)
        for _ in range(3):  # more than one sequence per env, so memory carries across them
            buffer.add(trainer._collect())
        columns = buffer.columns()
        prox = trainer.poca._proximal_logp(columns, per_batch=5)
    finally:
        trainer.venv.close()
    alive = columns["alive"]
    assert prox.shape == alive.shape and alive.sum() > 100
    # the same weights, replayed over the stored sequences from the stored memory states
    np.testing.assert_allclose(prox[alive], columns["logp"][alive], atol=2e-5)


def test_the_decoupled_loss_with_the_proximal_policy_equal_to_the_behaviour_is_the_plain_one(tmp_path):
    trainer = Trainer(_tiny(), tmp_path / "run", progress=False)
    try:
        trainer._reset_envs()
        buffer = RobotBuffer(trainer.cfg.robots.network.sequence_length)
        for _ in range(2):
            buffer.add(trainer._collect())
    finally:
        trainer.venv.close()
    columns = buffer.columns()
    columns["advantages"] = np.where(columns["alive"], columns["advantages"], 0.0).astype(np.float32)
    idx = np.arange(columns["alive"].shape[1])
    plain = RobotBuffer.batch(columns, idx)
    columns["prox_logp"] = columns["logp"].copy()
    decoupled = RobotBuffer.batch(columns, idx)
    with torch.no_grad():
        a = trainer.poca._losses(plain, 0.2)
        b = trainer.poca._losses(decoupled, 0.2)
    for x, y in zip(a, b, strict=True):
        assert torch.equal(x, y)
