"""Training throughput: env steps per second inside ``firescape train``, and where the time goes.

Runs the trainer on a shipped config for ``--steps`` env steps (summed over envs) in a temporary
folder and prints the steps per second of the whole run and the share of wall time spent in env
stepping, in the actor's, the critic's and the fire agent's inference during the rollouts, and in
the updates. Works on any checkout of the project (it wraps the trainer's parts by name), so the
same command measures "before" and "after"::

    PYTHONPATH=src python benchmarks/bench_train.py --config configs/train/rlr_optimized.yaml --steps 8192
    PYTHONPATH=src python benchmarks/bench_train.py --config configs/train/rlr_optimized.yaml --steps 8192 \
        --collection overlapped

With ``--collection overlapped`` the updates run in a learner thread beside the rollouts: their
time overlaps the rest, and the main thread's wait for the learner is shown apart ("waiting for
the learner"); env stepping, inference, waiting and other then add up to the wall time.

Figures depend on the machine and on what else runs on it: compare only runs of the same hour.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from collections import defaultdict
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="configs/train/rlr_basic.yaml")
    parser.add_argument("--steps", type=int, default=8192, help="env steps to train (default: 8192)")
    parser.add_argument("--num-envs", type=int, default=None)
    parser.add_argument("--workers", type=int, default=None)
    parser.add_argument(
        "--collection", choices=("sync", "overlapped"), default=None, help="override the config's"
    )
    args = parser.parse_args()

    import threading

    import torch

    from firescape.rl import trainer as tr
    from firescape.rl.config import load_train_config
    from firescape.rl.models import FireActorCritic, RobotActor, RobotCritic

    cfg = load_train_config(args.config)
    changes = {"max_steps": args.steps, "checkpoint_interval": 10**9, "summary_freq": 10**9}
    if args.num_envs is not None:
        changes["num_envs"] = args.num_envs
        changes["workers"] = min(cfg.workers, args.num_envs)
    if args.workers is not None:
        changes["workers"] = args.workers
    if args.collection is not None:
        from firescape.rl.config import Collection  # not in trainers before collection: overlapped

        changes["collection"] = Collection(args.collection)
    cfg = cfg.replace(**changes)
    spent: dict[str, float] = defaultdict(float)
    lock = threading.Lock()

    def timed(name, fn):
        def wrapper(*a, **k):
            t0 = time.perf_counter()
            try:
                return fn(*a, **k)
            finally:
                with lock:
                    spent[name] += time.perf_counter() - t0

        return wrapper

    def rollout_only(name, fn):
        """Time ``fn`` when the rollouts call it (main thread, no gradient), not in an update."""

        def wrapper(self, *a, **k):
            if threading.current_thread() is not threading.main_thread() or torch.is_grad_enabled():
                return fn(self, *a, **k)
            if in_update[0]:
                return fn(self, *a, **k)
            return timed(name, fn)(self, *a, **k)

        return wrapper

    in_update = [False]
    RobotActor.forward_group = rollout_only("actor inference", RobotActor.forward_group)
    RobotCritic.value_and_baseline = rollout_only("critic inference", RobotCritic.value_and_baseline)
    RobotCritic.value = rollout_only("critic inference", RobotCritic.value)
    FireActorCritic.forward = rollout_only("fire inference", FireActorCritic.forward)
    FireActorCritic.value = rollout_only("fire inference", FireActorCritic.value)
    # the update proper: Trainer._learn where it exists (in the learner thread when overlapped),
    # else the whole Trainer._update (which then includes its checkpoint at the first update)
    learn_name = "_learn" if hasattr(tr.Trainer, "_learn") else "_update"
    learn = getattr(tr.Trainer, learn_name)

    def timed_learn(self, *a, **k):
        main = threading.current_thread() is threading.main_thread()
        if main:
            in_update[0] = True
        try:
            return timed("update", learn)(self, *a, **k)
        finally:
            if main:
                in_update[0] = False

    setattr(tr.Trainer, learn_name, timed_learn)
    if hasattr(tr.Trainer, "_join_learner"):
        tr.Trainer._join_learner = timed("waiting for the learner", tr.Trainer._join_learner)
    original_init = tr.Trainer.__init__

    def init(self, *a, **k):
        original_init(self, *a, **k)
        self.venv.step = timed("env step", self.venv.step)

    tr.Trainer.__init__ = init
    import resource

    def cpu_s(who: int) -> float:
        usage = resource.getrusage(who)
        return usage.ru_utime + usage.ru_stime

    cpu0 = cpu_s(resource.RUSAGE_SELF), cpu_s(resource.RUSAGE_CHILDREN)
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        trainer_box = {}

        def keep(t):
            trainer_box["t"] = t

        tr.train(cfg, Path(tmp) / "run", progress=False, on_update=keep)
        wall = time.perf_counter() - t0
    trainer = trainer_box.get("t")
    steps = trainer.step if trainer else args.steps
    updates = trainer.updates if trainer else 0
    collection = getattr(getattr(cfg, "collection", None), "value", "sync")
    print(
        f"{args.config}: {steps:,} env steps, {updates} updates, {cfg.num_envs} envs, "
        f"{cfg.workers} workers, buffer {cfg.robots.buffer_size:,}, batch {cfg.robots.batch_size}, "
        f"collection {collection}"
    )
    print(f"wall {wall:.1f} s: {steps / wall:.1f} env steps/s inside train")
    overlapped = collection == "overlapped"
    main_parts = ["env step", "actor inference", "critic inference", "fire inference"]
    main_parts.append("waiting for the learner" if overlapped else "update")
    for name in main_parts:
        print(f"  {name:23s} {spent[name]:7.1f} s  {100 * spent[name] / wall:5.1f} %")
    other = wall - sum(spent[name] for name in main_parts)
    print(f"  {'other':23s} {other:7.1f} s  {100 * other / wall:5.1f} %")
    if overlapped:
        name = "update"
        print(f"  {'update (learner thread)':23s} {spent[name]:7.1f} s  {100 * spent[name] / wall:5.1f} %")
    # CPU time of the trainer's process and of its env workers (children, counted once they have
    # exited, at the end of train): on a quiet machine of C cores the wall time is at least their
    # sum / C, whatever else runs
    main_cpu = cpu_s(resource.RUSAGE_SELF) - cpu0[0]
    workers_cpu = cpu_s(resource.RUSAGE_CHILDREN) - cpu0[1]
    total = main_cpu + workers_cpu
    print(
        f"cpu {total:.1f} s (trainer process {main_cpu:.1f} s, env workers {workers_cpu:.1f} s): "
        f"{1000 * total / max(1, steps):.2f} ms of CPU per env step"
    )


if __name__ == "__main__":
    main()
