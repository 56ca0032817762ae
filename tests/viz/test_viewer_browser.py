"""The replay page in headless Chromium: it loads cleanly, draws, seeks, plays and toggles view cones."""

from __future__ import annotations

import base64
import shutil
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from firescape.viz.replay import serve, write_replay_html

CHROMIUM = Path("/usr/bin/chromium")
ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
SCREENSHOT_NOTE = Path("/tmp/viewer_mid.png")

# each test is skipped on its own, so that the count of skipped tests shows what was not run
pytestmark = pytest.mark.skipif(
    not CHROMIUM.exists(),
    reason=f"{CHROMIUM} is missing: the viewer's browser tests need Debian's chromium "
    "(apt-get install chromium; .ci/run installs it)",
)


@pytest.fixture(scope="module")
def browser_context(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Any]:
    from playwright.sync_api import sync_playwright

    profile = tmp_path_factory.mktemp("chromium-profile")
    with sync_playwright() as pw:
        context = pw.chromium.launch_persistent_context(
            str(profile),
            executable_path=str(CHROMIUM),
            args=ARGS,
            headless=True,
            viewport={"width": 1600, "height": 900},
        )
        try:
            yield context
        finally:
            context.close()


class Viewer:
    """A loaded replay page, with the console errors it reported."""

    def __init__(self, context: Any, url: str) -> None:
        self.errors: list[str] = []
        self.page = context.new_page()
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.on("requestfailed", lambda r: self.errors.append(f"request failed: {r.url}"))
        self.page.goto(url, wait_until="load")
        self.page.wait_for_function("window.firescapeViewer !== undefined")

    def seek(self, k: int) -> int:
        return self.page.evaluate("k => window.firescapeViewer.seek(k)", k)

    def frame(self) -> int:
        return self.page.evaluate("window.firescapeViewer.frame()")

    def playing(self) -> bool:
        return self.page.evaluate("window.firescapeViewer.playing()")

    def counters(self) -> dict[str, int]:
        names = ("inside", "evacuated", "smoke", "fire")
        return {name: int(self.page.text_content(f"#{name}")) for name in names}

    def canvas_png(self) -> bytes:
        url = self.page.evaluate("document.getElementById('canvas').toDataURL('image/png')")
        return base64.b64decode(url.split(",", 1)[1])

    def canvas_stats(self) -> dict[str, int]:
        """Pixel statistics of the canvas: how many pixels are not white, and how many distinct colours."""
        return self.page.evaluate("""() => {
            const c = document.getElementById('canvas');
            const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
            let nonWhite = 0; const colours = new Set();
            for (let i = 0; i < d.length; i += 4) {
                if (d[i] < 250 || d[i + 1] < 250 || d[i + 2] < 250) nonWhite++;
                if (colours.size < 5000) colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
            }
            return {nonWhite, colours: colours.size, width: c.width, height: c.height};
        }""")

    def close(self) -> None:
        self.page.close()


@pytest.fixture
def replay_file(trace, tmp_path) -> Path:
    return write_replay_html(trace, tmp_path / "replay.html")


@pytest.fixture
def viewer(browser_context, replay_file) -> Iterator[Viewer]:
    v = Viewer(browser_context, replay_file.as_uri())
    yield v
    v.close()


def test_the_file_url_opens_without_console_errors_and_draws(viewer):
    assert viewer.page.url.startswith("file://")
    stats = viewer.canvas_stats()
    assert stats["width"] > 100 and stats["height"] > 50
    assert stats["nonWhite"] > 0.2 * stats["width"] * stats["height"]  # walls and floors are drawn
    assert stats["colours"] >= 6  # walls, rooms, corridors, doors, exits, stairs, fire, people...
    assert viewer.errors == []


def test_the_page_shows_the_floor_names_and_the_first_frame(viewer, trace, expected_counts):
    assert viewer.frame() == 0 and not viewer.playing()
    assert viewer.counters() == expected_counts(trace, 0)
    assert viewer.page.text_content("#time").startswith("t = 0.0 s")
    assert "Test </script><b>house</b>" in viewer.page.text_content("#meta")


def test_seeking_shows_the_counts_of_that_frame(viewer, trace, expected_counts):
    n = len(trace["frames"]["t_s"])
    seen = set()
    for k in [3, 5, 1, n - 1, 4, 0, 2]:
        assert viewer.seek(k) == k
        assert viewer.frame() == k
        counters = viewer.counters()
        assert counters == expected_counts(trace, k), f"frame {k}"
        seen.add(tuple(counters.values()))
        assert viewer.page.input_value("#scrub") == str(k)
        assert viewer.page.text_content("#time").startswith(f"t = {trace['frames']['t_s'][k]:.1f} s")
    assert len(seen) >= 4  # the fixture's frames differ, so a viewer stuck on one frame fails
    assert viewer.seek(10_000) == n - 1 and viewer.seek(-3) == 0


def test_the_scrub_bar_seeks(viewer, trace, expected_counts):
    viewer.page.fill("#scrub", "4")  # sets the value and fires input
    assert viewer.frame() == 4
    assert viewer.counters() == expected_counts(trace, 4)


def test_each_frame_is_drawn_differently(viewer):
    images = set()
    for k in range(4):
        viewer.seek(k)
        images.add(viewer.canvas_png())
    assert len(images) == 4


