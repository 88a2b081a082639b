"""The frame value: :class:`Frame`, what one frame of a Session was, declared once.

:meth:`Session.step <workbench.runtime.runner.Session.step>` returns one :class:`Frame` a frame;
the play's validations judge it, a Recorder keeps it, the scene and the panels draw it, the
MCAP writer writes it and the timeline shows it read back. Every other form of a frame is
derived from this declaration by :mod:`workbench.recording.codec` (the compact form a Recorder
keeps, the MCAP topics and their JSON schemas, the reader).

A Frame is a named tuple (built every frame of every trial, it must be cheap) of immutable
parts, fresh every frame. A Session fills the parts its consumers read: a headless trial the
parts its validations read (each validation kind declares its ``reads``), a Recorder or the
browser every part (``Session.every_part``); a part nobody reads keeps its default.

Field metadata, in ``Annotated[type, meta(...)]``, read by the codecs: ``topic`` (the MCAP topic
the field is written on; the frame's ``frame_number`` and ``time_s`` have none and head every
message), ``doc`` (its description), ``exact`` (a time kept exactly instead of to 6 decimals),
``recorded`` (False: not kept, such as a frame's index in its history), ``held`` (a skill row's
field that changes rarely, its code version: kept once for each robot and skill where it
changes, not in every frame's row; every frame read back has it). Types declared elsewhere
(BallState, RobotState, VisionFrame, Destination, Event) are used as they are: their field
names are the file's keys.
"""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Annotated, Any, NamedTuple

from workbench.model.destination import Destination
from workbench.model.system import SystemParams
from workbench.model.world import BallState, RobotKey, RobotState, Team
from workbench.runtime.skill import Event
from workbench.runtime.vision import VisionFrame

__all__ = [
    "Color",
    "DebugCircle",
    "DebugLine",
    "DebugPoint",
    "DebugRecord",
    "DebugText",
    "Frame",
    "Outcome",
    "ParamChange",
    "PathPoint",
    "SkillAnswers",
    "SkillRecord",
    "ValidationStatus",
    "meta",
]


def meta(doc: str, *, topic: str | None = None, exact: bool = False, recorded: bool = True,
         held: bool = False) -> dict[str, Any]:
    """A field's metadata (see the module's docstring), for ``Annotated[type, meta(...)]``."""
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


class Outcome(enum.Enum):
    SUCCESS = "success"
    FAILURE = "failure"
    TIMEOUT = "timeout"


class ValidationStatus(NamedTuple):
    """One validation's standing at the end of a frame."""

    holds: bool = False
    since_s: float | None = None  # eventually: when it started holding; always: when it stopped
    satisfied: bool = False  # eventually: held for its hold_s; always: does not hold, within its grace


class SkillAnswers(NamedTuple):
    """What a robot's assigned skill answered the play's validations in a frame (what they ask)."""

    valid: bool | None = None  # is_valid(), if asked
    finished: tuple[tuple[float, bool], ...] = ()  # (tolerance, is_finished(tolerance)) for each tolerance asked
    frustrated_for_s: float = 0.0  # how long evaluate() has been False (s)


@dataclass(frozen=True, slots=True)
class ParamChange:
    """A parameter's new value, in force from frame ``frame_number`` on."""

    frame_number: int = field(metadata=meta("the first frame that runs with the new value"))
    time_s: float = field(metadata=meta("that frame's time (s)", exact=True))
    file: str = field(metadata=meta("the params file"))
    key: str = field(metadata=meta("the parameter's name"))
    old: Any = field(metadata=meta("the value before"))
    new: Any = field(metadata=meta("the value from this frame on"))


class SkillRecord(NamedTuple):
    """One skill's row in the live panel, as it was at the end of a frame.

    ``timer_s`` and ``frustrated_for_s`` are None while the skill is not initialized,
    ``is_finished`` while it has no params; a query that raised shows as ``"raised Name"``.
    ``state`` is the state Enum member's name, ``state_value`` its value.
    """

    name: Annotated[str, meta("the skill's name (its file stem)")]
    initialized: Annotated[bool, meta("initialize() has run since the last reset")]
    has_been_run: Annotated[bool, meta("the skill ran this frame")]
    timer_s: Annotated[float | None, meta("the skill's timer (s); null while not initialized")]
    is_valid: Annotated[bool | str, meta("is_valid(), or 'raised Name'")]
    last_evaluation: Annotated[bool | None, meta("what evaluate() returned last")]
    frustrated_for_s: Annotated[float | None, meta("how long evaluate() has been False (s)")]
    is_finished: Annotated[bool | str | None, meta("is_finished(), 'raised Name', null without params")]
    state: Annotated[str | None, meta("the state Enum member's name")]
    state_value: Annotated[Any, meta("the state Enum member's value")]
    exposed: Annotated[dict[str, Any] | str, meta("exposed_values(), or 'raised Name'")]
    last_error: Annotated[str | None, meta("the traceback of the last hook that raised")]
    code: Annotated[str | None, meta(
        "the version of its file the skill object runs ('hash · load time'), null if not loaded from a file; "
        "written in a robot's first row of the skill and where it changes (a live-code reload), "
        "a row without it runs the code of that robot's previous row of the skill", held=True)] = None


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


class DebugRecord(NamedTuple):
    """What one robot's skills drew in a frame (a DebugDraw, as recorded)."""

    points: Annotated[tuple[DebugPoint, ...], meta("points drawn")]
    lines: Annotated[tuple[DebugLine, ...], meta("lines drawn")]
    circles: Annotated[tuple[DebugCircle, ...], meta("circles drawn")]
    texts: Annotated[tuple[DebugText, ...], meta("texts drawn")]


