"""Count the pinned: people who stood in a 1.5 m box, not queueing, for their last 60 s inside and
did not get out (``firescape.sim.stalls``). A script, not a test.

    python benchmarks/pinned.py [--building default] [--level none L1] [--strategy none greedy planner]
                                [--seeds 20] [--list]

Prints, per (strategy, level), the pinned per episode and every stall (60 s in a box without
queueing, whether the person got out in the end or not).
"""

from __future__ import annotations

import os

os.environ.setdefault("NUMBA_NUM_THREADS", "1")  # before numba is imported

import argparse  # noqa: E402

from firescape.building import default_building, generate_building  # noqa: E402
from firescape.policies import make_strategy  # noqa: E402
from firescape.sim.fire import FireMode, FireScenario  # noqa: E402
from firescape.sim.simulation import Simulation  # noqa: E402
from firescape.sim.stalls import StallWatch  # noqa: E402


def _scenario(level: str) -> FireScenario:
    return FireScenario(FireMode.NONE) if level == "none" else FireScenario.from_name(level)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--building", default="default", help="'default' or 'generated:SEED'")
    ap.add_argument("--level", nargs="+", default=["none", "L1"], help="'none' (no fire) or level names")
    ap.add_argument("--strategy", nargs="+", default=["none", "greedy", "planner"])
    ap.add_argument("--seeds", type=int, default=20, help="episodes per cell (seeds 0..N-1)")
    ap.add_argument("--list", action="store_true", help="print every pinned person")
    args = ap.parse_args()
    if args.building == "default":
        building = default_building()
    else:
        building = generate_building(seed=int(args.building.split(":", 1)[1]))
    print(f"building {args.building}, seeds 0..{args.seeds - 1}")
    print(f"{'strategy':<8} {'level':<6} {'pinned/ep':>9} {'stalls/ep':>9} {'deaths/ep':>9}")
    for strategy_name in args.strategy:
        for level in args.level:
            probe = make_strategy(strategy_name)
            sim = Simulation(building, fire=_scenario(level), robots=probe.robots_present)
            pinned, stalls, deaths = [], 0, 0
            for seed in range(args.seeds):
                strategy = make_strategy(strategy_name)
                sim.reset(seed)
                strategy.reset(sim)
                watch = StallWatch(sim)
                watch.sample()
                while not sim.done:
                    strategy.act(sim)
                    sim.step()
                    watch.sample()
                r = sim.result()
                deaths += r.smoke_deaths + r.fire_deaths
                stalls += len(watch.stalls())
                pinned += [(seed, p) for p in watch.pinned()]
            n = args.seeds
            row = f"{len(pinned) / n:>9.2f} {stalls / n:>9.2f} {deaths / n:>9.2f}"
            print(f"{strategy_name:<8} {level:<6} {row}")
            if args.list:
                for seed, p in pinned:
                    print(
                        f"    seed {seed} person {p.person} floor {p.floor + 1} "
                        f"at ({p.x_m:.1f}, {p.y_m:.1f}) "
                        f"{p.start_s:.0f}-{p.end_s:.0f} s, {p.final_status.name.lower()}, "
                        f"target {p.target_kind.name.lower()}"
                    )


if __name__ == "__main__":
    main()
