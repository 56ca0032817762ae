"""Simulator settings: every number the paper leaves open, with its default and unit (docs/design.md §1.7)."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

from firescape._strict import load_dataclass


class ConfigError(ValueError):
    """A bad configuration value; the message names the key."""


@dataclass(frozen=True)
class SimConfig:
    """World settings. Defaults and what each means: docs/design.md §1.7, Decisions (ours)."""

    dt_s: float = 0.1
    max_duration_s: float = 300.0
    # health and smoke (§1.4)
    initial_health: float = 100.0
    smoke_damage_per_s: float = 0.5
    heat_damage_per_s: float = 20.0  # health lost per second in the radiant-heat zone round flames
    heat_radius_m: float = 1.5  # the zone: cells whose centre lies this close to a burning cell's
    # people (§1.5)
    walk_speed_mean_mps: float = 1.34
    walk_speed_std_mps: float = 0.26
    walk_speed_min_mps: float = 0.6
    walk_speed_max_mps: float = 2.0
    body_radius_m: float = 0.25
    # collision-free speed model (Tordeux et al. 2016; JuPedSim's defaults)
    time_gap_s: float = 1.0  # speed = min(free speed, gap ahead / time gap)
    neighbour_repulsion: float = 8.0  # weight of a touching neighbour in the direction of motion
    neighbour_repulsion_range_m: float = 0.1  # its e-folding distance beyond contact
    wall_repulsion: float = 5.0  # weight of a touching wall in the direction of motion
    wall_repulsion_range_m: float = 0.02  # its e-folding distance beyond contact
    spawn_tries: int = 200  # random draws per person before a crowded floor's bodies are pushed apart
    fov_deg: float = 120.0
    n_rays: int = 15
    view_range_m: float = 20.0
    sign_range_m: float = 40.0  # exits and stair doors are recognised this far (their signs)
    sign_reach_cells: int = 2  # a sign is read from cells this close to its door or landing
    memory_size: int = 20
    look_round_looks: int = 3  # looks an explorer takes at a decision point, evenly round (1: ahead only)
    side_glances: bool = True  # walking on, a glance to either side for exit and stair signs
    # a robot's call, or a team member in view, is noticed this far: the people's own sight of about
    # 10 m (the paper: people follow leaders "within their visual range", §III-B)
    follow_radius_m: float = 10.0
    follow_distance_m: float = 1.5
    leader_grace_s: float = 3.0
    think_interval_s: float = 0.3  # how often a person re-perceives and decides
    door_preference: float = 0.05  # in a corridor or hall: chance an explorer takes an unvisited door
    room_door_preference: float = 0.9  # in a room: chance an explorer makes for an unvisited door
    stuck_time_s: float = 4.0
    flame_avoid_radius_m: float = 1.5
    spawn_fire_clearance_m: float = 2.0
    stair_flight_length_m: float = 7.0  # plan length walked per storey, where a stairwell sets none
    stair_down_speed_factor: float = 0.518  # stair speed / flat speed, down (Weidmann 1993: 0.694 / 1.34)
    stair_up_speed_factor: float = 0.455  # stair speed / flat speed, up (Weidmann 1993: 0.610 / 1.34)
    stair_flow_per_s: float = 1.2  # people per second each stair door lets into its flight, in arrival order
    # people one flight holds, on it and waiting at its foot for the next flight down (its door lets
    # nobody in while it is full): 7 m of plan length x 1.2 m x about 2.5 people per m2
    stair_flight_capacity: int = 20
    trust_probability: float = 1.0  # chance a person trusts robots (drawn once; 1 = unconditional, §III-B)
    # a follower leaves its team for a door matching the command only this near the robot's goal or the robot
    team_release_m: float = 6.0  # (anywhere in view once the robot stands at its goal)
    # a seen exit or stair door behind a wall corner is reached by a short path round it, at most this
    # many times the straight distance (+10 m); a door farther round than that is given up
    door_path_max_ratio: float = 2.0
    # robots (§1.6)
    robot_speed_mps: float = 1.2
    snap_radius_m: float = 5.0
    robot_fire_radius_m: float = 1.0
    robot_reach_m: float = 0.3
    robot_fire_clearance_cells: int = 1  # robots keep this many cells from flames where they can
    # fire (§1.3)
    spread_rate_per_s: float = 0.05  # ignition hazard per burning neighbour per second
    fire_sources: int = 8
    first_fire_s: float = 0.0
    fire_interval_s: float = 10.0

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if f.type == "int" and (not isinstance(value, int) or isinstance(value, bool)):
                raise ConfigError(f"sim config key '{f.name}': expected an integer, got {value!r}")
            if f.type == "bool" and not isinstance(value, bool):
                raise ConfigError(f"sim config key '{f.name}': expected true or false, got {value!r}")
            if f.type == "float":
                if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                    raise ConfigError(f"sim config key '{f.name}': expected a finite number, got {value!r}")
                object.__setattr__(self, f.name, float(value))
        positive = [
            "dt_s",
            "max_duration_s",
            "initial_health",
            "walk_speed_mean_mps",
            "body_radius_m",
            "fov_deg",
            "view_range_m",
            "robot_speed_mps",
            "think_interval_s",
            "stair_flow_per_s",
            "stair_flight_length_m",
            "stair_down_speed_factor",
            "stair_up_speed_factor",
            "time_gap_s",
            "neighbour_repulsion_range_m",
            "wall_repulsion_range_m",
            "door_path_max_ratio",
            "team_release_m",
        ]
        for name in positive:
            if getattr(self, name) <= 0:
                raise ConfigError(f"sim config key '{name}': expected > 0, got {getattr(self, name)}")
        for name in ["neighbour_repulsion", "wall_repulsion"]:
            if getattr(self, name) < 0:
                raise ConfigError(f"sim config key '{name}': expected >= 0, got {getattr(self, name)}")
        for name in ["n_rays", "memory_size", "spawn_tries", "look_round_looks", "stair_flight_capacity"]:
            if getattr(self, name) < 1:
                raise ConfigError(f"sim config key '{name}': expected >= 1, got {getattr(self, name)}")
        for name in ["door_preference", "room_door_preference", "trust_probability"]:
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise ConfigError(f"sim config key '{name}': expected a value in [0, 1]")
        for name in ["heat_damage_per_s", "heat_radius_m"]:
            if getattr(self, name) < 0:
                raise ConfigError(f"sim config key '{name}': expected >= 0, got {getattr(self, name)}")
        if self.fire_sources < 0:
            raise ConfigError("sim config key 'fire_sources': expected >= 0")

    @classmethod
    def from_dict(cls, data: dict[str, Any], *, where: str = "sim config") -> SimConfig:
        """Strict construction: an unknown key or a value of the wrong type is an error that names it."""
        return load_dataclass(cls, data, where=where, error=ConfigError)

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    @property
    def think_every_ticks(self) -> int:
        return max(1, int(round(self.think_interval_s / self.dt_s)))