_NONE: Mapping[Any, Any] = MappingProxyType({})


class Frame(NamedTuple):
    """One frame: the world after its physics at ``time_s``, what the skills saw and commanded,
    their answers, the validations' standing, what was drawn and what happened.

    ``ball``, ``robot_list`` (``robots`` by key, ``robot(team, id)``): the true world after the
    frame's physics; ``possession``, ``goal``, ``ball_out_of_field``, ``opponent_kicked``: what the
    simulator says of it; ``vision``: the frame the skills saw (at ``vision.time_s``);
    ``destinations`` and ``paths`` (navigation's plan to each); ``skills``: per robot, the rows
    the live panel shows (the assigned skill first); ``answers``: the assigned skills' answers to
    the play's validations; ``validation_status``, ``outcome``/``reason``: the validations'
    judgement of this frame; ``debug``: the robots that drew something; ``events`` and
    ``param_changes``: what happened in (or just before) this frame. ``system``: the field and
    robots it ran with (not recorded: a recording's metadata names the division).

    Each field's ``topic`` is the MCAP topic it is written on (frames where every field of a
    topic is empty have no message on it).
    """

    index: Annotated[int, meta("the frame's position in its history (0 live)", recorded=False)]
    frame_number: Annotated[int, meta("the Session frame number")]
    time_s: Annotated[float, meta("the Session time at the end of the frame (s)", exact=True)]
    ball: Annotated[BallState, meta("the true ball after the frame's physics (m, m/s; z: height)", topic="/world")]
    vision: Annotated[VisionFrame, meta("the vision frame the skills saw this frame", topic="/vision")]
    robot_list: Annotated[tuple[RobotState, ...], meta("every robot, true state (m, m/s, rad, rad/s)",
                                                       topic="/world")] = ()
    possession: Annotated[RobotKey | None, meta("whose dribbler or mouth holds the ball", topic="/world")] = None
    goal: Annotated[Team | None, meta("whose goal the ball is in", topic="/world")] = None
    ball_out_of_field: Annotated[bool, meta("the ball is wholly beyond a touch or goal line, not in a goal",
                                            topic="/world")] = False
    opponent_kicked: Annotated[bool, meta("an opponent has kicked the ball in this run", topic="/world")] = False
    destinations: Annotated[dict[int, Destination], meta(
        "each of our robots' Destination at the end of the frame (kicks already cleared)",
        topic="/destinations")] = _NONE  # type: ignore[assignment]
    paths: Annotated[dict[int, tuple[PathPoint, ...]], meta(
        "each of our robots' planned path (navigation) from where it was seen (its position in "
        "vision): the intermediate point if the straight way was blocked, its target kept in the "
        "field (in older files the path starts with the seen position itself)",
        topic="/destinations")] = _NONE  # type: ignore[assignment]
    skills: Annotated[dict[int, tuple[SkillRecord, ...]], meta(
        "per robot, the skills the live panel shows (assigned first)", topic="/skills")] = _NONE  # type: ignore[assignment]
    stopped: Annotated[frozenset[int], meta("our robots stopped by a skill error", topic="/skills")] = frozenset()
    answers: Annotated[dict[int, SkillAnswers], meta(
        "per robot a validation asks about, its assigned skill's answers", topic="/validations")] = _NONE  # type: ignore[assignment]
    errors: Annotated[int, meta("skill errors so far in the run", topic="/validations")] = 0
    debug: Annotated[dict[int, DebugRecord], meta("what the skills drew, per robot that drew",
                                                  topic="/debug")] = _NONE  # type: ignore[assignment]
    events: Annotated[tuple[Event, ...], meta("what the runtime reported in (or just before) this frame",
                                              topic="/events")] = ()
    param_changes: Annotated[tuple[ParamChange, ...], meta(
        "parameters that changed value, in force from this frame on", topic="/param_changes")] = ()
    system: Annotated[SystemParams | None, meta("the field and robots of the run", recorded=False)] = None
    # The validations' judgement of the frame: last, so that ``judged`` adds it to the frame judged.
    validation_status: Annotated[tuple[ValidationStatus, ...], meta(
        "each of the play's validations, in the play's order (labels: the metadata)", topic="/validations")] = ()
    outcome: Annotated[Outcome | None, meta("the run's outcome, once it ended", topic="/outcome")] = None
    reason: Annotated[str, meta("why the run ended", topic="/outcome")] = ""

    @property
    def robots(self) -> dict[RobotKey, RobotState]:
        return {(r.team, r.robot_id): r for r in self.robot_list}

    def robot(self, team: Team, robot_id: int) -> RobotState:
        """The robot's true state; KeyError naming it if the frame has none (or its robots were not read)."""
        for r in self.robot_list:
            if r.robot_id == robot_id and r.team is team:
                return r
        raise KeyError(f"no robot {team.value} {robot_id} in frame {self.frame_number}")

    def judged(self, statuses: tuple[ValidationStatus, ...], outcome: Outcome | None, reason: str) -> Frame:
        """This frame with the validations' judgement of it (its last three fields)."""
        return Frame._make(self[:-3] + (statuses, outcome, reason))

    def skill(self, robot_id: int, name: str) -> SkillRecord | None:
        """The named skill's row for a robot, None if the panel did not show it this frame."""
        return next((s for s in self.skills.get(robot_id, ()) if s.name == name), None)
