"""Draw a trace's frames as pictures and write them as an animated GIF or an MP4 video.

Everything here reads the ``Trace`` only, never a ``Simulation``, so a saved trace file replays
anywhere. Picture layout (``px`` pixels per cell):

* a header bar: the episode's progress (time / time limit, grey), head counts as one stacked bar
  over the population (green evacuated, blue inside, grey smoke deaths, red fire deaths), and a
  frame-number strip (binary, right end) so that no two frames are identical;
* the floors side by side, floor 1 at the left, two cells apart: walls dark, room floor light,
  the robots' main area tinted blue, doors brown, stair-up doors light blue, stair-down doors
  dark blue, exits green, burning cells orange-red;
* people walking (status active) as small squares: explorers amber, followers cyan, both darker
  as health falls; the dead as small dark squares where they fell; a thin line from each follower
  to its leader (a person or the robot) on the same floor;
* robots as larger squares coloured by command (exit green, downstairs blue, upstairs magenta)
  with a black outline, their target as a hollow square; a destroyed robot as a dark square.

Needs Pillow for GIF and imageio + imageio-ffmpeg for MP4 (``pip install firescape[viz]``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from firescape.building.model import CellType
from firescape.sim.recorder import Trace
from firescape.sim.state import Command, PersonMode, PersonStatus

GAP_CELLS = 2
PALETTE = {
    CellType.WALL: (45, 45, 50),
    CellType.FLOOR: (236, 234, 226),
    CellType.DOOR: (150, 105, 55),
    CellType.STAIR_UP: (110, 175, 235),
    CellType.STAIR_DOWN: (35, 80, 190),
    CellType.EXIT: (40, 185, 80),
}
MAIN_AREA = (205, 218, 240)
FIRE = (240, 85, 20)
BACKGROUND = (255, 255, 255)
HEADER_BG = (30, 30, 36)
EXPLORER = np.array((255, 176, 0), dtype=float)
FOLLOWER = np.array((0, 205, 230), dtype=float)
DEAD = (70, 20, 20)
LEADER_LINE = (90, 90, 110)
COMMAND_COLOURS = {
    Command.EXIT: (20, 160, 60),
    Command.DOWNSTAIRS: (30, 70, 220),
    Command.UPSTAIRS: (200, 40, 200),
}
DESTROYED = (25, 25, 25)
COUNTER_COLOURS = {
    "evacuated": (40, 185, 80),
    "inside": (60, 120, 230),
    "smoke_deaths": (150, 150, 150),
    "fire_deaths": (230, 50, 30),
}
_FRAME_BITS = 16


def frame_size(trace: Trace, px: int = 6) -> tuple[int, int]:
    """(height, width) in pixels of ``trace_frame(trace, k, px)``."""
    width = (trace.n_floors * trace.cols + (trace.n_floors - 1) * GAP_CELLS) * px
    return _header_height(px) + trace.rows * px, width


def _header_height(px: int) -> int:
    return max(6, 3 * px)


def _base_image(trace: Trace, px: int) -> np.ndarray:
    """The static part (floors without fire) at one pixel per cell, cached on the trace."""
    key = "viz_base"
    if key not in trace._cache:
        cells, main = trace.cells()
        lut = np.zeros((max(int(t) for t in CellType) + 1, 3), dtype=np.uint8)
        for t, colour in PALETTE.items():
            lut[int(t)] = colour
        nf, rows, cols = cells.shape
        width = nf * cols + (nf - 1) * GAP_CELLS
        img = np.full((rows, width, 3), BACKGROUND, dtype=np.uint8)
        for f in range(nf):
            tile = lut[cells[f].astype(np.int64)]
            tile[main[f] & (cells[f] == CellType.FLOOR)] = MAIN_AREA
            img[:, f * (cols + GAP_CELLS) : f * (cols + GAP_CELLS) + cols] = tile
        trace._cache[key] = img
    return trace._cache[key]


def trace_frame(trace: Trace, k: int, px: int = 6) -> np.ndarray:
    """Frame ``k`` of ``trace`` as an H x W x 3 uint8 picture (see the module docstring)."""
    if isinstance(px, bool) or not isinstance(px, (int, np.integer)) or px < 1:
        raise ValueError(f"px must be a positive integer, got {px!r}")
    k = trace._frame(k)
    nf, cols = trace.n_floors, trace.cols
    cs = float(trace.building["cell_size_m"])
    t = float(trace.t_s[k])
    cells_img = _base_image(trace, px).copy()
    burning = trace.burning_at(t)
    for f in range(nf):
        c0 = f * (cols + GAP_CELLS)
        view = cells_img[:, c0 : c0 + cols]
        view[burning[f]] = FIRE
    body = np.repeat(np.repeat(cells_img, px, axis=0), px, axis=1)
    hh = _header_height(px)
    img = np.empty((hh + body.shape[0], body.shape[1], 3), dtype=np.uint8)
    img[hh:] = body
    _draw_header(img, trace, k, hh)
    height, width = img.shape[:2]

    def centre(f: int, x: float, y: float) -> tuple[int, int]:
        return int(hh + y / cs * px), int((f * (cols + GAP_CELLS) + x / cs) * px)

    def square(cy: int, cx: int, radius: int, colour) -> None:
        y0, y1 = max(hh, cy - radius), min(height, cy + radius + 1)
        x0, x1 = max(0, cx - radius), min(width, cx + radius + 1)
        if y0 < y1 and x0 < x1:
            img[y0:y1, x0:x1] = colour

    def hollow(cy: int, cx: int, radius: int, colour) -> None:
        for y0, y1, x0, x1 in (
            (cy - radius, cy - radius, cx - radius, cx + radius),
            (cy + radius, cy + radius, cx - radius, cx + radius),
            (cy - radius, cy + radius, cx - radius, cx - radius),
            (cy - radius, cy + radius, cx + radius, cx + radius),
        ):
            ya, yb = max(hh, y0), min(height, y1 + 1)
            xa, xb = max(0, x0), min(width, x1 + 1)
            if ya < yb and xa < xb:
                img[ya:yb, xa:xb] = colour

    def line(a: tuple[int, int], b: tuple[int, int], colour) -> None:
        n = max(abs(a[0] - b[0]), abs(a[1] - b[1])) + 1
        ys = np.clip(np.rint(np.linspace(a[0], b[0], n)).astype(int), hh, height - 1)
        xs = np.clip(np.rint(np.linspace(a[1], b[1], n)).astype(int), 0, width - 1)
        img[ys, xs] = colour

    p = trace.people
    x, y, floor, status = p["x"][k], p["y"][k], p["floor"][k], p["status"][k]
    mode, leader, health = p["mode"][k], p["leader"][k], p["health"][k]
    r = trace.robots
    rx, ry, alive, command = r["x"][k], r["y"][k], r["alive"][k], r["command"][k]
    ever_alive = r["alive"].any(axis=0)
    active = status == PersonStatus.ACTIVE

    # leader lines first, under everything
    for i in np.nonzero(active & (mode == PersonMode.FOLLOWER))[0]:
        j = int(leader[i])
        f = int(floor[i])
        if j >= 0:
            if j >= trace.n_people or not active[j] or floor[j] != f:
                continue
            line(centre(f, x[i], y[i]), centre(f, x[j], y[j]), LEADER_LINE)
        elif j <= -2:
            rb = -2 - j
            if rb < trace.n_robots and alive[rb] and rb == f:
                line(centre(f, x[i], y[i]), centre(f, rx[rb], ry[rb]), LEADER_LINE)

    # robot targets (hollow), under people and robots
    rr = max(2, px // 2 + 1)
    for rb in np.nonzero(alive)[0]:
        colour = COMMAND_COLOURS.get(Command(int(command[rb])), (0, 0, 0))
        hollow(*centre(int(rb), r["target_x"][k, rb], r["target_y"][k, rb]), rr, colour)

    # people
    pr = max(1, px // 3)
    initial = float(trace.meta.get("initial_health") or 100.0)
    dead = (status == PersonStatus.DEAD_SMOKE) | (status == PersonStatus.DEAD_FIRE)
    for i in np.nonzero(dead)[0]:
        square(*centre(int(floor[i]), x[i], y[i]), max(0, pr - 1), DEAD)
    for i in np.nonzero(active)[0]:
        h = min(1.0, max(0.0, float(health[i]) / initial))
        base = FOLLOWER if mode[i] == PersonMode.FOLLOWER else EXPLORER
        colour = tuple(int(v) for v in base * (0.3 + 0.7 * h))
        square(*centre(int(floor[i]), x[i], y[i]), pr, colour)

    # robots
    for rb in range(trace.n_robots):
        if rb >= nf:
            break
        cy, cx = centre(rb, rx[rb], ry[rb])
        if alive[rb]:
            square(cy, cx, rr + 1, (0, 0, 0))
            square(cy, cx, rr, COMMAND_COLOURS.get(Command(int(command[rb])), (0, 0, 0)))
        elif ever_alive[rb]:
            square(cy, cx, rr, DESTROYED)
    return img


def _draw_header(img: np.ndarray, trace: Trace, k: int, hh: int) -> None:
    width = img.shape[1]
    img[:hh] = HEADER_BG
    third = max(1, hh // 3)
    # progress through the episode's time limit
    limit = float(trace.meta.get("max_duration_s") or trace.t_s[-1] or 1.0)
    frac = min(1.0, float(trace.t_s[k]) / limit) if limit > 0 else 1.0
    bits_w = _FRAME_BITS * max(1, third)
    bar_w = max(1, width - bits_w - 2)
    img[1:third, : int(round(frac * bar_w))] = (170, 170, 170)
    # head counts as one stacked bar over the population
    counts = trace.counters_at(k)
    total = max(1, trace.n_people)
    x0 = 0
    y0, y1 = third + 1, hh - 1
    for key in ("evacuated", "inside", "smoke_deaths", "fire_deaths"):
        w = int(round(counts[key] / total * bar_w))
        img[y0:y1, x0 : x0 + w] = COUNTER_COLOURS[key]
        x0 += w
    # frame number in binary, most significant bit first
    bw = max(1, third)
    for b in range(_FRAME_BITS):
        on = (k >> (_FRAME_BITS - 1 - b)) & 1
        xs = width - bits_w + b * bw
        img[1:third, xs : xs + bw] = (200, 200, 90) if on else (60, 60, 66)


def _even(frame: np.ndarray) -> np.ndarray:
    h, w = frame.shape[:2]
    ph, pw = h % 2, w % 2
    if not (ph or pw):
        return frame
    return np.pad(frame, ((0, ph), (0, pw), (0, 0)), mode="edge")


def _indices(trace: Trace, every: int) -> range:
    if isinstance(every, bool) or not isinstance(every, (int, np.integer)) or every < 1:
        raise ValueError(f"every must be a positive integer, got {every!r}")
    return range(0, trace.n_frames, int(every))


def write_gif(trace: Trace, path: str | Path, fps: float = 10, every: int = 1, px: int = 6) -> Path:
    """An animated GIF of every ``every``-th frame at ``fps`` frames per second (needs Pillow)."""
    try:
        from PIL import Image
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("write_gif needs Pillow: pip install 'firescape[viz]'") from exc
    if not fps > 0:
        raise ValueError(f"fps must be > 0, got {fps}")
    path = Path(path)
    images = [Image.fromarray(trace_frame(trace, k, px)) for k in _indices(trace, every)]
    duration = max(10, int(round(1000.0 / fps)))
    path.parent.mkdir(parents=True, exist_ok=True)
    images[0].save(
        path, format="GIF", save_all=True, append_images=images[1:], duration=duration, loop=0, optimize=False
    )
    return path


def write_mp4(trace: Trace, path: str | Path, fps: float = 10, every: int = 1, px: int = 6) -> Path:
    """An H.264 MP4 video of the frames (needs imageio and imageio-ffmpeg); sizes padded to even."""
    try:
        import imageio.v2 as imageio
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("write_mp4 needs imageio and imageio-ffmpeg: pip install 'firescape[viz]'") from exc
    if not fps > 0:
        raise ValueError(f"fps must be > 0, got {fps}")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    writer = imageio.get_writer(
        str(path),
        format="FFMPEG",
        mode="I",
        fps=fps,
        codec="libx264",
        pixelformat="yuv420p",
        macro_block_size=1,
        quality=8,
    )
    try:
        for k in _indices(trace, every):
            writer.append_data(_even(trace_frame(trace, k, px)))
    finally:
        writer.close()
    return path


__all__ = ["frame_size", "trace_frame", "write_gif", "write_mp4"]
