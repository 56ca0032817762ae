"""``firescape ship-policy``: put a training run's final robot policy in the package, with its card.

:func:`ship_policy` takes a run folder (``results/ID``: its ``policy.pt``, else the policy held in its
newest checkpoint), plays it beside ``none``, ``greedy`` and ``planner`` on the chosen levels
(by default on the selection seeds, ``firescape.seeds.SELECTION_SEEDS``: shipping is choosing) with
the evaluation runner (:class:`~firescape.evaluation.runner.EpisodeRun`, ``workers`` processes), and writes
``<shipped_policy_dir()>/<name>/`` (:mod:`firescape.policies.shipped`): ``card.yaml``, ``card.md``
and, last, ``policy.pt``, each file atomically, so that a reader sees either the old or the new file.

``card.yaml`` keys (read it with :func:`firescape.policies.shipped.load_card`, ``yaml.safe_load``):

``format``            ``"firescape-policy-card v1"``
``name``              the shipped name (``rlr-b``, ``rlr-o``, ``arlr-b``, ``arlr-o``: from scratch;
                      ``rlr-b-clone`` ... ``arlr-o-clone``: clones of the planner)
``description``       what the strategy is (RLR/ARLR, basic/optimized reward, from scratch or a clone)
``policy``            ``file`` (``policy.pt``), ``sha256`` of its bytes, ``step`` it was taken at,
                      ``source`` (the run folder's name and the file it came from, relative to it)
``training``          ``run_id``, ``seed``, ``env_steps``, ``updates`` (robot updates),
                      ``fire_updates``, ``wall_time_s`` (``wall_time_from``: ``checkpoint`` or
                      ``tensorboard``, below) and ``sessions``, ``config`` (the run's saved
                      ``config.yaml``, embedded)
``commit``            the commit the run was trained at (``--commit``), else ``git rev-parse HEAD`` of
                      the checkout the package runs from, else ``"unknown"``
``evaluated_at_commit`` ``git rev-parse HEAD`` of the checkout that ran the evaluation (or ``"unknown"``)
``machine``           ``cpu_cores`` (``os.cpu_count()``), ``platform``, ``python``, ``torch`` of the
                      machine ``ship-policy`` runs on (ship on the machine that trained), and
                      ``hosts``, the host names in the run's TensorBoard event file names
``evaluation``        ``episodes`` per cell, ``seed`` (the first), ``levels``, ``sampled`` (actions
                      sampled as at inference), and ``rows``: one per (strategy, level) with
                      ``strategy``, ``level``, ``n``, ``survival_pct``, ``survival_pct_sem``,
                      ``global_health``, ``global_health_sem`` (means; SEM null for one episode)
``shipped_at``        UTC time of shipping, ISO 8601
``earlier_evaluations`` (after ``firescape reevaluate-policy``, :func:`reevaluate_policy`) the evaluations
                      it replaced, oldest first: ``evaluated_at_commit``, ``replaced_at``, ``evaluation``

``wall_time_s`` is the trainer's own clock saved in the newest checkpoint (every session's time
from its start to that checkpoint, pauses between ``--resume`` sessions left out), when the
checkpoint is of the policy's step and records it. Otherwise it is read from the run's TensorBoard
event files: each training session (the first run and every ``--resume``) writes its own file, and
a file's span is from its first event to its last; the sum over the files leaves out the seconds of
each session before its first logged update, so it is then a lower bound of the training time.
"""

from __future__ import annotations

import datetime
import hashlib
import io
import math
import os
import platform
import re
import subprocess
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import torch
import yaml
from tensorboard.backend.event_processing.event_file_loader import EventFileLoader

from firescape._atomic import write_bytes_atomic, write_text_atomic
from firescape.building import default_building, load_building
from firescape.evaluation.runner import EpisodeRun, summarise
from firescape.policies.shipped import (
    CARD_FILE,
    CARD_MD_FILE,
    CLONE_NAMES,
    POLICY_FILE,
    SHIPPED_NAMES,
    TRAIN_CONFIGS,
    canonical_name,
    load_card,
    shipped_policy_dir,
    shipped_policy_path,
)
from firescape.rl.policy_io import CHECKPOINT_FORMAT, PolicyFileError, load_policy
from firescape.rl.trainer import latest_checkpoint
from firescape.seeds import SELECTION_SEEDS

