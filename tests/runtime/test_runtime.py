"""Runtime semantics of the seed: the run guard, the lifecycle, nested skills, errors, reload."""

from __future__ import annotations

import math

import pytest

from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.runtime.runner import Outcome, Session
from workbench.runtime.skill import EventKind

COUNTER = """
from dataclasses import dataclass
from workbench.api import Skill, param

@dataclass(frozen=True)
class CounterParams:
    gain_frac: float = param(doc="a number the test changes", min=0.0, max=10.0)

class Counter(Skill):
    Params = CounterParams

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.log = []
        self.gains = []

    def initialize(self):
        self.log.append("initialize")

    def execute(self):
        self.log.append("execute")
        self.gains.append(self.params.gain_frac)
        me = self.me
        self.command.set_pose(me.x + 1.0, me.y, 0.0)

    def evaluate(self):
        self.log.append("evaluate")
        return self.timer.elapsed_s() < 0.25

    def update(self):
        self.log.append("update")
"""

PARENT = """
from workbench.api import Skill

class Parent(Skill):
    def execute(self):
        child = self.skill_set.get_skill("child")
        self.first = child.run()
        self.second = child.run()
        self.again = self.run()
"""

CHILD = """
from workbench.api import Skill

class Child(Skill):
    runs = 0

    def execute(self):
        self.runs += 1
"""

CRASHER = """
from workbench.api import Skill

class Crasher(Skill):
    def execute(self):
        if self.timer.elapsed_s() > 0.05:
            raise ZeroDivisionError("on purpose")
"""

PLAY = """
skill: counter
timeout_s: 1.0
ball: {position: [0.0, 0.0]}
ours:
  - {id: 0, position: [-2.0, 1.0], heading_deg: 0, skill: counter}
  - {id: 1, position: [-2.0, -1.0], heading_deg: 0, skill: parent}
  - {id: 2, position: [-3.0, 0.0], heading_deg: 0, skill: crasher}
validations:
  - eventually: robot_near_point
    robot: 0
    point: [4.0, 2.5]
    distance_m: 0.01
"""


@pytest.fixture
def session(workspace_factory) -> Session:
    ws = workspace_factory(
        {
            "skills/counter.py": COUNTER,
            "skills/parent.py": PARENT,
            "skills/child.py": CHILD,
            "skills/crasher.py": CRASHER,
            "params/counter.yaml": "gain_frac: 1.0  # kept comment\n",
            "plays/runtime.yaml": PLAY,
        }
    )
    play = load_play(ws.play_file("runtime"), skill_names=set(ws.skills().classes))
    return Session(ws, play, seed=3)


def test_lifecycle_order_initialize_once_then_execute_evaluate_update(session: Session) -> None:
    for _ in range(3):
        session.step()
    counter = session.assigned_skill(0)
    assert counter.log == ["initialize"] + ["execute", "evaluate", "update"] * 3
    assert counter.initialized


def test_has_been_run_is_reset_after_every_frame(session: Session) -> None:
    session.step()
    assert all(not s.has_been_run for ss in session.skill_sets.values() for s in ss.skills.values())
    assert session.assigned_skill(0).log.count("execute") == 1


def test_second_run_in_a_frame_is_refused_and_reported(session: Session) -> None:
    for _ in range(4):
        session.step()
    parent = session.assigned_skill(1)
    child = session.skill_sets[1].get_skill("child")
    assert parent.first is True and parent.second is False and parent.again is False
    assert child.runs == 4  # once a frame, however often asked
    refused = [e for e in session.events if e.kind is EventKind.RUN_REFUSED]
    assert any(e.skill == "child" and e.robot_id == 1 and "twice" in e.message for e in refused)
    assert any(e.skill == "parent" for e in refused)


def test_nested_skill_is_evaluated_because_it_ran(session: Session) -> None:
    session.step()
    child = session.skill_sets[1].get_skill("child")
    assert child.last_evaluation is True
    never_ran = session.skill_sets[1].get_skill("counter")
    assert never_ran.last_evaluation is None


def test_each_robot_has_its_own_instances(session: Session) -> None:
    a, b = session.skill_sets[0].get_skill("counter"), session.skill_sets[1].get_skill("counter")
    assert a is not b and a.robot_id == 0 and b.robot_id == 1
    assert a.skill_set is session.skill_sets[0] and a.command is session.destinations[0]


