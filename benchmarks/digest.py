"""Result digests: a script, not a test. Prints three md5 digests that a change meant to leave every
result as it is (a refactor, a speed-up) must leave unchanged.

    python benchmarks/digest.py [--only sim|env|csv ...]

- sim: one ``Simulation`` episode on the default building (the planner's robots, fire level L3, seed 0),
  stepped tick by tick; positions, floors, status, health, modes, targets, robots and the burning
  cells every 50 ticks, and the episode's result at the end;
- env: ``vector_env(6, fire="adversary")`` for 150 batched steps of seeded random actions; every
  observation array, reward, termination, truncation and info in order (auto-resets included);
- csv: ``firescape run --strategy none planner --level L1 L3 L5 --episodes 6`` (the CSV it writes,
  which holds no wall-clock column);
- learned: ``firescape run --strategy rlr-o-clone arlr-o-clone --level L3 --episodes 2`` (the shipped
  learned robots, sampled actions: policy loading, observations and the episode runner); the CSV's
  ``strategy`` column names them ``rlr`` and ``arlr``, as they shipped up to 0.2.0, so that the digest
  is comparable across that rename (the policy files, and every other column, are the same);
- train: a short ``firescape train`` of ``configs/train/arlr_basic.yaml`` shrunk to two envs, one
  worker and small buffers, so that both the robots (MA-POCA) and the fire adversary (PPO) update
  twice; every tensor of the final ``policy.pt`` and of the newest checkpoint (its wall time left out);
- exp: ``firescape experiment exp2 --strategies none planner --levels L1 L4 --episodes 3`` (its
  episode rows, aggregates and ANOVA files; the report, which holds wall time, is left out).
"""

from __future__ import annotations

import os

os.environ.setdefault("NUMBA_NUM_THREADS", "1")  # before numba is imported

import argparse  # noqa: E402
import contextlib  # noqa: E402
import hashlib  # noqa: E402
import io  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import torch  # noqa: E402
import yaml  # noqa: E402

import firescape  # noqa: E402
from firescape.building import default_building  # noqa: E402
from firescape.cli.main import main as cli_main  # noqa: E402
from firescape.env import batched_random_actions  # noqa: E402
from firescape.policies import make_strategy  # noqa: E402
from firescape.sim.fire import FireScenario  # noqa: E402
from firescape.sim.simulation import Simulation  # noqa: E402

SIM_SAMPLE_EVERY = 50
ENV_COUNT = 6
ENV_STEPS = 150
CSV_ARGS = ["--strategy", "none", "planner", "--level", "L1", "L3", "L5", "--episodes", "6"]
LEARNED_ARGS = ["--strategy", "rlr-o-clone", "arlr-o-clone", "--level", "L3", "--episodes", "2"]
# the names the learned digest's policies had when it was first taken (they shipped as rlr and arlr)
LEARNED_LABELS = {"rlr-o-clone": "rlr", "arlr-o-clone": "arlr"}
EXP_ARGS = ["--strategies", "none", "planner", "--levels", "L1", "L4", "--episodes", "3", "--workers", "1"]
EXP_FILES = ("episodes.csv", "aggregates.csv", "anova.csv")
TRAIN_CONFIG = Path(__file__).resolve().parent.parent / "configs" / "train" / "arlr_basic.yaml"
TRAIN_SHRINK = {
    "num_envs": 2,
    "workers": 1,
    "max_steps": 1024,
    "checkpoint_interval": 512,
    "summary_freq": 512,
    "robots": {"batch_size": 128, "buffer_size": 512},
    "fire": {"batch_size": 128, "buffer_size": 512},
}


def _feed(h, obj) -> None:
    """Add ``obj`` to the hash: arrays by dtype, shape and bytes; containers in order (dicts by sorted
    key); anything else by its repr."""
    if isinstance(obj, np.ndarray):
        a = np.ascontiguousarray(obj)
        h.update(f"A{a.dtype.str}{a.shape}".encode())
        h.update(a.tobytes())
    elif isinstance(obj, dict):
        h.update(b"{")
        for key in sorted(obj, key=repr):
            h.update(repr(key).encode())
            _feed(h, obj[key])
        h.update(b"}")
    elif isinstance(obj, (list, tuple)):
        h.update(b"[")
        for item in obj:
            _feed(h, item)
        h.update(b"]")
    else:
        h.update(repr(obj).encode())


def sim_digest() -> str:
    sim = Simulation(default_building(), fire=FireScenario.from_name("L3"))
    strategy = make_strategy("planner")
    sim.reset(0)
    strategy.reset(sim)
    h = hashlib.md5()
    while not sim.done:
        strategy.act(sim)
        sim.step()
        if sim.tick % SIM_SAMPLE_EVERY == 0:
            _feed(
                h,
                (
                    sim.tick,
                    sim.t_s,
                    sim.people_pos,
                    sim.people_floor,
                    sim.people_status,
                    sim.people_health,
                    sim.people_mode,
                    sim.people_team,
                    sim.people_target,
                    sim.people_target_kind,
                    sim.robot_pos,
                    sim.robot_alive,
                    sim.burning,
                    sim.spread_per_floor,
                ),
            )
    _feed(h, (sim.tick, sim.people_event_time, sim.people_health, repr(sim.result())))
    return h.hexdigest()