CARD_FORMAT = "firescape-policy-card v1"
DEFAULT_LEVELS: tuple[str, ...] = ("L1", "L2", "L3", "L4", "L5")
_SCRATCH = "from scratch on the paper's observation"
_CLONE = "cloned from the planner's demonstrations"
DESCRIPTIONS = {
    "rlr-b": f"RLR-B: robots trained (MA-POCA) {_SCRATCH} against random fire, basic reward",
    "rlr-o": f"RLR-O: robots trained (MA-POCA) {_SCRATCH} against random fire, optimized reward "
    "(the paper's RLR)",
    "arlr-b": f"ARLR-B: robots trained (MA-POCA) {_SCRATCH} against the adversarial fire agent (PPO), "
    "basic reward",
    "arlr-o": f"ARLR-O: robots trained (MA-POCA) {_SCRATCH} against the adversarial fire agent (PPO), "
    "optimized reward (the paper's ARLR)",
    "rlr-b-clone": f"RLR-B clone: robots {_CLONE} (MA-POCA with a cloning loss, door deadlines in the "
    "observation) against random fire, basic reward",
    "rlr-o-clone": f"RLR-O clone: robots {_CLONE} (MA-POCA with a cloning loss, the planner's plan in the "
    "observation) against random fire, optimized reward",
    "arlr-b-clone": f"ARLR-B clone: robots {_CLONE} (MA-POCA with a cloning loss, door deadlines in the "
    "observation) against the adversarial fire agent (PPO), basic reward",
    "arlr-o-clone": f"ARLR-O clone: robots {_CLONE} (MA-POCA with a cloning loss, the planner's plan in "
    "the observation) against the adversarial fire agent (PPO), optimized reward",
}

__all__ = ["CARD_FORMAT", "DEFAULT_LEVELS", "ShipError", "card_markdown", "reevaluate_policy", "ship_policy"]


class ShipError(ValueError):
    """A run folder or name that cannot be shipped; the message names it."""


def check_run_fits_name(name: str, config: dict[str, Any], where: str) -> None:
    """A run is shipped only under a name that says what it is: ``arlr*`` trained against the fire
    adversary, ``rlr*`` against random fire, ``-b``/``-o`` with the basic/optimized reward; a clone
    from demonstrations (``robots.behavioral_cloning``), a from-scratch name from none and on the
    paper's observation (``env.route_features: none``). ShipError naming the keys otherwise."""
    env = config.get("env") if isinstance(config.get("env"), dict) else {}
    robots = config.get("robots") if isinstance(config.get("robots"), dict) else {}
    fire = "adversary" if name.startswith("arlr") else "random"
    reward = "basic" if name.split("-")[1] == "b" else "optimized"
    wrong = [
        f"env.{key} is {env.get(key)!r}, not {value!r}"
        for key, value in (("fire", fire), ("reward", reward))
        if env.get(key) != value
    ]
    cloned = robots.get("behavioral_cloning") is not None
    if name in CLONE_NAMES:
        if not cloned:
            wrong.append("robots.behavioral_cloning is not set (a clone learns from demonstrations)")
    else:
        if cloned:
            wrong.append("robots.behavioral_cloning is set (a from-scratch policy uses no demonstrations)")
        if env.get("route_features", "none") != "none":
            wrong.append(
                f"env.route_features is {env.get('route_features')!r}, not 'none' (the paper's observation)"
            )
    if wrong:
        raise ShipError(
            f"{where}: this run cannot ship as {name!r}: {'; '.join(wrong)} "
            f"(a run of configs/train/{TRAIN_CONFIGS[name]}.yaml fits it)"
        )


def _policy_bytes(run_dir: Path) -> tuple[bytes, str, dict[str, Any]]:
    """The final policy file's bytes, where they came from (relative to the run) and its dict."""
    try:
        load_policy(run_dir)  # refuses what is not a usable policy, naming the file
    except PolicyFileError as exc:
        raise ShipError(str(exc).splitlines()[0]) from None
    policy = run_dir / POLICY_FILE
    if policy.is_file():
        data = policy.read_bytes()
        return data, POLICY_FILE, torch.load(io.BytesIO(data), map_location="cpu", weights_only=True)
    ckpt = latest_checkpoint(run_dir)
    assert ckpt is not None  # load_policy found it
    held = torch.load(ckpt, map_location="cpu", weights_only=True)
    assert held.get("format") == CHECKPOINT_FORMAT
    buf = io.BytesIO()
    torch.save(held["policy"], buf)  # the policy file the trainer would have written at that step
    return buf.getvalue(), str(ckpt.relative_to(run_dir)), held["policy"]


