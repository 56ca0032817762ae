"""The robustness experiment: does adversarial training make the robots robust (the paper's claim)?

Every strategy (by default ``none``, ``greedy``, ``planner``, the learned ``rlr``, ``arlr``, ``rlr-b``
and ``arlr-b``, trained from scratch, the planner's clones ``rlr-o-clone`` and ``arlr-o-clone``, and
``lookahead-oracle``, the planner with rollouts on the episode's true future: an upper bound on what
robot decisions can add) meets every fire source of the config, on the same seeds (paired across
strategies and sources by seed). A slow strategy's seeds can be capped (``strategy_episodes``, e.g.
``{lookahead-oracle: 20}``: seeds ``seed .. seed + 19`` of every source, a prefix of the others'). A
strategy that needs the fire's future (the oracle) cannot play external fire (a fire agent's or gwc's
sources are chosen as the episode goes): those cells are not played, and the tables and report say "not
playable: the oracle needs the fire's future" there. The sources:

- ``random``: sources on random cells (the paper's RLR training fire);
- levels: ``L3`` (pinned spread) or ``L3:drawn`` (spread drawn per seed), or a level file;
- trained fire agents: ``fire-agent:NAME[:deterministic]``, NAME a shipped agent or the path of a
  ``fire_agent.pt``, checkpoint or run folder (an ARLR run's co-trained adversary, a ``train-fire`` run);
- ``gwc`` / ``gwc:K``: the greedy worst-case search run against that same strategy, learned ones
  included (:mod:`firescape.evaluation.worst_case`), so each strategy meets its own searched worst
  case. A gwc episode plays ``8 x K + 2`` episodes (8 fire slots), so it has its own seed count,
  ``gwc_episodes`` (from ``seed``, a prefix of the others' seeds).

The drop of a strategy to a source is, per seed, its outcome on ``baseline`` (``random``) minus its
outcome on the source (positive: the source is harder for it), for survival (percentage points) and
global health. The claim's test, for each pair ``[a, b]`` of ``compare`` (default ARLR against RLR, for
either reward, and ARLR's clone against RLR's) and each source: per seed, a's drop minus b's drop; mean,
percentile-bootstrap 95 % interval and the Wilcoxon signed-rank p (SciPy). "a is more robust than b
there" needs that difference below zero, its interval and p < 0.05 both saying so.

``run_robustness(config, out_dir)`` writes into ``out_dir``:

- ``episodes.csv``: one row per episode (the runner's columns; resumable: a rerun plays only the
  missing episodes and never repeats or loses a row), ``people.csv``: per episode every person's
  health and status at its end (the histograms' data, written before the episode's row);
- ``crossplay.csv``: per strategy and source, mean and 95 % t interval of survival (%), global
  health, remaining health, fire and smoke deaths, h and h_120, and E (eq. 12) where ``constants``
  names a calibration (one for all strategies, e.g. Experiment 1's);
- ``drops.csv``: per strategy and adversarial source, the paired drop from the baseline with its
  95 % t interval; ``compare.csv``: the claim's test per pair, source and metric;
- ``health.csv``: per strategy and source, health at the end (bins of 5) of the evacuated (their
  health at exit) and of everyone (the dead at 0), with the evacuees' mean and the share below 30;
- ``robustness_crossplay.png`` (heat maps), ``robustness_health.png`` (histograms), ``report.md``
  (the files of the policies and fire agents with their sha256, run ids, the commit) and
  ``config.yaml``.
"""

from __future__ import annotations

import csv
import dataclasses
import datetime
import functools
import hashlib
import io
import math
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from firescape._atomic import write_bytes_atomic, write_text_atomic
from firescape._strict import load_dataclass
from firescape.building import default_building, load_building
from firescape.evaluation.episode import level_scenario
from firescape.evaluation.experiments.efficiency import (
    ConstantsError,
    EfficiencyConstants,
    load_constants,
    score_rows,
)
from firescape.evaluation.experiments.files import (
    ExperimentConfigError,
    check_strategies,
    read_experiment_file,
    strategy_label,
    write_csv,
)
from firescape.evaluation.experiments.statistics import (
    bootstrap_ci,
    mean_ci,
    paired,
    wilcoxon_signed_rank,
)
from firescape.evaluation.runner import run_episodes
from firescape.evaluation.shipping import git_commit
from firescape.evaluation.worst_case import gwc_candidates, is_gwc_level
from firescape.policies import make_strategy
from firescape.policies.fire_agent_names import is_fire_agent_level, split_fire_agent_level
from firescape.sim.config import SimConfig
from firescape.sim.state import PersonStatus

STRATEGIES = (
    "none",
    "greedy",
    "planner",
    "rlr",
    "arlr",
    "rlr-b",
    "arlr-b",
    "rlr-o-clone",
    "arlr-o-clone",
    "rlr-b-clone",
    "arlr-b-clone",
    "lookahead-oracle",
)
# per strategy, at most this many seeds (a prefix of the others'): lookahead-oracle plays rollouts
# on the true future at every decision, about 26 s an episode on one core (docs/measured/lookahead.md)
STRATEGY_EPISODES = (("lookahead-oracle", 20),)
NOT_PLAYABLE = "not playable: the oracle needs the fire's future"
SOURCES = (
    "random",
    "L5",
    "L5:drawn",
    "fire-agent:vs-greedy",
    "fire-agent:vs-planner",
    "fire-agent:vs-rlr",
    "fire-agent:vs-arlr",
    "fire-agent:vs-rlr-b",
    "fire-agent:vs-rlr-o-clone",
    "fire-agent:vs-arlr-o-clone",
    "fire-agent:vs-rlr-b-clone",
    "fire-agent:vs-arlr-b-clone",
    "fire-agent:arlr-o-adversary",
    "fire-agent:arlr-b-adversary",
    "gwc",
)
# (column, title, scale): the cross-play table's metrics (survival in percent)
CROSSPLAY_METRICS = (
    ("survival_rate", "survival (%)", 100.0),
    ("global_health", "global health", 1.0),
    ("remaining_health", "evacuees' health", 1.0),
    ("fire_deaths", "fire deaths", 1.0),
    ("smoke_deaths", "smoke deaths", 1.0),
    ("difficulty", "h", 1.0),
    ("difficulty_h_120", "h_120", 1.0),
)
EFFICIENCY_METRIC = ("efficiency", "E", 1.0)  # with ``constants``: eq. 12 from each episode's R and h
DROP_METRICS = (("survival_rate", "survival (points)", 100.0), ("global_health", "global health", 1.0))
HEALTH_BIN = 5.0  # width of the health histograms' bins
LOW_HEALTH = 30.0  # the share of evacuees leaving below this is reported (eq. 10 pays most near 20)
GROUPS = ("evacuated", "everyone")
PEOPLE_COLUMNS = ("seed", "strategy", "level", "inputs", "health", "status")


