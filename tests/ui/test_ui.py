"""The browser workbench's server side, headless: a real viser server and live loop, no browser.

Params edits, disk edits, bad files, conflicts and run commands, checked on the Session the
loop runs. Waits are on conditions, with a bound.
"""

from __future__ import annotations

import dataclasses
import re
import socket
import time
import typing
from collections.abc import Callable, Iterator

import numpy as np
import pytest
import viser

from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.recording import live_frame
from workbench.runtime.runner import Session
from workbench.runtime.vision import VisionPreset
from workbench.ui.commands import Command, NewSeed, Pause, SelectPlay, SetSpeed, SetVision, Start, Step
from workbench.ui.panels import skill_state_markdown
from workbench.ui.scene import ID_HEIGHT_FRAC, FieldScene, digit_segments
from workbench.ui.server import Workbench, port_is_free, serve
from workbench.workspace import Workspace

BOUND_S = 5.0

SKILL = '''
import enum
from dataclasses import dataclass
from workbench.api import Skill, param

@dataclass(frozen=True)
class GoParams:
    speed_mps: float = param(doc="drive speed", min=0.1, max=3.0, step=0.1)
    laps_count: int = param(doc="laps before it is finished", min=1, max=10)

class State(enum.Enum):
    DRIVING = "driving"

class Go(Skill):
    """Drives toward +x."""
    Params = GoParams

    def initialize(self):
        self.state = State.DRIVING

    def execute(self):
        me = self.me
        self.command.set_pose(me.x + 1.0, me.y, 0.0)
        self.command.max_speed_mps = self.params.speed_mps
        self.debug.circle(me.x, me.y, 0.2, "green")

    def exposed_values(self):
        return {"speed_in_use_mps": self.params.speed_mps}
'''
PARAMS = """\
# go: drive. Comments stay.
speed_mps: 1.0   # how fast
laps_count: 2    # how many
"""
PLAY = """\
skill: go
timeout_s: {timeout}
ball:
  position: [1.0, 1.0]
ours:
  - id: 0
    position: [-2.0, 0.0]
    heading_deg: 0
    skill: go
validations:
  - eventually: robot_near_point
    robot: 0
    point: [-1.5, 0.0]
    distance_m: 0.1
"""


def wait_for(pred: Callable[[], object], what: str, bound_s: float = BOUND_S) -> object:
    deadline = time.monotonic() + bound_s
    while not (value := pred()):
        if time.monotonic() > deadline:
            raise AssertionError(f"not within {bound_s} s: {what}")
        time.sleep(0.005)  # polling interval of a bounded wait
    return value


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def ws(workspace_factory) -> Workspace:
    return workspace_factory(
        {
            "skills/go.py": SKILL,
            "params/go.yaml": PARAMS,
            "plays/go.yaml": PLAY.format(timeout=30),
            "plays/go_short.yaml": PLAY.format(timeout=0.5),
        }
    )


def started(ws: Workspace) -> Workbench:
    """A live Workbench on ``ws`` (play ``go``) whose notifications are kept in ``wb.notes``."""
    wb = Workbench(ws, port=free_port(), play="go").start()
    notes: list[tuple[str, str]] = []
    wb.notify = lambda title, body, **_: notes.append((title, body))  # type: ignore[method-assign]
    wb.notes = notes  # type: ignore[attr-defined]
    return wb


@pytest.fixture
def app(ws: Workspace) -> Iterator[Workbench]:
    wb = started(ws)
    yield wb
    wb.stop()


def speed_in_use(app: Workbench) -> float:
    return app.session.params_in_use()["go"]["speed_mps"]


def test_port_taken_is_a_clear_error(ws: Workspace, capsys: pytest.CaptureFixture[str]) -> None:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        assert not port_is_free("127.0.0.1", port)
        assert serve(ws, port=port, play="go") == 2
    err = capsys.readouterr().err
    assert f"127.0.0.1:{port}" in err and "in use" in err and len(err.strip().splitlines()) == 1


def test_browser_edit_saves_with_comments_and_applies(app: Workbench, ws: Workspace) -> None:
    path = ws.params_dir / "go.yaml"
    app.params._edit("go", {"speed_mps": 2.5}, None)
    assert path.read_text() == PARAMS.replace("speed_mps: 1.0 ", "speed_mps: 2.5 ")
    wait_for(lambda: speed_in_use(app) == 2.5, "the edit in use")
    app.params._edit("go", {"laps_count": 3.0}, None)  # a slider sends floats: saved as an int
    assert "laps_count: 3 " in path.read_text()
    app.params._undo_last(None)
    assert "laps_count: 2 " in path.read_text()
    app.params._reset_to_file("go", None)
    assert path.read_text() == PARAMS
    wait_for(lambda: speed_in_use(app) == 1.0, "back to the file's values")


