"""How a declared type is kept and written: one :class:`Codec` per type annotation.

Owns the rules that turn the recorded frame's declaration (``frame.py``) into everything else,
so a field added there appears in memory, in the file's JSON schema, in the file and in the
reader at once:

- ``schema``: the JSON schema of the type (field types from the annotations, descriptions
  from the class docstring and ``field(metadata={"doc": ...})``);
- ``to_json`` / ``from_json``: the value as JSON holds it, and back; ``to_json`` refuses a
  value of another type (:class:`DeclarationError`, naming the field);
- ``pack`` / ``unpack``: the compact form a Recorder keeps, plain tuples, lists, dicts and
  atoms that a frame pickles into one bytes object (called in the frame loop, so each step is
  a C call where it can be: attribute getters, ``map``, ``struct``; the floats of dataclasses
  in a sequence are packed by column, 8 bytes each, by a function written for the type; Enums
  kept as their values; a NamedTuple as a plain tuple, which pickles without a Python call);
  ``unpack`` rounds measured floats to 6 decimals (1 um, 1 urad, 1 us), so a frame read from
  memory equals the same frame read back from its file. A field whose metadata says
  ``exact`` (a frame's time) is kept exactly; one that says ``held`` (a skill row's code
  version) is left out of the compact form (its history keeps it where it changes) and is not
  required in the schema (the file writes it where it changes). ``unpack`` works a column or a
  record at a time: the doubles of a column rounded by numpy, each record by a function
  written from its declaration, with its fields' common unpacks (the rounding, a free-form
  value, a union's dispatch, a sequence's items) written out in it as statements rather than
  called (see ``_q_source``: the rounding without a call, bit for bit ``round``'s).

``pack`` reads a value's declared attributes by name, so it packs a live object (a Session's
``BallState``, a skill set's ``DebugDraw``) as well as a recorded one.

Supported annotations: ``float``, ``int``, ``bool``, ``str``, ``None``, ``Any``, Enums, unions,
dataclasses and NamedTuples, ``tuple[T, ...]``, ``list[T]``, ``frozenset[T]``, ``tuple[A, B]``
and ``dict[K, V]`` (a JSON object; int keys as strings). Anything else is a TypeError when
the codec is built (at import), not when a file is written.
"""

from __future__ import annotations

import dataclasses
import enum
import functools
import inspect
import math
import struct
import types
import typing
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from itertools import chain
from operator import attrgetter, itemgetter
from typing import Any

import numpy as np

__all__ = [
    "NO_EMPTY",
    "Codec",
    "DeclarationError",
    "FieldInfo",
    "codec_for",
    "declared_fields",
    "field_codec",
    "wire_name",
]

_QUANTUM = 1e6
NO_EMPTY: Any = object()  # a type with no empty value: its topic always has a message


class DeclarationError(TypeError):
    """A value does not match its declared type (``where`` names the field)."""

    def __init__(self, where: str, message: str) -> None:
        self.where = where
        self.message = message
        super().__init__(f"{where}: {message}" if where else message)

    def inside(self, name: str) -> DeclarationError:
        return DeclarationError(f"{name}.{self.where}" if self.where else name, self.message)


@dataclass(frozen=True, slots=True)
class FieldInfo:
    """One declared field: its name, resolved type and metadata (``doc``, ``exact``, ...)."""

    name: str
    type: Any
    metadata: Mapping[str, Any]
    default: Any = dataclasses.MISSING


@functools.cache
def declared_fields(cls: type) -> tuple[FieldInfo, ...]:
    """The fields of a dataclass or NamedTuple, with their annotations resolved."""
    hints = typing.get_type_hints(cls)
    if dataclasses.is_dataclass(cls):
        return tuple(
            FieldInfo(
                f.name,
                hints[f.name],
                f.metadata,
                f.default if f.default_factory is dataclasses.MISSING else f.default_factory(),
            )
            for f in dataclasses.fields(cls)
        )
    if _is_namedtuple(cls):  # metadata in ``Annotated[type, {...}]``
        defaults = getattr(cls, "_field_defaults", {})
        extras = typing.get_type_hints(cls, include_extras=True)
        out = []
        for n in cls._fields:  # type: ignore[attr-defined]
            hint = extras[n]
            metadata: dict[str, Any] = {}
            if typing.get_origin(hint) is typing.Annotated:
                for extra in hint.__metadata__:
                    metadata.update(extra)
            out.append(FieldInfo(n, hints[n], types.MappingProxyType(metadata), defaults.get(n, dataclasses.MISSING)))
        return tuple(out)
    raise TypeError(f"{cls!r} is neither a dataclass nor a NamedTuple")


def _is_namedtuple(cls: Any) -> bool:
    return isinstance(cls, type) and issubclass(cls, tuple) and hasattr(cls, "_fields")


def _doc(cls: type) -> str:
    """The first paragraph of a class's own docstring (dataclass' generated one is skipped)."""
    doc = cls.__dict__.get("__doc__") or ""
    if not doc or doc.startswith(f"{cls.__name__}("):
        return ""
    return " ".join(inspect.cleandoc(doc).split("\n\n")[0].split())


