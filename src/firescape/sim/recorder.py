"""Record a ``Simulation`` episode as a trace, and save, load and query traces.

A trace holds everything needed to replay an episode without the simulator: the building's maps,
sampled frames of every person and robot, every cell of fire in the order it ignited, every event,
and the episode's metrics. It is written as JSON (optionally gzip-compressed) and read back with
``json`` only: no pickle, no eval.

Trace format "firescape-trace", version 1
=========================================

One JSON object. Numbers are JSON numbers; arrays are (nested) JSON lists. Units: metres (m),
seconds (s), radians (rad). Floors, rows, columns, people and robots are 0-based indices. Times are
simulated seconds rounded to 1e-6 s.

``format``: the string ``"firescape-trace"``.  ``version``: the integer ``1``.

``meta`` (object)
    ``strategy`` (str) the robot strategy's name, ``level`` (str) the fire scenario (``L1``..``L5``,
    ``random``, ``none`` or a level file), ``seed`` (int) the episode seed, ``dt_s`` (s) the
    simulator tick, ``sample_every_ticks`` (int) frame sampling interval k, ``population`` (int)
    number of people, ``n_robots`` (int) one per floor (present or not), ``robots_present`` (bool),
    ``initial_health`` (health points a person starts with, 100 by default), ``max_duration_s`` (s),
    ``firescape_version`` (str). Extra keys passed to ``TraceRecorder.finish`` are kept.

``building`` (object)
    ``name`` (str), ``cell_size_m`` (m per cell side), ``n_floors``, ``rows``, ``cols`` (int),
    ``floors``: one string per floor, bottom floor first, exactly ``Building.to_maps()``: ``rows``
    lines of ``cols`` characters joined by ``"\\n"`` (``#`` wall, ``.`` room floor, ``:`` main-area
    floor, ``D`` door, ``E`` exit, ``^`` stair up, ``v`` stair down); a cell (row r, col c) spans
    x in [c, c + 1) and y in [r, r + 1) cell sides (``n_floors`` may be left out on load).
    ``floor_names`` (list of str),
    ``population_per_floor`` (list of int, the building's own), ``stairwells``: list of objects
    ``{"name": str, "rect": [row0, col0, row1, col1] (inclusive), "interior_cells": one [row, col]
    or null per floor}``.

``frames`` (object): n_frames >= 1 samples, frame 0 right after ``reset``, then after every k-th tick,
    and always the last tick of the episode.
    ``t_s``: list of n_frames times (s).
    ``people``: object of n_frames x n_people arrays (list of lists):
        ``x``, ``y`` position (m, rounded to 0.01; x east, y south), ``floor`` (int),
        ``status`` (``PersonStatus``: 0 active, 1 in stairs, 2 evacuated, 3 dead of smoke,
        4 dead of fire), ``mode`` (``PersonMode``: 0 explorer, 1 follower), ``leader`` (-1 none,
        j >= 0 person j, -2 - r robot r), ``team`` (the robot whose team the person is in, or -1),
        ``health`` (rounded to 0.1), ``heading`` (rad, rounded to 0.01, atan2 convention in the
        x-east / y-south frame).
    ``robots``: object of n_frames x n_robots arrays: ``x``, ``y`` (m, 0.01), ``target_x``,
        ``target_y`` (m, 0.01, the point it is driving to), ``command`` (``Command``: 0 exit,
        1 downstairs, 2 upstairs), ``alive`` (0/1; robot r lives on floor r).

``fire``: list of ``[t_s, floor, row, col]``, one per cell as it ignites (sources and spread), in
    ignition order; ``t_s`` is the time of the first frame that can show the cell burning (the end of
    the tick in which it ignited; 0 for sources placed at reset). Cells burn to the end.

``events``: list of ``[t_s, kind, person, robot]`` for every tick (not only sampled ones), ``t_s``
    the end of the tick, ``kind`` one of ``evacuated``, ``died_smoke``, ``died_fire`` (person set,
    robot -1), ``navigated`` (person reached the door robot named), ``robot_reached_target``,
    ``robot_encountered_fire``, ``robot_destroyed`` (person -1).

``result``: ``EpisodeResult.as_row()`` of the recorded episode; NaN values are written as null.
"""

from __future__ import annotations

