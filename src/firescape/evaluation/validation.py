"""The validation suite of issue 11: standard movement tests (RiMEA, IMO) run on firescape.

Every case is a building file under ``firescape/data/buildings/validation/`` run with no fire and no
guidance (except RiMEA 2, where floor 1's robot commands UPSTAIRS because people take stairs up
only on a robot's word); IMO 9 style also at 600 and 1,000 people, and doors of 1 and 2 m into
passages of 2 and 5 m (issue 29), counted out at the passage's end. Each result row carries the
measured figure, the criterion and a verdict; ``run_validation`` returns them all and
``format_table`` prints them. With the optional extra ``firescape[validation]`` (JuPedSim and
shapely) ``compare_jupedsim`` runs the same room egress in
JuPedSim's collision-free speed model beside firescape: same geometry, start positions, speeds,
body radius and time step.

Today many criteria fail: the suite reports what is measured; it is the yardstick the movement
work of issue 11 is measured against.
"""

from __future__ import annotations

import csv
import importlib.resources
import io
import math
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field, replace
from enum import Enum
from pathlib import Path

import numpy as np
from tqdm import tqdm

from firescape._atomic import write_text_atomic
from firescape.building import Building, load_building
from firescape.building.model import CellType
from firescape.sim.config import SimConfig
from firescape.sim.fire import FireMode, FireScenario
from firescape.sim.kernels import exit_directions
from firescape.sim.simulation import Simulation
from firescape.sim.start import positions_in_rect
from firescape.sim.state import Command, PersonStatus

CASE_DIR = "data/buildings/validation"
RIMEA1_SPEED_MPS = 1.33
RIMEA1_DISTANCE_M = 40.0  # start line x = 2 m to the exit's face x = 42 m
STAIR_RUN_M = 5.0  # horizontal run of one flight: a 3 m storey at riser 0.18 m, going 0.30 m
ROOM_PEOPLE = 100
HALL_PEOPLE = 300
CORNER_PEOPLE = 20
DOOR_WIDTHS_M = (1, 2, 3)
JUPEDSIM_DOORS_M = (1, 2)
JUPEDSIM_DT_S = 0.01  # JuPedSim's own default step
JUPEDSIM_STALL_S = 60.0  # no one out for this long: a deadlock, stop
MAX_DURATION_S = 600.0
PASSAGE_CASES = ((1, 2), (1, 5), (2, 2), (2, 5))  # (door, passage) widths in metres
PASSAGE_PEOPLE = 100
PASSAGE_ROOM_M = ((1.0, 11.0), (1.0, 11.0))  # the 10 x 10 m room's x and y ranges in the passage cases
LARGE_HALLS = (600, 1000)  # IMO 9 style at these head counts (halls scaled to 1.25 p/m2)
LARGE_HALL_DURATION_S = 1500.0
FLOW_FROM, FLOW_TO = 0.1, 0.9  # the steady part: from the 10th to the 90th percent through
SEED_STRIDE = 1000  # start positions of seed s come from positions seed s * SEED_STRIDE + case


class Verdict(str, Enum):
    PASS = "PASS"
    FAIL = "FAIL"


@dataclass(frozen=True)
class CaseResult:
    """One row of the report: a measured ``value`` (with its text ``figure``) against a criterion."""

    case: str
    figure: str
    criterion: str
    verdict: Verdict
    value: float
    details: dict[str, float] = field(default_factory=dict)

    def as_row(self) -> dict[str, str]:
        return {
            "case": self.case,
            "measured": self.figure,
            "criterion": self.criterion,
            "verdict": self.verdict.value,
        }


@dataclass(frozen=True)
class EgressRun:
    """One firescape (or JuPedSim) egress run: the per-person exit times and the cost."""

    exit_times_s: np.ndarray  # sorted; NaN for anyone still inside at the end
    agent_updates: int  # sum over steps of the people walking
    wall_s: float

    @property
    def evacuation_time_s(self) -> float:
        """Time until the last person is out (NaN if someone never gets out)."""
        t = self.exit_times_s
        return float(t[-1]) if len(t) and np.isfinite(t).all() else math.nan

    @property
    def flow_per_s(self) -> float:
        return steady_flow_per_s(self.exit_times_s)

    @property
    def updates_per_s(self) -> float:
        return self.agent_updates / self.wall_s if self.wall_s > 0 else math.nan