def _q(v: float) -> float:
    return round(v * _QUANTUM) / _QUANTUM if -1e12 < v < 1e12 else v


# ----- unpacks written out ------------------------------------------------------------------
#
# A record's unpack is a function written from its declaration (``_record_unpacker``). Where a
# field's unpack is one of the common ones (a measured float rounded, a free-form value, a
# dict of them, a union dispatching on the compact value's type), its steps are written out
# there as statements on a local (``unpack.inline(name, scope)``: the source lines, the names
# they need put in ``scope``) instead of one or more Python calls a field. They do exactly what
# the function does.


_ROUNDER = 6755399441055744.0  # 1.5 * 2**52: x + it - it is x rounded to an integer, half to even


def _q_source(var: str) -> str:
    """:func:`_q` of the local ``var``, as an expression (``var`` read more than once; ``_q``
    in the scope). Where ``|var * 1e6| < 2**51`` adding and taking away ``_ROUNDER`` rounds it
    to the nearest integer, half to even, exactly as ``round`` does (the sum lies in
    [2**52, 2**53), where the doubles are the integers and ``_ROUNDER`` is even), without a
    call; larger values and non-finite ones go through ``_q``."""
    return (f"({var} * {_QUANTUM!r} + {_ROUNDER!r} - {_ROUNDER!r}) / {_QUANTUM!r} "
            f"if -2e9 < {var} < 2e9 else _q({var})")


def _inline(unpack: Callable[[Any], Any]) -> Callable[[str, dict[str, Any]], list[str]] | None:
    return getattr(unpack, "inline", None)


def _set_inline(unpack: Any, inline: Callable[[str, dict[str, Any]], list[str]]) -> Any:
    unpack.inline = inline
    return unpack


_set_inline(_q, lambda var, _scope: [f"{var} = {_q_source(var)}"])


def _identity(v: Any) -> Any:
    return v


class Codec:
    """How values of one declared type are kept in memory and written to a file.

    ``check(v)``: whether a value is of the type (unions dispatch on it); ``json_check(d)``:
    whether JSON data is, ``compact_check(c)`` whether a compact value is (``compact_types``:
    the types a compact value has, where they are known); ``packs``: False
    when ``pack`` is the identity (the value is already a compact atom); ``floaty``: kept as a
    packed double (floats and bools); ``empty``: what a frame without a message for it reads.
    """

    __slots__ = ("name", "schema", "check", "json_check", "to_json", "from_json", "pack", "unpack",
                 "packs", "floaty", "empty", "compact_check", "py_types", "compact_types", "optional")

    def __init__(self, name: str, schema: dict[str, Any], *, check: Callable[[Any], bool],
                 json_check: Callable[[Any], bool], to_json: Callable[[Any], Any],
                 from_json: Callable[[Any], Any], pack: Callable[[Any], Any] = _identity,
                 unpack: Callable[[Any], Any] = _identity, floaty: bool = False, empty: Any = NO_EMPTY,
                 py_types: tuple[type, ...] = ()) -> None:
        self.name = name
        self.schema = schema
        self.check = check
        self.json_check = json_check
        self.to_json = to_json
        self.from_json = from_json
        self.pack = pack
        self.unpack = unpack
        self.packs = pack is not _identity
        self.floaty = floaty
        self.empty = empty
        self.compact_check = check
        self.py_types = py_types  # the usual types of its values: a union packs them without a check
        # The types its compact values have, when known: a union unpacks them without a check.
        self.compact_types: tuple[type, ...] = py_types if not self.packs else ()
        self.optional = False  # its pack may be left out by a record holding it (see _plain_items)

    def __repr__(self) -> str:
        return f"<Codec {self.name}>"


def _refuse(name: str, value: Any) -> DeclarationError:
    return DeclarationError("", f"{value!r} ({type(value).__name__}) is not a {name}")


# ----- atoms -------------------------------------------------------------------------------


def _is_float(v: Any) -> bool:
    return (type(v) is float or isinstance(v, float | int)) and not isinstance(v, bool)


def _float_codec(exact: bool) -> Codec:
    def to_json(v: Any) -> float:
        if type(v) is float:
            return v
        if _is_float(v):
            return float(v)
        raise _refuse("float", v)

    def from_json(d: Any) -> float:
        if not _is_float(d):
            raise _refuse("float", d)
        return float(d)

    codec = Codec("float", {"type": "number"}, check=_is_float, json_check=_is_float, to_json=to_json,
                  from_json=from_json, unpack=_identity if exact else _q, floaty=True, empty=0.0,
                  py_types=(float,))
    codec.compact_types = (float, int)  # an int where a float is declared is kept as it is
    return codec


def _exact_type_codec(py: type, json_name: str, empty: Any, *, floaty: bool = False) -> Codec:
    def check(v: Any) -> bool:
        return type(v) is py or (isinstance(v, py) and not (py is int and isinstance(v, bool)))

    def to_json(v: Any) -> Any:
        if check(v):
            return v if type(v) is py else py(v)
        raise _refuse(py.__name__, v)

    def from_json(d: Any) -> Any:
        if not check(d):
            raise _refuse(py.__name__, d)
        return d

    return Codec(py.__name__, {"type": json_name}, check=check, json_check=check, to_json=to_json,
                 from_json=from_json, floaty=floaty, empty=empty, py_types=(py,))