import gzip
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from firescape._atomic import write_bytes_atomic
from firescape._version import __version__
from firescape.building.model import CHAR_TO_CELL, MAIN_AREA_CHARS
from firescape.sim.state import LeaderKind, PersonStatus

FORMAT_NAME = "firescape-trace"
FORMAT_VERSION = 1

PEOPLE_FIELDS: dict[str, Any] = {
    "x": np.float64,
    "y": np.float64,
    "floor": np.int16,
    "status": np.int8,
    "mode": np.int8,
    "leader": np.int32,
    "team": np.int32,
    "health": np.float64,
    "heading": np.float64,
}
ROBOT_FIELDS: dict[str, Any] = {
    "x": np.float64,
    "y": np.float64,
    "target_x": np.float64,
    "target_y": np.float64,
    "command": np.int8,
    "alive": np.bool_,
}
EVENT_KINDS: tuple[str, ...] = (
    "evacuated",
    "died_smoke",
    "died_fire",
    "navigated",
    "robot_reached_target",
    "robot_encountered_fire",
    "robot_destroyed",
)
META_KEYS: tuple[str, ...] = (
    "strategy",
    "level",
    "seed",
    "dt_s",
    "sample_every_ticks",
    "population",
    "n_robots",
    "firescape_version",
)
# required keys of ``building`` (``n_floors`` is optional on load: it defaults to the number of maps)
BUILDING_KEYS: tuple[str, ...] = (
    "name",
    "cell_size_m",
    "rows",
    "cols",
    "floors",
    "floor_names",
    "stairwells",
)
_TIME_DECIMALS = 6
_EPS_T = 1e-6


class TraceError(ValueError):
    """A trace that cannot be read: the message names the file (or source) and the field."""


def _t(t_s: float) -> float:
    return round(float(t_s), _TIME_DECIMALS)


