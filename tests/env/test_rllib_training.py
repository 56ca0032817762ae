"""RLlib as a client: ``examples/rllib_ppo.py`` trains RLlib's multi-agent PPO a few iterations on the flat
env. RLlib pins its own gymnasium, so the test extra leaves it out and this test skips there, saying
so; ``.ci/run`` runs it in a virtual environment of its own (``.venv-rllib``)."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import pytest

from firescape.seeds import TRAINING_SEEDS

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "rllib_ppo.py"


def example():
    spec = importlib.util.spec_from_file_location("rllib_ppo", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_rllib_example_plays_training_seeds_one_after_another() -> None:
    class Recorder:
        possible_agents = ["robot_0"]

        def __init__(self) -> None:
            self.seeds: list[int] = []

        def reset(self, seed=None, options=None):
            self.seeds.append(seed)
            return {}, {}

    inner = Recorder()
    env = example()._TrainingSeeds(inner)
    env.reset(seed=7)
    env.reset()
    env.reset()
    assert inner.seeds == [TRAINING_SEEDS.start + 7, TRAINING_SEEDS.start + 8, TRAINING_SEEDS.start + 9]
    assert env.possible_agents == ["robot_0"]


@pytest.mark.filterwarnings("ignore::DeprecationWarning")
@pytest.mark.filterwarnings("ignore::UserWarning")
def test_rllib_multi_agent_ppo_trains_two_iterations_on_the_flat_env() -> None:
    pytest.importorskip(
        "ray.rllib",
        reason="RLlib is not installed: it pins its own gymnasium, so it lives in a virtual environment of "
        "its own (.ci/run: .venv-rllib with 'ray[rllib]==2.61.0')",
    )
    rows = example().train(iterations=2, batch=64, population=12, seed=0, hidden=(32,))
    assert [row["iteration"] for row in rows] == [1, 2]
    first, last = rows
    assert 64 <= first["env_steps"] < last["env_steps"]
    # keep_departed: every robot is in every step, so agent steps are 3 per env step
    assert last["agent_steps"] == 3 * last["env_steps"]
    assert last["episodes"] >= 1  # a 12-person episode is about 25 decisions
    assert math.isfinite(last["episode_return_mean"])
