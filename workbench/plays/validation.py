"""Validations: what must hold *eventually* or *always* in a skill play, and their standing in words.

Each kind is a predicate on one :class:`~workbench.runtime.frame.Frame`, the value a Session's
step makes of the frame (the true world after its physics, who holds the ball, whether a goal
was scored, the assigned skills' answers); a headless Session fills only the parts the play's
validations read (each kind declares its ``reads``), so a validation never reaches into the
live Session or the simulator. Kinds declare their arguments
too, so that a play file is checked before it runs. A play succeeds in the first frame
in which every ``eventually`` validation holds (each for its ``hold_s``); it fails in the
first frame an ``always`` validation has not held for longer than its ``grace_s`` (0: the first
frame it does not hold; a grace lets a rule lapse while the world puts it right, as a robot that
followed the ball into the run-off drives back when the ball goes). :func:`standing` says where
one stands in a frame (an ``eventually`` that has not held yet is *pending*, not failing), :func:`failure_words`
which one failed a run and where on the field.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from workbench.model.world import RobotState, Team
from workbench.runtime.frame import Frame

__all__ = [
    "KINDS", "SKILL_READS", "Mode", "Standing", "Validation", "ValidationKind",
    "failed_validation", "failure_words", "standing", "subject",
]


class Mode(enum.Enum):
    EVENTUALLY = "eventually"
    ALWAYS = "always"


# Argument types a validation may declare; the play parser checks values against them.
ARG_TYPES = {"robot": "robot id", "point": "[x, y]", "float": "number", "goal": "'ours' or 'theirs'"}


# What a kind may read of a frame beyond ``time_s``, ``system`` and ``ball`` (Frame's fields;
# robots: ``robot_list``, skill_*: ``answers``).
# ``skill_valid``, ``skill_finished``, ``skill_frustration``: the question put to the assigned skill
# of the validation's robot (is_valid(), is_finished(tolerance), how long it has been frustrated).
SKILL_READS = frozenset({"skill_valid", "skill_finished", "skill_frustration"})
READS = frozenset({"robots", "possession", "goal", "ball_out_of_field", "opponent_kicked", "errors"}) | SKILL_READS


@dataclass(frozen=True, slots=True)
class ValidationKind:
    doc: str
    check: Callable[[Frame, dict[str, Any]], bool]
    args: dict[str, str]  # name -> one of ARG_TYPES
    optional: dict[str, Any] = field(default_factory=dict)  # name -> default
    reads: frozenset[str] = frozenset()  # of READS: what the Session puts in a headless frame for it

    def __post_init__(self) -> None:
        assert self.reads <= READS, self.reads - READS


def _robot(s: Frame, a: dict[str, Any]) -> RobotState:
    return s.robot(Team.OURS, a["robot"])


def _has_ball(s: Frame, a: dict[str, Any]) -> bool:
    return s.possession == (Team.OURS, a["robot"])


def _near_point(s: Frame, a: dict[str, Any]) -> bool:
    r = _robot(s, a)
    return math.hypot(r.x - a["point"][0], r.y - a["point"][1]) <= a["distance_m"]


def _near_ball(s: Frame, a: dict[str, Any]) -> bool:
    r, b = _robot(s, a), s.ball
    return math.hypot(r.x - b.x, r.y - b.y) <= a["distance_m"]


def _ball_near_point(s: Frame, a: dict[str, Any]) -> bool:
    b = s.ball
    return math.hypot(b.x - a["point"][0], b.y - a["point"][1]) <= a["distance_m"]


def _ball_speed_below(s: Frame, a: dict[str, Any]) -> bool:
    b = s.ball
    return math.hypot(b.vx, b.vy) < a["speed_mps"]


def _ball_in_goal(s: Frame, a: dict[str, Any]) -> bool:
    return s.goal is (Team.OURS if a["goal"] == "ours" else Team.THEIRS)


def _faces_point(s: Frame, a: dict[str, Any]) -> bool:
    r = _robot(s, a)
    want = math.atan2(a["point"][1] - r.y, a["point"][0] - r.x)
    return abs(math.remainder(want - r.heading, math.tau)) <= math.radians(a["tolerance_deg"])


def _skill_finished(s: Frame, a: dict[str, Any]) -> bool:
    skill = s.answers.get(a["robot"])
    return skill is not None and (a["tolerance"], True) in skill.finished


def _not_frustrated(s: Frame, a: dict[str, Any]) -> bool:
    skill = s.answers.get(a["robot"])
    return skill is None or skill.frustrated_for_s <= a["seconds"]


def _robot_in_field(s: Frame, a: dict[str, Any]) -> bool:
    r = _robot(s, a)
    return s.system.field.in_field(r.x, r.y, a["margin_m"])


def _ball_in_field(s: Frame, a: dict[str, Any]) -> bool:
    return not s.ball_out_of_field


def _robot_outside_defense_area(s: Frame, a: dict[str, Any]) -> bool:
    r = _robot(s, a)
    f = s.system.field
    return not (f.in_defense_area(r.x, r.y, ours=True) or f.in_defense_area(r.x, r.y, ours=False))


KINDS: dict[str, ValidationKind] = {
    "robot_has_ball": ValidationKind(
        "our robot holds the ball in its mouth", _has_ball, {"robot": "robot"}, reads=frozenset({"possession"})
    ),
    "robot_near_point": ValidationKind(
        "our robot within distance_m of point",
        _near_point,
        {"robot": "robot", "point": "point", "distance_m": "float"},
        reads=frozenset({"robots"}),
    ),
    "robot_near_ball": ValidationKind(
        "our robot's centre within distance_m of the ball",
        _near_ball,
        {"robot": "robot", "distance_m": "float"},
        reads=frozenset({"robots"}),
    ),
    "robot_faces_point": ValidationKind(
        "our robot's heading points at point within tolerance_deg",
        _faces_point,
        {"robot": "robot", "point": "point", "tolerance_deg": "float"},
        reads=frozenset({"robots"}),
    ),
    "ball_near_point": ValidationKind(
        "the ball within distance_m of point", _ball_near_point, {"point": "point", "distance_m": "float"}
    ),
    "ball_speed_below": ValidationKind("the ball slower than speed_mps", _ball_speed_below, {"speed_mps": "float"}),
    "ball_in_goal": ValidationKind(
        "the ball inside a goal ('theirs' = the one we attack)",
        _ball_in_goal,
        {"goal": "goal"},
        reads=frozenset({"goal"}),
    ),
    "ball_not_in_goal": ValidationKind(
        "the ball not inside a goal", lambda s, a: not _ball_in_goal(s, a), {"goal": "goal"}, reads=frozenset({"goal"})
    ),
    "ball_in_field": ValidationKind(
        "the ball inside the field lines", _ball_in_field, {}, reads=frozenset({"ball_out_of_field"})
    ),
    "skill_finished": ValidationKind(
        "the robot's assigned skill says it is finished",
        _skill_finished,
        {"robot": "robot"},
        {"tolerance": 0.0},
        reads=frozenset({"skill_finished"}),
    ),
    "not_frustrated_longer_than": ValidationKind(
        "the robot's assigned skill is never frustrated for longer than seconds",
        _not_frustrated,
        {"robot": "robot", "seconds": "float"},
        reads=frozenset({"skill_frustration"}),
    ),
    "robot_in_field": ValidationKind(
        "our robot inside the field lines, grown by margin_m",
        _robot_in_field,
        {"robot": "robot"},
        {"margin_m": 0.1},
        reads=frozenset({"robots"}),
    ),
    "robot_outside_defense_areas": ValidationKind(
        "our robot's centre outside both defense areas",
        _robot_outside_defense_area,
        {"robot": "robot"},
        reads=frozenset({"robots"}),
    ),
}


# ----- defense kinds (shot_block, dive, cut_goal, simple_screen, mark) ------------------------


def _opponent_kicked(s: Frame, a: dict[str, Any]) -> bool:
    return s.opponent_kicked


def _ball_cleared(s: Frame, a: dict[str, Any]) -> bool:
    b, f = s.ball, s.system.field
    gx = -f.half_length_m if a["goal"] == "ours" else f.half_length_m
    away = (b.x - gx) * b.vx + b.y * b.vy > 0.0
    return math.hypot(b.vx, b.vy) < a["speed_mps"] or away


def _ball_away_from_opponent(s: Frame, a: dict[str, Any]) -> bool:
    try:
        r, b = s.robot(Team.THEIRS, int(a["opponent"])), s.ball
    except KeyError:
        return True
    return math.hypot(r.x - b.x, r.y - b.y) > a["distance_m"]


def _robot_in_our_defense_area(s: Frame, a: dict[str, Any]) -> bool:
    r = _robot(s, a)
    return s.system.field.in_defense_area(r.x, r.y, ours=True, margin_m=a["margin_m"])


KINDS["opponent_kicked"] = ValidationKind(
    "an opponent has kicked the ball (a shot or a pass)", _opponent_kicked, {}, reads=frozenset({"opponent_kicked"})
)
KINDS["ball_cleared"] = ValidationKind(
    "the ball slower than speed_mps, or moving away from a goal", _ball_cleared, {"goal": "goal"}, {"speed_mps": 0.3}
)
KINDS["ball_away_from_opponent"] = ValidationKind(
    "the ball farther than distance_m from their robot with id opponent",
    _ball_away_from_opponent,
    {"opponent": "float", "distance_m": "float"},
    reads=frozenset({"robots"}),
)
KINDS["robot_in_our_defense_area"] = ValidationKind(
    "our robot's centre inside our defense area, grown by margin_m",
    _robot_in_our_defense_area,
    {"robot": "robot"},
    {"margin_m": 0.0},
    reads=frozenset({"robots"}),
)

# ----- ball handling kinds (rotate_around_ball) ------------------------------------------------


def _robot_away_from_ball(s: Frame, a: dict[str, Any]) -> bool:
    r, b = _robot(s, a), s.ball
    return math.hypot(r.x - b.x, r.y - b.y) >= a["distance_m"]


KINDS["robot_away_from_ball"] = ValidationKind(
    "our robot's centre at least distance_m from the ball (it never touches it)",
    _robot_away_from_ball,
    {"robot": "robot", "distance_m": "float"},
    reads=frozenset({"robots"}),
)

# ----- chip kicks (chip_kick) -------------------------------------------------------------------


def _ball_clear_of_opponents(s: Frame, a: dict[str, Any]) -> bool:
    b, rc = s.ball, s.system.robot
    if b.z > rc.height_m:
        return True  # above every robot
    reach = rc.radius_m + s.system.ball.radius_m + a["margin_m"]
    return all(math.hypot(r.x - b.x, r.y - b.y) > reach for r in s.robot_list if r.team is Team.THEIRS)


def _ball_low_near_point(s: Frame, a: dict[str, Any]) -> bool:
    b = s.ball
    return b.z <= a["height_m"] and math.hypot(b.x - a["point"][0], b.y - a["point"][1]) <= a["distance_m"]


KINDS["ball_clear_of_opponents"] = ValidationKind(
    "the ball touches no opponent: farther than a robot radius (+ margin_m) from each, or above robot height",
    _ball_clear_of_opponents,
    {},
    {"margin_m": 0.005},
    reads=frozenset({"robots"}),
)
KINDS["ball_low_near_point"] = ValidationKind(
    "the ball within distance_m of point and no higher than height_m (come down there, not flying over)",
    _ball_low_near_point,
    {"point": "point", "distance_m": "float"},
    {"height_m": 0.05},
)

# ----- the edges of a skill's domain (issue 13: a skill says when a situation is not its job) --


def _skill_not_valid(s: Frame, a: dict[str, Any]) -> bool:
    skill = s.answers.get(a["robot"])
    return skill is not None and skill.valid is False


def _robot_speed_below(s: Frame, a: dict[str, Any]) -> bool:
    r = _robot(s, a)
    return math.hypot(r.vx, r.vy) < a["speed_mps"]


KINDS["skill_not_valid"] = ValidationKind(
    "the robot's assigned skill says the situation is outside its job (is_valid is false)",
    _skill_not_valid,
    {"robot": "robot"},
    reads=frozenset({"skill_valid"}),
)
KINDS["robot_speed_below"] = ValidationKind(
    "our robot slower than speed_mps (it has stopped)",
    _robot_speed_below,
    {"robot": "robot", "speed_mps": "float"},
    reads=frozenset({"robots"}),
)


# ----- crowds (every robot running a skill) -----------------------------------------------------


def _robots_in_field(s: Frame, a: dict[str, Any]) -> bool:
    f, margin, zone, b = s.system.field, a["margin_m"], a["ball_zone_m"], s.ball
    # Near the ball a robot may use the run-off, to the wall (where it must, for a ball there;
    # a robot pressed against the wall sinks into it by a fraction of a millimetre).
    rr = s.system.robot.radius_m - 0.002
    wall_x, wall_y = f.half_length_m + f.goal_boundary_width_m - rr, f.half_width_m + f.boundary_width_m - rr
    return all(
        f.in_field(r.x, r.y, margin)
        or (math.hypot(r.x - b.x, r.y - b.y) <= zone and abs(r.x) <= wall_x and abs(r.y) <= wall_y)
        for r in s.robot_list
        if r.team is Team.OURS
    )


def _no_skill_error(s: Frame, a: dict[str, Any]) -> bool:
    return s.errors == 0


KINDS["robots_in_field"] = ValidationKind(
    "every one of our robots inside the field lines grown by margin_m, or, within ball_zone_m of the ball, "
    "inside the run-off short of the wall",
    _robots_in_field,
    {},
    {"margin_m": 0.1, "ball_zone_m": 0.5},
    reads=frozenset({"robots"}),
)
KINDS["no_skill_error"] = ValidationKind(
    "no skill of any robot has raised", _no_skill_error, {}, reads=frozenset({"errors"})
)


@dataclass(frozen=True, slots=True)
class Validation:
    """One line of a play's ``validations:``."""

    mode: Mode
    kind: str
    args: dict[str, Any]
    hold_s: float = 0.0
    grace_s: float = 0.0  # always: how long it may not hold before the run fails

    @property
    def label(self) -> str:
        shown = ", ".join(f"{k}={v}" for k, v in self.args.items())
        hold = f" for {self.hold_s:g} s" if self.hold_s else ""
        grace = f" (grace {self.grace_s:g} s)" if self.grace_s else ""
        return f"{self.mode.value} {self.kind}({shown}){hold}{grace}"

    def holds(self, facts: Frame) -> bool:
        """Does it hold in the frame of ``facts``? Always a plain ``bool`` (what the frame declares)."""
        return bool(KINDS[self.kind].check(facts, self.args))

    @property
    def reads(self) -> frozenset[str]:
        """What of a frame it judges (its kind's ``reads``)."""
        return KINDS[self.kind].reads