def test_disk_edit_reloads_within_a_frame_of_the_event(app: Workbench, ws: Workspace) -> None:
    path = ws.params_dir / "go.yaml"
    app.command(Start())
    wait_for(lambda: app.session.frame_number > 2, "running")
    t0 = time.perf_counter()
    path.write_text(PARAMS.replace("speed_mps: 1.0", "speed_mps: 1.7"))
    wait_for(lambda: speed_in_use(app) == 1.7, "the disk value in use")
    latency_s = time.perf_counter() - t0
    # Watcher debounce (8 ms) + at most one frame (17 ms) + slack for a busy machine.
    assert latency_s < 0.5, latency_s
    wait_for(lambda: app.params.skills["go"].widgets["speed_mps"].value == 1.7, "the panel shows it")
    # The notification follows the panel's update on the loop thread: wait for it too.
    wait_for(lambda: any("speed_mps = 1.700" in body for _, body in app.notes), "the reload notified")


def test_bad_file_keeps_old_values_and_the_loop_running(app: Workbench, ws: Workspace) -> None:
    path = ws.params_dir / "go.yaml"
    app.command(Start())
    wait_for(lambda: app.session.frame_number > 2, "running")
    path.write_text(PARAMS.replace("speed_mps: 1.0", "speed_mps: 9.0"))
    st = app.params.skills["go"]
    wait_for(lambda: st.errors, "the error noticed")
    assert st.errors[0].key == "speed_mps"
    assert any("go.yaml has errors" in t and "speed_mps" in b for t, b in app.notes)
    frame = app.session.frame_number
    wait_for(lambda: app.session.frame_number > frame + 5, "frames advance")
    assert speed_in_use(app) == 1.0
    path.unlink()  # deleted: an error too, old values kept
    wait_for(lambda: any("file not found" in p.message for p in st.errors), "the deletion noticed", 3.0)
    assert speed_in_use(app) == 1.0
    path.write_text(PARAMS)
    wait_for(lambda: not st.errors, "fixed")


def test_browser_edit_never_silently_overwrites_a_disk_change(app: Workbench, ws: Workspace) -> None:
    path = ws.params_dir / "go.yaml"
    st = app.params.skills["go"]
    broken = PARAMS.replace("laps_count: 2", "laps_count: [2")  # an editor's half-done change
    path.write_text(broken)
    wait_for(lambda: st.errors, "the error noticed")
    app.params._edit("go", {"speed_mps": 2.0}, None)  # no browser tab to ask: nothing written
    assert path.read_text() == broken
    app.params._edit("go", {"speed_mps": 2.0}, None, force=True)  # the dialog's "Overwrite"
    assert path.read_text() == PARAMS.replace("speed_mps: 1.0 ", "speed_mps: 2.0 ")
    wait_for(lambda: not st.errors and speed_in_use(app) == 2.0, "the overwrite in use")


def test_run_commands_outcome_and_tally(app: Workbench) -> None:
    app.command(SelectPlay("go_short"))
    wait_for(lambda: app.session.play.name == "go_short", "the play switched")
    app.command(SetSpeed(float("inf")))
    app.command(Start())
    wait_for(lambda: "TIMEOUT at" in app.controls.outcome.content, "the run ended, its outcome shown")
    assert app.controls.tallies["go_short"].runs == 1 and not app.running
    app.command(Start())  # after an end: a new run with the same seed
    wait_for(lambda: app.controls.tallies["go_short"].runs == 2, "the second run ended")
    app.command(NewSeed())
    wait_for(lambda: app.session.seed == 1 and app.session.frame_number == 0, "a new seed")
    app.command(Step())
    wait_for(lambda: app.session.frame_number == 1, "one step")
    app.command(SetVision(VisionPreset.REALISTIC))
    wait_for(lambda: app.session.vision_preset.value == "realistic" and app.session.frame_number == 0, "realistic")


def test_commands_are_frozen_values_each_run_by_its_own_handler(app: Workbench) -> None:
    kinds = typing.get_args(Command)
    assert set(kinds) == set(app._handlers)  # a new command without a handler fails here, not in the loop
    assert all(dataclasses.is_dataclass(k) and k.__dataclass_params__.frozen for k in kinds)  # type: ignore[attr-defined]
    with pytest.raises(TypeError, match="not a workbench command"):
        app.command("start")  # type: ignore[arg-type]
    with pytest.raises(dataclasses.FrozenInstanceError):
        SetSpeed(2.0).factor = 3.0  # type: ignore[misc]