# ---------------------------------------------------------------------------------- verdict logic
def within(value: float, lo: float, hi: float) -> Verdict:
    """PASS when ``lo <= value <= hi`` (NaN fails)."""
    return Verdict.PASS if math.isfinite(value) and lo <= value <= hi else Verdict.FAIL


def at_least(value: float, lo: float) -> Verdict:
    return Verdict.PASS if math.isfinite(value) and value >= lo else Verdict.FAIL


def strictly_increasing(values: Sequence[float]) -> Verdict:
    ok = all(math.isfinite(v) for v in values) and all(
        b > a for a, b in zip(values[:-1], values[1:], strict=True)
    )
    return Verdict.PASS if ok else Verdict.FAIL


def steady_flow_per_s(exit_times_s: np.ndarray, lo: float = FLOW_FROM, hi: float = FLOW_TO) -> float:
    """People per second between the ``lo`` and ``hi`` fractions of the crowd through (e.g. the
    10th and the 90th of 100): (k_hi - k_lo) / (t_hi - t_lo) over the sorted exit times."""
    t = np.sort(np.asarray(exit_times_s, dtype=np.float64))
    n = len(t)
    k_lo, k_hi = max(1, int(round(lo * n))), int(round(hi * n))
    if n < 2 or k_hi <= k_lo or not np.isfinite(t[k_hi - 1]):
        return math.nan
    dt = t[k_hi - 1] - t[k_lo - 1]
    return (k_hi - k_lo) / dt if dt > 0 else math.inf


# ---------------------------------------------------------------------------------- cases
def _nothing() -> None:
    """The default progress callback: no progress shown."""


def case_path(name: str) -> Path:
    """The shipped building file of a validation case (``rimea1_corridor`` etc.)."""
    path = importlib.resources.files("firescape") / CASE_DIR / f"{name}.yaml"
    return Path(str(path))


def case_names() -> list[str]:
    folder = Path(str(importlib.resources.files("firescape") / CASE_DIR))
    return sorted(p.stem for p in folder.glob("*.yaml"))


def load_case(name: str) -> Building:
    return load_building(case_path(name))


def egress_config(*, fixed_speed_mps: float | None = None) -> SimConfig:
    """No fire, a long time limit; with ``fixed_speed_mps`` everyone walks at exactly that speed."""
    cfg = SimConfig(fire_sources=0, max_duration_s=MAX_DURATION_S)
    if fixed_speed_mps is not None:
        v = float(fixed_speed_mps)
        cfg = replace(
            cfg, walk_speed_mean_mps=v, walk_speed_std_mps=0.0, walk_speed_min_mps=v, walk_speed_max_mps=v
        )
    return cfg


def room_positions(building: Building, n: int, seed: int, radius_m: float) -> np.ndarray:
    """``n`` start positions over the floor cells' bounding box on floor 1, bodies clear of the
    walls and of each other (minimum centre distance 2 x radius)."""
    rr, cc = np.nonzero(building.cells[0] == CellType.FLOOR)
    cs = building.cell_size_m
    x = (cc.min() * cs + radius_m, (cc.max() + 1) * cs - radius_m)
    y = (rr.min() * cs + radius_m, (rr.max() + 1) * cs - radius_m)
    return positions_in_rect(n, x, y, min_distance_m=2.0 * radius_m, seed=seed)


def _simulation(
    building: Building, config: SimConfig, positions: np.ndarray, robots: bool = False
) -> Simulation:
    return Simulation(
        building, config=config, fire=FireScenario(FireMode.NONE), robots=robots, start_positions=positions
    )


def run_egress(building: Building, config: SimConfig, positions: np.ndarray, seed: int) -> EgressRun:
    """Run to the end with the fast path (``advance``); times the loop only."""
    sim = _simulation(building, config, positions)
    sim.reset(seed)
    t0 = time.perf_counter()
    while not sim.done:
        sim.advance()
    wall = time.perf_counter() - t0
    times = np.where(sim.people_status == PersonStatus.EVACUATED, sim.people_event_time, np.nan)
    return EgressRun(np.sort(times), int(sim.active_ticks_per_floor.sum()), wall)


