"""Typed, validated parameters read from YAML files.

A skill's parameters are a frozen dataclass whose fields carry a unit in their name, a one-line
doc and optional bounds (see :func:`param`). The YAML file holds the values and the humans'
comments. Loading validates everything and reports *every* problem at once, each naming the
file, the key, the line and what was expected. Unknown and missing keys are errors: there are
no silent defaults.
"""

from __future__ import annotations

import dataclasses
import enum
import functools
import os
import tempfile
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

T = typing.TypeVar("T")

__all__ = [
    "ParamSpec",
    "ParamsError",
    "Problem",
    "build_params",
    "load_params_file",
    "param",
    "param_specs",
    "read_yaml_mapping",
    "read_yaml_node",
    "unit_of",
]

# Suffix of a field name -> the unit it means. Longest suffix wins.
_UNITS = {
    "_mps2": "m/s²",
    "_mps": "m/s",
    "_radps2": "rad/s²",
    "_radps": "rad/s",
    "_rad": "rad",
    "_deg": "°",
    "_s": "s",
    "_m": "m",
    "_n": "N",
    "_kg": "kg",
    "_hz": "Hz",
    "_frac": "fraction",
    "_count": "count",
}


def unit_of(name: str) -> str:
    """The unit a parameter's name declares by its suffix, or '' if none."""
    for suffix in sorted(_UNITS, key=len, reverse=True):
        if name.endswith(suffix):
            return _UNITS[suffix]
    return ""


def param(
    *,
    doc: str,
    min: float | None = None,  # noqa: A002 - reads best at the call site
    max: float | None = None,  # noqa: A002
    step: float | None = None,
) -> Any:
    """Declare a parameter field: a one-line doc and optional bounds and GUI step."""
    return field(metadata={"doc": doc, "min": min, "max": max, "step": step})


@dataclass(frozen=True, slots=True)
class ParamSpec:
    """What a parameter is allowed to be, read off its dataclass field."""

    name: str
    type: type
    doc: str
    min: float | None
    max: float | None
    step: float | None

    @property
    def unit(self) -> str:
        return unit_of(self.name)

    def expected(self) -> str:
        """Human words for what this parameter accepts."""
        if isinstance(self.type, type) and issubclass(self.type, enum.Enum):
            return "one of " + ", ".join(repr(m.value) for m in self.type)
        words = {float: "a number", int: "an integer", bool: "true or false", str: "a string"}
        text = words.get(self.type, self.type.__name__)
        if self.min is not None and self.max is not None:
            text += f" in [{self.min}, {self.max}]"
        elif self.min is not None:
            text += f" >= {self.min}"
        elif self.max is not None:
            text += f" <= {self.max}"
        return text + (f" ({self.unit})" if self.unit else "")

    def coerce(self, value: Any) -> Any:
        """The value as this parameter's type, or ValueError saying what was expected."""
        kind = self.type
        if isinstance(kind, type) and issubclass(kind, enum.Enum):
            try:
                return kind(value)
            except ValueError:
                raise ValueError(f"got {value!r}, expected {self.expected()}") from None
        if kind is bool:
            if not isinstance(value, bool):
                raise ValueError(f"got {value!r}, expected {self.expected()}")
            return value
        if kind is int:
            if isinstance(value, bool) or not isinstance(value, int):
                raise ValueError(f"got {value!r}, expected {self.expected()}")
        elif kind is float:
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise ValueError(f"got {value!r}, expected {self.expected()}")
            value = float(value)
            if value != value:  # NaN passes every bound check below
                raise ValueError(f"got NaN, expected {self.expected()}")
        elif kind is str:
            if not isinstance(value, str):
                raise ValueError(f"got {value!r}, expected {self.expected()}")
            return value
        if (self.min is not None and value < self.min) or (
            self.max is not None and value > self.max
        ):
            raise ValueError(f"{value!r} is out of bounds, expected {self.expected()}")
        return value


@functools.cache
def param_specs(cls: type) -> tuple[ParamSpec, ...]:
    """The specs of every field of a params dataclass, in declaration order."""
    hints = typing.get_type_hints(cls)
    specs = []
    for f in dataclasses.fields(cls):
        meta = f.metadata
        specs.append(
            ParamSpec(
                name=f.name,
                type=hints[f.name],
                doc=meta.get("doc", ""),
                min=meta.get("min"),
                max=meta.get("max"),
                step=meta.get("step"),
            )
        )
    return tuple(specs)


