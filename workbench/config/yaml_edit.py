"""Change values in a YAML text the way a human would: comments, key order and layout kept.

Text in, text out: the file (where it is, its atomic write, conflicts, undo) is
:class:`workbench.config.editor.ParamsEditor`'s, which the Params panel and ``tune --apply``
edit through. ruamel.yaml's round-trip mode keeps the humans' comments (PyYAML drops them on
dump).
"""

from __future__ import annotations

import enum
import io
from collections.abc import Mapping
from typing import Any

from ruamel.yaml import YAML
from ruamel.yaml.comments import CommentedMap
from ruamel.yaml.error import YAMLError

from workbench.config.params import yaml_error_words

__all__ = ["YamlEditError", "apply_values"]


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
        line, why = yaml_error_words(exc)
        where = f" (line {line})" if line else ""
        raise YamlEditError(f"{file}: cannot edit, the file does not parse{where}: {why}") from None
    if data is None:
        data = CommentedMap()
    if not isinstance(data, CommentedMap):
        raise YamlEditError(f"{file}: cannot edit, the top level is not a mapping of key: value")
    for key, value in values.items():
        data[key] = _plain(value)
    out = io.StringIO()
    y.dump(data, out)
    return out.getvalue()

