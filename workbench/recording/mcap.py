"""Saving a history to MCAP and loading it back: topics, schemas and messages, all derived.

Files are MCAP (https://mcap.dev) with JSON messages and a JSON schema per channel, so
Foxglove and PlotJuggler open them too; chunks are zstd-compressed. The topics are those the
fields of :class:`~workbench.runtime.frame.Frame` name in their metadata, plus
``/markers``; each message holds the frame's ``frame_number`` and ``time_s`` and the topic's
fields by name, and each schema is generated from the same declaration
(:mod:`workbench.recording.codec`). The file's metadata record ``skill_workbench`` holds the
fields of :class:`~workbench.recording.frame.RecordingMeta` (strings as they are, other
values as JSON), plus ``frames`` and ``reproduce``. A skill row's held fields (its code
version) are in a robot's first row of the skill and where they change; the reader carries
them on to the rows without them.

:func:`load_recording` reads a file back; a truncated, foreign, older or newer file raises
:class:`RecordingError` naming the file and why. A value that does not match its declared type
is refused when written (RecordingError naming the frame, topic and field).
"""

from __future__ import annotations

import dataclasses
import json
import os
import stat
import struct
import tempfile
import zlib
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from workbench.recording.codec import (
    NO_EMPTY,
    Codec,
    DeclarationError,
    codec_for,
    declared_fields,
    field_codec,
    wire_name,
)
from workbench.recording.errors import RecordingError
from workbench.recording.frame import FORMAT_VERSION, Marker, RecordingMeta
from workbench.recording.history import History, Recording, held_values, pack_frame, unpack_frame
from workbench.runtime.frame import Frame, SkillRecord

__all__ = ["METADATA_NAME", "TOPICS", "Topic", "load_recording", "save_recording"]

METADATA_NAME = "skill_workbench"
PROFILE = "skill-workbench"
SCHEMA_PREFIX = "skill_workbench."
MARKERS = "/markers"
# What a recording file may be: two minutes of 12 robots is about 11 MB.
MAX_RECORDING_BYTES = 500_000_000
MAX_RECORD_BYTES = 64 * 1024 * 1024  # one MCAP record (a chunk unpacked): ours are 4 MB
MAX_UNPACKED_BYTES = 2_000_000_000
CHUNK_SIZE_BYTES = 4 * 1024 * 1024  # bigger chunks compress better; a minute of 12 robots is ~2 chunks
_JSON_SCHEMA = "https://json-schema.org/draft/2020-12/schema"


@dataclass(frozen=True, slots=True)
class Topic:
    """One MCAP channel: its topic, the declared fields its messages hold, its JSON schema.

    ``fields`` are (field name, JSON key, codec): the frame's head (``frame_number``,
    ``time_s``) first, then the fields whose metadata names this topic."""

    topic: str
    schema_name: str
    fields: tuple[tuple[str, str, Codec], ...]
    schema: dict[str, Any]
    head: int = 0  # how many of ``fields`` are the frame's head


def _schema_name(topic: str) -> str:
    return "".join(part.capitalize() for part in topic.strip("/").split("_"))


def _topic(topic: str, fields: list[Any], doc: str, *, head: int = 0) -> Topic:
    entries = tuple((f.name, wire_name(f), field_codec(f)) for f in fields)
    properties = {}
    for f, (_, wire, codec) in zip(fields, entries, strict=True):
        prop = dict(codec.schema)
        if f.metadata.get("doc"):
            prop["description"] = f.metadata["doc"]
        properties[wire] = prop
    name = _schema_name(topic)
    schema = {
        "$schema": _JSON_SCHEMA,
        "type": "object",
        "title": name,
        "description": doc,
        "properties": properties,
        "required": list(properties),
    }
    return Topic(topic, SCHEMA_PREFIX + name, entries, schema, head)


def _topics() -> dict[str, Topic]:
    recorded = [f for f in declared_fields(Frame) if f.metadata.get("recorded", True)]
    head = [f for f in recorded if "topic" not in f.metadata]
    grouped: dict[str, list[Any]] = {}
    for f in recorded:
        if "topic" in f.metadata:
            grouped.setdefault(f.metadata["topic"], []).append(f)
    out = {}
    for topic, fields in grouped.items():
        doc = "; ".join(f"{f.name}: {f.metadata['doc']}" for f in fields if f.metadata.get("doc"))
        out[topic] = _topic(topic, head + fields, doc, head=len(head))
    marker_fields = [f for f in declared_fields(Marker) if f.metadata.get("recorded", True)]
    out[MARKERS] = _topic(MARKERS, marker_fields, codec_for(Marker).schema.get("description", ""))
    return out


