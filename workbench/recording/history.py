"""The in-memory history of a run: :class:`History` (what a timeline reads), :class:`Recording`
(a finished one) and :class:`Recorder` (keeps a Session's frames as they happen), with markers.

A frame is kept in the compact form :mod:`workbench.recording.codec` derives from
:class:`~workbench.runtime.frame.Frame`'s declaration: its head (``frame_number``,
``time_s``), one bytes object, the other fields' packed values pickled in declared order
(floats of the world, vision and Destinations packed by column), and the skill rows' held
fields (their code version, ``held`` in the declaration): a table shared by every frame it
holds for, made anew only when a skill's code changes. Frames never change once stored, so a
snapshot shares them. Objects (:class:`Frame`) are built only when a frame
is read; measured values are read to 6 decimals, exactly what the file holds. A history keeps
the last ``RECENT`` frames it built (the live frame the browser draws, which the plot samples
later) and hands them out again instead of building them twice.
"""

from __future__ import annotations

import bisect
import dataclasses
import datetime
import enum
import math
import os
import pickle
import threading
import weakref
from collections import deque
from collections.abc import Iterable, Iterator, Mapping, Sequence
from operator import itemgetter
from pathlib import Path
from typing import Any

from workbench.model.world import Team
from workbench.plays.play import behaviour_keys
from workbench.recording.codec import codec_for, declared_fields, field_codec
from workbench.recording.errors import RecordingError, workbench_version
from workbench.recording.frame import Marker, MarkerKind, RecordingMeta, ValidationInfo
from workbench.runtime.frame import Frame, ParamChange, SkillRecord
from workbench.runtime.runner import Session
from workbench.runtime.skill import Event, EventKind

__all__ = [
    "DEFAULT_MAX_DURATION_S", "HELD", "History", "Recorder", "Recording", "held_values", "live_frame",
    "pack_frame", "pack_frame_value", "unpack_fields", "unpack_frame",
]

DEFAULT_MAX_DURATION_S = 120.0
RECENT = 16  # frames a history keeps as values once read (see History.frame)

# ----- the compact form, derived from the declaration --------------------------------------
#
# A kept frame is (frame_number, time_s, body, held): the frame's head (the fields on no topic)
# as they are, for the timeline's cheap lookups, the other fields' packed values pickled into
# one bytes object, and the held table (shared, never changed once made). Bytes are never
# tracked by the garbage collector (nested tuples are, until a collection of their generation
# has seen every level: a frame's take several), so a full 120 s buffer does not slow its full
# collections; and they take half the memory.

_RECORDED = [f for f in declared_fields(Frame) if f.metadata.get("recorded", True)]
_HEAD = tuple(f.name for f in _RECORDED if "topic" not in f.metadata)
_BODY = tuple((f.name, field_codec(f)) for f in _RECORDED if "topic" in f.metadata)
_BODY_NAMES = tuple(name for name, _ in _BODY)
_BODY_PACKS = tuple(c.pack if c.packs else None for _, c in _BODY)
_BODY_UNPACKS = tuple((name, c.unpack) for name, c in _BODY)
_BODY_BY_NAME = {name: (i, c.unpack) for i, (name, c) in enumerate(_BODY)}
_NUMBER = _HEAD.index("frame_number")
_TIME = _HEAD.index("time_s")
_BLOB = len(_HEAD)  # then the held values
_CHANGES = _BODY_NAMES.index("param_changes")
_EVENTS = _BODY_NAMES.index("events")
# A skill row's held fields (its code version): not in the rows of the blob, but in a table per
# robot and skill name that a frame refers to, one table object shared by every frame it holds for.
HELD = tuple(f.name for f in declared_fields(SkillRecord) if f.metadata.get("held"))
_HELD_FROM = len(SkillRecord._fields) - len(HELD)  # a row's held fields are its last ones: row[_HELD_FROM:]
assert SkillRecord._fields[_HELD_FROM:] == HELD, "SkillRecord's held fields must be declared last"

Held = dict[int, dict[str, tuple[Any, ...]]]  # robot id -> skill name -> the held fields' values
_NO_HELD: dict[str, tuple[Any, ...]] = {}  # a robot without any (never changed)


