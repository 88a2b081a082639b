"""The recorded frame's declaration: :class:`FrameRecord` and its parts, markers, the metadata.

This module is the one description of what a recording holds. Everything else is derived
from these dataclasses by :mod:`workbench.recording.codec`: the compact form a Recorder keeps,
the MCAP topics and their JSON schemas (field types from the annotations, descriptions from
the docstrings and ``field(metadata={"doc": ...})``), the messages written and their reading
back. A field added here appears in memory, in the schema, in the file and in the reader.

Field metadata a codec reads: ``topic`` (the MCAP topic the field is written on; the frame's
``frame_number`` and ``time_s`` have none and head every message), ``doc`` (its description),
``exact`` (a time kept exactly instead of to 6 decimals), ``recorded`` (False: not kept, such
as a frame's index in its history), ``json`` (a key in the file other than the field's name),
``held`` (a skill row's field that changes rarely, its code version: kept once for each robot
and skill where it changes, not in every frame's row; every frame read back has it).
Types declared elsewhere (BallState, RobotState, VisionFrame, Destination, ValidationStatus,
Event) are used as they are: their field names are the file's keys.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any, NamedTuple

from workbench.model.destination import Destination
from workbench.model.world import BallState, RobotKey, RobotState, Team
from workbench.runtime.runner import Outcome, ValidationStatus
from workbench.runtime.skill import Event
from workbench.runtime.vision import VisionFrame, VisionPreset

__all__ = [
    "FORMAT_VERSION",
    "Color",
    "DebugCircle",
    "DebugLine",
    "DebugPoint",
    "DebugRecord",
    "DebugText",
    "FrameRecord",
    "Marker",
    "MarkerKind",
    "ParamChange",
    "PathPoint",
    "RecordingMeta",
    "SkillRecord",
    "ValidationInfo",
]

# Bump when a reader of the old version could not read the new files. 2: the messages are
# the declaration's fields by name (frame_number/time_s, robot_list, robot_id, destinations
# and per-robot parts as objects keyed by robot id, one /events and /param_changes message a frame).
FORMAT_VERSION = 2


def _meta(doc: str, *, topic: str | None = None, exact: bool = False, recorded: bool = True,
          held: bool = False) -> dict[str, Any]:
    out: dict[str, Any] = {"doc": doc}
    if held:
        out["held"] = True
    if topic is not None:
        out["topic"] = topic
    if exact:
        out["exact"] = True
    if not recorded:
        out["recorded"] = False
    return out


class MarkerKind(enum.Enum):
    """What a timeline marker marks."""

    OUTCOME = "outcome"  # the run ended: success, failure or timeout
    PARAM_CHANGE = "param_change"  # one parameter changed value (noted, or found at a reload)
    RELOAD = "reload"  # params were reloaded from their files (or a reload failed)
    FRUSTRATED = "frustrated"  # a skill's evaluate() turned False (frustration onset)
    SKILL_ERROR = "skill_error"  # a skill hook raised
    KICK = "kick"  # a robot's kicker fired
    CODE_RELOAD = "code_reload"  # skill code was reloaded from its file (or a reload failed)


@dataclass(frozen=True, slots=True)
class Marker:
    """A moment on the timeline: outcome, param_change, reload, frustrated, skill_error, kick, code_reload.

    ``index`` is the frame's position in the history it came from (not written: a file's
    markers are placed by frame number)."""

    index: int = field(metadata=_meta("the frame's position in its history", recorded=False))
    frame_number: int = field(metadata=_meta("the Session frame number marked"))
    time_s: float = field(metadata=_meta("the frame's time (s)", exact=True))
    kind: MarkerKind = field(metadata=_meta("what is marked"))
    label: str = field(metadata=_meta("one line for the timeline"))
    robot_id: int | None = field(default=None, metadata=_meta("our robot concerned, if one is"))
    skill: str | None = field(default=None, metadata=_meta("the skill (or params file) concerned, if one is"))


@dataclass(frozen=True, slots=True)
class ParamChange:
    """A parameter's new value, in force from frame ``frame_number`` on."""

    frame_number: int = field(metadata=_meta("the first frame that runs with the new value"))
    time_s: float = field(metadata=_meta("that frame's time (s)", exact=True))
    file: str = field(metadata=_meta("the params file"))
    key: str = field(metadata=_meta("the parameter's name"))
    old: Any = field(metadata=_meta("the value before"))
    new: Any = field(metadata=_meta("the value from this frame on"))


