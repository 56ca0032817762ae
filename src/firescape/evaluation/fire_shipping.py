"""``firescape ship-fire-agent``: put a trained fire agent in the package, with its card.

:func:`ship_fire_agent` takes a run folder of ``firescape train-fire`` (or of an ARLR ``firescape
train``: its co-trained adversary), plays its fire agent as the fire mode beside random fire for the
chosen strategies (by default ``none``, ``greedy``, ``planner`` on the selection seeds,
``firescape.seeds.SELECTION_SEEDS``) and writes ``<shipped_fire_agent_dir()>/<name>/``
(:mod:`firescape.policies.fire_agents`): ``card.yaml``, ``card.md`` and, last, ``fire_agent.pt``, each
file atomically. It is then usable as ``--level fire-agent:<name>``.

``card.yaml`` keys (``yaml.safe_load``; :func:`firescape.policies.fire_agents.load_fire_agent_card`):

``format``              ``"firescape-fire-agent-card v1"``
``name``, ``note``      the shipped name; what to know before using it (e.g. how short its training was)
``trained_against``     what the robots were while it learned (a strategy, a policy, or ``co-trained``)
``fire_agent``          ``file``, ``sha256``, ``step``, ``decisions``, ``source`` (the run folder's name)
``env``                 the env settings it was trained with (building, population, grid size, sources)
``training``            ``run_id``, ``seed``, ``env_steps``, ``decisions``, ``updates``, ``wall_time_s``,
                        ``config`` (the run's ``config.yaml``, embedded)
``reward_curve``        rows ``step``, ``fire_reward`` (mean episode return of eq. 10), ``survival_pct``,
                        ``global_health`` of the training episodes between TensorBoard summaries
``plateau``             whether that curve is flat over the last fifth of the run (:func:`plateau`)
``commit``, ``evaluated_at_commit``, ``machine``, ``shipped_at``   as in ``firescape ship-policy``
``evaluation``          ``episodes`` per cell, ``seed`` (the first), ``strategies``, ``fires``, ``rows``:
                        ``strategy``, ``fire``, ``n``, ``survival_pct`` (+ ``_sem``), ``global_health``
                        (+ ``_sem``), ``fire_deaths``, ``smoke_deaths``, ``difficulty`` (means)
"""

from __future__ import annotations

import datetime
import hashlib
import io
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch
import yaml

from firescape._atomic import write_bytes_atomic, write_text_atomic
from firescape.building import default_building, load_building
from firescape.evaluation.runner import EpisodeRun
from firescape.evaluation.shipping import _machine, _number, git_commit, training_wall_time
from firescape.policies.fire_agents import CARD_FILE, CARD_MD_FILE, FIRE_AGENT_PREFIX, shipped_fire_agent_dir
from firescape.rl.fire_agent import (
    FIRE_AGENT_FILE,
    FireAgentFileError,
    _resolve,
    fire_agent_dict,
    load_fire_agent,
)
from firescape.rl.plateau import plateau
from firescape.rl.scalars import read_scalars
from firescape.seeds import SELECTION_SEEDS

CARD_FORMAT = "firescape-fire-agent-card v1"
DEFAULT_STRATEGIES: tuple[str, ...] = ("none", "greedy", "planner")


__all__ = [
    "CARD_FORMAT",
    "ShipFireAgentError",
    "card_markdown",
    "plateau",
    "reward_curve",
    "ship_fire_agent",
]


class ShipFireAgentError(ValueError):
    """A run folder or name that cannot be shipped; the message says why."""


def _agent_bytes(run_dir: Path, agent: Any) -> tuple[bytes, str]:
    """The fire-agent file's bytes (the run's ``fire_agent.pt``, byte for byte, else the loaded agent
    of its newest checkpoint saved as one) and where they came from, relative to the run folder."""
    file = _resolve(run_dir)
    if file.name == FIRE_AGENT_FILE:
        return file.read_bytes(), file.name
    data = fire_agent_dict(
        agent.model,
        agent.env,
        agent.step,
        trained_against=agent.trained_against,
        decisions=agent.decisions if agent.decisions >= 0 else None,
    )
    buf = io.BytesIO()
    torch.save(data, buf)
    return buf.getvalue(), str(file.relative_to(run_dir))


