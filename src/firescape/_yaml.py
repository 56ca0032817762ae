"""Reading YAML files that may come from elsewhere: ``yaml.safe_load`` only, errors that name the file."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import yaml


def read_yaml(path: str | os.PathLike[str], error: type[Exception], what: str = "") -> Any:
    """The data of YAML file ``path``; an unreadable file or invalid YAML raises ``error`` with a message
    ``"<path>: cannot read[ <what>] (<reason>)"`` or ``"<path>: not valid YAML (<reason>)"``."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as e:
        raise error(f"{path}: cannot read{' ' + what if what else ''} ({e.strerror})") from None
    except UnicodeDecodeError as e:
        raise error(f"{path}: not valid YAML ({e})") from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise error(f"{path}: not valid YAML ({e})") from None