def _counters(run_dir: Path, step: int) -> dict[str, int | None]:
    """Env steps and updates from the newest checkpoint (the policy's step if there is none)."""
    ckpt = latest_checkpoint(run_dir)
    out: dict[str, int | None] = {"env_steps": int(step), "updates": None, "fire_updates": None}
    if ckpt is None:
        return out
    try:
        data = torch.load(ckpt, map_location="cpu", weights_only=True)
    except Exception:  # noqa: BLE001 - a damaged checkpoint leaves the counters unknown
        return out
    if isinstance(data, dict) and int(data.get("step", -1)) == int(step):
        out.update(updates=int(data.get("updates", 0)), fire_updates=int(data.get("fire_updates", 0)))
        if "wall_time_s" in data:
            out["checkpoint_wall_time_s"] = float(data["wall_time_s"])
    return out


def training_wall_time(run_dir: str | os.PathLike[str]) -> tuple[float | None, int, list[str]]:
    """``(seconds, sessions, hosts)`` from the run's robot TensorBoard event files (module docstring);
    seconds None without event files."""
    files = sorted((Path(run_dir) / "tensorboard").glob("events.out.tfevents.*"))
    total, sessions, hosts = 0.0, 0, []
    for path in files:
        times = [float(e.wall_time) for e in EventFileLoader(str(path)).Load()]
        if not times:
            continue
        sessions += 1
        total += max(times) - min(times)
        parts = path.name.split(".")
        if len(parts) >= 5 and parts[4] not in hosts:
            hosts.append(parts[4])
    return (round(total, 1) if sessions else None), sessions, hosts


def git_commit() -> str:
    """``git rev-parse HEAD`` of the checkout this package runs from, or ``"unknown"``."""
    try:
        out = subprocess.run(
            ["git", "rev-parse", "HEAD"],
            cwd=Path(__file__).resolve().parent,
            capture_output=True,
            text=True,
            timeout=10,
            check=False,
        )
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    commit = out.stdout.strip()
    return commit if out.returncode == 0 and len(commit) == 40 else "unknown"


def _machine(hosts: list[str]) -> dict[str, Any]:
    return {
        "cpu_cores": os.cpu_count(),
        "platform": platform.platform(),
        "python": platform.python_version(),
        "torch": str(torch.__version__),
        "hosts": hosts,
    }


def _number(value: float, scale: float = 1.0) -> float | None:
    return None if value is None or math.isnan(value) else round(float(value) * scale, 3)


def _evaluate(
    policy_file: Path,
    name: str,
    env: dict[str, Any],
    *,
    episodes: int,
    levels: Sequence[str],
    seed: int,
    workers: int,
    progress: bool,
) -> list[dict[str, Any]]:
    """none, greedy, planner and the policy on ``levels`` (``episodes`` each) on the policy's own building."""
    building = load_building(env["building"]) if env.get("building") else default_building()
    plan = EpisodeRun(
        building,
        ["none", "greedy", "planner", str(policy_file)],
        list(levels),
        range(seed, seed + episodes),
        population=env.get("population"),
        progress=progress,
        workers=workers,
    )
    rows = []
    for entry in summarise(plan.run()):
        rows.append(
            {
                "strategy": name if entry["strategy"] == str(policy_file) else entry["strategy"],
                "level": entry["level"],
                "n": int(entry["n"]),
                "survival_pct": _number(entry["survival_rate_mean"], 100.0),
                "survival_pct_sem": _number(entry["survival_rate_sem"], 100.0),
                "global_health": _number(entry["global_health_mean"]),
                "global_health_sem": _number(entry["global_health_sem"]),
            }
        )
    return rows


def _evaluate_bytes(
    data: bytes, name: str, policy: dict[str, Any], **evaluation: Any
) -> list[dict[str, Any]]:
    """:func:`_evaluate` on a policy file's bytes (written to a temporary file), on the policy's own env."""
    with tempfile.TemporaryDirectory(prefix="firescape-ship-") as tmp:
        probe = Path(tmp) / f"{name}.pt"
        probe.write_bytes(data)
        return _evaluate(probe, name, dict(policy.get("env", {})), **evaluation)