# ----- what a validation's status says, in words (the panel and the field use these) --------


class Standing(enum.Enum):
    """Where a validation stands in a frame, as the panel words it."""

    UNJUDGED = "not judged yet"  # before the first frame
    PENDING = "pending"  # eventually: has not held yet (not a failure while the run goes on)
    HOLDING = "holding"  # eventually: holds, for less than its hold_s so far
    DONE = "done"  # eventually: held for its hold_s
    NOT_REACHED = "not reached"  # eventually: the run ended before it was done
    HOLDS = "holds"  # always: holds so far
    LAPSED = "lapsed"  # always: does not hold now, for less than its grace_s (not failed)
    FAILS = "fails"  # always: does not hold (the run fails in that frame)


def standing(v: Validation, status: Any, *, frame_number: int, ended: bool) -> Standing:
    """``v``'s standing from its status (``holds``, ``satisfied``) in a frame; ``ended``: the run is over.

    An ``always`` validation's ``satisfied`` says it does not hold but is within its grace."""
    if frame_number == 0:
        return Standing.UNJUDGED
    if Mode(v.mode) is Mode.ALWAYS:  # a recording's validations carry the mode as its value
        if status.holds:
            return Standing.HOLDS
        return Standing.LAPSED if status.satisfied else Standing.FAILS
    if status.satisfied:
        return Standing.DONE
    if ended:
        return Standing.NOT_REACHED
    return Standing.HOLDING if status.holds else Standing.PENDING


