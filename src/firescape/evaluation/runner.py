"""Run strategies on fire scenarios for many seeds; write per-episode rows; summarise them.

One episode is one ``Simulation`` run from ``reset(seed)`` to its end, driven by a fresh strategy.
Every (strategy, level) pair gets one ``Simulation`` that is reset for each of its seeds. A learned
strategy (a policy path, :mod:`firescape.policies.learned`) gets one ``FirescapeEnv`` instead, and
plays each episode through it; its rows have the same columns. Each
finished episode becomes a row (the columns of :data:`COLUMNS`) that is appended to the CSV file at
once, flushed and fsync'ed, so an interrupted run keeps what it finished and ``resume=True`` picks up
where it stopped (rows are keyed by seed, strategy and level). ``group_return`` is the episode's
cumulative group reward R (eq. 3/5, ``firescape.env.rewards.group_reward``) under the optimized
(ARLR-O) weights unless ``reward="basic"``. ``inputs`` fingerprints what the row was made from
(building, level, strategy or policy file, settings; :mod:`firescape.evaluation.fingerprint`), and
resuming refuses a file whose rows for the requested episodes were made from other inputs. Results
files written before these columns existed have another header and are refused on resume.

:func:`summarise` turns rows into per-(strategy, level) means and standard errors of the six metrics
of docs/design.md §5; :func:`format_summary` prints them as ``mean ± sem``.
"""

from __future__ import annotations

import concurrent.futures
import csv
import math
import multiprocessing
import os
import time
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from firescape.building.model import Building
from firescape.evaluation import _worker
from firescape.evaluation import fingerprint as fp
from firescape.evaluation.episode import (
    Episode,
    check_level_building,
    level_scenario,
    new_simulation,
    play_episode,
)
from firescape.policies import make_strategy
from firescape.sim.config import SimConfig
from firescape.sim.simulation import EPISODE_METRICS, Simulation

# The per-episode CSV columns, in order.
COLUMNS: tuple[str, ...] = (
    "seed",
    "strategy",
    "level",
    *EPISODE_METRICS,
    "building",
    "group_return",
    "inputs",
)
_INT_COLUMNS = frozenset(
    {"seed", "smoke_deaths", "fire_deaths", "spread_fires", "spread_at_120_s", "evacuated", "population"}
)
_STR_COLUMNS = frozenset({"strategy", "level", "building", "inputs"})

# The six metrics of docs/design.md §5 that the summary reports (the first six episode metrics), with their
# table headings.
METRICS: tuple[str, ...] = EPISODE_METRICS[:6]
_HEADINGS = {
    "smoke_deaths": "smoke deaths",
    "fire_deaths": "fire deaths",
    "survival_rate": "survival (%)",
    "evacuation_time_s": "evac. time (s)",
    "remaining_health": "remaining health",
    "global_health": "global health",
}
# (scale, decimals) of each metric in the text table; survival is shown in percent.
_DISPLAY = {
    "smoke_deaths": (1.0, 2),
    "fire_deaths": (1.0, 2),
    "survival_rate": (100.0, 1),
    "evacuation_time_s": (1.0, 1),
    "remaining_health": (1.0, 2),
    "global_health": (1.0, 2),
}


class ResultsFileError(ValueError):
    """The results CSV cannot be used as asked (exists, wrong header, malformed row); names the file."""


def _as_list(value: str | Iterable[str], what: str) -> list[str]:
    items = [value] if isinstance(value, str) else list(value)
    if not items:
        raise ValueError(f"no {what} given")
    unique: list[str] = []
    for item in items:
        if not isinstance(item, str):
            raise TypeError(f"{what} must be names (str), got {item!r}")
        if item not in unique:
            unique.append(item)
    return unique


# --------------------------------------------------------------------------------------------------
# the results file