def test_a_raising_skill_is_stopped_and_the_rest_goes_on(session: Session) -> None:
    for _ in range(30):
        session.step()
    errors = [e for e in session.events if e.kind is EventKind.SKILL_ERROR]
    assert len(errors) == 1
    assert errors[0].robot_id == 2 and errors[0].skill == "crasher"
    assert "ZeroDivisionError: on purpose" in errors[0].traceback
    assert session.assignments[2].stopped and not session.assignments[0].stopped
    assert session.assigned_skill(0).log.count("execute") == 30  # robot 0 went on
    assert session.assigned_skill(2).last_error is not None


def test_timer_runs_on_vision_time(session: Session) -> None:
    for _ in range(12):
        session.step()
    counter = session.assigned_skill(0)
    # initialized at frame 0 (t = 0), the current frame was taken at t = 11/60 s
    assert counter.timer.elapsed_s() == pytest.approx(11 / 60)


def test_evaluate_false_is_kept_with_frustration_time(session: Session) -> None:
    for _ in range(30):  # evaluate turns False at 0.25 s = frame 15
        session.step()
    counter = session.assigned_skill(0)
    assert counter.last_evaluation is False
    # frustrated since the first frame at or after 0.25 s, counted to the current frame (29)
    assert 0.25 - 1e-9 <= counter.frustrated_since_s <= 0.25 + 1 / 60
    assert counter.frustrated_for_s == pytest.approx(29 / 60 - counter.frustrated_since_s)


def test_reload_swaps_good_params_and_keeps_old_on_bad_file(session: Session) -> None:
    path = session.params.path("counter")
    session.step()
    path.write_text("gain_frac: 2.5\n")
    assert session.reload_params(["counter"]) == []
    session.step()
    path.write_text("gain_frac: 99\n")
    problems = session.reload_params(["counter"])
    assert problems and "out of bounds" in str(problems[0]) and "counter.yaml" in str(problems[0])
    session.step()
    path.unlink()
    assert "file not found" in str(session.reload_params()[0])
    session.step()
    assert session.assigned_skill(0).gains == [1.0, 2.5, 2.5, 2.5]
    assert any(e.kind is EventKind.PARAMS_ERROR for e in session.events)


def test_submitted_changes_run_at_the_next_frame_boundary(session: Session) -> None:
    session.submit(lambda: session.move_ball(1.0, 2.0))
    assert session.sim.ball().x == 0.0
    session.step()
    assert session.sim.ball().x == pytest.approx(1.0, abs=1e-6)


def test_motion_control_respects_speed_and_acceleration(session: Session) -> None:
    limit = session.system.robot
    dt = session.frame_dt_s
    previous = 0.0
    for _ in range(60):
        session.step()
        r = session.sim.robot((Team.OURS, 0))
        speed = math.hypot(r.vx, r.vy)
        assert speed <= limit.max_speed_mps + 0.05
        assert (speed - previous) / dt <= limit.max_acceleration_mps2 * 1.1 + 0.5
        previous = speed
    assert session.sim.robot((Team.OURS, 0)).x > -2.0 + 0.5  # it did drive toward its target


def test_timeout_outcome_names_what_was_not_reached(session: Session) -> None:
    result = session.run_to_end()
    assert result.outcome is Outcome.TIMEOUT
    assert "robot_near_point" in result.reason
    assert result.frames == 60 and result.time_s == pytest.approx(1.0)


SOMETIMES = """
from workbench.api import Skill

class Sometimes(Skill):
    frames = 0

    def execute(self):
        self.frames += 1
        if self.frames % 3 == 0:
            self.skill_set.get_skill("child").run()

    def evaluate(self):
        if self.frames == 4:
            raise KeyError("evaluate on purpose")
        return True
"""

BLIND = """
from workbench.api import Skill

class Blind(Skill):
    def execute(self):
        pass
"""

SEEING = """
from workbench.api import Skill

class Seeing(Skill):
    def execute(self):
        pass

    def ball_in_robot_frame(self):
        ahead = self.system.robot.front_distance_m + self.system.ball.radius_m
        return (ahead, 0.0)  # pretends the ball touches the front
"""

FAST_PATH_PLAY = """
skill: sometimes
timeout_s: 1.0
ball: {position: [0.0, 0.0]}
ours:
  - {id: 0, position: [-2.0, 1.0], heading_deg: 0, skill: sometimes}
  - {id: 1, position: [-2.0, -1.0], heading_deg: 0, skill: counter}
validations:
  - {eventually: ball_speed_below, speed_mps: -1.0}
"""