@dataclass(frozen=True)
class RobustnessConfig:
    """The robustness experiment's settings (``configs/experiments/robustness.yaml``)."""

    strategies: tuple[str, ...] = STRATEGIES
    sources: tuple[str, ...] = SOURCES
    baseline: str = "random"  # the source the drops are measured from
    episodes: int = 200  # seeds per strategy and source
    seed: int = 0  # seeds seed .. seed + episodes - 1 (the table seeds)
    gwc_episodes: int | None = None  # seeds of the gwc sources (from seed); None: episodes
    # (strategy, cap): that strategy plays only seeds seed .. seed + cap - 1 of every source (a slow
    # one); its drops pair on those seeds. A cap at or above a source's seed count caps nothing.
    strategy_episodes: tuple[tuple[str, int], ...] = STRATEGY_EPISODES
    # [a, b]: is a's drop smaller than b's? (the pairs whose strategies are run, unless given)
    compare: tuple[tuple[str, str], ...] = (
        ("arlr", "rlr"),
        ("arlr-b", "rlr-b"),
        ("arlr-o-clone", "rlr-o-clone"),
        ("arlr-b-clone", "rlr-b-clone"),
    )
    workers: int = 1
    building: str | None = None
    population: int | None = None
    reward: str = "optimized"  # the weights of R (group_return), which the gwc search minimises
    # a constants file of eq. 12 (firescape calibrate, or Experiment 1's constants.yaml): every episode
    # scored with E from its R and h by that one calibration; None: no E
    constants: str | None = None
    bootstrap_samples: int = 10_000
    bootstrap_seed: int = 0

    def to_dict(self) -> dict[str, Any]:
        d = dataclasses.asdict(self)
        d["compare"] = [list(pair) for pair in self.compare]
        d["strategy_episodes"] = dict(self.strategy_episodes)
        return {k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}

    @property
    def seeds(self) -> range:
        return range(self.seed, self.seed + self.episodes)

    @property
    def gwc_seeds(self) -> range:
        n = self.episodes if self.gwc_episodes is None else self.gwc_episodes
        return range(self.seed, self.seed + n)

    def seeds_of(self, source: str, strategy: str | None = None) -> range:
        """The seeds ``strategy`` plays on ``source``: the source's (gwc's or the others'), cut to the
        strategy's cap (``strategy_episodes``) if it has one."""
        seeds = self.gwc_seeds if is_gwc_level(source) else self.seeds
        cap = dict(self.strategy_episodes).get(strategy) if strategy is not None else None
        return seeds if cap is None else range(seeds.start, seeds.start + min(cap, len(seeds)))


def load_robustness_config(path: str | os.PathLike[str], **overrides: Any) -> RobustnessConfig:
    """Read an experiment file strictly (yaml.safe_load); ``overrides`` (not None) win over it.

    With ``strategies`` overridden (``--strategies``) and not ``compare``, the file's pairs naming a
    strategy the override leaves out are dropped, as its caps are: they compare nothing in this run."""
    data = read_experiment_file(path, "robustness", overrides)
    pairs = data.get("compare")
    if "strategies" in overrides and "compare" not in overrides and isinstance(pairs, list):
        playing = set(_names(str(path), "strategies", overrides["strategies"]))

        def left_out(pair: Any) -> bool:  # a malformed pair is kept, to be refused with its key below
            named = isinstance(pair, list) and all(isinstance(s, str) for s in pair)
            return named and not set(pair) <= playing

        data["compare"] = [p for p in pairs if not left_out(p)]
    return robustness_config_from_dict(data, where=str(path))


def _names(where: str, key: str, value: Any) -> tuple[str, ...]:
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, (list, tuple)) or not value or not all(isinstance(v, str) and v for v in value):
        raise ExperimentConfigError(f"{where}: key '{key}': expected a non-empty list of names")
    if len(set(value)) != len(value):
        raise ExperimentConfigError(f"{where}: key '{key}': a name is given twice in {list(value)!r}")
    return tuple(value)


def _caps(where: str, value: Any) -> tuple[tuple[str, int], ...]:
    """``strategy_episodes``: a mapping of strategy names (each one that can be played) to seed
    counts >= 1; None or {}: no cap."""
    if value is None:
        return ()
    if not isinstance(value, dict):
        raise ExperimentConfigError(
            f"{where}: key 'strategy_episodes': expected a mapping of strategy names to seed counts, "
            f"e.g. {{lookahead-oracle: 20}}, got {value!r}"
        )
    out = []
    for name, n in value.items():
        if not isinstance(name, str) or not name:
            raise ExperimentConfigError(f"{where}: key 'strategy_episodes': {name!r} is not a strategy name")
        check_strategies([name], "strategy_episodes", where)  # an unknown name: an error naming the key
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise ExperimentConfigError(
                f"{where}: key 'strategy_episodes.{name}': expected an integer >= 1, got {n!r}"
            )
        out.append((name, n))
    return tuple(out)