def parse_row(raw: dict[str, str], *, where: str) -> dict[str, Any]:
    """A CSV row (strings) as typed values; raises ResultsFileError naming ``where``."""
    row: dict[str, Any] = {}
    for column in COLUMNS:
        text = raw.get(column)
        if text is None:
            raise ResultsFileError(f"{where}: missing column '{column}'")
        try:
            if column in _STR_COLUMNS:
                row[column] = text
            elif column in _INT_COLUMNS:
                row[column] = int(text)
            else:
                row[column] = float(text)
        except ValueError:
            raise ResultsFileError(f"{where}: column '{column}': not a number: {text!r}") from None
    return row


def read_results(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """The rows of a results CSV written by :func:`run_episodes`, typed; checks the header. A last
    line cut short by an interrupted write is ignored."""
    rows, _, _ = _read_existing(Path(path))
    return rows


def _read_existing(path: Path) -> tuple[list[dict[str, Any]], bool, int | None]:
    """Rows of an existing results file, whether it has a header, and, if its last line was cut short
    by an interrupted write, the length in bytes of its complete lines (else None)."""
    data = path.read_bytes()
    complete = None
    if data and not data.endswith(b"\n"):
        complete = data.rfind(b"\n") + 1
        data = data[:complete]
    try:
        lines = data.decode("utf-8").splitlines()
    except UnicodeDecodeError:
        raise ResultsFileError(f"{path}: not a text (UTF-8) file; use --force to overwrite it") from None
    if not lines:
        return [], False, complete
    reader = csv.reader(lines)
    header = next(reader)
    if tuple(header) != COLUMNS:
        raise ResultsFileError(
            f"{path}: its header is not that of a firescape results file ({', '.join(COLUMNS)}); "
            "use --force to overwrite it or --out for another file"
        )
    rows = []
    for number, fields in enumerate(reader, start=2):
        where = f"{path}, line {number}"
        if len(fields) != len(COLUMNS):
            raise ResultsFileError(f"{where}: expected {len(COLUMNS)} fields, got {len(fields)}")
        rows.append(parse_row(dict(zip(COLUMNS, fields, strict=True)), where=where))
    return rows, True, complete


def _check_writable(path: Path) -> None:
    """Refuse, before any episode runs, a results file that cannot be written (its folder cannot be
    made, a part of its path is a file, or the file or folder is read-only)."""
    for parent in path.parents:
        if parent.exists() and not parent.is_dir():
            raise ResultsFileError(f"{path}: {parent} is a file, not a folder; choose another results file")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ResultsFileError(
            f"{path}: cannot make its folder {path.parent} ({exc.strerror or exc}); "
            "choose another results file"
        ) from None
    target = path if path.exists() else path.parent
    if not path.parent.is_dir() or not os.access(target, os.W_OK):
        raise ResultsFileError(f"{path}: cannot write there (permission denied); choose another results file")
    if not path.exists():
        try:  # the only sure test: create it (and remove it again: it is written when episodes finish)
            with open(path, "x", encoding="utf-8"):
                pass
            path.unlink()
        except OSError as exc:
            raise ResultsFileError(
                f"{path}: cannot write there ({exc.strerror or exc}); choose another results file"
            ) from None


class _CsvSink:
    """Appends rows to the results file, each flushed and fsync'ed as soon as it is written."""

    def __init__(self, path: Path, *, append: bool, header: bool, truncate_to: int | None = None) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        self.path = path
        if append and truncate_to is not None:  # drop a last line cut short by an interrupted write
            with open(path, "r+b") as fh:
                fh.truncate(truncate_to)
                fh.flush()
                os.fsync(fh.fileno())
        self._fh = open(path, "a" if append else "w", newline="", encoding="utf-8")  # noqa: SIM115
        self._writer = csv.writer(self._fh, lineterminator="\n")
        if header:
            self._writer.writerow(COLUMNS)
            self._sync()

    def write(self, row: dict[str, Any]) -> None:
        self._writer.writerow([row[column] for column in COLUMNS])
        self._sync()

    def _sync(self) -> None:
        self._fh.flush()
        os.fsync(self._fh.fileno())

    def close(self) -> None:
        self._fh.close()


# --------------------------------------------------------------------------------------------------
# running


class EpisodeRun:
    """A checked plan of episodes: strategies, levels and simulations built, the results file
    inspected. Construction raises (ValueError and its subclasses BuildingError, LevelError,
    ConfigError, ResultsFileError; OSError for an unreadable file) before any episode runs;
    :meth:`run` plays the episodes that are still missing. See :func:`run_episodes` for the arguments.
    """

    def __init__(
        self,
        building: Building,
        strategy_name: str | Sequence[str],
        level_name: str | Sequence[str],
        seeds: Iterable[int],
        *,
        population: int | None = None,
        config: SimConfig | None = None,
        csv_path: str | os.PathLike[str] | None = None,
        resume: bool = False,
        force: bool = False,
        progress: bool = True,
        workers: int = 1,
        backend: str = "local",
        address: str | None = None,
        reward: str = "optimized",
        on_row: Callable[[dict[str, Any]], None] | None = None,
    ) -> None:
        strategies = _as_list(strategy_name, "strategies")
        self.on_row = on_row
        if reward not in ("optimized", "basic"):
            raise ValueError(f"reward must be 'optimized' or 'basic', got {reward!r}")
        self.reward = reward
        if backend not in ("local", "ray"):
            raise ValueError(f"backend must be 'local' or 'ray', got {backend!r}")
        if address is not None and backend != "ray":
            raise ValueError("an address is only for backend 'ray'")
        self.backend = backend
        self.address = address
        levels = _as_list(level_name, "levels")
        seed_list = [int(s) for s in seeds]
        if not seed_list:
            raise ValueError("no seeds given")
        if len(set(seed_list)) != len(seed_list):
            raise ValueError("seeds must be distinct")
        if any(s < 0 for s in seed_list):
            raise ValueError("seeds must be >= 0")
        if population is not None and (isinstance(population, bool) or int(population) < 1):
            raise ValueError(f"population must be a positive integer, got {population!r}")
        if int(workers) < 1:
            raise ValueError(f"workers must be >= 1, got {workers!r}")
        if resume and force:
            raise ValueError("resume and force exclude each other")
        if csv_path is None and (resume or force):
            raise ValueError("resume and force need a results file (csv_path)")
        self.building = building
        self.population = population
        self.config = config
        self.progress = bool(progress)
        self.workers = int(workers)
        made = {name: make_strategy(name) for name in strategies}  # unknown names fail here
        # one simulation per (strategy, level); building it checks the level, population and building
        self._sims: dict[tuple[str, str], Simulation] = {}
        labels: dict[str, str] = {}
        level_digests: dict[str, str] = {}
        for level in levels:
            scenario = level_scenario(level)
            labels[level] = scenario.label
            level_digests[level] = fp.level_digest(scenario)
            same = [other for other in labels if other != level and labels[other] == labels[level]]
            if same:
                raise ValueError(
                    f"levels '{same[0]}' and '{level}' are both named '{labels[level]}'; "
                    "results rows could not tell them apart"
                )
            check_level_building(scenario, building)
        for strategy in strategies:
            for level in levels:
                self._sims[(strategy, level)] = new_simulation(
                    building, strategy, level, population, config, reward
                )
        common = {
            "building": fp.building_digest(building),
            "config": fp.config_digest(config, population, reward),
        }
        inputs = {
            (strategy, level): fp.fingerprint(
                {
                    **common,
                    "level": level_digests[level],
                    "strategy": fp.strategy_digest(strategy, made[strategy]),
                }
            )
            for strategy in strategies
            for level in levels
        }
        self.episodes = [
            Episode(i, strategy, level, labels[level], seed, reward, inputs[(strategy, level)])
            for i, (strategy, level, seed) in enumerate(
                (st, lv, sd) for st in strategies for lv in levels for sd in seed_list
            )
        ]
        self.csv_path = Path(csv_path) if csv_path is not None else None
        self.done: dict[tuple[int, str, str], dict[str, Any]] = {}
        self._file_has_header = False
        self._append = False
        self.truncated_line = False  # whether resuming dropped a last line cut short by an interrupt
        self._truncate_to: int | None = None
        if self.csv_path is not None and self.csv_path.exists():
            if self.csv_path.is_dir():
                raise ResultsFileError(f"{self.csv_path}: is a directory, not a results file")
            if resume:
                self._load_resume()
            elif not force:
                raise ResultsFileError(
                    f"{self.csv_path}: already exists; use --resume to continue it or --force to overwrite it"
                )
        if self.csv_path is not None:
            _check_writable(self.csv_path)

    def _load_resume(self) -> None:
        assert self.csv_path is not None
        rows, self._file_has_header, self._truncate_to = _read_existing(self.csv_path)
        self.truncated_line = self._truncate_to is not None
        self._append = True
        wanted = {e.key: e for e in self.episodes}
        for row in rows:
            key = (row["seed"], row["strategy"], row["level"])
            episode = wanted.get(key)
            if episode is None or key in self.done:
                continue
            if row["building"] != self.building.name:
                raise ResultsFileError(
                    f"{self.csv_path}: seed {row['seed']} of {row['strategy']} on {row['level']} was run on "
                    f"building '{row['building']}', not '{self.building.name}'; use another --out file"
                )
            expected = self._sims[(episode.strategy, episode.level)].n_people
            if row["population"] != expected:
                raise ResultsFileError(
                    f"{self.csv_path}: seed {row['seed']} of {row['strategy']} on {row['level']} had "
                    f"{row['population']} people, this run has {expected}; use another --out file"
                )
            changed = fp.changed_parts(row["inputs"], episode.inputs)
            if changed:
                what = {
                    "building": f"the building '{self.building.name}'",
                    "level": f"the level {episode.label}",
                    "strategy": f"the strategy {episode.strategy}"
                    + (" (its policy file)" if episode.strategy not in ("none", "greedy", "planner") else ""),
                    "config": "the settings (simulator config, population or reward)",
                }
                raise ResultsFileError(
                    f"{self.csv_path}: seed {row['seed']} of {row['strategy']} on {row['level']} was made "
                    f"from other inputs: {' and '.join(what[c] for c in changed)} changed since; resuming "
                    "would mix their results: write to another --out, or start again (firescape run: "
                    "--force; robustness: --replay SOURCE; another experiment: remove its episodes.csv)"
                )
            self.done[key] = row

    @property
    def pending(self) -> list[Episode]:
        """The requested episodes that the results file does not hold yet, in order."""
        return [e for e in self.episodes if e.key not in self.done]

    def run(self) -> list[dict[str, Any]]:
        """Play the pending episodes; return the rows of all requested episodes in requested order."""
        todo = self.pending
        results: dict[int, dict[str, Any]] = {
            e.index: self.done[e.key] for e in self.episodes if e.key in self.done
        }
        sink = None
        if self.csv_path is not None:
            sink = _CsvSink(
                self.csv_path,
                append=self._append,
                header=not self._file_has_header,
                truncate_to=self._truncate_to,
            )
            self._append, self._file_has_header, self._truncate_to = True, True, None
        bar = tqdm(
            total=len(todo),
            unit="episode",
            desc="episodes",
            disable=None if self.progress else True,  # None: off when stderr is not a terminal
        )
        self._ticks, self._started = 0, time.perf_counter()
        try:
            if self.backend == "ray" and todo:
                self._run_ray(todo, results, sink, bar)
            elif self.workers == 1 or len(todo) <= 1:
                for episode in todo:
                    row = play_episode(
                        self._sims[(episode.strategy, episode.level)], episode, self.building.name
                    )
                    self._finish(episode, row, results, sink, bar)
            else:
                self._run_parallel(todo, results, sink, bar)
        finally:
            bar.close()
            if sink is not None:
                sink.close()
        return [results[e.index] for e in self.episodes]

    def _finish(
        self, episode: Episode, row: dict[str, Any], results: dict, sink: _CsvSink | None, bar: tqdm
    ) -> None:
        if self.on_row is not None:  # before the CSV: a row in the file has had its callback
            self.on_row(row)
        row = {column: row[column] for column in COLUMNS}
        results[episode.index] = row
        self.done[episode.key] = row
        if sink is not None:
            sink.write(row)
        # simulated ticks per second of wall time, over all workers
        self._ticks += round(row["duration_s"] / (self.config or SimConfig()).dt_s)
        rate = self._ticks / max(time.perf_counter() - self._started, 1e-9)
        bar.set_postfix_str(f"{episode.strategy} on {episode.label}, {rate:,.0f} ticks/s", refresh=False)
        bar.update(1)

    def _run_parallel(self, todo: list[Episode], results: dict, sink: _CsvSink | None, bar: tqdm) -> None:
        # spawn, not fork: a forked child would inherit the parent's Numba thread pool
        context = multiprocessing.get_context("spawn")
        with concurrent.futures.ProcessPoolExecutor(
            max_workers=min(self.workers, len(todo)),
            mp_context=context,
            initializer=_worker.init_worker,
            initargs=(self.building, _worker.writeable_flags(self.building), self.population, self.config),
        ) as pool:
            futures = {pool.submit(_worker.play, episode): episode for episode in todo}
            try:
                for future in concurrent.futures.as_completed(futures):
                    self._finish(futures[future], future.result(), results, sink, bar)
            except BaseException:
                pool.shutdown(wait=True, cancel_futures=True)
                raise

    def _run_ray(self, todo: list[Episode], results: dict, sink: _CsvSink | None, bar: tqdm) -> None:
        """Play the episodes on Ray actors (one Numba thread each): a local Ray with ``workers``
        CPUs, or the cluster at ``address`` (Ray's own conventions, e.g. "auto" or "ray://host:10001")."""
        import ray  # the optional cluster extra, needed only for backend="ray"

        started_here = not ray.is_initialized()
        if started_here:
            kwargs: dict[str, Any] = {
                "include_dashboard": False,
                "log_to_driver": False,
                "runtime_env": {"env_vars": {"NUMBA_NUM_THREADS": "1"}},
            }
            if self.address is None:
                kwargs["num_cpus"] = self.workers
            else:
                kwargs["address"] = self.address
            ray.init(**kwargs)
        try:
            actor = ray.remote(num_cpus=1)(_worker.RayWorker)
            n = max(1, min(self.workers, len(todo)))
            args = (self.building, _worker.writeable_flags(self.building), self.population, self.config)
            actors = [actor.remote(*args) for _ in range(n)]
            pool = ray.util.ActorPool(actors)
            for index, row in pool.map_unordered(lambda a, ep: a.play.remote(ep), todo):
                self._finish(self.episodes[index], row, results, sink, bar)
        finally:
            if started_here:
                ray.shutdown()


def run_episodes(
    building: Building,
    strategy_name: str | Sequence[str],
    level_name: str | Sequence[str],
    seeds: Iterable[int],
    *,
    population: int | None = None,
    config: SimConfig | None = None,
    csv_path: str | os.PathLike[str] | None = None,
    resume: bool = False,
    force: bool = False,
    progress: bool = True,
    workers: int = 1,
    backend: str = "local",
    address: str | None = None,
    reward: str = "optimized",
    on_row: Callable[[dict[str, Any]], None] | None = None,
) -> list[dict[str, Any]]:
    """Run every strategy on every level for every seed and return one row per episode.

    Args:
        building: the building to simulate.
        strategy_name: a strategy name ('none', 'greedy', 'planner', ..., or the path of a learned policy: a
            policy.pt, a checkpoint, a run folder or an .onnx export) or a list of them.
        level_name: a level ('L1'..'L5', 'random', 'none', a level-file path, 'fire-agent:NAME' or
            'gwc' / 'gwc:K', the greedy worst case searched against each strategy) or a list of them.
        seeds: episode seeds; each (strategy, level) pair runs every seed.
        population: total head count overriding the building's own.
        config: simulator settings (default ``SimConfig()``).
        csv_path: if given, each row is appended to this CSV as its episode finishes.
        resume: continue an existing results file: episodes whose (seed, strategy, level) it holds
            are not run again and their stored rows are returned.
        force: overwrite an existing results file. Without ``resume`` or ``force`` an existing file
            is an error.
        progress: show a progress bar (on a terminal only).
        workers: processes to run episodes in; the rows are the same as with one.
        backend: "local" (a process pool on this machine) or "ray" (Ray actors; ``address`` names
            an existing cluster, else a local Ray with ``workers`` CPUs is started); same rows.
        reward: the weights of the ``group_return`` column: "optimized" (ARLR-O, the default) or
            "basic" (ARLR-B). Resuming does not recompute the stored rows' column.
        on_row: called with each newly played episode's full row before it is written: the
            columns and ``people_health`` / ``people_status``, every person's health and
            ``PersonStatus`` at the end (arrays; not in the CSV).

    Returns:
        The rows (dicts with the keys of :data:`COLUMNS`) in requested order: strategy, then level,
        then seed.
    """
    return EpisodeRun(
        building,
        strategy_name,
        level_name,
        seeds,
        population=population,
        config=config,
        csv_path=csv_path,
        resume=resume,
        force=force,
        progress=progress,
        workers=workers,
        backend=backend,
        address=address,
        reward=reward,
        on_row=on_row,
    ).run()


# --------------------------------------------------------------------------------------------------
# summary


def _mean_sem(values: list[float]) -> tuple[float, float]:
    """Mean and standard error of the mean (ddof = 1) of the defined (non-NaN) values."""
    x = np.asarray(values, dtype=float)
    x = x[~np.isnan(x)]
    if x.size == 0:
        return math.nan, math.nan
    mean = float(x.mean())
    sem = float(x.std(ddof=1) / math.sqrt(x.size)) if x.size > 1 else math.nan
    return mean, sem


def summarise(rows: Iterable[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per (strategy, level), in order of first appearance: ``n`` episodes and, for each metric in
    :data:`METRICS`, ``<metric>_mean`` and ``<metric>_sem`` (standard error of the mean, ddof = 1).

    Evacuation time and remaining health are undefined (NaN) in an episode where nobody got out;
    such episodes are left out of that metric's mean. A SEM of fewer than two values is NaN.
    """
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for row in rows:
        groups.setdefault((row["strategy"], row["level"]), []).append(row)
    table = []
    for (strategy, level), members in groups.items():
        entry: dict[str, Any] = {"strategy": strategy, "level": level, "n": len(members)}
        for metric in METRICS:
            mean, sem = _mean_sem([float(r[metric]) for r in members])
            entry[f"{metric}_mean"] = mean
            entry[f"{metric}_sem"] = sem
        table.append(entry)
    return table


def _cell(mean: float, sem: float, metric: str) -> str:
    scale, decimals = _DISPLAY[metric]
    if math.isnan(mean):
        return "n/a"
    text = f"{mean * scale:.{decimals}f}"
    if not math.isnan(sem):
        text += f" ± {sem * scale:.{decimals}f}"
    return text


def format_summary(table: list[dict[str, Any]]) -> str:
    """The summary as a text table, one line per strategy and level, each metric as mean ± sem."""
    header = ["strategy", "level", "n"] + [_HEADINGS[m] for m in METRICS]
    lines = [
        [str(e["strategy"]), str(e["level"]), str(e["n"])]
        + [_cell(e[f"{m}_mean"], e[f"{m}_sem"], m) for m in METRICS]
        for e in table
    ]
    widths = [max(len(r[i]) for r in [header, *lines]) for i in range(len(header))]
    left = 2  # strategy and level are left-aligned, numbers right-aligned

    def fmt(cells: list[str]) -> str:
        pairs = enumerate(zip(cells, widths, strict=True))
        return "  ".join(c.ljust(w) if i < left else c.rjust(w) for i, (c, w) in pairs)

    rule = "  ".join("-" * w for w in widths)
    return "\n".join([fmt(header), rule, *(fmt(r) for r in lines)])
