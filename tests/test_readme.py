"""The README and the docs stay true: the set-up commands, CI running the same test command, the
decisions table in docs/design.md, the Python examples, the README's length and every relative link."""

from __future__ import annotations

import dataclasses
import re
import unicodedata
from pathlib import Path

import pytest

from firescape.sim.config import SimConfig

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
DESIGN = ROOT / "docs" / "design.md"
README_MAX_LINES = 350


def readme() -> str:
    return README.read_text(encoding="utf-8")


def markdown_files() -> list[Path]:
    return [README, ROOT / "CHANGELOG.md", *sorted((ROOT / "docs").rglob("*.md"))]


def setup_commands() -> list[str]:
    match = re.match(r"```sh\n(.*?)\n```\n", readme(), flags=re.DOTALL)
    assert match, "README.md must start with a fenced block of set-up commands"
    return match.group(1).splitlines()


def test_the_readme_starts_with_the_main_job_and_the_test_command():
    assert setup_commands() == [
        "python3 -m venv .venv && .venv/bin/pip install -c constraints.txt -e . && .venv/bin/firescape run "
        "--strategy none greedy planner --level L1 L2 L3 L4 L5 --episodes 20",
        "python3 -m venv .venv && .venv/bin/pip install -c constraints.txt -e '.[test]' && "
        ".venv/bin/python -m pytest && scripts/test_rllib.sh",
    ]


def test_ci_runs_exactly_the_readme_test_command():
    script = ROOT / ".ci" / "run"
    text = script.read_text(encoding="utf-8")
    assert script.stat().st_mode & 0o111, ".ci/run must be executable"
    assert text.startswith("#!/usr/bin/env bash\n")
    assert "set -euo pipefail" in text
    commands = [line for line in text.splitlines() if line and not line.startswith("#")]
    assert commands[-1] == setup_commands()[1]


def test_the_readme_is_a_guide_of_at_most_350_lines():
    lines = readme().splitlines()
    assert len(lines) <= README_MAX_LINES, f"README.md has {len(lines)} lines, at most {README_MAX_LINES}"


def decisions_table() -> dict[str, str]:
    text = DESIGN.read_text(encoding="utf-8")
    assert "### 1.7 Decisions (ours)" in text, "docs/design.md lacks its section 1.7 Decisions (ours)"
    section = text.split("### 1.7 Decisions (ours)", 1)[1].split("\n## ", 1)[0]
    return dict(re.findall(r"^\| `(\w+)` \| ([^|]+?) \|", section, flags=re.MULTILINE))


@pytest.mark.parametrize("field", dataclasses.fields(SimConfig), ids=lambda f: f.name)
def test_the_decisions_table_lists_every_config_default(field):
    table = decisions_table()
    assert field.name in table, f"docs/design.md's Decisions table lacks {field.name}"
    default = getattr(SimConfig(), field.name)
    if isinstance(default, bool):
        assert table[field.name] == str(default).lower()
    else:
        assert float(table[field.name]) == pytest.approx(default)


def test_the_decisions_table_names_no_unknown_key():
    known = {f.name for f in dataclasses.fields(SimConfig)}
    assert set(decisions_table()) <= known


def python_examples(path: Path) -> list[str]:
    return re.findall(r"```python\n(.*?)```", path.read_text(encoding="utf-8"), flags=re.DOTALL)


def test_the_readme_python_examples_run(tmp_path, monkeypatch, capsys):
    examples = python_examples(README)
    assert len(examples) == 2  # the simulator, many episodes
    monkeypatch.chdir(tmp_path)  # the second example writes results.csv
    for code in examples:
        exec(compile(code, str(README), "exec"), {})
    out = capsys.readouterr().out
    assert out.startswith("survival ")
    assert "greedy" in out and "none" in out  # the summary of the second example
    assert (tmp_path / "results.csv").exists()


def test_the_env_page_supersuit_example_runs():
    page = ROOT / "docs" / "env.md"
    examples = python_examples(page)
    assert len(examples) == 1  # the SuperSuit vector path
    pytest.importorskip("supersuit", reason="SuperSuit is not installed (pip install supersuit)")
    namespace: dict = {}
    exec(compile(examples[0], str(page), "exec"), namespace)
    assert len(namespace["obs"]) == 6  # 2 envs x 3 robots


