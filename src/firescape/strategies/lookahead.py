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
"""

from __future__ import annotations

from dataclasses import dataclass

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


class LookaheadStrategy:
    """The planner's robots that, every window, try alternatives by rollouts and keep the best."""

    name = "lookahead"
    robots_present = True

    def __init__(
        self,
        settings: LookaheadSettings | None = None,
        planner: PlannerSettings | None = None,
        rollout_planner: PlannerSettings | None = None,
    ) -> None:
        self.settings = settings or LookaheadSettings()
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
        return self.settings.futures == 0 or not self.settings.resample_sources

    def reset(self, sim: Simulation) -> None:
        if sim.fire.mode == FireMode.EXTERNAL and self.needs_fire_future:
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
                fork.resample_future(seed, sources=self.settings.resample_sources)
            while not fork.done and fork.tick < until_tick:
                _act(fork, planner, chosen)
                fork.advance(max_ticks=min(planner.ticks_to_next_act(fork), until_tick - fork.tick))
            while not fork.done:
                planner.act(fork)
                fork.advance(max_ticks=planner.ticks_to_next_act(fork))
            result = fork.result()
            total += 100.0 * result.survival_rate + result.global_health
        return total / max(1, len(futures))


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
