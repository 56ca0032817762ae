"""Reward bookkeeping (docs/design.md §2.4, eq. 3-6, 10) recomputed independently from the simulator's events.

Each episode is played with seeded random actions while ``env.sim.step`` is wrapped to record, after
every tick, what happened (evacuations with the health they left with, deaths, navigations with the
robot's team size, robots meeting or destroyed by fire, fire placements), how many people were
walking on each floor, and which agents were in the episode. The rewards are then recomputed from
that record with the paper's numbers written out below, not taken from ``RewardWeights``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pytest
from envtools import SMALL, sample_actions, seed_action_spaces

import firescape
from firescape.building.model import CellType
from firescape.sim import kernels as K
from firescape.sim.state import PersonEvent, PersonStatus

FRAME_S = 0.02  # the paper's frame
RATE_PER_FRAME = 0.01
# eq. 3 / eq. 5: group reward per event
GROUP = {
    "basic": {"evacuated": 300.0, "died": -200.0, "navigation": 0.0},
    "optimized": {"evacuated": 200.0, "died": -300.0, "navigation": 1.0},
}
# eq. 4 / eq. 6: a robot's individual reward per event
INDIVIDUAL = {
    "basic": {"encounter": -100.0, "destroyed": 0.0, "navigation": 0.0},
    "optimized": {"encounter": -100.0, "destroyed": -20.0, "navigation": 10.0},
}
FIRE_INVALID = FIRE_DEATH = -200.0


def fire_evacuation_reward(health: float) -> float:
    """Eq. 10's evacuation term: 5 h for 0 < h <= 20, 1.25 (100 - h) for 20 < h <= 100."""
    if health <= 0.0:
        return 0.0
    return 5.0 * health if health <= 20.0 else 1.25 * (100.0 - health)


@dataclass
class Tick:
    agents: list[str]
    dt_s: float
    evacuated_health: list[float]
    deaths: int
    navigations: list[tuple[int, float, int]]  # (robot, health, that robot's team size after the tick)
    active_per_floor: np.ndarray
    encountered: list[int]
    destroyed: list[int]
    invalid_placements: int
    robots_alive_before: np.ndarray  # a robot already destroyed earns no individual reward


@dataclass
class Step:
    ticks: list[Tick]
    rewards: dict[str, float]
    terminations: dict[str, bool]
    truncations: dict[str, bool]
    infos: dict[str, dict]


@dataclass
class Episode:
    variant: str
    agents: list[str]
    first_infos: dict[str, dict]
    steps: list[Step] = field(default_factory=list)

    def ticks(self) -> list[Tick]:
        return [t for s in self.steps for t in s.ticks]


def record_ticks(env) -> list[Tick]:
    """Wrap ``env.sim.step`` so that each tick appends a ``Tick``; returns the (growing) list."""
    sim, log = env.sim, []
    inner = sim.step

    def step() -> None:
        agents = list(env.agents)  # those the tick's rewards belong to
        alive_before = np.array(sim.robot_alive)
        inner()
        ev = sim.events
        health = np.array(sim.people_health)
        active = sim.people_status == PersonStatus.ACTIVE
        teams = np.bincount(sim.people_team[active & (sim.people_team >= 0)], minlength=sim.n_robots)
        log.append(
            Tick(
                agents=agents,
                dt_s=sim.config.dt_s,
                evacuated_health=[float(health[i]) for i in ev.evacuated],
                deaths=len(ev.died_smoke) + len(ev.died_fire),
                navigations=[(int(r), float(health[p]), int(teams[r])) for p, r in ev.navigated],
                active_per_floor=np.bincount(sim.people_floor[active], minlength=sim.building.n_floors),
                encountered=[int(r) for r in ev.robot_encountered_fire],
                destroyed=[int(r) for r in ev.robot_destroyed],
                invalid_placements=sum(not p.outcome.made_fire for p in ev.placements),
                robots_alive_before=alive_before,
            )
        )

    sim.step = step
    return log