def robustness_config_from_dict(
    data: dict[str, Any], *, where: str = "robustness config"
) -> RobustnessConfig:
    """RobustnessConfig from a mapping, strictly: an unknown key, an unknown strategy, a fire source
    that cannot be played (a missing fire-agent file, an unknown level) or a bad value is an error
    naming the file (``where``) and the key."""

    def checked(key: str, value: Any) -> Any:
        if key == "strategies":
            names = _names(where, key, value)
            check_strategies(names, key, where)  # an unknown name, a missing or unreadable policy file
            return names
        if key == "sources":
            names = _names(where, key, value)
            for name in names:
                try:
                    level_scenario(name)  # an unknown level, a missing fire-agent file, a bad gwc:K
                except (ValueError, OSError) as exc:
                    raise ExperimentConfigError(f"{where}: key 'sources': {exc}") from None
            return names
        if key == "strategy_episodes":
            return _caps(where, value)
        if key == "baseline":
            if not isinstance(value, str) or not value:
                raise ExperimentConfigError(f"{where}: key 'baseline': expected a source name")
            return value
        if key == "compare":
            if value is None:
                return ()
            ok = isinstance(value, (list, tuple)) and all(
                isinstance(p, (list, tuple)) and len(p) == 2 and all(isinstance(s, str) for s in p)
                for p in value
            )
            if not ok:
                raise ExperimentConfigError(
                    f"{where}: key 'compare': expected a list of strategy pairs, e.g. [[arlr, rlr]], "
                    f"got {value!r}"
                )
            return tuple((str(a), str(b)) for a, b in value)
        if key == "building":
            if value is not None and not isinstance(value, str):
                raise ExperimentConfigError(f"{where}: key 'building': expected a file path")
            return value
        if key == "constants":
            if value is None:
                return value
            if not isinstance(value, str) or not value:
                raise ExperimentConfigError(f"{where}: key 'constants': expected a constants file's path")
            try:
                load_constants(value)
            except (ConstantsError, OSError) as exc:
                raise ExperimentConfigError(f"{where}: key 'constants': {exc}") from None
            return value
        if key == "reward":
            if value not in ("optimized", "basic"):
                raise ExperimentConfigError(f"{where}: key 'reward': expected 'optimized' or 'basic'")
            return value
        # integers
        if value is None and key in ("population", "gwc_episodes"):
            return value
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            raise ExperimentConfigError(
                f"{where}: key '{key}': expected a non-negative integer, got {value!r}"
            )
        least = {"episodes": 1, "workers": 1, "population": 1, "gwc_episodes": 1, "bootstrap_samples": 100}
        if value < least.get(key, 0):
            raise ExperimentConfigError(f"{where}: key '{key}': expected >= {least[key]}, got {value}")
        return value

    convert = {f.name: functools.partial(checked, f.name) for f in dataclasses.fields(RobustnessConfig)}
    config = load_dataclass(RobustnessConfig, data, where=where, error=ExperimentConfigError, convert=convert)
    if "compare" not in data:  # the default pairs that the strategies run; a given pair is checked below
        pairs = tuple(p for p in config.compare if set(p) <= set(config.strategies))
        config = dataclasses.replace(config, compare=pairs)
    # a cap of a known strategy that this run does not play caps nothing (so that --strategies can
    # leave a capped strategy of the experiment file out); an unknown name was refused above
    caps = tuple((name, n) for name, n in config.strategy_episodes if name in config.strategies)
    config = dataclasses.replace(config, strategy_episodes=caps)
    if config.baseline not in config.sources:
        raise ExperimentConfigError(
            f"{where}: key 'baseline': '{config.baseline}' is not one of the sources {list(config.sources)}"
        )
    if is_gwc_level(config.baseline):
        raise ExperimentConfigError(f"{where}: key 'baseline': the baseline cannot be a gwc source")
    for a, b in config.compare:
        for name in (a, b):
            if name not in config.strategies:
                raise ExperimentConfigError(
                    f"{where}: key 'compare': '{name}' is not one of the strategies {list(config.strategies)}"
                )
        if a == b:
            raise ExperimentConfigError(f"{where}: key 'compare': a strategy compared with itself ({a})")
    gwc = any(is_gwc_level(name) for name in config.sources)
    if gwc and config.gwc_episodes is not None and config.gwc_episodes > config.episodes:
        raise ExperimentConfigError(
            f"{where}: key 'gwc_episodes': {config.gwc_episodes} is more than 'episodes' "
            f"({config.episodes}); "
            "gwc's seeds pair with the other sources' seeds"
        )
    return config


# --------------------------------------------------------------------------------------------------
# the people file: every person's health and status at the end of each episode


class PeopleFile:
    """``people.csv``: one line per episode (its key, its ``inputs`` and every person's health and
    ``PersonStatus`` at the end), appended, flushed and fsync'ed as each episode finishes."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._fh: Any = None

    def write(self, row: dict[str, Any]) -> None:
        if self._fh is None:
            fresh = not self.path.exists() or self.path.stat().st_size == 0
            if not fresh:
                data = self.path.read_bytes()
                if not data.endswith(b"\n"):  # a line cut short by an interrupted write
                    with open(self.path, "r+b") as fh:
                        fh.truncate(data.rfind(b"\n") + 1)
            self._fh = open(self.path, "a", newline="", encoding="utf-8")  # noqa: SIM115
            self._writer = csv.writer(self._fh, lineterminator="\n")
            if fresh:
                self._writer.writerow(PEOPLE_COLUMNS)
        health = " ".join(f"{h:.4f}" for h in np.asarray(row["people_health"], dtype=float))
        status = "".join(str(int(s)) for s in np.asarray(row["people_status"]))
        self._writer.writerow([row["seed"], row["strategy"], row["level"], row["inputs"], health, status])
        self._fh.flush()
        os.fsync(self._fh.fileno())

    def close(self) -> None:
        if self._fh is not None:
            self._fh.close()
            self._fh = None

    def read(self, rows: list[dict[str, Any]]) -> dict[tuple[int, str, str], tuple[np.ndarray, np.ndarray]]:
        """Health and status per episode key, for the ``rows`` whose ``inputs`` they were made from
        (a later line of the same episode wins; lines of other inputs are ignored)."""
        inputs = {(int(r["seed"]), r["strategy"], r["level"]): r["inputs"] for r in rows}
        out: dict[tuple[int, str, str], tuple[np.ndarray, np.ndarray]] = {}
        if not self.path.exists():
            return out
        text = self.path.read_text(encoding="utf-8")
        if not text.endswith("\n"):
            text = text[: text.rfind("\n") + 1]
        reader = csv.reader(text.splitlines())
        header = next(reader, None)
        if header is not None and tuple(header) != PEOPLE_COLUMNS:
            raise ExperimentConfigError(f"{self.path}: not a people file (header {header!r})")
        for fields in reader:
            if len(fields) != len(PEOPLE_COLUMNS):
                continue
            key = (int(fields[0]), fields[1], fields[2])
            if inputs.get(key) != fields[3]:
                continue
            health = np.array([float(v) for v in fields[4].split()], dtype=float)
            status = np.array([int(c) for c in fields[5]], dtype=np.int64)
            out[key] = (health, status)
        return out


# --------------------------------------------------------------------------------------------------
# the run


def run_robustness(
    config: RobustnessConfig,
    out_dir: str | os.PathLike[str],
    *,
    progress: bool = True,
    replay: tuple[str, ...] = (),
) -> dict[str, Any]:
    """Run (or resume) the robustness experiment and write its outputs; returns its tables.

    ``replay``: sources of the config whose saved episodes are dropped first and played again (a
    fire agent shipped anew under the same name: resuming alone refuses rows made from its old file)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    if replay:
        drop_sources(config, out, replay)
    write_text_atomic(
        out / "config.yaml", yaml.safe_dump({"experiment": "robustness", **config.to_dict()}, sort_keys=False)
    )
    building = load_building(config.building) if config.building else default_building()
    people = PeopleFile(out / "people.csv")
    started = time.perf_counter()
    rows: list[dict[str, Any]] = []
    try:
        for strategies, sources, seeds in episode_plan(config):
            rows += run_episodes(
                building,
                strategies,
                sources,
                seeds,
                population=config.population,
                csv_path=out / "episodes.csv",
                resume=True,
                progress=progress,
                workers=config.workers,
                reward=config.reward,
                on_row=people.write,
            )
    finally:
        people.close()
    wall_s = time.perf_counter() - started
    return write_outputs(config, out, rows, people.read(rows), building.name, wall_s)