def _none_codec() -> Codec:
    def is_none(v: Any) -> bool:
        return v is None

    def to_json(v: Any) -> None:
        if v is not None:
            raise _refuse("None", v)

    return Codec("None", {"type": "null"}, check=is_none, json_check=is_none, to_json=to_json,
                 from_json=to_json, empty=None, py_types=(type(None),))


def _plain(value: Any) -> Any:
    """A free-form value as JSON can hold it, losslessly where it can: non-finite floats tagged."""
    kind = type(value)
    if kind is float:
        return value if value - value == 0.0 else {"$float": repr(value)}  # inf - inf and nan - nan: nan
    if kind is str or kind is int or kind is bool or value is None:
        return value
    if kind is dict:
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, str | int):
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else {"$float": repr(value)}
    if isinstance(value, enum.Enum):
        return _plain(value.value)
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    item = getattr(value, "item", None)  # numpy scalars
    if callable(item):
        try:
            return _plain(item())
        except (TypeError, ValueError):
            pass
    return str(value)


def _unplain(value: Any) -> Any:
    kind = type(value)
    if kind is dict:
        if len(value) == 1 and "$float" in value:
            return float(value["$float"])
        return {k: _unplain(v) for k, v in value.items()}
    if kind is list:
        return [_unplain(v) for v in value]
    return value


def _any_unpack(v: Any) -> Any:
    return _q(v) if type(v) is float else v


_set_inline(_any_unpack, lambda var, _scope: [f"if type({var}) is float:", f"    {var} = {_q_source(var)}"])


def _any_codec() -> Codec:
    def anything(_v: Any) -> bool:
        return True

    return Codec("Any", {}, check=anything, json_check=anything, to_json=_plain, from_json=_unplain,
                 unpack=_any_unpack, empty=None)


def _enum_codec(cls: type[enum.Enum]) -> Codec:
    by_value = {m.value: m for m in cls}
    values = list(by_value)
    kinds = sorted({_JSON_NAMES[type(v)] for v in values})

    def check(v: Any) -> bool:
        return isinstance(v, cls)

    def to_json(v: Any) -> Any:
        if isinstance(v, cls):
            return v.value
        raise _refuse(cls.__name__, v)

    def from_json(d: Any) -> enum.Enum:
        try:
            return by_value[d]
        except (KeyError, TypeError):
            raise DeclarationError("", f"{d!r} is not a {cls.__name__} ({', '.join(map(repr, values))})") from None

    # The value, not the member (a member pickles as a call), by a dict lookup: Enum.value is slow.
    pack = {m: m.value for m in cls}.__getitem__

    schema: dict[str, Any] = {"type": kinds[0] if len(kinds) == 1 else kinds, "enum": values, "title": cls.__name__}
    if _doc(cls):
        schema["description"] = _doc(cls)
    codec = Codec(cls.__name__, schema, check=check, json_check=lambda d: d in by_value, to_json=to_json,
                  from_json=from_json, pack=pack, unpack=by_value.__getitem__, py_types=(cls,))
    codec.compact_check = lambda c: c in by_value
    codec.compact_types = ()  # values of any type: a union checks them
    return codec


def _is_tuple(c: Any) -> bool:
    return type(c) is tuple


def _is_sequence(c: Any) -> bool:
    return type(c) is tuple or type(c) is list or type(c) is frozenset


_JSON_NAMES = {str: "string", int: "integer", float: "number", bool: "boolean"}


# ----- unions ------------------------------------------------------------------------------