def subject(v: Validation, world: Any) -> tuple[str, float, float] | None:
    """What ``v`` is about and where it is in ``world`` (anything with ``robots`` and ``ball``, a
    Session or a recorded frame): ("robot 0", x, y) for a kind about our robot, else the ball."""
    if "robot" in v.args:
        r = world.robots.get((Team.OURS, v.args["robot"]))
        return None if r is None else (f"robot {v.args['robot']}", float(r.x), float(r.y))
    b = world.ball
    return ("ball", float(b.x), float(b.y))


def failed_validation(validations: Any, statuses: Any) -> int | None:
    """The index of the ``always`` validation that failed the run (the first that does not hold
    past its grace), or None."""
    for i, (v, status) in enumerate(zip(validations, statuses, strict=False)):
        if Mode(v.mode) is Mode.ALWAYS and not status.holds and not status.satisfied:
            return i
    return None


def failure_words(validations: Any, statuses: Any, world: Any) -> str | None:
    """Which validation failed the run and where on the field, in one line; None if none did."""
    i = failed_validation(validations, statuses)
    if i is None:
        return None
    v = validations[i]
    where = subject(v, world)
    place = f": {where[0]} at ({where[1]:.2f}, {where[2]:.2f}) m" if where is not None else ""
    meaning = f" ({KINDS[v.kind].doc})" if v.kind in KINDS else ""
    return f"`{v.kind}`{meaning} stopped holding at t = {world.time_s:.2f} s{place}"
