"""The one strict loader of the config classes: unknown keys, nested sections and types named."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

import pytest

from firescape._strict import load_dataclass
from firescape.env.config import EnvConfig, FireControl
from firescape.rl.config import TrainConfig
from firescape.sim.config import ConfigError, SimConfig


class Colour(Enum):
    RED = "red"
    BLUE = "blue"


@dataclass(frozen=True)
class Inner:
    size: int = 1
    scale: float = 1.0


@dataclass(frozen=True)
class Outer:
    name: str = "a"
    colour: Colour = Colour.RED
    limit: int | None = None
    steps: tuple[float, ...] = (1.0,)
    inner: Inner = field(default_factory=Inner)


def load(data: object) -> Outer:
    return load_dataclass(Outer, data, where="file.yaml", error=ConfigError)


def test_an_unknown_key_names_the_file_the_key_and_the_allowed_keys():
    with pytest.raises(
        ConfigError, match=r"^file\.yaml: unknown key 'nme'; allowed keys: colour, inner, limit"
    ):
        load({"nme": "x"})


def test_an_unknown_key_of_a_nested_section_is_named_by_its_path():
    with pytest.raises(
        ConfigError, match=r"file\.yaml: unknown key 'inner\.sise'; allowed keys: scale, size"
    ):
        load({"inner": {"sise": 2}})


def test_a_value_of_the_wrong_type_names_the_key_and_the_type():
    with pytest.raises(ConfigError, match=r"file\.yaml: key 'inner\.size': expected an integer, got 2\.5"):
        load({"inner": {"size": 2.5}})
    with pytest.raises(ConfigError, match=r"key 'name': expected a string, got 3"):
        load({"name": 3})
    with pytest.raises(ConfigError, match=r"key 'colour': got 'green', expected one of 'red', 'blue'"):
        load({"colour": "green"})
    with pytest.raises(
        ConfigError, match=r"file\.yaml: inner: expected a mapping of keys to values, got list"
    ):
        load({"inner": [1]})
    with pytest.raises(ConfigError, match=r"file\.yaml: expected a mapping of keys to values, got str"):
        load("inner")


def test_values_are_converted_to_the_field_types():
    cfg = load({"colour": "blue", "limit": None, "steps": [1, 2.5], "inner": {"scale": 3}})
    assert cfg == Outer(colour=Colour.BLUE, steps=(1.0, 2.5), inner=Inner(scale=3.0))
    assert isinstance(cfg.inner.scale, float) and isinstance(cfg.steps[0], float)


def test_a_nested_section_changes_its_base_rather_than_the_class_defaults():
    cfg = TrainConfig.from_dict({"fire": {"network": {"hidden_units": 64}}})
    assert cfg.fire.network.hidden_units == 64
    assert cfg.fire.network.normalize is False and cfg.fire.buffer_size == 10240  # FIRE_DEFAULTS kept


def test_the_env_and_sim_sections_load_through_the_same_loader():
    cfg = EnvConfig.from_kwargs(fire="none", sim={"dt_s": 0.2}, rewards={"evacuated_bonus": 250})
    assert cfg.fire is FireControl.NONE and cfg.sim == SimConfig(dt_s=0.2)
    assert cfg.rewards.evacuated_bonus == 250.0
    with pytest.raises(ConfigError, match=r"env config: unknown key 'rewards\.bonus'"):
        EnvConfig.from_kwargs(rewards={"bonus": 1})
    with pytest.raises(ConfigError, match=r"sim config key 'dt_s': expected > 0"):
        EnvConfig.from_kwargs(sim={"dt_s": -1})