def play(seed: int, variant: str, fire_policy=None, **config) -> Episode:
    """One whole episode with seeded random actions (``fire_policy(env)`` may replace the fire's)."""
    env = firescape.parallel_env(reward=variant, **{"navigation_credit": "paper", **SMALL, **config})
    log = record_ticks(env)
    _, infos = env.reset(seed=seed)
    seed_action_spaces(env, seed)
    episode = Episode(variant, list(env.possible_agents), infos)
    while env.agents:
        actions = sample_actions(env)
        if fire_policy is not None and "fire" in actions:
            actions["fire"] = fire_policy(env)
        n = len(log)
        _, rewards, terminations, truncations, infos = env.step(actions)
        episode.steps.append(Step(log[n:], rewards, terminations, truncations, infos))
    return episode


# ------------------------------------------------------------------ the formulas, from the record
def group_of(tick: Tick, variant: str) -> float:
    w = GROUP[variant]
    return (
        sum(h + w["evacuated"] for h in tick.evacuated_health)
        + tick.deaths * w["died"]
        + sum(w["navigation"] * h for _, h, _ in tick.navigations)
    )


def individual_of(tick: Tick, robot: int, variant: str) -> float:
    if not tick.robots_alive_before[robot]:  # the episode played out after its robots burned
        return 0.0
    w = INDIVIDUAL[variant]
    value = -RATE_PER_FRAME * (tick.dt_s / FRAME_S) * tick.active_per_floor[robot]
    value += w["encounter"] * tick.encountered.count(robot) + w["destroyed"] * tick.destroyed.count(robot)
    value += sum(w["navigation"] * h * team for r, h, team in tick.navigations if r == robot)
    return value


def fire_of(tick: Tick) -> float:
    return (
        sum(fire_evacuation_reward(h) for h in tick.evacuated_health)
        + FIRE_DEATH * tick.deaths
        + FIRE_INVALID * tick.invalid_placements
    )


# ------------------------------------------------------------------ the episodes under test
CASES = [
    # (seed, variant, config)
    (0, "basic", {"fire": "adversary"}),
    (1, "basic", {"fire": "adversary"}),
    (0, "optimized", {"fire": "adversary"}),
    (1, "optimized", {"fire": "adversary"}),
    (2, "optimized", {"fire": "random", "population": 30}),
    # a hand-off with the rest of the team still in tow (a team leaves only near its robot's goal)
    (3, "optimized", {"fire": "random", "population": 30}),
    (3, "basic", {"fire": "level", "level": "L5"}),
    # a fast fire, so that robots are destroyed (the optimized variant's -20)
    (0, "optimized", {"fire": "adversary", "sim": {"spread_rate_per_s": 2.0}}),
    (1, "basic", {"fire": "random", "sim": {"spread_rate_per_s": 2.0}}),
    # every robot burns while people are inside: the episode plays out, its group rewards go to the
    # robots' last step
    (0, "optimized", {"fire": "random", "sim": {"spread_rate_per_s": 2.0}}),
]


@pytest.fixture(scope="module")
def episodes() -> list[Episode]:
    return [play(seed, variant, **config) for seed, variant, config in CASES]


def test_recorded_episodes_contain_every_kind_of_rewarded_event(episodes: list[Episode]) -> None:
    ticks = [t for e in episodes for t in e.ticks()]
    assert sum(len(t.evacuated_health) for t in ticks) > 0
    assert sum(t.deaths for t in ticks) > 0
    assert sum(len(t.navigations) for t in ticks) > 0
    assert any(nav_team > 0 for t in ticks for _, _, nav_team in t.navigations)
    assert sum(len(t.encountered) for t in ticks) > 0
    assert any(t.destroyed for e in episodes if e.variant == "optimized" for t in e.ticks())
    assert sum(t.invalid_placements for t in ticks) > 0  # random fire actions miss valid cells
    played_out = [t for t in ticks if not t.robots_alive_before.any()]
    assert any(t.evacuated_health or t.deaths for t in played_out)
    for e in episodes:
        assert e.ticks() and all(s.ticks for s in e.steps)  # every step advances the world