def held_values(skills: Mapping[int, Sequence[Any]]) -> Held:
    """The held fields' values of skill rows (SkillRecords), per robot and skill name."""
    return {rid: {row.name: row[_HELD_FROM:] for row in rows} for rid, rows in skills.items()}


def pack_frame(held: Held | None = None, **values: Any) -> tuple[Any, ...]:
    """A frame's compact form from its fields' values (live objects or recorded ones, by name):
    :func:`pack_frame_value` of the Frame they make (its ``index`` is not recorded)."""
    return pack_frame_value(Frame(**{"index": 0, **values}), held)


_HEAD_OF = itemgetter(*(Frame._fields.index(name) for name in _HEAD))


def _body_packer() -> Any:
    """The packed body of a Frame, by a function written from the declaration: each field read
    by position and packed where its codec packs (no loop, no call for a field kept as it is)."""
    scope: dict[str, Any] = {}
    values = []
    for i, (name, p) in enumerate(zip(_BODY_NAMES, _BODY_PACKS, strict=True)):
        at = Frame._fields.index(name)
        if p is None:
            values.append(f"f[{at}]")
        else:
            scope[f"p{i}"] = p
            values.append(f"p{i}(f[{at}])")
    exec(f"def pack_body(f):\n    return [{', '.join(values)}]\n", scope)  # noqa: S102 (our own source)
    return scope["pack_body"]


_PACK_BODY = _body_packer()


def pack_frame_value(frame: Frame, held: Held | None = None) -> tuple[Any, ...]:
    """A Frame's compact form (its fields read by position).

    ``held``: the held fields' values in force (a Recorder passes the table it keeps, the same
    object from frame to frame until a skill's code changes); None reads them from the rows."""
    body = _PACK_BODY(frame)
    try:
        blob = pickle.dumps(body, protocol=5)
    except (pickle.PicklingError, TypeError, AttributeError, ValueError):  # a free-form value (exposed_values)
        blob = pickle.dumps(_picklable(body), protocol=5)  # that does not pickle: kept as its JSON reads
    return (*_HEAD_OF(frame), blob, held_values(frame.skills) if held is None else held)


def _picklable(value: Any) -> Any:
    """A packed value with free-form objects made plain (numpy scalars as numbers, Enums as
    their values, anything else as its str): what its JSON reads back as, too."""
    kind = type(value)
    if kind is float or kind is int or kind is str or kind is bool or kind is bytes or value is None:
        return value
    if isinstance(value, tuple | list):
        return (tuple if isinstance(value, tuple) else list)(_picklable(v) for v in value)
    if isinstance(value, frozenset | set):
        return frozenset(_picklable(v) for v in value)
    if isinstance(value, Mapping):  # keys as JSON holds them, but a packed dict's int keys kept
        return {k if type(k) is int or type(k) is str else str(k): _picklable(v) for k, v in value.items()}
    if isinstance(value, enum.Enum):
        return _picklable(value.value)
    for plain in (bool, int, float, str):  # subclasses (numpy's float64 is a float)
        if isinstance(value, plain):
            return plain(value)
    item = getattr(value, "item", None)  # numpy scalars
    if callable(item):
        try:
            return _picklable(item())
        except (TypeError, ValueError):
            pass
    return str(value)


def _body(packed: tuple[Any, ...]) -> list[Any]:
    return pickle.loads(packed[_BLOB])


def unpack_fields(packed: tuple[Any, ...], names: Iterable[str] = _BODY_NAMES) -> dict[str, Any]:
    """Fields of a compact frame (not its head), by name, read as :func:`unpack_frame` reads
    them: each skill row with its held fields from the frame's table."""
    body = _body(packed)
    held = packed[_BLOB + 1]
    return {name: un(body[i]) if i != _SKILLS else _unpack_skills(body[i], held)
            for name in names for i, un in [_BODY_BY_NAME[name]]}


# A compact skill row and its held values (in declared order, the row's last fields) make its
# SkillRecord in one call: the record's unpack takes the fields it does not keep as parameters.
_ROW_UNPACK = codec_for(SkillRecord).unpack
_ROW_NAME = SkillRecord._fields.index("name")  # a compact row keeps the fields before the held ones in place
_SKILLS = _BODY_NAMES.index("skills")