TOPICS: dict[str, Topic] = _topics()
_FRAME_TOPICS = tuple(t for name, t in TOPICS.items() if name != MARKERS)
_MARKER_CODEC = codec_for(Marker)
# The skill rows' held fields (their code version) are written where they change: in a robot's
# first row of a skill and where the value differs from that robot's previous row of it.
_SKILLS = next(f for f in declared_fields(Frame) if f.name == "skills")
_SKILLS_TOPIC, _SKILLS_WIRE = _SKILLS.metadata["topic"], wire_name(_SKILLS)
_HELD_WIRES = tuple(wire_name(f) for f in declared_fields(SkillRecord) if f.metadata.get("held"))
_NAME_WIRE = wire_name(next(f for f in declared_fields(SkillRecord) if f.name == "name"))


def _leave_out_held(skills: dict[str, Any], written: dict[tuple[str, Any], tuple[Any, ...]]) -> None:
    """Drop from the rows (JSON) the held values equal to those written last for the robot and skill."""
    for rid, rows in skills.items():
        for row in rows:
            key = (rid, row[_NAME_WIRE])
            values = tuple(row[w] for w in _HELD_WIRES)
            if written.get(key) == values:
                for w in _HELD_WIRES:
                    del row[w]
            else:
                written[key] = values


def _carry_held(skills: Any, last: dict[tuple[str, Any], dict[str, Any]]) -> None:
    """Fill in the rows (JSON) without held values from that robot's previous row of the skill
    (files written before they were held have them in every row)."""
    if type(skills) is not dict:
        return  # refused by the reader, with the field named
    for rid, rows in skills.items():
        if type(rows) is not list:
            continue
        for row in rows:
            if type(row) is not dict:
                continue
            seen = last.setdefault((rid, row.get(_NAME_WIRE)), {})
            for w in _HELD_WIRES:
                if w in row:
                    seen[w] = row[w]
                elif w in seen:
                    row[w] = seen[w]


# ----- saving ----------------------------------------------------------------------------


def _frame_messages(frame: Frame, written: dict[tuple[str, Any], tuple[Any, ...]]
                    ) -> Iterator[tuple[str, dict[str, Any]]]:
    """The messages of one frame, by topic (JSON-ready dicts); a topic whose fields are all
    empty this frame has none. ``written``: the skill rows' held values written so far (see
    ``_leave_out_held``), updated."""
    for topic in _FRAME_TOPICS:
        fields = topic.fields
        values = [getattr(frame, name) for name, _, _ in fields]
        head = topic.head
        if all(v == c.empty for v, (_, _, c) in zip(values[head:], fields[head:], strict=True)):
            continue
        body = {}
        for v, (name, wire, codec) in zip(values, fields, strict=True):
            try:
                body[wire] = codec.to_json(v)
            except DeclarationError as exc:
                raise exc.inside(f"{topic.topic} {name}") from None
        if topic.topic == _SKILLS_TOPIC:
            _leave_out_held(body[_SKILLS_WIRE], written)
        yield topic.topic, body


def _meta_record(meta: RecordingMeta, history: History) -> dict[str, str]:
    """The MCAP metadata record: every value a string (strings as they are, others as JSON)."""
    out = {}
    for f in declared_fields(RecordingMeta):
        value = getattr(meta, f.name)
        codec = field_codec(f)
        out[f.name] = value if codec.name == "str" else json.dumps(codec.to_json(value), sort_keys=True)
    out["frames"] = str(len(history))
    out["reproduce"] = meta.reproduce
    return out


def _read_meta(m: dict[str, str]) -> RecordingMeta:
    values = {}
    for f in declared_fields(RecordingMeta):
        if f.name not in m:
            if f.default is dataclasses.MISSING:
                raise KeyError(f"metadata {f.name}")
            values[f.name] = f.default
            continue
        codec = field_codec(f)
        values[f.name] = m[f.name] if codec.name == "str" else codec.from_json(json.loads(m[f.name]))
    return RecordingMeta(**values)