def _union_codec(members: tuple[Codec, ...]) -> Codec:
    name = " | ".join(m.name for m in members)
    plain = [m.schema for m in members]
    if all(set(s) == {"type"} and isinstance(s["type"], str) for s in plain):
        schema: dict[str, Any] = {"type": [s["type"] for s in plain]}
    elif any(s == {} for s in plain):
        schema = {}
    else:
        schema = {"anyOf": plain}

    def check(v: Any) -> bool:
        return any(m.check(v) for m in members)

    def json_check(d: Any) -> bool:
        return any(m.json_check(d) for m in members)

    def to_json(v: Any) -> Any:
        for m in members:
            if m.check(v):
                return m.to_json(v)
        raise _refuse(name, v)

    def from_json(d: Any) -> Any:
        for m in members:
            if m.json_check(d):
                return m.from_json(d)
        raise _refuse(name, d)

    empty = next((m.empty for m in members if m.name == "None"), NO_EMPTY)
    codec = Codec(name, schema, check=check, json_check=json_check, to_json=to_json, from_json=from_json,
                  empty=empty)
    if any(m.packs for m in members):
        by_type = {}
        for m in reversed(members):
            by_type.update(dict.fromkeys(m.py_types, m.pack))

        def pack(v: Any) -> Any:
            if v is None:  # (kept as it is by any member: the common case of an optional field)
                return v
            got = by_type.get(type(v))
            if got is not None:
                return got(v)
            for m in members:
                if m.check(v):
                    return m.pack(v)
            return v  # refused when written, with the field's name

        codec.pack = pack
    if any(m.unpack is not _identity for m in members):
        # By the compact value's type where one member alone can have it (the members before it
        # all known not to), else the first member whose check accepts it.
        by_compact: dict[type, Callable[[Any], Any]] = {}
        for m in members:
            if not m.compact_types:
                break
            for t in m.compact_types:
                by_compact.setdefault(t, m.unpack)

        def unpack(c: Any) -> Any:
            got = by_compact.get(type(c))
            if got is not None:
                return got(c)
            for m in members:
                if m.compact_check(c):
                    return m.unpack(c)
            return c

        def union_inline(var: str, scope: dict[str, Any]) -> list[str]:
            # By the compact value's type as ``unpack`` dispatches, each member's unpack written
            # out where it can be; any other type through ``unpack`` itself.
            key = f"_union{len(scope)}"
            scope[key] = unpack
            lines = [f"_t = type({var})"]
            for i, (t, u) in enumerate(by_compact.items()):
                scope[f"{key}_t{i}"] = t
                lines.append(f"{'if' if i == 0 else 'elif'} _t is {key}_t{i}:")
                if u is _identity:
                    lines.append("    pass")
                elif (inline := _inline(u)) is not None:
                    lines += ["    " + line for line in inline(var, scope)]
                else:
                    scope[f"{key}_u{i}"] = u
                    lines.append(f"    {var} = {key}_u{i}({var})")
            lines += ["else:" if by_compact else "if True:", f"    {var} = {key}({var})"]
            return lines

        codec.unpack = _set_inline(unpack, union_inline)
        others = [u for t, u in by_compact.items() if t is not float and t is not int]
        if by_compact.get(float) is _q and all(u is _identity for u in others):
            # A measured float or an atom (a timer or None): the rounding written out, the rest kept.
            kept = tuple(t for t, u in by_compact.items() if u is _identity)

            def measured_inline(var: str, scope: dict[str, Any]) -> list[str]:
                key = f"_kept{len(scope)}"
                scope[key], scope[f"{key}_u"] = kept, unpack
                return [f"if type({var}) is float:", f"    {var} = {_q_source(var)}",
                        f"elif type({var}) not in {key}:", f"    {var} = {key}_u({var})"]

            codec.unpack = _set_inline(
                lambda c: _q(c) if type(c) is float else c if type(c) in kept else unpack(c), measured_inline)
    codec.compact_types = ()
    codec.packs = codec.pack is not _identity
    return codec


# ----- containers --------------------------------------------------------------------------


def _sequence_codec(container: type, item: Codec) -> Codec:
    name = f"{container.__name__}[{item.name}]"
    schema = {"type": "array", "items": item.schema}
    if container is frozenset:
        schema["uniqueItems"] = True
    make = container if container is not frozenset else frozenset
    allowed = (list, tuple, frozenset, set) if container is frozenset else (list, tuple)

    def check(v: Any) -> bool:
        return isinstance(v, allowed)

    def to_json(v: Any) -> list[Any]:
        if not isinstance(v, allowed):
            raise _refuse(name, v)
        out = []
        for i, x in enumerate(sorted(v) if container is frozenset else v):
            try:
                out.append(item.to_json(x))
            except DeclarationError as exc:
                raise exc.inside(f"[{i}]") from None
        return out

    def from_json(d: Any) -> Any:
        if type(d) is not list:
            raise _refuse("JSON array", d)
        return make(item.from_json(x) for x in d)

    pack, unpack = _items_packer(item, make)
    codec = Codec(name, schema, check=check, json_check=lambda d: type(d) is list, to_json=to_json,
                  from_json=from_json, pack=pack, unpack=unpack, empty=make(), py_types=(list, tuple))
    codec.optional = pack is _plain_items
    codec.compact_check = _is_sequence
    codec.compact_types = ()  # a tuple, as a record's: a union checks
    return codec


def _items_packer(item: Codec, make: Callable[[Any], Any]) -> tuple[Callable[[Any], Any], Callable[[Any], Any]]:
    """pack/unpack of a sequence of ``item``s: columns of doubles for dataclasses with floats."""
    columns = _COLUMNS.get(item)
    if columns is not None:
        return columns(make)
    if item.pack is tuple:  # whole NamedTuples: plain tuples, but only where the sequence is a field of its own
        return _plain_items, _items_unpacker(item.unpack, make)
    if not item.packs:  # a list or tuple of atoms is kept as it is (pickled with its frame)
        return _identity, _items_unpacker(item.unpack, make)
    pack = functools.partial(_packed_items, item.pack)  # a dict of such sequences maps it in C
    return pack, _items_unpacker(item.unpack, make)


