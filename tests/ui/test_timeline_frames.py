"""The timeline's one frame numbering, changes stamped where they were made, and panels that show
the scrubbed frame only: a real Workbench (viser server and live loop), no browser."""

from __future__ import annotations

import re
from collections.abc import Iterator

import pytest
from test_ui import PARAMS, PLAY, SKILL, started, wait_for

from workbench.recording import MarkerKind
from workbench.ui.commands import Pause, Reset, SetSpeed, Start, Step
from workbench.ui.server import Workbench
from workbench.workspace import Workspace


@pytest.fixture
def app(workspace_factory) -> Iterator[Workbench]:
    """A Workbench on play 'go', which here never ends (its point is never reached)."""
    never = PLAY.format(timeout=600).replace("point: [-1.5, 0.0]", "point: [-3.0, 2.5]").replace("0.1\n", "0.01\n")
    ws: Workspace = workspace_factory({"skills/go.py": SKILL, "params/go.yaml": PARAMS, "plays/go.yaml": never})
    wb = started(ws)
    yield wb
    wb.stop()


def status_frame(app: Workbench) -> int:
    m = re.search(r"frame (\d+)", app.controls.status.content)
    assert m, app.controls.status.content
    return int(m.group(1))


def run_frames(app: Workbench, n: int) -> None:
    app.command(SetSpeed(5.0))
    app.command(Start())
    wait_for(lambda: app.session.frame_number >= n, f"{n} frames")
    app.command(Pause())
    wait_for(lambda: not app.running, "paused")


def test_the_slider_reads_the_status_lines_frame_number_live_and_scrubbing(app: Workbench) -> None:
    run_frames(app, 40)
    n = app.session.frame_number
    wait_for(lambda: app.timeline.slider.value == n and status_frame(app) == n, "live: slider = status frame")
    assert app.timeline.slider.max == n and app.timeline.slider.min == n - len(app.recorder) + 1
    app.timeline._go(lambda h, i: 10)
    wait_for(lambda: "timeline" in app.controls.status.content, "scrubbing")
    h, i = app.timeline.cursor()
    wait_for(lambda: status_frame(app) == h.frame_number(10), "the status line names the scrubbed frame")
    wait_for(lambda: app.timeline.slider.value == status_frame(app), "the slider reads the same number")
    assert f"frame {status_frame(app)}" in app.timeline.status.content
    # The user moves the slider to a frame number: that frame is shown.
    target = h.frame_number(25)
    app.timeline._go(lambda h, i: app.timeline._index_of(h, target))
    wait_for(lambda: status_frame(app) == target and app.timeline.slider.value == target, "moved by frame number")


def test_panels_show_the_scrubbed_frame_only(app: Workbench) -> None:
    run_frames(app, 20)
    reload_at = app.session.time_s
    app.submit(lambda s: s.reload_params(["go"]))  # an event at this frame
    wait_for(lambda: "params reloaded" in app.state.events_md.content, "the live event list")
    run_frames(app, 40)
    h = app.recorder.take()
    early = h.index_of_time(reload_at / 2)
    app.timeline._go(lambda hh, i: early)
    wait_for(lambda: "Events up to frame" in app.state.events_md.content, "the recorded events")
    assert "params reloaded" not in app.state.events_md.content  # it happened later than the frame shown
    assert f"Events up to frame {h.frame_number(early)}" in app.state.events_md.content
    assert "pending" in app.controls.validations.content  # that frame's standing
    app.timeline._go(lambda hh, i: len(hh) - 1)
    wait_for(lambda: "params reloaded" in app.state.events_md.content, "the event at its frame, once there")
    app.command(Step())  # back to live
    wait_for(lambda: app.state.events_md.content.startswith("**Recent events**"), "the live list again")


def test_a_change_made_while_paused_is_stamped_at_that_frame_not_the_next_run(app: Workbench) -> None:
    run_frames(app, 30)
    paused_at = app.session.frame_number
    wait_for(lambda: len(app.recorder) == paused_at, "recorded up to the pause")
    app.params._edit("go", {"speed_mps": 2.0}, None)
    wait_for(lambda: app.session.params_in_use()["go"]["speed_mps"] == 2.0, "the edit in use")
    marks = app.recorder.take().markers(MarkerKind.PARAM_CHANGE)
    assert [(m.frame_number, m.label) for m in marks] == [(paused_at, "go.speed_mps: 1.0 -> 2.0 (while paused)")]
    app.command(Reset())
    wait_for(lambda: app.session.frame_number == 0, "a new run")
    run_frames(app, 5)
    assert app.recorder.take().markers(MarkerKind.PARAM_CHANGE) == []  # nothing at the new run's start
    assert app.recorder.previous is not None
    assert [m.frame_number for m in app.recorder.previous.markers(MarkerKind.PARAM_CHANGE)] == [paused_at]
