"""The frame loop: a Session runs one skill play, frame by frame, headless or under the UI.

A :class:`Session` is the whole runtime of one play: simulator, vision, our robots' SkillSets,
opponents, motion control, validations. Drivers (the command line, tests, the browser UI)
call :meth:`Session.step`, which returns the frame's :class:`~workbench.runtime.frame.Frame`
(the one value downstream reads: validations judge it, a Recorder keeps it, the browser draws
it); anything that changes the session from another thread goes through
:meth:`Session.submit`, which runs it at the next frame boundary.
"""

from __future__ import annotations

import math
import queue
import traceback
from collections import deque
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from workbench.config.params import ParamsError, Problem, params_to_dict
from workbench.model.destination import Destination
from workbench.model.world import BallState, RobotKey, RobotState, Team
from workbench.plays.opponents import Opponent
from workbench.plays.play import Play, RobotSetup, placement_problems
from workbench.plays.validation import SKILL_READS, Mode
from workbench.runtime.frame import DebugRecord, Frame, Outcome, SkillAnswers, ValidationStatus
from workbench.runtime.motion import MotionBatch
from workbench.runtime.navigation import NavigationBatch, flags_of
from workbench.runtime.skill import SKILL_FAILURES, Event, EventKind, Skill, Strategy
from workbench.runtime.skill_rows import SkillRows
from workbench.runtime.skill_set import ParamSource, SkillSet
from workbench.runtime.vision import VisionFrame, VisionModule, VisionPreset
from workbench.runtime.watchdog import Budget
from workbench.sim.physics import Action, Simulator
from workbench.workspace import SkillCatalog, Workspace

__all__ = ["External", "Frame", "Outcome", "Session", "SkillError", "TrialResult"]

SKILL_BUDGET_S = 2.0


@dataclass(frozen=True, slots=True)
class SkillError:
    """The first skill that raised in a run: which, on which robot, when, and what it raised."""

    skill: str
    robot_id: int
    hook: str  # execute, evaluate or update
    frame: int
    time_s: float
    exception: str  # the exception's last traceback line, e.g. "ZeroDivisionError: on purpose"
    traceback: str

    def line(self) -> str:
        """One line for a terminal: ``skill.hook() on robot N raised Type: message at T s (frame F)``."""
        return (f"{self.skill}.{self.hook}() on robot {self.robot_id} raised {self.exception} "
                f"at {self.time_s:.2f} s (frame {self.frame})")

    def to_json(self) -> dict[str, Any]:
        return {"skill": self.skill, "robot_id": self.robot_id, "hook": self.hook, "frame": self.frame,
                "time_s": self.time_s, "exception": self.exception, "traceback": self.traceback}

    @property
    def where(self) -> str:
        """The traceback's innermost ``File "...", line N, in f`` line: where it raised."""
        places = [line.strip() for line in self.traceback.splitlines() if line.lstrip().startswith('File "')]
        return places[-1] if places else "?"

    def brief_json(self) -> dict[str, Any]:
        """One entry of a trial's ``errors`` list: robot, skill, hook, exception, where, frame."""
        return {"robot_id": self.robot_id, "skill": self.skill, "hook": self.hook, "exception": self.exception,
                "where": self.where, "frame": self.frame, "time_s": self.time_s}


@dataclass(frozen=True, slots=True)
class TrialResult:
    seed: int
    outcome: Outcome
    time_s: float
    frames: int
    reason: str
    error: SkillError | None = None  # the first skill error of the run, if any
    errors: tuple[SkillError, ...] = ()  # every skill error of the run, in order

    def to_json(self) -> dict[str, Any]:
        """The trial as ``run --json`` prints it."""
        return {"seed": self.seed, "outcome": self.outcome.value, "time_s": self.time_s, "frames": self.frames,
                "reason": self.reason, "error": None if self.error is None else self.error.to_json(),
                "errors": [e.brief_json() for e in self.errors]}


@dataclass(slots=True)
class Assignment:
    """Which skill a robot runs in this play, and whether it was stopped by an error."""

    robot_id: int
    skill: Skill
    stopped: bool = False


