"""The recording's own declarations: markers, the metadata record, the validations as recorded.

A recording is the run's :class:`~workbench.runtime.frame.Frame` values (declared in
:mod:`workbench.runtime.frame`, the one description of a frame) with these around them: the
:class:`Marker` of each moment worth finding on the timeline, and the :class:`RecordingMeta`
(what was run and how to reproduce it). Everything else is derived from the declarations by
:mod:`workbench.recording.codec`: the compact form a Recorder keeps, the MCAP topics and their
JSON schemas, the messages written and their reading back. Field metadata: see
:mod:`workbench.runtime.frame` (``doc``, ``exact``, ``recorded``).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any

from workbench.model.world import RobotKey
from workbench.runtime.frame import meta as _meta
from workbench.runtime.vision import VisionPreset

__all__ = ["FORMAT_VERSION", "Marker", "MarkerKind", "RecordingMeta", "ValidationInfo"]

# Bump when a reader of the old version could not read the new files. 2: the messages are
# the declaration's fields by name (frame_number/time_s, robot_list, robot_id, destinations
# and per-robot parts as objects keyed by robot id, one /events and /param_changes message a frame).
FORMAT_VERSION = 2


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
