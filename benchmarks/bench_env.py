"""Learning-interface speed: a script, not a test. Prints a compact table.

    python benchmarks/bench_env.py [--seconds 8] [--population 60] [--fire adversary] [--quick]

For a single ``parallel_env`` and for ``vector_env`` with 16 and 64 envs (workers=0: all in this
process; workers=2: two spawned worker processes), with uniformly random actions and auto-reset:

- env steps / s: decisions of one env (one ``step()`` of a single env = one row of a batched step);
- robot decisions / s: live robots acting (``needs_action``), summed over envs;
- simulated s / wall s: simulated time advanced, summed over envs;
- start-up: building the envs (and starting the workers) plus the first ``reset()``.

Each configuration first runs a few warm-up steps, then steps for ``--seconds`` of wall time.
"""

from __future__ import annotations

import os

os.environ.setdefault("NUMBA_NUM_THREADS", "1")  # before numba is imported (workers always use 1)

import argparse  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

import firescape  # noqa: E402
from firescape.env import batched_random_actions  # noqa: E402

WARMUP_STEPS = 3


def bench_single(seconds: float, config: dict) -> dict:
    t0 = time.perf_counter()
    env = firescape.parallel_env(**config)
    env.reset(seed=0)
    startup = time.perf_counter() - t0
    for k, agent in enumerate(env.possible_agents):
        env.action_space(agent).seed(k)
    robots = [a for a in env.possible_agents if a != "fire"]
    episode = 0
    steps = decisions = 0
    sim_s = 0.0
    needs = dict.fromkeys(env.possible_agents, True)

    def one_step() -> tuple[int, float]:
        nonlocal episode, needs
        t_before = env.sim.t_s
        acting = sum(1 for a in robots if a in env.agents and needs.get(a, False))
        _, _, _, _, infos = env.step({a: env.action_space(a).sample() for a in env.agents})
        advanced = env.sim.t_s - t_before
        needs = {a: infos[a]["needs_action"] for a in infos}
        if not env.agents:
            episode += 1
            _, infos = env.reset(seed=episode)
            needs = {a: infos[a]["needs_action"] for a in infos}
        return acting, advanced

    for _ in range(WARMUP_STEPS):
        one_step()
    t0 = time.perf_counter()
    while (wall := time.perf_counter() - t0) < seconds:
        acting, advanced = one_step()
        steps += 1
        decisions += acting
        sim_s += advanced
    env.close()
    return {
        "label": "parallel_env (1 env)",
        "startup": startup,
        "wall": wall,
        "env_steps": steps,
        "decisions": decisions,
        "sim_s": sim_s,
        "episodes": episode,
    }


def bench_vector(num_envs: int, workers: int, seconds: float, config: dict) -> dict:
    t0 = time.perf_counter()
    venv = firescape.vector_env(num_envs, workers=workers, seed=0, **config)
    _, infos = venv.reset()
    startup = time.perf_counter() - t0
    rng = np.random.default_rng(0)
    robot_cols = [k for k, a in enumerate(venv.possible_agents) if a != "fire"]
    state = {"infos": infos, "episodes": 0}

    def one_step() -> tuple[int, float]:
        before = state["infos"]
        acting = int(before["needs_action"][:, robot_cols].sum())
        _, _, _, _, infos = venv.step(batched_random_actions(venv, rng))
        advanced = 0.0
        for i, episode in enumerate(infos["episode"]):
            if episode is None:
                advanced += infos["t_s"][i] - before["t_s"][i]
            else:  # auto-reset: the rest of the old episode, then the new one's t_s (0)
                advanced += episode["duration_s"] - before["t_s"][i] + infos["t_s"][i]
                state["episodes"] += 1
        state["infos"] = infos
        return acting, advanced

    for _ in range(WARMUP_STEPS):
        one_step()
    steps = decisions = 0
    sim_s = 0.0
    t0 = time.perf_counter()
    while (wall := time.perf_counter() - t0) < seconds:
        acting, advanced = one_step()
        steps += 1
        decisions += acting
        sim_s += advanced
    venv.close()
    return {
        "label": f"vector_env({num_envs}, workers={workers})",
        "startup": startup,
        "wall": wall,
        "env_steps": steps * num_envs,
        "batch_steps": steps,
        "decisions": decisions,
        "sim_s": sim_s,
        "episodes": state["episodes"],
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=8.0, help="wall time measured per configuration")
    ap.add_argument("--population", type=int, default=60)
    ap.add_argument("--fire", default="adversary", choices=["random", "adversary", "level"])
    ap.add_argument("--quick", action="store_true", help="2 s per configuration, 16 envs only")
    args = ap.parse_args()
    seconds = 2.0 if args.quick else args.seconds
    config = {"fire": args.fire, "population": args.population}
    cpu = platform.processor() or platform.machine()
    print(
        f"firescape env benchmark  (python {platform.python_version()}, {cpu}, cpus {os.cpu_count()}, "
        f"NUMBA_NUM_THREADS={os.environ['NUMBA_NUM_THREADS']})"
    )
    print(
        f"default building, {args.population} people, fire={args.fire}, random actions, "
        f"{seconds:g} s measured per row after {WARMUP_STEPS} warm-up steps\n"
    )
    batches = [16] if args.quick else [16, 64]
    runs = [lambda: bench_single(seconds, config)]
    for n in batches:
        for workers in (0, 2):
            runs.append(lambda n=n, w=workers: bench_vector(n, w, seconds, config))
    header = (
        f"{'configuration':<26} {'env steps/s':>11} {'robot decisions/s':>18} {'sim s/wall s':>13} "
        f"{'episodes':>9} {'start-up s':>11}"
    )
    print(header)
    print("-" * len(header))
    for run in runs:
        r = run()
        print(
            f"{r['label']:<26} {r['env_steps'] / r['wall']:>11.1f} {r['decisions'] / r['wall']:>18.1f} "
            f"{r['sim_s'] / r['wall']:>13.0f} {r['episodes']:>9d} {r['startup']:>11.2f}",
            flush=True,
        )


if __name__ == "__main__":
    main()
