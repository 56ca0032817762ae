"""The planner's robots with decision-time lookahead (the rollout algorithm over the planner,
:mod:`firescape.strategies.planner`).

Every ``window_s`` seconds each live robot, in turn, tries a few alternatives to what the planner would
tell it for the next window: drive to each way out of its floor (exits, stair doors) with that way's
command, or to one of the ``fetch_candidates`` nearest people on its floor who are in no team. Each
alternative (with the choices already made for the robots before it) is scored by forking the
simulation (:meth:`Simulation.fork`), playing the window with it and the rest of the episode with
the planner, and taking ``100 * survival + global health`` at the end; the robot keeps the planner's own
decision unless an alternative scores higher. The planner is always among the candidates, so on the futures
it scores, the chosen plan is never worse than the planner's (Bertsekas' cost-improvement property).

``futures`` says which futures the rollouts see. With ``futures = 0`` they see the true one (the
fork goes on exactly as the episode will: the fire's spread, the sources still to come and every
person's random choices): an oracle, an upper bound on what the robots' decisions can add, not a
strategy a robot could follow. With ``futures = M > 0`` each alternative is scored on the mean of
``M`` sampled futures (new spread and behaviour draws, and every source still to come at a random
valid cell of a random floor), the same ``M`` for every alternative of a decision, seeded from the
episode's seed and the tick: what a planner that knows the building, the people and today's fire, but
not the future, can do. With ``resample_sources`` off, a level's sources still to come stay where the
level puts them (a planner that knows the level file but not how the fire spreads); ``margin`` asks an
alternative to beat the best so far by more than that many score points, against choosing by noise.

Against external fire (a fire agent's) a sampled future draws the sources still to come at random
valid cells; with a ``source_sampler`` (:class:`SourceSampler`, given by a caller above this layer,
e.g. a trained fire agent's policy sampled in each rollout) each rollout asks it instead wherever a
source is due, so the rollouts foresee that fire, not a uniform one.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from firescape.sim.fire import FireMode
from firescape.sim.simulation import Simulation
from firescape.sim.state import PersonStatus
from firescape.strategies.planner import PlannerSettings, PlannerStrategy

_Target = tuple[float, float, int]  # x_m, y_m, command


@dataclass
class LookaheadSettings:
    """Knobs of the lookahead robots (ours)."""

    window_s: float = 10.0  # how long a chosen alternative is held before the robots choose again
    futures: int = 3  # sampled futures per alternative; 0: the true future (an oracle)
    fetch_candidates: int = 3  # the nearest people in no team a robot may drive to instead
    margin: float = 0.0  # an alternative must beat the best so far by more than this (score points)
    resample_sources: bool = True  # sampled futures draw a level's sources still to come anew


class SourceSampler(Protocol):
    """Where a rollout's fire source goes, for external fire: called whenever a source is due in
    a rollout of a sampled future."""

    def __call__(self, sim: Simulation, seed: int) -> tuple[int, float, float]:
        """``(floor, x_m, y_m)`` asked for the source due now on ``sim`` (a rollout's fork; an invalid
        cell goes where the simulator puts it), its random draws made from ``seed``."""
        ...


class LookaheadStrategy:
    """The planner's robots that, every window, try alternatives by rollouts and keep the best;
    ``source_sampler``: who places external fire's sources in the rollouts (default: random cells)."""

    name = "lookahead"
    robots_present = True

    def __init__(
        self,
        settings: LookaheadSettings | None = None,
        planner: PlannerSettings | None = None,
        rollout_planner: PlannerSettings | None = None,
        source_sampler: SourceSampler | None = None,
    ) -> None:
        self.settings = settings or LookaheadSettings()
        self.source_sampler = source_sampler
        if self.settings.window_s <= 0 or self.settings.futures < 0 or self.settings.fetch_candidates < 0:
            raise ValueError(
                f"LookaheadSettings: window_s must be > 0 and the counts >= 0, got {self.settings}"
            )
        self.planner = PlannerStrategy(planner)
        # the planner's robots of the rollouts (default: the same as the robots' own); e.g. the demo
        # recorder's planner acts at every env decision, its rollouts' every act_every_ticks
        self._rollout_planner = rollout_planner
        self.overrides_chosen = 0  # alternatives chosen over the planner's decision, this episode
        self.decisions = 0  # robot decisions made, this episode
        self.expected_score = float("nan")  # the chosen plan's score at the last decision

    @property
    def needs_fire_future(self) -> bool:
        """Whether the rollouts need the fire's sources still to come from the simulation itself
        (the true future, or a level's sources kept): such robots cannot play against external
        fire (a fire agent, a worst-case search), whose sources are chosen as the episode goes."""
        if self.settings.futures == 0:
            return True
        return not self.settings.resample_sources and self.source_sampler is None

    def reset(self, sim: Simulation) -> None:
        external = sim.fire.mode == FireMode.EXTERNAL
        if self.source_sampler is not None and not (external and self.settings.futures):
            raise ValueError(
                f"{self.name}: a source sampler places external fire's sources (a fire agent's) in sampled "
                f"futures; this episode's fire is {sim.fire.mode.name.lower()} with "
                f"{self.settings.futures} futures"
            )
        if external and self.needs_fire_future:
            raise ValueError(
                f"{self.name}: against external fire (a fire agent) the sources still to come are not "
                "known, so rollouts on the true future (lookahead-oracle) or with the sources kept cannot be "
                "played; 'lookahead' draws them at random"
            )
        self.planner.reset(sim)
        self._chosen: dict[int, _Target] = {}
        self._plan_tick = 0
        self._window_ticks = max(1, int(round(self.settings.window_s / sim.config.dt_s)))
        self.overrides_chosen = 0
        self.decisions = 0
        self.expected_score = float("nan")

    def act(self, sim: Simulation) -> None:
        if sim.tick >= self._plan_tick:
            self._chosen = self._plan(sim, sim.tick + self._window_ticks)
            self._plan_tick = sim.tick + self._window_ticks
        _act(sim, self.planner, self._chosen)

    def ticks_to_next_act(self, sim: Simulation) -> int:
        return max(1, min(self.planner.ticks_to_next_act(sim), self._plan_tick - sim.tick))

    # ------------------------------------------------------------------ planning
    def _plan(self, sim: Simulation, until_tick: int) -> dict[int, _Target]:
        futures = [self._future_seed(sim, k) for k in range(self.settings.futures)]
        chosen: dict[int, _Target] = {}
        best = self._score(sim, chosen, until_tick, futures)
        for robot in range(sim.n_robots):
            if not sim.robot_alive[robot]:
                continue
            self.decisions += 1
            pick = None
            for target in self._candidates(sim, robot):
                score = self._score(sim, {**chosen, robot: target}, until_tick, futures)
                if score > best + self.settings.margin:
                    best, pick = score, target
            if pick is not None:
                chosen[robot] = pick
                self.overrides_chosen += 1
        self.expected_score = best
        return chosen

    @staticmethod
    def _future_seed(sim: Simulation, k: int) -> int:
        return int(np.random.SeedSequence([sim._seed, sim.tick, k, 0x100C]).generate_state(1)[0])

    def _candidates(self, sim: Simulation, robot: int) -> list[_Target]:
        out: list[_Target] = list(self.planner.way_targets(sim, robot))
        free = np.flatnonzero(
            (sim.people_status == PersonStatus.ACTIVE) & (sim.people_floor == robot) & (sim.people_team < 0)
        )
        if len(free) and self.settings.fetch_candidates:
            gap = np.hypot(*(sim.people_pos[free] - sim.robot_pos[robot]).T)
            command = int(sim.robot_command[robot])
            for p in free[np.argsort(gap, kind="stable")[: self.settings.fetch_candidates]]:
                out.append((float(sim.people_pos[p, 0]), float(sim.people_pos[p, 1]), command))
        return out

    def _score(
        self, sim: Simulation, chosen: dict[int, _Target], until_tick: int, futures: list[int]
    ) -> float:
        total = 0.0
        for seed in futures or [None]:
            fork, planner = sim.fork(self.planner)
            if self._rollout_planner is not None:
                planner.settings = self._rollout_planner
            if seed is not None:
                # with a sampler the fork stays external: the sampler places its sources below
                sampled = self.source_sampler is not None
                fork.resample_future(seed, sources=self.settings.resample_sources and not sampled)
            while not fork.done and fork.tick < until_tick:
                self._place_due(fork, seed)
                _act(fork, planner, chosen)
                fork.advance(max_ticks=min(planner.ticks_to_next_act(fork), until_tick - fork.tick))
            while not fork.done:
                self._place_due(fork, seed)
                planner.act(fork)
                fork.advance(max_ticks=planner.ticks_to_next_act(fork))
            result = fork.result()
            total += 100.0 * result.survival_rate + result.global_health
        return total / max(1, len(futures))

    def _place_due(self, fork: Simulation, future: int | None) -> None:
        """The sources due now on a rollout's ``fork``, placed where the source sampler says (its
        draws seeded from the future's seed, the tick and the source's place in the tick)."""
        if self.source_sampler is None or future is None:
            return
        k = 0
        while fork.fire_due:
            seed = int(np.random.SeedSequence([future, fork.tick, k, 0x50C]).generate_state(1)[0])
            floor, x_m, y_m = self.source_sampler(fork, seed)
            fork.place_fire(floor, x_m, y_m)
            k += 1


def _act(sim: Simulation, planner: PlannerStrategy, chosen: dict[int, _Target]) -> None:
    planner.act(sim)
    for robot, (x_m, y_m, command) in chosen.items():
        if sim.robot_alive[robot]:
            sim.set_robot_target(robot, x_m, y_m)
            sim.set_robot_command(robot, command)


# the two named strategies: ``lookahead`` scores each alternative on sampled futures (it knows the
# present, not the future); ``lookahead-oracle`` on the episode's true future (an upper bound on what
# robot decisions can add over the planner, not a strategy a robot could follow)


class Lookahead(LookaheadStrategy):
    """``lookahead``: rollouts on three sampled futures."""

    name = "lookahead"

    def __init__(self) -> None:
        super().__init__(LookaheadSettings(futures=3))


class LookaheadOracle(LookaheadStrategy):
    """``lookahead-oracle``: rollouts on the episode's true future."""

    name = "lookahead-oracle"

    def __init__(self) -> None:
        super().__init__(LookaheadSettings(futures=0))
