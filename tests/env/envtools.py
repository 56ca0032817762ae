"""Helpers shared by the env tests (imported as ``envtools``): seeded random actions, single and batched
(``batched_random_actions`` is the env layer's own)."""

from __future__ import annotations

from firescape.env import batched_random_actions

__all__ = ["SMALL", "batched_random_actions", "row_action", "sample_actions", "seed_action_spaces"]

# a small crowd keeps whole episodes short (about 25 decisions, well under a second)
SMALL = {"population": 12}


def seed_action_spaces(env, seed: int) -> None:
    """Seed every agent's action space so that ``sample()`` is reproducible."""
    for k, agent in enumerate(env.possible_agents):
        env.action_space(agent).seed(seed * 1000 + k)


def sample_actions(env) -> dict:
    """One sampled action for every live agent (action spaces seeded beforehand)."""
    return {agent: env.action_space(agent).sample() for agent in env.agents}


def row_action(batched: dict, agent: str, i: int) -> dict:
    """Env i's action for ``agent`` out of batched actions."""
    return {key: value[i] for key, value in batched[agent].items()}