@pytest.mark.parametrize("case", range(len(CASES)), ids=[f"{c[1]}-{c[2]['fire']}-seed{c[0]}" for c in CASES])
def test_robot_rewards_match_the_group_and_individual_formulas_step_by_step(episodes, case: int) -> None:
    episode = episodes[case]
    robots = [a for a in episode.agents if a != "fire"]
    totals = dict.fromkeys(robots, 0.0)
    expected_totals = dict.fromkeys(robots, 0.0)
    for n, step in enumerate(episode.steps):
        for agent in step.rewards:
            if agent == "fire":
                continue
            k = int(agent.split("_")[1])
            mine = [t for t in step.ticks if agent in t.agents]
            group = sum(group_of(t, episode.variant) for t in mine)
            individual = sum(individual_of(t, k, episode.variant) for t in mine)
            info = step.infos[agent]
            assert info["group_reward"] == pytest.approx(group, rel=1e-9, abs=1e-6), (n, agent)
            assert info["individual_reward"] == pytest.approx(individual, rel=1e-9, abs=1e-6), (n, agent)
            assert step.rewards[agent] == pytest.approx(
                info["group_reward"] + info["individual_reward"], rel=1e-12, abs=1e-9
            )
            totals[agent] += info["group_reward"]
            expected_totals[agent] += group
    for agent in robots:
        assert totals[agent] == pytest.approx(expected_totals[agent], rel=1e-9, abs=1e-6)


@pytest.mark.parametrize("case", range(len(CASES)), ids=[f"{c[1]}-{c[2]['fire']}-seed{c[0]}" for c in CASES])
def test_group_return_of_the_episode_is_the_sum_of_the_group_formula(episodes, case: int) -> None:
    episode = episodes[case]
    last = episode.steps[-1]
    reported = next(info["episode_group_return"] for info in last.infos.values() if info["episode_over"])
    mine = [t for t in episode.ticks() if any(a != "fire" for a in t.agents)]
    assert reported == pytest.approx(sum(group_of(t, episode.variant) for t in mine), rel=1e-9, abs=1e-6)


ADVERSARIAL = [k for k, c in enumerate(CASES) if c[2]["fire"] == "adversary"]


def check_fire_deliveries(episode: Episode) -> int:
    """The fire's reward is 0 between its decisions and, at a decision or the episode's end, all of
    eq. 10 owed since the last one; returns the number of deliveries."""
    owed, total, decisions = 0.0, 0.0, 0
    for n, step in enumerate(episode.steps):
        if "fire" not in step.rewards:
            break
        owed += sum(fire_of(t) for t in step.ticks if "fire" in t.agents)
        info = step.infos["fire"]
        ended = step.terminations["fire"] or step.truncations["fire"]
        assert info["group_reward"] == 0.0
        assert step.rewards["fire"] == pytest.approx(info["individual_reward"], abs=1e-9)
        if info["needs_action"] or ended:  # a decision (or the end): everything owed is paid now
            assert step.rewards["fire"] == pytest.approx(owed, rel=1e-9, abs=1e-6), n
            owed = 0.0
            decisions += 1
        else:
            assert step.rewards["fire"] == 0.0, n
        total += step.rewards["fire"]
    assert owed == 0.0
    expected_total = sum(fire_of(t) for t in episode.ticks() if "fire" in t.agents)
    assert total == pytest.approx(expected_total, rel=1e-9, abs=1e-6)
    return decisions


ADVERSARIAL = [k for k, c in enumerate(CASES) if c[2]["fire"] == "adversary"]


@pytest.mark.parametrize("case", ADVERSARIAL, ids=[f"{CASES[k][1]}-seed{CASES[k][0]}" for k in ADVERSARIAL])
def test_fire_rewards_are_held_until_its_next_decision_and_sum_to_eq_10(episodes, case: int) -> None:
    episode = episodes[case]
    assert episode.first_infos["fire"]["needs_action"]  # the first source is due at t = 0
    decisions = check_fire_deliveries(episode)
    assert decisions >= 2


FIRE_TABLE = [
    # (health, eq. 10's evacuation reward)
    (0.0, 0.0),
    (1.0, 5.0),
    (10.0, 50.0),
    (19.0, 95.0),
    (20.0, 100.0),  # the peak
    (21.0, 98.75),
    (40.0, 75.0),
    (60.0, 50.0),
    (99.0, 1.25),
    (100.0, 0.0),
]


def _fire_reward_of_one_evacuee(env, health: float) -> float:
    """What the env's compiled tally (kernels.tally_events) credits the fire agent for one person
    leaving with ``health``."""
    n_robots = env.sim.n_robots
    pending = np.zeros((n_robots + 1, 2))
    live = np.ones(n_robots + 1, dtype=np.bool_)
    K.tally_events(
        env._tally_weights,
        pending,
        live,
        np.zeros(1),
        False,
        np.array([PersonEvent.EVACUATED], dtype=np.int8),
        np.array([-1], dtype=np.int32),
        np.array([0], dtype=np.int8),
        np.zeros((1, n_robots), dtype=np.bool_),
        np.array([health]),
        np.array([PersonStatus.EVACUATED], dtype=np.int8),
        np.array([-1], dtype=np.int32),
        np.zeros(n_robots, dtype=np.bool_),
        np.zeros(n_robots, dtype=np.bool_),
    )
    return float(pending[n_robots, 1])