@dataclass(eq=False)
class Trace:
    """A recorded episode (see the module docstring for every field and its unit).

    ``people`` and ``robots`` map field names to (n_frames, n_people) / (n_frames, n_robots) arrays;
    ``fire`` and ``events`` are lists of ``[t_s, floor, row, col]`` / ``[t_s, kind, person, robot]``.
    """

    meta: dict[str, Any]
    building: dict[str, Any]
    t_s: np.ndarray
    people: dict[str, np.ndarray]
    robots: dict[str, np.ndarray]
    fire: list[list[Any]]
    events: list[list[Any]]
    result: dict[str, Any]
    _cache: dict[str, Any] = field(default_factory=dict, repr=False)

    # ----------------------------------------------------------------- shape
    @property
    def n_frames(self) -> int:
        return int(self.t_s.shape[0])

    @property
    def n_people(self) -> int:
        return int(self.people["x"].shape[1])

    @property
    def n_robots(self) -> int:
        return int(self.robots["x"].shape[1])

    @property
    def n_floors(self) -> int:
        return int(self.building["n_floors"])

    @property
    def rows(self) -> int:
        return int(self.building["rows"])

    @property
    def cols(self) -> int:
        return int(self.building["cols"])

    @property
    def frames(self) -> dict[str, Any]:
        """The frames as in the file: ``{"t_s": ..., "people": {...}, "robots": {...}}``."""
        return {"t_s": self.t_s, "people": self.people, "robots": self.robots}

    # ----------------------------------------------------------------- queries
    def cells(self) -> tuple[np.ndarray, np.ndarray]:
        """(cell types int8 (floors, rows, cols) of ``CellType``, main-area mask bool) from the maps."""
        if "cells" not in self._cache:
            cells, main = _parse_maps(self.building["floors"], self.rows, self.cols, "building.floors")
            self._cache["cells"] = (cells, main)
        return self._cache["cells"]

    def counters_at(self, k: int) -> dict[str, int]:
        """Head counts at frame ``k``: inside (walking or in the stairs), evacuated, smoke/fire deaths."""
        st = self.people["status"][self._frame(k)]
        return {
            "inside": int(np.count_nonzero((st == PersonStatus.ACTIVE) | (st == PersonStatus.IN_STAIRS))),
            "evacuated": int(np.count_nonzero(st == PersonStatus.EVACUATED)),
            "smoke_deaths": int(np.count_nonzero(st == PersonStatus.DEAD_SMOKE)),
            "fire_deaths": int(np.count_nonzero(st == PersonStatus.DEAD_FIRE)),
        }

    def _fire_array(self) -> np.ndarray:
        if "fire" not in self._cache:
            arr = np.asarray([row[:4] for row in self.fire], dtype=np.float64).reshape(-1, 4)
            self._cache["fire"] = arr
        return self._cache["fire"]

    def burning_at(self, t_s: float) -> np.ndarray:
        """bool (floors, rows, cols): the cells burning at time ``t_s`` (s), replayed from ``fire``."""
        arr = self._fire_array()
        out = np.zeros((self.n_floors, self.rows, self.cols), dtype=np.bool_)
        lit = arr[arr[:, 0] <= float(t_s) + _EPS_T]
        if len(lit):
            idx = lit[:, 1:].astype(np.int64)
            out[idx[:, 0], idx[:, 1], idx[:, 2]] = True
        return out

    def frame_at(self, t_s: float) -> int:
        """Index of the last frame at or before ``t_s`` (0 for earlier times)."""
        return max(0, int(np.searchsorted(self.t_s, float(t_s) + _EPS_T, side="right")) - 1)

    def events_between(self, t0_s: float, t1_s: float) -> list[list[Any]]:
        """Events with t0 < t_s <= t1."""
        return [e for e in self.events if t0_s + _EPS_T < e[0] <= t1_s + _EPS_T]

    def _frame(self, k: int) -> int:
        n = self.n_frames
        k = int(k)
        if not -n <= k < n:
            raise IndexError(f"frame {k} out of range: the trace has {n} frames")
        return k % n

    # ----------------------------------------------------------------- (de)serialisation
    def to_dict(self) -> dict[str, Any]:
        """JSON-safe data: dicts, lists, strings, numbers (NaN as None)."""
        return {
            "format": FORMAT_NAME,
            "version": FORMAT_VERSION,
            "meta": _json_safe(self.meta),
            "building": _json_safe(self.building),
            "frames": {
                "t_s": [float(t) for t in self.t_s.tolist()],
                "people": {k: _array_to_list(self.people[k]) for k in PEOPLE_FIELDS},
                "robots": {k: _array_to_list(self.robots[k]) for k in ROBOT_FIELDS},
            },
            "fire": [[float(t), int(f), int(r), int(c)] for t, f, r, c in self.fire],
            "events": [[float(t), str(kind), int(p), int(rb)] for t, kind, p, rb in self.events],
            "result": _json_safe(self.result),
        }

    @classmethod
    def from_dict(cls, data: Any, *, source: str = "<trace>") -> Trace:
        """Validate and build a trace from ``to_dict`` data; raises ``TraceError`` naming the field."""
        return _from_dict(data, source)


def _array_to_list(a: np.ndarray) -> list:
    if a.dtype == np.bool_:
        return a.astype(np.int8).tolist()
    return a.tolist()