def wall_clearance_m(building: Building, floors: np.ndarray, pos: np.ndarray) -> np.ndarray:
    """Per body centre, the distance to the nearest wall cell (or the grid's edge) of the 3 x 3
    cells round it; ``cell_size_m`` when there is none (a farther wall is at least that far)."""
    cs = building.cell_size_m
    nf, rows, cols = building.cells.shape
    solid = np.pad(building.cells == CellType.WALL, ((0, 0), (1, 1), (1, 1)), constant_values=True)
    c = np.floor(pos[:, 0] / cs).astype(np.int64)
    r = np.floor(pos[:, 1] / cs).astype(np.int64)
    best = np.full(len(pos), cs)
    for dr in (-1, 0, 1):
        for dc in (-1, 0, 1):
            rr, cc = r + dr, c + dc
            wall = solid[floors, np.clip(rr + 1, 0, rows + 1), np.clip(cc + 1, 0, cols + 1)]
            qx = np.clip(pos[:, 0], cc * cs, (cc + 1) * cs)
            qy = np.clip(pos[:, 1], rr * cs, (rr + 1) * cs)
            d = np.hypot(pos[:, 0] - qx, pos[:, 1] - qy)
            best = np.where(wall, np.minimum(best, d), best)
    return best


def rimea1(seeds: Sequence[int], tick: Callable[[], None] = _nothing) -> list[CaseResult]:
    b = load_case("rimea1_corridor")
    cfg = egress_config(fixed_speed_mps=RIMEA1_SPEED_MPS)
    times, sighted = [], []
    for s in seeds:
        sim = _simulation(b, cfg, np.array([[0.0, 2.0, 2.0]]))
        sim.reset(s)
        seen = math.nan
        while not sim.done:
            sim.step()
            if math.isnan(seen) and sim.people_target_kind[0] == 3:  # TargetKind.EXIT
                seen = sim.t_s
        ok = sim.people_status[0] == PersonStatus.EVACUATED
        times.append(float(sim.people_event_time[0]) if ok else math.nan)
        sighted.append(seen)
        tick()
    worst = max(times, key=lambda t: abs(t - 30.0) if math.isfinite(t) else math.inf)
    verdict = Verdict.PASS if all(within(t, 26.0, 34.0) == Verdict.PASS for t in times) else Verdict.FAIL
    return [
        CaseResult(
            "RiMEA 1: 40 m corridor at 1.33 m/s",
            f"{np.mean(times):.1f} s ({_span(times, 's')}; exit in sight after {np.nanmean(sighted):.1f} s)",
            "26-34 s",
            verdict,
            worst,
            {"mean_s": float(np.mean(times)), "sighted_s": float(np.nanmean(sighted))},
        )
    ]


def _stair_time(name: str, up: bool, seed: int) -> float:
    """Seconds the person of case ``name`` spends on its first stair flight (NaN if never)."""
    b = load_case(name)
    cfg = egress_config(fixed_speed_mps=RIMEA1_SPEED_MPS)
    start = np.array([[0.0, 2.5, 2.0]]) if up else np.array([[1.0, 2.5, 2.0]])
    sim = _simulation(b, cfg, start, robots=up)
    sim.reset(seed)
    if up:
        sim.set_robot_command(0, Command.UPSTAIRS)
        sim.set_robot_command(1, Command.EXIT)
    entered = left = math.nan
    while not sim.done and math.isnan(left):
        t_before = sim.t_s
        sim.step()
        in_stairs = sim.people_status[0] == PersonStatus.IN_STAIRS
        if in_stairs and math.isnan(entered):
            entered = t_before
        elif not in_stairs and math.isfinite(entered):
            left = t_before
    return left - entered