@dataclass(frozen=True, slots=True)
class SkillRecord:
    """One skill's row in the live panel, as it was at the end of a frame.

    ``timer_s`` and ``frustrated_for_s`` are None while the skill is not initialized,
    ``is_finished`` while it has no params; a query that raised shows as ``"raised Name"``.
    ``state`` is the state Enum member's name, ``state_value`` its value.
    """

    name: str = field(metadata=_meta("the skill's name (its file stem)"))
    initialized: bool = field(metadata=_meta("initialize() has run since the last reset"))
    has_been_run: bool = field(metadata=_meta("the skill ran this frame"))
    timer_s: float | None = field(metadata=_meta("the skill's timer (s); null while not initialized"))
    is_valid: bool | str = field(metadata=_meta("is_valid(), or 'raised Name'"))
    last_evaluation: bool | None = field(metadata=_meta("what evaluate() returned last"))
    frustrated_for_s: float | None = field(metadata=_meta("how long evaluate() has been False (s)"))
    is_finished: bool | str | None = field(metadata=_meta("is_finished(), 'raised Name', null without params"))
    state: str | None = field(metadata=_meta("the state Enum member's name"))
    state_value: Any = field(metadata=_meta("the state Enum member's value"))
    exposed: dict[str, Any] | str = field(metadata=_meta("exposed_values(), or 'raised Name'"))
    last_error: str | None = field(metadata=_meta("the traceback of the last hook that raised"))
    code: str | None = field(default=None, metadata=_meta(
        "the version of its file the skill object runs ('hash · load time'), null if not loaded from a file; "
        "written in a robot's first row of the skill and where it changes (a live-code reload), "
        "a row without it runs the code of that robot's previous row of the skill", held=True))


# A debug colour: a name, '#rrggbb', RGB 0-255 or RGB 0-1 (what the scene's parse_color reads).
Color = str | tuple[int, int, int] | tuple[float, float, float]


class DebugPoint(NamedTuple):
    """A point drawn (m)."""

    x: float
    y: float
    color: Color


class DebugLine(NamedTuple):
    """A line drawn from (x0, y0) to (x1, y1) (m)."""

    x0: float
    y0: float
    x1: float
    y1: float
    color: Color


class DebugCircle(NamedTuple):
    """A circle drawn (m)."""

    x: float
    y: float
    radius_m: float
    color: Color


class PathPoint(NamedTuple):
    """A point of a planned path (m)."""

    x: float
    y: float


class DebugText(NamedTuple):
    """A text drawn at (x, y) (m)."""

    x: float
    y: float
    text: str


@dataclass(frozen=True, slots=True)
class DebugRecord:
    """What one robot's skills drew in a frame (a DebugDraw, as recorded)."""

    points: tuple[DebugPoint, ...] = field(metadata=_meta("points drawn"))
    lines: tuple[DebugLine, ...] = field(metadata=_meta("lines drawn"))
    circles: tuple[DebugCircle, ...] = field(metadata=_meta("circles drawn"))
    texts: tuple[DebugText, ...] = field(metadata=_meta("texts drawn"))