def _json_safe(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    if isinstance(value, np.ndarray):
        return _json_safe(value.tolist())
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        v = float(value)
        return v if math.isfinite(v) else None
    if value is None or isinstance(value, str):
        return value
    return str(value)


def _parse_maps(floors: list[str], rows: int, cols: int, where: str) -> tuple[np.ndarray, np.ndarray]:
    n = len(floors)
    cells = np.zeros((n, rows, cols), dtype=np.int8)
    main = np.zeros((n, rows, cols), dtype=np.bool_)
    for f, text in enumerate(floors):
        if not isinstance(text, str):
            raise TraceError(f"{where}[{f}]: expected a string, got {type(text).__name__}")
        lines = text.split("\n")
        if len(lines) != rows:
            raise TraceError(f"{where}[{f}]: expected {rows} lines, got {len(lines)}")
        for r, line in enumerate(lines):
            if len(line) != cols:
                raise TraceError(f"{where}[{f}] row {r + 1}: expected {cols} characters, got {len(line)}")
            for c, ch in enumerate(line):
                t = CHAR_TO_CELL.get(ch)
                if t is None:
                    raise TraceError(f"{where}[{f}] row {r + 1}, column {c + 1}: unknown character {ch!r}")
                cells[f, r, c] = t
                main[f, r, c] = ch in MAIN_AREA_CHARS
    return cells, main


# --------------------------------------------------------------------------------------------------
# recording


class TraceRecorder:
    """Record a running ``Simulation``: ``start()`` after ``sim.reset``, ``capture()`` after every
    ``sim.step()``, ``finish(meta)`` at the end.

    Frames are sampled every ``sample_every_ticks`` ticks (and at the last tick); fire ignitions and
    events are recorded for every tick. On a tick that is not sampled, capture only reads a few
    counters unless something happened.
    """

    def __init__(self, sim, *, sample_every_ticks: int = 5) -> None:
        if isinstance(sample_every_ticks, bool) or not isinstance(sample_every_ticks, (int, np.integer)):
            raise TypeError(f"sample_every_ticks must be an integer, got {sample_every_ticks!r}")
        if sample_every_ticks < 1:
            raise ValueError(f"sample_every_ticks must be >= 1, got {sample_every_ticks}")
        self.sim = sim
        self.k = int(sample_every_ticks)
        self._started = False

    def start(self) -> None:
        """Capture frame 0 and the fire already burning; call right after ``sim.reset``."""
        sim = self.sim
        if getattr(sim, "_seed", None) is None:
            raise RuntimeError("call sim.reset(seed) before TraceRecorder.start()")
        self._t: list[float] = []
        self._people: dict[str, list[np.ndarray]] = {k: [] for k in PEOPLE_FIELDS}
        self._robots: dict[str, list[np.ndarray]] = {k: [] for k in ROBOT_FIELDS}
        self._fire: list[list[Any]] = []
        self._events: list[list[Any]] = []
        self._prev_burning = np.zeros(sim.burning.shape, dtype=np.bool_)
        self._n_sources = 0
        self._n_spread = -1
        self._tick = sim.tick
        self._last_sampled = -1
        self._started = True
        self._record_fire(_t(sim.t_s))
        self._sample()

    def capture(self) -> None:
        """Record the tick just stepped (call after every ``sim.step()``)."""
        if not self._started:
            raise RuntimeError("TraceRecorder.capture() before start()")
        sim = self.sim
        tick = sim.tick
        if tick == self._tick:
            return  # nothing stepped since the last capture
        if tick != self._tick + 1:
            raise RuntimeError(
                f"TraceRecorder.capture() must follow every sim.step(): last captured tick {self._tick}, "
                f"now tick {tick}"
            )
        self._tick = tick
        t = _t(sim.t_s)
        if sim.had_events:
            self._record_events(t, sim.events)
        if len(sim.sources) != self._n_sources or sim.spread_fires != self._n_spread:
            self._record_fire(t)
        if tick % self.k == 0 or sim.done:
            self._sample()

    @property
    def n_frames(self) -> int:
        """Frames sampled so far."""
        return len(self._t) if self._started else 0

    def finish(self, meta: dict[str, Any] | None = None) -> Trace:
        """The trace so far (the current tick is sampled if it was not); ``meta`` adds to the defaults."""
        if not self._started:
            raise RuntimeError("TraceRecorder.finish() before start()")
        sim = self.sim
        if self._last_sampled != sim.tick:
            self._sample()
        b = sim.building
        full_meta: dict[str, Any] = {
            "strategy": "unknown",
            "level": sim.fire.label,
            "seed": int(sim._seed),
            "dt_s": float(sim.config.dt_s),
            "sample_every_ticks": self.k,
            "population": int(sim.n_people),
            "n_robots": int(sim.n_robots),
            "robots_present": bool(sim.robots_present),
            "initial_health": float(sim.config.initial_health),
            "max_duration_s": float(sim.config.max_duration_s),
            "firescape_version": __version__,
        }
        full_meta.update(meta or {})
        building = building_dict(b)
        result = {
            k: (None if isinstance(v, float) and not math.isfinite(v) else v)
            for k, v in sim.result().as_row().items()
        }
        return Trace(
            meta=_json_safe(full_meta),
            building=building,
            t_s=np.asarray(self._t, dtype=np.float64),
            people={k: _stack(v, (0, sim.n_people), PEOPLE_FIELDS[k]) for k, v in self._people.items()},
            robots={k: _stack(v, (0, sim.n_robots), ROBOT_FIELDS[k]) for k, v in self._robots.items()},
            fire=[list(e) for e in self._fire],
            events=[list(e) for e in self._events],
            result=_json_safe(result),
        )

    # ----------------------------------------------------------------- internals
    def _sample(self) -> None:
        sim = self.sim
        self._last_sampled = sim.tick
        self._t.append(_t(sim.t_s))
        p = self._people
        pos = sim.people_pos
        p["x"].append(np.round(pos[:, 0], 2))
        p["y"].append(np.round(pos[:, 1], 2))
        p["floor"].append(sim.people_floor.astype(np.int16))
        p["status"].append(sim.people_status.astype(np.int8))
        p["mode"].append(sim.people_mode.astype(np.int8))
        kind = sim.people_leader_kind
        lid = sim.people_leader_id.astype(np.int32)
        leader = np.where(kind == LeaderKind.ROBOT, -2 - lid, np.where(kind == LeaderKind.HUMAN, lid, -1))
        p["leader"].append(leader.astype(np.int32))
        p["team"].append(sim.people_team.astype(np.int32))
        p["health"].append(np.round(sim.people_health, 1))
        p["heading"].append(np.round(sim.people_heading, 2))
        r = self._robots
        rp, rt = sim.robot_pos, sim.robot_target
        r["x"].append(np.round(rp[:, 0], 2))
        r["y"].append(np.round(rp[:, 1], 2))
        r["target_x"].append(np.round(rt[:, 0], 2))
        r["target_y"].append(np.round(rt[:, 1], 2))
        r["command"].append(sim.robot_command.astype(np.int8))
        r["alive"].append(sim.robot_alive.astype(np.bool_))

    def _record_fire(self, t: float) -> None:
        sim = self.sim
        burning = sim.burning
        new = burning & ~self._prev_burning
        cs = sim.building.cell_size_m
        # the sources placed since the last look come first, in placement order, then spread cells
        for placement in sim.sources[self._n_sources :]:
            f, r, c = placement.floor, int(placement.y_m // cs), int(placement.x_m // cs)
            if new[f, r, c]:
                self._fire.append([t, int(f), r, c])
                new[f, r, c] = False
                self._prev_burning[f, r, c] = True
        for f, r, c in np.argwhere(new):
            self._fire.append([t, int(f), int(r), int(c)])
        self._prev_burning |= new
        self._n_sources = len(sim.sources)
        self._n_spread = sim.spread_fires

    def _record_events(self, t: float, ev) -> None:
        out = self._events
        for kind, people in (
            ("evacuated", ev.evacuated),
            ("died_smoke", ev.died_smoke),
            ("died_fire", ev.died_fire),
        ):
            for i in people.tolist():
                out.append([t, kind, int(i), -1])
        for i, robot in ev.navigated:
            out.append([t, "navigated", int(i), int(robot)])
        for kind, robots in (
            ("robot_reached_target", ev.robot_reached_target),
            ("robot_encountered_fire", ev.robot_encountered_fire),
            ("robot_destroyed", ev.robot_destroyed),
        ):
            for r in robots.tolist():
                out.append([t, kind, -1, int(r)])


def _stack(rows: list[np.ndarray], empty: tuple[int, int], dtype) -> np.ndarray:
    if not rows:
        return np.zeros(empty, dtype=dtype)
    return np.stack(rows).astype(dtype, copy=False)


def building_dict(b) -> dict[str, Any]:
    """The ``building`` section of a trace for a ``Building``."""
    return {
        "name": b.name,
        "cell_size_m": float(b.cell_size_m),
        "n_floors": int(b.n_floors),
        "rows": int(b.rows),
        "cols": int(b.cols),
        "floors": b.to_maps(),
        "floor_names": list(b.floor_names),
        "population_per_floor": [int(p) for p in b.population_per_floor],
        "stairwells": [
            {
                "name": w.name,
                "rect": [w.rect.row0, w.rect.col0, w.rect.row1, w.rect.col1],
                "interior_cells": [
                    None if cell is None else [int(cell[0]), int(cell[1])] for cell in w.interior_cells
                ],
            }
            for w in b.stairwells
        ],
    }


# --------------------------------------------------------------------------------------------------
# validation


def _from_dict(data: Any, source: str) -> Trace:
    def fail(where: str, msg: str) -> TraceError:
        return TraceError(f"{source}: field '{where}': {msg}")

    def obj(d: Any, where: str) -> dict:
        if not isinstance(d, dict):
            raise fail(where, f"expected an object, got {type(d).__name__}")
        return d

    def need(d: dict, key: str, where: str) -> Any:
        if key not in d:
            raise fail(f"{where}.{key}" if where else key, "missing")
        return d[key]

    def integer(v: Any, where: str, low: int | None = None) -> int:
        if isinstance(v, bool) or not isinstance(v, int):
            raise fail(where, f"expected an integer, got {v!r}")
        if low is not None and v < low:
            raise fail(where, f"expected >= {low}, got {v}")
        return v

    def number(v: Any, where: str) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise fail(where, f"expected a number, got {v!r}")
        return float(v)

    data = obj(data, "<top>")
    fmt = need(data, "format", "")
    if fmt != FORMAT_NAME:
        raise fail("format", f"expected '{FORMAT_NAME}', got {fmt!r}")
    version = need(data, "version", "")
    if version != FORMAT_VERSION or isinstance(version, bool):
        raise fail("version", f"unsupported version {version!r} (this firescape reads {FORMAT_VERSION})")

    meta = obj(need(data, "meta", ""), "meta")
    for key in META_KEYS:
        need(meta, key, "meta")
    integer(meta["sample_every_ticks"], "meta.sample_every_ticks", 1)
    number(meta["dt_s"], "meta.dt_s")

    bld = obj(need(data, "building", ""), "building")
    for key in BUILDING_KEYS:
        need(bld, key, "building")
    if not isinstance(bld["floors"], list) or not bld["floors"]:
        raise fail("building.floors", "expected a non-empty list of map strings")
    bld = dict(bld)
    bld.setdefault("n_floors", len(bld["floors"]))
    n_floors = integer(bld["n_floors"], "building.n_floors", 1)
    rows = integer(bld["rows"], "building.rows", 1)
    cols = integer(bld["cols"], "building.cols", 1)
    number(bld["cell_size_m"], "building.cell_size_m")
    floors = bld["floors"]
    if not isinstance(floors, list) or len(floors) != n_floors:
        raise fail("building.floors", f"expected a list of {n_floors} map strings")
    _parse_maps(floors, rows, cols, f"{source}: field 'building.floors'")
    if not isinstance(bld["floor_names"], list) or len(bld["floor_names"]) != n_floors:
        raise fail("building.floor_names", f"expected a list of {n_floors} names")
    if not isinstance(bld["stairwells"], list):
        raise fail("building.stairwells", "expected a list")
    for i, w in enumerate(bld["stairwells"]):
        w = obj(w, f"building.stairwells[{i}]")
        for key in ("name", "rect", "interior_cells"):
            need(w, key, f"building.stairwells[{i}]")
        if not isinstance(w["rect"], list) or len(w["rect"]) != 4:
            raise fail(f"building.stairwells[{i}].rect", "expected [row0, col0, row1, col1]")

    frames = obj(need(data, "frames", ""), "frames")
    t_raw = need(frames, "t_s", "frames")
    t_s = _array(t_raw, np.float64, "frames.t_s", fail)
    if t_s.ndim != 1 or t_s.shape[0] < 1:
        raise fail("frames.t_s", f"expected a non-empty list of times, got shape {t_s.shape}")
    n_frames = t_s.shape[0]
    if np.any(np.diff(t_s) <= 0):
        raise fail("frames.t_s", "times must increase")
    n_robots = integer(meta["n_robots"], "meta.n_robots", 0)
    population = integer(meta["population"], "meta.population", 0)
    groups = {}
    for group, fields, width in (("people", PEOPLE_FIELDS, population), ("robots", ROBOT_FIELDS, n_robots)):
        g = obj(need(frames, group, "frames"), f"frames.{group}")
        out = {}
        for key, dtype in fields.items():
            where = f"frames.{group}.{key}"
            raw = need(g, key, f"frames.{group}")
            if not isinstance(raw, list):
                raise fail(where, "expected a list of frames")
            if len(raw) != n_frames:
                raise fail(where, f"expected {n_frames} frames (the length of frames.t_s), got {len(raw)}")
            for k, row in enumerate(raw):
                if not isinstance(row, list) or len(row) != width:
                    got = len(row) if isinstance(row, list) else type(row).__name__
                    raise fail(f"{where}[{k}]", f"expected {width} values, got {got}")
            arr = _array(raw, np.float64, where, fail).reshape(n_frames, width)
            if not np.all(np.isfinite(arr)):
                raise fail(where, "values must be finite numbers")
            if dtype != np.float64 and np.any(arr != np.round(arr)):
                raise fail(where, "expected integers")
            out[key] = arr.astype(dtype)
        groups[group] = out
    people = groups["people"]
    if np.any((people["floor"] < 0) | (people["floor"] >= n_floors)):
        raise fail("frames.people.floor", f"floors must lie in 0..{n_floors - 1}")
    if np.any((people["status"] < 0) | (people["status"] > max(PersonStatus))):
        raise fail("frames.people.status", "unknown PersonStatus value")

    fire_raw = need(data, "fire", "")
    if not isinstance(fire_raw, list):
        raise fail("fire", "expected a list of [t_s, floor, row, col]")
    fire = []
    for i, e in enumerate(fire_raw):
        where = f"fire[{i}]"
        if not isinstance(e, list) or len(e) != 4:
            raise fail(where, "expected [t_s, floor, row, col]")
        t = number(e[0], where + "[0]")
        f = integer(e[1], where + "[1]")
        r = integer(e[2], where + "[2]")
        c = integer(e[3], where + "[3]")
        if not (0 <= f < n_floors and 0 <= r < rows and 0 <= c < cols):
            raise fail(where, f"cell (floor {f}, row {r}, col {c}) outside the building")
        fire.append([t, f, r, c])

    events_raw = need(data, "events", "")
    if not isinstance(events_raw, list):
        raise fail("events", "expected a list of [t_s, kind, person, robot]")
    events = []
    for i, e in enumerate(events_raw):
        where = f"events[{i}]"
        if not isinstance(e, list) or len(e) != 4:
            raise fail(where, "expected [t_s, kind, person, robot]")
        if e[1] not in EVENT_KINDS:
            raise fail(where + "[1]", f"unknown event kind {e[1]!r}")
        events.append(
            [number(e[0], where + "[0]"), e[1], integer(e[2], where + "[2]"), integer(e[3], where + "[3]")]
        )

    result = obj(need(data, "result", ""), "result")
    return Trace(
        meta=dict(meta),
        building=dict(bld),
        t_s=t_s,
        people=people,
        robots=groups["robots"],
        fire=fire,
        events=events,
        result=dict(result),
    )


def _array(raw: Any, dtype, where: str, fail) -> np.ndarray:
    try:
        return np.asarray(raw, dtype=dtype)
    except (TypeError, ValueError):
        raise fail(where, "expected (nested) lists of numbers of equal length") from None


# --------------------------------------------------------------------------------------------------
# files


def _is_gz(path: Path) -> bool:
    return path.name.endswith(".json.gz") or path.suffix == ".gz"


def save_trace(trace: Trace, path: str | Path) -> Path:
    """Write ``trace`` to ``path`` (``.json`` or ``.json.gz``) atomically; returns the path."""
    path = Path(path)
    if not (path.name.endswith(".json") or path.name.endswith(".json.gz")):
        raise ValueError(f"trace file '{path}': expected a name ending in .json or .json.gz")
    text = json.dumps(trace.to_dict(), allow_nan=False, separators=(",", ":"))
    data = text.encode("utf-8")
    if _is_gz(path):
        data = gzip.compress(data, compresslevel=6, mtime=0)
    write_bytes_atomic(path, data)
    return path


def load_trace(path: str | Path) -> Trace:
    """Read and validate a trace file (JSON or gzip'ed JSON); raises ``TraceError`` naming the file."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise TraceError(f"{path}: cannot read trace file ({exc.strerror or exc})") from None
    if raw[:2] == b"\x1f\x8b":
        try:
            raw = gzip.decompress(raw)
        except (OSError, EOFError) as exc:
            raise TraceError(f"{path}: corrupt gzip data ({exc})") from None
    try:
        data = json.loads(raw.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise TraceError(f"{path}: not UTF-8 text ({exc})") from None
    except json.JSONDecodeError as exc:
        raise TraceError(f"{path}: not valid JSON (line {exc.lineno}, col {exc.colno}: {exc.msg})") from None
    return _from_dict(data, str(path))


__all__ = [
    "EVENT_KINDS",
    "FORMAT_NAME",
    "FORMAT_VERSION",
    "PEOPLE_FIELDS",
    "ROBOT_FIELDS",
    "Trace",
    "TraceError",
    "TraceRecorder",
    "building_dict",
    "load_trace",
    "save_trace",
]
