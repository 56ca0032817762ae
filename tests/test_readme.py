"""The README stays true: its set-up commands, CI running the same test command, its decisions table."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import pytest

from firescape.sim.config import SimConfig

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"


def readme() -> str:
    return README.read_text(encoding="utf-8")


def setup_commands() -> list[str]:
    match = re.match(r"```sh\n(.*?)\n```\n", readme(), flags=re.DOTALL)
    assert match, "README.md must start with a fenced block of set-up commands"
    return match.group(1).splitlines()


def test_the_readme_starts_with_the_main_job_and_the_test_command():
    assert setup_commands() == [
        "python3 -m venv .venv && .venv/bin/pip install -c constraints.txt -e . && .venv/bin/firescape run "
        "--strategy none greedy --level L1 L2 L3 L4 L5 --episodes 20",
        "python3 -m venv .venv && .venv/bin/pip install -c constraints.txt -e '.[test]' && "
        ".venv/bin/python -m pytest",
    ]


def test_ci_runs_exactly_the_readme_test_command():
    script = ROOT / ".ci" / "run"
    text = script.read_text(encoding="utf-8")
    assert script.stat().st_mode & 0o111, ".ci/run must be executable"
    assert text.startswith("#!/usr/bin/env bash\n")
    assert "set -euo pipefail" in text
    commands = [line for line in text.splitlines() if line and not line.startswith("#")]
    assert commands[-1] == setup_commands()[1]


def decisions_table() -> dict[str, str]:
    section = readme().split("## Decisions (ours)", 1)[1]
    return dict(re.findall(r"^\| `(\w+)` \| ([^|]+?) \|", section, flags=re.MULTILINE))


@pytest.mark.parametrize("field", dataclasses.fields(SimConfig), ids=lambda f: f.name)
def test_the_decisions_table_lists_every_config_default(field):
    table = decisions_table()
    assert field.name in table, f"README's Decisions table lacks {field.name}"
    default = getattr(SimConfig(), field.name)
    if isinstance(default, bool):
        assert table[field.name] == str(default).lower()
    else:
        assert float(table[field.name]) == pytest.approx(default)


def test_the_decisions_table_names_no_unknown_key():
    known = {f.name for f in dataclasses.fields(SimConfig)}
    assert set(decisions_table()) <= known


def python_examples() -> list[str]:
    return re.findall(r"```python\n(.*?)```", readme(), flags=re.DOTALL)


def test_the_readme_python_examples_run(tmp_path, monkeypatch, capsys):
    examples = python_examples()
    assert len(examples) == 3  # the simulator, many episodes, the SuperSuit vector path
    pytest.importorskip("supersuit", reason="SuperSuit is not installed (pip install supersuit)")
    monkeypatch.chdir(tmp_path)  # the second example writes results.csv
    for code in examples:
        exec(compile(code, str(README), "exec"), {})
    out = capsys.readouterr().out
    assert out.startswith("survival ")
    assert (tmp_path / "results.csv").exists()
