"""The Skill: one robot ability, an object with state (the 2002 design, in Python).

Write a skill by subclassing :class:`Skill` in ``skills/<name>.py``, declaring its ``Params``
dataclass, and filling ``execute`` and whichever hooks it has something to say in. The
framework owns :meth:`Skill.run`, the flags and the timer.

The life of a skill, frame by frame (see ``workbench.runtime.runner.Session.step``)::

    vision frame -> play calls run() on the robot's skill (which may run() lower-level skills)
                 -> SkillSet.evaluate_skills() -> SkillSet.update_skills()
                 -> motion control executes the Destination -> physics
                 -> SkillSet.reset_skills()
"""

from __future__ import annotations

import enum
import math
import traceback
from collections.abc import Callable
from dataclasses import dataclass, field
from operator import attrgetter
from typing import TYPE_CHECKING, Any, ClassVar, final

from workbench.config.params import ParamsError, Problem
from workbench.model.destination import Destination
from workbench.model.system import SystemParams
from workbench.runtime.vision import RobotObservation, VisionFrame, VisionModule

if TYPE_CHECKING:
    from workbench.runtime.skill_set import ParamSource, SkillSet

_cos, _sin = math.cos, math.sin

__all__ = ["SKILL_FAILURES", "DebugDraw", "Event", "EventKind", "Skill", "Strategy", "VisionTimer"]

# What a skill's hook may raise and be stopped for (reported, its robot held still, the run
# going on): any error, and ``sys.exit()``, since a skill must never end the process. Ctrl-C
# (KeyboardInterrupt) still stops the process.
SKILL_FAILURES = (Exception, SystemExit)


class EventKind(enum.Enum):
    RUN_REFUSED = "run refused"
    SKILL_ERROR = "skill error"
    PARAMS_ERROR = "params error"
    PARAMS_LOADED = "params loaded"
    CODE_RELOADED = "code reloaded"  # new code of skills in use from this frame (live code reload)
    CODE_ERROR = "code error"  # a skill file that did not load: the previous code keeps running


@dataclass(frozen=True, slots=True)
class Event:
    """Something the runtime reports: to the terminal, the browser or a test."""

    kind: EventKind
    message: str
    time_s: float
    robot_id: int | None = None
    skill: str | None = None
    traceback: str | None = None
    hook: str | None = None  # a skill error's: execute, evaluate or update


class VisionTimer:
    """A stopwatch on vision time (the seed's ``VisionTimer``): never on the wall clock."""

    __slots__ = ("_vision", "_start_s")

    def __init__(self, vision: VisionModule) -> None:
        self._vision = vision
        self._start_s = vision.current.time_s

    def reset(self) -> None:
        self._start_s = self._vision.current.time_s

    def elapsed_s(self) -> float:
        return self._vision.current.time_s - self._start_s


@dataclass(slots=True)
class DebugDraw:
    """What one robot's skills ask to be drawn this frame; cleared every frame.

    Like the seed system's debug points: cheap to call, shown in the browser. Ignored headless:
    while ``drawing`` is off (a Session whose frames nobody draws, see ``Session.every_part``)
    a call keeps nothing.
    """

    points: list[tuple[float, float, str]] = field(default_factory=list)
    lines: list[tuple[float, float, float, float, str]] = field(default_factory=list)
    circles: list[tuple[float, float, float, str]] = field(default_factory=list)
    texts: list[tuple[float, float, str]] = field(default_factory=list)
    drawing: bool = True

    def point(self, x: float, y: float, color: str = "magenta") -> None:
        if self.drawing:
            self.points.append((x, y, color))

    def line(self, x0: float, y0: float, x1: float, y1: float, color: str = "magenta") -> None:
        if self.drawing:
            self.lines.append((x0, y0, x1, y1, color))

    def circle(self, x: float, y: float, radius_m: float, color: str = "magenta") -> None:
        if self.drawing:
            self.circles.append((x, y, radius_m, color))

    def text(self, x: float, y: float, text: str) -> None:
        if self.drawing:
            self.texts.append((x, y, text))

    def clear(self) -> None:
        if self.points:
            self.points.clear()
        if self.lines:
            self.lines.clear()
        if self.circles:
            self.circles.clear()
        if self.texts:
            self.texts.clear()