def test_state_table(app: Workbench) -> None:
    app.command(Step())
    wait_for(lambda: app.session.frame_number == 1, "one step")
    md = skill_state_markdown(live_frame(app.session))
    assert "**Robot 0**" in md and "| | go |" in md
    for row in ("initialized", "has_been_run", "timer s", "is_valid", "evaluate", "frustrated for s",
                "is_finished", "state", "speed_in_use_mps"):
        assert f"| {row} |" in md
    assert "| has_been_run | ✓ |" in md and "| state | DRIVING |" in md


def test_bad_file_at_start_then_fixed(ws: Workspace) -> None:
    path = ws.params_dir / "go.yaml"
    path.write_text(PARAMS.replace("laps_count: 2", "laps_count: many"))
    wb = Workbench(ws, port=free_port(), play="go").start()
    try:
        assert wb.session is None
        assert wb.params.skills["go"].errors[0].key == "laps_count"
        path.write_text(PARAMS)  # fixed in the editor: the play can start now
        wait_for(lambda: wb.session is not None, "the session built once the file is good")
        wait_for(lambda: not wb.params.skills["go"].errors, "the panel shows it fixed")
    finally:
        wb.stop()


def test_unassigned_skill_with_a_bad_file(workspace_factory) -> None:
    other = SKILL.replace("GoParams", "OtherParams").replace("class Go(", "class Other(")
    ws = workspace_factory(
        {
            "skills/go.py": SKILL,
            "skills/other.py": other,
            "params/go.yaml": PARAMS,
            "params/other.yaml": PARAMS.replace("speed_mps: 1.0", "speed_mps: 99"),
            "plays/go.yaml": PLAY.format(timeout=30),
        }
    )
    wb = Workbench(ws, port=free_port(), play="go").start()
    try:
        assert wb.session is not None  # only the assigned skill's file must load
        st = wb.params.skills["other"]
        assert st.errors and st.errors[0].key == "speed_mps"
        wb.params._edit("other", {"speed_mps": 2.0}, None, force=True)  # "Overwrite" in the dialog
        text = (ws.params_dir / "other.yaml").read_text()
        # The disk text with the edit: its comments and other lines kept.
        assert text.splitlines()[0] == "# go: drive. Comments stay."
        assert re.fullmatch(r"speed_mps: 2\.0 +# how fast", text.splitlines()[1])
        assert text.splitlines()[2:] == PARAMS.splitlines()[2:]
        wait_for(lambda: not st.errors, "the fixed file loaded")
    finally:
        wb.stop()


def _timer(md: str) -> float:
    m = re.search(r"\| timer s \| ([0-9.]+) \|", md)
    assert m, md
    return float(m.group(1))