def drop_sources(config: RobustnessConfig, out: Path, sources: tuple[str, ...]) -> None:
    """Delete the rows of ``sources`` (sources of ``config``) from ``out``'s episodes.csv and
    people.csv, each file rewritten atomically (a line cut short by an interrupt is dropped too)."""
    unknown = [s for s in sources if s not in config.sources]
    if unknown:
        raise ExperimentConfigError(
            f"--replay: '{unknown[0]}' is not one of the sources {list(config.sources)}"
        )
    labels = {label for label, src in source_of_label(config).items() if src in sources}
    for name in ("episodes.csv", "people.csv"):
        path = out / name
        if not path.exists():
            continue
        text = path.read_text(encoding="utf-8")
        lines = text[: text.rfind("\n") + 1].splitlines()  # a last line without its end: cut short
        if not lines:
            continue
        header = next(csv.reader(lines[:1]))
        if "level" not in header:
            raise ExperimentConfigError(f"{path}: no 'level' column in its header {header!r}")
        column = header.index("level")
        kept = [lines[0]]
        for line in lines[1:]:
            fields = next(csv.reader([line]), [])
            if len(fields) > column and fields[column] in labels:
                continue
            kept.append(line)
        write_text_atomic(path, "".join(line + "\n" for line in kept))


def episode_plan(config: RobustnessConfig) -> list[tuple[list[str], list[str], range]]:
    """The runner's calls, as (strategies, sources, seeds): the cheap sources first, then the gwc
    searches (fewer seeds); within each, the strategies grouped by the seeds (their caps) and the
    sources they can play (:func:`not_playable` cells are left out)."""
    plan: list[tuple[list[str], list[str], range]] = []
    for gwc in (False, True):
        groups: dict[tuple[range, tuple[str, ...]], list[str]] = {}
        for strategy in config.strategies:
            sources = tuple(
                src
                for src in config.sources
                if is_gwc_level(src) == gwc and not_playable(strategy, src) is None
            )
            if sources:
                seeds = config.seeds_of(sources[0], strategy)
                groups.setdefault((seeds, sources), []).append(strategy)
        plan += [(strategies, list(sources), seeds) for (seeds, sources), strategies in groups.items()]
    return plan


@functools.cache
def needs_fire_future(strategy: str) -> bool:
    """Whether ``strategy``'s robots need the fire's sources still to come from the simulation
    itself (``lookahead-oracle``: rollouts on the true future); False for a name that is no
    strategy (a hand-made table's)."""
    try:
        made = make_strategy(strategy)
    except (ValueError, OSError):
        return False
    return bool(getattr(made, "needs_fire_future", False))


def not_playable(strategy: str, source: str) -> str | None:
    """Why ``strategy`` cannot play ``source`` (None: it can). A strategy that needs the fire's
    future (the oracle) cannot play external fire, whose sources are chosen as the episode goes:
    a fire agent's, or gwc's (the search's; a gwc episode is also 8 K + 2 episodes, far too slow)."""
    if not (is_fire_agent_level(source) or is_gwc_level(source)) or not needs_fire_future(strategy):
        return None
    if is_gwc_level(source):
        return f"{NOT_PLAYABLE} (the search places the sources from outside the simulation)"
    return f"{NOT_PLAYABLE} (a fire agent places its sources as the episode goes)"


# --------------------------------------------------------------------------------------------------
# the tables


def source_of_label(config: RobustnessConfig) -> dict[str, str]:
    """The config's source of each row label (the runner's ``level`` column: a level file's rows are
    named by its level's name, e.g. ``small:drawn``; every other source by itself)."""
    out = {}
    for src in config.sources:
        try:
            out[level_scenario(src).label] = src
        except (ValueError, OSError):  # a source that is not a level (a hand-made table): itself
            out[src] = src
    return out


def by_source(rows: list[dict[str, Any]], config: RobustnessConfig) -> list[dict[str, Any]]:
    """The rows with ``level`` turned into the config's source name (see :func:`source_of_label`)."""
    names = source_of_label(config)
    return [
        r if names.get(r["level"], r["level"]) == r["level"] else {**r, "level": names[r["level"]]}
        for r in rows
    ]


def _by_seed(
    rows: list[dict[str, Any]], strategy: str, source: str, metric: str, scale: float
) -> dict[int, float]:
    return {
        int(r["seed"]): float(r[metric]) * scale
        for r in rows
        if r["strategy"] == strategy and r["level"] == source and math.isfinite(float(r[metric]))
    }


def crossplay_metrics(config: RobustnessConfig) -> tuple[tuple[str, str, float], ...]:
    """The cross-play table's metrics: :data:`CROSSPLAY_METRICS`, and E where ``constants`` is set."""
    return CROSSPLAY_METRICS + ((EFFICIENCY_METRIC,) if config.constants else ())


def scored(rows: list[dict[str, Any]], constants: EfficiencyConstants) -> list[dict[str, Any]]:
    """The rows with ``efficiency``: E (eq. 12) from each row's group return R and difficulty h."""
    return [{**r, "efficiency": float(e)} for r, e in zip(rows, score_rows(rows, constants), strict=True)]


