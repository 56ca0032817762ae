"""RLlib as a client: multi-agent PPO (RLlib's new API stack, one robot policy shared by the three robots)
trained a few iterations on firescape through RLlib's PettingZoo wrapper.

    python examples/rllib_ppo.py [--iterations 3] [--batch 400] [--population N] [--seed 0]

RLlib wants Box spaces and a fixed set of agents, so the env is wrapped as
``ParallelPettingZooEnv(flatten_env(firescape.parallel_env(fire="random"), keep_departed=True))``:
flat observations (grids, then the vector), Box actions (target, then one score per command) and
robots destroyed by fire kept, idle, until the episode ends (``firescape.env.flat``). RLlib pins its
own gymnasium (2.61: gymnasium 1.2.2), so install it in a virtual environment of its own::

    python3 -m venv .venv-rllib && .venv-rllib/bin/pip install -c constraints.txt -e . 'ray[rllib]==2.61.0'
    .venv-rllib/bin/python examples/rllib_ppo.py

Training episodes play seeds of ``firescape.seeds.TRAINING_SEEDS`` (10^9 and above): RLlib's seed
``s`` becomes 10^9 + s for an env's first episode, and each later episode plays the next seed.
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import firescape
from firescape.env import flatten_env
from firescape.seeds import TRAINING_SEEDS

ENV_NAME = "firescape-flat"


class _TrainingSeeds:
    """The flat env with its episodes on training seeds: a ``reset(seed=s)`` plays 10^9 + s, each
    ``reset()`` after it (RLlib seeds an env once, then resets it with None) the next seed."""

    def __init__(self, env: Any) -> None:
        self._env = env
        self._next = TRAINING_SEEDS.start

    def __getattr__(self, name: str) -> Any:
        return getattr(self._env, name)

    def reset(self, seed: int | None = None, options: dict | None = None):
        if seed is not None:
            self._next = TRAINING_SEEDS.start + int(seed)
        seed, self._next = self._next, self._next + 1
        return self._env.reset(seed=seed, options=options)


def make_env(env_config: dict[str, Any]):
    """The env RLlib builds in each env runner: firescape, random fire, flat spaces, departed robots kept."""
    from ray.rllib.env.wrappers.pettingzoo_env import ParallelPettingZooEnv

    kwargs = {"fire": "random"}
    if env_config.get("population"):
        kwargs["population"] = int(env_config["population"])
    flat = flatten_env(firescape.parallel_env(**kwargs), keep_departed=True)
    return ParallelPettingZooEnv(_TrainingSeeds(flat))


def train(
    iterations: int = 3,
    batch: int = 400,
    population: int | None = None,
    seed: int = 0,
    hidden: tuple[int, ...] = (256, 256),
) -> list[dict]:
    """Train ``iterations`` iterations of ``batch`` env steps each (networks of ``hidden`` units, RLlib's
    default); one summary dict per iteration: env and agent steps and episodes so far, the mean return
    of the iteration's episodes (summed over the robots) and its wall time."""
    import ray
    from ray.rllib.algorithms.ppo import PPOConfig
    from ray.rllib.core.rl_module.multi_rl_module import MultiRLModuleSpec
    from ray.rllib.core.rl_module.rl_module import RLModuleSpec
    from ray.tune.registry import register_env

    started = not ray.is_initialized()
    if started:  # sampling and learning both run in this process; Ray only hosts them
        ray.init(num_cpus=1, include_dashboard=False, log_to_driver=False)
    register_env(ENV_NAME, make_env)
    config = (
        PPOConfig()
        .environment(ENV_NAME, env_config={"population": population}, clip_actions=True)
        .env_runners(num_env_runners=0, num_envs_per_env_runner=1, rollout_fragment_length="auto")
        .learners(num_learners=0)
        .multi_agent(policies={"robot"}, policy_mapping_fn=lambda agent_id, episode, **kw: "robot")
        .rl_module(
            rl_module_spec=MultiRLModuleSpec(
                rl_module_specs={"robot": RLModuleSpec(model_config={"fcnet_hiddens": list(hidden)})}
            )
        )
        .training(train_batch_size_per_learner=batch, minibatch_size=min(128, batch), num_epochs=2, lr=3e-4)
        .debugging(seed=seed)
    )
    algo = config.build_algo()
    rows = []
    try:
        for i in range(iterations):
            t0 = time.perf_counter()
            result = algo.train()
            runners = result.get("env_runners", {})
            rows.append(
                {
                    "iteration": i + 1,
                    "env_steps": _total(runners.get("num_env_steps_sampled_lifetime", 0)),
                    "agent_steps": _total(runners.get("num_agent_steps_sampled_lifetime", 0)),
                    "episodes": _total(runners.get("num_episodes_lifetime", 0)),
                    "episode_return_mean": float(runners.get("episode_return_mean", float("nan"))),
                    "wall_s": time.perf_counter() - t0,
                }
            )
    finally:
        algo.stop()
        if started:
            ray.shutdown()
    return rows


def _total(value: Any) -> int:
    """A count RLlib reports as a number or per agent (a dict of numbers)."""
    return int(sum(value.values())) if isinstance(value, dict) else int(value)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--iterations", type=int, default=3, help="training iterations (default 3)")
    parser.add_argument("--batch", type=int, default=400, help="env steps per iteration (default 400)")
    parser.add_argument("--population", type=int, help="people in the building (default: the building's)")
    parser.add_argument("--seed", type=int, default=0, help="RLlib's seed (default 0)")
    parser.add_argument("--hidden", type=int, nargs="+", default=[256, 256], help="hidden units (256 256)")
    args = parser.parse_args(argv)
    print("iteration  env steps  agent steps  episodes  mean return  wall s")
    for row in train(args.iterations, args.batch, args.population, args.seed, tuple(args.hidden)):
        counts = f"{row['iteration']:9d}  {row['env_steps']:9,d}  {row['agent_steps']:11,d}"
        print(f"{counts}  {row['episodes']:8d}  {row['episode_return_mean']:11,.1f}  {row['wall_s']:6.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
