"""A skill that raises is reported in full (issue 17): exception, message, traceback, frame and
robot, in the run's result, its JSON and its one-line reason; ``sys.exit()`` in a skill is such
an error too, never the end of the process."""

from __future__ import annotations

import json
import time

import pytest

from workbench.cli import main
from workbench.plays.play import load_play
from workbench.runtime.runner import Outcome, Session

RAISER = """
import sys
from workbench.api import Skill

class Raiser(Skill):
    def execute(self):
        me = self.me
        self.command.set_pose(me.x, me.y, 0.0)
        if self.timer.elapsed_s() > 0.1:
            {what}
"""

PLAY = """
skill: raiser
timeout_s: 2.0
ball: {position: [0.0, 0.0]}
ours:
  - {id: 3, position: [-2.0, 1.0], heading_deg: 0, skill: raiser}
validations:
  - eventually: robot_near_point
    robot: 3
    point: [4.0, 2.5]
    distance_m: 0.01
"""


@pytest.mark.parametrize(
    ("what", "exception"),
    [
        ('raise ZeroDivisionError("on purpose")', "ZeroDivisionError: on purpose"),
        ("sys.exit(3)", "SystemExit: 3"),
    ],
)
def test_the_first_skill_error_is_in_the_result(workspace_factory, what: str, exception: str) -> None:
    ws = workspace_factory({"skills/raiser.py": RAISER.format(what=what), "plays/raise.yaml": PLAY})
    session = Session(ws, load_play(ws.play_file("raise"), skill_names=set(ws.skills().classes)), seed=1)
    result = session.run_to_end()
    assert result.outcome is Outcome.FAILURE
    error = result.error
    assert error is not None
    assert (error.skill, error.robot_id, error.hook, error.exception) == ("raiser", 3, "execute", exception)
    assert error.frame == 7 and error.time_s == round(7 / 60, 6)  # the first frame past 0.1 s
    assert "raiser.py" in error.traceback and exception.split(":")[0] in error.traceback
    assert f"raised {exception} at 0.12 s (frame 7)" in result.reason
    session.reset(2)
    assert session.first_error is None  # a new trial starts clean


def test_run_json_carries_the_error_with_its_traceback(workspace_factory, capsys) -> None:
    ws = workspace_factory({"skills/raiser.py": RAISER.format(what='raise KeyError("gone")'), "plays/raise.yaml": PLAY})
    code = main(["run", "raise", "--json", "--workspace", str(ws.root)])
    data = json.loads(capsys.readouterr().out)
    (trial,) = data["trials_detail"]
    assert code in (0, 1) and trial["outcome"] == "failure"
    assert trial["error"]["exception"] == "KeyError: 'gone'" and trial["error"]["robot_id"] == 3
    assert "Traceback" in trial["error"]["traceback"]
    capsys.readouterr()
    main(["run", "raise", "--workspace", str(ws.root)])
    out = capsys.readouterr().out
    assert "KeyError: 'gone'" in out


def test_a_skill_that_never_returns_is_stopped_and_the_run_goes_on(workspace_factory) -> None:
    ws = workspace_factory({"skills/raiser.py": RAISER.format(what="while True: pass"), "plays/raise.yaml": PLAY})
    session = Session(ws, load_play(ws.play_file("raise"), skill_names=set(ws.skills().classes)), seed=1)
    session.skill_budget.seconds = 0.3  # the default (2 s) made short for the test
    result = session.run_to_end()  # returns: the stuck skill is stopped, not the process
    assert result.outcome is Outcome.FAILURE and result.error is not None
    assert "SkillOverrun: " in result.error.exception and result.error.frame == 7
    assert "budget of CPU time" in result.reason
    # The budget is disarmed between frames: a later run of a fine play is not hit by it.
    session.reset(2)
    session.skill_budget.seconds = 0.3
    for _ in range(3):
        session.step()
    assert session.first_error is None


def _stepped_with_budget(workspace_factory, what: str, seconds: float, frames: int) -> Session:
    ws = workspace_factory({"skills/raiser.py": RAISER.format(what=what), "plays/raise.yaml": PLAY})
    session = Session(ws, load_play(ws.play_file("raise"), skill_names=set(ws.skills().classes)), seed=1)
    session.skill_budget.seconds = seconds
    for _ in range(frames):
        session.step()
    return session


@pytest.mark.skipif(not hasattr(time, "pthread_getcpuclockid"), reason="no thread CPU clock: wall clock")
def test_the_budget_is_cpu_time_so_a_skill_the_machine_keeps_waiting_is_not_stopped(workspace_factory) -> None:
    # Frame 7 waits 0.5 s of wall clock (what a loaded machine does to a frame) using no CPU:
    # past a 0.2 s budget on the wall clock, well within it in CPU time, short of the backstop.
    slow = "import time; time.sleep(0.5) if self.frame.frame_number == 7 else None"
    session = _stepped_with_budget(workspace_factory, slow, 0.2, 10)
    assert session.first_error is None and session.frame_number == 10


def test_a_skill_that_waits_forever_without_working_is_stopped_by_the_wall_clock_backstop(workspace_factory) -> None:
    from workbench.runtime.watchdog import WALL_FACTOR

    waits = "import time\n            while True: time.sleep(0.01)"
    session = _stepped_with_budget(workspace_factory, waits, 0.05, 8)  # backstop: 0.05 s x WALL_FACTOR
    assert WALL_FACTOR * 0.05 < 1.0
    assert session.first_error is not None and "SkillOverrun" in session.first_error.exception
    assert session.first_error.frame == 7


@pytest.mark.parametrize(
    ("source", "says", "line"),
    [
        ("while True:\n    pass\n", "took longer than", (1, 2)),  # the loop's line, where it was stopped
        ("import sys\nsys.exit(4)\n", "SystemExit: 4", 2),
        ("x = 1\ndef oops(:\n", "SyntaxError: invalid syntax", 2),
        ("x = 1\nraise RuntimeError('at import')\n", "RuntimeError: at import", 2),
    ],
)
def test_a_skill_file_that_fails_to_import_is_one_problem_and_does_not_hang(
    workspace_factory, monkeypatch, source: str, says: str, line: int | tuple[int, ...]
) -> None:
    import workbench.workspace as workspace

    monkeypatch.setattr(workspace, "IMPORT_BUDGET_S", 0.5)  # the default (10 s) made short for the test
    ws = workspace_factory({"skills/bad.py": source, "skills/raiser.py": RAISER.format(what="pass")})
    catalog = ws.skills()
    assert "raiser" in catalog.classes and "bad" not in catalog.classes  # the others load
    (problem,) = [p for p in catalog.problems if p.file.endswith("bad.py")]
    assert says in problem.message and problem.line in (line if isinstance(line, tuple) else (line,)), problem
    assert "importlib" not in problem.message
