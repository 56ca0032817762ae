"""firescape: guidance robots against a building fire, as a PettingZoo ``ParallelEnv``.

======================  ==================================================================
Import                  ``firescape.parallel_env(**config)`` / ``firescape.env(**config)`` (AEC)
Agents                  ``robot_0``, ``robot_1``, ``robot_2`` (+ ``fire`` with fire="adversary")
Robot action space      ``Dict(target=Box(-1, 1, (2,)), command=Discrete(3))``
Fire action space       ``Dict(floor=Discrete(F), position=Box(-1, 1, (2,)))``
Observation space       ``Dict(grid=Box(0, 1, (F, 3, G, G)), vector=Box(-1, 1, (D,)))``
State space             ``Box(-1, 1, (D_state,))``
======================  ==================================================================

A building burns (docs/design.md §1); its people, who do not know the building, look for the way out. One
robot per floor (``robot_k`` on floor k + 1) can lead them: people who see it follow it, and leave
it for a door that matches its command. The robots share the group reward; an optional
adversarial ``fire`` agent places the fire sources.

Decisions are event-driven (docs/design.md §2.1): ``step()`` advances the simulator tick by tick until some
robot reaches its target or comes within 1 m of fire, a robot has gone ``max_decision_interval_s``
without a decision, a robot is destroyed, a fire source is due (fire="adversary"), or the episode
ends. Every live robot acts at every step (``infos[agent]["needs_action"]`` is True); the fire
agent's action is used only when a source is due (``needs_action`` True), otherwise ignored.
Rewards that arrive between an agent's decisions are summed into the reward of its next decision
(or of the episode's end).

Actions
    Robots: ``target`` is the point (x, y) on the robot's floor, scaled from [-1, 1] to the floor's
    extent; a target near a stairwell's centre goes into the stairwell (eq. 2), then to the nearest
    cell of the robot's area. ``command`` is 0 exit, 1 downstairs, 2 upstairs (ignored with
    robot_command="auto": exit on floor 1, downstairs above). Fire: ``floor`` (0-based) and
    ``position`` (x, y) in [-1, 1] over the floor; the source snaps to the cell centre (eq. 8-9).
    An action outside its space (missing key, wrong shape, NaN, out of range) raises ``ValueError``
    naming the agent.

Observations
    ``grid``: per floor three G x G channels covering the whole floor: walls, flames, exits (a cell
    of the grid is set if any building cell it covers is). ``vector`` (values in [-1, 1]): for every
    person (x, y, floor, inside), for every robot (x, y, floor, alive), the team size of each robot
    (/ population), elapsed time (/ 300 s), for every fire source slot (x, y, floor, placed; there
    are max(the level's sources, ``sim.fire_sources``) slots, so the shape is the same on every
    level), the burning fraction of each floor; robots add a one-hot of their own floor (all robots see the
    same world) and, with ``route_features="door_deadlines"`` (ours), two values per stair door: how
    long a team there may still take it and get out ahead of the fire, and its onward route under
    today's flames (``firescape.env.route_features``); ``route_features="greedy_plan"`` (ours) adds,
    after those, what the planner's scripted robots (``firescape.strategies.planner``, planning alongside but
    moving nothing) would tell this robot now: its target (x, y) and a one-hot of its command (exit,
    downstairs, upstairs), so that a learner can start from the scripted plan and learn where to depart
    from it. Positions map the floor's extent to [-1, 1],
    floors 1..F to [-1, 1]; absent things are zeros. ``state()`` is the fire agent's vector plus
    every floor's flame grid, flattened.

Rewards (all weights in ``RewardWeights``; per-frame terms are scaled by dt / 0.02)
    Group, every robot: basic (eq. 3) evacuated +health+300, died -200; optimized (eq. 5)
    evacuated +health+200, died -300, successful navigation +health. Individual, robot of floor f:
    -0.01 per frame per person still on floor f; encounters fire -100; optimized (eq. 6) also
    destroyed by fire -20 and successful navigation +10 x health x followers. A navigation is a
    follower handed off by its robot: with ``navigation_credit: once_toward_exit`` (the default) it
    is paid only when it moves the person toward the way out (out through an exit, or down a
    stairwell; "upstairs" never: the shipped and generated buildings have their exits on the ground
    floor) and at most once per person and robot; ``paper`` pays every hand-off the paper's term
    counts. ``rewards[agent]`` is
    group + individual; ``infos[agent]`` has ``group_reward`` and ``individual_reward`` apart.
    Fire agent (eq. 10): invalid placement -200, death -200, evacuation +5 x health for
    0 < health <= 20, +1.25 x (100 - health) above.

Termination
    When everyone is out or dead, every agent terminates; at the 300 s limit every agent is
    truncated (as at step ``max_cycles`` when set); a robot destroyed by fire terminates alone and
    leaves ``agents``. If every robot is destroyed and no fire agent is left, the step plays the
    episode out and credits the group's later rewards to the robots' last step (posthumous credit).
    ``firescape.vector_env`` steps many of these envs at once (``firescape.env.vector``).

Infos (the same keys for every agent at every step, each a bool or a float, so that clients which
build fixed info specs from the first reset, such as TorchRL's ``PettingZooWrapper``, accept them)
    ``needs_action``, ``group_reward``, ``individual_reward``, ``t_s`` (simulated time), and
    ``episode_over``: True at the agent's last step (the episode's end, or its robot destroyed),
    when ``episode_<metric>`` hold that episode's metrics as they stand then (``smoke_deaths``,
    ``fire_deaths``, ``survival_rate``, ``evacuation_time_s``, ``remaining_health``,
    ``global_health``, ``duration_s``, ``spread_fires``, ``difficulty``, ``spread_at_120_s``,
    ``difficulty_h_120``, ``evacuated``,
    ``population``, and the group return R as ``episode_group_return``); before that they are 0.0.
    ``episode_metrics(info)`` gives them as one dict (None before the end). A mean over nobody
    (``evacuation_time_s`` when no one got out) is NaN, as in ``EpisodeResult``.

Rendering
    ``render_mode="rgb_array"``: ``render()`` returns an H x W x 3 uint8 picture of every floor
    side by side. ``render_mode="human"``: the same picture in a Matplotlib window, updated at each
    ``render()`` (which returns None); where Matplotlib has no interactive backend (no display),
    the env warns once that nothing is shown and what to use instead.

Box-only clients
    ``firescape.env.flatten_env(env)`` (``firescape.env.flat``) turns the Dict spaces into Box
    spaces (SuperSuit and other Box-only wrappers accept it); see that module.

Arguments (``EnvConfig``)
    building=None (file or Building; None = default), fire="random"|"adversary"|"level"|"none", level="L3",
    reward="optimized"|"basic", robot_command="learned"|"auto", training=True (an invalid fire
    placement is penalised and makes no fire; False relocates it), population=None,
    render_mode=None|"rgb_array"|"human", max_decision_interval_s=10.0, grid_size=40, max_cycles=None
    (truncate every agent after that many steps, PettingZoo's convention),
    navigation_credit="once_toward_exit"|"paper", route_features="none"|"door_deadlines"|"greedy_plan",
    robot_driver=None|"none"|"greedy"|"planner"|... (ours, with fire="adversary": a scripted strategy
    drives the robots inside ``step()``'s tick loop, as the evaluation runner plays it, and ``fire`` is
    the env's only agent: each step places the due source and plays on to the next one, or to the
    episode's end), rewards=RewardWeights (or a dict), sim=SimConfig (or a dict).

Version history
    v0: first release.
"""