def test_timeline_scrub_save_run_from_here_and_replay(app: Workbench, ws: Workspace) -> None:
    from workbench.recording import load_recording
    from workbench.ui.server import ReplayServer

    app.command(SetSpeed(4.0))
    app.command(Start())
    wait_for(lambda: app.session.frame_number > 60 or app.session.outcome is not None, "the run goes on")
    app.command(Pause())
    wait_for(lambda: not app.running, "paused")
    live_timer = _timer(skill_state_markdown(live_frame(app.session)))
    # Scrub back: the skill panel shows the recorded frame, with an earlier timer.
    app.timeline._go(lambda h, i: 3)
    wait_for(lambda: app.timeline.index == 3 and "timer s" in app.state._last, "scrubbed to frame 3")
    wait_for(lambda: _timer(app.state._last) < live_timer - 0.1, "an earlier timer value in the panel")
    app.timeline._go(lambda h, i: i + 1)  # frame ▶
    wait_for(lambda: app.timeline.index == 4, "one frame on")

    # Save recording: a file under recordings/ that loads with the frames kept.
    app._save_recording(app.timeline.history, None)
    saved = sorted((ws.root / "recordings").glob("go-seed0-*.mcap"))
    assert saved and app.notes[-1][0] == "Recording saved"
    rec = load_recording(saved[-1])
    assert len(rec) == len(app.timeline.history)

    # Run from here: a new live session starting where frame 21 was.
    frame = app.timeline.history.frame(4)
    old = app.session
    app._run_from_here(app.timeline.history, 4)
    wait_for(lambda: app.session is not old and not app.timeline.scrubbing, "a new session from the frame")
    me = app.session.robots[next(iter(frame.robots))]
    was = next(iter(frame.robots.values()))
    assert abs(me.x - was.x) < 1e-6 and abs(me.y - was.y) < 1e-6 and app.session.frame_number == 0
    app.command(Step())
    wait_for(lambda: app.session.frame_number == 1, "the new run steps")
    assert app.recorder.session is app.session  # and is recorded

    # Open recording (the upload button): a bad file is a notification only; a good one is scrubbed.
    session = app.session
    assert app.timeline.open_upload("bad.mcap", b"junk", app._open_recording) is None
    assert app.notes[-1][0] == "Cannot open the recording" and "bad.mcap" in app.notes[-1][1]
    assert app.session is session and not app.timeline.scrubbing
    opened = app.timeline.open_upload("saved.mcap", saved[-1].read_bytes(), app._open_recording)
    assert opened is not None and app.notes[-1][0] == "Recording opened"
    wait_for(lambda: app.timeline.history is opened and app.timeline.index == 0 and "timer s" in app.state._last,
             "the opened file in the timeline")
    app.timeline.leave()

    # serve_replay's server: the saved file in the same timeline view.
    replay = ReplayServer(rec, port=free_port(), workspace=ws).start()
    try:
        wait_for(lambda: "timer s" in replay.state._last, "the replay shows the first frame's skills")
        first = _timer(replay.state._last)
        replay.timeline._go(lambda h, i: len(h) - 1)
        wait_for(lambda: "timer s" in replay.state._last and _timer(replay.state._last) > first, "scrubbed on")
        replay.timeline.show(rec, 0)
        replay.timeline.speed.value = "3x"
        replay.timeline.toggle_play()  # Play replay
        wait_for(lambda: replay.timeline.index >= min(10, len(rec) - 1), "the replay plays")
        replay.timeline.toggle_play()  # Stop replay
        assert not replay.timeline.playing
        # Open recording (the upload button): a bad file is a notification and nothing else.
        notes: list[tuple] = []
        replay.timeline._notify = lambda *a, **k: notes.append(a)
        replay.timeline.open_upload("bad.mcap", b"not a recording", replay._open)
        assert notes and notes[-1][0] == "Cannot open the recording" and "bad.mcap" in notes[-1][1]
        assert replay.recording is rec and replay.timeline.history is rec
        opened = replay.timeline.open_upload("again.mcap", saved[-1].read_bytes(), replay._open)
        assert opened is not None and replay.recording is opened and len(opened) == len(rec)
        wait_for(lambda: replay.timeline.history is opened and replay.timeline.index == 0, "the opened file shown")
    finally:
        replay.stop()


def test_plot_shows_the_recorded_values_before_the_scrubbed_frame(app: Workbench) -> None:
    app.command(SetSpeed(4.0))
    app.command(Start())
    wait_for(lambda: app.session.frame_number > 60 or app.session.outcome is not None, "the run goes on")
    app.command(Pause())
    wait_for(lambda: not app.running, "paused")
    timer = next(k for k in app.plot.known if k.endswith(" timer s"))
    app.plot.pickers[0].value = timer
    app.timeline._go(lambda h, i: 30)
    wait_for(lambda: app.timeline.history is not None, "scrubbing")
    h = app.timeline.history
    wait_for(lambda: app.plot._shown is not None and app.plot._shown[:2] == (id(h), h.frame_number(30)),
             "the plot follows the timeline")
    t, ys = app.plot.plot.data[0], app.plot.plot.data[1]
    assert t[-1] == pytest.approx(h.time_s(30)) and len(t) == 31  # the window before frame 30, from the history
    assert ys[-1] == pytest.approx(h.frame(30).skills[next(iter(h.frame(30).skills))][0].timer_s)
    app.timeline.leave()  # live again: the live history's newest frame
    wait_for(lambda: app.plot._shown is not None and app.plot._shown[0] == id(app.recorder), "back to the live history")


def test_browser_edit_is_one_param_change_marker(app: Workbench) -> None:
    from workbench.recording import MarkerKind
    from workbench.ui.timeline import marker_strip

    app.command(Step())
    wait_for(lambda: app.session.frame_number == 1, "one step")
    app.params._edit("go", {"speed_mps": 2.5}, None)
    wait_for(lambda: speed_in_use(app) == 2.5, "the edit in use")
    app.command(Step())
    wait_for(lambda: app.session.frame_number == 2, "a second step")
    app.command(Pause())
    wait_for(lambda: app.timeline.history is None and len(app.recorder) == 2, "recorded")
    h = app.recorder.take()
    marks = h.markers(MarkerKind.PARAM_CHANGE)
    # Made while paused at frame 1: stamped there (where it was made), not at the next frame.
    assert [m.label for m in marks] == ["go.speed_mps: 1.0 -> 2.5 (while paused)"]
    assert [h.frame_number(m.index) for m in marks] == [1]
    assert [c.frame_number for c in h.param_changes()] == [2]  # in force from the next frame
    # The strip under the timeline's slider places it along the recording, in its kind's colour.
    strip = marker_strip(h, marks)
    assert strip.count('data-kind="param_change"') == 1 and "left:0.00%" in strip and "param change" in strip
    app.timeline._go(lambda h, i: 0)
    wait_for(lambda: 'data-kind="param_change"' in app.timeline.strip.content, "the strip under the slider")


