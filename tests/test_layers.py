"""The package's layers import one way: building → sim → strategies → env → rl → policies →
evaluation / viz → cli, with the helpers (``_atomic``, ``_yaml``, ``_strict``, ``_version``, ``seeds``)
below everything; the module import graph has no cycle, nothing imports the root package, and the
simulator imports no torch, PettingZoo or Gymnasium.

Every ``import`` and ``from ... import`` of every module under ``src/firescape`` is read with
``ast``, those inside functions and ``if TYPE_CHECKING:`` blocks included (an import run late is
still a dependency). ``from package import name`` is an edge to ``package.name`` when that is a
module, else to ``package``.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
ROOT = "firescape"

# the rank of each top-level part of the package: a module may import its own part and lower ranks
LAYERS: dict[str, int] = {
    "_atomic": 0,
    "_yaml": 0,
    "_strict": 0,
    "_version": 0,
    "seeds": 0,  # which episode seeds are for what: constants and range checks, no imports
    "levels": 1,
    "building": 1,
    "sim": 2,
    "strategies": 3,
    "env": 4,
    "rl": 5,
    "policies": 6,
    "evaluation": 7,
    "viz": 7,  # the trace viewer and recorder: it records episodes with policies.make_strategy
    "cli": 8,
}
HEAVY = ("torch", "pettingzoo", "gymnasium")
LOW_PARTS = ("building", "sim", "strategies")  # the simulator and the scripted strategies


def _modules() -> dict[str, Path]:
    found = {}
    for path in sorted((SRC / ROOT).rglob("*.py")):
        parts = list(path.relative_to(SRC).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        found[".".join(parts)] = path
    return found


MODULES = _modules()


def _imports(name: str, path: Path) -> list[tuple[str, int]]:
    """``(imported module, line)`` for every import in the module ``name`` (absolute names)."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            out += [(alias.name, node.lineno) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                out.append((sub if sub in MODULES else target, node.lineno))
    return sorted(set(out))


def _part(module: str) -> str:
    return module.split(".")[1]


EDGES = {name: _imports(name, path) for name, path in MODULES.items()}


def test_the_layer_table_names_every_part_of_the_package() -> None:
    parts = {_part(m) for m in MODULES if m != ROOT}
    assert parts <= set(LAYERS), f"parts with no layer: {sorted(parts - set(LAYERS))}"


def test_every_import_goes_down_the_layers_or_stays_in_its_part() -> None:
    wrong = []
    for name, imports in EDGES.items():
        if name == ROOT:
            continue
        for target, line in imports:
            if not target.startswith(ROOT + ".") or target == ROOT:
                continue
            mine, theirs = _part(name), _part(target)
            if mine != theirs and LAYERS[theirs] >= LAYERS[mine]:
                wrong.append(f"{MODULES[name].relative_to(SRC)}:{line} ({mine}) imports {target} ({theirs})")
    assert not wrong, "imports against the layers:\n" + "\n".join(wrong)


def test_no_module_imports_the_root_package() -> None:
    wrong = [
        f"{MODULES[name].relative_to(SRC)}:{line}"
        for name, imports in EDGES.items()
        for target, line in imports
        if target == ROOT
    ]
    assert not wrong, "the root package imported at: " + ", ".join(wrong)


def test_the_module_import_graph_has_no_cycle() -> None:
    graph = {
        name: sorted({t for t, _ in imports if t in MODULES and t != name}) for name, imports in EDGES.items()
    }
    state: dict[str, int] = {}  # 1 on the path, 2 done
    cycles: list[list[str]] = []

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for nxt in graph[node]:
            if state.get(nxt) == 1:
                cycles.append(path[path.index(nxt) :] + [nxt])
            elif nxt not in state:
                visit(nxt, path + [nxt])
        state[node] = 2

    for node in graph:
        if node not in state:
            visit(node, [node])
    assert not cycles, "import cycles:\n" + "\n".join(" -> ".join(c) for c in cycles)


@pytest.mark.parametrize("part", LOW_PARTS)
def test_the_simulator_and_scripted_strategies_import_no_learning_library(part: str) -> None:
    wrong = [
        f"{MODULES[name].relative_to(SRC)}:{line} imports {target}"
        for name, imports in EDGES.items()
        if name.startswith(f"{ROOT}.{part}")
        for target, line in imports
        if target.split(".")[0] in HEAVY
    ]
    assert not wrong, "\n".join(wrong)


def test_importing_the_simulator_loads_no_learning_library() -> None:
    sim = sorted(m for m in MODULES if m.startswith(f"{ROOT}.sim") or m.startswith(f"{ROOT}.strategies"))
    code = (
        "import sys\n"
        + "".join(f"import {m}\n" for m in [ROOT, *sim])
        + f"print(','.join(sorted(m for m in {HEAVY!r} if m in sys.modules)))\n"
    )
    loaded = subprocess.run(
        [sys.executable, "-c", code],
        env={"PYTHONPATH": str(SRC), "PATH": ""},
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()
    assert loaded == "", f"importing firescape.sim and firescape.strategies loaded {loaded}"
