"""Recording and replay: every frame of a run kept in memory, saved to and loaded from MCAP.

A :class:`Recorder` listens to a :class:`~workbench.runtime.runner.Session` (``recorder.attach(session)``)
and keeps every frame of the current run in a ring buffer (the last ``max_duration_s`` of
simulated time, 120 s by default): the true world, the vision frame the skills saw, every
robot's Destination, the live-panel state of the skills shown, validation status, debug
drawing and outcome; plus events, parameter changes and markers. In the hot path it stores
flat tuples and packed floats; objects (:class:`FrameRecord`) and JSON are built only when a
frame is read or the recording saved. Measured values are read (and saved) to 6 decimals
(1 um, 1 urad, 1 us), so a frame read from memory equals the same frame read from its file.

Both a live :class:`Recorder` and a :class:`Recording` (a saved file loaded, or a snapshot
taken with :meth:`Recorder.take`) offer the same history API (:class:`History`): ``len``,
``frame(i)``, ``index_of_time``, ``markers``, ``next_marker``/``previous_marker``, ``save``.

Files are MCAP (https://mcap.dev) with JSON messages and a JSON schema per channel, so
Foxglove and PlotJuggler open them too; chunks are zstd-compressed. The file's metadata
record ``skill_workbench`` names the play, seed, vision preset, parameter values, workbench
version and the recording format version. :func:`load_recording` reads one back; a
truncated, foreign or newer file raises :class:`RecordingError` naming the file and why.

:func:`run_from_here` builds a new Session whose world is a recorded frame's, with the
workspace's current parameters: a failure can be retried after a change.
"""

from __future__ import annotations

import bisect
import datetime
import enum
import functools
import inspect
import json
import math
import os
import struct
import tempfile
import threading
import weakref
import zlib
from array import array
from collections import deque
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from itertools import chain
from operator import attrgetter, itemgetter
from pathlib import Path
from typing import TYPE_CHECKING, Any

from workbench.model.destination import Destination
from workbench.model.world import BallState, RobotKey, RobotState, Team
from workbench.runtime.runner import Outcome, Session, TrialResult, ValidationStatus
from workbench.runtime.skill import DebugDraw, Event, EventKind, Skill
from workbench.runtime.vision import BallObservation, RobotObservation, VisionFrame, VisionPreset

if TYPE_CHECKING:
    from workbench.plays.play import Play
    from workbench.trials.batch import TrialRecord
    from workbench.workspace import SkillCatalog, Workspace

__all__ = [
    "FORMAT_VERSION",
    "FrameRecord",
    "History",
    "Marker",
    "MarkerKind",
    "ParamChange",
    "Recorder",
    "Recording",
    "RecordingError",
    "RecordingMeta",
    "SkillRecord",
    "ValidationInfo",
    "format_recording_summary",
    "load_recording",
    "record_trials",
    "run_from_here",
    "save_recording",
    "workbench_version",
]

FORMAT_VERSION = 1  # bump when a reader of the old version could not read the new files
METADATA_NAME = "skill_workbench"
PROFILE = "skill-workbench"
DEFAULT_MAX_DURATION_S = 120.0
CHUNK_SIZE_BYTES = 4 * 1024 * 1024  # bigger chunks compress better; a minute of 12 robots is ~2 chunks


def workbench_version() -> str:
    """The installed skill-workbench version ('0.1.0' when run from a source tree)."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("skill-workbench")
    except PackageNotFoundError:
        return "0.1.0"


class RecordingError(Exception):
    """A recording cannot be read (or written, or run from): which file, and why, in one line."""

    def __init__(self, path: str | os.PathLike[str], reason: str) -> None:
        self.path = str(path)
        self.reason = reason
        super().__init__(f"{self.path}: {reason}")


# ----- what a UI reads -------------------------------------------------------------------


class MarkerKind(enum.Enum):
    """What a timeline marker marks."""

    OUTCOME = "outcome"  # the run ended: success, failure or timeout
    PARAM_CHANGE = "param_change"  # one parameter changed value (noted, or found at a reload)
    RELOAD = "reload"  # params were reloaded from their files (or a reload failed)
    FRUSTRATED = "frustrated"  # a skill's evaluate() turned False (frustration onset)
    SKILL_ERROR = "skill_error"  # a skill hook raised
    KICK = "kick"  # a robot's kicker fired


@dataclass(frozen=True, slots=True)
class Marker:
    """A moment on the timeline. ``index`` is the frame's position in the history it came from."""

    index: int
    frame_number: int
    time_s: float
    kind: MarkerKind
    label: str
    robot_id: int | None = None
    skill: str | None = None


@dataclass(frozen=True, slots=True)
class ParamChange:
    """One parameter's new value, in force from frame ``frame_number`` on."""

    frame_number: int
    time_s: float
    file: str
    key: str
    old: Any
    new: Any


@dataclass(frozen=True, slots=True)
class SkillRecord:
    """One skill's row in the live panel, as it was at the end of a frame.

    ``timer_s`` and ``frustrated_for_s`` are None while the skill is not initialized,
    ``is_finished`` while it has no params; a query that raised shows as ``"raised Name"``.
    ``state`` is the state Enum member's name, ``state_value`` its value.
    """

    name: str
    initialized: bool
    has_been_run: bool
    timer_s: float | None
    is_valid: bool | str
    last_evaluation: bool | None
    frustrated_for_s: float | None
    is_finished: bool | str | None
    state: str | None
    state_value: Any
    exposed: dict[str, Any] | str
    last_error: str | None


@dataclass(frozen=True, slots=True)
class FrameRecord:
    """One recorded frame, read back as objects (built anew on every :meth:`History.frame` call).

    Named like the Session's own attributes, so code that draws a Session can draw a frame:
    ``ball``, ``robot_list``/``robots`` (the true world after the frame's physics, at
    ``time_s``), ``vision`` (the frame the skills saw, at ``vision.time_s``), ``destinations``,
    ``validation_status``, ``outcome``/``reason``. ``skills`` holds, per robot, the skills the
    live panel shows (the assigned one first); ``debug`` the robots that drew something;
    ``events`` and ``param_changes`` what happened in (or just before) this frame.
    """

    index: int
    frame_number: int
    time_s: float
    ball: BallState
    robot_list: tuple[RobotState, ...]
    vision: VisionFrame
    destinations: dict[int, Destination]
    skills: dict[int, tuple[SkillRecord, ...]]
    stopped: frozenset[int]
    validation_status: tuple[ValidationStatus, ...]
    debug: dict[int, DebugDraw]
    outcome: Outcome | None
    reason: str
    events: tuple[Event, ...]
    param_changes: tuple[ParamChange, ...]

    @property
    def robots(self) -> dict[RobotKey, RobotState]:
        return {(r.team, r.robot_id): r for r in self.robot_list}

    def robot(self, team: Team, robot_id: int) -> RobotState:
        for r in self.robot_list:
            if r.team is team and r.robot_id == robot_id:
                return r
        raise KeyError(f"no robot {team.value} {robot_id} in frame {self.frame_number}")

    def skill(self, robot_id: int, name: str) -> SkillRecord | None:
        """The named skill's row for a robot, None if the panel did not show it this frame."""
        return next((s for s in self.skills.get(robot_id, ()) if s.name == name), None)


@dataclass(frozen=True, slots=True)
class ValidationInfo:
    """One of the play's validations, as recorded (enough to list and draw it)."""

    label: str
    mode: str
    kind: str
    args: dict[str, Any]
    hold_s: float


