"""The evacuation efficiency E(R, h) of eq. 12 and its calibration (§III-E-2, docs/design.md §5).

    E(R, h) = (b^(R/α) / c + h² / (k α²)) / β

R is an episode's cumulative group reward (the runner's ``group_return``), h its difficulty (eq. 11).
:func:`calibrate` estimates the constants for one building and strategy:

- R_b (eq. 14), the theoretical best case: every person of a spawn walks the shortest path out
  (BFS over walkable cells, stairs taken door -> partner door, each flight at the person's own stair
  speed, as in the simulator) at their own free walking speed from t = 0, losing health to smoke the whole
  way; R_b = Σ_people (health left + evacuation bonus) under the weights of R (a person whose health
  would run out counts the death penalty), averaged over several spawns.
- R_w, the greedy worst case (Oikarinen et al.'s GWC, :mod:`firescape.evaluation.worst_case`): with
  the fire placed from outside, for each fire slot in turn K random candidate cells are tried with the
  chosen prefix fixed and the later slots filled with seeded random cells; the episode is replayed
  from ``reset(seed)`` each time (the simulator is deterministic) and the candidate giving the lowest
  R is kept. R_w is the R of the final greedy sequence, averaged over a few seeds.
- b and c from the two key points y(R_w) = y_worst and y(R_b) = y_best, given α; α defaults to
  (R_b - R_w) / 10 (ours).
- k from pairs of episodes judged equally good: high R / low h against low R / high h (the top
  quartile of R within the bottom quartile of h against the bottom quartile of R within the top
  quartile of h); E1 = E2 solved for k per pair, the median taken. β is the median unnormalised E of
  those episodes, so that a median episode has E ≈ 1 (ours; the paper sets β as a baseline).

b^(R/α) is computed as exp((R/α) ln b - ln c), so that no intermediate overflows.
"""

from __future__ import annotations

import dataclasses
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from firescape._atomic import write_text_atomic
from firescape._strict import check_keys
from firescape._yaml import read_yaml
from firescape.building.model import CellType
from firescape.env.rewards import resolved_weights
from firescape.evaluation.runner import run_episodes
from firescape.evaluation.worst_case import greedy_worst_case, play_with_fires  # noqa: F401 (re-exported)
from firescape.policies import make_strategy
from firescape.sim.fire import FireMode, FireScenario
from firescape.sim.simulation import Simulation, _landing_cell

FORMAT = "firescape-efficiency-constants"
_NUMBERS = ("alpha", "b", "c", "k", "beta", "r_best", "r_worst", "y_worst", "y_best")


class ConstantsError(ValueError):
    """A malformed constants file or impossible constants; the message names the file and key."""


