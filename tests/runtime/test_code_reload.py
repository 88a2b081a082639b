"""Live code reload (issue 14), with the real watcher on real files and the real Session.

A probe skill drives toward ``TARGET_X`` (a module constant): an edit of that constant changes
what the robot's Destination says in the very next frame. Every wait is on a condition, with a
bound; nothing checks wall-clock time.
"""

from __future__ import annotations

import os
import re
import socket
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np
import pytest

from workbench.cli import build_parser, check_workspace, main
from workbench.config.watcher import FileChange, Watcher
from workbench.plays.play import load_play
from workbench.recording import MarkerKind, Recorder
from workbench.runtime.code_reload import CodeChange, CodeReloader, apply_code_change
from workbench.runtime.runner import Session
from workbench.runtime.skill import EventKind
from workbench.templates import write_new_skill
from workbench.workspace import Workspace, code_version

BOUND_S = 5.0

PROBE = '''"""Code probe: drives toward x = TARGET_X at its speed; counts its runs since initialize."""

from __future__ import annotations

from dataclasses import dataclass

from workbench.api import Skill, param

TARGET_X = 1.0


@dataclass(frozen=True)
class ZzCodeParams:
    speed_mps: float = param(doc="drive speed", min=0.1, max=3.0, step=0.1)


class ZzCode(Skill):
    """Drives to (TARGET_X, 0)."""

    Params = ZzCodeParams

    def initialize(self) -> None:
        self.runs = 0

    def execute(self) -> None:
        self.runs += 1
        self.command.set_pose(TARGET_X, 0.0, 0.0)
        self.command.max_speed_mps = self.params.speed_mps

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {"target_x": TARGET_X, "runs": self.runs}
'''
PROBE_PARAMS = "# the code probe\nspeed_mps: 1.2   # how fast\n"
OTHER = '''"""Another skill the play does not assign."""

from workbench.api import Skill


class ZzOther(Skill):
    """Holds still."""

    def execute(self) -> None:
        self.command.hold(self.me.x, self.me.y, self.me.heading)
'''
PLAY = """\
skill: zz_code
timeout_s: 600
ball:
  position: [0.0, 2.0]
ours:
  - id: 0
    position: [-2.0, 0.0]
    heading_deg: 0
    skill: zz_code
  - id: 1
    position: [-2.0, -1.0]
    heading_deg: 0
    skill: zz_other
validations:
  - eventually: ball_near_point
    point: [4.0, 2.5]
    distance_m: 0.01
"""


class Live:
    """The server's wiring of live code without the server: the real watcher reports a skill
    file; the reloader loads it on the watcher's thread; the change is submitted to the Session
    and applied at its next frame boundary (the test's thread steps the Session)."""

    def __init__(self, ws: Workspace, session: Session) -> None:
        self.ws, self.session = ws, session
        self.reloader = CodeReloader(ws)
        self.changes: list[CodeChange] = []
        self.applied: list[list] = []
        self._cond = threading.Condition()
        self._seen = 0  # changes[:_seen] were waited for already
        self.watcher = Watcher({"skills": ws.skills_dir, "params": ws.params_dir}, self._on_change,
                               suffixes={"skills": ".py"})

    def _on_change(self, change: FileChange) -> None:
        if change.kind == "skills":
            paths = [change.path]
        elif change.name in self.reloader.held:  # new code waiting for its params file
            paths = [self.ws.skills_dir / f"{change.name}.py"]
        else:
            return
        prepared = self.reloader.prepare(paths)
        if prepared.empty:
            return
        self.session.submit(lambda: self.applied.append(apply_code_change(self.session, prepared)))
        with self._cond:
            self.changes.append(prepared)
            self._cond.notify_all()

    def wait(self, pred: Callable[[CodeChange], bool], what: str) -> CodeChange:
        """The first change submitted since the last one waited for that satisfies ``pred`` (bounded)."""
        start = self._seen
        deadline = time.monotonic() + BOUND_S
        with self._cond:
            while True:
                for i, c in enumerate(self.changes[start:], start):
                    if pred(c):
                        self._seen = i + 1
                        return c
                left = deadline - time.monotonic()
                if left <= 0:
                    raise AssertionError(f"not within {BOUND_S} s: {what}; changes: {self.changes[start:]}")
                self._cond.wait(left)


