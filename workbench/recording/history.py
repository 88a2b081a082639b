"""The in-memory history of a run: :class:`History` (what a timeline reads), :class:`Recording`
(a finished one) and :class:`Recorder` (keeps a Session's frames as they happen), with markers.

A frame is kept in the compact form :mod:`workbench.recording.codec` derives from
:class:`~workbench.recording.frame.FrameRecord`'s declaration: its head (``frame_number``,
``time_s``), one bytes object, the other fields' packed values pickled in declared order
(floats of the world, vision and Destinations packed by column), and the skill rows' held
fields (their code version, ``held`` in the declaration): a table shared by every frame it
holds for, made anew only when a skill's code changes. Frames never change once stored, so a
snapshot shares them. Objects (:class:`FrameRecord`) are built only when a frame
is read; measured values are read to 6 decimals, exactly what the file holds.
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
from pathlib import Path
from typing import Any

from workbench.model.world import Team
from workbench.plays.play import behaviour_keys
from workbench.recording.codec import declared_fields, field_codec
from workbench.recording.errors import RecordingError, workbench_version
from workbench.recording.frame import (
    FrameRecord,
    Marker,
    MarkerKind,
    ParamChange,
    RecordingMeta,
    SkillRecord,
    ValidationInfo,
)
from workbench.runtime.runner import Session
from workbench.runtime.skill import Event, EventKind, Skill
from workbench.workspace import code_version

__all__ = [
    "DEFAULT_MAX_DURATION_S", "HELD", "History", "Recorder", "Recording", "frame_values", "held_values", "live_frame",
    "pack_frame", "unpack_fields", "unpack_frame",
]

DEFAULT_MAX_DURATION_S = 120.0

# ----- the compact form, derived from the declaration --------------------------------------
#
# A kept frame is (frame_number, time_s, body, held): the frame's head (the fields on no topic)
# as they are, for the timeline's cheap lookups, the other fields' packed values pickled into
# one bytes object, and the held table (shared, never changed once made). Bytes are never
# tracked by the garbage collector (nested tuples are, until a collection of their generation
# has seen every level: a frame's take several), so a full 120 s buffer does not slow its full
# collections; and they take half the memory.

_RECORDED = [f for f in declared_fields(FrameRecord) if f.metadata.get("recorded", True)]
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
_set_field = object.__setattr__  # a row's held fields, set as it is built (a frozen dataclass)

Held = dict[int, dict[str, tuple[Any, ...]]]  # robot id -> skill name -> the held fields' values


def held_values(skills: Mapping[int, Sequence[Any]]) -> Held:
    """The held fields' values of skill rows (SkillRecords or ``_Shown``), per robot and skill name."""
    return {rid: {row.name: tuple(getattr(row, n) for n in HELD) for row in rows} for rid, rows in skills.items()}


def pack_frame(held: Held | None = None, **values: Any) -> tuple[Any, ...]:
    """A frame's compact form from its fields' values (live objects or recorded ones, by name).

    ``held``: the held fields' values in force (a Recorder passes the table it keeps, the same
    object from frame to frame until a skill's code changes); None reads them from the rows."""
    body = [v if p is None else p(v) for p, v in zip(_BODY_PACKS, map(values.__getitem__, _BODY_NAMES), strict=True)]
    try:
        blob = pickle.dumps(body, protocol=5)
    except (pickle.PicklingError, TypeError, AttributeError, ValueError):  # a free-form value (exposed_values)
        blob = pickle.dumps(_picklable(body), protocol=5)  # that does not pickle: kept as its JSON reads
    return (*map(values.__getitem__, _HEAD), blob, held_values(values["skills"]) if held is None else held)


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
    out = {name: un(body[i]) for name in names for i, un in [_BODY_BY_NAME[name]]}
    held = packed[_BLOB + 1]
    if held and "skills" in out:
        for rid, rows in out["skills"].items():
            mine = held.get(rid)
            if mine:
                for row in rows:
                    values = mine.get(row.name)
                    if values is not None:
                        for name, value in zip(HELD, values, strict=True):
                            _set_field(row, name, value)
    return out


def unpack_frame(packed: tuple[Any, ...], index: int) -> FrameRecord:
    """The FrameRecord of a compact frame (floats to 6 decimals, times exact)."""
    return FrameRecord(index=index, **dict(zip(_HEAD, packed, strict=False)), **unpack_fields(packed))


# ----- the history API ---------------------------------------------------------------------