def stairs(seeds: Sequence[int], tick: Callable[[], None] = _nothing) -> list[CaseResult]:
    flat = STAIR_RUN_M / RIMEA1_SPEED_MPS
    out = []
    means = {}
    for up, name, label in (
        (True, "rimea2_stairs_up", "RiMEA 2: stairs up"),
        (False, "rimea3_stairs_down", "RiMEA 3: stairs down"),
    ):
        ts = []
        for s in seeds:
            ts.append(_stair_time(name, up, s))
            tick()
        m = float(np.mean(ts))
        means[up] = m
        out.append(
            CaseResult(
                f"{label} vs the flat",
                f"{m:.1f} s on the flight vs {flat:.1f} s on the flat",
                f"slower than the flat ({STAIR_RUN_M:g} m run)",
                at_least(m, flat + 1e-9),
                m,
                {"stairs_s": m, "flat_s": flat},
            )
        )
    ratio = means[True] / means[False] if means[False] > 0 else math.nan
    out.append(
        CaseResult(
            "RiMEA 2/3: up slower than down",
            f"up {means[True]:.1f} s, down {means[False]:.1f} s (x{ratio:.2f})",
            "up > down",
            Verdict.PASS if ratio > 1.0 else Verdict.FAIL,
            ratio,
        )
    )
    return out


def corner(
    seeds: Sequence[int], tick: Callable[[], None] = _nothing, radius_m: float = 0.25
) -> list[CaseResult]:
    b = load_case("rimea6_corner")
    cfg = egress_config()
    clearance = math.inf
    out_count, last = 0, 0.0
    for s in seeds:
        start = positions_in_rect(
            CORNER_PEOPLE,
            (1.0 + radius_m, 8.0 - radius_m),
            (11.0 + radius_m, 13.0 - radius_m),
            min_distance_m=2 * radius_m,
            seed=s * SEED_STRIDE + 6,
        )
        sim = _simulation(b, cfg, start)
        sim.reset(s)
        while not sim.done:
            sim.step()
            act = sim.people_status == PersonStatus.ACTIVE
            if act.any():
                d = wall_clearance_m(b, sim.people_floor[act], sim.people_pos[act])
                clearance = min(clearance, float(d.min()))
        res = sim.result()
        out_count += res.evacuated
        last = max(last, float(np.nanmax(sim.people_event_time)))
        tick()
    total = CORNER_PEOPLE * len(seeds)
    ok = clearance >= radius_m - 1e-9 and out_count == total
    return [
        CaseResult(
            "RiMEA 6: 20 people round a 90-degree corner",
            f"closest centre to a wall {clearance:.3f} m; {out_count}/{total} out, last at {last:.1f} s",
            f">= {radius_m:g} m (body radius) every tick; all out",
            Verdict.PASS if ok else Verdict.FAIL,
            clearance,
            {"clearance_m": clearance, "evacuated": out_count, "population": total},
        )
    ]


def room_runs(
    seeds: Sequence[int], widths_m: Iterable[int], tick: Callable[[], None] = _nothing
) -> dict[int, list[EgressRun]]:
    """The 8 x 5 m room with 100 people for each door width; the same positions for every width."""
    cfg = egress_config()
    runs: dict[int, list[EgressRun]] = {w: [] for w in widths_m}
    for s in seeds:
        start = room_positions(load_case("room_door_1m"), ROOM_PEOPLE, s * SEED_STRIDE + 4, cfg.body_radius_m)
        for w in runs:
            runs[w].append(run_egress(load_case(f"room_door_{w}m"), cfg, start, s))
            tick()
    return runs


def rooms(runs: dict[int, list[EgressRun]]) -> list[CaseResult]:
    flows = {w: float(np.mean([r.flow_per_s for r in rs])) for w, rs in runs.items()}
    one = flows[1]
    times = [r.evacuation_time_s for r in runs[1]]
    out = [
        CaseResult(
            "IMO 4: 100 people, 8 x 5 m room, 1 m door",
            f"{one:.2f} p/s (10th-90th person; all out at {np.mean(times):.1f} s)",
            "0.9-1.33 p/s",
            within(one, 0.9, 1.33),
            one,
            {"flow_per_s": one, "evacuation_time_s": float(np.mean(times))},
        )
    ]
    widths = sorted(flows)
    out.append(
        CaseResult(
            "Door widths (RiMEA 12 style): flow vs width",
            ", ".join(f"{w} m: {flows[w]:.2f} p/s" for w in widths),
            "flow rises with width",
            strictly_increasing([flows[w] for w in widths]),
            flows[widths[-1]] / flows[widths[0]],
            {f"flow_{w}m_per_s": flows[w] for w in widths},
        )
    )
    return out