def _items_unpacker(unpack_item: Callable[[Any], Any], make: Callable[[Any], Any]) -> Callable[[Any], Any]:
    """A sequence's unpack: ``make`` of its items unpacked (written out in a record's unpack)."""
    if unpack_item is _identity:
        return make  # (a C call: nothing to write out)

    def unpack(c: Any) -> Any:
        return make(map(unpack_item, c))

    def items_inline(var: str, scope: dict[str, Any]) -> list[str]:
        key = f"_items{len(scope)}"
        scope[key], scope[f"{key}_u"] = make, unpack_item
        return [f"{var} = {key}(map({key}_u, {var}))"]

    return _set_inline(unpack, items_inline)


def _packed_items(pack_item: Callable[[Any], Any], v: Any) -> list[Any]:
    return list(map(pack_item, v))


def _plain_items(v: Any) -> tuple[Any, ...]:
    """A sequence of NamedTuples as plain tuples (a NamedTuple pickles through a Python call).
    Optional (``Codec.optional``): the sequence kept as it is reads back the same, so a record
    holding such sequences (a DebugRecord's points) keeps them as they are, its own pack a C
    call (the live ones are plain tuples already)."""
    return tuple(map(tuple, v))


@functools.cache
def _packer(count: int) -> Callable[..., bytes]:
    """Packs ``count`` floats into bytes (8 a float: a third of a tuple's memory, and quick)."""
    return struct.Struct(f"{count}d").pack


_EMPTY_BYTES = b""


def _columns_for(cls: type, fields: Sequence[tuple[FieldInfo, Codec]]) -> Callable[..., Any]:
    """Sequences of a dataclass with float fields, by column: (a tuple per other field, the
    doubles of every item packed). Every step is one C call over the items (attrgetter, map,
    struct): the robots of a frame are packed without a Python call per robot."""
    floaty = [f.name for f, c in fields if c.floaty]
    n_floaty = len(floaty)
    get_floats = attrgetter(*floaty)
    others = [(attrgetter(f.name), c.pack if c.packs else None) for f, c in fields if not c.floaty]
    # Where each field comes from on the way back: (from the doubles?, position, how): the
    # doubles' column rounded, exact or as a bool, or another field's column unpacked.
    plan = []
    fi = oi = 0
    for _, c in fields:
        if c.floaty:
            plan.append((True, fi, "bool" if c.name == "bool" else "exact" if c.unpack is _identity else "rounded"))
            fi += 1
        else:
            plan.append((False, oi, c.unpack))
            oi += 1
    single_float = n_floaty == 1
    any_exact = any(p[0] and p[2] != "rounded" for p in plan)

    # pack, written for the type (no loop over the columns in Python): (a tuple per other
    # field, the doubles); ``pack.for_dict`` packs a dict of them as (its keys, that).
    scope: dict[str, Any] = {"packer": _packer, "chain": chain.from_iterable, "get_floats": get_floats,
                             "EMPTY": _EMPTY_BYTES}
    columns = []
    for k, (get, p) in enumerate(others):
        scope[f"g{k}"] = get
        if p is None:
            columns.append(f"tuple(map(g{k}, items)), ")
        else:
            scope[f"p{k}"] = p
            columns.append(f"tuple(map(p{k}, map(g{k}, items))), ")
    doubles = "packer(n)(*map(get_floats, items))" if single_float else "packer(n)(*chain(map(get_floats, items)))"
    packed = f"({''.join(columns)}), ({doubles} if n else EMPTY)"
    exec(  # noqa: S102 (the source is ours, from the declaration)
        "def pack(v):\n"
        "    items = v if type(v) is list or type(v) is tuple else list(v)\n"
        f"    n = len(items) * {n_floaty}\n"
        f"    return {packed}\n"
        "def pack_dict(v):\n"
        "    items = list(v.values())\n"
        f"    n = len(items) * {n_floaty}\n"
        f"    return tuple(v), ({packed})\n", scope)
    pack = scope["pack"]
    pack.for_dict = scope["pack_dict"]

    def build(make: Callable[[Any], Any]) -> tuple[Callable[[Any], Any], Callable[[Any], Any]]:

        def unpack(c: tuple[tuple[Any, ...], bytes]) -> Any:
            # Column by column, each one array or map call: no Python frame per item and field.
            columns, packed = c
            if not packed:
                return make(())
            doubles = np.frombuffer(packed, dtype=np.float64).reshape(-1, n_floaty)
            rounded = _rounded(doubles).T.tolist()
            exact = doubles.T.tolist() if any_exact else rounded
            values: list[Any] = []
            for from_floats, k, how in plan:
                if not from_floats:
                    values.append(columns[k] if how is _identity else map(how, columns[k]))
                elif how == "rounded":
                    values.append(rounded[k])
                else:
                    values.append(exact[k] if how == "exact" else map(bool, exact[k]))
            return make(list(map(cls, *values)))

        return pack, unpack

    return build


def _rounded(doubles: np.ndarray) -> np.ndarray:
    """Doubles to 6 decimals as :func:`_q` rounds each (numpy's round is the same rint of v * 1e6,
    / 1e6; + 0.0 makes a negative zero positive, as Python's round does), huge and non-finite
    values as they are."""
    return np.where(np.abs(doubles) < 1e12, np.round(doubles, 6) + 0.0, doubles)