def crossplay_table(rows: list[dict[str, Any]], config: RobustnessConfig) -> list[dict[str, Any]]:
    """Per strategy and source: n and mean ± 95 % t half-width of :func:`crossplay_metrics` (E from
    ``constants``, :func:`scored`), and a note saying why a cell is empty where its strategy cannot
    play its source (:func:`not_playable`)."""
    rows = by_source(rows, config)
    if config.constants:
        rows = scored(rows, load_constants(config.constants))
    table = []
    for s in config.strategies:
        for src in config.sources:
            cell = [r for r in rows if r["strategy"] == s and r["level"] == src]
            entry: dict[str, Any] = {"strategy": s, "source": src, "n": len(cell)}
            for m, _, scale in crossplay_metrics(config):
                mean, half, _ = mean_ci(float(r[m]) * scale for r in cell)
                entry[f"{m}_mean"], entry[f"{m}_ci95"] = mean, half
            entry["note"] = not_playable(s, src) or ""
            table.append(entry)
    return table


def drop_table(rows: list[dict[str, Any]], config: RobustnessConfig) -> list[dict[str, Any]]:
    """Per strategy and adversarial source: the drop from the baseline (baseline − source, paired by
    seed; positive: harder), mean ± 95 % t half-width, for :data:`DROP_METRICS`; a capped strategy
    (``strategy_episodes``) pairs on its own seeds only; a note where it cannot play the source."""
    rows = by_source(rows, config)
    table = []
    for s in config.strategies:
        for src in config.sources:
            if src == config.baseline:
                continue
            entry: dict[str, Any] = {"strategy": s, "source": src, "baseline": config.baseline}
            for m, _, scale in DROP_METRICS:
                seeds, base, other = paired(
                    _by_seed(rows, s, config.baseline, m, scale), _by_seed(rows, s, src, m, scale)
                )
                mean, half, n = mean_ci(base - other)
                entry["n"] = n
                entry[f"{m}_baseline"] = float(base.mean()) if n else math.nan
                entry[f"{m}_source"] = float(other.mean()) if n else math.nan
                entry[f"{m}_drop"], entry[f"{m}_drop_ci95"] = mean, half
            entry["note"] = not_playable(s, src) or ""
            table.append(entry)
    return table


def paired_drops(
    rows: list[dict[str, Any]], a: str, b: str, baseline: str, source: str, metric: str, scale: float = 1.0
) -> tuple[list[int], np.ndarray, np.ndarray, np.ndarray]:
    """Per seed that both strategies played on both sources: a's drop minus b's drop, where a drop
    is the outcome on ``baseline`` minus the outcome on ``source`` (negative: a lost less than b);
    with the seeds, and a's and b's drops on them."""
    drop = {}
    for s in (a, b):
        seeds, base, other = paired(
            _by_seed(rows, s, baseline, metric, scale), _by_seed(rows, s, source, metric, scale)
        )
        drop[s] = dict(zip(seeds, base - other, strict=True))
    seeds, da, db = paired(drop[a], drop[b])
    return seeds, da - db, da, db


def verdict(mean: float, lo: float, hi: float, p: float, a: str, b: str, *, easier: bool = False) -> str:
    """What the paired difference of drops (a − b) says: a more robust, b more robust, or neither;
    ``easier``: both strategies did better on the source than on the baseline (negative drops), where
    a smaller drop means a larger gain, not robustness."""
    if not all(math.isfinite(v) for v in (mean, lo, hi)):
        return "not enough pairs"
    significant = math.isfinite(p) and p < 0.05
    if hi < 0 and significant:
        return (
            f"{a} gains more (the source is easier for both)" if easier else f"{a} loses less (more robust)"
        )
    if lo > 0 and significant:
        return (
            f"{a} gains less (the source is easier for both)" if easier else f"{a} loses more (less robust)"
        )
    return "no difference shown"


def compare_table(rows: list[dict[str, Any]], config: RobustnessConfig) -> list[dict[str, Any]]:
    """The claim's test per pair [a, b] of ``compare``, adversarial source and metric: mean of the
    per-seed difference of drops (a − b), its bootstrap 95 % interval, Wilcoxon signed-rank p."""
    rows = by_source(rows, config)
    table = []
    for a, b in config.compare:
        for src in config.sources:
            if src == config.baseline:
                continue
            for m, _, scale in DROP_METRICS:
                seeds, diff, drop_a, drop_b = paired_drops(rows, a, b, config.baseline, src, m, scale)
                lo, hi = bootstrap_ci(diff, samples=config.bootstrap_samples, seed=config.bootstrap_seed)
                w, p = wilcoxon_signed_rank(diff)
                mean = float(diff.mean()) if len(diff) else math.nan
                mean_a = float(drop_a.mean()) if len(diff) else math.nan
                mean_b = float(drop_b.mean()) if len(diff) else math.nan
                easier = mean_a < 0 and mean_b < 0
                table.append(
                    {
                        "a": a,
                        "b": b,
                        "source": src,
                        "baseline": config.baseline,
                        "metric": m,
                        "n": len(seeds),
                        "a_drop": mean_a,
                        "b_drop": mean_b,
                        "mean_difference": mean,
                        "bootstrap_lo": lo,
                        "bootstrap_hi": hi,
                        "wilcoxon_statistic": w,
                        "wilcoxon_p": p,
                        "verdict": verdict(
                            mean, lo, hi, p, strategy_label(a), strategy_label(b), easier=easier
                        ),
                    }
                )
    return table


def health_edges(initial: float = 100.0) -> np.ndarray:
    return np.arange(0.0, initial + HEALTH_BIN, HEALTH_BIN)