def hall(
    seeds: Sequence[int],
    tick: Callable[[], None] = _nothing,
    people: int = HALL_PEOPLE,
    names: tuple[str, str] = ("hall_four_exits", "hall_two_exits"),
    label: str = "20 x 12 m hall",
    config: SimConfig | None = None,
) -> list[CaseResult]:
    """IMO 9 style: the hall with four exits, then two; the same start positions for both."""
    cfg = egress_config() if config is None else config
    four_b, two_b = load_case(names[0]), load_case(names[1])
    four, two = [], []
    for s in seeds:
        start = room_positions(four_b, people, s * SEED_STRIDE + 9, cfg.body_radius_m)
        four.append(run_egress(four_b, cfg, start, s).evacuation_time_s)
        tick()
        two.append(run_egress(two_b, cfg, start, s).evacuation_time_s)
        tick()
    t4, t2 = float(np.mean(four)), float(np.mean(two))
    ratio = t2 / t4
    return [
        CaseResult(
            f"IMO 9 style: {people} people, {label}, 4 exits then 2",
            f"{t4:.1f} s with four, {t2:.1f} s with two: x{ratio:.2f}",
            "ratio 1.6-2.4",
            within(ratio, 1.6, 2.4),
            ratio,
            {"four_exits_s": t4, "two_exits_s": t2},
        )
    ]


def large_halls(seeds: Sequence[int], tick: Callable[[], None] = _nothing) -> list[CaseResult]:
    """IMO 9 style at 600 and 1,000 people: halls of 30 x 16 and 40 x 20 m (1.25 p/m2, as the
    300-person hall), four 1 m exits in the short walls, then two. Smoke off and a longer limit: two
    1 m exits take longer than the 200 s the default smoke leaves a person."""
    cfg = replace(egress_config(), max_duration_s=LARGE_HALL_DURATION_S, smoke_damage_per_s=0.0)
    out = []
    for n, (w, d) in zip(LARGE_HALLS, ((30, 16), (40, 20)), strict=True):
        out += hall(seeds, tick, n, (f"hall_{n}_four_exits", f"hall_{n}_two_exits"), f"{w} x {d} m hall", cfg)
    return out


def passage_case(door_m: int, passage_m: int) -> str:
    return f"room_passage_door_{door_m}m_passage_{passage_m}m"


def passage_positions(n: int, seed: int, radius_m: float) -> np.ndarray:
    """``n`` start positions in the 10 x 10 m room of the passage cases (not in the passage)."""
    (x0, x1), (y0, y1) = PASSAGE_ROOM_M
    x, y = (x0 + radius_m, x1 - radius_m), (y0 + radius_m, y1 - radius_m)
    return positions_in_rect(n, x, y, min_distance_m=2 * radius_m, seed=seed)


def passage_runs(
    seeds: Sequence[int],
    tick: Callable[[], None] = _nothing,
    jupedsim: bool = False,
    cases: Sequence[tuple[int, int]] = PASSAGE_CASES,
) -> dict[tuple[int, int], tuple[list[EgressRun], list[EgressRun]]]:
    """Per (door, passage) case: the firescape runs and (with ``jupedsim``) JuPedSim's at its own
    step, from the same start positions and speeds; the same positions for every case."""
    cfg = egress_config()
    out: dict[tuple[int, int], tuple[list[EgressRun], list[EgressRun]]] = {c: ([], []) for c in cases}
    for s in seeds:
        start = passage_positions(PASSAGE_PEOPLE, s * SEED_STRIDE + 13, cfg.body_radius_m)
        for case, (fs, js) in out.items():
            b = load_case(passage_case(*case))
            fs.append(run_egress(b, cfg, start, s))
            if jupedsim:
                sim = _simulation(b, cfg, start)
                sim.reset(s)
                speeds = np.array(sim.people_speed)
                js.append(run_jupedsim(b, start, speeds, cfg.body_radius_m, JUPEDSIM_DT_S))
            tick()
    return out


