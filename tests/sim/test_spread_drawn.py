"""A level with its spread drawn from each episode's seed ("L3:drawn") beside the pinned level."""

import numpy as np
import pytest

from firescape.building import default_building
from firescape.evaluation.fingerprint import level_digest
from firescape.sim.fire import FireScenario, LevelError
from firescape.sim.simulation import Simulation


def _burning_after(level: str, seed: int, seconds: float = 25.0) -> np.ndarray:
    sim = Simulation(default_building(), fire=FireScenario.from_name(level), robots=False, population=6)
    sim.reset(seed)
    while sim.t_s < seconds - 1e-9:
        sim.step()
    return np.array(sim.burning, copy=True)


def _spread_at_120_s(level: str, seeds: list[int]) -> list[int]:
    sim = Simulation(default_building(), fire=FireScenario.from_name(level), robots=False, population=6)
    out = []
    for seed in seeds:
        sim.reset(seed)
        out.append(sim.spread_at_horizon())
    return out


def test_a_drawn_level_spreads_differently_on_different_seeds() -> None:
    counts = _spread_at_120_s("L3:drawn", [1_000_000, 1_000_001, 1_000_002])
    assert len(set(counts)) == 3
    a, b = _burning_after("L3:drawn", 1_000_000), _burning_after("L3:drawn", 1_000_001)
    assert a.any() and b.any() and not np.array_equal(a, b)


def test_a_drawn_level_spreads_the_same_on_the_same_seed() -> None:
    assert np.array_equal(_burning_after("L3:drawn", 1_000_003), _burning_after("L3:drawn", 1_000_003))
    assert _spread_at_120_s("L3:drawn", [1_000_003]) == _spread_at_120_s("L3:drawn", [1_000_003])


def test_a_pinned_level_spreads_the_same_on_every_seed() -> None:
    assert len(set(_spread_at_120_s("L3", [1_000_000, 1_000_001, 1_000_002]))) == 1
    assert np.array_equal(_burning_after("L3", 1_000_000), _burning_after("L3", 1_000_001))


def test_a_drawn_level_keeps_the_levels_sources_and_the_seeds_crowd() -> None:
    building = default_building()
    pinned = Simulation(building, fire=FireScenario.from_name("L2"), robots=False)
    drawn = Simulation(building, fire=FireScenario.from_name("L2:drawn"), robots=False)
    pinned.reset(1_000_004)
    drawn.reset(1_000_004)
    assert np.array_equal(pinned.people_pos, drawn.people_pos)
    assert np.array_equal(pinned.people_floor, drawn.people_floor)
    assert drawn.fire.level.sources == pinned.fire.level.sources
    assert drawn.fire.level.spread_rate_per_s == pinned.fire.level.spread_rate_per_s


def test_the_spread_mode_is_part_of_the_level_name_and_its_fingerprint() -> None:
    pinned, explicit, drawn = (FireScenario.from_name(n) for n in ("L4", "L4:pinned", "L4:drawn"))
    assert (pinned.label, explicit.label, drawn.label) == ("L4", "L4", "L4:drawn")
    assert level_digest(pinned) == level_digest(explicit) != level_digest(drawn)
    with pytest.raises(LevelError, match="L4:sideways"):
        FireScenario.from_name("L4:sideways")


def test_the_runner_plays_and_labels_a_drawn_level_beside_the_pinned_one() -> None:
    from firescape.evaluation.runner import run_episodes

    rows = run_episodes(
        default_building(), "none", ["L2", "L2:drawn"], [1_000_005, 1_000_006], progress=False
    )
    pinned = [r for r in rows if r["level"] == "L2"]
    drawn = [r for r in rows if r["level"] == "L2:drawn"]
    assert len(pinned) == len(drawn) == 2
    assert pinned[0]["spread_at_120_s"] == pinned[1]["spread_at_120_s"]
    assert drawn[0]["spread_at_120_s"] != drawn[1]["spread_at_120_s"]
    assert pinned[0]["inputs"] != drawn[0]["inputs"]  # the fingerprint tells the two apart