@pytest.fixture
def root(workspace_factory) -> Path:
    ws = workspace_factory({
        "skills/zz_code.py": PROBE,
        "params/zz_code.yaml": PROBE_PARAMS,
        "skills/zz_other.py": OTHER,
        "skills/zz_spare.py": OTHER.replace("ZzOther", "ZzSpare"),
        "plays/zz_code.yaml": PLAY,
    })
    return ws.root


@pytest.fixture
def live(root: Path) -> Iterator[Live]:
    ws = Workspace(root)
    play = load_play(ws.play_file("zz_code"), skill_names=set(ws.skills().classes))
    session = Session(ws, play, seed=1)
    live = Live(ws, session)
    with live.watcher:
        yield live


def atomic_save(path: Path, text: str) -> None:
    """An editor's atomic save: a temporary file beside it, then ``os.replace``."""
    tmp = path.with_name(f".{path.name}.tmp-save")
    tmp.write_text(text)
    os.replace(tmp, path)


def in_place_save(path: Path, text: str) -> None:
    with open(path, "w") as fh:
        fh.write(text)


def vim_save(path: Path, text: str) -> None:
    """Vim's default: a swap file beside it, its write probe (``4913``), the file moved away to a
    backup, a new one written, the backup removed."""
    swap, probe, backup = path.with_name(f".{path.name}.swp"), path.with_name("4913"), path.with_name(path.name + "~")
    swap.write_text("vim swap")
    probe.write_text("")
    probe.unlink()
    os.replace(path, backup)
    with open(path, "w") as fh:
        fh.write(text)
    backup.unlink()
    swap.unlink()


def probe_file(live: Live) -> Path:
    return live.ws.skills_dir / "zz_code.py"


def step(session: Session, frames: int = 1) -> None:
    for _ in range(frames):
        session.step()


@pytest.mark.parametrize("save", [atomic_save, in_place_save, vim_save])
def test_edit_is_in_use_at_the_next_frame_boundary(live: Live, save: Callable[[Path, str], None]) -> None:
    s = live.session
    step(s, 30)
    old = s.assignments[0].skill
    assert s.destinations[0].x == 1.0 and old.runs == 30
    old_version = code_version(type(old))
    assert old_version is not None

    save(probe_file(live), PROBE.replace("TARGET_X = 1.0", "TARGET_X = -1.5"))
    live.wait(lambda c: "zz_code" in c.loaded, "the new code prepared and submitted")
    frame = s.frame_number
    step(s)  # the next frame boundary: the change is applied before this frame's skills run

    new = s.assignments[0].skill
    assert s.destinations[0].x == -1.5  # the new code drove this frame
    assert new is not old and new.runs == 1  # fresh state: initialized on its first run
    assert s.skill_sets[0].skills["zz_code"] is new
    assert s.skill_sets[1].skills["zz_code"] is not old  # every SkillSet got an instance of the new class
    assert type(s.skill_sets[1].skills["zz_code"]) is type(new)
    assert new.params.speed_mps == 1.2  # params kept
    assert s.frame_number == frame + 1 and s.outcome is None  # the run went on from the current world
    version = code_version(type(new))
    assert version is not None and version.sha256 != old_version.sha256
    assert any(e.kind is EventKind.CODE_RELOADED and "zz_code" in e.message for e in s.events)
    assert live.applied[-1] == []


