"""The evaluation function E (eq. 12): key points, monotonicity, calibration, constants files."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from firescape.building import default_building, generate_building
from firescape.env.rewards import resolved_weights
from firescape.evaluation.experiments.efficiency import (
    ConstantsError,
    EfficiencyConstants,
    best_case_reward,
    calibrate,
    greedy_worst_case,
    k_from_pairs,
    key_point_coefficients,
    load_constants,
    save_constants,
)
from firescape.sim.fire import FireMode, FireScenario
from firescape.sim.simulation import Simulation


@pytest.fixture(scope="module")
def small_constants() -> EfficiencyConstants:
    # seed 0: a building where fire matters (in some small ones the exits beside the stairs' landings
    # leave the worst case nearly as good as the best)
    building = generate_building(0, rows=20, cols=24, population_per_floor=5)
    return calibrate(building, "greedy", episodes=12, candidates=2, worst_seeds=1, best_seeds=2)


def test_b_and_c_satisfy_both_key_points() -> None:
    b, c = key_point_coefficients(-5000.0, 15000.0, 2000.0, 0.05, 1.0)
    y = lambda R: b ** (R / 2000.0) / c  # noqa: E731
    assert y(-5000.0) == pytest.approx(0.05) and y(15000.0) == pytest.approx(1.0)
    with pytest.raises(ConstantsError, match="not above"):
        key_point_coefficients(10.0, 5.0, 1.0)


def test_calibrated_constants_hit_the_key_points_and_e_rises_in_r_and_h(small_constants) -> None:
    c = small_constants
    assert c.k > 0 and c.beta > 0 and c.r_best > c.r_worst
    assert c.reward_part(c.r_worst) == pytest.approx(c.y_worst)
    assert c.reward_part(c.r_best) == pytest.approx(c.y_best)
    R = np.linspace(c.r_worst - 1000, c.r_best + 1000, 50)
    assert np.all(np.diff(c.evaluate(R, 3000.0)) > 0)
    h = np.linspace(0.0, 8000.0, 50)
    assert np.all(np.diff(c.evaluate(0.5 * (c.r_best + c.r_worst), h)) > 0)
    assert isinstance(c.evaluate(1.0, 2.0), float)
    # numerically safe: a huge R gives inf (no exception), a hugely negative one ~ the difficulty part
    assert c.evaluate(1e12, 0.0) == math.inf
    assert c.evaluate(-1e12, 10.0) == pytest.approx(100.0 / (c.k * c.alpha**2) / c.beta)
    for name in ("r_best", "r_worst", "k", "beta", "alpha", "b", "c"):
        assert c.how[name], name


def test_k_solves_e1_equal_e2_for_a_pair() -> None:
    alpha, b, c = 1000.0, 1.3, 5.0
    R = np.array([9000.0, 8000.0, 7000.0, 6000.0, 1000.0, 900.0, 800.0, 700.0])
    h = np.array([1000.0, 1500.0, 2000.0, 2500.0, 5000.0, 5500.0, 6000.0, 6500.0])
    k, pairs = k_from_pairs(R, h, alpha=alpha, b=b, c=c)
    assert pairs == 1 and k > 0  # the best of the easy quarter against the worst of the hard quarter
    y = lambda r: b ** (r / alpha) / c  # noqa: E731
    e1 = y(9000.0) + 1000.0**2 / (k * alpha**2)
    e2 = y(700.0) + 6500.0**2 / (k * alpha**2)
    assert e1 == pytest.approx(e2)
    with pytest.raises(ConstantsError, match="no pair"):
        k_from_pairs(R[::-1], h, alpha=alpha, b=b, c=c)  # high R goes with high h: no pair


def test_best_case_beats_the_greedy_worst_case_on_the_default_building() -> None:
    sim = Simulation(default_building(), fire=FireScenario(FireMode.EXTERNAL))
    weights = resolved_weights("optimized")
    r_best, walk = best_case_reward(sim, range(2), weights)
    assert 0 < walk["health_lost"] < 100 and walk["length_m"] > 0
    assert r_best < sim.n_people * (100 + weights.evacuated_bonus)
    r_worst, fires = greedy_worst_case(sim, "greedy", 0, weights, candidates=2)
    assert len(fires) == sim.fire_slots
    assert r_best > r_worst


def test_the_greedy_worst_case_is_no_better_than_its_random_start() -> None:
    building = generate_building(3, rows=20, cols=24, population_per_floor=5)
    sim = Simulation(building, fire=FireScenario(FireMode.EXTERNAL))
    weights = resolved_weights("optimized")
    from firescape.evaluation.experiments.efficiency import play_with_fires

    worst, fires = greedy_worst_case(sim, "greedy", 4, weights, candidates=2)
    assert play_with_fires(sim, "greedy", 4, fires, weights) == worst  # deterministic replay
    random_r = [greedy_worst_case(sim, "greedy", 4, weights, candidates=0)[0]]
    assert worst <= random_r[0]


def test_constants_round_trip_and_strict_loading(small_constants, tmp_path: Path) -> None:
    path = save_constants(small_constants, tmp_path / "c.yaml")
    assert load_constants(path) == small_constants
    text = path.read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text + "gamma: 3\n")
    with pytest.raises(ConstantsError, match="unknown key 'gamma'"):
        load_constants(bad)
    bad.write_text(text.replace("beta:", "betta:"))
    with pytest.raises(ConstantsError, match="key"):
        load_constants(bad)
    bad.write_text(text.replace("format: firescape-efficiency-constants", "format: other"))
    with pytest.raises(ConstantsError, match="format"):
        load_constants(bad)
    lines = [ln if not ln.startswith("k:") else "k: oops" for ln in text.splitlines()]
    bad.write_text("\n".join(lines))
    with pytest.raises(ConstantsError, match="'k'"):
        load_constants(bad)
    bad.write_text("a: [unclosed\n")
    with pytest.raises(ConstantsError, match="YAML"):
        load_constants(bad)
    with pytest.raises(ConstantsError, match="cannot read"):
        load_constants(tmp_path / "missing.yaml")