@pytest.fixture
def fast_path_session(workspace_factory) -> Session:
    ws = workspace_factory(
        {
            "skills/sometimes.py": SOMETIMES,
            "skills/blind.py": BLIND,
            "skills/seeing.py": SEEING,
            "skills/counter.py": COUNTER,
            "skills/child.py": CHILD,
            "params/counter.yaml": "gain_frac: 1.0\n",
            "plays/fast.yaml": FAST_PATH_PLAY,
        }
    )
    play = load_play(ws.play_file("fast"), skill_names=set(ws.skills().classes))
    return Session(ws, play, seed=3)


def test_which_skills_ran_is_named_afresh_whenever_it_changes(fast_path_session: Session) -> None:
    seen = []
    for _ in range(3):
        fast_path_session.step()
        seen.append(fast_path_session.ran_last_frame[0])
    assert seen == [("sometimes",), ("sometimes",), ("sometimes", "child")]
    assert fast_path_session.ran_last_frame[1] == ("counter",)


def test_an_evaluate_that_raises_stops_the_robot_and_is_reported_once(fast_path_session: Session) -> None:
    for _ in range(6):
        fast_path_session.step()
    errors = [e for e in fast_path_session.events if e.kind is EventKind.SKILL_ERROR]
    assert len(errors) == 1 and errors[0].robot_id == 0 and "sometimes.evaluate()" in errors[0].message
    assert "KeyError" in errors[0].traceback
    assert fast_path_session.assignments[0].stopped and not fast_path_session.assignments[1].stopped
    assert fast_path_session.ran_last_frame[0] == ()  # a stopped robot runs nothing


def test_has_ball_asks_a_skill_that_sees_the_ball_its_own_way(fast_path_session: Session) -> None:
    fast_path_session.step()
    skill_set = fast_path_session.skill_sets[0]
    assert not skill_set.get_skill("blind").has_ball()  # the ball is 2 m away
    assert skill_set.get_skill("seeing").has_ball() and skill_set.get_skill("seeing").has_ball(0.0)


def test_get_skill_hands_back_the_skill_typed_as_what_the_caller_relies_on(session: Session) -> None:
    from typing import Protocol, runtime_checkable

    from workbench.api import Skill

    @runtime_checkable
    class Counts(Protocol):  # what a caller of "child" relies on: a count of its runs
        runs: int

    @runtime_checkable
    class Gains(Protocol):
        gains: list

    skill_set = session.skill_sets[1]
    child = skill_set.get_skill("child", Counts)
    assert child is skill_set.get_skill("child") and child.runs == 0
    assert skill_set.get_skill("counter", Skill) is skill_set.get_skill("counter")
    with pytest.raises(TypeError, match=r"skill 'child' is a Child, not a Gains \(it has no gains\)"):
        skill_set.get_skill("child", Gains)
    with pytest.raises(KeyError, match="no skill 'kid'"):
        skill_set.get_skill("kid", Counts)


DRAWER = """
from workbench.api import Skill

class Drawer(Skill):
    def execute(self):
        me = self.me
        self.debug.line(me.x, me.y, 0.0, 0.0, "cyan")
        self.debug.text(me.x, me.y, str(self.frame.frame_number))
"""

DRAWER_PLAY = """
skill: drawer
timeout_s: 1.0
ball: {position: [0.0, 0.0]}
ours:
  - {id: 0, position: [-2.0, 1.0], heading_deg: 0, skill: drawer}
validations:
  - {eventually: ball_speed_below, speed_mps: -1.0}
"""


def test_debug_drawing_is_kept_only_while_every_part_is_on(workspace_factory) -> None:
    ws = workspace_factory({"skills/drawer.py": DRAWER, "plays/d.yaml": DRAWER_PLAY})
    s = Session(ws, load_play(ws.play_file("d"), skill_names=set(ws.skills().classes)), seed=1)
    s.step()
    assert s.frame().debug == {}  # headless: nobody draws its frames, so the drawing is not kept
    s.every_part = True
    for number in (1, 2):  # each frame has its own drawing: the last frame's was cleared
        frame = s.step()
        assert len(frame.debug[0].lines) == 1 and [t[2] for t in frame.debug[0].texts] == [str(number)]
    s.every_part = False
    assert s.frame().debug == {}
    s.step()
    assert s.frame().debug == {}
    s.every_part = True
    s.reset()  # new skill sets draw as the session says
    assert len(s.step().debug[0].lines) == 1