class History:
    """Frames of one run, oldest first, with markers: what a timeline shows.

    Indexes run from 0 (the oldest frame kept) to ``len(self) - 1`` (the newest); a live
    Recorder's indexes shift down as it drops old frames, so a UI keeps times or frame
    numbers, not indexes, across frames (``index_of_time``, ``index_of_frame_number``).
    """

    meta: RecordingMeta | None
    _last_read: tuple[tuple[Any, ...], int, FrameRecord] | None = None  # (compact frame, index, its value)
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

    def frame(self, index: int) -> FrameRecord:
        """The frame at ``index`` (negative counts from the newest), as objects.

        The frame read last is kept: read again (the live frame, by the scene and then a
        panel), it is the same value, not built twice."""
        n = len(self._frames)
        i = index + n if index < 0 else index
        if not 0 <= i < n:
            raise IndexError(f"frame index {index} out of range (0..{n - 1})")
        self._meta()
        packed = self._frames[i]
        last = self._last_read
        if last is not None and last[0] is packed and last[1] == i:
            return last[2]
        frame = unpack_frame(packed, i)
        self._last_read = (packed, i, frame)
        return frame

    def fields(self, index: int, names: Iterable[str]) -> dict[str, Any]:
        """Some fields of the frame at ``index`` (not its head), by name, as ``frame(index)``
        holds them: for a panel that draws a few of every frame (the plot). Those of the frame
        read last are its own."""
        self._meta()
        packed = self._frames[index]
        last = self._last_read
        if last is not None and last[0] is packed:
            return {name: getattr(last[2], name) for name in names}
        return unpack_fields(packed, names)

    def frames(self) -> Iterator[FrameRecord]:
        for i in range(len(self._frames)):
            yield self.frame(i)

    def time_s(self, index: int) -> float:
        """The time of the frame at ``index`` (cheap: no objects built)."""
        return self._frames[index][_TIME]

    def frame_number(self, index: int) -> int:
        return self._frames[index][_NUMBER]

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


def _raised(exc: Exception) -> str:
    return f"raised {type(exc).__name__}"


def _state_value(value: Any) -> Any:
    return value if value is None or isinstance(value, str | int | float | bool) else str(value)


# Enum members by id -> (name, value): an Enum's .name/.value are slow in the hot path.
_STATES: dict[int, tuple[str, Any]] = {}


class _Shown:
    """A skill the live panel can show for a robot, and its row of this frame.

    Its attributes after :meth:`read` are :class:`SkillRecord`'s fields (the slots are derived
    from the declaration), so the SkillRecord codec packs it like a recorded row."""

    __slots__ = ("skill", *(f.name for f in declared_fields(SkillRecord)))

    def __init__(self, skill: Skill) -> None:
        self.skill = skill
        self.name = skill.get_name()
        version = code_version(type(skill))  # a skill object runs one version of its file
        self.code = version.label() if version is not None else None

    def read(self, has_been_run: bool, vision_time_s: float) -> _Shown:
        """This frame's row: the same queries the live panel makes (one that raises is shown so).

        ``frustrated_for_s`` is computed as the Skill's property does, without its two lookups.
        """
        skill = self.skill
        initialized = skill.initialized
        try:
            valid: Any = skill.is_valid()
            if valid is not True and valid is not False:
                valid = bool(valid)
        except Exception as exc:
            valid = _raised(exc)
        finished: Any = None
        if skill.params is not None:
            try:
                finished = skill.is_finished()
                if finished is not True and finished is not False:
                    finished = bool(finished)
            except Exception as exc:
                finished = _raised(exc)
        try:
            got = skill.exposed_values()
            if type(got) is not dict:
                got = dict(got) if isinstance(got, Mapping) else str(got)
        except Exception as exc:
            got = _raised(exc)
        since = skill.frustrated_since_s
        state = skill.state
        if state is None:
            name = value = None
        else:
            named = _STATES.get(id(state))
            if named is None:
                named = _STATES[id(state)] = (state.name, _state_value(state.value))
            name, value = named
        self.initialized = initialized
        self.has_been_run = has_been_run
        self.timer_s = skill.timer.elapsed_s() if initialized else None
        self.is_valid = valid
        self.last_evaluation = skill.last_evaluation
        self.frustrated_for_s = None if not initialized else 0.0 if since is None else vision_time_s - since
        self.is_finished = finished
        self.state = name
        self.state_value = value
        self.exposed = got
        self.last_error = skill.last_error
        return self