def reward_curve(run_dir: str | Path) -> list[dict[str, Any]]:
    """The training episodes' means at each TensorBoard summary: fire reward (eq. 10 return), survival
    (%) and global health; empty without event files. A ``train-fire`` run logs all three in
    ``tensorboard/``; an ARLR run logs the robots' scalars there and its adversary's reward in
    ``tensorboard/fire/``, which is then the fire reward."""
    logs = Path(run_dir) / "tensorboard"
    if not logs.is_dir():
        return []
    evacuation = {"survival_pct": "Evacuation/Survival Rate", "global_health": "Evacuation/Global Health"}
    reward = {"fire_reward": "Environment/Cumulative Reward"}
    sources = (
        [(logs / "fire", reward), (logs, evacuation)]
        if (logs / "fire").is_dir()
        else [(logs, reward | evacuation)]
    )
    series: dict[str, dict[int, float]] = {}
    for folder, tags in sources:
        found = read_scalars(folder, tags.values())
        for key, tag in tags.items():
            if tag in found:
                steps, values = found[tag]
                series[key] = dict(zip(steps.astype(int).tolist(), values.tolist(), strict=True))
    steps = sorted(series.get("fire_reward", {}))
    rows = []
    for step in steps:
        row: dict[str, Any] = {"step": int(step)}
        for key, values in series.items():
            value = values.get(step)
            scale = 100.0 if key == "survival_pct" else 1.0
            row[key] = None if value is None else round(float(value) * scale, 2)
        rows.append(row)
    return rows


def _evaluate(
    agent_path: Path,
    label: str,
    building: Any,
    strategies: Sequence[str],
    episodes: int,
    seed: int,
    workers: int,
    progress: bool,
    population: int | None,
) -> list[dict[str, Any]]:
    level = FIRE_AGENT_PREFIX + str(agent_path)
    rows = EpisodeRun(
        building,
        list(strategies),
        [level, "random"],
        range(seed, seed + episodes),
        population=population,
        workers=workers,
        progress=progress,
    ).run()
    out = []
    for strategy in strategies:
        for fire, shown in ((level, label), ("random", "random")):
            cell = [r for r in rows if r["strategy"] == strategy and r["level"] == fire]
            entry: dict[str, Any] = {"strategy": strategy, "fire": shown, "n": len(cell)}
            for key, scale in (("survival_rate", 100.0), ("global_health", 1.0)):
                x = np.array([float(r[key]) for r in cell])
                name = "survival_pct" if key == "survival_rate" else key
                entry[name] = _number(float(x.mean()), scale)
                sem = float(x.std(ddof=1) / np.sqrt(len(x))) if len(x) > 1 else float("nan")
                entry[f"{name}_sem"] = _number(sem, scale)
            for key in ("fire_deaths", "smoke_deaths", "difficulty"):
                entry[key] = _number(float(np.mean([float(r[key]) for r in cell])))
            out.append(entry)
    return out