@dataclass
class _Setup:
    """What a seed drew from a play's ranges."""

    ball: tuple[float, float, float, float]
    ours: list[tuple[RobotSetup, float, float, float]] = field(default_factory=list)
    theirs: list[tuple[RobotSetup, float, float, float]] = field(default_factory=list)
    targets: dict[int, tuple[float, float]] = field(default_factory=dict)  # their kick_to targets
    ball_height: tuple[float, float] = (0.0, 0.0)  # z (m) and vz (m/s): a ball in flight
    motions: dict[RobotKey, tuple[float, float, float]] = field(default_factory=dict)  # vx, vy, omega to start with


def draw_setup(play: Play, rng: np.random.Generator) -> _Setup:
    """Draw every random range of the play, always in the same order (ball, ours, theirs)."""
    b = play.ball
    bx, by = b.x.draw(rng), b.y.draw(rng)
    speed = b.speed_mps.draw(rng)
    if b.toward is not None:
        tx, ty = b.toward[0].draw(rng), b.toward[1].draw(rng)
        direction = math.atan2(ty - by, tx - bx)
    else:
        direction = math.radians(b.direction_deg.draw(rng)) if b.direction_deg is not None else 0.0
    setup = _Setup((bx, by, speed * math.cos(direction), speed * math.sin(direction)),
                   ball_height=(b.height_m.draw(rng), b.vertical_speed_mps.draw(rng)))
    for team, out, side in ((play.ours, setup.ours, Team.OURS), (play.theirs, setup.theirs, Team.THEIRS)):
        for r in team:
            x, y = r.x.draw(rng), r.y.draw(rng)
            h = math.radians(r.heading_deg.draw(rng)) if r.heading_deg is not None else math.atan2(by - y, bx - x)
            out.append((r, x, y, h))
            if r.velocity_mps is not None or r.turn_rate_dps is not None:  # a robot that starts moving
                vx, vy = (v.draw(rng) for v in r.velocity_mps) if r.velocity_mps is not None else (0.0, 0.0)
                w = math.radians(r.turn_rate_dps.draw(rng)) if r.turn_rate_dps is not None else 0.0
                setup.motions[(side, r.robot_id)] = (vx, vy, w)
            if r.target is not None:
                setup.targets[r.robot_id] = (r.target[0].draw(rng), r.target[1].draw(rng))
    return setup


class External(Protocol):
    """A world and robots outside the simulator (SSL networks: :class:`workbench.ssl.link.SslLink`).

    ``pull`` runs at the start of every frame: it may publish the simulated world, or put a
    world seen outside into the session (``restore_world``). ``push`` runs after motion
    control, before physics: it may send the robots' commands out (``sim.drive_commands`` and
    the frame's ``actions``), or replace some of them with commands received.
    """

    def pull(self, session: Session) -> None: ...

    def push(self, session: Session, actions: list[Action]) -> None: ...


# The statuses most frames give (values: a frame's status may be the one of the frame before).
_HOLDS = ValidationStatus(True, None, False)  # an always that holds
_NOT_HOLDING = ValidationStatus()  # an eventually that does not hold
_new_tuple = tuple.__new__  # a NamedTuple made as the tuple it is (its own __new__ is a Python call)