class Recorder(History):
    """Keeps every frame of a Session's current run (the last ``max_duration_s``).

    ``attach(session)`` hooks it to a session (a frame listener and an event listener); it
    follows only the session it was last attached to. When the session starts a new run
    (``reset``: the frame number goes back, or the seed changes) the recorder starts over,
    keeping the finished run as ``previous`` (a :class:`Recording`).

    The frame listener runs on the stepping thread. Read the history on that thread (or while
    the session is paused); from another thread, read a ``take()`` snapshot. ``take``,
    ``save`` and ``note_param_change`` may be called from any thread.

    Recording calls the same skill queries the live panel calls (``is_valid``,
    ``is_finished``, ``exposed_values``) once a frame, for the skills the panel shows.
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
        self._pending_events: deque[Event] = deque()
        self._pending_changes: deque[tuple[str, str, Any, Any, bool]] = deque()  # (..., marked already)
        self._noted: dict[tuple[str, str], Any] = {}
        self._known_params: dict[str, dict[str, Any]] = {}
        self._last_frame_number = -2
        self._seed: int | None = None
        self._lock = threading.Lock()
        self._hooked: weakref.WeakSet[Session] = weakref.WeakSet()
        self._held: Held = {}  # the shown skills' held values (code versions), shared by the frames they hold for
        self._held_stale = True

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
        if session not in self._hooked:  # a session keeps its listeners: hook each one once
            self._hooked.add(session)
            session.add_frame_listener(self._on_frame)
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
        self._follow_skills(session)

    def _follow_skills(self, session: Session) -> None:
        """Read the robots' skill objects as they are now (at a run's start; after a code reload)."""
        self._catalog_order = {name: i for i, name in enumerate(session.catalog.classes)}
        # Per robot: the skills that can be shown (assigned, or ever run), in panel order.
        self._sources: list[tuple[int, Any, Skill | None, list[_Shown], set[str]]] = []
        for rid, skill_set in session.skill_sets.items():
            assigned = session.assigned_skill(rid)
            shown = [_Shown(assigned)] if assigned is not None else []
            self._sources.append((rid, skill_set, assigned, shown, {e.name for e in shown}))
        self._outcome_seen = session.outcome is not None
        self._last_kick = session.sim.last_kick
        self._held_stale = True  # new skill objects: their code versions may have changed
        # Changes made before this run began belong to the run before (its meta holds their values).
        self._pending_changes.clear()

    def _on_frame(self, session: Session) -> None:
        if session is not self._session:
            return
        with self._lock:  # take() from another thread sees whole frames
            self._record(session)

    def _mark(self, seq: int, kind: MarkerKind, fn: int, t: float, label: str,
              robot_id: int | None = None, skill: str | None = None) -> None:
        self._markers.append(Marker(seq, fn, t, kind, label, robot_id, skill))

    def _record(self, session: Session) -> None:
        fn = session.frame_number
        if fn != self._last_frame_number + 1 or session.seed != self._seed:
            self._restart(session)
        self._last_frame_number = fn
        t = session.time_s
        frames = self._frames
        if len(frames) == frames.maxlen:
            self._first_seq += 1
            markers = self._markers
            while markers and markers[0].index < self._first_seq:
                markers.popleft()
        seq = self._first_seq + len(frames)

        vf = session.vision.current
        vt = vf.time_s
        skills: dict[int, list[_Shown]] = {}
        for rid, skill_set, assigned, shown, shown_names in self._sources:
            ran = skill_set.last_ran
            if ran:
                for name in ran:
                    if name not in shown_names:
                        shown_names.add(name)
                        self._add_shown(shown, assigned, skill_set.skills[name])
            rows = []
            for entry in shown:
                name = entry.name
                skill = entry.skill
                has_run = name in ran
                if has_run or skill is assigned or skill.initialized or skill.last_error:
                    rows.append(entry.read(has_run, vt))
                    since = skill.frustrated_since_s
                    if has_run and since is not None and since == vt:
                        self._mark(seq, MarkerKind.FRUSTRATED, fn, t, f"{name} frustrated (robot {rid})", rid, name)
            if rows:
                skills[rid] = rows
        events: tuple[Event, ...] = ()
        if self._pending_events:
            got = []
            while self._pending_events:
                event = self._pending_events.popleft()
                got.append(event)
                kind = _EVENT_MARKERS.get(event.kind)
                if kind is not None:
                    label = f"{event.kind.value}: {event.message.splitlines()[0] if event.message else ''}"
                    self._mark(seq, kind, fn, t, label, event.robot_id, event.skill)
            events = tuple(got)
        changes: tuple[ParamChange, ...] = ()
        if self._pending_changes:
            got_changes = []
            while self._pending_changes:
                file, key, old, new, marked = self._pending_changes.popleft()
                change = ParamChange(fn, t, file, key, old, new)
                got_changes.append(change)
                if not marked:  # one made while paused is marked where it was made already
                    self._mark(seq, MarkerKind.PARAM_CHANGE, fn, t, _change_label(change), None, Path(file).stem)
            changes = tuple(got_changes)
        kick = session.sim.last_kick
        if kick is not self._last_kick:
            self._last_kick = kick
            if kick is not None:
                (team, rid), speed, chip = kick
                what = "chipped" if chip else "kicked"
                label = f"{team.value} {rid} {what} at {speed:.2f} m/s"
                self._mark(seq, MarkerKind.KICK, fn, t, label, rid if team is Team.OURS else None)
        outcome = session.outcome
        if outcome is not None and not self._outcome_seen:
            self._outcome_seen = True
            self._mark(seq, MarkerKind.OUTCOME, fn, t, f"{outcome.value}: {session.reason}")

        if self._held_stale:  # a skill shown for the first time, or a code reload: the table anew, if it changed
            self._held_stale = False
            held = held_values({rid: shown for rid, _, _, shown, _ in self._sources if shown})
            if held != self._held:
                self._held = held
        frames.append(pack_frame(self._held, **frame_values(session, skills, events, changes)))

    def _add_shown(self, shown: list[_Shown], assigned: Skill | None, skill: Skill) -> None:
        """A skill ran for the first time: show it from now on, in the panel's order."""
        shown.append(_Shown(skill))
        self._held_stale = True
        order = self._catalog_order
        shown.sort(key=lambda e: (e.skill is not assigned, order.get(e.name, len(order))))

    def _on_event(self, session: Session, event: Event) -> None:
        if session is not self._session:
            return
        self._pending_events.append(event)
        if event.kind is EventKind.CODE_RELOADED and self.meta is not None:
            self._follow_skills(session)  # the robots run new skill objects from this frame on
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



