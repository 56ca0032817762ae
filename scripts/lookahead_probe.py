"""How much can the robots' decisions add over the planner? The planner and the lookahead robots
(:mod:`firescape.strategies.lookahead`) on the same episodes, paired by seed.

    python scripts/lookahead_probe.py --level L4 L5 --episodes 10 --futures 0      # the oracle
    python scripts/lookahead_probe.py --level L4 L5 --episodes 10 --futures 3      # sampled futures
    python scripts/lookahead_probe.py --level fire-agent:vs-greedy --seed 1000000 --episodes 6 \
        --future-sources fire-agent      # against a fire agent, rollouts sampling its policy

One CSV row per episode (``--out``, appended; a rerun skips the rows already there) and a table of
the means and the paired gains with their standard errors. ``--futures 0`` scores every alternative
on the episode's true future (an upper bound, not a strategy a robot could follow).

Against a trained fire agent (``--level fire-agent:NAME``, played as ``firescape run`` plays it) the
sampled futures' sources still to come are drawn uniformly at random (``--future-sources uniform``,
the default) or by the same fire agent, its policy sampled in each rollout wherever a source is due
(``--future-sources fire-agent``, :class:`firescape.policies.fire_agents.FireAgentSources`): does the
adversary's fire give the robots anything to foresee? The oracle cannot play a fire agent.
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

FIELDS = [
    "level",
    "seed",
    "futures",
    "resample_sources",
    "future_sources",
    "margin",
    "window_s",
    "planner_survival",
    "planner_global_health",
    "lookahead_survival",
    "lookahead_global_health",
    "decisions",
    "overrides",
    "source_draws",
    "wall_s",
]
FUTURE_SOURCES = ("uniform", "fire-agent")
# the columns' names in files written before the planner had its own name (it was called greedy)
LEGACY_FIELDS = {"greedy_survival": "planner_survival", "greedy_global_health": "planner_global_health"}


def _episode(job: tuple[str, int, int, bool, str, float, float]) -> dict[str, object]:
    from firescape.building import default_building
    from firescape.policies.fire_agent_names import is_fire_agent_level
    from firescape.sim.fire import FireScenario
    from firescape.sim.simulation import Simulation
    from firescape.strategies.lookahead import LookaheadSettings, LookaheadStrategy
    from firescape.strategies.planner import PlannerStrategy

    level, seed, futures, resample_sources, future_sources, margin, window_s = job
    t0 = time.perf_counter()
    out: dict[str, object] = {
        "level": level,
        "seed": seed,
        "futures": futures,
        "resample_sources": int(resample_sources),
        "future_sources": future_sources,
        "margin": margin,
        "window_s": window_s,
    }
    settings = LookaheadSettings(
        window_s=window_s, futures=futures, margin=margin, resample_sources=resample_sources
    )
    lookahead = LookaheadStrategy(settings)
    out["source_draws"] = 0
    if is_fire_agent_level(level):
        # the episodes as 'firescape run --level fire-agent:NAME' plays them (the env, the agent's
        # actions sampled from the seed), the lookahead driving the robots in place of a fresh one
        from firescape.policies.fire_agents import FireAgentEpisodes

        building = default_building()
        for name in ("planner", "lookahead"):
            driver = lookahead if name == "lookahead" else None
            episodes = FireAgentEpisodes(name, building, level, driver=driver)
            sampler = None
            if driver is not None and future_sources == "fire-agent":
                sampler = lookahead.source_sampler = episodes.source_sampler()
            result, _ = episodes.play(seed)
            out[f"{name}_survival"] = 100.0 * result.survival_rate
            out[f"{name}_global_health"] = result.global_health
            if sampler is not None:
                out["source_draws"] = sampler.calls
    else:
        sim = Simulation(default_building(), fire=FireScenario.from_name(level), robots=True)
        for name, strategy in (("planner", PlannerStrategy()), ("lookahead", lookahead)):
            sim.reset(seed)
            strategy.reset(sim)
            while not sim.done:
                strategy.act(sim)
                sim.advance(max_ticks=strategy.ticks_to_next_act(sim))
            result = sim.result()
            out[f"{name}_survival"] = 100.0 * result.survival_rate
            out[f"{name}_global_health"] = result.global_health
    out["decisions"] = lookahead.decisions
    out["overrides"] = lookahead.overrides_chosen
    out["wall_s"] = round(time.perf_counter() - t0, 1)
    return out


def _mean_sem(values: list[float]) -> tuple[float, float]:
    n = len(values)
    mean = sum(values) / n
    var = sum((v - mean) ** 2 for v in values) / (n - 1) if n > 1 else float("nan")
    return mean, math.sqrt(var / n) if n > 1 else float("nan")


def summarise(rows: list[dict[str, object]]) -> str:
    lines = [
        f"{'level':6} {'n':>3}  {'planner surv.':>13}  {'lookahead':>9}  {'gain':>12}  "
        f"{'planner GH':>10}  {'lookahead':>9}  {'gain':>12}  overrides"
    ]
    levels = sorted({str(r["level"]) for r in rows})
    for level in [*levels, "all"]:
        mine = [r for r in rows if level in ("all", r["level"])]
        if not mine:
            continue
        gs = [float(r["planner_survival"]) for r in mine]
        ls = [float(r["lookahead_survival"]) for r in mine]
        gh = [float(r["planner_global_health"]) for r in mine]
        lh = [float(r["lookahead_global_health"]) for r in mine]
        ds, ss = _mean_sem([b - a for a, b in zip(gs, ls, strict=True)])
        dh, sh = _mean_sem([b - a for a, b in zip(gh, lh, strict=True)])
        share = sum(int(r["overrides"]) for r in mine) / max(1, sum(int(r["decisions"]) for r in mine))
        lines.append(
            f"{level:6} {len(mine):>3}  {_mean_sem(gs)[0]:>13.1f}  {_mean_sem(ls)[0]:>9.1f}  "
            f"{ds:>+6.1f} ± {ss:<4.1f}  {_mean_sem(gh)[0]:>10.2f}  {_mean_sem(lh)[0]:>9.2f}  "
            f"{dh:>+6.2f} ± {sh:<4.2f}  {100 * share:.0f} %"
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--level", nargs="+", default=["L1", "L2", "L3", "L4", "L5"])
    ap.add_argument("--episodes", type=int, default=10, help="seeds --seed .. --seed + N - 1 per level")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--futures", type=int, default=3, help="sampled futures per alternative; 0: the true one")
    ap.add_argument("--keep-sources", action="store_true", help="sampled futures keep the level's sources")
    ap.add_argument(
        "--future-sources",
        choices=FUTURE_SOURCES,
        default="uniform",
        help="against a fire agent (--level fire-agent:NAME): the sampled futures' sources to come at "
        "random cells (uniform) or sampled from the same fire agent in each rollout (fire-agent)",
    )
    ap.add_argument("--margin", type=float, default=0.0, help="score points an alternative must gain")
    ap.add_argument("--window", type=float, default=10.0, help="seconds a choice is held")
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--out", type=Path, default=None, help="CSV of one row per episode (appended)")
    args = ap.parse_args(argv)
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")
    agents = [level.startswith("fire-agent:") for level in args.level]
    if any(agents) and args.futures == 0:
        ap.error("--futures 0 (the oracle) needs the fire's future, which a fire agent does not give")
    if args.future_sources == "fire-agent" and not all(agents):
        ap.error("--future-sources fire-agent needs every --level to be a fire agent (fire-agent:NAME)")

    def key(level: str, seed: int) -> tuple:
        return (
            level,
            seed,
            args.futures,
            int(not args.keep_sources),
            args.future_sources,
            args.margin,
            args.window,
        )

    done: dict[tuple, dict[str, object]] = {}
    if args.out is not None and args.out.exists():
        with args.out.open(newline="") as fh:
            for read in csv.DictReader(fh):
                raw = {LEGACY_FIELDS.get(k, k): v for k, v in read.items()}
                if None in raw.values() or not raw.get("wall_s"):
                    continue  # a row cut short by an interruption
                raw["future_sources"] = raw.get("future_sources") or "uniform"  # rows from before the option
                k = (raw["level"], int(raw["seed"]), int(raw["futures"]), int(raw["resample_sources"]))
                k = (*k, raw["future_sources"], float(raw["margin"]), float(raw["window_s"]))
                done[k] = raw
    jobs = [
        (level, seed, args.futures, not args.keep_sources, args.future_sources, args.margin, args.window)
        for level in args.level
        for seed in range(args.seed, args.seed + args.episodes)
        if key(level, seed) not in done
    ]
    seeds = range(args.seed, args.seed + args.episodes)
    rows = [done[key(level, s)] for level in args.level for s in seeds if key(level, s) in done]
    sink = None
    if args.out is not None:
        # the rows kept, rewritten atomically (drops a row cut short), then new rows appended
        tmp = args.out.with_name(args.out.name + ".tmp")
        with tmp.open("w", newline="") as fh:
            kept = csv.DictWriter(fh, fieldnames=FIELDS)
            kept.writeheader()
            kept.writerows(done.values())
        os.replace(tmp, args.out)
        sink = args.out.open("a", newline="")
        writer = csv.DictWriter(sink, fieldnames=FIELDS)
    try:
        with ProcessPoolExecutor(max_workers=max(1, args.workers)) as pool:
            for row in pool.map(_episode, jobs):
                rows.append(row)
                if sink is not None:
                    writer.writerow(row)
                    sink.flush()
                print(
                    f"{row['level']} seed {row['seed']}: planner {row['planner_survival']:.1f} %, "
                    f"lookahead {row['lookahead_survival']:.1f} % ({row['wall_s']} s)",
                    file=sys.stderr,
                    flush=True,
                )
    finally:
        if sink is not None:
            sink.close()
    print(summarise(rows))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