_COLUMNS: dict[Codec, Callable[..., Any]] = {}


def _fixed_tuple_codec(items: tuple[Codec, ...]) -> Codec:
    name = f"tuple[{', '.join(c.name for c in items)}]"
    n = len(items)
    schema = {"type": "array", "prefixItems": [c.schema for c in items], "minItems": n, "maxItems": n}

    def check(v: Any) -> bool:
        return isinstance(v, tuple | list) and len(v) == n and all(c.check(x) for c, x in zip(items, v, strict=True))

    def to_json(v: Any) -> list[Any]:
        if not isinstance(v, tuple | list) or len(v) != n:
            raise _refuse(name, v)
        out = []
        for i, (c, x) in enumerate(zip(items, v, strict=True)):
            try:
                out.append(c.to_json(x))
            except DeclarationError as exc:
                raise exc.inside(f"[{i}]") from None
        return out

    def from_json(d: Any) -> tuple[Any, ...]:
        if type(d) is not list or len(d) != n:
            raise _refuse(name, d)
        return tuple(c.from_json(x) for c, x in zip(items, d, strict=True))

    def json_check(d: Any) -> bool:
        return type(d) is list and len(d) == n and all(c.json_check(x) for c, x in zip(items, d, strict=True))

    codec = Codec(name, schema, check=check, json_check=json_check, to_json=to_json, from_json=from_json)
    packs = [c.pack for c in items]
    unpacks = [c.unpack for c in items]
    if any(c.packs for c in items):
        codec.pack = lambda v: tuple([p(x) for p, x in zip(packs, v, strict=True)])
        codec.packs = True
        codec.compact_check = _is_tuple
    if any(u is not _identity for u in unpacks):
        codec.unpack = lambda c: tuple([u(x) for u, x in zip(unpacks, c, strict=True)])
    return codec


def _dict_codec(key: Codec, value: Codec) -> Codec:
    name = f"dict[{key.name}, {value.name}]"
    if key.name not in ("int", "str"):
        raise TypeError(f"{name}: keys must be int or str (JSON object keys)")
    int_keys = key.name == "int"
    schema: dict[str, Any] = {"type": "object", "additionalProperties": value.schema}
    if int_keys:
        schema["propertyNames"] = {"pattern": "^-?[0-9]+$"}

    def check(v: Any) -> bool:
        return type(v) is dict or isinstance(v, Mapping)

    def to_json(v: Any) -> dict[str, Any]:
        if not check(v):
            raise _refuse(name, v)
        out = {}
        for k, x in v.items():
            if not key.check(k):
                raise DeclarationError(f"[{k!r}]", f"key {k!r} is not a {key.name}")
            try:
                out[str(k)] = value.to_json(x)
            except DeclarationError as exc:
                raise exc.inside(f"[{k!r}]") from None
        return out

    def from_json(d: Any) -> dict[Any, Any]:
        if type(d) is not dict:
            raise _refuse("JSON object", d)
        return {(int(k) if int_keys else k): value.from_json(x) for k, x in d.items()}

    codec = Codec(name, schema, check=check, json_check=lambda d: type(d) is dict, to_json=to_json,
                  from_json=from_json, empty={}, py_types=(dict,))
    codec.compact_check = lambda c: type(c) is dict or type(c) is tuple
    codec.compact_types = (dict,) if value not in _COLUMNS else ()
    pack_value, unpack_value = value.pack, value.unpack
    if value in _COLUMNS:  # values with float fields: (keys, columns), as a sequence of them
        pack_values, unpack_values = _items_packer(value, tuple)

        def unpack(c: Any) -> dict[Any, Any]:
            return dict(zip(c[0], unpack_values(c[1]), strict=True))

        codec.pack, codec.unpack = pack_values.for_dict, unpack  # (tuple(v), pack_values(list(v.values())))
    elif isinstance(pack_value, functools.partial) and pack_value.func is _packed_items:
        # Sequences of records (skill rows per robot): every step a C call, no Python frame a robot.
        by_item = functools.partial(map, pack_value.args[0])
        codec.pack = lambda v: dict(zip(v, map(list, map(by_item, v.values())), strict=True))
        codec.unpack = lambda c: {k: unpack_value(x) for k, x in c.items()}
    elif value.packs:
        codec.pack = lambda v: dict(zip(v, map(pack_value, v.values()), strict=True))
        codec.unpack = lambda c: {k: unpack_value(x) for k, x in c.items()}
    elif unpack_value is _any_unpack:  # free-form values (exposed_values): the rounding written out
        codec.unpack = _set_inline(
            lambda c: {k: _q(x) if type(x) is float else x for k, x in c.items()},
            lambda var, _scope: [f"{var} = {{k: ({_q_source('x')}) if type(x) is float else x "
                                 f"for k, x in {var}.items()}}"])
    elif unpack_value is not _identity:  # kept as it is (pickled with its frame)
        codec.unpack = lambda c: {k: unpack_value(x) for k, x in c.items()}
    else:
        codec.unpack = dict
    codec.packs = codec.pack is not _identity
    return codec


