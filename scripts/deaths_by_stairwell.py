"""Who dies where: for one strategy and level, every person's first stairwell, whether they were ever
in a robot's team, and how their episode ended, summed over seeds (per episode). A diagnosis tool,
not a test.

    python scripts/deaths_by_stairwell.py --strategy greedy --level L4 --episodes 10
    python scripts/deaths_by_stairwell.py --strategy rlr-b-clone --level L3 --episodes 10

Scripted strategies drive a bare ``Simulation`` (``Simulation.run``: the same acts as ``firescape
run``); learned ones play through their env (sampled actions, seeded from the episode seed). The
simulator's per-tick ``step`` hook watches every tick. Stairwells go by the building's names.
"""

from __future__ import annotations

import argparse
import os
from collections import Counter

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from firescape.building import default_building, load_building  # noqa: E402
from firescape.policies import make_strategy  # noqa: E402
from firescape.policies.learned import LearnedStrategy  # noqa: E402
from firescape.sim.fire import FireScenario  # noqa: E402
from firescape.sim.simulation import Simulation  # noqa: E402
from firescape.sim.state import PersonMode, PersonStatus  # noqa: E402


class _Watch:
    """Records, tick by tick, each person's first stairwell and whether they ever followed a robot."""

    def __init__(self, sim: Simulation) -> None:
        b = sim.building
        self.sim = sim
        cs = b.cell_size_m
        self.doors = [
            ((d.col + 0.5) * cs, (d.row + 0.5) * cs, d.floor, b.stairwells[d.stairwell].name)
            for d in b.stair_doors
        ]
        self.prev = np.asarray(sim.people_status).copy()
        self.first: dict[int, tuple[str, int]] = {}
        self.team = np.zeros(sim.n_people, dtype=bool)

    def _well(self, i: int) -> str:
        """The stairwell whose door on the person's floor is nearest to them."""
        x, y = self.sim.people_pos[i]
        f = int(self.sim.people_floor[i])
        near = min((np.hypot(x - dx, y - dy), name) for dx, dy, df, name in self.doors if df == f)
        return near[1]

    def tick(self) -> None:
        sim = self.sim
        status = np.asarray(sim.people_status)
        self.team |= np.asarray(sim.people_mode) == PersonMode.FOLLOWER
        entered = (status == PersonStatus.IN_STAIRS) & (self.prev != PersonStatus.IN_STAIRS)
        for i in np.flatnonzero(entered):
            if int(i) not in self.first:
                self.first[int(i)] = (self._well(int(i)), int(sim.people_floor[i]) + 1)
        self.prev = status.copy()

    def tally(self, counts: Counter) -> None:
        status = np.asarray(self.sim.people_status)
        for i in range(self.sim.n_people):
            well, floor = self.first.get(i, ("none", 0))
            fate = (
                "evacuated" if status[i] == PersonStatus.EVACUATED else PersonStatus(status[i]).name.lower()
            )
            counts[(well, floor, "team" if self.team[i] else "alone", fate)] += 1


def _watched(sim: Simulation) -> _Watch:
    watch = _Watch(sim)
    plain = sim.step

    def step() -> None:
        plain()
        watch.tick()

    sim.step = step  # advance() runs each tick through it while it is set
    return watch


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--strategy", required=True)
    ap.add_argument("--level", default="L3")
    ap.add_argument("--episodes", type=int, default=10)
    ap.add_argument("--building", default=None, help="building file (default: the shipped building)")
    args = ap.parse_args()
    b = load_building(args.building) if args.building else default_building()
    strategy = make_strategy(args.strategy)
    counts: Counter = Counter()
    if isinstance(strategy, LearnedStrategy):
        episodes = strategy.bind(b, args.level)
        for seed in range(args.episodes):
            watches: list[_Watch] = []
            try:
                episodes._play(seed, lambda sim, into=watches: into.append(_watched(sim)))
            finally:
                episodes.env.sim.__dict__.pop("step", None)
            watches[0].tally(counts)
    else:
        sim = Simulation(b, fire=FireScenario.from_name(args.level), robots=strategy.robots_present)
        for seed in range(args.episodes):
            sim.reset(seed)
            strategy.reset(sim)
            watch = _watched(sim)
            sim.run(strategy)  # tick by tick through the watching step
            sim.__dict__.pop("step", None)
            watch.tally(counts)
    n = args.episodes
    print(f"{args.strategy} at {args.level}, {n} episodes (seeds 0-{n - 1}): people per episode")
    print(f"{'first stairwell':<16} {'from floor':>10} {'in a team':>10} {'fate':<12} {'per episode':>11}")
    for (well, floor, team, fate), k in sorted(counts.items()):
        print(f"{well:<16} {floor if floor else '-':>10} {team:>10} {fate:<12} {k / n:>11.2f}")


if __name__ == "__main__":
    main()
