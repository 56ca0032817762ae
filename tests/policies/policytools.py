"""Helpers shared by the learned-strategy tests (imported as ``policytools``): tiny random policies."""

from __future__ import annotations

from pathlib import Path

import torch

from firescape.env.firescape_env import FirescapeEnv
from firescape.rl.models import NetworkSettings, ObsSpec, RobotActor
from firescape.rl.policy_io import CHECKPOINT_FORMAT, policy_dict, save_torch

ENV = {
    "building": None,
    "robot_command": "learned",
    "grid_size": 40,
    "max_decision_interval_s": 10.0,
    "population": None,
}


def tiny_actor(seed: int = 0, memory_size: int = 16, population: int | None = None, **env) -> RobotActor:
    """A small random actor whose observation shapes are those of the env (default building)."""
    env = {"fire": "level", "level": "L1", **env} if env.get("fire", "level") == "level" else env
    space = FirescapeEnv(population=population, **env).observation_space("robot_0")
    spec = ObsSpec(tuple(space["grid"].shape), int(space["vector"].shape[0]))
    torch.manual_seed(seed)
    actor = RobotActor(spec, NetworkSettings(hidden_units=32, num_layers=1, memory_size=memory_size))
    # non-trivial normalisation statistics, as a trained policy has
    actor.policy.encoder.normalizer.update(torch.rand(64, spec.vector_dim) * 2 - 1)
    return actor.eval()


def save_policy(path: Path, actor: RobotActor | None = None, *, checkpoint: bool = False, **env) -> Path:
    """Save ``actor`` (default: a tiny random one) as a policy file, or as a trainer checkpoint."""
    actor = actor or tiny_actor()
    data = policy_dict(actor, {**ENV, **env}, 100)
    if checkpoint:
        data = {"format": CHECKPOINT_FORMAT, "policy": data, "step": 100}
    path.parent.mkdir(parents=True, exist_ok=True)
    save_torch(data, path)
    return path


TRAIN_CONFIGS = Path(__file__).resolve().parents[2] / "configs" / "train"


def train_tiny_run(results: Path, config: str = "rlr_basic", max_steps: int = 128) -> Path:
    """A real training run of ``max_steps`` env steps (two envs, one update) with ``firescape train``;
    returns its run folder ``results/tiny``."""
    from firescape.cli.main import main

    argv = ["train", str(TRAIN_CONFIGS / f"{config}.yaml"), "--run-id", "tiny", "--results", str(results)]
    argv += ["--num-envs", "2", "--workers", "0", "--summary-freq", "64", "--max-steps", str(max_steps)]
    assert main([*argv, "--no-progress"]) == 0
    return results / "tiny"
