"""Large buildings and the per-agent-update comparison with JuPedSim (issue 29, step 3): a script,
not a test.

    python benchmarks/bench_large.py [--part building|room|all] [--floors 8] [--per-floor 250]
        [--strategies planner greedy] [--episodes 1] [--profile] [--people 100 1000 5000] [--rounds 3]

(a) ``building``: a generated building (``generate_building``, seed 0, its default 40 x 60 cells,
    which hold 250 people a floor) of ``--floors`` floors x ``--per-floor`` people, played with random
    fire and each strategy's robots to the episode's end (``SimConfig.max_duration_s``, 300 s), then
    once with no fire, smoke damage off (otherwise everyone still inside dies at 200 s: 100 health
    at 0.5 per s) and a 1,500 s limit to see that everyone leaves (no gridlock). Printed: the
    real-time factor (simulated s per wall s), us per agent-update (people walking x ticks), peak
    resident memory (``getrusage``), people out / dead / still inside, and with ``--profile`` the
    no-fire runs' people inside per floor every 100 simulated s. A warm-up episode first compiles
    the kernels; its time is printed and excluded.
(b) ``room``: the issue's protocol beside JuPedSim (``firescape[validation]``): one open 100 x 60 m
    room with a 2 m exit, people placed uniformly (``validation.room_positions``), single thread, each
    simulator at its own default step (firescape 0.1 s, JuPedSim 0.01 s), timed over the first 5
    simulated seconds after a warm-up; firescape then JuPedSim, alternated over ``--rounds``, the
    same start positions and speeds for both (``validation.run_egress`` and ``run_jupedsim``).
"""

from __future__ import annotations

import os

os.environ["NUMBA_NUM_THREADS"] = "1"  # before numba is imported

import argparse  # noqa: E402
import platform  # noqa: E402
import resource  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from dataclasses import replace  # noqa: E402

import numpy as np  # noqa: E402

from firescape.building import Building, generate_building  # noqa: E402
from firescape.building.loader import building_from_data  # noqa: E402
from firescape.building.model import CellType  # noqa: E402
from firescape.evaluation import validation as V  # noqa: E402
from firescape.policies import make_strategy  # noqa: E402
from firescape.sim.config import SimConfig  # noqa: E402
from firescape.sim.fire import FireMode, FireScenario  # noqa: E402
from firescape.sim.simulation import Simulation  # noqa: E402
from firescape.sim.state import PersonStatus  # noqa: E402

ROOM_W_M, ROOM_D_M, ROOM_EXIT_M = 100, 60, 2
TIMED_S = 5.0  # the protocol's first simulated seconds
GRIDLOCK_LIMIT_S = 1500.0


def peak_rss_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # kB on Linux


# ------------------------------------------------------------------------------ (a) the building
def play(
    sim: Simulation,
    strategy,
    seed: int,
    horizon_s: float | None = None,
    profile: list[tuple[float, np.ndarray, np.ndarray]] | None = None,
    every_s: float = 100.0,
) -> tuple[float, float, int]:
    """(simulated s, wall s of the loop, agent-updates) of one episode from reset, as ``firescape run``
    plays it; stops at ``horizon_s`` if given. With ``profile``, appends (t, people inside per floor
    they are on, people inside per floor they started on) at t = 0 and every ``every_s`` simulated
    seconds (the runs of ticks stop there; that changes nothing in the episode) and at the end."""
    sim.reset(seed)
    start_floor = np.array(sim.people_floor)

    def sample() -> None:
        st = np.asarray(sim.people_status)
        inside = (st == PersonStatus.ACTIVE) | (st == PersonStatus.IN_STAIRS)
        by_start = np.bincount(start_floor[inside], minlength=sim.building.n_floors)
        profile.append((sim.t_s, sim.people_inside_per_floor().copy(), by_start))

    if strategy is not None:
        strategy.reset(sim)
    walked0 = int(sim.active_ticks_per_floor.sum())
    dt = sim.config.dt_s
    mark = 0.0
    t0 = time.perf_counter()
    while True:
        if profile is not None and sim.t_s >= mark - 1e-9:
            sample()
            mark += every_s
        if sim.done or (horizon_s is not None and sim.t_s >= horizon_s - 1e-9):
            break
        ticks = 1 << 30
        if strategy is not None:
            strategy.act(sim)
            ticks = strategy.ticks_to_next_act(sim)
        if profile is not None:
            ticks = min(ticks, max(1, round((mark - sim.t_s) / dt)))
        sim.advance(max_ticks=ticks)
    wall = time.perf_counter() - t0
    if profile is not None and profile[-1][0] < sim.t_s:
        sample()
    return sim.t_s, wall, int(sim.active_ticks_per_floor.sum()) - walked0