from __future__ import annotations

import math
import warnings
from typing import Any

import gymnasium
import numpy as np
from pettingzoo import ParallelEnv
from pettingzoo.utils.conversions import parallel_to_aec

from firescape.building import default_building, load_building
from firescape.building.model import Building, CellType
from firescape.env.config import EnvConfig, FireControl, NavigationCredit, RobotCommandMode, RouteFeatures
from firescape.env.observation import fill_flame_grid, fill_world_vector
from firescape.env.route_features import DoorDeadlines
from firescape.sim import kernels as K
from firescape.sim.fire import FireMode, FireScenario, PlacementOutcome
from firescape.sim.simulation import EPISODE_METRICS, EventTally, Simulation
from firescape.sim.state import Command, PersonStatus
from firescape.strategies import SCRIPTED
from firescape.strategies.planner import PlannerSettings, PlannerStrategy

FRAME_S = 0.02  # the paper's frame
GREEDY_PLAN_SIZE = 2 + len(Command)  # route_features="greedy_plan": target (x, y), one-hot command
_NON_INTERACTIVE_BACKENDS = {"agg", "cairo", "pdf", "pgf", "ps", "svg", "template"}
# the episode's metrics in every info, as flat floats (0.0 until ``episode_over``)
EPISODE_KEYS = (*EPISODE_METRICS, "group_return")
EPISODE_PREFIX = "episode_"


