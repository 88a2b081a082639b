"""Typed, validated parameters read from YAML files.

A skill's parameters are a frozen dataclass whose fields carry a unit in their name, a one-line
doc and optional bounds (see :func:`param`). The YAML file holds the values and the humans'
comments. Loading validates everything and reports *every* problem at once, each naming the
file, the key, the line and what was expected. Unknown and missing keys are errors: there are
no silent defaults.
"""

from __future__ import annotations

import contextlib
import dataclasses
import enum
import functools
import glob
import math
import os
import re
import stat
import tempfile
import time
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
    "read_text_file",
    "read_yaml_mapping",
    "read_yaml_node",
    "unit_of",
]

# Bounds on what an input file may be: params and plays are a few kilobytes; a megabyte, or
# ten thousand values after aliases are expanded, is a mistake or an attack (an alias bomb).
MAX_FILE_BYTES = 1_000_000
MAX_YAML_VALUES = 10_000
# Integers beyond 2^53 are not exact as floats; nothing a skill or a play counts comes close.
MAX_INT = 2**53
_TAG = "tag:yaml.org,2002:"
_PLAIN_TAGS = frozenset(_TAG + t for t in ("str", "int", "float", "bool", "null", "seq", "map", "timestamp"))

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
                raise ValueError(f"got {_shown(value)}, expected {self.expected()}")
            if not -MAX_INT <= value <= MAX_INT:
                raise ValueError(f"got {_shown(value)}, expected {self.expected()} within ±2^53")
        elif kind is float:
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise ValueError(f"got {_shown(value)}, expected {self.expected()}")
            if isinstance(value, int) and not -MAX_INT <= value <= MAX_INT:
                raise ValueError(f"got {_shown(value)}, expected {self.expected()} within ±2^53")
            value = float(value)
            if not math.isfinite(value):  # NaN passes every bound check below; inf is no setting
                shown = "NaN" if value != value else repr(value)
                raise ValueError(f"got {shown}, expected a finite number: {self.expected()}")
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


def _shown(value: Any) -> str:
    """``repr(value)``, cut short: a 400-digit number or a long string reads as its start."""
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def read_text_file(path: Path, *, limit_bytes: int = MAX_FILE_BYTES) -> str:
    """The UTF-8 text of a regular file of at most ``limit_bytes``; ParamsError (file, line, why)
    for anything else: missing, a dangling link, a directory, a FIFO or device (never opened,
    so never waited on), too big, not UTF-8."""
    name = str(path)
    try:
        info = os.stat(path)
    except FileNotFoundError:
        why = "dangling symbolic link" if os.path.islink(path) else "file not found"
        raise ParamsError([Problem(name, why)]) from None
    except OSError as exc:
        raise ParamsError([Problem(name, f"cannot read: {exc.strerror}")]) from None
    if not stat.S_ISREG(info.st_mode):
        kind = "a directory" if stat.S_ISDIR(info.st_mode) else "a FIFO" if stat.S_ISFIFO(info.st_mode) else "special"
        raise ParamsError([Problem(name, f"not a regular file ({kind}), expected a YAML text file")])
    too_big = f"the file is larger than {limit_bytes} bytes, the limit for a params or play file"
    if info.st_size > limit_bytes:
        raise ParamsError([Problem(name, too_big)])
    try:
        with open(path, "rb") as stream:
            data = stream.read(limit_bytes + 1)
    except OSError as exc:
        raise ParamsError([Problem(name, f"cannot read: {exc.strerror}")]) from None
    if len(data) > limit_bytes:  # it grew since the stat
        raise ParamsError([Problem(name, too_big)])
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise ParamsError([Problem(name, f"not UTF-8 text (byte 0x{data[exc.start]:02x}), expected a YAML text "
                                         "file saved as UTF-8", line=line)]) from None
    return text.removeprefix("\ufeff")  # a UTF-8 byte-order mark is not content


