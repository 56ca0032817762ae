"""Pictures, GIF and MP4 drawn from a trace."""

from __future__ import annotations

import numpy as np
import pytest

from firescape.building import generate_building
from firescape.sim.recorder import load_trace, save_trace
from firescape.viz.frames import frame_size, trace_frame, write_gif, write_mp4
from firescape.viz.record import record_episode


@pytest.fixture(scope="module")
def trace():
    b = generate_building(3, rows=20, cols=24, population_per_floor=5)
    return record_episode(b, "greedy", "random", 2, sample_every_ticks=20)


def test_frame_shape_and_type(trace):
    img = trace_frame(trace, 0, px=4)
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    assert img.shape[:2] == frame_size(trace, px=4)
    h, w = frame_size(trace, px=6)
    assert w == (3 * trace.cols + 2 * 2) * 6
    assert h > trace.rows * 6


def test_frames_differ_over_time(trace):
    a = trace_frame(trace, 0)
    b = trace_frame(trace, trace.n_frames // 2)
    c = trace_frame(trace, -1)
    assert not np.array_equal(a, b) and not np.array_equal(b, c)
    # the body (below the header) changes too, not only the header
    hh = a.shape[0] - trace.rows * 6
    assert not np.array_equal(a[hh:], b[hh:])


def test_fire_and_people_drawn(trace):
    from firescape.viz.frames import EXPLORER, FIRE, GAP_CELLS

    px = 6
    k = trace.n_frames // 2
    img = trace_frame(trace, k, px=px)
    hh = img.shape[0] - trace.rows * px
    burning = trace.burning_at(trace.t_s[k])
    assert burning.sum() > 0
    is_fire = np.all(img[hh:] == FIRE, axis=-1)
    # where the fire pixels are, in cells of the floor tiles
    expected = np.zeros_like(is_fire)
    for f in range(trace.n_floors):
        c0 = f * (trace.cols + GAP_CELLS) * px
        expected[:, c0 : c0 + trace.cols * px] = np.repeat(np.repeat(burning[f], px, 0), px, 1)
    assert not np.any(is_fire & ~expected)  # no fire colour outside burning cells
    assert is_fire.sum() >= 0.8 * expected.sum()  # most of the burning cells show it
    # frame 0: everybody walks at full health as an explorer
    img0 = trace_frame(trace, 0, px=px)
    assert np.all(img0 == EXPLORER.astype(np.uint8), axis=-1).sum() > 0


def test_frame_depends_on_trace_only(trace, tmp_path):
    back = load_trace(save_trace(trace, tmp_path / "t.json.gz"))
    k = trace.n_frames // 3
    assert np.array_equal(trace_frame(trace, k), trace_frame(back, k))


def test_bad_arguments(trace):
    with pytest.raises(IndexError):
        trace_frame(trace, trace.n_frames)
    with pytest.raises(ValueError):
        trace_frame(trace, 0, px=0)


def test_gif(trace, tmp_path):
    from PIL import Image

    path = write_gif(trace, tmp_path / "ep.gif", fps=10, every=2, px=3)
    n = len(range(0, trace.n_frames, 2))
    with Image.open(path) as im:
        assert im.n_frames == n
        assert im.size == frame_size(trace, px=3)[::-1]
        assert im.info.get("duration") == 100


def test_mp4(trace, tmp_path):
    imageio = pytest.importorskip("imageio.v2")
    pytest.importorskip("imageio_ffmpeg")
    path = write_mp4(trace, tmp_path / "ep.mp4", fps=10, px=3)  # odd sizes get padded
    assert path.stat().st_size > 0
    reader = imageio.get_reader(str(path), format="FFMPEG")
    try:
        frames = [f for f in reader]
    finally:
        reader.close()
    assert len(frames) == trace.n_frames
    h, w = frame_size(trace, px=3)
    assert frames[0].shape[:2] == (h + h % 2, w + w % 2)
    assert not np.array_equal(frames[0], frames[-1])