def episode_metrics(info: dict[str, Any]) -> dict[str, float] | None:
    """The episode's metrics out of one agent's info (``group_return`` and the metrics of
    ``EpisodeResult.as_row``, without the prefix), or None before that agent's last step."""
    if not info.get("episode_over", False):
        return None
    return {key: info[EPISODE_PREFIX + key] for key in EPISODE_KEYS}


class FirescapeEnv(ParallelEnv):
    """The parallel environment; see the module docstring."""

    metadata = {"name": "firescape_v0", "render_modes": ["human", "rgb_array"], "is_parallelizable": True}

    def __init__(self, config: EnvConfig | None = None, **kwargs: Any) -> None:
        if config is not None and kwargs:
            raise ValueError("pass either an EnvConfig or keyword arguments, not both")
        self.config = config if config is not None else EnvConfig.from_kwargs(**kwargs)
        cfg = self.config
        self.render_mode = cfg.render_mode
        if isinstance(cfg.building, Building):
            self.building = cfg.building
        else:
            self.building = load_building(cfg.building) if cfg.building else default_building()
        self.weights = cfg.rewards.resolved(cfg.reward)
        mode = {
            FireControl.ADVERSARY: FireScenario(FireMode.EXTERNAL),
            FireControl.RANDOM: FireScenario(FireMode.RANDOM),
            FireControl.LEVEL: FireScenario.from_name(cfg.level),
            FireControl.NONE: FireScenario(FireMode.NONE),
        }[cfg.fire]
        # a scripted robot driver (robot_driver) moves the robots inside step()'s tick loop
        self._driver = SCRIPTED[cfg.robot_driver]() if cfg.robot_driver is not None else None
        self.sim = Simulation(
            self.building,
            config=cfg.sim,
            fire=mode,
            robots=self._driver.robots_present if self._driver is not None else True,
            population=cfg.population,
            training=cfg.training,
        )
        b = self.building
        self.n_floors = b.n_floors
        driven = self._driver is not None
        self.robot_agents = [] if driven else [f"robot_{k}" for k in range(self.sim.n_robots)]
        self.possible_agents = self.robot_agents + (["fire"] if cfg.fire == FireControl.ADVERSARY else [])
        self.agents: list[str] = []
        self._grid_index, self._static_grid = self._grid_mapping()
        # as many source slots as any fire mode of this config places, so that a policy trained on
        # random or adversarial fire sees observations of the same shape on every level
        self._source_slots = max(self.sim.fire_slots, self.sim.config.fire_sources)
        n, r, s = self.sim.n_people, self.sim.n_robots, self._source_slots
        self._world_dim = 4 * n + 4 * r + r + 1 + 4 * s + self.n_floors
        routed = cfg.route_features in (RouteFeatures.DOOR_DEADLINES, RouteFeatures.GREEDY_PLAN)
        self._door_deadlines = DoorDeadlines(b) if routed else None
        planned = cfg.route_features == RouteFeatures.GREEDY_PLAN
        self._planner = PlannerStrategy(PlannerSettings(act_every_ticks=1)) if planned else None
        robot_extra = self.n_floors + (self._door_deadlines.size if self._door_deadlines is not None else 0)
        robot_extra += GREEDY_PLAN_SIZE if planned else 0
        grid_shape = (self.n_floors, 3, cfg.grid_size, cfg.grid_size)
        grid_box = gymnasium.spaces.Box(0.0, 1.0, grid_shape, np.float32)
        self._obs_spaces = {
            a: gymnasium.spaces.Dict(
                {
                    "grid": grid_box,
                    "vector": gymnasium.spaces.Box(
                        -1.0, 1.0, (self._world_dim + (robot_extra if a != "fire" else 0),), np.float32
                    ),
                }
            )
            for a in self.possible_agents
        }
        robot_action = gymnasium.spaces.Dict(
            {
                "target": gymnasium.spaces.Box(-1.0, 1.0, (2,), np.float32),
                "command": gymnasium.spaces.Discrete(3),
            }
        )
        self._act_spaces: dict[str, gymnasium.Space] = {a: robot_action for a in self.robot_agents}
        if "fire" in self.possible_agents:
            self._act_spaces["fire"] = gymnasium.spaces.Dict(
                {
                    "floor": gymnasium.spaces.Discrete(self.n_floors),
                    "position": gymnasium.spaces.Box(-1.0, 1.0, (2,), np.float32),
                }
            )
        self.state_space = gymnasium.spaces.Box(
            -1.0, 1.0, (self._world_dim + self.n_floors * cfg.grid_size * cfg.grid_size,), np.float32
        )
        self._scale = np.array([b.width_m, b.depth_m])
        self._extent = (float(b.width_m), float(b.depth_m))
        w = self.weights
        weights = np.zeros(K.TW_SIZE)
        weights[K.TW_EVACUATED_BONUS] = w.evacuated_bonus
        weights[K.TW_DEATH_PENALTY] = w.death_penalty
        weights[K.TW_NAVIGATION_GROUP] = w.navigation_group
        weights[K.TW_NAVIGATION_INDIVIDUAL] = w.navigation_individual
        weights[K.TW_ENCOUNTER_FIRE] = w.encounter_fire
        weights[K.TW_DESTROYED] = w.destroyed
        weights[K.TW_FIRE_DEATH] = w.fire_death
        weights[K.TW_FIRE_PEAK_HEALTH] = w.fire_peak_health
        weights[K.TW_FIRE_LOW_SLOPE] = w.fire_low_health_slope
        weights[K.TW_FIRE_HIGH_SLOPE] = w.fire_high_health_slope
        weights[K.TW_INITIAL_HEALTH] = self.sim.config.initial_health
        once = self.config.navigation_credit == NavigationCredit.ONCE_TOWARD_EXIT
        weights[K.TW_NAVIGATION_ONCE_TOWARD_EXIT] = 1.0 if once else 0.0
        self._tally_weights = weights
        # pending rewards (group, individual): a row per robot, then the fire agent's
        self._row = {a: k for k, a in enumerate(self.robot_agents)} | {"fire": self.sim.n_robots}
        self._pending = np.zeros((self.sim.n_robots + 1, 2))
        self._group_total = np.zeros(1)
        self._live = np.zeros(self.sim.n_robots + 1, dtype=np.bool_)

    @property
    def _group_return(self) -> float:
        """The sum of this episode's group rewards so far (R of eq. 12)."""
        return float(self._group_total[0])

    @property
    def source_slots(self) -> int:
        """Fire-source slots in the observation vector (the same for every level of a config)."""
        return self._source_slots

    # ------------------------------------------------------------------ spaces
    def observation_space(self, agent: str) -> gymnasium.Space:
        """The same (cached) space object at every call."""
        return self._obs_spaces[agent]

    def action_space(self, agent: str) -> gymnasium.Space:
        """The same (cached) space object at every call."""
        return self._act_spaces[agent]

    # ------------------------------------------------------------------ episode
    def reset(self, seed: int | None = None, options: dict | None = None):
        if seed is None:
            seed = int(np.random.SeedSequence().entropy % (2**31))
        self._seed = int(seed)
        self.sim.reset(self._seed)
        self.agents = list(self.possible_agents)
        self._last_decision_t = np.zeros(self.sim.n_robots)
        self._pending[:] = 0.0
        self._group_total[:] = 0.0
        self._sources_seen = -1
        self._cycles = 0
        self._set_live()
        if self._door_deadlines is not None:
            level = self.sim.fire.level
            self._door_deadlines.reset(
                level.spread_rate_per_s if level is not None else self.sim.config.spread_rate_per_s
            )
        if self._planner is not None:
            self._planner.reset(self.sim)
        if self._driver is not None:
            self._driver.reset(self.sim)
        elif self.config.robot_command == RobotCommandMode.AUTO:
            for r in range(self.sim.n_robots):
                self.sim.set_robot_command(r, Command.EXIT if r == 0 else Command.DOWNSTAIRS)
        obs = self._observations()
        infos = {a: self._info(a, 0.0, 0.0) for a in self.agents}
        return obs, infos

    def step(self, actions: dict[str, Any]):
        if not self.agents:
            raise RuntimeError("step() after the episode ended: call reset()")
        sim = self.sim
        for agent in self.agents:
            if agent not in actions:
                raise ValueError(
                    f"{agent}: no action given (every live agent must send one, even when unused)"
                )
        if self._driver is not None:
            return self._step_driven(actions)
        # check every action before any is applied, so a refused step changes nothing
        learned = self.config.robot_command == RobotCommandMode.LEARNED
        robot_moves = []
        for k, agent in enumerate(self.robot_agents):
            if agent in self.agents:
                target = _vector(agent, actions[agent], "target", 2)
                command = _discrete(agent, actions[agent], "command", 3) if learned else None
                robot_moves.append((k, target, command))
        fire_move = None
        if "fire" in self.agents:
            fire_move = (
                _discrete("fire", actions["fire"], "floor", self.n_floors),
                _vector("fire", actions["fire"], "position", 2),
            )
        width, depth = self._extent
        for k, (tx, ty), command in robot_moves:
            x, y = (tx + 1.0) * 0.5 * width, (ty + 1.0) * 0.5 * depth
            sim.set_robot_target(k, min(x, width - 1e-6), min(y, depth - 1e-6))
            if command is not None:
                sim.set_robot_command(k, command)
            self._last_decision_t[k] = sim.t_s
        if fire_move is not None and sim.fire_due:
            self._place_fire(*fire_move)
        frame_scale = sim.config.dt_s / FRAME_S
        active_before = sim.active_ticks_per_floor.copy()
        max_interval = self.config.max_decision_interval_s
        tally = EventTally(self._tally_weights, self._pending, self._live, self._group_total)
        while True:
            # every tick after which the checks below would all pass runs inside one compiled call,
            # which adds the rewards of each tick's events (kernels.tally_events)
            sim.advance(self._last_decision_t, max_interval, tally=tally)
            if sim.done or sim.fire_due or sim.had_robot_events:
                break
            live = sim.robot_alive
            if np.any(live & (sim.t_s - self._last_decision_t >= self.config.max_decision_interval_s - 1e-9)):
                break
        # the per-frame term: -rate for every person walking on the robot's floor, every frame
        walked = sim.active_ticks_per_floor - active_before
        for k, agent in enumerate(self.robot_agents):
            if agent in self.agents:
                self._pending[k, 1] -= self.weights.rate_per_frame * frame_scale * walked[k]
        if not sim.done and not sim.robot_alive.any() and "fire" not in self.agents:
            # every robot is gone and no agent is left to act: play the episode out, crediting the
            # group's later rewards to the robots' last step (posthumous credit)
            posthumous = EventTally(self._tally_weights, self._pending, self._live, self._group_total, True)
            while not sim.done:
                sim.advance(tally=posthumous)
        return self._end_step()

    def _step_driven(self, actions: dict[str, Any]):
        """``step`` with a scripted robot driver: place the due source, then run the driver's loop
        (the evaluation runner's: ``act`` before each stretch of ticks, every event tick seen) until
        the next source is due or the episode ends, summing the fire agent's rewards of every tick."""
        sim = self.sim
        fire_move = (
            _discrete("fire", actions["fire"], "floor", self.n_floors),
            _vector("fire", actions["fire"], "position", 2),
        )
        if sim.fire_due:
            self._place_fire(*fire_move)
        driver = self._driver
        next_act = getattr(driver, "ticks_to_next_act", None)
        tally = EventTally(self._tally_weights, self._pending, self._live, self._group_total)
        while not (sim.done or sim.fire_due):
            driver.act(sim)
            sim.advance(max_ticks=next_act(sim) if next_act is not None else 1)
            if sim.had_events:
                sim.tally_last_tick(tally)
        return self._end_step()

    def _end_step(self):
        """The step's observations, rewards, terminations, truncations and infos (both step loops)."""
        sim = self.sim
        self._cycles += 1
        cut = not sim.done and self.config.max_cycles is not None and self._cycles >= self.config.max_cycles
        ended = sim.done or cut
        timed_out = cut or (
            ended
            and sim.t_s >= sim.config.max_duration_s - 1e-9
            and np.any(
                (sim.people_status == PersonStatus.ACTIVE) | (sim.people_status == PersonStatus.IN_STAIRS)
            )
        )
        obs = self._observations()
        rewards, terminations, truncations, infos = {}, {}, {}, {}
        result = sim.result() if ended else None
        for agent in self.agents:
            robot = agent != "fire"
            destroyed = robot and not sim.robot_alive[int(agent.split("_")[1])]
            deliver = ended or destroyed or robot or sim.fire_due
            row = self._row[agent]
            g, ind = (float(self._pending[row, 0]), float(self._pending[row, 1])) if deliver else (0.0, 0.0)
            if deliver:
                self._pending[row] = 0.0
            rewards[agent] = float(g + ind)
            terminations[agent] = bool((ended and not timed_out) or destroyed)
            truncations[agent] = bool(timed_out and not destroyed)
            episode = None
            if result is not None or destroyed:
                episode = sim.result().as_row()
                episode["group_return"] = self._group_return
            infos[agent] = self._info(agent, g, ind, episode)
        self.agents = [a for a in self.agents if not (terminations[a] or truncations[a])]
        self._set_live()
        return obs, rewards, terminations, truncations, infos

    def _set_live(self) -> None:
        self._live[:] = False
        for agent in self.agents:
            self._live[self._row[agent]] = True

    # ------------------------------------------------------------------ actions
    def _place_fire(self, floor: int, pos: tuple[float, float]) -> None:
        placement = self.sim.place_fire(floor, *self._fire_position_m(pos))
        if placement.outcome != PlacementOutcome.PLACED:
            self._pending[self._row["fire"], 1] += self.weights.fire_invalid

    def _fire_position_m(self, pos: tuple[float, float]) -> tuple[float, float]:
        """A fire action's position ([-1, 1] over the floor) in metres, as it is placed."""
        width, depth = self._extent
        x, y = (pos[0] + 1.0) * 0.5 * width, (pos[1] + 1.0) * 0.5 * depth
        return min(x, width - 1e-6), min(y, depth - 1e-6)

    def fire_request(self, action: Any) -> tuple[int, float, float]:
        """The ``(floor, x_m, y_m)`` that the fire action ``action`` asks ``place_fire`` for, as
        ``step`` places it (the action checked as ``step`` checks it)."""
        floor = _discrete("fire", action, "floor", self.n_floors)
        return (floor, *self._fire_position_m(_vector("fire", action, "position", 2)))

    def fire_observation(self, sim: Simulation | None = None) -> dict[str, np.ndarray]:
        """The fire agent's observation (``grid``, ``vector``) of ``sim``: by default of this env's own
        simulation (what ``step`` gives the fire agent now), or of another simulation of the same
        building and settings, e.g. a fork of it in a lookahead's rollout."""
        sim = self.sim if sim is None else sim
        grid = self._static_grid.copy()
        fill_flame_grid(grid[:, 1], sim.burning, self._grid_index)
        return {"grid": grid, "vector": self._world_vector(sim)}

    def set_robot_driver(self, driver: Any) -> None:
        """Drive the robots with ``driver`` (a scripted strategy object, e.g. a lookahead with settings
        of its own) in place of the fresh one that ``robot_driver`` named: from the next ``reset``.
        Only on an env built with a ``robot_driver`` that has the same ``robots_present``."""
        if self._driver is None:
            raise ValueError("set_robot_driver: this env has no robot_driver (its robots are agents)")
        if bool(driver.robots_present) != bool(self._driver.robots_present):
            raise ValueError(
                f"set_robot_driver: {type(driver).__name__} has robots_present={driver.robots_present}, "
                f"the env was built for {self._driver.robots_present}"
            )
        self._driver = driver

    # ------------------------------------------------------------------ observations
    def _grid_mapping(self) -> tuple[np.ndarray, np.ndarray]:
        b, g = self.building, self.config.grid_size
        rows = (np.arange(b.rows) * g) // b.rows
        cols = (np.arange(b.cols) * g) // b.cols
        index = (rows[:, None] * g + cols[None, :]).astype(np.int64)
        static = np.zeros((b.n_floors, 3, g, g), dtype=np.float32)
        for f in range(b.n_floors):
            for channel, kind in ((0, CellType.WALL), (2, CellType.EXIT)):
                hit = np.bincount(index[b.cells[f] == kind], minlength=g * g) > 0
                static[f, channel] = hit.reshape(g, g)
        return index, static

    def _flame_grid(self) -> np.ndarray:
        g = self.config.grid_size
        out = np.empty((self.n_floors, g, g), dtype=np.float32)
        fill_flame_grid(out, self.sim.burning, self._grid_index)
        return out

    def _source_block_of(self, sim: Simulation) -> np.ndarray:
        """The observation's block of placed sources: (x, y, floor, 1) per slot, scaled to [-1, 1]."""
        nf, slots = self.n_floors, self._source_slots
        width, depth = float(self._scale[0]), float(self._scale[1])
        block = np.zeros((slots, 4))
        for k, p in enumerate(sim.sources[:slots]):
            floor = (float(p.floor) / max(1, nf - 1)) * 2.0 - 1.0 if nf > 1 else 0.0
            block[k] = ((p.x_m / width) * 2 - 1, (p.y_m / depth) * 2 - 1, floor, 1.0)
        return block

    def _world_vector(self, sim: Simulation | None = None) -> np.ndarray:
        if sim is None or sim is self.sim:
            sim = self.sim
            if len(sim.sources) != self._sources_seen:
                # the source block changes only when a source is placed
                self._source_block = self._source_block_of(sim)
                self._sources_seen = len(sim.sources)
            block = self._source_block
        else:  # another simulation (a fork): its own block, the cache left alone
            block = self._source_block_of(sim)
        out = np.empty(self._world_dim, dtype=np.float32)
        fill_world_vector(
            out,
            sim.people_pos,
            sim.people_floor,
            sim.people_status,
            sim.robot_pos,
            sim.robot_alive,
            sim.people_team,
            sim.t_s,
            sim.config.max_duration_s,
            block,
            sim.burning,
            float(self._scale[0]),
            float(self._scale[1]),
        )
        return out

    def _observations(self) -> dict[str, dict[str, np.ndarray]]:
        grid = self._static_grid.copy()
        fill_flame_grid(grid[:, 1], self.sim.burning, self._grid_index)
        world = self._world_vector()
        routes = None
        if self._door_deadlines is not None:
            routes = np.empty(self._door_deadlines.size, dtype=np.float32)
            self._door_deadlines.fill(routes, self.sim.burning, self.sim.t_s)
        plans = self._planner_plans() if self._planner is not None else None
        obs = {}
        for agent in self.agents:
            if agent == "fire":
                vector = world
            else:
                robot = int(agent.split("_")[1])
                onehot = np.zeros(self.n_floors, dtype=np.float32)
                onehot[robot] = 1.0
                parts = [world, onehot] if routes is None else [world, onehot, routes]
                if plans is not None:
                    parts.append(plans[robot])
                vector = np.concatenate(parts)
            obs[agent] = {"grid": grid, "vector": vector}
        return obs

    def _planner_plans(self) -> np.ndarray:
        """Each robot's row of the plan block (``greedy_plan``): target (x, y) scaled to [-1, 1] over
        the floor and a one-hot of the command, as the planner's robots would set them now."""
        g = self._planner
        g.act(self.sim, apply=False)
        plans = np.zeros((self.sim.n_robots, GREEDY_PLAN_SIZE), dtype=np.float32)
        plans[:, 0] = np.clip(2.0 * g.plan_xy[:, 0] / self._scale[0] - 1.0, -1.0, 1.0)
        plans[:, 1] = np.clip(2.0 * g.plan_xy[:, 1] / self._scale[1] - 1.0, -1.0, 1.0)
        plans[np.arange(self.sim.n_robots), 2 + g.plan_command] = 1.0
        return plans

    def state(self) -> np.ndarray:
        return np.concatenate([self._world_vector(), self._flame_grid().ravel()]).astype(np.float32)

    def _info(
        self, agent: str, group: float, individual: float, episode: dict[str, float] | None = None
    ) -> dict[str, Any]:
        if agent == "fire":
            needs = bool(self.sim.fire_due)
        else:
            needs = bool(self.sim.robot_alive[int(agent.split("_")[1])])
        info: dict[str, Any] = {
            "needs_action": needs,
            "group_reward": float(group),
            "individual_reward": float(individual),
            "t_s": float(self.sim.t_s),
            "episode_over": episode is not None,
        }
        for key in EPISODE_KEYS:
            info[EPISODE_PREFIX + key] = float(episode[key]) if episode is not None else 0.0
        return info

    # ------------------------------------------------------------------ rendering
    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            return None
        frame = render_frame(self.sim)
        if self.render_mode == "rgb_array":
            return frame
        self._show(frame)
        return None

    def _show(self, frame: np.ndarray) -> None:
        """render_mode="human": draw the frame in a Matplotlib window (or say once why none opens)."""
        if getattr(self, "_window", None) is None:
            import matplotlib  # only render_mode="human" needs Matplotlib (about 0.6 s to load)
            import matplotlib.pyplot as plt

            backend = matplotlib.get_backend().lower()
            if backend in _NON_INTERACTIVE_BACKENDS or "inline" in backend:
                if not getattr(self, "_warned_no_window", False):
                    warnings.warn(
                        f"render_mode='human': Matplotlib's backend {backend!r} cannot open a window "
                        "(no display?); nothing is shown. Use render_mode='rgb_array' for pictures, or "
                        "'firescape replay' / 'firescape render' to watch an episode.",
                        stacklevel=3,
                    )
                    self._warned_no_window = True
                return
            figure, axes = plt.subplots(num="firescape")
            axes.set_axis_off()
            self._window = (figure, axes.imshow(frame))
        figure, image = self._window
        image.set_data(frame)
        figure.canvas.draw_idle()
        figure.canvas.flush_events()
        import matplotlib.pyplot as plt

        plt.pause(0.001)

    def close(self) -> None:
        window = getattr(self, "_window", None)
        if window is not None:
            import matplotlib.pyplot as plt

            plt.close(window[0])
            self._window = None