def yaml_error_words(exc: Any) -> tuple[int | None, str]:
    """A YAML parser's error (PyYAML's or ruamel's ``MarkedYAMLError``) as (the line to fix, why in plain words).

    The parser marks where it noticed the problem, often the line *after* the break (a key
    without its ':' is noticed at the next key); when it names the token it was reading
    ("while scanning a simple key", "... a quoted scalar", "while parsing a flow sequence"),
    that token's line is the one to fix.
    """
    problem = str(getattr(exc, "problem", None) or exc).strip()
    context = str(getattr(exc, "context", None) or "")
    pm, cm = getattr(exc, "problem_mark", None), getattr(exc, "context_mark", None)
    line = pm.line + 1 if pm is not None else None
    if cm is not None and (context.startswith("while scanning a") or context.startswith("while parsing a flow")):
        line = cm.line + 1
    if "could not find expected ':'" in problem:
        why = "this line has no ':' after its key (expected `key: value`)"
    elif "quoted scalar" in context:
        why = "a quote opened on this line is never closed"
    elif "flow sequence" in context or "flow mapping" in context:
        what, close = ("a list", "]") if "sequence" in context else ("a mapping", "}")
        why = f"{what} opened on this line is not closed with '{close}' (or a ',' is missing)"
    elif "'\\t'" in problem or "\t" in problem:
        why = "a tab character: YAML indents with spaces only"
    elif "mapping values are not allowed here" in problem:
        why = "a second ':' in this line's value (put the value in quotes, or start a new line for the next key)"
    elif "<block mapping start>" in problem or "<block sequence start>" in problem:
        why = "this line is indented more than the keys above it (every key starts at the beginning of its line)"
    elif "but found '-'" in problem:
        why = "a list item ('- ') where a `key: value` line was expected"
    elif "end of stream" in problem:
        why = "the file ends in the middle of a value"
    else:
        found = re.search(r"but (?:found|got) '([^']*)'", problem)
        what = {"": "the end of the file"}.get(found.group(1), f"'{found.group(1)}'") if found else None
        why = problem.split(", but")[0] + (f" (found {what} instead)" if what else "")
    return line, why


def read_yaml_node(path: Path, *, text: str | None = None) -> yaml.Node | None:
    """The composed root node of a YAML file (None if empty), with line marks.

    Only plain YAML: no tags (``!foo``, ``!!python/...``), no merge keys (``<<``), at most
    :data:`MAX_YAML_VALUES` values with aliases expanded. Raises ParamsError (file, line, what
    was expected) for a file :func:`read_text_file` refuses, a syntax error, a character YAML
    does not allow, or any of those.
    """
    name = str(path)
    if text is None:
        text = read_text_file(path)
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as exc:
        line, why = yaml_error_words(exc)
        raise ParamsError([Problem(name, f"YAML syntax error: {why}", line=line)]) from None
    except yaml.reader.ReaderError as exc:  # a control character, a lone surrogate...
        line = text[: exc.position].count("\n") + 1
        why = f"character {exc.character!r} is not allowed in YAML text"
        raise ParamsError([Problem(name, why, line=line)]) from None
    except yaml.YAMLError as exc:
        raise ParamsError([Problem(name, f"YAML error: {exc}")]) from None
    if root is not None:
        _check_plain(root, name)
    return root


def _check_plain(root: yaml.Node, file: str) -> None:
    """ParamsError unless the tree holds only plain YAML values, at most MAX_YAML_VALUES of them."""
    budget = MAX_YAML_VALUES
    stack = [root]
    while stack:
        node = stack.pop()
        budget -= 1
        line = node.start_mark.line + 1
        if budget < 0:
            raise ParamsError([Problem(file, f"more than {MAX_YAML_VALUES} values with aliases expanded "
                                             "(an alias bomb?), expected a small file", line=line)])
        if node.tag == _TAG + "merge":
            raise ParamsError([Problem(file, "merge keys (<<) are not supported: write the keys out", line=line)])
        if node.tag not in _PLAIN_TAGS:
            raise ParamsError([Problem(file, f"tag {node.tag!r} is not supported, expected plain YAML values",
                                       line=line)])
        if isinstance(node, yaml.MappingNode):
            for k_node, v_node in node.value:
                stack.append(v_node)
                stack.append(k_node)
        elif isinstance(node, yaml.SequenceNode):
            stack.extend(node.value)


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
        if not isinstance(k_node, yaml.ScalarNode) or k_node.tag != _TAG + "str":
            shown = k_node.value if isinstance(k_node, yaml.ScalarNode) else "a list or mapping"
            problems.append(Problem(file, f"key {_shown(shown)} is not a name, expected a word as the key",
                                    key=key, line=k_node.start_mark.line + 1))
            continue
        k = k_node.value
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


def _umask() -> int:
    """The process's umask, read without setting it (``os.umask`` would, for every thread)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    return 0o022


_STALE_S = 60.0


def _remove_stale_temporaries(path: Path) -> None:
    """Remove the temporary files of earlier saves of ``path`` that were killed mid-write (older
    than a minute: a save in progress takes milliseconds)."""
    now = time.time()
    for tmp in path.parent.glob(f".{glob.escape(path.name)}.*.tmp"):
        with contextlib.suppress(OSError):
            if now - tmp.stat().st_mtime > _STALE_S:
                tmp.unlink()


def atomic_write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file and a rename: never half-written.

    The file keeps its permissions (a new one gets the umask's, as ``open`` would give it), and
    the temporary file is removed whatever goes wrong.
    """
    try:
        mode = stat.S_IMODE(os.stat(path).st_mode)
    except FileNotFoundError:
        mode = 0o666 & ~_umask()
    _remove_stale_temporaries(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.chmod(tmp, mode)
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
