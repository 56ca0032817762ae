"""Simulator speed: a script, not a test. Prints a compact table.

    python benchmarks/bench_sim.py [--episodes 10] [--ticks 300] [--quick]

(a) simulated seconds per wall-clock second on the default building (60 people, the planner's
    robots if the planner strategy imports, else no robots; fire level L3 if it loads, else random fire);
(b) cost per tick at 60, 600 and 6000 people on generated buildings sized to hold them (no fire), the
    ticks run in compiled calls of many ticks (``Simulation.advance``) as the runner runs them;
(c) first-run compile time (fresh NUMBA_CACHE_DIR) and warm-cache start-up time, in subprocesses.
"""

from __future__ import annotations

import os

os.environ["NUMBA_NUM_THREADS"] = "1"  # before numba is imported

import argparse  # noqa: E402
import platform  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from firescape.building import default_building, generate_building  # noqa: E402
from firescape.sim.fire import FireMode, FireScenario  # noqa: E402
from firescape.sim.simulation import Simulation  # noqa: E402


def _strategy():
    try:
        from firescape.policies import make_strategy

        return make_strategy("planner"), "planner"
    except Exception as e:  # the planner strategy is optional here
        return None, f"none ({type(e).__name__})"


def _scenario():
    try:
        return FireScenario.from_name("L3"), "L3"
    except Exception as e:
        return FireScenario(FireMode.RANDOM), f"random ({type(e).__name__})"


def _episode(sim: Simulation, strategy, seed: int) -> tuple[float, float, int]:
    """(simulated s, wall s, ticks) of one whole episode, played as ``firescape run`` plays it: the
    strategy acts, then the ticks until it acts again run in one compiled call (``Simulation.advance``,
    which also stops after every tick with events)."""
    t0 = time.perf_counter()
    sim.reset(seed)
    if strategy is not None:
        strategy.reset(sim)
    ticks = 0
    while not sim.done:
        if strategy is not None:
            strategy.act(sim)
            ticks += sim.advance(max_ticks=strategy.ticks_to_next_act(sim))
        else:
            ticks += sim.advance()
    return sim.t_s, time.perf_counter() - t0, ticks


def bench_episodes(n_episodes: int) -> list[tuple[str, str]]:
    strategy, s_label = _strategy()
    fire, f_label = _scenario()
    sim = Simulation(default_building(), fire=fire, robots=strategy is not None, population=60)
    _episode(sim, strategy, 10_000)  # warm-up (compiles on a cold cache)
    sim_s = wall_s = 0.0
    ticks = 0
    survival = []
    for seed in range(n_episodes):
        s, w, k = _episode(sim, strategy, seed)
        sim_s += s
        wall_s += w
        ticks += k
        survival.append(sim.result().survival_rate)
    rows = [
        ("setup", f"default building, 60 people, robots: {s_label}, fire: {f_label}, {n_episodes} episodes"),
        ("simulated s / wall s", f"{sim_s / wall_s:,.0f}"),
        ("ticks / s", f"{ticks / wall_s:,.0f}"),
        ("mean episode", f"{sim_s / n_episodes:.1f} s simulated in {wall_s / n_episodes * 1e3:.0f} ms"),
        ("mean survival", f"{np.mean(survival):.3f}"),
    ]
    if strategy is not None:  # the same episodes without the strategy's own Python work
        sim_s2 = wall2 = 0.0
        for seed in range(n_episodes):
            s, w, _ = _episode(sim, None, seed)
            sim_s2 += s
            wall2 += w
        rows.append(("  idle robots (sim only)", f"{sim_s2 / wall2:,.0f} simulated s / wall s"))
    return rows


SIZES = [(60, 40, 60), (600, 80, 120), (6000, 160, 240)]


def bench_scaling(ticks: int, warmup: int = 20) -> list[tuple[str, str]]:
    rows = []
    for n, r, c in SIZES:
        t0 = time.perf_counter()
        b = generate_building(1, rows=r, cols=c, population_per_floor=n // 3)
        gen_s = time.perf_counter() - t0
        sim = Simulation(b, fire=FireScenario(FireMode.NONE))
        sim.reset(0)
        for _ in range(warmup):
            sim.step()
        walked = float(sim.active_ticks_per_floor.sum())
        t0 = time.perf_counter()
        done = 0
        while done < ticks and not sim.done:
            done += sim.advance(max_ticks=ticks - done)
        elapsed = time.perf_counter() - t0
        ticks_run = max(done, 1)
        active = float(sim.active_ticks_per_floor.sum()) - walked
        per_tick = elapsed / ticks_run * 1e6
        mean_active = active / ticks_run
        rows.append(
            (
                f"{n:>5} people, {b.rows}x{b.cols}x{b.n_floors}",
                f"{per_tick:9.1f} us/tick  {per_tick / n:6.2f} us/person  "
                f"({mean_active:.0f} active on average; building generated in {gen_s:.1f} s)",
            )
        )
    return rows


_STARTUP = (
    "import time; t = time.perf_counter(); "
    "from firescape.building import default_building; from firescape.sim.simulation import Simulation; "
    "sim = Simulation(default_building()); sim.reset(0); sim.step(); "
    "print(time.perf_counter() - t)"
)


def bench_startup() -> list[tuple[str, str]]:
    rows = []
    with tempfile.TemporaryDirectory(prefix="firescape-numba-") as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache, NUMBA_NUM_THREADS="1")
        for label in ("cold cache (compile)", "warm cache"):
            t0 = time.perf_counter()
            out = subprocess.run(
                [sys.executable, "-c", _STARTUP], env=env, capture_output=True, text=True, check=True
            )
            total = time.perf_counter() - t0
            inner = float(out.stdout.strip().splitlines()[-1])
            rows.append((label, f"{inner:6.2f} s import+reset+step, {total:6.2f} s whole process"))
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=10)
    ap.add_argument("--ticks", type=int, default=300)
    ap.add_argument("--quick", action="store_true", help="2 episodes, 50 ticks")
    args = ap.parse_args()
    if args.quick:
        args.episodes, args.ticks = 2, 50
    cpu = platform.processor() or platform.machine()
    print(
        f"firescape simulator benchmark  (python {platform.python_version()}, {cpu}, "
        f"NUMBA_NUM_THREADS={os.environ['NUMBA_NUM_THREADS']}, cpus {os.cpu_count()})"
    )
    sections = [
        ("(a) whole episodes", lambda: bench_episodes(args.episodes)),
        (f"(b) cost per tick, no fire, {args.ticks} ticks after warm-up", lambda: bench_scaling(args.ticks)),
        ("(c) start-up", bench_startup),
    ]
    for title, fn in sections:
        print(f"\n{title}")
        rows = fn()
        width = max(len(k) for k, _ in rows)
        for k, v in rows:
            print(f"  {k:<{width}}  {v}")


if __name__ == "__main__":
    main()
