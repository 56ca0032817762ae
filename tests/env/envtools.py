"""Helpers shared by the env tests (imported as ``envtools``): seeded random actions, single and batched."""

from __future__ import annotations

import gymnasium
import numpy as np

# a small crowd keeps whole episodes short (about 25 decisions, well under a second)
SMALL = {"population": 12}


def seed_action_spaces(env, seed: int) -> None:
    """Seed every agent's action space so that ``sample()`` is reproducible."""
    for k, agent in enumerate(env.possible_agents):
        env.action_space(agent).seed(seed * 1000 + k)


def sample_actions(env) -> dict:
    """One sampled action for every live agent (action spaces seeded beforehand)."""
    return {agent: env.action_space(agent).sample() for agent in env.agents}


def batched_random_actions(venv, rng: np.random.Generator) -> dict:
    """Uniform random batched actions for every agent of a ``VectorEnv`` (all rows)."""
    actions = {}
    for agent in venv.possible_agents:
        parts = {}
        for key, space in venv.action_space(agent).spaces.items():
            if isinstance(space, gymnasium.spaces.Discrete):
                parts[key] = rng.integers(space.start, space.start + space.n, size=venv.num_envs)
            else:
                parts[key] = rng.uniform(space.low, space.high, size=(venv.num_envs, *space.shape)).astype(
                    np.float32
                )
        actions[agent] = parts
    return actions


def row_action(batched: dict, agent: str, i: int) -> dict:
    """Env i's action for ``agent`` out of batched actions."""
    return {key: value[i] for key, value in batched[agent].items()}