def _unpack_skills(compact: Mapping[int, Sequence[tuple[Any, ...]]], held: Held) -> dict[int, tuple[SkillRecord, ...]]:
    """The skills field of a frame: each robot's rows, with the held values of the frame's table."""
    un = _ROW_UNPACK
    out = {}
    for rid, rows in compact.items():
        mine = held.get(rid) if held else None
        out[rid] = tuple([un(r, *mine.get(r[_ROW_NAME], ())) for r in rows]) if mine else tuple(map(un, rows))
    return out


def unpack_frame(packed: tuple[Any, ...], index: int) -> Frame:
    """The Frame of a compact frame (floats to 6 decimals, times exact; ``system`` is not kept)."""
    return Frame(index=index, **dict(zip(_HEAD, packed, strict=False)), **unpack_fields(packed))


# ----- the history API ---------------------------------------------------------------------


class History:
    """Frames of one run, oldest first, with markers: what a timeline shows.

    Indexes run from 0 (the oldest frame kept) to ``len(self) - 1`` (the newest); a live
    Recorder's indexes shift down as it drops old frames, so a UI keeps times or frame
    numbers, not indexes, across frames (``index_of_time``, ``index_of_frame_number``).
    """

    meta: RecordingMeta | None
    # The frames read lately, oldest first: id(compact frame) -> (it, its index then, its value).
    _recent: dict[int, tuple[tuple[Any, ...], int, Frame]] | None = None
    _frames: Sequence[tuple[Any, ...]]
    _markers: Sequence[Marker]  # index: the frame's sequence number since the recording started
    _first_seq: int

    def __len__(self) -> int:
        return len(self._frames)

    def _meta(self) -> RecordingMeta:
        if self.meta is None:
            raise IndexError("nothing recorded yet")
        return self.meta

    # ----- frames

    def frame(self, index: int) -> Frame:
        """The frame at ``index`` (negative counts from the newest), as objects.

        The frames read last (``RECENT`` of them) are kept: read again (the live frame, by the
        scene and then a panel; the plot's samples of the frames shown live), a frame is the same
        value, not built twice (with its new index, if the history has dropped older frames since)."""
        n = len(self._frames)
        i = index + n if index < 0 else index
        if not 0 <= i < n:
            raise IndexError(f"frame index {index} out of range (0..{n - 1})")
        self._meta()
        packed = self._frames[i]
        recent = self._recent
        if recent is None:
            recent = self._recent = {}
        got = recent.pop(id(packed), None)
        if got is not None and got[0] is packed:  # (the compact frame is held: its id is no other's)
            frame = got[2] if got[1] == i else got[2]._replace(index=i)
        else:
            frame = unpack_frame(packed, i)
        recent[id(packed)] = (packed, i, frame)  # the newest read last
        if len(recent) > RECENT:
            del recent[next(iter(recent))]
        return frame

    def fields(self, index: int, names: Iterable[str]) -> dict[str, Any]:
        """Some fields of the frame at ``index`` (not its head), by name, as ``frame(index)``
        holds them: for a panel that draws a few of every frame (the plot). Those of a frame
        read lately (``frame``) are its own."""
        self._meta()
        packed = self._frames[index]
        recent = self._recent
        got = recent.get(id(packed)) if recent is not None else None
        if got is not None and got[0] is packed:
            frame = got[2]
            return {name: getattr(frame, name) for name in names}
        return unpack_fields(packed, names)

    def frames(self) -> Iterator[Frame]:
        for i in range(len(self._frames)):
            yield self.frame(i)

    def time_s(self, index: int) -> float:
        """The time of the frame at ``index`` (cheap: no objects built)."""
        return self._frames[index][_TIME]

    def frame_number(self, index: int) -> int:
        return self._frames[index][_NUMBER]

    def times(self, indices: Iterable[int]) -> list[float]:
        """``time_s`` of each frame at ``indices``, in one call (a plot's window)."""
        frames = self._frames
        return [frames[i][_TIME] for i in indices]

    def frame_numbers(self, indices: Iterable[int]) -> list[int]:
        """``frame_number`` of each frame at ``indices``, in one call."""
        frames = self._frames
        return [frames[i][_NUMBER] for i in indices]

    @property
    def start_time_s(self) -> float:
        return self._frames[0][_TIME] if self._frames else 0.0

    @property
    def end_time_s(self) -> float:
        return self._frames[-1][_TIME] if self._frames else 0.0

    @property
    def duration_s(self) -> float:
        """Simulated time the frames cover (one frame period each)."""
        return len(self._frames) * self.meta.frame_dt_s if self.meta is not None else 0.0

    def index_of_time(self, time_s: float) -> int:
        """The index of the frame nearest ``time_s`` (clamped to the history); -1 if empty."""
        frames = self._frames
        n = len(frames)
        if n == 0:
            return -1
        i = bisect.bisect_left(frames, time_s, key=lambda f: f[_TIME])  # type: ignore[call-overload]
        if i >= n:
            return n - 1
        if i > 0 and time_s - frames[i - 1][_TIME] <= frames[i][_TIME] - time_s:
            return i - 1
        return i

    def index_of_frame_number(self, frame_number: int) -> int | None:
        """The index of the frame with this Session frame number, None if not kept."""
        if not self._frames:
            return None
        i = frame_number - self._frames[0][_NUMBER]
        if 0 <= i < len(self._frames) and self._frames[i][_NUMBER] == frame_number:
            return i
        return None

    # ----- markers

    def markers(self, kind: MarkerKind | Iterable[MarkerKind] | None = None) -> list[Marker]:
        """Every marker (of a kind, or of any of several kinds), in time order."""
        kinds = _kinds(kind)
        first = self._first_seq
        return [
            m if not first else dataclasses.replace(m, index=m.index - first)
            for m in list(self._markers)
            if kinds is None or m.kind in kinds
        ]

    def next_marker(self, index: int, kind: MarkerKind | Iterable[MarkerKind] | None = None) -> Marker | None:
        """The first marker after frame ``index`` (of the kind(s)), None if there is none."""
        for m in self.markers(kind):
            if m.index > index:
                return m
        return None

    def previous_marker(self, index: int, kind: MarkerKind | Iterable[MarkerKind] | None = None) -> Marker | None:
        """The last marker before frame ``index`` (of the kind(s)), None if there is none."""
        found = None
        for m in self.markers(kind):
            if m.index >= index:
                break
            found = m
        return found

    def outcome_marker(self) -> Marker | None:
        """Where the run ended (None while it runs)."""
        got = self.markers(MarkerKind.OUTCOME)
        return got[-1] if got else None

    def param_changes(self) -> list[ParamChange]:
        un = _BODY_UNPACKS[_CHANGES][1]
        return [c for f in list(self._frames) for c in un(_body(f)[_CHANGES])]

    def events(self) -> list[Event]:
        un = _BODY_UNPACKS[_EVENTS][1]
        return [e for f in list(self._frames) for e in un(_body(f)[_EVENTS])]

    # ----- saving and summary

    def save(self, path: str | os.PathLike[str]) -> Path:
        """Write the frames kept to an MCAP file (atomically); returns its path."""
        from workbench.recording.mcap import save_recording

        return save_recording(self, path)

    def summary(self) -> dict[str, Any]:
        """Play, seed, frames, duration, outcome and marker counts, as plain data."""
        meta = self._meta()
        outcome = self.outcome_marker()
        counts = {k.value: 0 for k in MarkerKind}
        for m in self._markers:
            counts[m.kind.value] += 1
        return {
            "play": meta.play,
            "seed": meta.seed,
            "vision": meta.vision,
            "frames": len(self),
            "duration_s": round(self.duration_s, 6),
            "start_time_s": self.start_time_s,
            "end_time_s": self.end_time_s,
            "outcome": None if outcome is None else outcome.label,
            "markers": counts,
            "workbench_version": meta.workbench_version,
            "format_version": meta.format_version,
            "reproduce": meta.reproduce,
        }