@dataclass(frozen=True, slots=True)
class RecordingMeta:
    """What a recording is of, and how to reproduce it.

    ``params`` are the values in force when the run started (with ``seed`` and ``vision``
    they reproduce it: ``reproduce`` is the command line); later changes are ParamChanges.
    """

    play: str
    seed: int
    vision: str
    params: dict[str, dict[str, Any]]
    frame_dt_s: float
    roster: tuple[RobotKey, ...]
    assignments: dict[int, str]
    validations: tuple[ValidationInfo, ...]
    division: str | None = None
    play_file: str = ""
    workbench_version: str = "0.1.0"
    format_version: int = FORMAT_VERSION
    created_utc: str = ""

    @property
    def reproduce(self) -> str:
        parts = ["workbench", "run", self.play, "--seed", str(self.seed)]
        if self.vision != VisionPreset.PERFECT.value:
            parts += ["--vision", self.vision]
        return " ".join(parts)


# ----- the compact form frames are kept in ------------------------------------------------
#
# A frame is one tuple (see _Frame's field positions): floats of the world, vision and
# Destinations packed into arrays (6 or 7 doubles a robot, bools as 0.0/1.0), everything else
# small tuples. Frames never change once stored, so a snapshot shares them.

_F_FRAME, _F_TIME, _F_BALL, _F_KEYS, _F_WORLD = 0, 1, 2, 3, 4
_F_VFRAME, _F_VTIME, _F_VBALL, _F_VKEYS, _F_VISION = 5, 6, 7, 8, 9
_F_DEST_IDS, _F_DESTS, _F_SKILLS, _F_STOPPED, _F_VALID = 10, 11, 12, 13, 14
_F_DEBUG, _F_OUTCOME, _F_REASON, _F_EVENTS, _F_CHANGES = 15, 16, 17, 18, 19

_BALL = attrgetter("x", "y", "z", "vx", "vy", "vz")
_ROBOT = attrgetter("x", "y", "heading", "vx", "vy", "omega")
_VBALL = attrgetter("x", "y", "z", "vx", "vy", "seen")
_OBS = attrgetter("x", "y", "heading", "vx", "vy", "omega", "seen")
_DEST = attrgetter("x", "y", "rotation", "dribble", "kick_speed_mps", "chip", "max_speed_mps")
_STATUS = attrgetter("holds", "since_s", "satisfied")
_flat = chain.from_iterable


@functools.cache
def _packer(count: int) -> Callable[..., bytes]:
    """Packs ``count`` floats into bytes (8 a float: a third of a tuple's memory, and quick)."""
    return struct.Struct(f"{count}d").pack


def _floats(packed: bytes) -> memoryview:
    return memoryview(packed).cast("d")


_ROBOT_N, _OBS_N, _DEST_N = 6, 7, 7
_TEAMS = {t.value: t for t in Team}
_OURS, _THEIRS = Team.OURS.value, Team.THEIRS.value


def _raised(exc: Exception) -> str:
    return f"raised {type(exc).__name__}"


def _state_value(value: Any) -> Any:
    return value if value is None or isinstance(value, str | int | float | bool) else str(value)


# Enum members by id -> (member, name, value): an Enum's .name/.value/hash are slow in the hot path.
_STATES: dict[int, tuple[enum.Enum, str, Any]] = {}


def _state(state: enum.Enum) -> tuple[enum.Enum, str, Any]:
    got = _STATES.get(id(state))
    if got is None:
        got = _STATES[id(state)] = (state, state.name, _state_value(state.value))
    return got


class _Shown:
    """A skill the live panel can show for a robot, with what the hot path caches about it."""

    __slots__ = ("name", "skill", "exposed_keys")

    def __init__(self, skill: Skill) -> None:
        self.name = skill.get_name()
        self.skill = skill
        self.exposed_keys: tuple[str, ...] = ()


def _skill_row(shown: _Shown, has_been_run: bool, vision_time_s: float) -> tuple[Any, ...]:
    """A skill's live-panel row (the same queries the panel makes; one that raises is shown so).

    Exposed values are kept as keys and values (13 fields in all), the keys tuple shared while
    it does not change; values that are not a dict are kept as a string, with keys None.
    ``frustrated_for_s`` is computed as the Skill's property does, without its two lookups.
    """
    skill = shown.skill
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
    if type(got) is dict:
        keys = tuple(got)
        if keys == shown.exposed_keys:
            keys = shown.exposed_keys
        else:
            shown.exposed_keys = keys
        exposed_keys: tuple[str, ...] | None = keys
        exposed: tuple[Any, ...] | str = tuple(got.values())
    else:
        exposed_keys, exposed = None, got
    since = skill.frustrated_since_s
    state = skill.state
    if state is None:
        name = value = None
    else:
        _, name, value = _STATES.get(id(state)) or _state(state)
    return (
        shown.name,
        initialized,
        has_been_run,
        skill.timer.elapsed_s() if initialized else None,
        valid,
        skill.last_evaluation,
        None if not initialized else 0.0 if since is None else vision_time_s - since,
        finished,
        name,
        value,
        exposed_keys,
        exposed,
        skill.last_error,
    )


# Values are kept as the runtime made them, and read (and saved) to 6 decimals: 1 um, 1 urad,
# 1 us. A frame read from memory then equals the same frame read back from its file, and "Run
# from here" starts the same run from either. Times of frames stay exact (frame * dt).
_QUANTUM = 1e6


def _q(v: Any) -> Any:
    """A float to 6 decimals (exactly what its JSON text reads back as); others unchanged."""
    if type(v) is float:
        return round(v * _QUANTUM) / _QUANTUM if -1e12 < v < 1e12 else v
    if isinstance(v, float) and -1e12 < v < 1e12:  # numpy's float64
        return round(float(v) * _QUANTUM) / _QUANTUM
    return v


def _q_all(values: Iterable[float]) -> list[float]:
    return [round(v * _QUANTUM) / _QUANTUM if -1e12 < v < 1e12 else v for v in values]


def _exposed_dict(keys: tuple[str, ...] | None, values: Any) -> dict[str, Any] | str:
    if keys is None:
        return values
    return {k: _q(v) for k, v in zip(keys, values, strict=True)}


_ROW_N = 13


def _unflatten_skills(flat: Sequence[Any]) -> list[tuple[int, list[Sequence[Any]]]]:
    """(robot id, rows) from a frame's flat skills: rid, row count, then 13 fields a row."""
    out = []
    i, n = 0, len(flat)
    while i < n:
        rid, count = flat[i], flat[i + 1]
        i += 2
        out.append((rid, [flat[i + k * _ROW_N : i + (k + 1) * _ROW_N] for k in range(count)]))
        i += count * _ROW_N
    return out


# ----- the history API ---------------------------------------------------------------------