# ----- dataclasses -------------------------------------------------------------------------


def wire_name(f: FieldInfo) -> str:
    """A field's key in JSON: its name (a declaration may rename it with ``metadata["json"]``)."""
    return f.metadata.get("json", f.name)


def field_codec(f: FieldInfo) -> Codec:
    return codec_for(f.type, exact=bool(f.metadata.get("exact", False)))


def _record_codec(cls: type) -> Codec:
    fields = [(f, field_codec(f)) for f in declared_fields(cls) if f.metadata.get("recorded", True)]
    wires = [wire_name(f) for f, _ in fields]
    properties = {}
    for (f, c), wire in zip(fields, wires, strict=True):
        prop = dict(c.schema)
        if f.metadata.get("doc"):
            prop["description"] = f.metadata["doc"]
        properties[wire] = prop
    required = [wire for (f, _), wire in zip(fields, wires, strict=True) if not f.metadata.get("held")]
    schema: dict[str, Any] = {"type": "object", "title": cls.__name__, "properties": properties, "required": required}
    if _doc(cls):
        schema["description"] = _doc(cls)
    getters = [(f.name, wire, c.to_json) for (f, c), wire in zip(fields, wires, strict=True)]
    readers = [(f.name, wire, c.from_json, f.default) for (f, c), wire in zip(fields, wires, strict=True)]
    # The compact form leaves out the held fields (its history keeps them where they change).
    fields = [(f, c) for f, c in fields if not f.metadata.get("held")]
    names = [f.name for f, _ in fields]

    positional = _is_namedtuple(cls)  # a NamedTuple packs plain tuples too (a DebugDraw's points)
    every = tuple(cls._fields) if positional else ()  # type: ignore[attr-defined]
    whole = positional and tuple(names) == every  # a NamedTuple kept whole (else its kept fields, by position)
    get_all: Callable[[Any], Any] = (
        tuple if whole else itemgetter(*map(every.index, names)) if positional else attrgetter(*names)
    )
    single = len(names) == 1 and not whole
    places = [every.index(n) for n, _, _ in getters] if positional else []

    def check(v: Any) -> bool:
        if positional:
            return isinstance(v, tuple) and len(v) == len(every)
        return all(hasattr(v, n) for n in names)

    def to_json(v: Any) -> dict[str, Any]:
        if positional and not check(v):
            raise _refuse(cls.__name__, v)
        got = v if positional else None
        out = {}
        for i, (n, wire, enc) in enumerate(getters):
            try:
                out[wire] = enc(got[places[i]] if got is not None else getattr(v, n))
            except AttributeError:
                raise DeclarationError(n, f"{type(v).__name__} has no {n} (declared in {cls.__name__})") from None
            except DeclarationError as exc:
                raise exc.inside(n) from None
        return out

    def from_json(d: Any, extra: Mapping[str, Any] | None = None) -> Any:
        """``extra``: the fields that are not recorded (a marker's index in its history)."""
        if type(d) is not dict:
            raise _refuse(f"JSON object ({cls.__name__})", d)
        values = dict(extra) if extra else {}
        for n, wire, dec, default in readers:
            if wire in d:
                try:
                    values[n] = dec(d[wire])
                except DeclarationError as exc:
                    raise exc.inside(n) from None
            elif default is not dataclasses.MISSING:
                values[n] = default  # a file from before the field was declared
            else:
                raise DeclarationError(n, f"missing from a {cls.__name__}")
        return cls(**values)

    codec = Codec(cls.__name__, schema, check=check, json_check=lambda d: type(d) is dict, to_json=to_json,
                  from_json=from_json)
    if all(c.floaty for _, c in fields):
        # All numbers: kept as a tuple of them (the ball), or columns in a sequence (robots); a
        # NamedTuple (a path's point) as the tuple it is.
        codec.pack = _identity if whole else (lambda v: (get_all(v),)) if single else get_all
        codec.unpack = _record_unpacker(cls, names, [bool if c.name == "bool" else c.unpack for _, c in fields],
                                        positional)
    else:
        packing = [(i, c.pack) for i, (_, c) in enumerate(fields) if c.packs and not c.optional]
        unpacks2 = [c.unpack for _, c in fields]

        def pack(v: Any) -> tuple[Any, ...]:
            got = (get_all(v),) if single else get_all(v)
            if not packing:
                return got
            out = list(got)
            for i, p in packing:
                out[i] = p(out[i])
            return tuple(out)

        # A NamedTuple whose fields keep as they are is kept as a plain tuple of them, ``tuple``
        # (a C call: a NamedTuple pickles through its Python ``__getnewargs__``, a Python call
        # each); in a sequence it is kept as it is (see _items_packer).
        if not packing:  # the attribute getter alone (no Python frame in the hot path)
            codec.pack = tuple if whole else (lambda v: (get_all(v),)) if single else get_all
        else:
            codec.pack = pack
        codec.unpack = _record_unpacker(cls, names, unpacks2, positional)
    codec.packs = codec.pack is not _identity
    codec.compact_check = _is_tuple
    keys_only = all(c.schema.get("type") in ("integer", "string") for _, c in fields if not c.floaty)
    if any(c.floaty for _, c in fields) and keys_only and not positional:
        _COLUMNS[codec] = _columns_for(cls, fields)
    return codec