BROKEN = {
    # kind: (the probe's source broken that way, the line reported, the error's words)
    "syntax error": (PROBE.replace("    def execute(self) -> None:", "    def execute(self) -> None"),
                     PROBE.splitlines().index("    def execute(self) -> None:") + 1, "SyntaxError"),
    "import error": (PROBE.replace("from workbench.api import Skill, param",
                                   "from workbench.api import Skill, param, no_such_helper"),
                     PROBE.splitlines().index("from workbench.api import Skill, param") + 1, "ImportError"),
    "exception at import": (PROBE.replace("TARGET_X = 1.0", "TARGET_X = 1.0 / 0"),
                            PROBE.splitlines().index("TARGET_X = 1.0") + 1, "ZeroDivisionError"),
    "no Skill subclass": (PROBE.replace("class ZzCode(Skill):", "class ZzCode:"), 1, "no Skill subclass"),
    "params no longer fit": (PROBE.replace("speed_mps", "top_speed_mps"), 2, "unknown key"),
}


@pytest.mark.parametrize("kind", list(BROKEN))
def test_broken_file_keeps_old_code_and_is_reported(live: Live, kind: str) -> None:
    s = live.session
    step(s, 10)
    old = s.assignments[0].skill
    broken, line, words = BROKEN[kind]
    atomic_save(probe_file(live), broken.replace("TARGET_X = 1.0", "TARGET_X = -3.0", 1)
                if kind != "exception at import" else broken)
    change = live.wait(lambda c: bool(c.problems), f"the {kind} reported")
    step(s, 20)

    assert s.assignments[0].skill is old and old.runs == 30  # the previous code, its state, kept running
    assert s.destinations[0].x == 1.0 and s.outcome is None
    assert not change.loaded
    problem = change.problems[0]
    expected_file = "params/zz_code.yaml" if kind == "params no longer fit" else "skills/zz_code.py"
    assert problem.file.endswith(expected_file) and problem.line == line, problem
    assert words in str(problem)
    assert any(e.kind is EventKind.CODE_ERROR and words in e.message for e in s.events)
    # `workbench check` (a fresh load of the folder) reports the same file and line.
    report = check_workspace(Workspace(live.ws.root))
    assert any(expected_file in r and f":{line}:" in r and words in r for r in report), report

    # The next good save replaces it.
    atomic_save(probe_file(live), PROBE.replace("TARGET_X = 1.0", "TARGET_X = -2.0"))
    live.wait(lambda c: "zz_code" in c.loaded and not c.problems, "the fixed file loaded")
    step(s)
    assert s.destinations[0].x == -2.0
    assert not live.reloader.workspace.skills().problems


def test_broken_code_at_runtime_is_fixed_by_a_save(live: Live) -> None:
    s = live.session
    atomic_save(probe_file(live), PROBE.replace("        self.runs += 1\n", "        self.runs += 1 / 0\n"))
    live.wait(lambda c: "zz_code" in c.loaded, "the raising code loaded")
    step(s, 3)
    assert s.assignments[0].stopped and s.outcome is None  # its robot stopped by the error, the run goes on
    assert s.first_error is not None and "ZeroDivisionError" in s.first_error.exception
    atomic_save(probe_file(live), PROBE)
    live.wait(lambda c: "zz_code" in c.loaded, "the fixed code loaded")
    step(s)
    assert not s.assignments[0].stopped and s.destinations[0].x == 1.0


def test_new_skill_appears_and_removed_one_goes(live: Live) -> None:
    s = live.session
    step(s, 5)
    write_new_skill(live.ws, "zz_fresh")  # the skill file first, then its params and play (as the CLI does)
    live.wait(lambda c: "zz_fresh" in c.loaded, "the new skill loaded")
    step(s)
    assert "zz_fresh" in s.catalog.classes and "zz_fresh" in live.ws.skills().classes
    assert all("zz_fresh" in ss.skills for ss in s.skill_sets.values())
    assert s.skill_sets[0].get_skill("zz_fresh").params is not None
    play = load_play(live.ws.play_file("zz_fresh"), skill_names=set(live.ws.skills().classes))
    Session(live.ws, play, seed=0, catalog=s.catalog).run_to_end(max_frames=5)  # its play starts

    (live.ws.skills_dir / "zz_spare.py").unlink()
    live.wait(lambda c: "zz_spare" in c.removed, "the removed skill")
    step(s)
    assert "zz_spare" not in s.catalog.classes and all("zz_spare" not in ss.skills for ss in s.skill_sets.values())
    assert s.outcome is None

    # The assigned skill's file removed: the play says so, and its loaded code keeps running.
    old = s.assignments[0].skill
    probe_file(live).unlink()
    live.wait(lambda c: "zz_code" in c.removed, "the assigned skill removed")
    step(s)
    assert s.assignments[0].skill is old and s.outcome is None
    assert any("assigns zz_code to robot 0" in str(p) for p in live.applied[-1])
    with pytest.raises(Exception, match="zz_code"):
        load_play(live.ws.play_file("zz_code"), skill_names=set(live.ws.skills().classes))