def print_profile(profile: list[tuple[float, np.ndarray, np.ndarray]]) -> None:
    """The people inside (walking or on the stairs) per floor over time: by the floor they are on
    (on the stairs: the floor of the flight's door, or the landing they wait at), and by the floor
    they started on."""
    n_floors = len(profile[0][1])
    head = " ".join(f"{'F' + str(f + 1):>4}" for f in range(n_floors))
    print(f"      t (s) | on floor: {head} | started on: {head} | inside")
    for t, on, start in profile:
        a = " ".join(f"{int(k):4d}" for k in on)
        b = " ".join(f"{int(k):4d}" for k in start)
        print(f"    {t:7.1f} |           {a} |             {b} | {int(on.sum()):6d}")


def outcome(sim: Simulation) -> str:
    st = np.asarray(sim.people_status)
    out = int((st == PersonStatus.EVACUATED).sum())
    dead = int(((st == PersonStatus.DEAD_SMOKE) | (st == PersonStatus.DEAD_FIRE)).sum())
    inside = int(((st == PersonStatus.ACTIVE) | (st == PersonStatus.IN_STAIRS)).sum())
    t = np.asarray(sim.people_event_time)[st == PersonStatus.EVACUATED]
    last = f", last out at {t.max():.1f} s" if out else ""
    return f"{out} out, {dead} dead, {inside} still inside{last}"


def bench_building(
    floors: int, per_floor: int, strategies: list[str], episodes: int, per_floor_profile: bool = False
) -> None:
    t0 = time.perf_counter()
    b = generate_building(0, n_floors=floors, population_per_floor=per_floor)
    print(
        f"  building: generate_building(0, n_floors={floors}, population_per_floor={per_floor}), "
        f"{b.n_floors} floors of {b.rows} x {b.cols} cells of {b.cell_size_m:g} m, "
        f"{sum(b.population_per_floor)} people (generated in {time.perf_counter() - t0:.1f} s)"
    )
    exit_m = float((b.cells[0] == CellType.EXIT).sum()) * b.cell_size_m
    print(f"  ground-floor exit cells: {exit_m:g} m in all; stairwells: {len(b.stairwells)}")
    print(f"  peak RSS after imports and generation: {peak_rss_mib():.0f} MiB")
    for name in strategies:
        strategy = make_strategy(name)
        sim = Simulation(b, fire=FireScenario(FireMode.RANDOM), robots=True)
        t0 = time.perf_counter()
        play(sim, strategy, 10_000, horizon_s=30.0)  # warm-up: compiles on a cold cache
        warm = time.perf_counter() - t0
        for seed in range(episodes):
            sim_s, wall, updates = play(sim, strategy, seed)
            print(
                f"  {name:>8} robots, random fire, seed {seed}: {sim_s:.0f} s simulated in {wall:.1f} s "
                f"wall: "
                f"x{sim_s / wall:.1f} real time, {wall / max(updates, 1) * 1e6:.2f} us per agent-update "
                f"({updates:,} updates); {outcome(sim)}; peak RSS {peak_rss_mib():.0f} MiB "
                f"(warm-up {warm:.1f} s excluded)"
            )
    cfg = replace(SimConfig(), max_duration_s=GRIDLOCK_LIMIT_S, smoke_damage_per_s=0.0)
    for name in strategies[:1] + ["none"]:
        strategy = None if name == "none" else make_strategy(name)
        sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.NONE), robots=strategy is not None)
        profile: list[tuple[float, np.ndarray, np.ndarray]] = []
        sim_s, wall, updates = play(sim, strategy, 0, profile=profile if per_floor_profile else None)
        print(
            f"  {name:>8} robots, no fire, smoke off, {GRIDLOCK_LIMIT_S:.0f} s limit, seed 0: ended at "
            f"{sim_s:.1f} s in {wall:.1f} s wall (x{sim_s / wall:.1f}, "
            f"{wall / max(updates, 1) * 1e6:.2f} us per agent-update); {outcome(sim)}"
        )
        if per_floor_profile:
            print_profile(profile)