def passages(runs: dict[tuple[int, int], tuple[list[EgressRun], list[EgressRun]]]) -> list[CaseResult]:
    """IMO 4's criterion with a 2 m passage behind the 1 m door, and (where JuPedSim ran) the flow
    of every case against JuPedSim's."""
    out = []
    fs = runs[(1, 2)][0] if (1, 2) in runs else []
    one = _mean_flow(fs)
    t, stuck = _mean_complete(fs)
    out.append(
        CaseResult(
            "IMO 4 with a passage: 100 people, 10 x 10 m room, 1 m door into a 2 m passage",
            f"{one:.2f} p/s (10th-90th person out at the passage's end; all out at {t:.1f} s{stuck})",
            "0.9-1.33 p/s",
            within(one, 0.9, 1.33),
            one,
            {"flow_per_s": one, "evacuation_time_s": t},
        )
    )
    for (door, passage), (fs, js) in runs.items():
        if not js:
            continue
        ff, fj = _mean_flow(fs), _mean_flow(js)
        tf, stuck_f = _mean_complete(fs)
        tj, stuck_j = _mean_complete(js)
        ratio = ff / fj
        out.append(
            CaseResult(
                f"vs JuPedSim: {door} m door into a {passage} m passage, 100 people",
                f"firescape {ff:.2f} p/s / {tf:.1f} s{stuck_f}; JuPedSim (dt {JUPEDSIM_DT_S:g} s) "
                f"{fj:.2f} p/s / {tj:.1f} s{stuck_j}: flow x{ratio:.2f}",
                "flow 0.8-1.25 x JuPedSim's",
                within(ratio, 0.8, 1.25),
                ratio,
                {"firescape_flow_per_s": ff, "jupedsim_flow_per_s": fj, "firescape_s": tf, "jupedsim_s": tj},
            )
        )
    return out


def _span(values: Sequence[float], unit: str) -> str:
    if len(values) == 1:
        return "1 seed"
    return f"{min(values):.1f}-{max(values):.1f} {unit} over {len(values)} seeds"


# ---------------------------------------------------------------------------------- JuPedSim
class JuPedSimMissing(RuntimeError):
    """The optional extra is not installed."""


def import_jupedsim():
    """``(jupedsim, shapely)`` or ``JuPedSimMissing`` naming the extra to install."""
    try:
        import jupedsim
        import shapely
    except ImportError as exc:
        raise JuPedSimMissing(
            f"the JuPedSim comparison needs the optional extra: pip install 'firescape[validation]' ({exc})"
        ) from None
    return jupedsim, shapely


def walkable_polygon(building: Building, floor: int = 0):
    """The floor's walkable cells (every non-wall cell) as one shapely polygon, and the part of its
    exit cells where firescape counts a person out: beyond each exit cell's middle towards the
    outside (``kernels.has_left``; the whole cell for an exit with no outside direction).

    The cells' shared corners are dropped (``simplify(0)``): a straight wall is one segment, as a
    JuPedSim user would draw it (the cell-by-cell outline triples JuPedSim's cost per step).
    """
    import_jupedsim()
    from shapely.geometry import Polygon, box
    from shapely.ops import unary_union

    cs = building.cell_size_m
    cells = building.cells[floor]
    outward = exit_directions(np.ascontiguousarray(building.cells, dtype=np.int8))[floor]

    def union(mask: np.ndarray):
        rr, cc = np.nonzero(mask)
        boxes = [box(c * cs, r * cs, (c + 1) * cs, (r + 1) * cs) for r, c in zip(rr, cc, strict=True)]
        return unary_union(boxes).simplify(0)

    gates = []
    for r, c in zip(*np.nonzero(cells == CellType.EXIT), strict=True):
        cell = box(c * cs, r * cs, (c + 1) * cs, (r + 1) * cs)
        ox, oy = outward[r, c]
        if ox == 0.0 and oy == 0.0:
            gates.append(cell)
            continue
        mx, my, big = (c + 0.5) * cs, (r + 0.5) * cs, 4.0 * cs
        # the half-plane beyond the middle: from the centre line outwards
        px, py = -oy * big, ox * big
        half = Polygon(
            [(mx + px, my + py), (mx - px, my - py), (mx - px + ox * big, my - py + oy * big),
             (mx + px + ox * big, my + py + oy * big)]
        )  # fmt: skip
        gates.append(cell.intersection(half))
    return union(cells != CellType.WALL), unary_union(gates).simplify(0)