def health_table(
    people: dict[tuple[int, str, str], tuple[np.ndarray, np.ndarray]],
    config: RobustnessConfig,
    initial: float = 100.0,
) -> list[dict[str, Any]]:
    """Per strategy, source and group (the evacuated at their exit; everyone, the dead at 0): the
    episodes and people counted, the mean health, the share below :data:`LOW_HEALTH` and the counts
    per bin of :data:`HEALTH_BIN`."""
    edges = health_edges(initial)
    table = []
    for s in config.strategies:
        for src in config.sources:
            cell = [v for (seed, st, lv), v in people.items() if st == s and lv == src]
            for group in GROUPS:
                values = []
                for health, status in cell:
                    if group == "evacuated":
                        values.append(health[status == PersonStatus.EVACUATED])
                    else:
                        dead = (status == PersonStatus.DEAD_SMOKE) | (status == PersonStatus.DEAD_FIRE)
                        values.append(np.where(dead, 0.0, health))
                x = np.concatenate(values) if values else np.zeros(0)
                counts, _ = np.histogram(np.clip(x, edges[0], edges[-1]), bins=edges)
                entry: dict[str, Any] = {
                    "strategy": s,
                    "source": src,
                    "group": group,
                    "episodes": len(cell),
                    "people": len(x),
                    "mean_health": float(x.mean()) if len(x) else math.nan,
                    f"share_below_{LOW_HEALTH:g}": float((x < LOW_HEALTH).mean()) if len(x) else math.nan,
                }
                for lo, hi, c in zip(edges[:-1], edges[1:], counts, strict=True):
                    entry[f"{lo:g}-{hi:g}"] = int(c)
                table.append(entry)
    return table


# --------------------------------------------------------------------------------------------------
# the files the report names


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def relative_name(path: Path) -> str:
    """``path`` relative to the working directory, else to the checkout, else its last two parts:
    never an absolute path of the machine that ran it."""
    path = Path(path).resolve()
    roots = (Path.cwd().resolve(), Path(__file__).resolve().parents[4])
    for root in roots:
        try:
            return path.relative_to(root).as_posix()
        except ValueError:
            continue
    return "/".join(path.parts[-2:])


def _card_run_id(card_path: Path) -> str | None:
    try:
        card = yaml.safe_load(card_path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError):
        return None
    training = card.get("training") if isinstance(card, dict) else None
    run_id = training.get("run_id") if isinstance(training, dict) else None
    return str(run_id) if run_id else None


def _run_id_of(path: Path) -> str:
    """A file's run id: its card's (shipped), else its run folder's name."""
    card = path.with_name("card.yaml")
    if card.is_file():
        found = _card_run_id(card)
        if found:
            return found
    folder = path.parent.parent if path.parent.name == "checkpoints" else path.parent
    return folder.name


def strategy_files(config: RobustnessConfig) -> list[dict[str, str]]:
    """The learned strategies' policy files: name, relative path, sha256 and run id."""
    out = []
    for name in config.strategies:
        made = make_strategy(name)
        policy = getattr(made, "policy", None)
        path = getattr(policy, "path", None)
        if path is None:
            continue
        path = Path(path)
        out.append(
            {
                "strategy": strategy_label(name),
                "file": relative_name(path),
                "sha256": sha256(path),
                "run": _run_id_of(path),
            }
        )
    return out


def fire_agent_files(config: RobustnessConfig) -> list[dict[str, str]]:
    """The fire agents' files: source, relative path, sha256, run id and whom it was trained against."""
    from firescape.policies.fire_agents import resolve_fire_agent  # brings torch
    from firescape.rl.fire_agent import load_fire_agent

    out = []
    for src in config.sources:
        if not is_fire_agent_level(src):
            continue
        path, _ = resolve_fire_agent(src)
        against = str(getattr(load_fire_agent(path), "trained_against", None) or "")
        out.append(
            {
                "source": src,
                "file": relative_name(path),
                "sha256": sha256(path),
                "run": _run_id_of(path),
                "trained_against": against or "?",
            }
        )
    return out


def source_label(source: str) -> str:
    """How the report names a fire source: a fire agent's or level's file by its relative path
    (:func:`relative_name`), any other source as given."""
    if is_fire_agent_level(source):
        name, deterministic = split_fire_agent_level(source)
        if Path(name).exists() and name not in _shipped_fire_agents():
            name = relative_name(Path(name))
        return "fire-agent:" + name + (":deterministic" if deterministic else "")
    base, drawn = (source[: -len(":drawn")], ":drawn") if source.endswith(":drawn") else (source, "")
    if base.endswith((".yaml", ".yml")) and Path(base).exists():
        return relative_name(Path(base)) + drawn
    return source


def _shipped_fire_agents() -> list[str]:
    from firescape.policies.fire_agent_names import shipped_fire_agents

    return shipped_fire_agents()


def describe_source(source: str) -> str:
    if source == "random":
        return "sources on random cells"
    if is_gwc_level(source):
        k = gwc_candidates(source)
        return (
            f"the greedy worst case searched against the strategy itself ({k} candidate cells per fire slot)"
        )
    if is_fire_agent_level(source):
        name, deterministic = split_fire_agent_level(source_label(source))
        return f"the trained fire agent {name}" + (
            ", its most likely actions" if deterministic else ", its actions sampled from the episode's seed"
        )
    if source.endswith(":drawn"):
        return f"level {source_label(source)[: -len(':drawn')]}, its spread drawn from each episode's seed"
    return f"level {source_label(source)}"


# --------------------------------------------------------------------------------------------------
# outputs


def write_outputs(
    config: RobustnessConfig,
    out: Path,
    rows: list[dict[str, Any]],
    people: dict[tuple[int, str, str], tuple[np.ndarray, np.ndarray]],
    building_name: str,
    wall_s: float,
) -> dict[str, Any]:
    """The tables, figures and report of ``rows`` into ``out``."""
    names = source_of_label(config)
    rows = by_source(rows, config)
    people = {(seed, st, names.get(lv, lv)): v for (seed, st, lv), v in people.items()}
    crossplay = crossplay_table(rows, config)
    drops = drop_table(rows, config)
    compare = compare_table(rows, config)
    health = health_table(people, config)
    write_csv(out / "crossplay.csv", crossplay)
    write_csv(out / "drops.csv", drops)
    write_csv(out / "compare.csv", compare)
    write_csv(out / "health.csv", health)
    heatmap(crossplay, config, out / "robustness_crossplay.png")
    health_figure(people, config, out / "robustness_health.png")
    text = report(config, rows, crossplay, drops, compare, health, building_name, wall_s)
    write_text_atomic(out / "report.md", text)
    return {
        "rows": rows,
        "crossplay": crossplay,
        "drops": drops,
        "compare": compare,
        "health": health,
        "wall_s": wall_s,
    }


def _pyplot():
    import matplotlib  # here: the backend is chosen before pyplot loads, and only plots need it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig: Any, path: Path, dpi: int = 90) -> None:
    plt = _pyplot()
    image = io.BytesIO()
    fig.savefig(image, format="png", dpi=dpi)
    plt.close(fig)
    write_bytes_atomic(path, image.getvalue())