def env_digest() -> str:
    h = hashlib.md5()
    rng = np.random.default_rng(0)
    with firescape.vector_env(ENV_COUNT, seed=0, fire="adversary") as venv:
        _feed(h, venv.reset())
        for _ in range(ENV_STEPS):
            _feed(h, venv.step(batched_random_actions(venv, rng)))
    return h.hexdigest()


def _cli(args: list[str]) -> None:
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        rc = cli_main(args)
    if rc != 0:
        raise SystemExit(f"digest: firescape {' '.join(args)} exited with status {rc}")


def _run_csv_digest(run_args: list[str], labels: dict[str, str] | None = None) -> str:
    """The md5 of the CSV ``firescape run`` writes; ``labels`` renames values of its ``strategy`` column."""
    with tempfile.TemporaryDirectory(prefix="firescape-digest-") as tmp:
        out = Path(tmp) / "runs.csv"
        _cli(["run", *run_args, "--out", str(out), "--no-progress"])
        data = out.read_bytes()
        if labels:
            data = _relabel(data.decode("utf-8"), labels).encode("utf-8")
        return hashlib.md5(data).hexdigest()


def _relabel(text: str, labels: dict[str, str]) -> str:
    """The CSV ``text`` with its ``strategy`` column's values renamed by ``labels`` (nothing else touched)."""
    lines = text.split("\n")
    column = lines[0].split(",").index("strategy")
    for i in range(1, len(lines)):
        cells = lines[i].split(",")
        if len(cells) > column:
            cells[column] = labels.get(cells[column], cells[column])
            lines[i] = ",".join(cells)
    return "\n".join(lines)


def csv_digest() -> str:
    return _run_csv_digest(CSV_ARGS)


def learned_digest() -> str:
    return _run_csv_digest(LEARNED_ARGS, LEARNED_LABELS)


def _merge(base: dict, over: dict) -> dict:
    merged = dict(base)
    for key, value in over.items():
        merged[key] = _merge(base[key], value) if isinstance(value, dict) else value
    return merged


CLOCK_KEYS = ("wall_time_s",)  # checkpoint entries that hold wall-clock time, not results


def _feed_weights(h, path: Path) -> None:
    state = torch.load(path, map_location="cpu", weights_only=True)
    for key in CLOCK_KEYS:
        state.pop(key, None)
    _feed(h, _tensors_to_arrays(state))


def _tensors_to_arrays(obj):
    if isinstance(obj, torch.Tensor):
        return obj.detach().cpu().numpy()
    if isinstance(obj, dict):
        return {key: _tensors_to_arrays(value) for key, value in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_tensors_to_arrays(item) for item in obj]
    return obj


def train_digest() -> str:
    config = _merge(yaml.safe_load(TRAIN_CONFIG.read_text()), TRAIN_SHRINK)
    with tempfile.TemporaryDirectory(prefix="firescape-digest-") as tmp:
        config_path = Path(tmp) / "train.yaml"
        config_path.write_text(yaml.safe_dump(config, sort_keys=False))
        results = Path(tmp) / "results"
        _cli(["train", str(config_path), "--run-id", "digest", "--results", str(results), "--no-progress"])
        run = results / "digest"
        h = hashlib.md5()
        _feed_weights(h, run / "policy.pt")
        checkpoints = sorted((run / "checkpoints").glob("*.pt"))
        if not checkpoints:
            raise SystemExit(f"digest: no checkpoint in {run / 'checkpoints'}")
        _feed_weights(h, checkpoints[-1])
        return h.hexdigest()


def exp_digest() -> str:
    with tempfile.TemporaryDirectory(prefix="firescape-digest-") as tmp:
        out = Path(tmp) / "exp2"
        _cli(["experiment", "exp2", *EXP_ARGS, "--out", str(out), "--no-progress"])
        h = hashlib.md5()
        for name in EXP_FILES:
            h.update(name.encode())
            h.update((out / name).read_bytes())
        return h.hexdigest()


DIGESTS = {
    "sim": sim_digest,
    "env": env_digest,
    "csv": csv_digest,
    "learned": learned_digest,
    "train": train_digest,
    "exp": exp_digest,
}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", nargs="+", choices=list(DIGESTS), default=list(DIGESTS))
    args = ap.parse_args()
    for name in args.only:
        t0 = time.perf_counter()
        digest = DIGESTS[name]()
        print(f"{name:<7} {digest}  ({time.perf_counter() - t0:.1f} s)", flush=True)


if __name__ == "__main__":
    main()
