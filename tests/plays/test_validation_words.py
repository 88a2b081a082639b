"""Validation words: an ``eventually`` is pending until it holds (never "fails" while the run goes
on), not reached when the run ends without it; a failed run names the validation and where it failed."""

from __future__ import annotations

import pytest
from test_play import BASE, STILL

from workbench.plays.play import load_play
from workbench.plays.validation import Standing, failure_words, standing
from workbench.recording import live_frame
from workbench.runtime.runner import Outcome, Session
from workbench.ui.panels import validations_markdown


def session_of(workspace_factory, validations: str, timeout: float = 1.0) -> Session:
    text = BASE.split("validations:")[0].replace("timeout_s: 1.0", f"timeout_s: {timeout}")
    ws = workspace_factory({"skills/still.py": STILL, "plays/p.yaml": text + "validations:\n" + validations})
    return Session(ws, load_play(ws.play_file("p"), skill_names={"still"}), seed=1)


def standings(s: Session) -> list[Standing]:
    return [standing(v, st, frame_number=s.frame_number, ended=s.outcome is not None)
            for v, st in zip(s.play.validations, s.validation_status, strict=True)]


def test_an_eventually_is_pending_while_the_run_goes_on_then_not_reached(workspace_factory) -> None:
    s = session_of(workspace_factory, "  - {eventually: ball_in_goal, goal: theirs}\n"
                                      "  - {eventually: robot_near_point, robot: 0, point: [0, 0], distance_m: 0.05,"
                                      " hold_s: 0.5}\n", timeout=0.3)
    assert standings(s) == [Standing.UNJUDGED, Standing.UNJUDGED]
    s.step()
    assert standings(s) == [Standing.PENDING, Standing.HOLDING]
    table = validations_markdown(s.play.validations, live_frame(s))
    assert "| pending | eventually ball_in_goal" in table and "fails" not in table
    assert "holding (0.0 of 0.5 s)" in table
    s.run_to_end()
    assert s.outcome is Outcome.TIMEOUT
    assert standings(s) == [Standing.NOT_REACHED, Standing.NOT_REACHED]
    assert "**not reached**" in validations_markdown(s.play.validations, live_frame(s))
    assert failure_words(s.play.validations, s.validation_status, s) is None  # a timeout is not a failure


def test_a_failed_run_says_which_validation_and_where(workspace_factory) -> None:
    s = session_of(workspace_factory, "  - {eventually: ball_in_goal, goal: theirs}\n"
                                      "  - {always: robot_near_point, robot: 0, point: [3, 0], distance_m: 0.1}\n")
    s.run_to_end()
    assert s.outcome is Outcome.FAILURE
    assert standings(s) == [Standing.NOT_REACHED, Standing.FAILS]
    words = failure_words(s.play.validations, s.validation_status, s)
    assert words == failure_words(s.play.validations, s.validation_status, live_frame(s))  # a frame says the same
    me = s.robots[next(k for k in s.robots if k[1] == 0 and k[0].value == "ours")]
    assert words is not None and words.startswith("`robot_near_point`")
    assert f"robot 0 at ({me.x:.2f}, {me.y:.2f}) m" in words and f"t = {s.time_s:.2f} s" in words


def test_an_always_within_its_grace_is_lapsed_not_failing(workspace_factory) -> None:
    s = session_of(workspace_factory, "  - {always: robot_near_point, robot: 0, point: [3, 0], distance_m: 0.1,"
                                      " grace_s: 0.5}\n")
    s.step()  # a run with no eventually would succeed in its first frame, but not while a rule is lapsed
    assert s.outcome is None and standings(s) == [Standing.LAPSED]
    assert "| lapsed (0.0 of 0.5 s grace) | always robot_near_point" in validations_markdown(s.play.validations,
                                                                                           live_frame(s))
    assert failure_words(s.play.validations, s.validation_status, s) is None
    s.run_to_end()
    assert s.outcome is Outcome.FAILURE and standings(s) == [Standing.FAILS]
    assert failure_words(s.play.validations, s.validation_status, s).startswith("`robot_near_point`")


def test_validations_judge_the_frame_the_step_returns_holding_only_what_they_read(workspace_factory) -> None:
    from workbench.model.world import BallState, Team
    from workbench.runtime.frame import Frame, SkillAnswers

    s = session_of(workspace_factory, "  - {eventually: ball_in_goal, goal: theirs}\n"
                                      "  - {always: skill_finished, robot: 0}\n")
    frame = s.step()
    assert frame is not None and frame.frame_number == s.frame_number and frame.time_s == s.time_s
    assert frame.robot_list == () and frame.possession is None  # nothing of the play reads them
    assert frame.skills == {} and frame.destinations == {}  # nor the panel's parts, headless
    assert frame.answers[0].finished == ((0.0, s.assigned_skill(0).is_finished(0.0)),)
    assert frame.validation_status == s.validation_status and frame.outcome is s.outcome
    with pytest.raises(AttributeError):
        frame.goal = Team.THEIRS  # a value: not to be changed
    whole = s.frame()  # every part, as a recorder or the browser asks
    assert len(whole.robot_list) == 1 and 0 in whole.skills and 0 in whole.destinations
    # A kind judges any Frame, built by hand as well as by a Session.
    ball = BallState(4.6, 0.0, 0.0, 0.0)
    judged = Frame(0, 1, 1.0, ball, frame.vision, system=s.system, goal=Team.THEIRS,
                   answers={0: SkillAnswers(finished=((0.0, True),))})
    assert [v.holds(judged) for v in s.play.validations] == [True, True]
    assert [v.holds(judged._replace(goal=None, answers={})) for v in s.play.validations] == [False, False]