def test_tune_tab_runs_reports_and_applies_only_an_improvement(app: Workbench, ws: Workspace) -> None:
    tune = app.tune
    # The play's skills' bounded params are offered, none ticked: starting says to tick one.
    assert list(tune.picks) == ["go.speed_mps", "go.laps_count"]
    assert tune.start()
    wait_for(lambda: not tune.running, "the empty pick is refused", bound_s=30)
    assert app.notes[-1][0] == "Cannot tune" and "tick at least one param" in app.notes[-1][1]
    assert tune.apply_best() == [] and app.notes[-1][0] == "Nothing to apply"

    app.command(SelectPlay("go"))
    wait_for(lambda: app.session.play.name == "go", "the tuned play")
    tune.picks["go.speed_mps"].value = True
    tune.budget.value = 3
    tune.trials.value = 1
    assert tune.start()
    assert not tune.start()  # one tune at a time
    wait_for(lambda: not tune.running, "the tune ends", bound_s=120)
    result = tune.result
    assert result is not None and len(result.candidates) == 3
    assert len(tune.scores) == 3 and tune.progress.value == 100.0
    assert "3/3" in tune.status.content
    # The score explained with its numbers, the plot's axis fitted to the scores seen.
    assert re.search(r"best\*\*: \d+/1 succeeded .*→ score", tune.status.content), tune.status.content
    lo, hi = tune.plot.scales["y"]["range"]
    span = max(tune.scores) - min(tune.scores)
    assert lo <= min(tune.scores) and max(tune.scores) <= hi <= max(tune.scores) + max(0.1 * span, 0.02) + 1e-9
    path = ws.params_dir / "go.yaml"
    before = path.read_text()
    written = tune.apply_best()
    if result.improved:
        assert written == [path] and f"speed_mps: {result.best.values['go.speed_mps']}" in path.read_text()
        assert "# go: drive. Comments stay." in path.read_text()
    else:
        assert written == [] and path.read_text() == before


PLAY_WITH_OPPONENTS = """\
skill: go
timeout_s: 30
ball:
  position: [1.0, 1.0]
ours:
  - {id: 3, position: [-2.0, 0.5], heading_deg: 30, skill: go}
  - {id: 10, position: [-2.0, -0.5], heading_deg: 0, skill: go}
theirs:
  - {id: 0, position: [2.0, 0.0], heading_deg: 180, behaviour: goalie}
validations:
  - {eventually: robot_near_point, robot: 3, point: [-1.5, 0.0], distance_m: 0.1}
"""


class _NoDrag:
    def move_ball(self, *args: object) -> None:
        pass

    def move_robot(self, *args: object) -> None:
        pass