def save_recording(history: History, path: str | os.PathLike[str]) -> Path:
    """Write ``history`` to an MCAP file at ``path`` (via a temporary file: never half-written)."""
    from mcap.writer import CompressionType, Writer

    target = Path(path)
    if history.meta is None or not len(history):
        raise RecordingError(target, "nothing recorded yet")
    meta = history.meta
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as stream:
            writer = Writer(stream, chunk_size=CHUNK_SIZE_BYTES, compression=CompressionType.ZSTD)
            writer.start(profile=PROFILE, library=f"skill-workbench {meta.workbench_version}")
            try:
                writer.add_metadata(METADATA_NAME, _meta_record(meta, history))
            except DeclarationError as exc:
                raise RecordingError(target, f"metadata {exc} (a bug: please report it)") from None
            channels = {}
            for topic in TOPICS.values():
                schema_id = writer.register_schema(topic.schema_name, "jsonschema", json.dumps(topic.schema).encode())
                channels[topic.topic] = writer.register_channel(topic.topic, "json", schema_id)
            dumps = json.JSONEncoder(separators=(",", ":"), check_circular=False).encode
            first = history._first_seq
            markers_by_index: dict[int, list[Marker]] = {}
            for m in history._markers:
                markers_by_index.setdefault(m.index - first, []).append(m)
            written: dict[tuple[str, Any], tuple[Any, ...]] = {}
            for i, packed in enumerate(history._frames):
                frame = unpack_frame(packed, i)
                fn = frame.frame_number
                ns = round(frame.time_s * 1e9)
                try:
                    for topic, message in _frame_messages(frame, written):
                        writer.add_message(channels[topic], ns, dumps(message).encode(), ns, sequence=fn)
                    for m in markers_by_index.get(i, ()):
                        body = _MARKER_CODEC.to_json(m)
                        writer.add_message(channels[MARKERS], ns, dumps(body).encode(), ns, sequence=fn)
                except DeclarationError as exc:  # a value its declaration does not allow
                    raise RecordingError(target, f"frame {fn}, {exc} (not the declared type)") from None
                except (TypeError, ValueError) as exc:
                    raise RecordingError(target, f"frame {fn}: {exc} (a bug: please report it)") from exc
            writer.finish()
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


# ----- loading ---------------------------------------------------------------------------


def load_recording(path: str | os.PathLike[str]) -> Recording:
    """Read a recording saved by :func:`save_recording`.

    RecordingError (file and reason) for a missing, truncated or foreign file, or one from
    another format version; never another exception for bad input.
    """
    from mcap.exceptions import EndOfFile, McapError
    from mcap.records import Channel, Footer, Message, Metadata
    from mcap.stream_reader import StreamReader

    p = Path(path)
    try:
        info = os.stat(p)
        if not stat.S_ISREG(info.st_mode):  # a FIFO would block the open forever
            kind = "a folder" if stat.S_ISDIR(info.st_mode) else "not a regular file"
            raise RecordingError(p, f"is {kind}, not a recording")
        if info.st_size > MAX_RECORDING_BYTES:
            raise RecordingError(p, f"is {info.st_size / 1e6:.0f} MB; the limit is {MAX_RECORDING_BYTES / 1e6:.0f} MB")
        with p.open("rb") as stream:
            head = stream.read(8)
            if head != b"\x89MCAP0\r\n":
                raise RecordingError(p, "not an MCAP file (not a Skill Workbench recording)")
            stream.seek(0)
            meta_record: dict[str, str] | None = None
            topics: dict[int, str] = {}
            messages: list[tuple[str, bytes]] = []
            ended = False
            for record in _bounded_records(
                StreamReader(stream, validate_crcs=True, emit_chunks=True, record_size_limit=MAX_RECORD_BYTES), p
            ):
                if isinstance(record, Message):
                    messages.append((topics.get(record.channel_id, ""), record.data))
                elif isinstance(record, Channel):
                    topics[record.id] = record.topic
                elif isinstance(record, Metadata) and record.name == METADATA_NAME:
                    meta_record = dict(record.metadata)
                elif isinstance(record, Footer):
                    ended = True
    except RecordingError:
        raise
    except FileNotFoundError:
        raise RecordingError(p, "no such file") from None
    except IsADirectoryError:
        raise RecordingError(p, "is a folder, not a recording") from None
    except PermissionError:
        raise RecordingError(p, "not readable (permission denied)") from None
    except (EndOfFile, EOFError):
        raise RecordingError(p, "truncated MCAP file (it ends in the middle of a record)") from None
    except (McapError, struct.error, zlib.error, ValueError, KeyError, IndexError, MemoryError) as exc:
        raise RecordingError(p, f"truncated or damaged MCAP file ({_why(exc)})") from None
    except Exception as exc:  # zstd errors and the like: bad input, not a bug of ours to show as a traceback
        raise RecordingError(p, f"truncated or damaged MCAP file ({_why(exc)})") from None
    if not ended:
        raise RecordingError(p, "truncated MCAP file (it ends before its footer)")
    if meta_record is None:
        raise RecordingError(p, "an MCAP file, but not a Skill Workbench recording (no skill_workbench metadata)")
    try:
        version = int(meta_record.get("format_version", ""))
    except ValueError:
        raise RecordingError(p, f"bad format_version {meta_record.get('format_version')!r}") from None
    writer = meta_record.get("workbench_version", "?")
    if version > FORMAT_VERSION:
        raise RecordingError(
            p,
            f"recording format {version} is newer than this workbench reads ({FORMAT_VERSION}); "
            f"it was written by skill-workbench {writer}: upgrade to open it",
        )
    if version < FORMAT_VERSION:
        raise RecordingError(
            p,
            f"recording format {version} is older than this workbench reads ({FORMAT_VERSION}); "
            f"it was written by skill-workbench {writer}: record it again (reproduce: "
            f"{meta_record.get('reproduce', '?')})",
        )
    try:
        meta = _read_meta(meta_record)
        frames, markers = _read_frames(messages)
    except (KeyError, ValueError, TypeError, IndexError, AttributeError, RecursionError) as exc:
        raise RecordingError(p, f"damaged recording ({_why(exc)})") from None
    if not frames:
        raise RecordingError(p, "the recording has no frames")
    return Recording(meta, frames, markers, path=p)


