"""The live loop keeps running (issue 17): a pass that raises (a viser thread race, a bug) is
reported and the loop goes on; a loop thread that died is started again by the serve loop's
watchdog; a skill that never returns is stopped by the frame budget, and Pause still works."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from test_ui import PARAMS, PLAY, SKILL, started, wait_for

from workbench.ui.commands import Pause, Start
from workbench.ui.server import Workbench
from workbench.workspace import Workspace


@pytest.fixture
def app(workspace_factory) -> Iterator[Workbench]:
    stuck = SKILL.replace("class Go(Skill):", "class Stuck(Skill):").replace(
        "    def execute(self):",
        "    def execute(self):\n        while self.timer.elapsed_s() > 0.2:\n            pass",
    )
    ws: Workspace = workspace_factory(
        {
            "skills/go.py": SKILL,
            "params/go.yaml": PARAMS,
            "plays/go.yaml": PLAY.format(timeout=30),
            "skills/stuck.py": stuck,
            "params/stuck.yaml": PARAMS,
            "plays/stuck.yaml": PLAY.format(timeout=30).replace("go", "stuck"),
        }
    )
    wb = started(ws)
    yield wb
    wb.stop()


def test_a_pass_that_raises_is_reported_and_the_loop_goes_on(app: Workbench) -> None:
    real = app.scene.update
    failures = iter([RuntimeError("deque mutated during iteration")] * 3)

    def flaky(*args, **kwargs):  # noqa: ANN002, ANN003 - the scene's own signature
        exc = next(failures, None)
        if exc is not None:
            raise exc
        return real(*args, **kwargs)

    app.scene.update = flaky  # type: ignore[method-assign]
    app.command(Start())
    start = app.session.frame_number
    wait_for(lambda: app.session.frame_number > start + 30, "frames after the failing passes")
    assert app._thread.is_alive()
    assert [t for t, _ in app.notes].count("Live loop error") == 1  # said once for the same error
    assert any("deque mutated" in body for _, body in app.notes)


@pytest.mark.filterwarnings("ignore::pytest.PytestUnhandledThreadExceptionWarning")  # the thread's death, on purpose
def test_a_dead_loop_thread_is_started_again(app: Workbench) -> None:
    app.command(Start())
    wait_for(lambda: app.session.frame_number > 5, "the run going")

    def die(*args, **kwargs):  # noqa: ANN002, ANN003
        raise SystemExit("the thread ends")  # not an Exception: the pass's handler lets it through

    real = app._iterate
    app._iterate = die  # type: ignore[method-assign]
    wait_for(lambda: not app._thread.is_alive(), "the loop thread dead")
    app._iterate = real  # type: ignore[method-assign]
    assert app.ensure_loop()  # what `workbench serve` calls twice a second
    frame = app.session.frame_number
    wait_for(lambda: app.session.frame_number > frame + 10, "frames from the new loop thread")
    assert ("Live loop restarted", "its thread had stopped; the run goes on from where it was") in app.notes
    assert not app.ensure_loop()  # alive: nothing to do


def test_a_skill_that_never_returns_is_stopped_and_pause_still_works(app: Workbench) -> None:
    from workbench.ui.commands import SelectPlay

    app.command(SelectPlay("stuck", None))
    wait_for(lambda: app.play_name == "stuck", "the stuck play selected")
    app.session.skill_budget.seconds = 0.3
    app.command(Start())
    wait_for(lambda: app.session.first_error is not None, "the stuck skill stopped by its budget")
    assert "SkillOverrun" in app.session.first_error.exception
    app.command(Pause())
    wait_for(lambda: not app.running, "Pause obeyed")