def test_helper_module_edit_reloads_the_skills_that_import_it(live: Live) -> None:
    s = live.session
    helper = live.ws.skills_dir / "_targets.py"
    helper.write_text("TARGET_X = 0.5\n")
    live.wait(lambda c: helper in c.files, "the new helper seen (every skill loaded again)")
    atomic_save(probe_file(live), PROBE.replace("TARGET_X = 1.0", "from ._targets import TARGET_X"))
    live.wait(lambda c: "zz_code" in c.loaded, "the skill importing a helper")
    step(s)
    assert s.destinations[0].x == 0.5
    atomic_save(helper, "TARGET_X = 0.75\n")
    live.wait(lambda c: "zz_code" in c.loaded, "the helper's change reloads the skill")
    step(s)
    assert s.destinations[0].x == 0.75
    atomic_save(helper, "TARGET_X = = 2.0\n")  # broken: the skill that imports it says which file and line
    change = live.wait(lambda c: bool(c.problems), "the broken helper reported")
    step(s)
    assert s.destinations[0].x == 0.75
    problem = change.problems[0]
    assert problem.file.endswith("skills/zz_code.py")
    assert problem.line == PROBE.splitlines().index("TARGET_X = 1.0") + 1  # the line of the import
    assert f"SyntaxError in {helper} line 1" in problem.message


def test_same_second_same_size_edit_is_not_missed(live: Live) -> None:
    """A .pyc cache keyed on mtime (seconds) and size would keep the old code: the source is read."""
    s = live.session
    path = probe_file(live)
    stat = path.stat()
    for value in ("2.0", "3.0"):
        in_place_save(path, PROBE.replace("TARGET_X = 1.0", f"TARGET_X = {value}"))
        os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns))  # the same mtime as before, the same size
        live.wait(lambda c: "zz_code" in c.loaded, f"TARGET_X = {value} loaded")
        step(s)
        assert s.destinations[0].x == float(value)


def test_recorder_marks_the_code_reload(live: Live) -> None:
    s = live.session
    recorder = Recorder(max_duration_s=10).attach(s)
    step(s, 5)
    atomic_save(probe_file(live), PROBE.replace("TARGET_X = 1.0", "TARGET_X = 0.25"))
    live.wait(lambda c: "zz_code" in c.loaded, "the new code")
    step(s, 5)
    marks = recorder.markers(MarkerKind.CODE_RELOAD)
    assert len(marks) == 1 and marks[0].frame_number == 6 and "zz_code" in marks[0].label
    # The recording follows the new skill object: its fresh state is what the frames show.
    assert recorder.frame(len(recorder) - 1).skill(0, "zz_code").exposed["runs"] == 5