def card_markdown(card: dict[str, Any]) -> str:
    """The card for people to read (``card.md``), made from ``card.yaml``'s dict."""
    tr, ev, m = card["training"], card["evaluation"], card["machine"]
    wall = tr["wall_time_s"]
    lines = [
        f"# {card['name']}",
        "",
        card["description"] + ".",
        "",
        f"- policy: `{card['policy']['file']}` (sha256 `{card['policy']['sha256'][:16]}…`), step "
        f"{card['policy']['step']:,}, from run `{tr['run_id']}` (`{card['policy']['source']}`)",
        f"- training: seed {tr['seed']}, {tr['env_steps']:,} env steps, "
        f"{tr['updates'] if tr['updates'] is not None else 'unknown'} robot updates, "
        + (
            f"{'' if tr.get('wall_time_from') == 'checkpoint' else 'at least '}{wall / 3600:.2f} h wall time"
            if wall is not None
            else "wall time unknown"
        )
        + f" over {tr['sessions']} session(s)",
        f"- commit: trained at `{card['commit']}`, "
        f"evaluated at `{card.get('evaluated_at_commit', 'unknown')}`",
        f"- machine: {m['cpu_cores']} CPU cores, {m['platform']}, Python {m['python']}, torch {m['torch']}",
        f"- shipped: {card['shipped_at']}",
        "",
        f"## Evaluation ({ev['episodes']} episodes per cell from seed {ev['seed']}, actions "
        f"{'sampled' if ev['sampled'] else 'deterministic'})",
        "",
        "| strategy | level | n | survival (%) | global health |",
        "|---|---|---|---|---|",
    ]

    def pm(mean: float | None, sem: float | None, digits: int) -> str:
        if mean is None:
            return "n/a"
        return f"{mean:.{digits}f}" + (f" ± {sem:.{digits}f}" if sem is not None else "")

    for row in ev["rows"]:
        lines.append(
            f"| {row['strategy']} | {row['level']} | {row['n']} | "
            f"{pm(row['survival_pct'], row['survival_pct_sem'], 1)} | "
            f"{pm(row['global_health'], row['global_health_sem'], 2)} |"
        )
    for earlier in card.get("earlier_evaluations", []):
        ev0 = earlier["evaluation"]
        lines += [
            "",
            f"### Earlier evaluation (at `{earlier['evaluated_at_commit']}`, {ev0['episodes']} episodes "
            f"per cell from seed {ev0['seed']}; replaced {earlier['replaced_at']})",
            "",
            "| strategy | level | n | survival (%) | global health |",
            "|---|---|---|---|---|",
        ]
        for row in ev0["rows"]:
            lines.append(
                f"| {row['strategy']} | {row['level']} | {row['n']} | "
                f"{pm(row['survival_pct'], row['survival_pct_sem'], 1)} | "
                f"{pm(row['global_health'], row['global_health_sem'], 2)} |"
            )
    lines += ["", "## Training config", "", "```yaml", yaml.safe_dump(tr["config"], sort_keys=False).rstrip()]
    lines += ["```", ""]
    return "\n".join(lines)


