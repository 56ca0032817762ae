"""One strict loader for the config classes: a mapping (read from YAML, or keyword arguments) into a
frozen dataclass. An unknown key is an error naming the file, the key and the allowed keys; a nested
section (a dataclass field given a mapping) is loaded the same way, its keys named by their path
(``robots.network.hidden_units``); a value of the wrong type is an error naming the key and the type
expected. Checks of range and meaning stay with each class (its ``validate`` or ``__post_init__``)."""

from __future__ import annotations

import dataclasses
import types
import typing
from collections.abc import Callable, Iterable, Mapping
from enum import Enum
from typing import Any, TypeVar

T = TypeVar("T")

__all__ = ["check_keys", "load_dataclass"]


def check_keys(
    data: Mapping[str, Any], allowed: Iterable[str], where: str, error: type[Exception], *, prefix: str = ""
) -> None:
    """Raise ``error`` naming ``where``, the first key of ``data`` not ``allowed``, and the allowed keys."""
    allowed = set(allowed)
    for key in data:
        if key not in allowed:
            raise error(f"{where}: unknown key '{prefix}{key}'; allowed keys: {', '.join(sorted(allowed))}")


def load_dataclass(
    cls: type[T],
    data: Any,
    *,
    where: str,
    error: type[Exception],
    prefix: str = "",
    base: T | None = None,
    convert: Mapping[str, Callable[[Any], Any]] | None = None,
) -> T:
    """``cls`` built from mapping ``data`` strictly (see the module docstring).

    ``base``: an instance whose values the keys of ``data`` replace (default: the class's defaults).
    ``convert``: per key, a function that checks and converts that key's value in its own words
    (raising ``error``) in place of the check by the field's type. An ``error`` the class raises as it
    is built (``__post_init__``) comes out prefixed with ``where``.
    """
    if not isinstance(data, Mapping):
        what = f"{where}: {prefix[:-1]}" if prefix else where
        raise error(f"{what}: expected a mapping of keys to values, got {type(data).__name__}")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    check_keys(data, fields, where, error, prefix=prefix)
    hints = typing.get_type_hints(cls)
    convert = convert or {}
    clean: dict[str, Any] = {}
    for key, value in data.items():
        if key in convert:
            clean[key] = convert[key](value)
        else:
            inner = getattr(base, key) if base is not None else None
            clean[key] = _typed(hints[key], value, where, f"{prefix}{key}", error, inner)
    try:  # the class's own checks (__post_init__), named by where
        return dataclasses.replace(base, **clean) if base is not None else cls(**clean)
    except error as e:
        raise error(f"{where}: {e}") from None


def _typed(hint: Any, value: Any, where: str, key: str, error: type[Exception], base: Any = None) -> Any:
    """``value`` checked against (and converted to) type ``hint``: int for float, an Enum's value for
    the Enum, a mapping for a dataclass, a list for a tuple; types it does not know pass unchanged."""
    args = typing.get_args(hint)
    if typing.get_origin(hint) in (typing.Union, types.UnionType):
        if value is None and type(None) in args:
            return None
        options = [a for a in args if a is not type(None)]
        if len(options) != 1:
            return value
        hint, args = options[0], typing.get_args(options[0])
    if dataclasses.is_dataclass(hint) and isinstance(hint, type):
        if isinstance(value, hint):
            return value
        inner = base if isinstance(base, hint) else None
        return load_dataclass(hint, value, where=where, error=error, prefix=f"{key}.", base=inner)
    if isinstance(hint, type) and issubclass(hint, Enum):
        if isinstance(value, hint):
            return value
        try:
            return hint(value)
        except ValueError:
            allowed = ", ".join(repr(e.value) for e in hint)
            raise error(f"{where}: key '{key}': got {value!r}, expected one of {allowed}") from None
    if hint is bool:
        if not isinstance(value, bool):
            raise error(f"{where}: key '{key}': expected true or false, got {value!r}")
    elif hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise error(f"{where}: key '{key}': expected an integer, got {value!r}")
    elif hint is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise error(f"{where}: key '{key}': expected a number, got {value!r}")
        return float(value)
    elif hint is str:
        if not isinstance(value, str):
            raise error(f"{where}: key '{key}': expected a string, got {value!r}")
    elif typing.get_origin(hint) is tuple and len(args) == 2 and args[1] is Ellipsis:
        if not isinstance(value, (list, tuple)):
            raise error(f"{where}: key '{key}': expected a list, got {value!r}")
        return tuple(_typed(args[0], v, where, f"{key}[{i}]", error) for i, v in enumerate(value))
    return value