@dataclass(frozen=True, slots=True)
class Problem:
    """One thing wrong with an input file."""

    file: str
    message: str
    key: str | None = None
    line: int | None = None

    def __str__(self) -> str:
        where = self.file + (f":{self.line}" if self.line else "")
        return f"{where}: {('key ' + repr(self.key) + ': ') if self.key else ''}{self.message}"


class ParamsError(Exception):
    """A file that could not be used, with every problem found in it."""

    def __init__(self, problems: list[Problem]) -> None:
        super().__init__("\n".join(str(p) for p in problems))
        self.problems = problems


class _LineLoader(yaml.SafeLoader):
    """A SafeLoader that can build Python values from already composed nodes."""


def _node_value(node: yaml.Node) -> Any:
    return _LineLoader("").construct_object(node, deep=True)


def read_yaml_node(path: Path, *, text: str | None = None) -> yaml.Node | None:
    """The composed root node of a YAML file (None if empty), with line marks.

    Raises ParamsError for a missing or unreadable file and for a syntax error.
    """
    name = str(path)
    if text is None:
        try:
            text = path.read_text(encoding="utf-8")
        except FileNotFoundError:
            raise ParamsError([Problem(name, "file not found")]) from None
        except OSError as exc:
            raise ParamsError([Problem(name, f"cannot read: {exc.strerror}")]) from None
    try:
        return yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark
        line = mark.line + 1 if mark else None
        raise ParamsError([Problem(name, f"YAML syntax error: {exc.problem}", line=line)]) from None


def read_yaml_mapping(path: Path, *, text: str | None = None) -> dict[str, tuple[Any, yaml.Node]]:
    """The top-level mapping of a YAML file: key -> (value, node with its line).

    Raises ParamsError for a missing file, a syntax error or a top level that is not a mapping.
    """
    root = read_yaml_node(path, text=text)
    return {} if root is None else node_mapping(root, file=str(path))


def node_mapping(node: yaml.Node, *, file: str, key: str | None = None) -> dict[str, tuple[Any, yaml.Node]]:
    """Key -> (value, node) of a mapping node; ParamsError if it is not a mapping."""
    if not isinstance(node, yaml.MappingNode):
        raise ParamsError(
            [Problem(file, "expected a mapping of key: value", key=key, line=node.start_mark.line + 1)]
        )
    out: dict[str, tuple[Any, yaml.Node]] = {}
    problems = []
    for k_node, v_node in node.value:
        k = _node_value(k_node)
        full = f"{key}.{k}" if key else str(k)
        if k in out:
            problems.append(Problem(file, "duplicate key", key=full, line=k_node.start_mark.line + 1))
        out[str(k)] = (_node_value(v_node), v_node)
    if problems:
        raise ParamsError(problems)
    return out


def build_params(
    cls: type[T],
    entries: dict[str, tuple[Any, yaml.Node | None]],
    *,
    file: str,
    prefix: str = "",
) -> T:
    """An instance of the params dataclass ``cls`` from file entries, validating all of them.

    Every unknown key, missing key, wrong type or out-of-bounds value is collected into one
    ParamsError.
    """
    specs = {s.name: s for s in param_specs(cls)}
    problems: list[Problem] = []
    values: dict[str, Any] = {}

    def line_of(node: yaml.Node | None) -> int | None:
        return node.start_mark.line + 1 if node is not None else None

    for key, (value, node) in entries.items():
        spec = specs.get(key)
        if spec is None:
            known = ", ".join(specs)
            problems.append(
                Problem(file, f"unknown key (known keys: {known})", key=prefix + key, line=line_of(node))
            )
            continue
        try:
            values[key] = spec.coerce(value)
        except ValueError as exc:
            problems.append(Problem(file, str(exc), key=prefix + key, line=line_of(node)))
    for key, spec in specs.items():
        if key not in entries:
            problems.append(Problem(file, f"missing key, expected {spec.expected()}", key=prefix + key))
    if problems:
        raise ParamsError(problems)
    return cls(**values)


def load_params_file(cls: type[T], path: Path, *, overrides: dict[str, Any] | None = None) -> T:
    """Read and validate one params file; ``overrides`` replace file values before validation."""
    entries: dict[str, tuple[Any, yaml.Node | None]] = dict(read_yaml_mapping(path))
    for key, value in (overrides or {}).items():
        entries[key] = (value, None)
    return build_params(cls, entries, file=str(path))


def params_to_dict(params: Any) -> dict[str, Any]:
    """Plain values of a params instance (enums as their values), for JSON and display."""
    out = {}
    for f in dataclasses.fields(params):
        v = getattr(params, f.name)
        out[f.name] = v.value if isinstance(v, enum.Enum) else v
    return out


def atomic_write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file and a rename: never half-written."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