@dataclass(frozen=True, slots=True)
class FrameRecord:
    """One recorded frame, read back as objects (built when ``History.frame`` reads it; never change one).

    Named like the Session's own attributes: ``ball``, ``robot_list``/``robots`` (the true world
    after the frame's physics, at ``time_s``), ``vision`` (the frame the skills saw, at
    ``vision.time_s``), ``destinations`` and ``paths`` (navigation's plan to each), ``validation_status``,
    ``outcome``/``reason``. ``skills`` holds, per robot, the skills the live panel shows (the
    assigned one first); ``debug`` the robots that drew something;
    ``events`` and ``param_changes`` what happened in (or just before) this frame.

    Each field's ``topic`` is the MCAP topic it is written on (frames where every field of a
    topic is empty have no message on it).
    """

    index: int = field(metadata=_meta("the frame's position in its history", recorded=False))
    frame_number: int = field(metadata=_meta("the Session frame number"))
    time_s: float = field(metadata=_meta("the Session time at the end of the frame (s)", exact=True))
    ball: BallState = field(metadata=_meta("the true ball after the frame's physics (m, m/s; z: height)",
                                           topic="/world"))
    robot_list: tuple[RobotState, ...] = field(metadata=_meta("every robot, true state (m, m/s, rad, rad/s)",
                                                              topic="/world"))
    vision: VisionFrame = field(metadata=_meta("the vision frame the skills saw this frame", topic="/vision"))
    destinations: dict[int, Destination] = field(
        metadata=_meta("each of our robots' Destination at the end of the frame (kicks already cleared)",
                       topic="/destinations"))
    paths: dict[int, tuple[PathPoint, ...]] = field(
        metadata=_meta("each of our robots' planned path (navigation) from where it was seen (its position in "
                       "vision): the intermediate point if the straight way was blocked, its target kept in the "
                       "field (in older files the path starts with the seen position itself)",
                       topic="/destinations"))
    skills: dict[int, tuple[SkillRecord, ...]] = field(
        metadata=_meta("per robot, the skills the live panel shows (assigned first)", topic="/skills"))
    stopped: frozenset[int] = field(metadata=_meta("our robots stopped by a skill error", topic="/skills"))
    validation_status: tuple[ValidationStatus, ...] = field(
        metadata=_meta("each of the play's validations, in the play's order (labels: the metadata)",
                       topic="/validations"))
    debug: dict[int, DebugRecord] = field(metadata=_meta("what the skills drew, per robot that drew",
                                                         topic="/debug"))
    outcome: Outcome | None = field(metadata=_meta("the run's outcome, once it ended", topic="/outcome"))
    reason: str = field(metadata=_meta("why the run ended", topic="/outcome"))
    events: tuple[Event, ...] = field(metadata=_meta("what the runtime reported in (or just before) this frame",
                                                     topic="/events"))
    param_changes: tuple[ParamChange, ...] = field(
        metadata=_meta("parameters that changed value, in force from this frame on", topic="/param_changes"))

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
    grace_s: float = 0.0  # an always validation's grace (files before it: none)


@dataclass(frozen=True, slots=True)
class RecordingMeta:
    """What a recording is of, and how to reproduce it (the file's metadata record).

    ``params`` are the values in force when the run started (with ``seed`` and ``vision``
    they reproduce it: ``reproduce`` is the command line); later changes are ParamChanges.
    """

    play: str
    seed: int
    vision: str
    params: dict[str, dict[str, Any]]
    frame_dt_s: float = field(metadata={"exact": True})
    roster: tuple[RobotKey, ...]
    assignments: dict[int, str]
    validations: tuple[ValidationInfo, ...]
    division: str | None = None
    play_file: str = ""
    workbench_version: str = "0.1.0"
    format_version: int = FORMAT_VERSION
    created_utc: str = ""
    # The play as it ran, beyond its validations: what a play written from one of its frames
    # keeps (workbench/plays/from_frame.py). Empty in files written before they were recorded.
    skill: str = ""  # the skill under test
    description: str = ""
    timeout_s: float = 0.0
    field_division: str = ""  # the division of the field it ran on (``division`` may be None: the default)
    skill_args: dict[int, dict[str, Any]] = field(default_factory=dict)  # our robots' skills' args
    opponents: dict[int, dict[str, Any]] = field(default_factory=dict)  # their behaviours, as play keys
    overrides: dict[str, dict[str, Any]] = field(default_factory=dict)  # params overrides (play's, --set)

    @property
    def reproduce(self) -> str:
        parts = ["workbench", "run", self.play, "--seed", str(self.seed)]
        if self.vision != VisionPreset.PERFECT.value:
            parts += ["--vision", self.vision]
        return " ".join(parts)