class History:
    """Frames of one run, oldest first, with markers: what a timeline shows.

    Indexes run from 0 (the oldest frame kept) to ``len(self) - 1`` (the newest); a live
    Recorder's indexes shift down as it drops old frames, so a UI keeps times or frame
    numbers, not indexes, across frames (``index_of_time``, ``index_of_frame_number``).
    """

    meta: RecordingMeta | None
    _frames: Sequence[tuple[Any, ...]]
    _markers: Sequence[tuple[Any, ...]]  # (seq, kind, frame_number, time_s, label, robot_id, skill)
    _first_seq: int

    def __len__(self) -> int:
        return len(self._frames)

    def _meta(self) -> RecordingMeta:
        if self.meta is None:
            raise IndexError("nothing recorded yet")
        return self.meta

    # ----- frames

    def frame(self, index: int) -> FrameRecord:
        """The frame at ``index`` (negative counts from the newest), as objects."""
        n = len(self._frames)
        i = index + n if index < 0 else index
        if not 0 <= i < n:
            raise IndexError(f"frame index {index} out of range (0..{n - 1})")
        return _decode(self._frames[i], i, self._meta())

    def frames(self) -> Iterator[FrameRecord]:
        for i in range(len(self._frames)):
            yield self.frame(i)

    def time_s(self, index: int) -> float:
        """The time of the frame at ``index`` (cheap: no objects built)."""
        return self._frames[index][_F_TIME]

    def frame_number(self, index: int) -> int:
        return self._frames[index][_F_FRAME]

    @property
    def start_time_s(self) -> float:
        return self._frames[0][_F_TIME] if self._frames else 0.0

    @property
    def end_time_s(self) -> float:
        return self._frames[-1][_F_TIME] if self._frames else 0.0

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
        i = bisect.bisect_left(frames, time_s, key=itemgetter(_F_TIME))  # type: ignore[call-overload]
        if i >= n:
            return n - 1
        if i > 0 and time_s - frames[i - 1][_F_TIME] <= frames[i][_F_TIME] - time_s:
            return i - 1
        return i

    def index_of_frame_number(self, frame_number: int) -> int | None:
        """The index of the frame with this Session frame number, None if not kept."""
        if not self._frames:
            return None
        i = frame_number - self._frames[0][_F_FRAME]
        if 0 <= i < len(self._frames) and self._frames[i][_F_FRAME] == frame_number:
            return i
        return None

    # ----- markers

    def markers(self, kind: MarkerKind | Iterable[MarkerKind] | None = None) -> list[Marker]:
        """Every marker (of a kind, or of any of several kinds), in time order."""
        kinds = _kinds(kind)
        first = self._first_seq
        return [
            Marker(seq - first, fn, t, k, label, rid, skill)
            for seq, k, fn, t, label, rid, skill in list(self._markers)
            if kinds is None or k in kinds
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
        return [c for f in list(self._frames) for c in f[_F_CHANGES]]

    def events(self) -> list[Event]:
        return [e for f in list(self._frames) for e in f[_F_EVENTS]]

    # ----- saving and summary

    def save(self, path: str | os.PathLike[str]) -> Path:
        """Write the frames kept to an MCAP file (atomically); returns its path."""
        return save_recording(self, path)

    def summary(self) -> dict[str, Any]:
        """Play, seed, frames, duration, outcome and marker counts, as plain data."""
        meta = self._meta()
        outcome = self.outcome_marker()
        counts = {k.value: 0 for k in MarkerKind}
        for m in self._markers:
            counts[m[1].value] += 1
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


def _quantized(f: tuple[Any, ...]) -> tuple[Any, ...]:
    """A kept frame with its measured values to 6 decimals and exposed values as dicts: what is
    read back and saved (the same layout, lists for arrays)."""
    q, qa = _q, _q_all
    skills = tuple(
        (
            rid,
            tuple(
                (name, init, run, q(timer), valid, ev, q(frus), fin, state, q(value), _exposed_dict(keys, exp), error)
                for name, init, run, timer, valid, ev, frus, fin, state, value, keys, exp, error in rows
            ),
        )
        for rid, rows in _unflatten_skills(f[_F_SKILLS])
    )
    flat_debug = f[_F_DEBUG]
    debug = tuple(
        (
            rid,
            tuple((q(x), q(y), c) for x, y, c in points),
            tuple((q(x0), q(y0), q(x1), q(y1), c) for x0, y0, x1, y1, c in lines),
            tuple((q(x), q(y), q(r), c) for x, y, r, c in circles),
            tuple((q(x), q(y), text) for x, y, text in texts),
        )
        for rid, points, lines, circles, texts in (flat_debug[i : i + 5] for i in range(0, len(flat_debug), 5))
    )
    flat_valid = f[_F_VALID]
    vb = f[_F_VBALL]
    return (
        f[_F_FRAME],
        f[_F_TIME],
        tuple(qa(f[_F_BALL])),
        f[_F_KEYS],
        qa(_floats(f[_F_WORLD])),
        f[_F_VFRAME],
        f[_F_VTIME],
        (*qa(vb[:5]), bool(vb[5])),
        f[_F_VKEYS],
        qa(_floats(f[_F_VISION])),
        f[_F_DEST_IDS],
        qa(_floats(f[_F_DESTS])),
        skills,
        f[_F_STOPPED],
        tuple(
            (bool(flat_valid[i]), q(flat_valid[i + 1]), bool(flat_valid[i + 2])) for i in range(0, len(flat_valid), 3)
        ),
        debug,
        f[_F_OUTCOME],
        f[_F_REASON],
        f[_F_EVENTS],
        f[_F_CHANGES],
    )


def _decode(raw: tuple[Any, ...], index: int, meta: RecordingMeta) -> FrameRecord:
    f = _quantized(raw)
    world = f[_F_WORLD]
    robots = tuple(
        RobotState(_TEAMS[team], rid, *world[i * _ROBOT_N : (i + 1) * _ROBOT_N])
        for i, (team, rid) in enumerate(f[_F_KEYS])
    )
    vb = f[_F_VBALL]
    vision = VisionFrame(f[_F_VFRAME], f[_F_VTIME], BallObservation(*vb[:5], seen=vb[5]))
    vis = f[_F_VISION]
    ours_ids, theirs_ids = f[_F_VKEYS]
    for i, (team, rid) in enumerate(chain(((Team.OURS, r) for r in ours_ids), ((Team.THEIRS, r) for r in theirs_ids))):
        x, y, h, vx, vy, w, seen = vis[i * _OBS_N : (i + 1) * _OBS_N]
        (vision.ours if team is Team.OURS else vision.theirs)[rid] = RobotObservation(
            team, rid, x, y, h, vx, vy, w, seen=bool(seen)
        )
    dests = f[_F_DESTS]
    destinations = {}
    for i, rid in enumerate(f[_F_DEST_IDS]):
        x, y, rot, dribble, kick, chip, vmax = dests[i * _DEST_N : (i + 1) * _DEST_N]
        destinations[rid] = Destination(x, y, rot, bool(dribble), kick, bool(chip), vmax)
    skills = {rid: tuple(SkillRecord(*row) for row in rows) for rid, rows in f[_F_SKILLS]}
    status = tuple(ValidationStatus(h, s, d) for h, s, d in f[_F_VALID])
    debug = {
        rid: DebugDraw(list(points), list(lines), list(circles), list(texts))
        for rid, points, lines, circles, texts in f[_F_DEBUG]
    }
    return FrameRecord(
        index=index,
        frame_number=f[_F_FRAME],
        time_s=f[_F_TIME],
        ball=BallState(*f[_F_BALL]),
        robot_list=robots,
        vision=vision,
        destinations=destinations,
        skills=skills,
        stopped=frozenset(f[_F_STOPPED]),
        validation_status=status,
        debug=debug,
        outcome=f[_F_OUTCOME],
        reason=f[_F_REASON],
        events=f[_F_EVENTS],
        param_changes=f[_F_CHANGES],
    )


class Recording(History):
    """A finished history: a saved file loaded (``path``), or a Recorder's snapshot."""

    def __init__(
        self,
        meta: RecordingMeta,
        frames: Sequence[tuple[Any, ...]],
        markers: Sequence[tuple[Any, ...]],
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
        self._markers: deque[tuple[Any, ...]] = deque()
        self._first_seq = 0
        self._pending_events: deque[Event] = deque()
        self._pending_changes: deque[tuple[str, str, Any, Any]] = deque()
        self._noted: dict[tuple[str, str], Any] = {}
        self._known_params: dict[str, dict[str, Any]] = {}
        self._last_frame_number = -2
        self._seed: int | None = None
        self._lock = threading.Lock()
        self._hooked: weakref.WeakSet[Session] = weakref.WeakSet()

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

    def note_param_change(self, file: str | os.PathLike[str], key: str, old: Any, new: Any) -> None:
        """A parameter changed (``file``: its params file; ``key``: its name): recorded with
        the next frame, from which it is in force, and marked. Thread-safe."""
        self._noted[(Path(file).stem, key)] = new  # so the reload that follows does not mark it again
        self._pending_changes.append((str(file), key, old, new))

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
        catalog_order = {name: i for i, name in enumerate(session.catalog.classes)}
        self.meta = RecordingMeta(
            play=play.name,
            seed=session.seed,
            vision=session.vision_preset.value,
            params=session.params_in_use(),
            frame_dt_s=session.frame_dt_s,
            roster=tuple((r.team, r.robot_id) for r in session.robot_list),
            assignments={rid: a.skill.get_name() for rid, a in session.assignments.items()},
            validations=tuple(
                ValidationInfo(v.label, v.mode.value, v.kind, dict(v.args), v.hold_s) for v in play.validations
            ),
            division=play.division,
            play_file=str(play.file),
            workbench_version=workbench_version(),
            created_utc=datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        )
        capacity = max(1, math.ceil(self.max_duration_s / session.frame_dt_s - 1e-9))
        self._frames = deque(maxlen=capacity)
        self._markers = deque()
        self._first_seq = 0
        self._seed = session.seed
        self._known_params = self.meta.params
        self._noted = {}
        # Robot keys with the team as its value: a tuple holding only strings and numbers is one
        # the garbage collector stops tracking, so kept frames do not slow its full collections.
        self._keys = tuple((team.value, rid) for team, rid in self.meta.roster)
        self._vkeys: tuple[tuple[int, ...], tuple[int, ...]] = ((), ())
        self._dest_ids = tuple(session.destinations)
        self._dest_objs = tuple(session.destinations.values())
        self._catalog_order = catalog_order
        # Per robot: the skills that can be shown (assigned, or ever run), in panel order.
        self._sources: list[tuple[int, Any, Skill | None, list[_Shown], set[str]]] = []
        for rid, skill_set in session.skill_sets.items():
            assigned = session.assigned_skill(rid)
            shown = [_Shown(assigned)] if assigned is not None else []
            self._sources.append((rid, skill_set, assigned, shown, {e.name for e in shown}))
        self._outcome_seen = session.outcome is not None
        self._last_kick = session.sim.last_kick

    def _on_frame(self, session: Session) -> None:
        if session is not self._session:
            return
        with self._lock:  # take() from another thread sees whole frames
            self._record(session)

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
            while markers and markers[0][0] < self._first_seq:
                markers.popleft()
        seq = self._first_seq + len(frames)
        markers = self._markers

        robot_list = session.robot_list
        keys = self._keys
        if len(robot_list) != len(keys):
            keys = self._keys = tuple((r.team.value, r.robot_id) for r in robot_list)
        world = _packer(_ROBOT_N * len(robot_list))(*_flat(map(_ROBOT, robot_list)))
        vf = session.vision.current
        ours, theirs = vf.ours, vf.theirs
        vkeys = (tuple(ours), tuple(theirs))
        if vkeys == self._vkeys:
            vkeys = self._vkeys
        else:
            self._vkeys = vkeys
        vision = _packer(_OBS_N * (len(ours) + len(theirs)))(*_flat(map(_OBS, chain(ours.values(), theirs.values()))))
        dests = _packer(_DEST_N * len(self._dest_objs))(*_flat(map(_DEST, self._dest_objs)))

        vt = vf.time_s
        skills: list[Any] = []  # flat: rid, row count, then 13 fields a row (see _unflatten_skills)
        for rid, skill_set, assigned, shown, shown_names in self._sources:
            ran = skill_set.last_ran
            if ran:
                for name in ran:
                    if name not in shown_names:
                        shown_names.add(name)
                        self._add_shown(shown, assigned, skill_set.skills[name])
            at = len(skills)
            count = 0
            for entry in shown:
                name = entry.name
                skill = entry.skill
                has_run = name in ran
                if has_run or skill is assigned or skill.initialized or skill.last_error:
                    if not count:
                        skills += (rid, 0)
                    count += 1
                    skills += _skill_row(entry, has_run, vt)
                    since = skill.frustrated_since_s
                    if has_run and since is not None and since == vt:
                        label = f"{name} frustrated (robot {rid})"
                        markers.append((seq, MarkerKind.FRUSTRATED, fn, t, label, rid, name))
            if count:
                skills[at + 1] = count
        stopped = tuple([rid for rid, a in session.assignments.items() if a.stopped])
        validations = tuple(_flat(map(_STATUS, session.validation_status)))
        debug: list[Any] = []  # flat: rid, points, lines, circles, texts for each robot that drew
        for rid, skill_set in session.skill_sets.items():
            d = skill_set.debug
            if d.points or d.lines or d.circles or d.texts:
                debug += (rid, tuple(d.points), tuple(d.lines), tuple(d.circles), tuple(d.texts))

        events: tuple[Event, ...] = ()
        if self._pending_events:
            got = []
            while self._pending_events:
                event = self._pending_events.popleft()
                got.append(event)
                kind = _EVENT_MARKERS.get(event.kind)
                if kind is not None:
                    label = f"{event.kind.value}: {event.message.splitlines()[0] if event.message else ''}"
                    markers.append((seq, kind, fn, t, label, event.robot_id, event.skill))
            events = tuple(got)
        changes: tuple[ParamChange, ...] = ()
        if self._pending_changes:
            got_changes = []
            while self._pending_changes:
                file, key, old, new = self._pending_changes.popleft()
                change = ParamChange(fn, t, file, key, old, new)
                got_changes.append(change)
                markers.append((seq, MarkerKind.PARAM_CHANGE, fn, t, _change_label(change), None, Path(file).stem))
            changes = tuple(got_changes)
        kick = session.sim.last_kick
        if kick is not self._last_kick:
            self._last_kick = kick
            if kick is not None:
                (team, rid), speed, chip = kick
                what = "chipped" if chip else "kicked"
                label = f"{team.value} {rid} {what} at {speed:.2f} m/s"
                markers.append((seq, MarkerKind.KICK, fn, t, label, rid if team is Team.OURS else None, None))
        outcome = session.outcome
        if outcome is not None and not self._outcome_seen:
            self._outcome_seen = True
            markers.append((seq, MarkerKind.OUTCOME, fn, t, f"{outcome.value}: {session.reason}", None, None))

        frames.append(
            (
                fn,
                t,
                _BALL(session.ball),
                keys,
                world,
                vf.frame_number,
                vt,
                _VBALL(vf.ball),
                vkeys,
                vision,
                self._dest_ids,
                dests,
                tuple(skills),
                stopped,
                validations,
                tuple(debug),
                outcome,
                session.reason,
                events,
                changes,
            )
        )

    def _add_shown(self, shown: list[_Shown], assigned: Skill | None, skill: Skill) -> None:
        """A skill ran for the first time: show it from now on, in the panel's order."""
        shown.append(_Shown(skill))
        order = self._catalog_order
        shown.sort(key=lambda e: (e.skill is not assigned, order.get(e.name, len(order))))

    def _on_event(self, session: Session, event: Event) -> None:
        if session is not self._session:
            return
        self._pending_events.append(event)
        if event.kind is EventKind.PARAMS_LOADED and self.meta is not None:
            # A reload (the watcher, the browser, a test): record every value that changed and
            # was not noted already by whoever changed it.
            now = session.params_in_use()
            for skill, values in now.items():
                before = self._known_params.get(skill, {})
                for key, new in values.items():
                    old = before.get(key)
                    if old != new and self._noted.get((skill, key), _MISSING) != new:
                        self._pending_changes.append((str(session.params.path(skill)), key, old, new))
            self._known_params = now
            self._noted = {}


_MISSING = object()
_EVENT_MARKERS = {
    EventKind.PARAMS_LOADED: MarkerKind.RELOAD,
    EventKind.PARAMS_ERROR: MarkerKind.RELOAD,
    EventKind.SKILL_ERROR: MarkerKind.SKILL_ERROR,
}


def _change_label(c: ParamChange) -> str:
    return f"{Path(c.file).stem}.{c.key}: {c.old!r} -> {c.new!r}"


# ----- MCAP: saving ----------------------------------------------------------------------

_NUM = {"type": "number"}
_NUM_OR_NULL = {"type": ["number", "null"]}
_BOOL = {"type": "boolean"}
_STR = {"type": "string"}
_STR_OR_NULL = {"type": ["string", "null"]}
_INT = {"type": "integer"}
_INT_OR_NULL = {"type": ["integer", "null"]}


def _obj(title: str, props: dict[str, Any], *, doc: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {"type": "object", "title": title, "properties": props, "required": list(props)}
    if doc:
        out["description"] = doc
    return out


def _frame_schema(name: str, doc: str, props: dict[str, Any]) -> dict[str, Any]:
    schema = _obj(name, {"frame": _INT, "t": _NUM, **props}, doc=doc)
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    return schema


_POSE = {"x": _NUM, "y": _NUM, "heading": _NUM, "vx": _NUM, "vy": _NUM, "omega": _NUM}
_TEAM = {"type": "string", "enum": [t.value for t in Team]}

# topic -> (schema name, JSON schema). "frame" is the Session frame number, "t" its time (s).
SCHEMAS: dict[str, tuple[str, dict[str, Any]]] = {
    "/world": (
        "skill_workbench.World",
        _frame_schema(
            "World",
            "The true world after the frame's physics (m, m/s, rad, rad/s; z: ball height)",
            {
                "ball": _obj("Ball", {"x": _NUM, "y": _NUM, "z": _NUM, "vx": _NUM, "vy": _NUM, "vz": _NUM}),
                "robots": {"type": "array", "items": _obj("Robot", {"team": _TEAM, "id": _INT, **_POSE})},
            },
        ),
    ),
    "/vision": (
        "skill_workbench.Vision",
        _frame_schema(
            "Vision",
            "The vision frame the skills saw this frame (vision_frame/vision_t: its own number and time)",
            {
                "vision_frame": _INT,
                "vision_t": _NUM,
                "ball": _obj(
                    "BallObservation", {"x": _NUM, "y": _NUM, "z": _NUM, "vx": _NUM, "vy": _NUM, "seen": _BOOL}
                ),
                "robots": {
                    "type": "array",
                    "items": _obj("RobotObservation", {"team": _TEAM, "id": _INT, **_POSE, "seen": _BOOL}),
                },
            },
        ),
    ),
    "/destinations": (
        "skill_workbench.Destinations",
        _frame_schema(
            "Destinations",
            "Each of our robots' Destination at the end of the frame (kicks are one-shots, already cleared)",
            {
                "destinations": {
                    "type": "array",
                    "items": _obj(
                        "Destination",
                        {
                            "id": _INT,
                            "x": _NUM,
                            "y": _NUM,
                            "rotation": _NUM,
                            "dribble": _BOOL,
                            "kick_speed_mps": _NUM,
                            "chip": _BOOL,
                            "max_speed_mps": _NUM,
                        },
                    ),
                }
            },
        ),
    ),
    "/skills": (
        "skill_workbench.Skills",
        _frame_schema(
            "Skills",
            "The live skill panel: per robot, the skills shown (assigned first); stopped: robots stopped by an error",
            {
                "stopped": {"type": "array", "items": _INT},
                "robots": {
                    "type": "array",
                    "items": _obj(
                        "RobotSkills",
                        {
                            "id": _INT,
                            "skills": {
                                "type": "array",
                                "items": _obj(
                                    "SkillState",
                                    {
                                        "name": _STR,
                                        "initialized": _BOOL,
                                        "has_been_run": _BOOL,
                                        "timer_s": _NUM_OR_NULL,
                                        "is_valid": {"type": ["boolean", "string"]},
                                        "evaluate": {"type": ["boolean", "null"]},
                                        "frustrated_for_s": _NUM_OR_NULL,
                                        "is_finished": {"type": ["boolean", "string", "null"]},
                                        "state": _STR_OR_NULL,
                                        "state_value": {},
                                        "exposed": {"type": ["object", "string"]},
                                        "last_error": _STR_OR_NULL,
                                    },
                                ),
                            },
                        },
                    ),
                },
            },
        ),
    ),
    "/validations": (
        "skill_workbench.Validations",
        _frame_schema(
            "Validations",
            "Each of the play's validations: holds now; since_s: holding since (eventually); satisfied",
            {
                "validations": {
                    "type": "array",
                    "items": _obj(
                        "ValidationStatus",
                        {"label": _STR, "holds": _BOOL, "since_s": _NUM_OR_NULL, "satisfied": _BOOL},
                    ),
                }
            },
        ),
    ),
    "/debug": (
        "skill_workbench.Debug",
        _frame_schema(
            "Debug",
            "What the skills drew this frame, per robot (only frames with drawing have a message)",
            {
                "robots": {
                    "type": "array",
                    "items": _obj(
                        "DebugDraw",
                        {
                            "id": _INT,
                            "points": {"type": "array", "items": _obj("Point", {"x": _NUM, "y": _NUM, "color": {}})},
                            "lines": {
                                "type": "array",
                                "items": _obj("Line", {"x0": _NUM, "y0": _NUM, "x1": _NUM, "y1": _NUM, "color": {}}),
                            },
                            "circles": {
                                "type": "array",
                                "items": _obj("Circle", {"x": _NUM, "y": _NUM, "radius_m": _NUM, "color": {}}),
                            },
                            "texts": {"type": "array", "items": _obj("Text", {"x": _NUM, "y": _NUM, "text": _STR})},
                        },
                    ),
                }
            },
        ),
    ),
    "/outcome": (
        "skill_workbench.Outcome",
        _frame_schema(
            "Outcome",
            "The run's outcome, from this frame on",
            {"outcome": {"type": ["string", "null"], "enum": [o.value for o in Outcome] + [None]}, "reason": _STR},
        ),
    ),
    "/events": (
        "skill_workbench.Event",
        _frame_schema(
            "Event",
            "Something the runtime reported during (or just before) this frame",
            {
                "kind": {"type": "string", "enum": [k.value for k in EventKind]},
                "message": _STR,
                "event_t": _NUM,
                "robot_id": _INT_OR_NULL,
                "skill": _STR_OR_NULL,
                "traceback": _STR_OR_NULL,
            },
        ),
    ),
    "/param_changes": (
        "skill_workbench.ParamChange",
        _frame_schema(
            "ParamChange",
            "A parameter's new value, in force from this frame on",
            {"file": _STR, "key": _STR, "old": {}, "new": {}},
        ),
    ),
    "/markers": (
        "skill_workbench.Marker",
        _frame_schema(
            "Marker",
            "A moment on the timeline: outcome, param_change, reload, frustrated, skill_error, kick",
            {
                "kind": {"type": "string", "enum": [k.value for k in MarkerKind]},
                "label": _STR,
                "robot_id": _INT_OR_NULL,
                "skill": _STR_OR_NULL,
            },
        ),
    ),
}


def _plain(value: Any) -> Any:
    """A value as JSON can hold it, losslessly where it can: non-finite floats are tagged."""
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


def _color(c: Any) -> Any:
    return list(c) if isinstance(c, tuple | list) else c


def _skill_json(row: tuple[Any, ...]) -> dict[str, Any]:
    name, init, run, timer, valid, evaluation, frustrated, finished, state, state_value, exposed, error = row
    return {
        "name": name,
        "initialized": init,
        "has_been_run": run,
        "timer_s": _plain(timer),
        "is_valid": valid,
        "evaluate": evaluation,
        "frustrated_for_s": _plain(frustrated),
        "is_finished": finished,
        "state": state,
        "state_value": _plain(state_value),
        "exposed": _plain(exposed),
        "last_error": error,
    }


def _frame_messages(raw: tuple[Any, ...], meta: RecordingMeta) -> Iterator[tuple[str, dict[str, Any]]]:
    """The messages of one frame, by topic (JSON-ready dicts)."""
    f = _quantized(raw)
    fn, t = f[_F_FRAME], f[_F_TIME]
    bx, by, bz, bvx, bvy, bvz = f[_F_BALL]
    world = f[_F_WORLD]
    yield (
        "/world",
        {
            "frame": fn,
            "t": t,
            "ball": {"x": bx, "y": by, "z": bz, "vx": bvx, "vy": bvy, "vz": bvz},
            "robots": [
                {"team": team, "id": rid, **dict(zip(_POSE, world[i * _ROBOT_N : (i + 1) * _ROBOT_N], strict=True))}
                for i, (team, rid) in enumerate(f[_F_KEYS])
            ],
        },
    )
    vb = f[_F_VBALL]
    vis = f[_F_VISION]
    ours_ids, theirs_ids = f[_F_VKEYS]
    vrobots = []
    for i, (team, rid) in enumerate(chain(((Team.OURS, r) for r in ours_ids), ((Team.THEIRS, r) for r in theirs_ids))):
        x, y, h, vx, vy, w, seen = vis[i * _OBS_N : (i + 1) * _OBS_N]
        pose = {"x": x, "y": y, "heading": h, "vx": vx, "vy": vy, "omega": w}
        vrobots.append({"team": team.value, "id": rid, **pose, "seen": bool(seen)})
    yield (
        "/vision",
        {
            "frame": fn,
            "t": t,
            "vision_frame": f[_F_VFRAME],
            "vision_t": f[_F_VTIME],
            "ball": {"x": vb[0], "y": vb[1], "z": vb[2], "vx": vb[3], "vy": vb[4], "seen": bool(vb[5])},
            "robots": vrobots,
        },
    )
    dests = f[_F_DESTS]
    out = []
    for i, rid in enumerate(f[_F_DEST_IDS]):
        x, y, rot, dribble, kick, chip, vmax = dests[i * _DEST_N : (i + 1) * _DEST_N]
        out.append(
            {
                "id": rid,
                "x": x,
                "y": y,
                "rotation": rot,
                "dribble": bool(dribble),
                "kick_speed_mps": kick,
                "chip": bool(chip),
                "max_speed_mps": vmax,
            }
        )
    yield "/destinations", {"frame": fn, "t": t, "destinations": out}
    yield (
        "/skills",
        {
            "frame": fn,
            "t": t,
            "stopped": list(f[_F_STOPPED]),
            "robots": [
                {
                    "id": rid,
                    "skills": [_skill_json(row) for row in rows],
                }
                for rid, rows in f[_F_SKILLS]
            ],
        },
    )
    labels = [v.label for v in meta.validations]
    yield (
        "/validations",
        {
            "frame": fn,
            "t": t,
            "validations": [
                {"label": labels[i] if i < len(labels) else "", "holds": h, "since_s": s, "satisfied": d}
                for i, (h, s, d) in enumerate(f[_F_VALID])
            ],
        },
    )
    if f[_F_DEBUG]:
        yield (
            "/debug",
            {
                "frame": fn,
                "t": t,
                "robots": [
                    {
                        "id": rid,
                        "points": [{"x": x, "y": y, "color": _color(c)} for x, y, c in points],
                        "lines": [{"x0": a, "y0": b, "x1": c, "y1": d, "color": _color(k)} for a, b, c, d, k in lines],
                        "circles": [{"x": x, "y": y, "radius_m": r, "color": _color(c)} for x, y, r, c in circles],
                        "texts": [{"x": x, "y": y, "text": str(s)} for x, y, s in texts],
                    }
                    for rid, points, lines, circles, texts in f[_F_DEBUG]
                ],
            },
        )
    for e in f[_F_EVENTS]:
        yield (
            "/events",
            {
                "frame": fn,
                "t": t,
                "kind": e.kind.value,
                "message": e.message,
                "event_t": e.time_s,
                "robot_id": e.robot_id,
                "skill": e.skill,
                "traceback": e.traceback,
            },
        )
    for c in f[_F_CHANGES]:
        change = {"file": c.file, "key": c.key, "old": _plain(c.old), "new": _plain(c.new)}
        yield "/param_changes", {"frame": fn, "t": t, **change}


def _meta_record(meta: RecordingMeta, history: History) -> dict[str, str]:
    """The MCAP metadata record: every value a string (nested ones as JSON)."""
    return {
        "format_version": str(meta.format_version),
        "workbench_version": meta.workbench_version,
        "play": meta.play,
        "play_file": meta.play_file,
        "seed": str(meta.seed),
        "vision": meta.vision,
        "division": meta.division or "",
        "frame_dt_s": repr(meta.frame_dt_s),
        "params": json.dumps(_plain(meta.params), sort_keys=True),
        "roster": json.dumps([[team.value, rid] for team, rid in meta.roster]),
        "assignments": json.dumps({str(k): v for k, v in meta.assignments.items()}),
        "validations": json.dumps(
            [
                {"label": v.label, "mode": v.mode, "kind": v.kind, "args": _plain(v.args), "hold_s": v.hold_s}
                for v in meta.validations
            ]
        ),
        "created_utc": meta.created_utc,
        "frames": str(len(history)),
        "reproduce": meta.reproduce,
    }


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
            writer.add_metadata(METADATA_NAME, _meta_record(meta, history))
            channels = {}
            for topic, (name, schema) in SCHEMAS.items():
                schema_id = writer.register_schema(name, "jsonschema", json.dumps(schema).encode())
                channels[topic] = writer.register_channel(topic, "json", schema_id)
            dumps = json.JSONEncoder(separators=(",", ":"), check_circular=False).encode
            first = history._first_seq
            markers_by_seq: dict[int, list[tuple[Any, ...]]] = {}
            for m in history._markers:
                markers_by_seq.setdefault(m[0] - first, []).append(m)
            last_outcome: tuple[Any, str] = (None, "")
            for i, f in enumerate(history._frames):
                fn = f[_F_FRAME]
                ns = round(f[_F_TIME] * 1e9)
                for topic, message in _frame_messages(f, meta):
                    try:
                        data = dumps(message).encode()
                    except (TypeError, ValueError) as exc:  # a value the topic's schema does not declare
                        raise RecordingError(target, f"frame {fn}, {topic}: {exc} (a bug: please report it)") from exc
                    writer.add_message(channels[topic], ns, data, ns, sequence=fn)
                outcome = (f[_F_OUTCOME], f[_F_REASON])
                if outcome != last_outcome:
                    last_outcome = outcome
                    value = None if outcome[0] is None else outcome[0].value
                    body = {"frame": fn, "t": f[_F_TIME], "outcome": value, "reason": outcome[1]}
                    writer.add_message(channels["/outcome"], ns, dumps(body).encode(), ns, sequence=fn)
                for _seq, kind, _fn, t, label, rid, skill in markers_by_seq.get(i, ()):
                    body = {"frame": fn, "t": t, "kind": kind.value, "label": label, "robot_id": rid, "skill": skill}
                    writer.add_message(channels["/markers"], ns, dumps(body).encode(), ns, sequence=fn)
            writer.finish()
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


# ----- MCAP: loading ---------------------------------------------------------------------


def load_recording(path: str | os.PathLike[str]) -> Recording:
    """Read a recording saved by :func:`save_recording`.

    RecordingError (file and reason) for a missing, truncated or foreign file, or one from a
    newer format version; never another exception for bad input.
    """
    from mcap.exceptions import EndOfFile, McapError
    from mcap.records import Channel, Footer, Message, Metadata
    from mcap.stream_reader import StreamReader

    p = Path(path)
    try:
        with p.open("rb") as stream:
            head = stream.read(8)
            if head != b"\x89MCAP0\r\n":
                raise RecordingError(p, "not an MCAP file (not a Skill Workbench recording)")
            stream.seek(0)
            meta_record: dict[str, str] | None = None
            topics: dict[int, str] = {}
            messages: list[tuple[str, bytes]] = []
            ended = False
            for record in StreamReader(stream, validate_crcs=True).records:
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
    if version > FORMAT_VERSION:
        writer = meta_record.get("workbench_version", "?")
        raise RecordingError(
            p,
            f"recording format {version} is newer than this workbench reads ({FORMAT_VERSION}); "
            f"it was written by skill-workbench {writer}: upgrade to open it",
        )
    try:
        meta = _read_meta(meta_record)
        frames, markers = _read_frames(messages, meta)
    except (KeyError, ValueError, TypeError, IndexError, AttributeError) as exc:
        raise RecordingError(p, f"damaged recording ({_why(exc)})") from None
    if not frames:
        raise RecordingError(p, "the recording has no frames")
    return Recording(meta, frames, markers, path=p)


def _why(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0]}" if text else type(exc).__name__


def _read_meta(m: dict[str, str]) -> RecordingMeta:
    return RecordingMeta(
        play=m["play"],
        seed=int(m["seed"]),
        vision=m["vision"],
        params=_unplain(json.loads(m["params"])),
        frame_dt_s=float(m["frame_dt_s"]),
        roster=tuple((Team(team), int(rid)) for team, rid in json.loads(m["roster"])),
        assignments={int(k): v for k, v in json.loads(m["assignments"]).items()},
        validations=tuple(
            ValidationInfo(v["label"], v["mode"], v["kind"], _unplain(v["args"]), float(v["hold_s"]))
            for v in json.loads(m["validations"])
        ),
        division=m.get("division") or None,
        play_file=m.get("play_file", ""),
        workbench_version=m.get("workbench_version", "?"),
        format_version=int(m["format_version"]),
        created_utc=m.get("created_utc", ""),
    )


def _tuple_color(c: Any) -> Any:
    return tuple(c) if isinstance(c, list) else c


def _read_frames(
    messages: list[tuple[str, bytes]], meta: RecordingMeta
) -> tuple[list[tuple[Any, ...]], list[tuple[Any, ...]]]:
    """Messages back into the compact frames a Recorder keeps (and the markers)."""
    by_frame: dict[int, dict[str, Any]] = {}
    order: list[int] = []
    loads = json.loads
    for topic, data in messages:
        if topic not in SCHEMAS:
            continue  # a channel a later version added: not ours to read
        body = loads(data)
        fn = body["frame"]
        slot = by_frame.get(fn)
        if slot is None:
            slot = by_frame[fn] = {"events": [], "changes": [], "markers": []}
            order.append(fn)
        if topic == "/events":
            slot["events"].append(body)
        elif topic == "/param_changes":
            slot["changes"].append(body)
        elif topic == "/markers":
            slot["markers"].append(body)
        else:
            slot[topic] = body
    order.sort()
    roster_cache: dict[tuple[RobotKey, ...], tuple[RobotKey, ...]] = {}
    frames: list[tuple[Any, ...]] = []
    markers: list[tuple[Any, ...]] = []
    outcome: Outcome | None = None
    reason = ""
    for seq, fn in enumerate(order):
        slot = by_frame[fn]
        w, v, d, s, val = slot["/world"], slot["/vision"], slot["/destinations"], slot["/skills"], slot["/validations"]
        t = w["t"]
        b = w["ball"]
        keys = tuple((r["team"], r["id"]) for r in w["robots"])
        if not all(team in _TEAMS for team, _ in keys):
            raise ValueError(f"unknown team in frame {fn}")
        keys = roster_cache.setdefault(keys, keys)
        world = array("d", [r[k] for r in w["robots"] for k in ("x", "y", "heading", "vx", "vy", "omega")]).tobytes()
        vb = v["ball"]
        ours_ids = tuple(r["id"] for r in v["robots"] if r["team"] == _OURS)
        theirs_ids = tuple(r["id"] for r in v["robots"] if r["team"] == _THEIRS)
        vrobots = [r for r in v["robots"] if r["team"] == _OURS] + [r for r in v["robots"] if r["team"] == _THEIRS]
        vision = array(
            "d", [float(r[k]) for r in vrobots for k in ("x", "y", "heading", "vx", "vy", "omega", "seen")]
        ).tobytes()
        dest_ids = tuple(x["id"] for x in d["destinations"])
        dests = array(
            "d",
            [
                float(x[k])
                for x in d["destinations"]
                for k in ("x", "y", "rotation", "dribble", "kick_speed_mps", "chip", "max_speed_mps")
            ],
        ).tobytes()
        skills: list[Any] = []
        for r in s["robots"]:
            skills += (r["id"], len(r["skills"]))
            for k in r["skills"]:
                exposed = _unplain(k["exposed"])
                exposed_keys = tuple(exposed) if isinstance(exposed, dict) else None
                exposed_values = tuple(exposed.values()) if isinstance(exposed, dict) else exposed
                skills += (
                    k["name"],
                    k["initialized"],
                    k["has_been_run"],
                    _unplain(k["timer_s"]),
                    k["is_valid"],
                    k["evaluate"],
                    _unplain(k["frustrated_for_s"]),
                    k["is_finished"],
                    k["state"],
                    _unplain(k["state_value"]),
                    exposed_keys,
                    exposed_values,
                    k["last_error"],
                )
        validations = tuple(v for x in val["validations"] for v in (x["holds"], x["since_s"], x["satisfied"]))
        debug: list[Any] = []
        for r in slot.get("/debug", {"robots": []})["robots"]:
            debug += (
                r["id"],
                tuple((p["x"], p["y"], _tuple_color(p["color"])) for p in r["points"]),
                tuple((p["x0"], p["y0"], p["x1"], p["y1"], _tuple_color(p["color"])) for p in r["lines"]),
                tuple((p["x"], p["y"], p["radius_m"], _tuple_color(p["color"])) for p in r["circles"]),
                tuple((p["x"], p["y"], p["text"]) for p in r["texts"]),
            )
        if "/outcome" in slot:
            o = slot["/outcome"]
            outcome = None if o["outcome"] is None else Outcome(o["outcome"])
            reason = o["reason"]
        events = tuple(
            Event(EventKind(e["kind"]), e["message"], e["event_t"], e["robot_id"], e["skill"], e["traceback"])
            for e in slot["events"]
        )
        changes = tuple(
            ParamChange(fn, c["t"], c["file"], c["key"], _unplain(c["old"]), _unplain(c["new"]))
            for c in slot["changes"]
        )
        for m in slot["markers"]:
            markers.append((seq, MarkerKind(m["kind"]), fn, m["t"], m["label"], m["robot_id"], m["skill"]))
        frames.append(
            (
                fn,
                t,
                (b["x"], b["y"], b["z"], b["vx"], b["vy"], b["vz"]),
                keys,
                world,
                v["vision_frame"],
                v["vision_t"],
                (vb["x"], vb["y"], vb["z"], vb["vx"], vb["vy"], float(vb["seen"])),
                (ours_ids, theirs_ids),
                vision,
                dest_ids,
                dests,
                tuple(skills),
                tuple(s["stopped"]),
                validations,
                tuple(debug),
                outcome,
                reason,
                events,
                changes,
            )
        )
    return frames, markers


# ----- run from here ---------------------------------------------------------------------


def run_from_here(
    history: History,
    index: int,
    workspace: Workspace,
    *,
    overrides: Mapping[str, Mapping[str, Any]] | None = None,
    catalog: SkillCatalog | None = None,
    on_event: Callable[[Event], None] | None = None,
) -> Session:
    """A new Session of the recorded play, with the world of frame ``index``, ready to step.

    The play is read anew from the workspace, with the current params files (and
    ``overrides``), the recording's seed and vision preset; the ball and every robot are
    put where they were in that frame, with their velocities, and our robots' Destinations
    as they were. The new run's clock starts at 0 (a full timeout), its skills start
    uninitialized, realistic vision's tracker starts afresh. It is deterministic: two
    sessions built from the same frame step identically.

    RecordingError if the play is gone, cannot start, or no longer has the recorded robots.
    """
    from workbench.config.params import ParamsError
    from workbench.plays.play import load_play

    meta = history._meta()
    frame = history.frame(index)
    where = getattr(history, "path", None) or f"recording of {meta.play}"
    if meta.play not in workspace.play_names():
        raise RecordingError(where, f"the recorded play {meta.play!r} is not in {workspace.plays_dir}")
    catalog = catalog or workspace.skills()
    try:
        play = load_play(workspace.play_file(meta.play), skill_names=set(catalog.classes))
        session = Session(
            workspace,
            play,
            seed=meta.seed,
            vision=VisionPreset(meta.vision),
            overrides=overrides,
            catalog=catalog,
            on_event=on_event,
        )
        session.restore_world(frame.ball, frame.robot_list, destinations=frame.destinations)
    except ParamsError as exc:
        raise RecordingError(where, f"play {meta.play!r} cannot start: {exc}") from None
    except KeyError as exc:
        raise RecordingError(where, f"play {meta.play!r} changed since it was recorded: {exc.args[0]}") from None
    return session


# ----- headless recording (workbench run --record) -----------------------------------------


def record_trials(
    workspace: Workspace,
    play: Play,
    *,
    trials: int,
    seed: int = 0,
    vision: VisionPreset = VisionPreset.PERFECT,
    overrides: Mapping[str, Mapping[str, Any]] | None = None,
    directory: str | os.PathLike[str],
    only_failures: bool = False,
    on_trial: Callable[[TrialRecord, Path | None], None] | None = None,
) -> list[tuple[TrialRecord, Path | None]]:
    """Run trials here, one after another, recording each; save every one (or only those that
    did not succeed) as ``DIR/<play>-seed<S>-<outcome>.mcap``. Trial i uses seed ``seed + i``.

    The recorder keeps the whole trial (the play's timeout plus a second, at least 120 s).
    Returns each trial's record and the file written (None when not written).
    """
    from workbench.trials.batch import TrialRecord, params_hash

    out_dir = Path(directory)
    recorder = Recorder(max_duration_s=max(DEFAULT_MAX_DURATION_S, play.timeout_s + 1.0))
    session: Session | None = None
    results: list[tuple[TrialRecord, Path | None]] = []
    for i in range(trials):
        if session is None:
            session = Session(workspace, play, seed=seed + i, vision=vision, overrides=overrides)
            recorder.attach(session)
        else:
            session.reset(seed + i)
        result: TrialResult = session.run_to_end()
        params = session.params_in_use()
        record = TrialRecord(result, params, params_hash(params))
        written: Path | None = None
        if len(recorder) and not (only_failures and result.outcome is Outcome.SUCCESS):
            written = recorder.save(out_dir / f"{play.name}-seed{result.seed}-{result.outcome.value}.mcap")
        results.append((record, written))
        if on_trial is not None:
            on_trial(record, written)
    return results


def format_recording_summary(history: History) -> str:
    """A few lines for the terminal: what, how long, the outcome and the markers."""
    s = history.summary()
    where = getattr(history, "path", None)
    head = f"{where}: " if where else ""
    lines = [
        f"{head}play {s['play']}, seed {s['seed']}, {s['vision']} vision, {s['frames']} frames, "
        f"{s['duration_s']:.2f} s ({s['start_time_s']:.2f}-{s['end_time_s']:.2f} s), "
        f"outcome {s['outcome'] or '(none: the run had not ended)'}",
        f"recorded by skill-workbench {s['workbench_version']} (format {s['format_version']}); "
        f"reproduce: {s['reproduce']}",
    ]
    counts = ", ".join(f"{k} {v}" for k, v in s["markers"].items() if v)
    lines.append(f"markers: {counts or 'none'}")
    shown = history.markers()
    for m in shown[:20]:
        lines.append(f"  {m.time_s:7.2f} s  {m.kind.value:13s} {m.label}")
    if len(shown) > 20:
        lines.append(f"  ... and {len(shown) - 20} more")
    return "\n".join(lines)


def accepts_keyword(fn: Callable[..., Any], name: str) -> bool:
    """Whether ``fn`` takes a keyword argument ``name`` (for optional hooks such as serve_replay)."""
    try:
        params = inspect.signature(fn).parameters
    except (TypeError, ValueError):
        return False
    return name in params or any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params.values())