@pytest.mark.parametrize(("health", "reward"), FIRE_TABLE)
def test_fire_evacuation_reward_peaks_at_health_20(health: float, reward: float) -> None:
    env = firescape.parallel_env(fire="adversary", **SMALL)
    assert _fire_reward_of_one_evacuee(env, health) == pytest.approx(reward)
    assert fire_evacuation_reward(health) == pytest.approx(reward)  # the reference used above


def test_fire_evacuation_reward_is_largest_at_health_20() -> None:
    env = firescape.parallel_env(fire="adversary", **SMALL)
    healths = np.linspace(0.5, 100.0, 200)
    values = [_fire_reward_of_one_evacuee(env, float(h)) for h in healths]
    assert max(values) <= _fire_reward_of_one_evacuee(env, 20.0) == pytest.approx(100.0)


def _wall_cell_action(env) -> dict:
    """A fire action aimed at the centre of a wall cell on floor 1 (always invalid)."""
    b = env.building
    rows, cols = np.nonzero(b.cells[0] == CellType.WALL)
    r, c = int(rows[len(rows) // 2]), int(cols[len(cols) // 2])
    x, y = (c + 0.5) * b.cell_size_m, (r + 0.5) * b.cell_size_m
    return {"floor": 0, "position": np.array([x / b.width_m * 2 - 1, y / b.depth_m * 2 - 1], np.float32)}


@pytest.mark.parametrize("variant", ["basic", "optimized"])
def test_fire_placed_on_a_wall_in_training_makes_no_fire_and_costs_200(variant: str) -> None:
    episode = play(5, variant, fire_policy=_wall_cell_action, fire="adversary", training=True)
    ticks = episode.ticks()
    placements = sum(s.infos["fire"]["needs_action"] for s in episode.steps if "fire" in s.infos)
    placements += int(episode.first_infos["fire"]["needs_action"])
    invalid = sum(t.invalid_placements for t in ticks)
    assert invalid >= 2 and invalid == placements - int(episode.steps[-1].infos["fire"]["needs_action"])
    paid = sum(s.rewards["fire"] for s in episode.steps if "fire" in s.rewards)
    others = sum(fire_of(t) - FIRE_INVALID * t.invalid_placements for t in ticks if "fire" in t.agents)
    assert paid == pytest.approx(others + invalid * FIRE_INVALID, rel=1e-9, abs=1e-6)
    check_fire_deliveries(episode)


def test_fire_on_a_wall_outside_training_is_relocated_without_penalty() -> None:
    env = firescape.parallel_env(fire="adversary", training=False, **SMALL)
    log = record_ticks(env)
    env.reset(seed=5)
    seed_action_spaces(env, 5)
    actions = sample_actions(env)
    actions["fire"] = _wall_cell_action(env)
    env.step(actions)
    assert len(env.sim.sources) == 1 and env.sim.sources[0].outcome.name == "RELOCATED"
    assert sum(t.invalid_placements for t in log) == 0


def test_an_invalid_placement_in_training_burns_nothing_and_is_paid_at_the_next_decision() -> None:
    env = firescape.parallel_env(fire="adversary", training=True, **SMALL)
    log = record_ticks(env)
    env.reset(seed=5)
    seed_action_spaces(env, 5)
    actions = sample_actions(env)
    actions["fire"] = _wall_cell_action(env)
    _, rewards, _, _, infos = env.step(actions)
    assert env.sim.sources == [] and not env.sim.burning.any()
    assert sum(t.invalid_placements for t in log) == 1
    while not infos["fire"]["needs_action"]:  # not paid before the fire's next decision
        assert rewards["fire"] == 0.0
        _, rewards, _, _, infos = env.step(sample_actions(env))
    expected = sum(fire_of(t) for t in log)
    assert expected <= FIRE_INVALID + 1e-9 or any(t.evacuated_health for t in log)
    assert rewards["fire"] == pytest.approx(expected, rel=1e-9, abs=1e-6)
