"""``write_replay_html`` writes one self-contained page; ``serve`` serves it on 127.0.0.1 only."""

from __future__ import annotations

import gzip
import json
import re
import urllib.error
import urllib.request
from pathlib import Path

import pytest

from firescape.viz.replay import ReplayError, read_trace_file, replay_html, serve, write_replay_html


def embedded_trace(html: str) -> dict:
    match = re.search(r'<script type="application/json" id="trace-data">(.*?)</script>', html, re.DOTALL)
    assert match, 'the trace must be embedded in a <script type="application/json"> tag'
    return json.loads(match.group(1))


def test_the_page_embeds_the_trace_exactly(trace, tmp_path):
    out = write_replay_html(trace, tmp_path / "replay.html")
    html = out.read_text(encoding="utf-8")
    assert embedded_trace(html) == trace
    assert "__FIRESCAPE_TRACE_JSON__" not in html


def test_markup_in_the_trace_cannot_close_the_script_tag(trace, tmp_path):
    html = replay_html(trace)
    # the building's name holds "</script><b>": only the viewer's own two scripts may end
    assert html.count("</script>") == 2
    assert "<b>house</b>" not in html
    assert embedded_trace(html)["building"]["name"] == "Test </script><b>house</b>"


def test_the_page_is_self_contained(trace):
    html = replay_html(trace)
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", html, re.IGNORECASE)
    assert "http://" not in html and "https://" not in html
    assert not re.search(r"<script[^>]+src=", html) and "<link" not in html
    assert "@import" not in html
    for element_id in (
        "canvas",
        "play",
        "scrub",
        "time",
        "inside",
        "evacuated",
        "smoke",
        "fire",
        "cones",
        "speed",
    ):
        assert f'id="{element_id}"' in html


def test_writing_is_atomic_and_replaces_an_existing_file(trace, tmp_path):
    out = tmp_path / "sub" / "replay.html"
    write_replay_html(trace, out)
    trace["meta"]["seed"] = 99
    write_replay_html(trace, out)
    assert embedded_trace(out.read_text(encoding="utf-8"))["meta"]["seed"] == 99
    assert [p.name for p in out.parent.iterdir()] == ["replay.html"]


def test_a_failed_write_leaves_the_old_file_and_no_temporary(trace, tmp_path):
    out = tmp_path / "replay.html"
    write_replay_html(trace, out)
    before = out.read_bytes()
    trace["frames"]["t_s"][0] = float("nan")  # not JSON
    with pytest.raises(ReplayError):
        write_replay_html(trace, out)
    assert out.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["replay.html"]


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda t: t.update(format="something-else"), "not a firescape trace"),
        (lambda t: t.update(version=2), "version"),
        (lambda t: t.pop("frames"), "frames"),
    ],
)
def test_a_bad_trace_is_refused(trace, change, message):
    change(trace)
    with pytest.raises(ReplayError, match=message):
        replay_html(trace)


def test_objects_with_to_dict_are_accepted(trace):
    class FakeTrace:
        def to_dict(self):
            return trace

    assert embedded_trace(replay_html(FakeTrace())) == trace


def test_trace_files_are_read_plain_or_gzipped(trace, tmp_path):
    plain, packed = tmp_path / "t.json", tmp_path / "t.json.gz"
    plain.write_text(json.dumps(trace), encoding="utf-8")
    packed.write_bytes(gzip.compress(json.dumps(trace).encode()))
    assert read_trace_file(plain) == trace == read_trace_file(packed)
    (tmp_path / "bad.json").write_text("{not json", encoding="utf-8")
    with pytest.raises(ReplayError, match="bad.json"):
        read_trace_file(tmp_path / "bad.json")


def fetch(url: str) -> tuple[int, bytes]:
    try:
        with urllib.request.urlopen(url, timeout=10) as response:
            return response.status, response.read()
    except urllib.error.HTTPError as exc:
        return exc.code, b""


@pytest.mark.parametrize("kind", ["dict", "html", "trace-file"])
def test_serve_serves_the_page_on_loopback(trace, tmp_path, kind):
    html_path = write_replay_html(trace, tmp_path / "replay.html")
    trace_path = tmp_path / "trace.json.gz"
    trace_path.write_bytes(gzip.compress(json.dumps(trace).encode()))
    source = {"dict": trace, "html": html_path, "trace-file": str(trace_path)}[kind]
    with serve(source) as server:
        assert server.host == "127.0.0.1" and server.port > 0
        assert server.url == f"http://127.0.0.1:{server.port}/"
        status, body = fetch(server.url)
        assert status == 200
        assert embedded_trace(body.decode("utf-8")) == trace
        assert fetch(server.url + "nothing-here")[0] == 404
    with pytest.raises(OSError):
        urllib.request.urlopen(server.url, timeout=2)


def test_serve_refuses_a_missing_file(tmp_path):
    with pytest.raises(ReplayError, match="no such file"):
        serve(tmp_path / "missing.html")


def test_serve_can_announce_its_address(trace, capsys):
    with serve(trace, announce=True) as server:
        assert server.url in capsys.readouterr().out


def test_the_viewer_template_ships_with_the_package():
    from importlib import resources

    assert resources.files("firescape.viz").joinpath("viewer.html").is_file()
    assert Path(resources.files("firescape.viz").joinpath("viewer.html")).suffix == ".html"