def run_jupedsim(
    building: Building,
    positions: np.ndarray,
    speeds_mps: np.ndarray,
    radius_m: float,
    dt_s: float,
    max_duration_s: float = MAX_DURATION_S,
    stall_s: float = JUPEDSIM_STALL_S,
) -> EgressRun:
    """The same room egress in JuPedSim's collision-free speed model (its default parameters).

    Stops early when no one has got out for ``stall_s`` (a deadlock at the door); those left
    inside have NaN exit times.
    """
    jps, _ = import_jupedsim()
    area, exits = walkable_polygon(building)
    sim = jps.Simulation(model=jps.CollisionFreeSpeedModel(), geometry=area, dt=dt_s)
    exit_id = sim.add_exit_stage(exits)
    journey = sim.add_journey(jps.JourneyDescription([exit_id]))
    for (_, x, y), v in zip(positions, speeds_mps, strict=True):
        sim.add_agent(
            jps.CollisionFreeSpeedModelAgentParameters(
                journey_id=journey,
                stage_id=exit_id,
                position=(float(x), float(y)),
                radius=float(radius_m),
                desired_speed=float(v),
            )
        )
    n = len(positions)
    times: list[float] = []
    updates = 0
    last_out = 0.0
    t0 = time.perf_counter()
    while sim.agent_count() > 0 and sim.elapsed_time() < max_duration_s - 1e-9:
        if sim.elapsed_time() - last_out > stall_s:
            break
        before = sim.agent_count()
        updates += before
        sim.iterate()
        if sim.agent_count() < before:
            last_out = sim.elapsed_time()
            times.extend([last_out] * (before - sim.agent_count()))
    wall = time.perf_counter() - t0
    exit_times = np.full(n, np.nan)
    exit_times[: len(times)] = times
    return EgressRun(np.sort(exit_times), updates, wall)


def _mean_complete(runs: Sequence[EgressRun]) -> tuple[float, str]:
    """The mean evacuation time over the runs that got everyone out, and a note on those that did not
    (a deadlock at the door leaves people inside)."""
    done = [r.evacuation_time_s for r in runs if math.isfinite(r.evacuation_time_s)]
    left = [int(np.isnan(r.exit_times_s).sum()) for r in runs if not math.isfinite(r.evacuation_time_s)]
    note = f" ({sum(left)} stuck in {len(left)} of {len(runs)} runs)" if left else ""
    return (float(np.mean(done)) if done else math.nan), note


def _mean_flow(runs: Sequence[EgressRun]) -> float:
    flows = [r.flow_per_s for r in runs if math.isfinite(r.flow_per_s)]
    return float(np.mean(flows)) if flows else math.nan


def compare_jupedsim(
    seeds: Sequence[int], tick: Callable[[], None] = _nothing, doors_m: Sequence[int] = JUPEDSIM_DOORS_M
) -> list[CaseResult]:
    """firescape and JuPedSim side by side in one run: the 8 x 5 m room, 100 people, per door width.

    Times and flows are compared with JuPedSim at its own default step (``JUPEDSIM_DT_S``, where its
    model is stable); agent-updates per second at firescape's step for both (same dt), where
    JuPedSim's times are also reported.
    """
    import_jupedsim()
    cfg = egress_config()
    out = []
    for w in doors_m:
        b = load_case(f"room_door_{w}m")
        fs, same, ref = [], [], []
        for s in seeds:
            start = room_positions(b, ROOM_PEOPLE, s * SEED_STRIDE + 4, cfg.body_radius_m)
            fs.append(run_egress(b, cfg, start, s))
            sim = _simulation(b, cfg, start)
            sim.reset(s)
            speeds = np.array(sim.people_speed)
            same.append(run_jupedsim(b, start, speeds, cfg.body_radius_m, cfg.dt_s))
            ref.append(run_jupedsim(b, start, speeds, cfg.body_radius_m, JUPEDSIM_DT_S))
            tick()
        tf, stuck_f = _mean_complete(fs)
        tj, stuck_j = _mean_complete(ref)
        ts, stuck_s = _mean_complete(same)
        ff, fj = _mean_flow(fs), _mean_flow(ref)
        uf = sum(r.agent_updates for r in fs) / sum(r.wall_s for r in fs)
        uj = sum(r.agent_updates for r in same) / sum(r.wall_s for r in same)
        ratio = tf / tj
        details = {
            "firescape_s": tf,
            "jupedsim_s": tj,
            "jupedsim_same_dt_s": ts,
            "firescape_flow_per_s": ff,
            "jupedsim_flow_per_s": fj,
            "firescape_updates_per_s": uf,
            "jupedsim_updates_per_s": uj,
        }
        out.append(
            CaseResult(
                f"vs JuPedSim: room egress, {w} m door, 100 people",
                f"firescape {tf:.1f} s / {ff:.2f} p/s{stuck_f}; JuPedSim (dt {JUPEDSIM_DT_S:g} s) "
                f"{tj:.1f} s / {fj:.2f} p/s{stuck_j}: x{ratio:.2f}",
                "time 0.8-1.25 x JuPedSim's",
                within(ratio, 0.8, 1.25),
                ratio,
                details,
            )
        )
        out.append(
            CaseResult(
                f"vs JuPedSim: agent-updates per second, {w} m door",
                f"firescape {uf:,.0f}/s, JuPedSim {uj:,.0f}/s at dt {cfg.dt_s:g} s both: x{uf / uj:.1f} "
                f"(JuPedSim at dt {cfg.dt_s:g} s: {ts:.1f} s{stuck_s})",
                ">= 3 x JuPedSim's",
                at_least(uf / uj, 3.0),
                uf / uj,
                details,
            )
        )
    return out