def test_scene_draws_robots_ids_destinations_and_debug(workspace_factory) -> None:
    ws = workspace_factory({"skills/go.py": SKILL, "params/go.yaml": PARAMS, "plays/duel.yaml": PLAY_WITH_OPPONENTS})
    session = Session(ws, load_play(ws.play_file("duel"), skill_names=set(ws.skills().classes)), seed=0)
    session.every_part = True  # drawn, as the browser's session is (its Recorder turns it on)
    server = viser.ViserServer(port=free_port(), verbose=False)
    try:
        scene = FieldScene(server, session.system, _NoDrag())
        scene.attach(session.system, session.robot_list, session.play.validations)
        height = session.system.robot.height_m

        def check() -> None:
            order = [(Team.OURS, 3), (Team.OURS, 10), (Team.THEIRS, 0)]
            true = np.array([(r.x, r.y, r.heading) for r in (session.robots[k] for k in order)])
            ours = scene._teams[Team.OURS].body.batched_positions
            theirs = scene._teams[Team.THEIRS].body.batched_positions
            np.testing.assert_allclose(np.vstack([ours, theirs])[:, :2], true[:, :2], atol=1e-4)
            wxyz = scene._teams[Team.OURS].body.batched_wxyzs
            np.testing.assert_allclose(2 * np.arctan2(wxyz[:, 3], wxyz[:, 0]), true[:2, 2], atol=1e-3)
            arrows = scene.arrows.batched_positions
            np.testing.assert_allclose(arrows[:, :2], true[:, :2], atol=1e-4)
            np.testing.assert_allclose(arrows[:, 2], height + 0.002, atol=1e-6)
            # Each robot's id ("3", "10", "0") in seven-segment digits on its top, upright.
            size = session.system.robot.radius_m * ID_HEIGHT_FRAC
            want = np.concatenate([digit_segments(str(i), size) + true[n, :2] for n, (_, i) in enumerate(order)])
            np.testing.assert_allclose(scene.ids.points[..., :2], want, atol=1e-4)
            np.testing.assert_allclose(scene.ids.points[..., 2], height + 0.004, atol=1e-6)
            # Destinations: a ghost on each target, a path from the robot to it.
            dests = [session.destinations[3], session.destinations[10]]
            ghosts = scene.dest_ghosts.batched_positions
            np.testing.assert_allclose(ghosts[:, :2], [(d.x, d.y) for d in dests], atol=1e-4)
            paths = scene.dest_lines.points
            np.testing.assert_allclose(paths[:, 0, :2], true[:2, :2], atol=1e-4)
            np.testing.assert_allclose(paths[:, 1, :2], [(d.x, d.y) for d in dests], atol=1e-4)
            # The skill draws a circle around each of our robots.
            circles = scene.debug_circles.points
            assert scene.debug_circles.visible and circles.shape == (2 * 32, 2, 3)
            centre = circles[:32, :, :2].reshape(-1, 2).mean(axis=0)
            np.testing.assert_allclose(centre, true[0, :2], atol=0.05)  # where it saw the robot, a frame ago

        for _ in range(5):
            session.step()
        frame = live_frame(session)
        scene.update(frame)
        check()
        # The planned paths: each from where its robot was seen (the frame's vision) on to its target.
        want_legs = []
        for rid in (3, 10):
            points = [(frame.vision.ours[rid].x, frame.vision.ours[rid].y), *frame.paths[rid]]
            want_legs += [(a[0], a[1], b[0], b[1]) for a, b in zip(points, points[1:], strict=False)]
        legs = scene.planned_paths.points
        assert scene.planned_paths.visible and len(legs) == len(want_legs) >= 2
        np.testing.assert_allclose(legs[:, :, :2].reshape(-1, 4), want_legs, atol=1e-4)
        # The ball's ring moves with the ball (its child) and stays on the carpet.
        assert scene.ball_ring.name.startswith(scene.ball.name + "/")
        ring_at = np.asarray(scene.ball.position) + np.asarray(scene.ball_ring.position)
        np.testing.assert_allclose(ring_at, (frame.ball.x, frame.ball.y, 0.01), atol=1e-6)
        session.move_robot((Team.OURS, 10), 1.0, -1.0, 0.5)  # moved between frames: everything follows
        scene.update(live_frame(session))
        assert scene._poses[(Team.OURS, 10)] == pytest.approx((1.0, -1.0, 0.5))
        for _ in range(3):
            session.step()
        scene.update(live_frame(session))
        check()
    finally:
        server.stop()


def test_every_panel_refreshes_while_running(workspace_factory) -> None:
    """The loop spreads a panel refresh over frames: the status, the state table and the plot all follow."""
    never = PLAY.format(timeout=30).replace("point: [-1.5, 0.0]", "point: [-1.5, 2.5]")  # never succeeds
    ws = workspace_factory({"skills/go.py": SKILL, "params/go.yaml": PARAMS, "plays/go.yaml": never})
    app = Workbench(ws, port=free_port(), play="go").start()
    try:
        app.plot.pickers[0].value = "ball speed m/s"
        app.command(Start())
        wait_for(lambda: app.session.frame_number > 30, "running")
        wait_for(lambda: "**running**" in app.controls.status.content, "the status")
        wait_for(lambda: "Robot 0" in app.state.table.content, "the state table")
        wait_for(lambda: len(app.plot.plot.data[0]) > 10, "the plot's samples")

        def shown(pattern: str, text: Callable[[], str]) -> float:
            m = re.search(pattern, text())
            return float(m.group(1)) if m else -1.0

        frame, timer = app.session.frame_number, app.session.assignments[0].skill.timer.elapsed_s()
        wait_for(lambda: shown(r"frame (\d+)", lambda: app.controls.status.content) > frame, "a later status")
        wait_for(lambda: shown(r"\| timer s \| ([\d.]+)", lambda: app.state.table.content) > timer, "a later table")
        wait_for(lambda: app.plot.plot.data[0][-1] > frame * app.session.frame_dt_s, "later samples in the plot")
        assert app.running and app.session.outcome is None
        # A series picked later shows the samples kept before it was picked, too.
        app.plot.pickers[1].value = "r0 distance to ball m"
        wait_for(lambda: len(app.plot.plot.data) == 4 and np.isfinite(app.plot.plot.data[2]).sum() > 30,
                 "the new series' history")
    finally:
        app.stop()