def github_anchor(heading: str) -> str:
    """The anchor GitHub gives a Markdown heading: lower case, punctuation dropped, spaces to '-'."""
    text = re.sub(r"`([^`]*)`", r"\1", heading.strip().lower())
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    kept = "".join(ch for ch in text if ch in " -_" or unicodedata.category(ch)[0] in "LN")
    return kept.replace(" ", "-")


def anchors(path: Path) -> set[str]:
    text = re.sub(r"```.*?```", "", path.read_text(encoding="utf-8"), flags=re.DOTALL)
    found: set[str] = set()
    for heading in re.findall(r"^#{1,6} (.+)$", text, flags=re.MULTILINE):
        anchor = github_anchor(heading)
        n = 1
        unique = anchor
        while unique in found:
            unique = f"{anchor}-{n}"
            n += 1
        found.add(unique)
    return found


def relative_links(path: Path) -> list[str]:
    text = re.sub(r"```.*?```", "", path.read_text(encoding="utf-8"), flags=re.DOTALL)
    text = re.sub(r"`[^`\n]*`", "", text)
    targets = re.findall(r"\]\(([^)\s]+)\)", text)
    return [t for t in targets if not re.match(r"[a-z][a-z0-9+.-]*:", t)]


def test_the_anchor_rule_follows_github():
    assert github_anchor("1.7 Decisions (ours)") == "17-decisions-ours"
    assert github_anchor("A robot's reach, and why") == "a-robots-reach-and-why"
    assert github_anchor("Replays: watch an episode") == "replays-watch-an-episode"


@pytest.mark.parametrize("path", markdown_files(), ids=lambda p: str(p.relative_to(ROOT)))
def test_every_relative_link_points_to_a_file_and_anchor_that_exist(path):
    for link in relative_links(path):
        target, _, anchor = link.partition("#")
        resolved = (path.parent / target).resolve() if target else path
        assert resolved.exists(), f"{path.relative_to(ROOT)} links to {link}, which does not exist"
        assert ROOT in resolved.parents or resolved == ROOT, f"{link} leaves the repository"
        if anchor and resolved.suffix == ".md":
            assert anchor in anchors(resolved), f"{path.relative_to(ROOT)} links to {link}: no such heading"


def test_the_readme_points_to_the_design_and_the_measured_pages():
    links = {link.partition("#")[0] for link in relative_links(README)}
    assert {"docs/design.md", "docs/measured/results.md", "CHANGELOG.md"} <= links


def test_no_doc_names_a_machine_path():
    for path in markdown_files():
        text = path.read_text(encoding="utf-8")
        assert "/work/" not in text and "/tmp/" not in text, f"{path.relative_to(ROOT)} names a machine path"


def design_sections() -> set[str]:
    text = DESIGN.read_text(encoding="utf-8")
    return set(re.findall(r"^#{2,3} (\d+(?:\.\d+)?)\.? ", text, flags=re.MULTILINE))


def test_every_design_citation_in_the_code_names_a_section_that_exists():
    sections = design_sections()
    assert {"1", "1.2", "1.4", "1.7", "2.1", "2.4", "2.5", "4", "5"} <= sections
    cited = 0
    for folder in ("src", "tests", "benchmarks", "scripts"):
        for path in sorted((ROOT / folder).rglob("*")):
            if path.suffix not in {".py", ".yaml"} or "__pycache__" in path.parts or path == Path(__file__):
                continue
            text = path.read_text(encoding="utf-8")
            assert not re.search(r"\bSPEC\b", text), (
                f"{path.relative_to(ROOT)} cites a SPEC not in the repository"
            )
            for section in re.findall(r"docs/design\.md §(\d+(?:\.\d+)?)", text):
                cited += 1
                assert section in sections, (
                    f"{path.relative_to(ROOT)} cites docs/design.md §{section}, not there"
                )
    assert cited >= 18