def card_markdown(card: dict[str, Any]) -> str:
    """The card for people to read."""
    t = card["training"]
    count = t.get("decisions")
    decisions = f"{count:,}" if count is not None and count >= 0 else "(not counted)"
    lines = [
        f"# Fire agent `{card['name']}`",
        "",
        f"Play it with `--level {FIRE_AGENT_PREFIX}{card['name']}`. {card.get('note', '')}".rstrip(),
        "",
        f"- Trained against: `{card['trained_against']}` "
        + (
            "(with the robots: both learned at once)"
            if card["trained_against"] == "co-trained"
            else "(the robots did not learn while it did)"
        ),
        f"- Training: {t['env_steps']:,} env steps, {decisions} fire decisions, {t['updates']} PPO "
        f"updates, {t['wall_time_s']} s of wall time (run `{t['run_id']}`, seed {t['seed']})",
        f"- Env: {card['env']}",
        f"- Trained at commit `{card['commit']}`; evaluated at `{card['evaluated_at_commit']}`",
        "",
        "## Reward curve (training episodes, means between summaries)",
        "",
        "| env step | fire reward (eq. 10) | survival (%) | global health |",
        "|---:|---:|---:|---:|",
    ]
    for r in card["reward_curve"]:
        lines.append(
            f"| {r['step']:,} | {r['fire_reward']} | {r.get('survival_pct')} | {r.get('global_health')} |"
        )
    flat = card.get("plateau") or {}
    if flat.get("flat") is not None:
        verdict = "flat" if flat["flat"] else "not flat"
        lo, hi = flat["change_ci95"]
        lines += [
            "",
            f"Over the last fifth of the run (env steps {flat['window_start_step']:,}-"
            f"{flat['window_end_step']:,}, {flat['summaries']} summaries) the fire reward changed by "
            f"{flat['change']} (95 % interval {lo} to {hi}) against a rise of {flat['rise']} over the "
            f"run: **{verdict}** (flat: the interval within {flat['tolerance']:.0%} of the rise).",
        ]
    e = card["evaluation"]
    last = e["seed"] + e["episodes"] - 1
    lines += [
        "",
        f"## Evaluation ({e['episodes']} episodes per cell, seeds {e['seed']}-{last})",
        "",
        "| strategy | fire | n | survival (%) | global health | fire deaths | smoke deaths | h |",
        "|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    for r in e["rows"]:
        lines.append(
            f"| {r['strategy']} | {r['fire']} | {r['n']} | {r['survival_pct']} ± {r['survival_pct_sem']} | "
            f"{r['global_health']} ± {r['global_health_sem']} | {r['fire_deaths']} | {r['smoke_deaths']} | "
            f"{r['difficulty']} |"
        )
    return "\n".join(lines) + "\n"


def ship_fire_agent(
    run: str | Path,
    name: str,
    *,
    note: str = "",
    episodes: int = 20,
    strategies: Sequence[str] = DEFAULT_STRATEGIES,
    seed: int = SELECTION_SEEDS.start,
    workers: int = 1,
    progress: bool = True,
    commit: str | None = None,
) -> Path:
    """Evaluate the run's fire agent and ship it as ``name`` (module docstring); returns its folder."""
    run_dir = Path(run)
    if not run_dir.is_dir():
        raise ShipFireAgentError(f"{run_dir}: no such run folder")
    if not name or "/" in name or ":" in name or name.startswith("."):
        raise ShipFireAgentError(f"--name {name!r}: expected a plain folder name (no '/', ':')")
    try:
        agent = load_fire_agent(run_dir)
        data, source = _agent_bytes(run_dir, agent)
    except FireAgentFileError as exc:
        raise ShipFireAgentError(str(exc)) from None
    config_file = run_dir / "config.yaml"
    config = yaml.safe_load(config_file.read_text(encoding="utf-8")) if config_file.is_file() else {}
    building_file = agent.env.get("building")
    building = load_building(building_file) if building_file else default_building()
    label = f"{FIRE_AGENT_PREFIX}{name}"
    population = agent.env.get("population")
    rows = _evaluate(agent.path, label, building, strategies, episodes, seed, workers, progress, population)
    checkpoints = sorted((run_dir / "checkpoints").glob("step-*.pt"))
    updates = None
    wall = None
    if checkpoints:
        ck = torch.load(checkpoints[-1], map_location="cpu", weights_only=True)
        # the fire agent's updates: a robot trainer's checkpoint (ARLR) counts them as fire_updates
        key = "fire_updates" if isinstance(ck, dict) and "fire_updates" in ck else "updates"
        updates = int(ck.get(key, 0)) if isinstance(ck, dict) else None
        wall = round(float(ck.get("wall_time_s", 0.0)), 1) if isinstance(ck, dict) else None
    if wall is None:
        wall, _, _ = training_wall_time(run_dir)
    _, _, hosts = training_wall_time(run_dir)
    evaluated_at = git_commit()
    curve = reward_curve(run_dir)
    card = {
        "format": CARD_FORMAT,
        "name": name,
        "note": note,
        "trained_against": agent.trained_against,
        "fire_agent": {
            "file": FIRE_AGENT_FILE,
            "sha256": hashlib.sha256(data).hexdigest(),
            "step": agent.step,
            "decisions": agent.decisions,
            "source": f"{run_dir.name}/{source}",
        },
        "env": agent.env,
        "training": {
            "run_id": run_dir.name,
            "seed": config.get("seed") if isinstance(config, dict) else None,
            "env_steps": agent.step,
            "decisions": agent.decisions,
            "updates": updates,
            "wall_time_s": wall,
            "config": config,
        },
        "reward_curve": curve,
        "plateau": plateau(curve),
        "commit": commit or evaluated_at,
        "evaluated_at_commit": evaluated_at,
        "machine": _machine(hosts),
        "evaluation": {
            "episodes": int(episodes),
            "seed": int(seed),
            "strategies": list(strategies),
            "fires": [f"{FIRE_AGENT_PREFIX}{name}", "random"],
            "sampled": True,
            "rows": rows,
        },
        "shipped_at": datetime.datetime.now(datetime.UTC).replace(microsecond=0).isoformat(),
    }
    folder = shipped_fire_agent_dir() / name
    folder.mkdir(parents=True, exist_ok=True)
    write_text_atomic(folder / CARD_FILE, yaml.safe_dump(card, sort_keys=False))
    write_text_atomic(folder / CARD_MD_FILE, card_markdown(card))
    write_bytes_atomic(folder / FIRE_AGENT_FILE, data)
    return folder