def frame_values(session: Session, skills: Mapping[int, Sequence[Any]],
                 events: tuple[Event, ...] = (), param_changes: tuple[ParamChange, ...] = ()) -> dict[str, Any]:
    """The session's frame as it stands, by :class:`FrameRecord`'s field names (live objects:
    pack them at once). ``skills`` are the panel's rows per robot (SkillRecords or ``_Shown``)."""
    path = session.navigation.path
    debug = {}
    for rid, skill_set in session.skill_sets.items():
        d = skill_set.debug
        if d.points or d.lines or d.circles or d.texts:
            debug[rid] = d
    return {
        "frame_number": session.frame_number,
        "time_s": session.time_s,
        "ball": session.ball,
        "robot_list": session.robot_list,
        "vision": session.vision.current,
        "destinations": session.destinations,
        "paths": {rid: path((Team.OURS, rid))[1:] for rid in session.destinations},  # its start: in vision
        "skills": skills,
        "stopped": [rid for rid, a in session.assignments.items() if a.stopped],
        "validation_status": session.validation_status,
        "debug": debug,
        "outcome": session.outcome,
        "reason": session.reason,
        "events": events,
        "param_changes": param_changes,
    }


def live_frame(session: Session) -> FrameRecord:
    """The session's frame now, as the value a recording would hold (what the browser draws live).

    Built on demand, through the same compact form a Recorder keeps (so a live frame and a
    recorded one read alike, to the decimal), with the rows the panel shows: each robot's
    assigned skill first, then the others that ran last frame, are initialized or raised, in
    the catalog's order. Valid between frames (after ``reset``, a step, or a paused edit);
    the headless loop never builds one.
    """
    vt = session.vision.current.time_s
    order = {name: i for i, name in enumerate(session.catalog.classes)}
    skills: dict[int, list[_Shown]] = {}
    for rid, skill_set in session.skill_sets.items():
        assigned = session.assigned_skill(rid)
        ran = skill_set.last_ran
        shown = [s for name, s in skill_set.skills.items()
                 if s is assigned or name in ran or s.initialized or s.last_error]
        shown.sort(key=lambda s: (s is not assigned, order.get(s.get_name(), len(order))))
        if shown:
            skills[rid] = [_Shown(s).read(s.get_name() in ran, vt) for s in shown]
    return unpack_frame(pack_frame(**frame_values(session, skills)), 0)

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

