"""Change values in a YAML file the way a human would: comments, key order and layout kept.

The browser's params panel saves through here. ruamel.yaml's round-trip mode keeps the
humans' comments (PyYAML drops them on dump); the write is atomic (temp file + rename) so a
watcher or a running skill never reads a half-written file.
"""

from __future__ import annotations

import enum
import io
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ruamel.yaml import YAML
from ruamel.yaml.comments import CommentedMap
from ruamel.yaml.error import YAMLError

from workbench.config.params import atomic_write_text

__all__ = ["YamlEditError", "apply_values", "set_value", "set_values"]


class YamlEditError(Exception):
    """The file cannot be edited (it does not parse, or its top level is not a mapping)."""


def _yaml() -> YAML:
    y = YAML(typ="rt")
    y.preserve_quotes = True
    y.width = 4096  # never re-wrap a long comment or value
    return y


def _plain(value: Any) -> Any:
    """A value as YAML should hold it: enums by their value, floats without binary noise."""
    if isinstance(value, enum.Enum):
        value = value.value
    if isinstance(value, float) and not isinstance(value, bool):
        # A slider's 0.1 + 0.2 arrives as 0.30000000000000004: keep what the human meant.
        value = float(f"{value:.12g}")
    return value


def apply_values(text: str, values: Mapping[str, Any], *, file: str = "<text>") -> str:
    """``text`` with the top-level ``values`` set (added at the end when missing)."""
    y = _yaml()
    try:
        data = y.load(text)
    except YAMLError as exc:
        raise YamlEditError(f"{file}: cannot edit, the file does not parse: {exc}") from None
    if data is None:
        data = CommentedMap()
    if not isinstance(data, CommentedMap):
        raise YamlEditError(f"{file}: cannot edit, the top level is not a mapping of key: value")
    for key, value in values.items():
        data[key] = _plain(value)
    out = io.StringIO()
    y.dump(data, out)
    return out.getvalue()


def set_values(path: Path, values: Mapping[str, Any]) -> str:
    """Set top-level keys of the YAML file at ``path``, atomically; returns the new text."""
    text = apply_values(path.read_text(encoding="utf-8"), values, file=str(path))
    atomic_write_text(path, text)
    return text


def set_value(path: Path, key: str, value: Any) -> str:
    """Set one top-level key of the YAML file at ``path``, atomically; returns the new text."""
    return set_values(path, {key: value})