# ------------------------------------------------------------------------------ (b) the room
def open_room() -> Building:
    """The protocol's room: 100 x 60 m of 1 m cells, walls round it, a 2 m exit mid-way along the
    east (60 m) wall."""
    w, d = ROOM_W_M + 2, ROOM_D_M + 2
    rows = ["#" * w] + ["#" + "." * ROOM_W_M + "#" for _ in range(ROOM_D_M)] + ["#" * w]
    mid = d // 2
    for r in range(mid - ROOM_EXIT_M // 2, mid - ROOM_EXIT_M // 2 + ROOM_EXIT_M):
        rows[r] = rows[r][:-1] + "E"
    data = {
        "firescape_building": 1,
        "name": f"Open room {ROOM_W_M} x {ROOM_D_M} m, {ROOM_EXIT_M} m exit",
        "cell_size_m": 1.0,
        "floors": [{"name": "Room", "population": 1, "map": "\n".join(rows) + "\n"}],
    }
    return building_from_data(data, file="<bench_large open room>")


def bench_room(sizes: list[int], rounds: int) -> None:
    V.import_jupedsim()
    import jupedsim

    b = open_room()
    cfg = replace(V.egress_config(), max_duration_s=TIMED_S)
    print(
        f"  {b.name}; firescape dt {cfg.dt_s:g} s, JuPedSim {jupedsim.__version__} dt {V.JUPEDSIM_DT_S:g} s "
        f"(collision-free speed model); first {TIMED_S:g} simulated s; {rounds} rounds alternated"
    )
    warm = V.room_positions(b, 100, 999, cfg.body_radius_m)  # warm-up: compile, load JuPedSim
    V.run_egress(b, cfg, warm, 0)
    V.run_jupedsim(b, warm, np.full(len(warm), 1.3), cfg.body_radius_m, V.JUPEDSIM_DT_S, max_duration_s=0.5)
    for n in sizes:
        start = V.room_positions(b, n, n, cfg.body_radius_m)
        sim = Simulation(b, config=cfg, fire=FireScenario(FireMode.NONE), robots=False, start_positions=start)
        sim.reset(0)
        speeds = np.array(sim.people_speed)
        fs_us, js_us, fs_wall, js_wall = [], [], [], []
        for _ in range(rounds):
            f = V.run_egress(b, cfg, start, 0)
            j = V.run_jupedsim(b, start, speeds, cfg.body_radius_m, V.JUPEDSIM_DT_S, max_duration_s=TIMED_S)
            fs_us.append(f.wall_s / f.agent_updates * 1e6)
            js_us.append(j.wall_s / j.agent_updates * 1e6)
            fs_wall.append(f.wall_s)
            js_wall.append(j.wall_s)
        ratios = [j / f for f, j in zip(fs_us, js_us, strict=True)]
        per_sim = [j / f for f, j in zip(fs_wall, js_wall, strict=True)]
        med = statistics.median
        per_round = ", ".join(f"{r:.2f}" for r in ratios)
        print(
            f"  {n:>5} people: firescape {med(fs_us):.3f} us/agent-update "
            f"({med(fs_wall) / TIMED_S * 1e3:.1f} ms per simulated s), JuPedSim "
            f"{med(js_us):.3f} us/agent-update "
            f"({med(js_wall) / TIMED_S * 1e3:.1f} ms per simulated s); firescape faster per agent-update "
            f"x{med(ratios):.2f} (rounds {per_round}), per simulated s x{med(per_sim):.1f}"
        )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--part", choices=("building", "room", "all"), default="all")
    ap.add_argument("--floors", type=int, default=8)
    ap.add_argument("--per-floor", type=int, default=250)
    ap.add_argument("--strategies", nargs="+", default=["planner", "greedy"])
    ap.add_argument("--episodes", type=int, default=1)
    ap.add_argument(
        "--profile", action="store_true", help="(a): people inside per floor every 100 s of the no-fire runs"
    )
    ap.add_argument(
        "--people", type=int, nargs="+", default=[100, 1000, 5000], help="room sizes (one or more)"
    )
    ap.add_argument("--rounds", type=int, default=3)
    args = ap.parse_args()
    print(
        f"firescape large-building benchmark  (python {platform.python_version()}, "
        f"{platform.processor() or platform.machine()}, NUMBA_NUM_THREADS={os.environ['NUMBA_NUM_THREADS']}, "
        f"cpus {os.cpu_count()})"
    )
    if args.part in ("building", "all"):
        print("\n(a) a large generated building")
        bench_building(args.floors, args.per_floor, args.strategies, args.episodes, args.profile)
    if args.part in ("room", "all"):
        print("\n(b) per agent-update beside JuPedSim: the open room")
        bench_room(args.people, args.rounds)


if __name__ == "__main__":
    main()
