"""A trained fire agent lent to a lookahead's rollouts (FireAgentSources): the fire observation of
a fork is the env's own, the agent's sampled cells place the rollouts' sources, and an episode
against the fire agent with it is repeatable."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from firescape.building import default_building
from firescape.env.config import EnvConfig
from firescape.env.firescape_env import FirescapeEnv
from firescape.policies.fire_agents import FireAgentEpisodes, FireAgentSources
from firescape.rl.fire_agent import fire_agent_dict, fire_env_settings, save_fire_agent
from firescape.rl.models import FireActorCritic, NetworkSettings, ObsSpec
from firescape.strategies.lookahead import LookaheadSettings, LookaheadStrategy

PEOPLE = 12
SEED = 1_000_003


@pytest.fixture
def level(tmp_path) -> str:
    """An untrained fire agent for the default building with 12 people, as a fire-agent level."""
    cfg = EnvConfig.from_kwargs(fire="adversary", population=PEOPLE)
    space = FirescapeEnv(cfg).observation_space("fire")
    torch.manual_seed(0)
    model = FireActorCritic(
        ObsSpec(tuple(space["grid"].shape), int(space["vector"].shape[0])),
        NetworkSettings(hidden_units=16, num_layers=1, normalize=False, memory_size=0),
    )
    path = save_fire_agent(
        fire_agent_dict(model, fire_env_settings(cfg), 5, trained_against="planner"),
        Path(tmp_path) / "agent" / "fire_agent.pt",
    )
    return f"fire-agent:{path}"


def _same(a: dict, b: dict) -> bool:
    return all(np.array_equal(a[k], b[k]) for k in ("grid", "vector"))


def test_the_fire_observation_of_a_fork_is_the_one_the_env_gives_at_that_state(level):
    episodes = FireAgentEpisodes("planner", default_building(), level, population=PEOPLE)
    env, player = episodes.env, episodes.player
    obs, infos = env.reset(seed=SEED)
    player.reset(SEED)
    placed = 0
    while env.agents and placed < 2:
        assert _same(env.fire_observation(), obs["fire"])
        (fork,) = env.sim.fork()
        assert _same(env.fire_observation(fork), obs["fire"])
        action = player.act(obs["fire"])
        floor, x_m, y_m = env.fire_request(action)
        assert (
            0 <= floor < env.n_floors and 0 <= x_m < env.building.width_m and 0 <= y_m < env.building.depth_m
        )
        obs, _, _, _, infos = env.step({"fire": action})
        placed = len(env.sim.sources)
    assert placed == 2 and env.sim.sources[-1].requested[0] == floor  # the request is the one placed
    assert _same(env.fire_observation(), obs["fire"])  # the env's cached source block is intact


def _lookahead_episode(level: str, sampled: bool):
    lookahead = LookaheadStrategy(LookaheadSettings(futures=1, window_s=1000.0, fetch_candidates=0))
    episodes = FireAgentEpisodes("lookahead", default_building(), level, population=PEOPLE, driver=lookahead)
    sampler = episodes.source_sampler() if sampled else None
    lookahead.source_sampler = sampler
    result, group_return = episodes.play(SEED)
    return result, group_return, lookahead, sampler


def test_a_lookahead_against_a_fire_agent_samples_that_agent_in_its_rollouts_and_repeats(level):
    result, group_return, lookahead, sampler = _lookahead_episode(level, sampled=True)
    assert isinstance(sampler, FireAgentSources)
    assert lookahead.decisions > 0  # the env drove the robots with this lookahead
    assert sampler.calls > 0  # the rollouts' sources came from the fire agent
    again, again_return, _, again_sampler = _lookahead_episode(level, sampled=True)
    assert again == result and again_return == group_return and again_sampler.calls == sampler.calls
    plain, _, plain_lookahead, _ = _lookahead_episode(level, sampled=False)  # rollouts on random cells
    assert plain_lookahead.decisions == lookahead.decisions
    assert plain.population == result.population == PEOPLE


def test_a_robot_driver_is_replaced_only_on_a_driven_env_with_the_same_robots(level):
    env = FirescapeEnv(EnvConfig.from_kwargs(fire="adversary", population=PEOPLE))
    with pytest.raises(ValueError, match="has no robot_driver"):
        env.set_robot_driver(LookaheadStrategy())
    with pytest.raises(ValueError, match="robots_present"):
        FireAgentEpisodes("none", default_building(), level, population=PEOPLE, driver=LookaheadStrategy())
