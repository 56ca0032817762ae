"""A self-contained HTML replay of a recorded episode, and a local web server for it.

``write_replay_html(trace, path)`` writes ONE file: the viewer (``viewer.html``: inline CSS and vanilla
JavaScript drawing on a ``<canvas>``) with the trace embedded as JSON in a
``<script type="application/json">`` tag. It needs no network: open it straight from disk.
``serve(...)`` serves such a page from ``http.server`` on 127.0.0.1 in a background thread.
"""

from __future__ import annotations

import gzip
import json
import os
import threading
from collections.abc import Mapping
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources
from pathlib import Path
from typing import Any

from firescape._atomic import write_bytes_atomic

TRACE_FORMAT = "firescape-trace"
TRACE_VERSION = 1
PLACEHOLDER = "__FIRESCAPE_TRACE_JSON__"
_GZIP_MAGIC = b"\x1f\x8b"


class ReplayError(ValueError):
    """A trace or replay file that cannot be shown; the message names the file where there is one."""


def trace_as_dict(trace: Any) -> dict[str, Any]:
    """A trace as its JSON dict, checked: a dict or anything with ``to_dict()`` (a recorder ``Trace``)."""
    data = trace.to_dict() if hasattr(trace, "to_dict") else trace
    if not isinstance(data, Mapping):
        raise ReplayError(f"expected a firescape trace, got {type(trace).__name__}")
    if data.get("format") != TRACE_FORMAT:
        raise ReplayError(f"not a firescape trace (format is {data.get('format')!r})")
    if data.get("version") != TRACE_VERSION:
        raise ReplayError(f"unsupported firescape trace version {data.get('version')!r}")
    for key in ("building", "frames"):
        if not isinstance(data.get(key), Mapping):
            raise ReplayError(f"firescape trace lacks its {key!r} section")
    return dict(data)


def read_trace_file(path: str | os.PathLike[str]) -> dict[str, Any]:
    """Read a trace file (``.json`` or gzip-compressed ``.json.gz``) as its dict."""
    path = Path(path)
    try:
        raw = path.read_bytes()
        if raw[:2] == _GZIP_MAGIC:
            raw = gzip.decompress(raw)
        data = json.loads(raw.decode("utf-8"))
    except (OSError, EOFError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ReplayError(f"{path}: cannot read a trace: {exc}") from None
    try:
        return trace_as_dict(data)
    except ReplayError as exc:
        raise ReplayError(f"{path}: {exc}") from None


def _template() -> str:
    return resources.files("firescape.viz").joinpath("viewer.html").read_text(encoding="utf-8")


def _script_safe_json(data: Mapping[str, Any]) -> str:
    """JSON that cannot end its ``<script>`` element early: ``<``, ``>`` and ``&`` as ``\\u`` escapes."""
    text = json.dumps(data, separators=(",", ":"), allow_nan=False, ensure_ascii=False)
    return (
        text.replace("<", "\\u003c")
        .replace(">", "\\u003e")
        .replace("&", "\\u0026")
        .replace("\u2028", "\\u2028")
        .replace("\u2029", "\\u2029")
    )


def replay_html(trace: Any) -> str:
    """The replay page for ``trace`` (a trace dict or ``Trace``) as one HTML string."""
    data = trace_as_dict(trace)
    template = _template()
    if template.count(PLACEHOLDER) != 1:
        raise RuntimeError("viewer.html must hold exactly one trace placeholder")
    try:
        payload = _script_safe_json(data)
    except ValueError as exc:  # NaN or infinity: not JSON
        raise ReplayError(f"trace is not valid JSON: {exc}") from None
    return template.replace(PLACEHOLDER, payload)


def _write_atomic(path: Path, data: bytes) -> None:
    write_bytes_atomic(path, data)


def write_replay_html(trace_dict: Any, path: str | os.PathLike[str]) -> Path:
    """Write the self-contained replay page for a trace (dict or ``Trace``) to ``path``, atomically."""
    path = Path(path)
    _write_atomic(path, replay_html(trace_dict).encode("utf-8"))
    return path


def _page_for(source: Any) -> bytes:
    if isinstance(source, (str, os.PathLike)):
        path = Path(source)
        if not path.is_file():
            raise ReplayError(f"{path}: no such file")
        if path.suffix.lower() in (".html", ".htm"):
            try:
                return path.read_bytes()
            except OSError as exc:
                raise ReplayError(f"{path}: {exc.strerror or exc}") from None
        return replay_html(read_trace_file(path)).encode("utf-8")
    return replay_html(source).encode("utf-8")


class ReplayServer:
    """A running local server for one replay page; ``url`` is its address. Use ``close()`` or ``with``."""

    def __init__(self, page: bytes, host: str, port: int) -> None:
        class Handler(BaseHTTPRequestHandler):
            def do_GET(self) -> None:  # noqa: N802 (http.server's name)
                self._respond(send_body=True)

            def do_HEAD(self) -> None:  # noqa: N802
                self._respond(send_body=False)

            def _respond(self, send_body: bool) -> None:
                route = self.path.split("?", 1)[0].split("#", 1)[0]
                if route == "/favicon.ico":  # browsers ask for one; there is none
                    self.send_response(HTTPStatus.NO_CONTENT)
                    self.end_headers()
                    return
                if route not in ("/", "/index.html", "/replay.html"):
                    self.send_error(HTTPStatus.NOT_FOUND)
                    return
                self.send_response(HTTPStatus.OK)
                self.send_header("Content-Type", "text/html; charset=utf-8")
                self.send_header("Content-Length", str(len(page)))
                self.send_header("Cache-Control", "no-store")
                self.end_headers()
                if send_body:
                    self.wfile.write(page)

            def log_message(self, format: str, *args: Any) -> None:  # quiet
                pass

        self._httpd = ThreadingHTTPServer((host, port), Handler)
        self._httpd.daemon_threads = True
        bound_host, bound_port = self._httpd.server_address[:2]
        self.host, self.port = str(bound_host), int(bound_port)
        self.url = f"http://{self.host}:{self.port}/"
        self._thread = threading.Thread(
            target=self._httpd.serve_forever, name="firescape-replay", daemon=True
        )
        self._thread.start()

    def wait(self) -> None:
        """Block until the server is closed (or Ctrl-C, which propagates as ``KeyboardInterrupt``)."""
        while self._thread.is_alive():
            self._thread.join(0.5)

    def close(self) -> None:
        self._httpd.shutdown()
        self._httpd.server_close()
        self._thread.join()

    def __enter__(self) -> ReplayServer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __str__(self) -> str:
        return self.url


def serve(
    path_or_trace: Any, host: str = "127.0.0.1", port: int = 0, *, announce: bool = False
) -> ReplayServer:
    """Serve a replay on ``http://host:port/`` from a background thread and return the server.

    ``path_or_trace`` is a replay ``.html`` file, a trace file (``.json`` / ``.json.gz``), a trace dict
    or a ``Trace``. ``port=0`` picks a free port; the address is ``server.url`` (printed when
    ``announce``). Binds to 127.0.0.1 by default, so the page is reachable from this machine only.
    """
    server = ReplayServer(_page_for(path_or_trace), host, port)
    if announce:
        print(f"serving the replay at {server.url}", flush=True)
    return server