def test_run_watch_reruns_on_every_save(root: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from workbench.trials.watch import watch_run

    saves = iter([
        lambda: atomic_save(root / "params" / "zz_code.yaml", PROBE_PARAMS.replace("1.2", "1.4")),
        lambda: atomic_save(root / "skills" / "zz_code.py", PROBE.replace("TARGET_X = 1.0", "TARGET_X = 1.0 +")),
        lambda: atomic_save(root / "skills" / "zz_code.py", PROBE),
    ])

    def after_each_round() -> bool:
        nxt = next(saves, None)
        if nxt is None:
            return False
        nxt()
        return True

    args = build_parser().parse_args(["run", "zz_code", "--watch", "--trials", "2", "--workers", "1",
                                      "--workspace", str(root)])
    code = watch_run(args, after_round=after_each_round)
    out = capsys.readouterr().out
    assert code == 0
    rounds = re.findall(r"zz_code: \d+/2 succeeded", out)
    assert len(rounds) == 3, out  # the first run, the params save, the fixed skill (not the broken save)
    assert "skills/zz_code.py:" in out and "SyntaxError" in out  # the broken save: its file and line
    assert out.count("(last ") >= 2  # the new rate beside the last


def test_check_reports_a_broken_skill_with_file_and_line(root: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (root / "skills" / "zz_code.py").write_text(BROKEN["syntax error"][0])
    assert main(["check", "--workspace", str(root)]) == 1
    out = capsys.readouterr().out
    assert f"skills/zz_code.py:{BROKEN['syntax error'][1]}: failed to import: SyntaxError" in out


# ----- the server: panels and page state (a real viser server, no browser) ----------------


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def wait_for(pred: Callable[[], object], what: str) -> object:
    deadline = time.monotonic() + BOUND_S
    while not (value := pred()):
        if time.monotonic() > deadline:
            raise AssertionError(f"not within {BOUND_S} s: {what}")
        time.sleep(0.02)  # polling interval of a bounded wait
    return value


def test_server_swaps_code_and_shows_it(root: Path) -> None:
    from workbench.ui.commands import Start
    from workbench.ui.server import Workbench

    app = Workbench(Workspace(root), port=free_port(), play="zz_code").start()
    try:
        notes: list[str] = []
        app.notify = lambda title, body, **kw: notes.append(f"{title}: {body}")  # type: ignore[method-assign]
        app.command(Start())
        wait_for(lambda: app.session.frame_number > 5, "running")
        old = code_version(type(app.session.assignments[0].skill))
        assert old is not None
        wait_for(lambda: old.short in app.state.table.content, "the Skills tab shows the code version")

        atomic_save(root / "skills" / "zz_code.py", PROBE.replace("TARGET_X = 1.0", "TARGET_X = -0.5"))
        wait_for(lambda: app.session.destinations[0].x == -0.5, "the new code runs")
        new = code_version(type(app.session.assignments[0].skill))
        assert new is not None and new.sha256 != old.sha256
        wait_for(lambda: new.short in app.state.table.content, "the Skills tab shows the new version")
        wait_for(lambda: any("Reloaded skills/zz_code.py" in n and "state starts fresh" in n for n in notes),
                 "the page says so")
        wait_for(lambda: app.recorder.markers(MarkerKind.CODE_RELOAD), "a timeline marker")
        wait_for(lambda: app.plot.plot is not None and bool(np.asarray(app.plot.plot.data[-1]).any()), "a plot marker")

        atomic_save(root / "skills" / "zz_code.py", BROKEN["exception at import"][0])
        wait_for(lambda: "ZeroDivisionError" in app.state.code_md.content, "the page shows the error")
        assert f"line {BROKEN['exception at import'][1]}" in app.state.code_md.content
        assert app.state.code_md.visible and app.session.destinations[0].x == -0.5

        write_new_skill(app.ws, "zz_new")  # `workbench new-skill` while the server runs
        wait_for(lambda: "zz_new" in app.params.skills, "the new skill's folder in the Params tab")
        wait_for(lambda: "zz_new" in app.controls.play.options, "its play in the Play dropdown")
        assert all("zz_new" in ss.skills for ss in app.session.skill_sets.values())
        (root / "skills" / "zz_new.py").unlink()
        (root / "plays" / "zz_new.yaml").unlink()
        wait_for(lambda: "zz_new" not in app.params.skills, "the removed skill's folder gone")
        wait_for(lambda: "zz_new" not in app.controls.play.options, "its play gone from the dropdown")
        assert app.session.outcome is None
    finally:
        app.stop()