def _kinds(kind: MarkerKind | Iterable[MarkerKind] | None) -> frozenset[MarkerKind] | None:
    if kind is None:
        return None
    if isinstance(kind, MarkerKind):
        return frozenset((kind,))
    return frozenset(kind)


class Recording(History):
    """A finished history: a saved file loaded (``path``), or a Recorder's snapshot.

    ``frames`` are compact frames (:func:`pack_frame`); ``markers`` carry the frame's sequence
    number (``first_seq`` for the first frame kept) as their index.
    """

    def __init__(
        self,
        meta: RecordingMeta,
        frames: Sequence[tuple[Any, ...]],
        markers: Sequence[Marker],
        *,
        first_seq: int = 0,
        path: Path | None = None,
    ) -> None:
        self.meta = meta
        self._frames = list(frames)
        self._markers = list(markers)
        self._first_seq = first_seq
        self.path = path

    def __repr__(self) -> str:
        where = f" from {self.path}" if self.path else ""
        return f"<Recording of {self.meta.play} seed {self.meta.seed}: {len(self)} frames{where}>"


# ----- recording -------------------------------------------------------------------------


class Recorder(History):
    """Keeps every frame of a Session's current run (the last ``max_duration_s``).

    ``attach(session)`` hooks it to a session (a frame listener and an event listener); it
    follows only the session it was last attached to. When the session starts a new run
    (``reset``: the frame number goes back, or the seed changes) the recorder starts over,
    keeping the finished run as ``previous`` (a :class:`Recording`).

    The frame listener runs on the stepping thread. Read the history on that thread (or while
    the session is paused); from another thread, read a ``take()`` snapshot. ``take``,
    ``save`` and ``note_param_change`` may be called from any thread.

    It keeps each frame's value as the Session made it: attaching asks the session for every
    part of its frames (the panel's skill rows, Destinations, paths, debug drawing), which
    calls the skill queries the live panel shows (``is_valid``, ``is_finished``,
    ``exposed_values``) once a frame. From the session itself it reads only the run's metadata
    when a run starts, and the parameter values when they are reloaded.
    """

    def __init__(self, *, max_duration_s: float = DEFAULT_MAX_DURATION_S) -> None:
        if max_duration_s <= 0:
            raise ValueError(f"max_duration_s must be positive, got {max_duration_s}")
        self.max_duration_s = max_duration_s
        self.meta = None
        self.previous: Recording | None = None
        self._session: Session | None = None
        self._frames: deque[tuple[Any, ...]] = deque(maxlen=0)  # sized by the first frame
        self._markers: deque[Marker] = deque()
        self._first_seq = 0
        self._pending_changes: deque[tuple[str, str, Any, Any, bool]] = deque()  # (..., marked already)
        self._noted: dict[tuple[str, str], Any] = {}
        self._known_params: dict[str, dict[str, Any]] = {}
        self._last_frame_number = -2
        self._seed: int | None = None
        self._lock = threading.Lock()
        self._hooked: weakref.WeakSet[Session] = weakref.WeakSet()
        self._held: Held = {}  # the shown skills' held values (code versions), shared by the frames they hold for

    @property
    def capacity(self) -> int:
        """How many frames are kept at most."""
        return self._frames.maxlen or 0

    @property
    def session(self) -> Session | None:
        return self._session

    def attach(self, session: Session) -> Recorder:
        """Record ``session`` from its next frame on (and stop following any earlier one).

        Attaching to the session already followed changes nothing."""
        if session is self._session:
            return self
        self._session = session
        session.every_part = True
        if session not in self._hooked:  # a session keeps its listeners: hook each one once
            self._hooked.add(session)
            session.add_frame_listener(lambda frame, s=session: self._on_frame(s, frame))
            session.add_listener(lambda event, s=session: self._on_event(s, event))
        self._last_frame_number = -2  # the next frame starts a new run
        return self

    def note_param_change(self, file: str | os.PathLike[str], key: str, old: Any, new: Any, *,
                          paused: bool = False) -> None:
        """A parameter changed (``file``: its params file; ``key``: its name): recorded with
        the next frame, from which it is in force, and marked there. Thread-safe.

        ``paused``: the run is paused, the change made at the frame on screen: it is marked at the
        newest frame kept (where it was made), not at the next frame, which may be another run's."""
        self._noted[(Path(file).stem, key)] = new  # so the reload that follows does not mark it again
        if paused:
            with self._lock:
                if self._frames and self.meta is not None:
                    i = len(self._frames) - 1
                    change = ParamChange(self.frame_number(i), self.time_s(i), str(file), key, old, new)
                    self._mark(self._first_seq + i, MarkerKind.PARAM_CHANGE, change.frame_number, change.time_s,
                               _change_label(change) + " (while paused)", None, Path(file).stem)
                    self._pending_changes.append((str(file), key, old, new, True))
                    return
        self._pending_changes.append((str(file), key, old, new, False))

    def take(self) -> Recording:
        """A snapshot of what is kept now, which later frames do not change (cheap: frames are
        shared). Thread-safe: hand it to another thread to save or to scrub."""
        with self._lock:
            return self._snapshot()

    def _snapshot(self) -> Recording:
        if self.meta is None:
            raise IndexError("nothing recorded yet")
        return Recording(self.meta, list(self._frames), list(self._markers), first_seq=self._first_seq)

    def save(self, path: str | os.PathLike[str]) -> Path:
        """Write what is kept now to an MCAP file (a snapshot first: safe while recording)."""
        from workbench.recording.mcap import save_recording

        if self.meta is None:
            raise RecordingError(path, "nothing recorded yet")
        return save_recording(self.take(), path)

    def clear(self) -> None:
        """Forget every frame; the next frame starts a new recording."""
        with self._lock:
            self._frames.clear()
            self._markers.clear()
            self._last_frame_number = -2

    # ----- the hot path

    def _restart(self, session: Session) -> None:
        if self._frames and self.meta is not None:
            self.previous = self._snapshot()  # under the lock already
        play = session.play
        self.meta = RecordingMeta(
            play=play.name,
            seed=session.seed,
            vision=session.vision_preset.value,
            params=session.params_in_use(),
            frame_dt_s=session.frame_dt_s,
            roster=tuple((r.team, r.robot_id) for r in session.robot_list),
            assignments={rid: a.skill.get_name() for rid, a in session.assignments.items()},
            validations=tuple(
                ValidationInfo(v.label, v.mode.value, v.kind, dict(v.args), v.hold_s, v.grace_s)
                for v in play.validations
            ),
            division=play.division,
            play_file=str(play.file),
            workbench_version=workbench_version(),
            created_utc=datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
            skill=play.skill,
            description=play.description,
            timeout_s=play.timeout_s,
            field_division=session.system.division,
            skill_args={r.robot_id: dict(r.args) for r in play.ours if r.skill is not None},
            opponents={rid: behaviour_keys(o.setup, o.target) for rid, o in session.opponents.items()},
            overrides={k: dict(v) for k, v in session.params.overrides.items()},
        )
        capacity = max(1, math.ceil(self.max_duration_s / session.frame_dt_s - 1e-9))
        self._frames = deque(maxlen=capacity)
        self._markers = deque()
        self._first_seq = 0
        self._seed = session.seed
        self._known_params = self.meta.params
        self._noted = {}
        self._outcome_seen = session.outcome is not None
        self._last_kick = session.sim.last_kick
        self._pending_changes.clear()  # changes made before this run began belong to the run before

    def _on_frame(self, session: Session, frame: Frame) -> None:
        if session is not self._session:
            return
        with self._lock:  # take() from another thread sees whole frames
            self._record(session, frame)

    def _mark(self, seq: int, kind: MarkerKind, fn: int, t: float, label: str,
              robot_id: int | None = None, skill: str | None = None) -> None:
        self._markers.append(Marker(seq, fn, t, kind, label, robot_id, skill))

    def _record(self, session: Session, frame: Frame) -> None:
        fn = frame.frame_number
        if fn != self._last_frame_number + 1 or session.seed != self._seed:
            self._restart(session)
        self._last_frame_number = fn
        t = frame.time_s
        frames = self._frames
        if len(frames) == frames.maxlen:
            self._first_seq += 1
            markers = self._markers
            while markers and markers[0].index < self._first_seq:
                markers.popleft()
        seq = self._first_seq + len(frames)

        held = self._held
        changed: list[int] = []  # the robots a skill's held values (code version) changed for
        for rid, rows in frame.skills.items():
            mine = held.get(rid, _NO_HELD)
            for row in rows:  # frustration onset: evaluate() turned False in this frame
                if row.has_been_run and row.last_evaluation is False and row.frustrated_for_s == 0.0:
                    self._mark(seq, MarkerKind.FRUSTRATED, fn, t, f"{row.name} frustrated (robot {rid})", rid, row.name)
                if mine.get(row.name) != row[_HELD_FROM:] and (not changed or changed[-1] != rid):
                    changed.append(rid)
        for event in frame.events:
            kind = _EVENT_MARKERS.get(event.kind)
            if kind is not None:
                label = f"{event.kind.value}: {event.message.splitlines()[0] if event.message else ''}"
                self._mark(seq, kind, fn, t, label, event.robot_id, event.skill)
        if self._pending_changes:
            got_changes = []
            while self._pending_changes:
                file, key, old, new, marked = self._pending_changes.popleft()
                change = ParamChange(fn, t, file, key, old, new)
                got_changes.append(change)
                if not marked:  # one made while paused is marked where it was made already
                    self._mark(seq, MarkerKind.PARAM_CHANGE, fn, t, _change_label(change), None, Path(file).stem)
            frame = frame._replace(param_changes=tuple(got_changes))
        kick = session.sim.last_kick
        if kick is not self._last_kick:
            self._last_kick = kick
            if kick is not None:
                (team, rid), speed, chip = kick
                what = "chipped" if chip else "kicked"
                label = f"{team.value} {rid} {what} at {speed:.2f} m/s"
                self._mark(seq, MarkerKind.KICK, fn, t, label, rid if team is Team.OURS else None)
        outcome = frame.outcome
        if outcome is not None and not self._outcome_seen:
            self._outcome_seen = True
            self._mark(seq, MarkerKind.OUTCOME, fn, t, f"{outcome.value}: {frame.reason}")

        if changed:  # the table kept anew only where a code version changed
            skills = frame.skills
            held = self._held = {**held, **{rid: {**held.get(rid, _NO_HELD), **held_values({rid: skills[rid]})[rid]}
                                            for rid in changed}}
        frames.append(pack_frame_value(frame, held))

    def _on_event(self, session: Session, event: Event) -> None:
        if session is not self._session:
            return
        if event.kind is EventKind.CODE_RELOADED:
            self._pending_changes.clear()  # the new skill objects start with the values in force
        if event.kind is EventKind.PARAMS_LOADED and self.meta is not None:
            # A reload (the watcher, the browser, a test): record every value that changed and
            # was not noted already by whoever changed it.
            now = session.params_in_use()
            for skill, values in now.items():
                before = self._known_params.get(skill, {})
                for key, new in values.items():
                    old = before.get(key)
                    if old != new and self._noted.get((skill, key), _MISSING) != new:
                        self._pending_changes.append((str(session.params.path(skill)), key, old, new, False))
            self._known_params = now
            self._noted = {}



def live_frame(session: Session) -> Frame:
    """The session's frame now, as the value a recording would hold (what the browser draws live).

    Every part of ``session.frame()``, through the same compact form a Recorder keeps (so a
    live frame and a recorded one read alike, to the decimal). Valid between frames (after
    ``reset``, a step, or a paused edit); the headless loop never builds one.
    """
    return unpack_frame(pack_frame_value(session.frame()), 0)

_MISSING = object()
_EVENT_MARKERS = {
    EventKind.PARAMS_LOADED: MarkerKind.RELOAD,
    EventKind.PARAMS_ERROR: MarkerKind.RELOAD,
    EventKind.SKILL_ERROR: MarkerKind.SKILL_ERROR,
    EventKind.CODE_RELOADED: MarkerKind.CODE_RELOAD,
    EventKind.CODE_ERROR: MarkerKind.CODE_RELOAD,
}


def _change_label(c: ParamChange) -> str:
    return f"{Path(c.file).stem}.{c.key}: {c.old!r} -> {c.new!r}"