class Session:
    """One play's runtime. ``reset`` rebuilds the world from the play with a seed."""

    # The true robots of the last physics step, built when first asked for (see _snapshot).
    _robot_list: tuple[RobotState, ...] | None
    _robots: dict[RobotKey, RobotState] | None

    def __init__(
        self,
        workspace: Workspace,
        play: Play,
        *,
        seed: int = 0,
        vision: VisionPreset = VisionPreset.PERFECT,
        overrides: Mapping[str, Mapping[str, Any]] | None = None,
        catalog: SkillCatalog | None = None,
        on_event: Callable[[Event], None] | None = None,
        external: External | None = None,
    ) -> None:
        self.workspace = workspace
        self.external = external  # an outside world and its robots (see External), or None
        self.play = play
        self.catalog = catalog or workspace.skills()
        self.vision_preset = vision
        self.system = workspace.system(play.division)
        self._frame_dt_s = self.system.loop.frame_dt_s  # a property (a division): read once
        merged: dict[str, dict[str, Any]] = {k: dict(v) for k, v in play.params.items()}
        for skill, values in (overrides or {}).items():
            merged.setdefault(skill, {}).update(values)
        self.params = ParamSource(workspace.params_dir, merged)
        self.events: deque[Event] = deque(maxlen=500)
        self.first_error: SkillError | None = None  # the first skill that raised in this run
        self.errors: list[SkillError] = []  # every skill that raised in this run
        # Wall-clock seconds a frame's skills may take before the one running is stopped (a
        # frame takes well under a millisecond; a skill past this never returns).
        self.skill_budget = Budget(SKILL_BUDGET_S)
        self._listeners: list[Callable[[Event], None]] = [on_event] if on_event else []
        self._frame_listeners: list[Callable[[Frame], None]] = []
        self._every_part = False  # see every_part
        self._new_events: list[Event] = []  # reported since the last frame: the next frame's events
        self._inbox: queue.SimpleQueue[Callable[[], None]] = queue.SimpleQueue()
        self.seed = seed
        if misplaced := placement_problems(play, self.system):
            raise ParamsError(misplaced)
        self.reset(seed)

    # ----- building ------------------------------------------------------------------------

    def reset(self, seed: int | None = None) -> None:
        """Rebuild the world from the play (same seed unless given). ParamsError if unusable."""
        if seed is not None:
            self.seed = seed
        self.first_error = None
        self.errors = []
        system = self.system
        setup = draw_setup(self.play, np.random.default_rng(self.seed))
        self.sim = Simulator(system)
        for r, x, y, h in setup.ours:
            self.sim.add_robot(Team.OURS, r.robot_id, x, y, h)
        for r, x, y, h in setup.theirs:
            self.sim.add_robot(Team.THEIRS, r.robot_id, x, y, h)
        for key, (vx, vy, w) in setup.motions.items():
            self.sim.set_robot_velocity(key, vx, vy, w)
        bx, by, bvx, bvy = setup.ball
        self.sim.set_ball(bx, by, setup.ball_height[0], bvx, bvy, setup.ball_height[1])
        # The vision noise has its own stream, so a play's setup does not depend on the preset.
        self.vision = VisionModule(
            self.vision_preset,
            frame_dt_s=system.loop.frame_dt_s,
            rng=np.random.default_rng([self.seed, 1]),
        )
        self._snapshot()
        self.vision.observe(0, 0.0, self.ball, self.robot_list)
        self.strategy = Strategy(self._report)
        self.skill_sets: dict[int, SkillSet] = {}
        self.destinations: dict[int, Destination] = {}
        self.assignments: dict[int, Assignment] = {}
        problems: list[Problem] = []
        for i, (r, x, y, h) in enumerate(setup.ours):
            dest = Destination(x, y, h)
            skill_set = SkillSet(
                r.robot_id,
                self.catalog.classes,
                system=system,
                vision=self.vision,
                strategy=self.strategy,
                destination=dest,
            )
            self.strategy.add_robot(r.robot_id, skill_set, dest)
            self.skill_sets[r.robot_id] = skill_set
            self.destinations[r.robot_id] = dest
            problems.extend(p for p in skill_set.load_skill_params(self.params) if p not in problems)
            if r.skill is not None:
                skill = skill_set.get_skill(r.skill)
                try:
                    skill.configure(**r.args)
                except (TypeError, ValueError) as exc:
                    problems.append(Problem(str(self.play.file), str(exc), key=f"ours[{i}].args"))
                self.assignments[r.robot_id] = Assignment(r.robot_id, skill)
        # Only the assigned skills must load; a bad file of another skill is reported, and that
        # skill raises (and is stopped) if something runs it.
        assigned = {str(self.params.path(a.skill.get_name())) for a in self.assignments.values()}
        blocking = [p for p in problems if p.file in assigned or p.file == str(self.play.file)]
        if blocking:
            raise ParamsError(blocking)
        if problems:
            self._report(Event(EventKind.PARAMS_ERROR, "\n".join(map(str, problems)), 0.0))
        self.opponents: dict[int, Opponent] = {
            r.robot_id: Opponent(r, system, target=setup.targets.get(r.robot_id)) for r, *_ in setup.theirs
        }
        sim = self.sim
        self._robot_keys = sim.robot_keys()
        # Motion control of every robot in one call, writing straight into the simulator's drive.
        self.motion = MotionBatch(
            self._robot_keys,
            system.robot,
            latency_frames=self.vision.latency_frames,
            dt=self._frame_dt_s,
            out=sim.drive_commands,
        )
        # Navigation beneath every Destination: it rewrites the motion inputs' targets each frame.
        self.navigation = NavigationBatch(self._robot_keys, system, motion_inputs=self.motion.inputs)
        for key, (vx, vy, w) in setup.motions.items():  # motion control goes on from that velocity
            self.motion.set_velocity(key, vx, vy, w)
        self.frame_number = 0
        self.outcome: Outcome | None = None
        self.reason = ""
        self.validation_status = tuple(ValidationStatus() for _ in self.play.validations)
        self._reads = frozenset().union(*(v.reads for v in self.play.validations))
        self.follow_skills()
        self._skill_validations = [v for v in self.play.validations if v.reads & SKILL_READS]
        self._debug_draws = [skill_set.debug for skill_set in self.skill_sets.values()]
        for debug in self._debug_draws:
            debug.drawing = self._every_part
        # The frame loop's per-robot work, looked up once: (input offset, robot index, id,
        # Destination) for ours, (..., key, id, decide, whether it needs holds_ball) for theirs.
        index, offsets = self.motion.index, self.motion.offsets
        ours = [(index[(Team.OURS, rid)], rid, dest) for rid, dest in self.destinations.items()]
        nav_offsets = self.navigation.offsets
        self._our_inputs = [(offsets[i], nav_offsets[i], i, rid, dest) for i, rid, dest in ours]
        theirs = [(index[(Team.THEIRS, rid)], rid, opponent) for rid, opponent in self.opponents.items()]
        self._their_inputs = [
            (offsets[i], nav_offsets[i], i, (Team.THEIRS, rid), rid, opponent.decide, opponent.needs_holds_ball)
            for i, rid, opponent in theirs
        ]
        self._their_indices = [their[2] for their in self._their_inputs]  # the opponents' robot indices
        # Every robot is one of ours or an opponent: each has a Destination to pack every frame.
        assert len(self._our_inputs) + len(self._their_inputs) == len(self._robot_keys)

    # ----- driving -------------------------------------------------------------------------

    @property
    def time_s(self) -> float:
        """Simulated time: frames times the frame period (no drift from summing steps)."""
        return self.frame_number * self._frame_dt_s

    @property
    def frame_dt_s(self) -> float:
        return self._frame_dt_s

    @property
    def every_part(self) -> bool:
        """Build every part of each frame (the panel's skill rows, Destinations, paths, debug
        drawing), not only the parts the validations read: a Recorder or the browser turns it
        on. While it is off the skills' debug drawing is not kept (nobody would draw it)."""
        return self._every_part

    @every_part.setter
    def every_part(self, on: bool) -> None:
        self._every_part = on
        for debug in self._debug_draws:
            debug.drawing = on
            if not on:
                debug.clear()

    @property
    def robots(self) -> dict[RobotKey, RobotState]:
        """The true robots after the last physics step, by key (built when first asked for)."""
        robots = self._robots
        if robots is None:
            robots = self._robots = {(r.team, r.robot_id): r for r in self.robot_list}
        return robots

    def submit(self, change: Callable[[], None]) -> None:
        """Run ``change`` at the next frame boundary, on the thread that steps (thread-safe)."""
        self._inbox.put(change)

    def apply_pending(self) -> None:
        """Run the submitted changes now (``step`` does this first; call it while paused)."""
        while not self._inbox.empty():
            try:
                change = self._inbox.get_nowait()
            except queue.Empty:
                return
            change()

    def step(self) -> Frame | None:
        """One frame: vision -> skills -> evaluate/update -> motion control -> physics -> reset,
        then the frame's value, judged by the play's validations. None once the run has ended."""
        if not self._inbox.empty():
            self.apply_pending()
        if self.outcome is not None:
            return None
        if self.external is not None:
            self.external.pull(self)
        frame_number = self.frame_number
        time_s = frame_number * self._frame_dt_s
        vision = self.vision
        if vision.perfect:  # no RobotState objects unless something asks for them
            seen = vision.observe_values(frame_number, time_s, self.ball, self._robot_keys, self._robot_values)
        else:
            seen = vision.observe(frame_number, time_s, self.ball, self.robot_list)
        if self._every_part:
            for debug in self._debug_draws:
                debug.clear()
        budget = self.skill_budget
        budget.arm()  # a skill that never returns is stopped, not the run (see watchdog.py)
        try:
            for a in self.assignments.values():
                if not a.stopped:
                    try:
                        a.skill.run()
                    except SKILL_FAILURES:
                        self._stop(a.robot_id, a.skill, "execute")
            for robot_id, skill_set in self.skill_sets.items():
                failed = skill_set.evaluate_skills() + skill_set.update_skills()
                if failed:
                    self._stop(robot_id, failed[0], None)
        finally:
            budget.disarm()
        self._drive(seen, time_s)
        self._snapshot()
        for skill_set in self.skill_sets.values():
            skill_set.reset_skills()
        self.frame_number = frame_number + 1
        frame = self.frame(every_part=self._every_part)
        if self._new_events:
            self._new_events = []
        self._judge(frame)
        frame = frame.judged(self.validation_status, self.outcome, self.reason)
        for listener in self._frame_listeners:
            listener(frame)
        return frame

    def _drive(self, frame: VisionFrame, time_s: float) -> None:
        """Navigation, motion control and physics of the frame: every robot's seen pose and
        Destination packed into one array (and its velocity and navigation flags beside it),
        one call to plan every path (navigation.py), one for all controllers (into the
        simulator's drive), the dribblers and kicks handed to the simulator as its actions, one
        physics step. A Destination's kick and its navigation flags hold for one frame."""
        motion, navigation = self.motion, self.navigation
        pack, inputs = motion.pack, motion.inputs
        nav_pack, nav_inputs = navigation.pack, navigation.inputs
        actions: list[Action] = []
        seen = frame.ours
        for offset, nav_offset, index, robot_id, dest in self._our_inputs:
            o = seen[robot_id]
            pack(inputs, offset, o.x, o.y, o.heading, dest.x, dest.y, dest.rotation, dest.max_speed_mps)
            nav_pack(nav_inputs, nav_offset, o.vx, o.vy, flags_of(dest))
            dest.avoid_robots, dest.avoid_ball, dest.avoid_defense_areas = True, False, False
            if dest.dribble or dest.kick_speed_mps or dest.chip:  # the kick is a one-shot: consumed
                actions.append((index, dest.dribble, dest.kick_speed_mps, dest.chip))
                dest.kick_speed_mps = 0.0
                dest.chip = False
        if self._their_inputs:
            sim, ball, seen = self.sim, self.ball, frame.theirs
            # Each opponent decides from its own true state: only theirs are built, unless every
            # robot's already was this frame.
            if self._robots is None and self._robot_list is None:
                states = sim.robots_from(self._robot_values, self._their_indices)
            else:
                robots = self.robots
                states = [robots[their[3]] for their in self._their_inputs]
            for (offset, nav_offset, index, key, robot_id, decide, needs_holds_ball), me in zip(
                self._their_inputs, states, strict=True
            ):
                holds_ball = needs_holds_ball and sim.ball_in_mouth(key)
                dest = decide(me, ball, holds_ball=holds_ball, time_s=time_s)
                o = seen[robot_id]
                pack(inputs, offset, o.x, o.y, o.heading, dest.x, dest.y, dest.rotation, dest.max_speed_mps)
                nav_pack(nav_inputs, nav_offset, o.vx, o.vy, 0)
                if dest.dribble or dest.kick_speed_mps or dest.chip:
                    actions.append((index, dest.dribble, dest.kick_speed_mps, dest.chip))
                    dest.kick_speed_mps = 0.0
                    dest.chip = False
            if len(actions) > 1:
                actions.sort()
        b = frame.ball
        navigation.run(b.x, b.y, b.vx, b.vy)
        motion.run()
        if self.external is not None:
            self.external.push(self, actions)
        self.sim.step(actions)

    def run_to_end(self, *, max_frames: int | None = None) -> TrialResult:
        """Step until the play has an outcome (the headless runner)."""
        limit = max_frames if max_frames is not None else math.ceil(self.play.timeout_s / self.frame_dt_s) + 2
        while self.outcome is None and self.frame_number < limit:
            self.step()
        if self.outcome is None:
            self.outcome, self.reason = Outcome.TIMEOUT, "stopped before the play ended"
        return TrialResult(self.seed, self.outcome, round(self.time_s, 6), self.frame_number, self.reason,
                           self.first_error, tuple(self.errors))

    # ----- changes between frames ----------------------------------------------------------

    def reload_params(self, skill_names: Iterable[str] | None = None) -> list[Problem]:
        """``load_skill_params`` on every robot's SkillSet (validate, then swap or keep).

        Call it between frames (``submit`` it from other threads). Returns the problems; a
        skill whose file is bad keeps its previous good values.
        """
        names = None if skill_names is None else list(skill_names)
        self.params.invalidate(names)
        problems: list[Problem] = []
        for skill_set in self.skill_sets.values():
            problems.extend(p for p in skill_set.load_skill_params(self.params, names) if p not in problems)
        if problems:
            self._report(Event(EventKind.PARAMS_ERROR, "\n".join(map(str, problems)), self.time_s))
        else:
            what = "all skills" if names is None else ", ".join(names)
            self._report(Event(EventKind.PARAMS_LOADED, f"params reloaded: {what}", self.time_s))
        return problems

    def move_ball(self, x: float, y: float, vx: float = 0.0, vy: float = 0.0) -> None:
        self.sim.set_ball(x, y, 0.0, vx, vy)
        self._snapshot()

    def move_robot(self, key: RobotKey, x: float, y: float, heading: float) -> None:
        self.sim.place_robot(key, x, y, heading)
        self.motion.reset(key)
        self._snapshot()

    def restore_world(
        self,
        ball: BallState,
        robots: Iterable[RobotState],
        *,
        destinations: Mapping[int, Destination] | None = None,
    ) -> None:
        """Put the world as recorded: the ball and robots with their velocities ("Run from here").

        Call it on a freshly reset session, between frames. Motion control continues from each
        robot's velocity (it does not brake to a stop first); our robots' Destinations are set
        to ``destinations`` (else to where each robot is), so a robot whose skill does not write
        its Destination holds where it was. Vision starts afresh from this world. Skills keep
        their fresh state: they initialize on their first run, as at the start of a play.
        KeyError, naming the robot, for a robot this play does not have.
        """
        robots = list(robots)
        unknown = [(r.team, r.robot_id) for r in robots if (r.team, r.robot_id) not in self.motion.index]
        if unknown:
            raise KeyError(f"this play has no robot {', '.join(f'{t.value} {i}' for t, i in unknown)}")
        for r in robots:
            key = (r.team, r.robot_id)
            self.sim.place_robot(key, r.x, r.y, r.heading)
            self.sim.set_robot_velocity(key, r.vx, r.vy, r.omega)
            self.motion.set_velocity(key, r.vx, r.vy, r.omega)
            if r.team is Team.OURS and r.robot_id in self.destinations:
                d = (destinations or {}).get(r.robot_id)
                dest = self.destinations[r.robot_id]
                if d is None:
                    dest.hold(r.x, r.y, r.heading)
                else:
                    dest.set_pose(d.x, d.y, d.rotation)
                    dest.dribble, dest.max_speed_mps = d.dribble, d.max_speed_mps
                    dest.kick_speed_mps, dest.chip = 0.0, False  # a kick is a one-shot: not replayed
        self.sim.set_ball(ball.x, ball.y, ball.z, ball.vx, ball.vy, ball.vz)
        self._snapshot()
        self.vision.forget()
        self.vision.observe(self.frame_number, self.time_s, self.ball, self.robot_list)

    # ----- reading -------------------------------------------------------------------------

    @property
    def ran_last_frame(self) -> dict[int, tuple[str, ...]]:
        """Which skills each robot ran in the last frame (reset_skills clears has_been_run)."""
        return {rid: ss.last_ran for rid, ss in self.skill_sets.items()}

    def assigned_skill(self, robot_id: int) -> Skill | None:
        a = self.assignments.get(robot_id)
        return a.skill if a is not None else None

    def params_in_use(self) -> dict[str, dict[str, Any]]:
        """The parameter values in force, per skill (every skill of the SkillSets)."""
        out: dict[str, dict[str, Any]] = {}
        for skill_set in self.skill_sets.values():
            for name, skill in skill_set.skills.items():
                if skill.params is not None and name not in out:
                    out[name] = params_to_dict(skill.params)
        return out

    # ----- internals -----------------------------------------------------------------------

    def _snapshot(self) -> None:
        """Read the true world once a frame: ``ball``, and the robots' values, from which
        ``robot_list`` and ``robots`` by key are built when first asked for."""
        sim = self.sim
        self.ball = sim.ball()
        self._robot_values = sim.robot_values()
        self._robot_list = None
        self._robots = None

    @property
    def robot_list(self) -> tuple[RobotState, ...]:
        """The true robots after the last physics step, in the simulator's order."""
        robot_list = self._robot_list
        if robot_list is None:
            robot_list = self._robot_list = tuple(self.sim.robots_from(self._robot_values))
        return robot_list

    def _report(self, event: Event) -> None:
        if event.kind is EventKind.SKILL_ERROR and event.robot_id is not None:
            trace = event.traceback or ""
            lines = [line for line in trace.strip().splitlines() if line.strip()]
            error = SkillError(event.skill or "?", event.robot_id, event.hook or "?", self.frame_number,
                               round(event.time_s, 6), lines[-1] if lines else "?", trace)
            self.errors.append(error)
            if self.first_error is None:
                self.first_error = error
        self.events.append(event)
        self._new_events.append(event)
        if event.kind is EventKind.CODE_RELOADED:
            self.follow_skills()  # the robots run new skill objects from this frame on
        for listener in self._listeners:
            listener(event)

    def add_listener(self, listener: Callable[[Event], None]) -> None:
        """Call ``listener`` with every Event the session reports."""
        self._listeners.append(listener)

    def add_frame_listener(self, listener: Callable[[Frame], None]) -> None:
        """Call ``listener(frame)`` with every frame's value at the end of its step (after the
        validations): a recorder's hook. It runs on the stepping thread and must be quick."""
        self._frame_listeners.append(listener)

    def _stop(self, robot_id: int, skill: Skill, hook: str | None) -> None:
        """Stop a robot whose skill raised: it holds still; the rest of the loop goes on."""
        a = self.assignments.get(robot_id)
        if a is None or a.stopped:
            return
        a.stopped = True
        if hook is not None:  # evaluate/update errors were reported by the SkillSet
            self._report(
                Event(
                    EventKind.SKILL_ERROR,
                    f"{skill.get_name()}.{hook}() on robot {robot_id} raised; robot stopped",
                    self.time_s,
                    robot_id=robot_id,
                    skill=skill.get_name(),
                    traceback=skill.last_error or traceback.format_exc(),
                    hook=hook,
                )
            )
        me = self.vision.current.ours[robot_id]
        self.destinations[robot_id].hold(me.x, me.y, me.heading)

    def follow_skills(self) -> None:
        """Read the robots' skill objects anew for the panel's rows (at a reset; after a live-code
        reload swapped some)."""
        assigned = {rid: a.skill for rid, a in self.assignments.items()}
        self._skill_rows = SkillRows(self.skill_sets, assigned, self.catalog.classes)

    def frame(self, *, every_part: bool = True) -> Frame:
        """This frame's value as it stands (after the last step, a reset or an edit while paused),
        with the validations' standing of the last step. ``every_part`` False: only the parts the
        play's validations read (the head, the ball, vision and events always), as a headless
        step builds it; the skills are asked in the order of the play's validations. The debug
        drawing is the last step's only if the session's own ``every_part`` was on for it."""
        reads = self._reads if not every_part else None
        sim = self.sim
        answers: dict[int, SkillAnswers] = {}
        for v in self._skill_validations:  # each one's question, in the play's order
            rid = v.args["robot"]
            if (skill := self.assigned_skill(rid)) is None:
                continue
            have = answers.get(rid) or SkillAnswers(frustrated_for_s=skill.frustrated_for_s)
            if "skill_valid" in v.reads and have.valid is None:
                have = have._replace(valid=bool(skill.is_valid()))
            if "skill_finished" in v.reads and all(t != v.args["tolerance"] for t, _ in have.finished):
                tolerance = v.args["tolerance"]
                have = have._replace(finished=(*have.finished, (tolerance, bool(skill.is_finished(tolerance)))))
            answers[rid] = have
        vision = self.vision.current
        return Frame(
            0,
            self.frame_number,
            self.time_s,
            self.ball,
            vision,
            robot_list=self.robot_list if reads is None or "robots" in reads else (),
            possession=sim.possession() if reads is None or "possession" in reads else None,
            goal=sim.goal_scored() if reads is None or "goal" in reads else None,
            ball_out_of_field=(reads is None or "ball_out_of_field" in reads) and sim.ball_out_of_field(),
            opponent_kicked=(reads is None or "opponent_kicked" in reads)
            and any(o.kicked for o in self.opponents.values()),
            answers=answers,
            errors=len(self.errors),
            events=tuple(self._new_events),
            system=self.system,
            validation_status=self.validation_status,
            outcome=self.outcome,
            reason=self.reason,
            **(self._panel_parts(vision.time_s) if every_part else {}),
        )

    def _panel_parts(self, vision_time_s: float) -> dict[str, Any]:
        """The parts of a frame only the browser and a recording show: Destinations and paths,
        the panel's skill rows, the robots stopped, what the skills drew (fresh values)."""
        debug = {}
        for rid, skill_set in self.skill_sets.items():
            d = skill_set.debug
            if d.points or d.lines or d.circles or d.texts:  # made as the tuple it is (no Python __new__)
                debug[rid] = _new_tuple(DebugRecord,
                                        (tuple(d.points), tuple(d.lines), tuple(d.circles), tuple(d.texts)))
        return {
            "destinations": {rid: Destination(d.x, d.y, d.rotation, d.dribble, d.kick_speed_mps, d.chip,
                                              d.max_speed_mps) for rid, d in self.destinations.items()},
            "paths": dict(zip([o[3] for o in self._our_inputs],  # (in the destinations' order) their starts: in vision
                              self.navigation.planned([o[2] for o in self._our_inputs]), strict=True)),
            "skills": self._skill_rows.rows(vision_time_s),
            "stopped": frozenset(rid for rid, a in self.assignments.items() if a.stopped),
            "debug": debug,
        }

    def _judge(self, frame: Frame) -> None:
        """The play's validations on ``frame``: each one's new status, and the run's outcome if
        this frame decides it (a failing ``always`` stops the judging: the rest keep their status)."""
        t = frame.time_s
        all_done = True
        statuses = []
        for v, before in zip(self.play.validations, self.validation_status, strict=True):
            if self.outcome is not None:
                statuses.append(before)
                continue
            ok = v.holds(frame)
            if v.mode is Mode.ALWAYS:
                if ok:
                    statuses.append(_HOLDS)
                    continue
                since = t if before.since_s is None else before.since_s
                satisfied = t - since < v.grace_s - 1e-9
                statuses.append(ValidationStatus(False, since, satisfied))
                if not satisfied:
                    self.outcome, self.reason = Outcome.FAILURE, f"failed: {v.label}"
                all_done = False  # a run does not succeed while one of its rules is lapsed
                continue
            if ok:
                since = t if before.since_s is None else before.since_s
                done = t - since >= v.hold_s - 1e-9
                same = before.holds and before.satisfied is done and before.since_s == since
                statuses.append(before if same else ValidationStatus(True, since, done))
                all_done = all_done and done
            else:
                statuses.append(_NOT_HOLDING)
                all_done = False
        self.validation_status = tuple(statuses)
        if self.outcome is not None:
            return
        if all_done:
            self.outcome, self.reason = Outcome.SUCCESS, "all validations held"
            return
        if self.assignments:
            for a in self.assignments.values():
                if not a.stopped:
                    break
            else:  # every assigned skill was stopped
                errors = [a.skill.get_name() for a in self.assignments.values()]
                first = f": {self.first_error.line()}" if self.first_error is not None else ""
                self.outcome, self.reason = Outcome.FAILURE, f"skill error: {', '.join(errors)} raised{first}"
                return
        if t >= self.play.timeout_s - 1e-9:
            pending = [
                v.label
                for v, s in zip(self.play.validations, self.validation_status, strict=True)
                if v.mode is Mode.EVENTUALLY and not s.satisfied
            ]
            self.outcome, self.reason = Outcome.TIMEOUT, "not reached: " + "; ".join(pending)
