"""Typed, strict configuration of the learning environment (unknown keys are errors that name them)."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from enum import Enum
from typing import Any

from firescape._strict import load_dataclass
from firescape.building.model import Building
from firescape.sim.config import ConfigError, SimConfig


class FireControl(Enum):
    """Who places the fire sources (docs/design.md §2.5)."""

    ADVERSARY = "adversary"  # the `fire` agent (ARLR training)
    RANDOM = "random"  # uniformly random valid cells (RLR training, Experiment 1)
    LEVEL = "level"  # a level file (Experiment 2)
    NONE = "none"  # no fire at all (evaluation)


class RewardVariant(Enum):
    """ARLR-B/RLR-B (eq. 3-4) or ARLR-O/RLR-O (eq. 5-6)."""

    BASIC = "basic"
    OPTIMIZED = "optimized"


class RobotCommandMode(Enum):
    """Whether the policy chooses the robot's command or it is set automatically (ours)."""

    LEARNED = "learned"
    AUTO = "auto"  # exit on floor 1, downstairs above


class NavigationCredit(Enum):
    """Which robot hand-offs earn the optimized reward's "successful navigation" (eq. 5-6)."""

    ONCE_TOWARD_EXIT = "once_toward_exit"  # out of an exit or down the stairs, once per (person, robot)
    PAPER = "paper"  # every hand-off the paper counts: any stair entry (up too) or exit, repeatable


class RouteFeatures(Enum):
    """What the robots' vectors add after their floor's one-hot (ours; ``firescape.env.route_features``)."""

    NONE = "none"  # the paper's observations
    DOOR_DEADLINES = "door_deadlines"  # per stair door, how long it stays worth taking
    # the door deadlines, then what the planner's robots would tell this robot (the name is older
    # than the planner's; shipped policies' env settings use it)
    GREEDY_PLAN = "greedy_plan"


@dataclass(frozen=True)
class RewardWeights:
    """Every weight of eq. 3-6 and 10. ``None`` fields take the variant's value."""

    evacuated_bonus: float | None = None  # B: 300 (eq. 3; the text says 200), O: 200
    death_penalty: float | None = None  # B: -200, O: -300
    navigation_group: float | None = None  # O: +1 x health of the navigated person, B: 0
    rate_per_frame: float = 0.01  # per human still on the robot's floor, per 0.02 s frame
    encounter_fire: float = -100.0
    destroyed: float | None = None  # O: -20, B: 0
    navigation_individual: float | None = None  # O: +10 x health x followers, B: 0
    fire_invalid: float = -200.0
    fire_death: float = -200.0
    fire_low_health_slope: float = 5.0  # evacuated with 0 < health <= 20: +5 x health
    fire_high_health_slope: float = 1.25  # evacuated with 20 < health <= 100: +1.25 x (100 - health)
    fire_peak_health: float = 20.0

    def resolved(self, variant: RewardVariant) -> RewardWeights:
        basic = variant == RewardVariant.BASIC
        defaults = {
            "evacuated_bonus": 300.0 if basic else 200.0,
            "death_penalty": -200.0 if basic else -300.0,
            "navigation_group": 0.0 if basic else 1.0,
            "destroyed": 0.0 if basic else -20.0,
            "navigation_individual": 0.0 if basic else 10.0,
        }
        return dataclasses.replace(self, **{k: v for k, v in defaults.items() if getattr(self, k) is None})


@dataclass(frozen=True)
class EnvConfig:
    """Arguments of ``firescape.parallel_env`` (see the env module docstring)."""

    building: str | Building | None = None  # a building file or a Building; None = the shipped default
    fire: FireControl = FireControl.RANDOM
    level: str = "L3"  # with fire="level": L1..L5 or a level file
    reward: RewardVariant = RewardVariant.OPTIMIZED
    robot_command: RobotCommandMode = RobotCommandMode.LEARNED
    training: bool = True
    population: int | None = None
    render_mode: str | None = None
    max_decision_interval_s: float = 10.0
    grid_size: int = 40
    max_cycles: int | None = None  # truncate every agent after this many steps (None: only at 300 s)
    navigation_credit: NavigationCredit = NavigationCredit.ONCE_TOWARD_EXIT
    route_features: RouteFeatures = RouteFeatures.NONE
    # (ours) a scripted strategy's name (firescape.strategies.SCRIPTED) that drives the robots inside
    # the env's tick loop, so that the env's only agent is ``fire`` (needs fire="adversary"); None:
    # the robots are agents
    robot_driver: str | None = None
    rewards: RewardWeights = field(default_factory=RewardWeights)
    sim: SimConfig = field(default_factory=SimConfig)

    @classmethod
    def from_kwargs(cls, **kwargs: Any) -> EnvConfig:
        """Build from keyword arguments, converting strings to enums and mappings to the ``rewards`` and
        ``sim`` sections; strict about keys, types and values."""
        cfg = load_dataclass(cls, kwargs, where="env config", error=ConfigError)
        cfg.validate()
        return cfg

    def validate(self) -> None:
        if self.render_mode not in (None, "rgb_array", "human"):
            raise ConfigError(
                f"env config key 'render_mode': got {self.render_mode!r}, "
                "expected None, 'rgb_array' or 'human'"
            )
        if not isinstance(self.training, bool):
            raise ConfigError(f"env config key 'training': expected True or False, got {self.training!r}")
        if self.population is not None and (not isinstance(self.population, int) or self.population < 1):
            raise ConfigError(
                f"env config key 'population': expected a positive integer, got {self.population!r}"
            )
        if not (
            isinstance(self.max_decision_interval_s, (int, float))
            and math.isfinite(self.max_decision_interval_s)
            and self.max_decision_interval_s > 0
        ):
            raise ConfigError("env config key 'max_decision_interval_s': expected a positive number")
        if self.max_cycles is not None and (
            not isinstance(self.max_cycles, int) or isinstance(self.max_cycles, bool) or self.max_cycles < 1
        ):
            raise ConfigError(
                f"env config key 'max_cycles': expected None or a positive integer, got {self.max_cycles!r}"
            )
        if self.robot_driver is not None:
            from firescape.strategies import SCRIPTED

            if self.robot_driver not in SCRIPTED:
                raise ConfigError(
                    f"env config key 'robot_driver': unknown scripted strategy {self.robot_driver!r}: "
                    f"expected one of {', '.join(SCRIPTED)} (or None: the robots are agents)"
                )
            if self.fire != FireControl.ADVERSARY:
                raise ConfigError(
                    "env config key 'robot_driver': a scripted robot driver leaves the fire agent as the "
                    f"env's only agent, so it needs fire: adversary, got fire: {self.fire.value}"
                )
        if not isinstance(self.grid_size, int) or self.grid_size < 8:
            raise ConfigError(f"env config key 'grid_size': expected an integer >= 8, got {self.grid_size!r}")

    def to_dict(self) -> dict[str, Any]:
        """The settings as plain values (enums as their values; a Building object as it is)."""
        out = dataclasses.asdict(dataclasses.replace(self, building=None))
        out["building"] = self.building
        for key, value in out.items():
            if isinstance(value, Enum):
                out[key] = value.value
        return out
