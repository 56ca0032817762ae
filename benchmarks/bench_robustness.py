"""The robustness experiment's cost per episode: a script, not a test. Prints a table.

    python benchmarks/bench_robustness.py [--strategies none greedy planner rlr arlr rlr-o-clone arlr-o-clone]
        [--sources random L3:drawn fire-agent:vs-greedy-short gwc] [--rounds 3] [--gwc-rounds 1]

For every strategy and fire source on the default building: the seconds to build its episode player
(a ``Simulation``, or a learned strategy's or fire agent's env), then one warm-up episode (seed
1,000,000: compiles, loads; a gwc source after a plain one is not warmed up again) and the wall
time of ``--rounds`` episodes (``--gwc-rounds`` for a gwc source: each is a search of 8 K + 2
episodes), played as the runner plays them (``firescape.evaluation.episode.play_episode``) on one
thread. Sizes the robustness experiment: its time is about the sum over cells of seconds per
episode times the cell's seeds.
"""

from __future__ import annotations

import os

for _name in ("NUMBA_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_name] = "1"  # before numba and torch are imported

import argparse  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402

import torch  # noqa: E402

from firescape.building import default_building  # noqa: E402
from firescape.evaluation.episode import Episode, level_scenario, new_simulation, play_episode  # noqa: E402
from firescape.evaluation.worst_case import is_gwc_level  # noqa: E402
from firescape.policies import make_strategy  # noqa: E402

SEED = 1_000_000  # selection seeds: nothing is chosen by these timings, and no table seed is played


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--strategies",
        nargs="+",
        default=["none", "greedy", "planner", "rlr", "arlr", "rlr-o-clone", "arlr-o-clone"],
    )
    parser.add_argument(
        "--sources", nargs="+", default=["random", "L3:drawn", "fire-agent:vs-greedy-short", "gwc"]
    )
    parser.add_argument("--rounds", type=int, default=3, help="timed episodes per plain cell")
    parser.add_argument("--gwc-rounds", type=int, default=1, help="timed episodes per gwc cell")
    args = parser.parse_args()
    for strategy in args.strategies:  # a policy that does not ship (yet) is refused before any timing
        try:
            make_strategy(strategy)
        except (ValueError, OSError) as exc:
            parser.error(str(exc))
    torch.set_num_threads(1)
    building = default_building()
    print(f"# {platform.processor() or platform.machine()}, python {platform.python_version()}, one thread")
    print("| strategy | source | build (s) | episodes timed | s per episode | min | max |")
    print("|---|---|---|---|---|---|---|")
    for strategy in args.strategies:
        for source in args.sources:
            started = time.perf_counter()
            sim = new_simulation(building, strategy, source, None, None)
            build_s = time.perf_counter() - started
            label = level_scenario(source).label
            gwc = is_gwc_level(source)
            if not gwc or source == args.sources[0]:  # a search warms up on the plain sources before it
                play_episode(sim, Episode(0, strategy, source, label, SEED), building.name)
            rounds = args.gwc_rounds if gwc else args.rounds
            times = []
            for k in range(rounds):
                episode = Episode(0, strategy, source, label, SEED + 1 + k)
                started = time.perf_counter()
                play_episode(sim, episode, building.name)
                times.append(time.perf_counter() - started)
            mean = sum(times) / len(times)
            print(
                f"| {strategy} | {source} | {build_s:.2f} | {rounds} | {mean:.3f} | {min(times):.3f} | "
                f"{max(times):.3f} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