# ---------------------------------------------------------------------------------- the suite
def _warm_up() -> None:
    """Compile (or load) the kernels before anything is timed."""
    b = load_case("room_door_1m")
    sim = _simulation(b, egress_config(), np.array([[0.0, 2.5, 2.5], [0.0, 3.5, 3.5]]))
    sim.reset(0)
    sim.step()
    sim.advance(max_ticks=5)


def run_validation(seeds: int = 3, *, jupedsim: bool = False, progress: bool = True) -> list[CaseResult]:
    """Every case for seeds 0..seeds-1 (and, with ``jupedsim``, the side-by-side comparison)."""
    if seeds < 1:
        raise ValueError(f"seeds: expected >= 1, got {seeds}")
    if jupedsim:
        import_jupedsim()
    radius = SimConfig().body_radius_m
    ss = list(range(seeds))
    units = seeds * (
        1 + 2 + 1 + len(DOOR_WIDTHS_M) + 2 + 2 * len(LARGE_HALLS) + len(PASSAGE_CASES)
        + (len(JUPEDSIM_DOORS_M) if jupedsim else 0)
    )  # fmt: skip
    with tqdm(total=units, desc="validate", unit="run", disable=not progress, leave=False) as bar:

        def tick() -> None:
            bar.update(1)

        _warm_up()
        results = rimea1(ss, tick)
        results += stairs(ss, tick)
        results += corner(ss, tick, radius)
        results += rooms(room_runs(ss, DOOR_WIDTHS_M, tick))
        results += hall(ss, tick)
        results += large_halls(ss, tick)
        results += passages(passage_runs(ss, tick, jupedsim))
        if jupedsim:
            results += compare_jupedsim(ss, tick)
    return results


COLUMNS = ("case", "measured", "criterion", "verdict")


def format_table(results: Sequence[CaseResult]) -> str:
    """A plain-text table: case, measured figure, criterion, verdict."""
    rows = [COLUMNS] + [tuple(r.as_row().values()) for r in results]
    widths = [max(len(row[k]) for row in rows) for k in range(len(COLUMNS))]
    lines = ["  ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True)).rstrip() for row in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def format_markdown(results: Sequence[CaseResult]) -> str:
    lines = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    for r in results:
        lines.append("| " + " | ".join(v.replace("|", "/") for v in r.as_row().values()) + " |")
    return "\n".join(lines) + "\n"


def format_csv(results: Sequence[CaseResult]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow([*COLUMNS, "value"])
    for r in results:
        w.writerow([*r.as_row().values(), repr(r.value)])
    return buf.getvalue()


def save_results(results: Sequence[CaseResult], path: str | Path) -> Path:
    """Write the results atomically as CSV (``.csv``) or a markdown table (``.md``)."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".csv":
        return write_text_atomic(path, format_csv(results))
    if suffix == ".md":
        return write_text_atomic(path, format_markdown(results))
    raise ValueError(f"{path}: expected a .csv or .md file for the validation results")