def _bounded_records(reader: Any, path: Path) -> Iterator[Any]:
    """The reader's records with every chunk unpacked here, after checking the size it declares:
    no chunk above MAX_RECORD_BYTES, no more than MAX_UNPACKED_BYTES in all (a zstd bomb of a
    hundred kilobytes once unpacked to 850 MB before it was refused)."""
    from mcap.records import Chunk
    from mcap.stream_reader import breakup_chunk

    unpacked = 0
    for record in reader.records:
        if isinstance(record, Chunk):
            unpacked += record.uncompressed_size
            if record.uncompressed_size > MAX_RECORD_BYTES or unpacked > MAX_UNPACKED_BYTES:
                raise RecordingError(
                    path, f"unpacks to more than {MAX_UNPACKED_BYTES / 1e6:.0f} MB (a damaged or hostile file?)"
                )
            yield from breakup_chunk(record, validate_crc=True)
        else:
            yield record


def _why(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0]}" if text else type(exc).__name__


def _read_frames(messages: list[tuple[str, bytes]]) -> tuple[list[tuple[Any, ...]], list[Marker]]:
    """Messages back into the compact frames a Recorder keeps (and the markers)."""
    by_frame: dict[int, list[tuple[Topic, dict[str, Any]]]] = {}
    loads = json.loads
    for name, data in messages:
        topic = TOPICS.get(name)
        if topic is None:
            continue  # a channel a later version added: not ours to read
        body = loads(data)
        by_frame.setdefault(body["frame_number"], []).append((topic, body))
    empties = {name: c.empty for t in _FRAME_TOPICS for name, _, c in t.fields}
    frames: list[tuple[Any, ...]] = []
    markers: list[Marker] = []
    last_held: dict[tuple[str, Any], dict[str, Any]] = {}
    held: Any = None
    for seq, fn in enumerate(sorted(by_frame)):
        values = dict(empties)
        for topic, body in by_frame[fn]:
            if topic.topic == MARKERS:
                markers.append(_MARKER_CODEC.from_json(body, {"index": seq}))
                continue
            if topic.topic == _SKILLS_TOPIC:
                _carry_held(body.get(_SKILLS_WIRE), last_held)
            for name, wire, codec in topic.fields:
                if wire not in body:  # a field declared after the file was written: its empty value
                    continue
                try:
                    values[name] = codec.from_json(body[wire])
                except DeclarationError as exc:
                    raise ValueError(f"frame {fn}, {topic.topic} {exc}") from None
        missing = [name for name, v in values.items() if v is NO_EMPTY]
        if missing:
            raise ValueError(f"frame {fn} has no {', '.join(missing)}")
        now = held_values(values["skills"])
        if now != held:  # one table object for the frames it holds for, as a Recorder keeps it
            held = now
        frames.append(pack_frame(held, **values))
    return frames, markers