@dataclass(frozen=True)
class EfficiencyConstants:
    """The constants of eq. 12, the key points they were fitted to, and how each was obtained."""

    alpha: float
    b: float
    c: float
    k: float
    beta: float
    r_best: float
    r_worst: float
    y_worst: float = 0.05
    y_best: float = 1.0
    how: dict[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for name in _NUMBERS:
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ConstantsError(f"constant '{name}': expected a finite number, got {value!r}")
            object.__setattr__(self, name, float(value))
        for name in ("alpha", "b", "c", "beta", "y_worst", "y_best"):
            if getattr(self, name) <= 0:
                raise ConstantsError(f"constant '{name}': expected > 0, got {getattr(self, name)!r}")
        if self.k == 0:
            raise ConstantsError("constant 'k': expected a non-zero number")
        if not isinstance(self.how, dict) or not all(
            isinstance(key, str) and isinstance(value, str) for key, value in self.how.items()
        ):
            raise ConstantsError("constant 'how': expected a mapping of names to descriptions")
        object.__setattr__(self, "how", dict(self.how))

    def reward_part(self, R: Any) -> np.ndarray | float:
        """y(R) = b^(R/α) / c (eq. 13), computed as exp((R/α) ln b - ln c)."""
        r = np.asarray(R, dtype=float)
        with np.errstate(over="ignore"):
            y = np.exp(r / self.alpha * math.log(self.b) - math.log(self.c))
        return float(y) if y.ndim == 0 else y

    def unnormalised(self, R: Any, h: Any) -> np.ndarray | float:
        """E · β = y(R) + h² / (k α²)."""
        hh = np.asarray(h, dtype=float)
        e = np.asarray(self.reward_part(R)) + hh * hh / (self.k * self.alpha**2)
        return float(e) if e.ndim == 0 else e

    def evaluate(self, R: Any, h: Any) -> np.ndarray | float:
        """E(R, h) of eq. 12; R and h broadcast like numpy arrays (a float for scalars)."""
        e = np.asarray(self.unnormalised(R, h)) / self.beta
        return float(e) if e.ndim == 0 else e

    def to_dict(self) -> dict[str, Any]:
        return {"format": FORMAT, **dataclasses.asdict(self)}

    def describe(self) -> str:
        """The constants, one per line, each with how it was obtained."""
        lines = []
        for name in _NUMBERS:
            how = self.how.get(name, "")
            lines.append(f"{name:>8} = {getattr(self, name):.6g}" + (f"   ({how})" if how else ""))
        for name, text in self.how.items():
            if name not in _NUMBERS:
                lines.append(f"{name:>8}: {text}")
        return "\n".join(lines)


def key_point_coefficients(
    r_worst: float, r_best: float, alpha: float, y_worst: float = 0.05, y_best: float = 1.0
) -> tuple[float, float]:
    """b and c such that y(r_worst) = y_worst and y(r_best) = y_best for y = b^(R/α) / c."""
    if not r_best > r_worst:
        raise ConstantsError(f"the best-case reward {r_best:g} is not above the worst case {r_worst:g}")
    if not (0 < y_worst < y_best):
        raise ConstantsError(f"the key points need 0 < y_worst < y_best, got {y_worst:g}, {y_best:g}")
    if not alpha > 0:
        raise ConstantsError(f"alpha must be > 0, got {alpha:g}")
    ln_b = alpha * (math.log(y_best) - math.log(y_worst)) / (r_best - r_worst)
    ln_c = r_best / alpha * ln_b - math.log(y_best)
    if ln_c > 700 or ln_c < -700 or ln_b > 700:
        raise ConstantsError(f"c = e^{ln_c:.1f} is outside the floating-point range; choose another alpha")
    return math.exp(ln_b), math.exp(ln_c)


def k_from_pairs(R: Any, h: Any, *, alpha: float, b: float, c: float) -> tuple[float, int]:
    """The median k over pairs judged equal (high R / low h vs low R / high h), and the pair count.

    Raises ConstantsError when no pair has both a higher R (y) and a lower h than its partner."""
    R, h = np.asarray(R, dtype=float), np.asarray(h, dtype=float)
    ok = np.isfinite(R) & np.isfinite(h)
    R, h = R[ok], h[ok]
    if len(R) < 4:
        raise ConstantsError(f"k needs at least 4 episodes, got {len(R)}")
    y = np.exp(R / alpha * math.log(b) - math.log(c))
    easy = h <= np.quantile(h, 0.25)
    hard = h >= np.quantile(h, 0.75)
    good = easy & (np.quantile(R[easy], 0.75) <= R)
    bad = hard & (np.quantile(R[hard], 0.25) >= R)
    ks = []
    for i in np.nonzero(good)[0]:
        for j in np.nonzero(bad)[0]:
            if y[i] > y[j] and h[j] > h[i]:
                ks.append((h[j] ** 2 - h[i] ** 2) / (alpha**2 * (y[i] - y[j])))
    if not ks:
        raise ConstantsError(
            "no pair of episodes with a higher reward and a lower difficulty than its partner; "
            "run more episodes"
        )
    return float(np.median(ks)), len(ks)


# --------------------------------------------------------------------------------------------------
# the best case (eq. 14)


def _exit_lengths_by_transits(sim: Any, max_transits: int) -> np.ndarray:
    """lengths[n, f, r, c]: metres of the shortest walk from cell (f, r, c) to an exit taking exactly
    n stair transits (inf if none); 4-connected steps of one cell over walkable cells. A flight counts
    as its flat-equivalent length, its plan length over the stair speed factor, so that the time is
    the length over the person's flat speed."""
    b = sim.building
    nf, rows, cols = b.cells.shape
    cells = nf * rows * cols
    layers = max_transits + 1
    walk = (b.cells != CellType.WALL).ravel()
    index = np.arange(cells).reshape(nf, rows, cols)
    src, dst, weight = [], [], []
    for a, z in ((index[:, :, :-1], index[:, :, 1:]), (index[:, :-1, :], index[:, 1:, :])):
        a, z = a.ravel(), z.ravel()
        keep = walk[a] & walk[z]
        a, z = a[keep], z[keep]
        for layer in range(layers):
            off = layer * cells
            src += [a + off, z + off]
            dst += [z + off, a + off]
            weight += [np.full(len(a), b.cell_size_m)] * 2
    # a transit: from a stair door (layer n) to the landing of its partner (layer n + 1)
    doors = b.stair_doors
    cfg = sim.config
    for d in doors:
        p = doors[d.partner]
        lr, lc = _landing_cell(b, p.floor, p.row, p.col)
        flight = b.stairwells[d.stairwell].flight_length_m
        flight = cfg.stair_flight_length_m if flight is None else flight
        factor = cfg.stair_down_speed_factor if p.floor < d.floor else cfg.stair_up_speed_factor
        for layer in range(max_transits):
            src.append(np.array([layer * cells + index[d.floor, d.row, d.col]]))
            dst.append(np.array([(layer + 1) * cells + index[p.floor, lr, lc]]))
            weight.append(np.array([flight / factor]))
    n_nodes = layers * cells
    graph = coo_matrix(
        (np.concatenate(weight), (np.concatenate(src), np.concatenate(dst))), shape=(n_nodes, n_nodes)
    ).tocsr()
    exits = np.nonzero((b.cells == CellType.EXIT).ravel())[0]
    out = np.full((layers, nf, rows, cols), np.inf)
    if len(exits) == 0:
        return out
    reverse = graph.T.tocsr()
    for n in range(layers):
        dist = dijkstra(reverse, indices=exits + n * cells, min_only=True)
        out[n] = dist[:cells].reshape(nf, rows, cols)
    return np.where(np.isfinite(out), np.round(out, 6), np.inf)


def best_case_reward(sim: Any, seeds: range | list[int], weights: Any) -> tuple[float, dict[str, float]]:
    """R_b of eq. 14, averaged over the spawns of ``sim.reset(seed)`` for each seed; also returns
    the mean walking length (a flight at its flat-equivalent length), time and health lost per person."""
    cfg = sim.config
    lengths = _exit_lengths_by_transits(sim, max_transits=2 * sim.building.n_floors)
    cs = sim.building.cell_size_m
    totals, walked, times, losses = [], [], [], []
    for seed in seeds:
        sim.reset(int(seed))
        speed = np.asarray(sim._speed)
        total = 0.0
        for i in range(sim.n_people):
            f = int(sim.people_floor[i])
            x, y = sim.people_pos[i]
            r = min(sim.building.rows - 1, max(0, int(y // cs)))
            c = min(sim.building.cols - 1, max(0, int(x // cs)))
            t = lengths[:, f, r, c] / speed[i]
            n = int(np.argmin(t))
            time_s = float(t[n])
            lost = cfg.smoke_damage_per_s * time_s
            left = cfg.initial_health - lost
            if not math.isfinite(time_s) or left <= 0:
                total += weights.death_penalty
            else:
                total += left + weights.evacuated_bonus
                walked.append(float(lengths[n, f, r, c]))
                times.append(time_s)
                losses.append(lost)
        totals.append(total)
    return float(np.mean(totals)), {
        "length_m": float(np.mean(walked)) if walked else math.nan,
        "time_s": float(np.mean(times)) if times else math.nan,
        "health_lost": float(np.mean(losses)) if losses else math.nan,
    }


# --------------------------------------------------------------------------------------------------
# the greedy worst case (GWC)


# --------------------------------------------------------------------------------------------------
# calibration


def calibrate(
    building: Any,
    strategy_name: str,
    *,
    episodes: int = 100,
    seed: int = 0,
    level: str = "random",
    candidates: int = 6,
    worst_seeds: int = 3,
    best_seeds: int = 5,
    alpha: float | None = None,
    y_worst: float = 0.05,
    y_best: float = 1.0,
    reward: str = "optimized",
    population: int | None = None,
    config: Any = None,
    workers: int = 1,
    progress: bool = False,
    rows: list[dict[str, Any]] | None = None,
) -> EfficiencyConstants:
    """Calibrate eq. 12 for ``strategy_name`` on ``building`` (see the module docstring).

    ``episodes`` random-fire (``level``) episodes with seeds ``seed``.. fix k and β; ``rows`` (runner
    rows with ``group_return`` and ``difficulty``) may be given instead. GWC uses ``worst_seeds``
    seeds from ``seed`` and ``candidates`` cells per fire slot; R_b ``best_seeds`` spawns.
    """
    if candidates < 1 or worst_seeds < 1 or best_seeds < 1 or episodes < 4:
        raise ValueError("calibrate needs candidates, worst_seeds, best_seeds >= 1 and episodes >= 4")
    weights = resolved_weights(reward)
    robots = make_strategy(strategy_name).robots_present
    sim = Simulation(
        building,
        config=config,
        fire=FireScenario(FireMode.EXTERNAL),
        robots=robots,
        population=population,
        training=False,
    )
    r_best, walk = best_case_reward(sim, range(seed, seed + best_seeds), weights)
    worst = [
        greedy_worst_case(sim, strategy_name, s, weights, candidates=candidates)[0]
        for s in range(seed, seed + worst_seeds)
    ]
    r_worst = float(np.mean(worst))
    if alpha is None:
        alpha_value, alpha_how = (r_best - r_worst) / 10.0, "(R_b - R_w) / 10 (ours)"
    else:
        alpha_value, alpha_how = float(alpha), "given"
    b, c = key_point_coefficients(r_worst, r_best, alpha_value, y_worst, y_best)
    if rows is None:
        rows = run_episodes(
            building,
            strategy_name,
            level,
            range(seed, seed + episodes),
            population=population,
            config=config,
            progress=progress,
            workers=workers,
            reward=reward,
        )
    R = np.array([float(r["group_return"]) for r in rows])
    h = np.array([float(r["difficulty"]) for r in rows])
    k, pairs = k_from_pairs(R, h, alpha=alpha_value, b=b, c=c)
    unnorm = np.exp(R / alpha_value * math.log(b) - math.log(c)) + h * h / (k * alpha_value**2)
    beta = float(np.median(unnorm[np.isfinite(unnorm)]))
    n = sim.n_people
    how = {
        "r_best": (
            f"eq. 14: {n} people walking their shortest path out at their free speed (mean "
            f"{walk['length_m']:.1f} m, {walk['time_s']:.1f} s, {walk['health_lost']:.2f} health lost "
            f"to smoke), mean of {best_seeds} spawns (seeds {seed}..{seed + best_seeds - 1}), "
            f"{reward} weights"
        ),
        "r_worst": (
            f"greedy worst case (GWC): {sim.fire_slots} fire slots x {candidates} random candidate cells, "
            f"{strategy_name} robots, mean of {worst_seeds} seeds ({', '.join(f'{w:.1f}' for w in worst)})"
        ),
        "alpha": alpha_how,
        "b": "key points: y(R_w) = y_worst and y(R_b) = y_best",
        "c": "key points: y(R_w) = y_worst and y(R_b) = y_best",
        "k": (
            f"median over {pairs} pairs judged equal (top-quartile R within the bottom quartile of h vs "
            f"bottom-quartile R within the top quartile of h) of {len(rows)} {strategy_name} episodes on "
            f"'{level}'"
        ),
        "beta": f"median unnormalised E of those {len(rows)} episodes, so E ~ 1 for a median episode (ours)",
        "y_worst": "key point 1 (given)",
        "y_best": "key point 2 (given)",
        "building": str(building.name),
        "strategy": strategy_name,
        "reward": (
            f"R = cumulative group reward, {reward} weights (eq. {'5' if reward == 'optimized' else '3'})"
        ),
    }
    return EfficiencyConstants(
        alpha=alpha_value,
        b=b,
        c=c,
        k=k,
        beta=beta,
        r_best=r_best,
        r_worst=r_worst,
        y_worst=y_worst,
        y_best=y_best,
        how=how,
    )


# --------------------------------------------------------------------------------------------------
# files


def score_rows(rows: Sequence[dict[str, Any]], constants: EfficiencyConstants) -> np.ndarray:
    """E (eq. 12) of every results row from its group return R and its difficulty h."""
    R = np.array([float(r["group_return"]) for r in rows])
    h = np.array([float(r["difficulty"]) for r in rows])
    return np.atleast_1d(np.asarray(constants.evaluate(R, h), dtype=float))


def save_constants(constants: EfficiencyConstants, path: str | os.PathLike[str]) -> Path:
    """Write the constants as YAML (atomically); returns the path."""
    path = Path(path)
    write_text_atomic(path, yaml.safe_dump(constants.to_dict(), sort_keys=False, allow_unicode=True))
    return path


def load_constants(path: str | os.PathLike[str]) -> EfficiencyConstants:
    """Read a constants file strictly (yaml.safe_load; exactly the keys :func:`save_constants` writes)."""
    path = Path(path)
    data = read_yaml(path, ConstantsError)
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ConstantsError(f"{path}: expected a mapping with 'format: {FORMAT}'")
    wanted = set(_NUMBERS) | {"how"}
    given = set(data) - {"format"}
    check_keys(dict.fromkeys(sorted(given)), wanted, str(path), ConstantsError)
    missing = sorted(wanted - given)
    if missing:
        raise ConstantsError(f"{path}: missing key '{missing[0]}'")
    try:
        return EfficiencyConstants(**{k: v for k, v in data.items() if k != "format"})
    except ConstantsError as e:
        raise ConstantsError(f"{path}: {e}") from None