def heatmap(crossplay: list[dict[str, Any]], config: RobustnessConfig, path: Path) -> None:
    """The cross-play matrix as two heat maps (survival, global health): a row per strategy, a
    column per fire source, each cell its mean ± 95 % half-width and n."""
    plt = _pyplot()
    strategies, sources = config.strategies, config.sources
    fig, axes = plt.subplots(
        1, 2, figsize=(2.2 + 1.9 * len(sources) * 2, 1.4 + 0.6 * len(strategies)), constrained_layout=True
    )
    for ax, (m, title, _) in zip(axes, DROP_METRICS, strict=True):
        grid = np.full((len(strategies), len(sources)), np.nan)
        for i, s in enumerate(strategies):
            for j, src in enumerate(sources):
                e = next(c for c in crossplay if c["strategy"] == s and c["source"] == src)
                grid[i, j] = e[f"{m}_mean"]
                if e["note"]:
                    ax.text(j, i, "not\nplayable", ha="center", va="center", fontsize=7, color="grey")
                elif e["n"]:
                    half = e[f"{m}_ci95"]
                    text = f"{e[f'{m}_mean']:.1f}" + (f"\n± {half:.1f}" if math.isfinite(half) else "")
                    ax.text(j, i, f"{text}\nn={e['n']}", ha="center", va="center", fontsize=7)
        image = ax.imshow(grid, cmap="RdYlGn", aspect="auto")
        fig.colorbar(image, ax=ax, shrink=0.8)
        ax.set_xticks(
            range(len(sources)), [source_label(s) for s in sources], rotation=20, ha="right", fontsize=8
        )
        ax.set_yticks(range(len(strategies)), [strategy_label(s) for s in strategies], fontsize=8)
        ax.set_title(f"{title.replace(' (points)', ' (%)')}: strategy x fire source", fontsize=9)
    fig.suptitle("Cross-play: mean ± 95 % interval (n episodes, paired by seed)", fontsize=10)
    _save(fig, path)


def health_figure(
    people: dict[tuple[int, str, str], tuple[np.ndarray, np.ndarray]], config: RobustnessConfig, path: Path
) -> None:
    """Per strategy (rows) and source (columns): the health at exit of the evacuated (bars) and the
    health at the end of everyone, the dead at 0 (line), as shares of the people counted."""
    plt = _pyplot()
    strategies, sources = config.strategies, config.sources
    edges = health_edges()
    fig, axes = plt.subplots(
        len(strategies),
        len(sources),
        figsize=(2.6 * len(sources), 1.8 * len(strategies) + 0.6),
        sharex=True,
        sharey=True,
        squeeze=False,
        constrained_layout=True,
    )
    for i, s in enumerate(strategies):
        for j, src in enumerate(sources):
            ax = axes[i, j]
            cell = [v for (_, st, lv), v in people.items() if st == s and lv == src]
            evac = [h[st == PersonStatus.EVACUATED] for h, st in cell]
            dead = [(st == PersonStatus.DEAD_SMOKE) | (st == PersonStatus.DEAD_FIRE) for _, st in cell]
            every = [np.where(d, 0.0, h) for (h, _), d in zip(cell, dead, strict=True)]
            for values, style in (
                (
                    evac,
                    {
                        "histtype": "stepfilled",
                        "alpha": 0.5,
                        "color": "tab:blue",
                        "label": "evacuated, at exit",
                    },
                ),
                (every, {"histtype": "step", "color": "black", "label": "everyone (dead: 0)"}),
            ):
                x = np.concatenate(values) if values else np.zeros(0)
                if len(x):
                    ax.hist(
                        np.clip(x, edges[0], edges[-1]),
                        bins=edges,
                        weights=np.full(len(x), 1 / len(x)),
                        **style,
                    )
            if not_playable(s, src):
                ax.text(0.5, 0.5, "not playable", transform=ax.transAxes, ha="center", color="grey")
            ax.axvline(20.0, color="tab:red", linewidth=0.8, linestyle="--")
            if i == 0:
                ax.set_title(source_label(src), fontsize=8)
            if j == 0:
                ax.set_ylabel(strategy_label(s), fontsize=8)
            ax.tick_params(labelsize=7)
    axes[0, 0].legend(fontsize=6, loc="upper left")
    fig.suptitle(
        "Health at the end (share of people per bin of 5); red: 20, where eq. 10 pays the fire agent most",
        fontsize=9,
    )
    _save(fig, path)


def _cell(mean: float, half: float, digits: int = 1) -> str:
    if not math.isfinite(mean):
        return "n/a"
    return f"{mean:.{digits}f}" + (f" ± {half:.{digits}f}" if math.isfinite(half) else "")


def _signed(mean: float, half: float, digits: int = 1) -> str:
    if not math.isfinite(mean):
        return "n/a"
    return f"{mean:+.{digits}f}" + (f" ± {half:.{digits}f}" if math.isfinite(half) else "")


