"""The package's version is the one pyproject.toml declares."""

import re
from pathlib import Path

import firescape
from firescape._version import __version__

PYPROJECT = Path(__file__).resolve().parents[1] / "pyproject.toml"


def test_the_package_version_is_pyprojects() -> None:
    declared = re.search(r'^version = "([^"]+)"', PYPROJECT.read_text(), re.MULTILINE)
    assert declared is not None, "pyproject.toml has no [project] version line"
    assert __version__ == declared.group(1)
    assert firescape.__version__ == __version__