def ship_policy(
    run_dir: str | os.PathLike[str],
    name: str,
    *,
    episodes: int = 20,
    levels: Sequence[str] = DEFAULT_LEVELS,
    seed: int = SELECTION_SEEDS.start,
    workers: int = 1,
    progress: bool = True,
    commit: str | None = None,
) -> Path:
    """Evaluate the run's final policy and ship it as ``name`` (module docstring); returns the folder.

    ``commit`` is the commit the run was trained at when that is not this checkout's (40 hex digits)."""
    if commit is not None and not re.fullmatch(r"[0-9a-f]{40}", commit):
        raise ShipError(f"--commit {commit!r}: expected a full git commit id (40 lowercase hex digits)")
    if name not in SHIPPED_NAMES:
        raise ShipError(f"--name {name!r}: expected one of {', '.join(SHIPPED_NAMES)}")
    run = Path(run_dir)
    if not run.is_dir():
        raise ShipError(f"{run}: no such run folder")
    saved = run / "config.yaml"
    try:
        config = yaml.safe_load(saved.read_text(encoding="utf-8"))
    except OSError:
        raise ShipError(f"{saved}: no saved config in this run folder (made by 'firescape train')") from None
    except yaml.YAMLError as exc:
        raise ShipError(f"{saved}: not readable YAML ({exc})") from None
    if not isinstance(config, dict):
        raise ShipError(f"{saved}: expected a mapping of config keys")
    check_run_fits_name(name, config, str(saved))
    data, source, policy = _policy_bytes(run)
    step = int(policy.get("step", 0))
    # the evaluation plays the very bytes that will ship
    rows = _evaluate_bytes(
        data, name, policy, episodes=episodes, levels=levels, seed=seed, workers=workers, progress=progress
    )
    wall_s, sessions, hosts = training_wall_time(run)
    counters = _counters(run, step)
    ckpt_wall_s = counters.pop("checkpoint_wall_time_s", None)
    if ckpt_wall_s is not None:
        wall_s = ckpt_wall_s  # the trainer's own clock, all sessions, when the checkpoint has it
    card = {
        "format": CARD_FORMAT,
        "name": name,
        "description": DESCRIPTIONS[name],
        "policy": {
            "file": POLICY_FILE,
            "sha256": hashlib.sha256(data).hexdigest(),
            "step": step,
            "source": f"{run.resolve().name}/{source}",
        },
        "training": {
            "run_id": run.resolve().name,
            "seed": config.get("seed"),
            **counters,
            "wall_time_s": wall_s,
            "wall_time_from": "checkpoint" if ckpt_wall_s is not None else "tensorboard",
            "sessions": sessions,
            "config": config,
        },
        "commit": commit or git_commit(),
        "evaluated_at_commit": git_commit(),
        "machine": _machine(hosts),
        "evaluation": {
            "episodes": int(episodes),
            "seed": int(seed),
            "levels": list(levels),
            "sampled": True,
            "rows": rows,
        },
        "shipped_at": datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0).isoformat(),
    }
    folder = shipped_policy_dir() / name
    folder.mkdir(parents=True, exist_ok=True)
    write_text_atomic(folder / CARD_FILE, yaml.safe_dump(card, sort_keys=False))
    write_text_atomic(folder / CARD_MD_FILE, card_markdown(card))
    write_bytes_atomic(folder / POLICY_FILE, data)
    return folder


def reevaluate_policy(
    name: str,
    *,
    episodes: int = 20,
    seed: int = SELECTION_SEEDS.start,
    workers: int = 1,
    progress: bool = True,
) -> Path:
    """Play a shipped policy's card evaluation again on this checkout's world and rewrite its card.

    A policy stays as it was trained; the world it is played in may change after it shipped (the card's
    ``evaluated_at_commit`` says which world its numbers are of). The evaluation is run as
    ``ship-policy`` runs it (the card's levels; ``episodes`` and the first ``seed`` as ``ship-policy``'s
    defaults, 20 from the first selection seed, unless given: a card is for choosing, so it is played
    on the selection seeds even where an older card was played on the table seeds), its rows and
    ``evaluated_at_commit`` replaced, and the evaluation before kept in ``earlier_evaluations``
    (newest last, with ``replaced_at``). The policy file is not touched; its bytes must match the
    card's sha256 (ShipError otherwise). Returns the policy's folder."""
    canonical = canonical_name(name)
    if canonical is None:
        raise ShipError(f"{name!r}: expected one of {', '.join(SHIPPED_NAMES)}")
    path = shipped_policy_path(canonical)
    card = load_card(canonical)
    data = path.read_bytes()
    if hashlib.sha256(data).hexdigest() != card.get("policy", {}).get("sha256"):
        raise ShipError(f"{path}: its sha256 is not the one in {path.with_name(CARD_FILE)}; ship it again")
    before = card["evaluation"]
    policy = torch.load(io.BytesIO(data), map_location="cpu", weights_only=True)
    rows = _evaluate_bytes(
        data,
        canonical,
        policy,
        episodes=episodes,
        levels=list(before["levels"]),
        seed=seed,
        workers=workers,
        progress=progress,
    )
    now = datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0).isoformat()
    earlier = list(card.get("earlier_evaluations", []))
    earlier.append(
        {
            "evaluated_at_commit": card.get("evaluated_at_commit", "unknown"),
            "replaced_at": now,
            "evaluation": before,
        }
    )
    card["evaluation"] = {
        "episodes": int(episodes),
        "seed": int(seed),
        "levels": list(before["levels"]),
        "sampled": True,
        "rows": rows,
    }
    card["evaluated_at_commit"] = git_commit()
    card["earlier_evaluations"] = earlier
    folder = path.parent
    write_text_atomic(folder / CARD_FILE, yaml.safe_dump(card, sort_keys=False))
    write_text_atomic(folder / CARD_MD_FILE, card_markdown(card))
    return folder