PLAY_FOUR = """\
skill: go
timeout_s: 30
ball:
  position: [1.0, 1.0]
ours:
  - {id: 1, position: [-2.0, 1.0], heading_deg: 0, skill: go}
  - {id: 2, position: [-2.0, 0.0], heading_deg: 0, skill: go}
  - {id: 5, position: [-2.0, -1.0], heading_deg: 0, skill: go}
  - {id: 7, position: [-2.0, -2.0], heading_deg: 0, skill: go}
validations:
  - {eventually: robot_near_point, robot: 1, point: [-1.5, 2.5], distance_m: 0.1}
"""


def _timers(md: str) -> list[float]:
    return [float(t) for t in re.findall(r"\| timer s \| ([0-9.]+) \|", md)]


def test_plot_draws_the_recorded_values_from_the_fields_it_reads(workspace_factory) -> None:
    """The plot reads only the fields it draws of each frame: every sample is the value the whole
    frame gives, and a window holds at most MAX_POINTS samples on its grid (plus the newest)."""
    from workbench.recording import Recorder
    from workbench.ui.panels import PlotPanel, frame_row

    ws = workspace_factory({"skills/go.py": SKILL, "params/go.yaml": PARAMS, "plays/duel.yaml": PLAY_WITH_OPPONENTS})
    session = Session(ws, load_play(ws.play_file("duel"), skill_names=set(ws.skills().classes)), seed=0)
    recorder = Recorder().attach(session)
    for _ in range(700):  # more than the 10 s window
        session.step()
    server = viser.ViserServer(port=free_port(), verbose=False)
    try:
        plot = PlotPanel(server)
        plot.show(recorder, len(recorder) - 1)
        names = [next(k for k in plot.known if k.endswith(" timer s")), "r3 distance to ball m"]
        for picker, name in zip(plot.pickers, names, strict=False):
            picker.value = name
        for _ in range(7):  # new frames on each refresh, as the live loop shows them
            for _ in range(6):
                session.step()
            plot.show(recorder, len(recorder) - 1)
        t, *ys = (np.asarray(a) for a in plot.plot.data[:3])
        assert PlotPanel.MAX_POINTS // 2 < len(t) <= PlotPanel.MAX_POINTS + 1
        for k, time_s in enumerate(t):
            f = recorder.frame(recorder.index_of_time(float(time_s)))
            assert f.time_s == pytest.approx(time_s)
            whole = frame_row(f.ball, f.robot_list, f.skills)
            assert [y[k] for y in ys] == pytest.approx([whole[n] for n in names])
    finally:
        server.stop()


def test_state_panel_shows_the_frame_it_is_given(workspace_factory) -> None:
    """The Skills panel draws a frame value: the live one reads as the Session's skills now, a
    recorded one as they were, and a new session's frame shows its robots only."""
    from workbench.recording import Recorder
    from workbench.ui.panels import StatePanel

    ws = workspace_factory({"skills/go.py": SKILL, "params/go.yaml": PARAMS, "plays/four.yaml": PLAY_FOUR})
    session = Session(ws, load_play(ws.play_file("four"), skill_names=set(ws.skills().classes)), seed=0)
    recorder = Recorder().attach(session)
    server = viser.ViserServer(port=free_port(), verbose=False)
    try:
        panel = StatePanel(server)
        for _ in range(3):
            session.step()
        panel.update(live_frame(session))
        first = _timers(panel.table.content)
        assert len(first) == 4 and [f"**Robot {i}**" in panel.table.content for i in (1, 2, 5, 7)] == [True] * 4
        assert panel.table.content == skill_state_markdown(recorder.frame(-1))  # live and recorded read alike
        assert first == pytest.approx([a.skill.timer.elapsed_s() for a in session.assignments.values()], abs=1e-3)
        for _ in range(3):
            session.step()
        panel.update(live_frame(session))
        later = _timers(panel.table.content)
        assert all(b > a for a, b in zip(first, later, strict=True))
        panel.update(recorder.frame(0))  # a recorded frame: the timers as they were then
        assert _timers(panel.table.content) == pytest.approx(_timers(skill_state_markdown(recorder.frame(0))))
        assert _timers(panel.table.content)[0] < later[0]
        other_play = PLAY_FOUR.replace("  - {id: 5, position: [-2.0, -1.0], heading_deg: 0, skill: go}\n", "")
        (ws.root / "plays" / "three.yaml").write_text(other_play)
        other = Session(ws, load_play(ws.play_file("three"), skill_names=set(ws.skills().classes)), seed=1)
        other.step()
        panel.update(live_frame(other))
        assert "**Robot 5**" not in panel.table.content and "**Robot 7**" in panel.table.content
    finally:
        server.stop()