def test_play_advances_the_time_and_pause_stops_it(viewer, trace, expected_counts):
    # at 1x the fixture's 3 s take 3 s of wall time, so the pause lands well before the last frame even on a
    # busy machine (at 8x the whole trace played in 0.4 s and the click could restart it from the start)
    viewer.page.select_option("#speed", "1")
    before = viewer.page.text_content("#time")
    viewer.page.click("#play")
    assert viewer.playing()
    assert viewer.page.text_content("#play") == "Pause"
    viewer.page.wait_for_function("window.firescapeViewer.frame() >= 1", timeout=5000)
    assert viewer.page.text_content("#time") != before
    viewer.page.click("#play")
    assert not viewer.playing()
    stopped = viewer.frame()
    viewer.page.wait_for_timeout(400)
    assert viewer.frame() == stopped
    assert viewer.counters() == expected_counts(trace, stopped)


def test_play_stops_at_the_last_frame(viewer, trace):
    n = len(trace["frames"]["t_s"])
    viewer.page.select_option("#speed", "8")
    viewer.page.click("#play")
    viewer.page.wait_for_function("!window.firescapeViewer.playing()", timeout=5000)
    assert viewer.frame() == n - 1
    assert viewer.page.text_content("#play") == "Play"


def test_the_speed_selector_offers_half_to_eight_times(viewer):
    values = viewer.page.eval_on_selector_all("#speed option", "os => os.map(o => Number(o.value))")
    assert min(values) == 0.5 and max(values) == 8 and len(values) >= 4


def test_the_cones_checkbox_changes_the_canvas(viewer):
    viewer.seek(1)
    without = viewer.canvas_png()
    viewer.page.check("#cones")
    with_cones = viewer.canvas_png()
    assert with_cones != without
    viewer.page.uncheck("#cones")
    assert viewer.canvas_png() == without
    assert viewer.errors == []


def test_evacuated_and_dead_people_are_not_drawn(browser_context, trace, tmp_path):
    # two traces differing only in where a person already evacuated at frame 3 stands: same picture
    other = {**trace, "frames": {**trace["frames"], "people": {**trace["frames"]["people"]}}}
    other["frames"]["people"]["x"] = [row[:] for row in trace["frames"]["people"]["x"]]
    other["frames"]["people"]["x"][3][1] += 3.0
    pngs = []
    for i, t in enumerate([trace, other]):
        v = Viewer(browser_context, write_replay_html(t, tmp_path / f"r{i}.html").as_uri())
        v.seek(3)
        pngs.append(v.canvas_png())
        v.seek(0)
        v.close()
    assert pngs[0] == pngs[1]
    # while the same person is active (frame 1), moving them changes the picture
    moved = {**other, "frames": {**other["frames"], "people": {**other["frames"]["people"]}}}
    moved["frames"]["people"]["x"] = [row[:] for row in other["frames"]["people"]["x"]]
    moved["frames"]["people"]["x"][1][1] += 3.0
    frames = []
    for i, t in enumerate([trace, moved]):
        v = Viewer(browser_context, write_replay_html(t, tmp_path / f"m{i}.html").as_uri())
        v.seek(1)
        frames.append(v.canvas_png())
        v.close()
    assert frames[0] != frames[1]


def test_the_served_page_works_on_loopback(browser_context, trace, expected_counts):
    with serve(trace) as server:
        v = Viewer(browser_context, server.url)
        try:
            assert v.page.url.startswith("http://127.0.0.1:")
            assert v.canvas_stats()["nonWhite"] > 0
            v.seek(5)
            assert v.counters() == expected_counts(trace, 5)
            assert v.errors == []
        finally:
            v.close()


def test_a_screenshot_of_the_fixture_goes_to_the_tmp_dir(viewer, tmp_path):
    viewer.seek(2)
    viewer.page.check("#cones")
    shot = tmp_path / "viewer_fixture.png"
    viewer.page.screenshot(path=str(shot), full_page=True)
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def real_trace() -> dict[str, Any]:
    record = pytest.importorskip("firescape.viz.record", reason="firescape.viz.record is not available")
    from firescape.building import default_building

    trace = record.record_episode(default_building(), "greedy", "L3", 0, sample_every_ticks=5)
    return trace.to_dict() if hasattr(trace, "to_dict") else trace


def test_a_real_episode_replays_mid_episode(browser_context, real_trace, expected_counts, tmp_path):
    html = write_replay_html(real_trace, tmp_path / "real.html")
    v = Viewer(browser_context, html.as_uri())
    try:
        n = len(real_trace["frames"]["t_s"])
        assert v.frame() == 0 and v.counters() == expected_counts(real_trace, 0)
        for k in (n // 4, n // 2, n - 1):
            v.seek(k)
            assert v.counters() == expected_counts(real_trace, k)
        final = expected_counts(real_trace, n - 1)
        assert final["evacuated"] == real_trace["result"]["evacuated"]
        assert final["smoke"] == real_trace["result"]["smoke_deaths"]
        assert final["fire"] == real_trace["result"]["fire_deaths"]
        mid = n // 3
        v.seek(mid)
        v.page.check("#cones")
        shot = tmp_path / "viewer_mid.png"
        v.page.screenshot(path=str(shot), full_page=True)
        assert shot.stat().st_size > 10_000
        shutil.copyfile(shot, SCREENSHOT_NOTE)
        assert v.errors == []
    finally:
        v.close()
