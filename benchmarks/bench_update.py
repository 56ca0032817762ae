"""The cost of one MA-POCA update, in float32 and under bfloat16 autocast, on one real buffer.

Trains a shipped config until its first full buffer, keeps that buffer and the networks' and
optimiser's state, then runs ``POCAOptimizer.update`` on it again and again from the same state,
alternating float32 with ``torch.autocast("cpu", dtype=torch.bfloat16)``, one torch thread, and
prints the seconds of each run and its mean losses (they differ under bf16: that is the rounding's
effect on the first update, not a learning curve)::

    PYTHONPATH=src python benchmarks/bench_update.py --config configs/train/rlr_optimized.yaml --repeats 2

Figures depend on the machine and on what else runs on it: compare only runs of the same hour.
"""

from __future__ import annotations

import argparse
import contextlib
import copy
import os
import tempfile
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")


class _FirstBuffer(Exception):
    pass


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="configs/train/rlr_optimized.yaml")
    parser.add_argument("--repeats", type=int, default=2)
    args = parser.parse_args()

    import torch

    from firescape.rl import poca
    from firescape.rl.config import load_train_config
    from firescape.rl.trainer import Trainer

    torch.set_num_threads(1)
    kept: dict = {}
    update = poca.POCAOptimizer.update

    def keep_first(self, buffer, step, generator, decoupled=False):
        kept["optimizer"] = self
        kept["buffer"] = copy.deepcopy(buffer)
        kept["state"] = copy.deepcopy(
            (self.actor.state_dict(), self.critic.state_dict(), self.optimizer.state_dict())
        )
        raise _FirstBuffer

    poca.POCAOptimizer.update = keep_first
    cfg = load_train_config(args.config).replace(checkpoint_interval=10**9, summary_freq=10**9)
    with tempfile.TemporaryDirectory() as tmp, contextlib.suppress(_FirstBuffer):
        Trainer(cfg, os.path.join(tmp, "run"), progress=False).run()
    poca.POCAOptimizer.update = update
    opt, buffer = kept["optimizer"], kept["buffer"]
    experiences = int(sum(s.alive.sum() for s in buffer.segments))
    print(f"{args.config}: one buffer of {experiences:,} robot experiences, {cfg.robots.num_epoch} epochs")
    for _ in range(args.repeats):
        for precision in ("float32", "bfloat16"):
            actor, critic, adam = kept["state"]
            opt.actor.load_state_dict(actor)
            opt.critic.load_state_dict(critic)
            opt.optimizer.load_state_dict(adam)
            generator = torch.Generator().manual_seed(0)
            start = time.perf_counter()
            if precision == "bfloat16":
                with torch.autocast("cpu", dtype=torch.bfloat16):
                    stats = update(opt, buffer, 0, generator)
            else:
                stats = update(opt, buffer, 0, generator)
            seconds = time.perf_counter() - start
            print(
                f"{precision:9s} {seconds:6.2f} s   policy loss {stats.policy_loss:+.4f}  value loss "
                f"{stats.value_loss:.4f}  baseline loss {stats.baseline_loss:.4f}  "
                f"entropy {stats.entropy:.4f}"
            )


if __name__ == "__main__":
    main()