@pytest.mark.parametrize("speed", [1.0, 0.25])
def test_panels_refresh_at_any_speed(workspace_factory, speed: float) -> None:
    """Fewer frames than panel parts in a refresh period (slow speeds): every part still refreshes."""
    never = PLAY.format(timeout=30).replace("point: [-1.5, 0.0]", "point: [-1.5, 2.5]")  # never succeeds
    ws = workspace_factory({"skills/go.py": SKILL, "params/go.yaml": PARAMS, "plays/go.yaml": never})
    app = Workbench(ws, port=free_port(), play="go").start()
    try:
        app.plot.pickers[0].value = "r0 go timer s"
        app.command(SetSpeed(speed))
        app.command(Start())
        wait_for(lambda: app.session.frame_number > 5, "running")
        for _ in range(3):  # three refreshes, each later than the frame it follows
            frame = app.session.frame_number
            timer = app.session.assignments[0].skill.timer.elapsed_s()
            wait_for(lambda timer=timer: (t := _timers(app.state.table.content)) and t[0] > timer, "a later table")
            wait_for(lambda frame=frame: app.plot.plot.data[0][-1] > frame * app.session.frame_dt_s, "later samples")
        assert app.running and app.session.outcome is None
    finally:
        app.stop()


def test_collect_between_frames_takes_the_young_generations() -> None:
    """The loop collects the generations the collector would pick, before it would; a full collection stays its own."""
    import gc

    from workbench.ui.server import collect_between_frames

    started: list[int] = []

    def seen(phase: str, info: dict) -> None:
        if phase == "start":
            started.append(info["generation"])

    before = gc.get_threshold()
    gc.callbacks.append(seen)
    junk: list[list[int]] = []
    try:
        gc.set_threshold(10_000, 10, 10)  # the collector does not start on its own during the test
        gc.collect()
        started.clear()
        collect_between_frames()
        assert started == []  # under half the threshold: nothing to do
        junk += [[] for _ in range(6_000)]
        collect_between_frames()
        assert started == [0] and gc.get_count()[0] < 100
        for _ in range(11):  # the middle generation's count past its threshold
            gc.collect(0)
        started.clear()
        junk += [[] for _ in range(6_000)]
        collect_between_frames()
        assert started == [1]
        for _ in range(11):  # and the oldest one's too: that collection is the collector's to decide
            gc.collect(1)
        for _ in range(11):
            gc.collect(0)
        started.clear()
        junk += [[] for _ in range(6_000)]
        collect_between_frames()
        assert started == []
    finally:
        gc.callbacks.remove(seen)
        gc.set_threshold(*before)
        junk.clear()


@pytest.mark.parametrize("value", ["../../outside/secret", "/etc/passwd", "go_missing", "go/../go"])
def test_play_value_from_the_page_must_be_an_offered_play(app: Workbench, ws: Workspace, value: str) -> None:
    """A Play value that is not one of the offered plays (sent over a real websocket, as any page
    could) loads nothing: the same play stays, nothing outside the workspace is read or sent."""
    import msgspec
    import viser
    from websockets.sync.client import connect

    outside = ws.root.parent / "outside"
    outside.mkdir(exist_ok=True)
    (outside / "secret.yaml").write_text("skill: SECRET-CONTENT\n")
    before = app.session
    update = {"type": "GuiUpdateMessage", "uuid": app.controls.play._impl.uuid, "updates": {"value": value}}
    with connect(f"ws://127.0.0.1:{app.port}", origin=f"http://127.0.0.1:{app.port}",  # type: ignore[arg-type]
                 subprotocols=[f"viser-v{viser.__version__}"], open_timeout=5) as page:  # type: ignore[list-item]
        page.recv(timeout=5)  # the scene arrives
        # viser counts a page as connected from its first camera report, as the browser sends it
        camera = {"type": "ViewerCameraMessage", "wxyz": [1.0, 0.0, 0.0, 0.0], "position": [0.0, 0.0, 5.0],
                  "fov": 1.0, "near": 0.01, "far": 100.0, "image_height": 600, "image_width": 800,
                  "look_at": [0.0, 0.0, 0.0], "up_direction": [0.0, 0.0, 1.0]}
        page.send(msgspec.msgpack.encode(camera))
        wait_for(lambda: app.server.get_clients(), "the page counted as connected")
        page.send(msgspec.msgpack.encode(update))
        wait_for(lambda: app.notes, "the refusal")
        wait_for(lambda: app.controls.play.value == "go", "the dropdown back on the running play")
    assert app.notes == [("Cannot start the play", f"{value!r} is not one of the plays offered")]
    assert app.session is before and app.play_name == "go"
    with pytest.raises(FileNotFoundError, match="no play"):
        ws.play_file(value)