def render_frame(sim: Simulation, px: int = 6) -> np.ndarray:
    """An H x W x 3 uint8 picture of every floor side by side: walls, doors, fire, people, robots."""
    b = sim.building
    palette = np.array(
        [
            (40, 40, 40),
            (235, 235, 230),
            (150, 110, 60),
            (80, 150, 220),
            (40, 90, 200),
            (60, 190, 90),
        ],
        dtype=np.uint8,
    )
    gap = 2
    width = b.n_floors * b.cols + (b.n_floors - 1) * gap
    img = np.full((b.rows, width, 3), 255, dtype=np.uint8)
    for f in range(b.n_floors):
        c0 = f * (b.cols + gap)
        tile = palette[b.cells[f].astype(int)].copy()
        tile[b.main_area[f] & (b.cells[f] == CellType.FLOOR)] = (215, 225, 240)
        tile[sim.burning[f]] = (230, 80, 20)
        img[:, c0 : c0 + b.cols] = tile
    img = np.repeat(np.repeat(img, px, axis=0), px, axis=1)
    cs = b.cell_size_m

    def dot(f: int, x: float, y: float, colour: tuple[int, int, int], radius: int) -> None:
        cx = int((f * (b.cols + gap) + x / cs) * px)
        cy = int(y / cs * px)
        img[max(0, cy - radius) : cy + radius + 1, max(0, cx - radius) : cx + radius + 1] = colour

    for i in np.nonzero(sim.people_status == PersonStatus.ACTIVE)[0]:
        h = float(sim.people_health[i]) / sim.config.initial_health
        colour = (int(255 * (1 - h)), int(60 + 120 * h), 230 if sim.people_team[i] >= 0 else 60)
        dot(int(sim.people_floor[i]), *sim.people_pos[i], colour, max(1, px // 3))
    for r in np.nonzero(sim.robot_alive)[0]:
        dot(int(r), *sim.robot_pos[r], (200, 0, 200), max(2, px // 2))
    return img


def _vector(agent: str, action: Any, key: str, size: int) -> tuple[float, ...]:
    """The checked action part as floats in [-1, 1] (values within 1e-6 outside are clipped)."""
    if not isinstance(action, dict) or key not in action:
        raise ValueError(f"{agent}: action must be a dict with key '{key}', got {action!r}")
    raw = action[key]
    if isinstance(raw, np.ndarray) and raw.dtype.kind == "f" and raw.shape == (size,):
        values = raw.tolist()  # exact: float32 and float64 both widen to Python floats
    else:
        try:
            value = np.asarray(raw, dtype=np.float64)
        except (TypeError, ValueError):
            raise ValueError(f"{agent}: action '{key}' must be {size} numbers, got {raw!r}") from None
        if value.shape != (size,):
            raise ValueError(f"{agent}: action '{key}' must have shape ({size},), got {value.shape}")
        values = value.tolist()
    for v in values:
        if not math.isfinite(v):
            raise ValueError(f"{agent}: action '{key}' is not finite: {values}")
    for v in values:
        if abs(v) > 1.0 + 1e-6:
            raise ValueError(f"{agent}: action '{key}' must lie in [-1, 1], got {values}")
    return tuple(min(1.0, max(-1.0, v)) for v in values)


def _discrete(agent: str, action: Any, key: str, n: int) -> int:
    if not isinstance(action, dict) or key not in action:
        raise ValueError(f"{agent}: action must be a dict with key '{key}', got {action!r}")
    raw = action[key]
    if isinstance(raw, (int, np.integer)) and not isinstance(raw, bool):
        k = int(raw)
    else:
        value = np.asarray(raw)
        if value.shape not in ((), (1,)) or not np.issubdtype(value.dtype, np.integer):
            raise ValueError(f"{agent}: action '{key}' must be an integer in 0..{n - 1}, got {raw!r}")
        k = int(value.reshape(()))
    if not 0 <= k < n:
        raise ValueError(f"{agent}: action '{key}' must be in 0..{n - 1}, got {k}")
    return k


def parallel_env(**config: Any) -> FirescapeEnv:
    """The PettingZoo ParallelEnv (see the module docstring for the arguments)."""
    return FirescapeEnv(**config)


def env(**config: Any):
    """The AEC form, through PettingZoo's converter."""
    return parallel_to_aec(parallel_env(**config))