def report(
    config: RobustnessConfig,
    rows: list[dict[str, Any]],
    crossplay: list[dict[str, Any]],
    drops: list[dict[str, Any]],
    compare: list[dict[str, Any]],
    health: list[dict[str, Any]],
    building_name: str,
    wall_s: float,
) -> str:
    """A readable Markdown report of the experiment."""
    label = strategy_label
    seeds, gwc = config.seeds, config.gwc_seeds
    has_gwc = any(is_gwc_level(s) for s in config.sources)
    when = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    lines = [
        "# Robustness: strategies against fire sources (cross-play)",
        "",
        f"Commit {git_commit()}, written {when}. Building: {building_name}. "
        f"{len(rows)} episodes: seeds {seeds.start}..{seeds.stop - 1} per strategy and source"
        + (f", gwc seeds {gwc.start}..{gwc.stop - 1}" if has_gwc else "")
        + "".join(
            f", {label(name)} seeds {seeds.start}..{seeds.start + min(cap, len(seeds)) - 1} only"
            for name, cap in config.strategy_episodes
        )
        + f" (paired by seed; a capped strategy's drops pair on its seeds). Wall time of this run: "
        f"{wall_s:.0f} s with {config.workers} worker(s). "
        f"R (group_return, which the gwc search minimises): the {config.reward} weights.",
        "",
        "## Fire sources",
        "",
        *[f"- `{source_label(src)}`: {describe_source(src)}" for src in config.sources],
        "",
    ]
    files = strategy_files(config)
    if files:
        lines += ["## Policies", "", "| strategy | file | sha256 | run |", "|---|---|---|---|"]
        lines += [f"| {f['strategy']} | `{f['file']}` | `{f['sha256']}` | {f['run']} |" for f in files]
        lines.append("")
    agents = fire_agent_files(config)
    if agents:
        lines += [
            "## Fire agents",
            "",
            "| source | file | sha256 | run | trained against |",
            "|---|---|---|---|---|",
        ]
        lines += [
            f"| `{source_label(a['source'])}` | `{a['file']}` | `{a['sha256']}` | {a['run']} | "
            f"{a['trained_against']} |"
            for a in agents
        ]
        lines.append("")
    metrics = crossplay_metrics(config)
    lines += [
        "## Cross-play (mean ± 95 % t interval)",
        "",
        *(
            [
                f"E (eq. 12) of every episode from its R and h with one calibration for all strategies: "
                f"`{relative_name(Path(config.constants))}`.",
                "",
            ]
            if config.constants
            else []
        ),
        "| strategy | source | n | " + " | ".join(title for _, title, _ in metrics) + " |",
        "|---|---|---|" + "---|" * len(metrics),
    ]
    digits = {"difficulty": 0, "difficulty_h_120": 0, "efficiency": 2}
    for e in crossplay:
        cells = [_cell(e[f"{m}_mean"], e[f"{m}_ci95"], digits.get(m, 1)) for m, _, _ in metrics]
        if e["note"]:
            cells = [e["note"]] + [""] * (len(cells) - 1)
        lines.append(
            f"| {label(e['strategy'])} | `{source_label(e['source'])}` | {e['n']} | "
            + " | ".join(cells)
            + " |"
        )
    lines += [
        "",
        f"## Drop from `{config.baseline}` to each source (paired by seed; positive: the source is harder)",
        "",
        "| strategy | source | pairs | survival on baseline / source (%) | survival drop (points) | "
        "global health on baseline / source | global health drop |",
        "|---|---|---|---|---|---|---|",
    ]
    for e in drops:
        if e["note"]:
            lines.append(
                f"| {label(e['strategy'])} | `{source_label(e['source'])}` | 0 | {e['note']} | | | |"
            )
            continue
        lines.append(
            f"| {label(e['strategy'])} | `{source_label(e['source'])}` | {e['n']} | "
            f"{_cell(e['survival_rate_baseline'], math.nan)} / "
            f"{_cell(e['survival_rate_source'], math.nan)} | "
            f"{_signed(e['survival_rate_drop'], e['survival_rate_drop_ci95'])} | "
            f"{_cell(e['global_health_baseline'], math.nan)} / "
            f"{_cell(e['global_health_source'], math.nan)} | "
            f"{_signed(e['global_health_drop'], e['global_health_drop_ci95'])} |"
        )
    if compare:
        lines += [
            "",
            "## The claim: is the first strategy's drop smaller than the second's?",
            "",
            "Per seed: (a's drop) − (b's drop); negative: a lost less to the source than b. Mean, "
            f"percentile bootstrap 95 % interval ({config.bootstrap_samples} resamples, seed "
            f"{config.bootstrap_seed}) and the two-sided Wilcoxon signed-rank p (SciPy; zero differences "
            "dropped). A verdict needs the interval and p < 0.05 to agree; where both strategies did "
            "better on the source than on the baseline (negative drops) a smaller drop is a larger gain, "
            "not robustness. Each row is one test: with several rows, mind multiple comparisons.",
            "",
            "| a − b | source | metric | pairs | drop of a / of b | mean difference | bootstrap 95 % | "
            "Wilcoxon p | verdict |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        titles = {m: t for m, t, _ in DROP_METRICS}
        for e in compare:
            p = e["wilcoxon_p"]
            lines.append(
                f"| {label(e['a'])} − {label(e['b'])} | `{source_label(e['source'])}` | "
                f"{titles[e['metric']]} | {e['n']} | "
                f"{_signed(e['a_drop'], math.nan, 2)} / {_signed(e['b_drop'], math.nan, 2)} | "
                f"{_signed(e['mean_difference'], math.nan, 2)} | "
                f"[{e['bootstrap_lo']:+.2f}, {e['bootstrap_hi']:+.2f}] | "
                f"{'n/a' if not math.isfinite(p) else f'{p:.3g}'} | {e['verdict']} |"
            )
    low = f"share_below_{LOW_HEALTH:g}"
    lines += [
        "",
        "## Health at the end (does eq. 10 push people out near health 20?)",
        "",
        "The evacuated at their exit, and everyone (the dead at 0): people counted, mean health, share "
        f"below {LOW_HEALTH:g}. Histograms (bins of {HEALTH_BIN:g}) in `health.csv` and the figure below.",
        "",
        "| strategy | source | episodes | evacuated | their mean health | share below "
        f"{LOW_HEALTH:g} | everyone's mean health |",
        "|---|---|---|---|---|---|---|",
    ]
    for s in config.strategies:
        for src in config.sources:
            ev, al = (
                next(e for e in health if e["strategy"] == s and e["source"] == src and e["group"] == g)
                for g in GROUPS
            )
            share = "n/a" if not math.isfinite(ev[low]) else f"{100 * ev[low]:.1f} %"
            note = not_playable(s, src)
            if note:
                lines.append(f"| {label(s)} | `{source_label(src)}` | 0 | {note} | | | |")
                continue
            lines.append(
                f"| {label(s)} | `{source_label(src)}` | {ev['episodes']} | {ev['people']} | "
                f"{_cell(ev['mean_health'], math.nan)} | "
                f"{share} | {_cell(al['mean_health'], math.nan)} |"
            )
    if has_gwc:
        slots = SimConfig().fire_sources
        lines += [
            "",
            f"A gwc episode is a search: {slots} fire slots x K candidate cells + the random start, then "
            f"the worst sequence replayed ({slots} K + 2 episodes).",
        ]
    lines += [
        "",
        "![Cross-play heat maps](robustness_crossplay.png)",
        "",
        "![Health at the end](robustness_health.png)",
        "",
        "Files: `episodes.csv` (one row per episode), `people.csv` (everyone's health and status at the "
        "end of each episode), `crossplay.csv`, `drops.csv`, `compare.csv`, `health.csv`, `config.yaml`.",
        "",
    ]
    return "\n".join(lines)