class Strategy:
    """The seed's ``strategy`` handle: control of our robots, for skills that coordinate.

    A skill uses it to look at a teammate (``skill_set(2).get_skill("receive_pass")``) or its
    Destination. It is the runtime's, handed to every skill.
    """

    def __init__(self, report: Callable[[Event], None]) -> None:
        self._skill_sets: dict[int, SkillSet] = {}
        self._destinations: dict[int, Destination] = {}
        self.report = report

    def add_robot(self, robot_id: int, skill_set: SkillSet, destination: Destination) -> None:
        self._skill_sets[robot_id] = skill_set
        self._destinations[robot_id] = destination

    def robot_ids(self) -> list[int]:
        return list(self._skill_sets)

    def skill_set(self, robot_id: int) -> SkillSet:
        return self._skill_sets[robot_id]

    def destination(self, robot_id: int) -> Destination:
        return self._destinations[robot_id]


class Skill:
    """Base of every skill. Subclasses set ``Params`` and override the hooks below.

    Members (the seed's protected variables): ``system`` (field and robot constants),
    ``strategy`` (control of our robots), ``vision`` (the vision module) and ``frame`` (its
    current frame), ``skill_set`` (this robot's skills, to run lower-level ones), ``command``
    (this robot's Destination), ``robot_id``, ``timer`` (vision time since initialize),
    ``initialized``, ``has_been_run``; plus ``params`` (this skill's validated values) and
    ``debug`` (drawing, cleared each frame).

    A skill may also set ``self.state`` to a member of its own state ``Enum`` and override
    ``exposed_values`` to show numbers in the browser's live panel.
    """

    Params: ClassVar[type | None] = None
    name: ClassVar[str] = ""  # the file stem; set by discovery
    # A subclass that redefines how it sees the ball or itself: has_ball asks those, else it
    # computes the same thing inline.
    _own_ball_frame: ClassVar[bool] = False

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        cls._own_ball_frame = (
            cls.ball_in_robot_frame is not Skill.ball_in_robot_frame
            or cls.me is not Skill.me
            or cls.frame is not Skill.frame
        )

    def __init__(
        self,
        *,
        robot_id: int,
        skill_set: SkillSet,
        system: SystemParams,
        vision: VisionModule,
        strategy: Strategy,
        command: Destination,
        debug: DebugDraw,
    ) -> None:
        self.robot_id = robot_id
        self.skill_set = skill_set
        self.system = system
        self.vision = vision
        self.strategy = strategy
        self.command = command
        self.debug = debug
        self.timer = VisionTimer(vision)
        self._own_view = vision.own_view(robot_id)
        robot = system.robot
        touching_m = robot.front_distance_m + system.ball.radius_m
        # has_ball's constants: (nearest the ball centre may be ahead, ball touching the front,
        # half mouth width, farthest with the default margin: the kicker's reach).
        self._mouth = (
            robot.front_distance_m - 0.01,
            touching_m,
            robot.mouth_half_width_m,
            touching_m + robot.mouth_catch_distance_m,
        )
        self.initialized = False
        self.has_been_run = False
        self.params: Any = None
        self.state: enum.Enum | None = None
        # Kept by the framework for the live panel and validations.
        self.last_evaluation: bool | None = None
        self.frustrated_since_s: float | None = None
        self.last_error: str | None = None

    # ----- the framework's (do not override) ---------------------------------------------

    @final
    def run(self) -> bool:
        """Run the skill for this frame: initialize if needed, then ``execute``.

        A second call in the same frame is refused (reported, returns False): this is what
        keeps skills that call each other from looping.
        """
        if self.has_been_run:
            self.strategy.report(
                Event(
                    EventKind.RUN_REFUSED,
                    f"{self.get_name()} on robot {self.robot_id} was run twice in one frame",
                    self.frame.time_s,
                    robot_id=self.robot_id,
                    skill=self.get_name(),
                )
            )
            return False
        self.has_been_run = True
        self.skill_set.ran.append(self)
        if self.params is None and self.Params is not None:
            raise RuntimeError(f"{self.get_name()} has no valid params: fix params/{self.get_name()}.yaml")
        if not self.initialized:
            self.timer.reset()
            self.last_evaluation = None
            self.frustrated_since_s = None
            self.initialize()
            self.initialized = True
        try:
            self.execute()
        except SKILL_FAILURES:
            if self.last_error is None:  # the innermost skill that raised keeps its own trace
                self.last_error = traceback.format_exc()
            raise
        return True

    @final
    def uninitialize(self) -> None:
        """Mark the skill inactive: the next ``run`` initializes it again."""
        self.initialized = False

    @final
    def is_initialized(self) -> bool:
        return self.initialized

    @final
    def reset_skill(self) -> None:
        """Allow the skill to run again next frame."""
        self.has_been_run = False

    @final
    def get_name(self) -> str:
        return self.name or type(self).__name__

    @final
    def load_values(self, source: ParamSource) -> list[Problem]:
        """Load this skill's params from its file; on any problem keep the previous values."""
        if self.Params is None:
            return []
        try:
            self.params = source.load(self.get_name(), self.Params)
        except ParamsError as exc:
            return exc.problems
        return []

    # The current vision frame (the seed's ``currentVisionData``): ``self.vision.current``, read
    # through a C getter (a skill reads it often, and a Python property call is slow to make).
    frame: VisionFrame = property(attrgetter("vision.current"), doc="The current vision frame.")  # type: ignore[assignment]

    # This robot in the current vision frame: its own view's (vision renews it with every frame).
    me: RobotObservation = property(attrgetter("_own_view.me"), doc="This robot as vision sees it this frame.")  # type: ignore[assignment]

    def ball_in_robot_frame(self) -> tuple[float, float]:
        """The ball seen from this robot: (ahead, left) in metres from its centre."""
        me, ball = self.me, self.frame.ball
        c, s = math.cos(me.heading), math.sin(me.heading)
        dx, dy = ball.x - me.x, ball.y - me.y
        return (c * dx + s * dy, -s * dx + c * dy)

    def has_ball(self, margin_m: float | None = None) -> bool:
        """Vision says the ball sits in this robot's mouth: its surface within ``margin_m``
        of the flat front (default: the kicker's own reach, ``mouth_catch_distance_m``)."""
        nearest_m, touching_m, half_width_m, farthest_m = self._mouth
        if margin_m is not None:
            farthest_m = touching_m + margin_m
        if self._own_ball_frame:
            ahead, left = self.ball_in_robot_frame()
            return nearest_m <= ahead <= farthest_m and abs(left) <= half_width_m
        # ball_in_robot_frame written out, once a vision frame for all of this robot's skills
        # (has_ball runs several times a robot a frame), kept on the robot's own view of the frame.
        view = self._own_view
        seen = view.ball
        if seen is None:
            me, ball = view.me, self.vision.current.ball
            heading = me.heading
            c, s = _cos(heading), _sin(heading)
            dx, dy = ball.x - me.x, ball.y - me.y
            view.ball = seen = (c * dx + s * dy, -s * dx + c * dy)
        return nearest_m <= seen[0] <= farthest_m and abs(seen[1]) <= half_width_m

    @property
    def frustrated_for_s(self) -> float:
        """How long ``evaluate`` has been returning False without a break (0 if it is fine)."""
        if self.frustrated_since_s is None:
            return 0.0
        return self.frame.time_s - self.frustrated_since_s

    # ----- the skill's hooks ---------------------------------------------------------------

    def configure(self, **args: Any) -> None:
        """Set the skill's arguments (a target, a teammate...). Called by plays and by skills
        that run this one, before ``run``. Unknown arguments are an error."""
        if args:
            raise TypeError(f"{self.get_name()} takes no arguments, got {sorted(args)}")

    def is_valid(self) -> bool:
        """Are the skill's prerequisites met in the present situation? Default: yes."""
        return True

    def initialize(self) -> None:
        """Once, before the first ``execute`` after (re)activation; the timer was just reset.
        Set up the skill's state here."""

    def execute(self) -> None:
        """Every frame the skill runs: read ``self.frame``, write ``self.command``."""
        raise NotImplementedError(f"{type(self).__name__} must implement execute()")

    def evaluate(self) -> bool:
        """After every frame it ran: True = fine, False = frustrated (not making progress)."""
        return True

    def update(self) -> None:
        """After ``evaluate``, every frame it ran: adapt to whatever frustrates the skill."""

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """Has the skill done its job, within ``tolerance`` (its own unit, 0 = strictly)?"""
        return False

    def exposed_values(self) -> dict[str, float | str | bool]:
        """Values to show in the live panel and plots, besides the framework's own."""
        return {}