def _record_unpacker(cls: type, names: Sequence[str], unpacks: Sequence[Callable[[Any], Any]],
                     positional: bool) -> Callable[[Any], Any]:
    """A record from its compact tuple (the values of ``names``), by a function written for the
    type (as dataclasses writes ``__init__``): each field's unpack called only where it does
    something; a NamedTuple made as the tuple it is (without its Python ``__new__``); a frozen
    dataclass with slots and no ``__post_init__`` filled slot by slot (its ``__init__`` goes
    through ``object.__setattr__`` for every field), its other fields (held, not recorded) set
    to their defaults."""
    scope: dict[str, Any] = {"cls": cls, "new": tuple.__new__, "make": object.__new__, "_q": _q}
    prelude: list[str] = []  # the fields whose unpack is written out, each into its local x<i>
    values = []
    for i, u in enumerate(unpacks):
        if u is _identity:
            values.append(f"c[{i}]")
        elif (inline := _inline(u)) is not None:
            prelude += [f"x{i} = c[{i}]", *inline(f"x{i}", scope)]
            values.append(f"x{i}")
        else:
            scope[f"u{i}"] = u
            values.append(f"u{i}(c[{i}])")
    params = getattr(cls, "__dataclass_params__", None)
    fillable = (params is not None and params.frozen and "__slots__" in cls.__dict__
                and not hasattr(cls, "__post_init__")
                and all(f.name in names or f.default is not dataclasses.MISSING
                        or f.default_factory is not dataclasses.MISSING for f in dataclasses.fields(cls)))
    signature = "c"
    if positional:  # every field in its place: a kept one from ``c``, the others their defaults
        # (parameters: a caller may pass them, in declared order: a skill row's held values)
        given = dict(zip(names, values, strict=True))
        defaults = cls._field_defaults  # type: ignore[attr-defined]
        placed = []
        for i, n in enumerate(cls._fields):  # type: ignore[attr-defined]
            if n not in given:
                scope[f"d{i}"] = defaults[n]
                signature += f", d{i}=d{i}"
            placed.append(given.get(n, f"d{i}"))
        source = f"    return new(cls, ({', '.join(placed)},))\n"
    elif fillable:
        lines = ["    o = make(cls)"]
        given = dict(zip(names, values, strict=True))
        for i, f in enumerate(dataclasses.fields(cls)):
            scope[f"s{i}"] = cls.__dict__[f.name].__set__
            if f.name in given:
                lines.append(f"    s{i}(o, {given[f.name]})")
            elif f.default is not dataclasses.MISSING:
                scope[f"d{i}"] = f.default
                lines.append(f"    s{i}(o, d{i})")
            else:
                scope[f"d{i}"] = f.default_factory
                lines.append(f"    s{i}(o, d{i}())")
        source = "\n".join(lines) + "\n    return o\n"
    else:
        source = f"    return cls({', '.join(values)})\n"
    source = "".join(f"    {line}\n" for line in prelude) + source
    exec(f"def unpack({signature}):\n" + source, scope)  # noqa: S102 (the source is ours, from the declaration)
    return scope["unpack"]


# ----- the entry point ---------------------------------------------------------------------


@functools.cache
def codec_for(tp: Any, *, exact: bool = False) -> Codec:
    """The codec of a type annotation (cached: one per type)."""
    if tp is float:
        return _float_codec(exact)
    if tp is bool:
        return _exact_type_codec(bool, "boolean", False, floaty=True)
    if tp is int:
        return _exact_type_codec(int, "integer", 0)
    if tp is str:
        return _exact_type_codec(str, "string", "")
    if tp is None or tp is type(None):
        return _none_codec()
    if tp is Any:
        return _any_codec()
    if isinstance(tp, type) and issubclass(tp, enum.Enum):
        return _enum_codec(tp)
    if isinstance(tp, type) and (dataclasses.is_dataclass(tp) or _is_namedtuple(tp)):
        return _record_codec(tp)
    origin = typing.get_origin(tp)
    args = typing.get_args(tp)
    if origin is typing.Union or origin is types.UnionType:
        return _union_codec(tuple(codec_for(a, exact=exact) for a in args))
    if origin is tuple and len(args) == 2 and args[1] is Ellipsis:
        return _sequence_codec(tuple, codec_for(args[0], exact=exact))
    if origin is tuple:
        return _fixed_tuple_codec(tuple(codec_for(a, exact=exact) for a in args))
    if origin is list:
        return _sequence_codec(list, codec_for(args[0], exact=exact))
    if origin is frozenset:
        return _sequence_codec(frozenset, codec_for(args[0], exact=exact))
    if origin is dict:
        return _dict_codec(codec_for(args[0]), codec_for(args[1], exact=exact))
    raise TypeError(f"no codec for the annotation {tp!r}: declare the field with a supported type")
