"""Plays written from recorded frames (workbench/plays/from_frame.py, ``workbench play-from``).

A play saved from a frame starts in that frame's world; with jitter its drawn setups stay in
the ranges written; one saved from a failing recorded trial fails the same way on its seed;
bad input is one message and nothing written. Everything runs the real simulator and real
MCAP files.
"""

from __future__ import annotations

import dataclasses
import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from workbench.cli import main
from workbench.model.world import Team
from workbench.plays.from_frame import (
    Jitter,
    OpponentChoice,
    PlayExistsError,
    PlayFromFrameError,
    play_from_file,
    save_play_from_history,
)
from workbench.plays.play import Behaviour, load_play
from workbench.recording import Recorder, Recording, load_recording, record_trials
from workbench.runtime.runner import Outcome, Session, draw_setup
from workbench.workspace import Workspace

REPO = Path(__file__).resolve().parents[2]


def copy_workspace(root: Path) -> Workspace:
    for sub in ("skills", "params", "plays"):
        shutil.copytree(REPO / sub, root / sub, ignore=shutil.ignore_patterns("__pycache__"))
    return Workspace(root)


@pytest.fixture(scope="module")
def ws(tmp_path_factory: pytest.TempPathFactory) -> Workspace:
    return copy_workspace(tmp_path_factory.mktemp("play_from") / "workspace")


def play_of(ws: Workspace, name: str):
    return load_play(ws.play_file(name), skill_names=set(ws.skills().classes))


def live_history(ws: Workspace, play: str, seed: int, frames: int) -> Recording:
    """What the browser's live timeline holds after ``frames`` frames of a run."""
    session = Session(ws, play_of(ws, play), seed=seed)
    recorder = Recorder().attach(session)
    for _ in range(frames):
        session.step()
    return recorder.take()


def angle_error(a: float, b: float) -> float:
    return abs(math.remainder(a - b, math.tau))


def first_index(history: Recording, pred) -> int:
    for i in range(len(history)):
        if pred(history.frame(i)):
            return i
    raise AssertionError("no frame of the recording has it")


@pytest.fixture(scope="module")
def pass_history(ws: Workspace) -> Recording:
    return live_history(ws, "receive_pass", seed=3, frames=150)  # the pass is under way by then


@pytest.fixture(scope="module")
def chip_history(ws: Workspace) -> Recording:
    return live_history(ws, "chip_kick", seed=2, frames=240)  # the chip is in the air by then


def ball_rolling(f) -> bool:
    return math.hypot(f.ball.vx, f.ball.vy) > 1.0


def ball_flying(f) -> bool:
    return f.ball.z > 0.02


@pytest.mark.parametrize(("case", "pick"), [("pass", ball_rolling), ("chip", ball_flying), ("pass", None)])
def test_play_starts_in_the_frames_world(ws: Workspace, pass_history, chip_history, case: str, pick) -> None:
    history = pass_history if case == "pass" else chip_history
    index = first_index(history, pick) if pick is not None else len(history) - 1
    frame = history.frame(index)
    name = f"from_{case}_{index}"
    path = save_play_from_history(history, index, ws, name=name, opponents=OpponentChoice.RECORDED)
    assert path == ws.plays_dir / f"{name}.yaml"
    meta = history.meta
    session = Session(ws, play_of(ws, name), seed=meta.seed)
    b, f = session.ball, frame.ball
    assert math.hypot(b.x - f.x, b.y - f.y) < 1e-3 and abs(b.z - f.z) < 1e-3
    assert math.dist((b.vx, b.vy, b.vz), (f.vx, f.vy, f.vz)) < 0.01
    if pick is ball_flying:
        assert b.z > 0.02  # the ball starts in the air
    elif pick is ball_rolling:
        assert math.hypot(b.vx, b.vy) > 1.0
    assert len(session.robot_list) == len(frame.robot_list)
    for r in frame.robot_list:
        got = session.robots[(r.team, r.robot_id)]
        assert math.hypot(got.x - r.x, got.y - r.y) < 1e-3, (r, got)
        assert angle_error(got.heading, r.heading) < 1e-3, (r, got)
        assert math.hypot(got.vx - r.vx, got.vy - r.vy) < 0.01, (r, got)
        assert abs(got.omega - r.omega) < 0.01, (r, got)
    # The rest of the play is the run's: skill and args, behaviours, validations, timeout.
    play, original = session.play, play_of(ws, meta.play)
    assert play.skill == original.skill and play.timeout_s == original.timeout_s
    assert [(s.robot_id, s.skill, s.args) for s in play.ours] == [(s.robot_id, s.skill, s.args) for s in original.ours]
    if case == "chip":
        assert [s.behaviour for s in play.theirs] == [s.behaviour for s in original.theirs]  # block, as recorded
    else:  # the passer (kick_to) had kicked by then: it stands, and the file says why
        assert [s.behaviour for s in play.theirs] == [Behaviour.STATIC]
        assert "had kicked by that frame" in path.read_text()
    assert [(v.mode, v.kind, v.args, v.hold_s) for v in play.validations] == \
        [(v.mode, v.kind, v.args, v.hold_s) for v in original.validations]
    # Where it came from, in the file's comments.
    text = path.read_text()
    assert f"frame {frame.frame_number} (t = {frame.time_s:.3f} s)" in text
    assert f"seed {meta.seed}" in text and meta.reproduce in text


def test_skill_args_and_static_opponents(ws: Workspace, chip_history) -> None:
    path = save_play_from_history(chip_history, 10, ws, name="chip_static")
    play = play_of(ws, "chip_static")
    assert play.ours[0].args == {"target": [3.0, 0.0]}  # chip_kick's args from its play
    assert [s.behaviour.value for s in play.theirs] == ["static"]
    assert "Opponents: static" in path.read_text()


def test_a_passer_that_has_not_kicked_keeps_what_is_left_of_its_wait(ws: Workspace, pass_history) -> None:
    frame = pass_history.frame(10)
    save_play_from_history(pass_history, 10, ws, name="pass_early", opponents=OpponentChoice.RECORDED)
    [passer] = play_of(ws, "pass_early").theirs
    [original] = play_of(ws, "receive_pass").theirs
    assert passer.behaviour is Behaviour.KICK_TO
    assert passer.wait_s == pytest.approx(original.wait_s - frame.time_s, abs=1e-6)
    assert passer.kick_speed_mps == original.kick_speed_mps
    drawn = pass_history.meta.opponents[0]["target"]  # the target the run drew from the play's range
    assert (passer.target[0].lo, passer.target[1].lo) == pytest.approx(tuple(drawn), abs=1e-6)


def test_jittered_setups_stay_within_the_ranges(ws: Workspace, pass_history) -> None:
    index = first_index(pass_history, ball_rolling)
    frame = pass_history.frame(index)
    save_play_from_history(pass_history, index, ws, name="pass_jitter", jitter=Jitter(distance_m=0.1, angle_deg=10),
                           opponents=OpponentChoice.RECORDED)
    play = play_of(ws, "pass_jitter")
    ball_dir = math.degrees(math.atan2(frame.ball.vy, frame.ball.vx))
    ball_speed = math.hypot(frame.ball.vx, frame.ball.vy)
    seen_x, seen_heading = [], []
    for seed in range(40):
        setup = draw_setup(play, np.random.default_rng(seed))
        bx, by, bvx, bvy = setup.ball
        assert abs(bx - frame.ball.x) <= 0.1 + 1e-6 and abs(by - frame.ball.y) <= 0.1 + 1e-6
        assert abs(math.hypot(bvx, bvy) - ball_speed) < 1e-3
        assert angle_error(math.atan2(bvy, bvx), math.radians(ball_dir)) <= math.radians(10) + 1e-6
        for team, drawn in ((Team.OURS, setup.ours), (Team.THEIRS, setup.theirs)):
            for r, x, y, h in drawn:
                rec = frame.robot(team, r.robot_id)
                assert abs(x - rec.x) <= 0.1 + 1e-6 and abs(y - rec.y) <= 0.1 + 1e-6
                assert angle_error(h, rec.heading) <= math.radians(10) + 1e-6
                seen_x.append(x - rec.x)
                seen_heading.append(math.degrees(math.remainder(h - rec.heading, math.tau)))
    # The ranges are used, not a point: the draws spread over most of them.
    assert max(seen_x) - min(seen_x) > 0.15 and max(seen_heading) - min(seen_heading) > 15
    # And a session puts the world where its seed drew it.
    session = Session(ws, play, seed=7)
    setup = draw_setup(play, np.random.default_rng(7))
    assert math.hypot(session.ball.x - setup.ball[0], session.ball.y - setup.ball[1]) < 1e-9


def test_a_failing_recorded_trial_fails_the_same_way(ws: Workspace, tmp_path: Path, capsys) -> None:
    # A softer kick (a --set override): on seed 5 the robot chases its own ball out of the field.
    overrides = {"simple_kick": {"kick_speed_mps": 2.0}}
    [(record, written)] = record_trials(ws, play_of(ws, "simple_kick"), trials=1, seed=5, overrides=overrides,
                                        directory=tmp_path / "failures", only_failures=True)
    assert written is not None and record.result.outcome is Outcome.FAILURE
    assert "always robot_in_field" in record.result.reason
    argv = ["play-from", str(written), "--frame", "1", "--name", "soft_kick", "--opponents", "recorded",
            "--workspace", str(ws.root)]
    assert main(argv) == 0
    assert "wrote" in capsys.readouterr().out
    play = play_of(ws, "soft_kick")
    assert play.params == overrides  # the run's overrides go with it
    again = Session(ws, play, seed=record.result.seed).run_to_end()
    assert (again.outcome, again.reason) == (record.result.outcome, record.result.reason)
    assert abs(again.time_s - record.result.time_s) < 0.05  # it starts a frame into the run
    # The same situation with the params files' kick scores: the override is what fails it.
    fixed = Session(ws, dataclasses.replace(play, params={}), seed=record.result.seed).run_to_end()
    assert fixed.outcome is Outcome.SUCCESS


@pytest.mark.parametrize("play", Workspace(REPO).play_names())
def test_every_play_can_be_saved_from_a_frame_and_starts(ws: Workspace, play: str) -> None:
    history = live_history(ws, play, seed=1, frames=45)
    name = f"every_{play}"
    save_play_from_history(history, -1, ws, name=name, jitter=Jitter(distance_m=0.05, angle_deg=5),
                           opponents=OpponentChoice.RECORDED)
    saved = play_of(ws, name)
    original = play_of(ws, play)
    assert (saved.skill, len(saved.ours), len(saved.theirs), len(saved.validations)) == \
        (original.skill, len(original.ours), len(original.theirs), len(original.validations))
    session = Session(ws, saved, seed=3)
    for _ in range(5):
        session.step()


# ----- bad input: one message, nothing written -------------------------------------------------


def plays_listing(ws: Workspace) -> list[str]:
    return sorted(p.name for p in ws.plays_dir.iterdir())  # temporary files included


@pytest.fixture(scope="module")
def recording_file(ws: Workspace, tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("recordings") / "receive_pass.mcap"
    live_history(ws, "receive_pass", seed=1, frames=30).save(path)
    return path


@pytest.mark.parametrize("args, message", [
    (["--frame", "31"], "no frame 31 in the recording (frames 1..30)"),
    (["--frame", "0"], "no frame 0"),
    (["--name", "../evil"], "bad play name '../evil'"),
    (["--name", "a/b"], "bad play name"),
    (["--name", ""], "bad play name"),
    (["--name", ".hidden"], "bad play name"),
    (["--name", "receive_pass"], "receive_pass.yaml already exists"),
    (["--jitter-m", "-1"], "jitter distance (m): got -1"),
    (["--jitter-deg", "nan"], "jitter angle (deg): got nan"),
])
def test_bad_arguments_write_nothing(ws: Workspace, recording_file: Path, capsys, args, message) -> None:
    base = {"--frame": "10", "--name": "fine_name"}
    for flag, value in zip(args[::2], args[1::2], strict=True):
        base[flag] = value
    before = plays_listing(ws)
    argv = ["play-from", str(recording_file), "--workspace", str(ws.root), *[x for kv in base.items() for x in kv]]
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert message in err and "\n" not in err.strip()
    assert plays_listing(ws) == before


def test_existing_play_is_replaced_only_when_asked(ws: Workspace, recording_file: Path) -> None:
    first = play_from_file(recording_file, 5, ws, name="again")
    text = first.read_text()
    with pytest.raises(PlayExistsError) as exc:
        play_from_file(recording_file, 20, ws, name="again")
    assert exc.value.path == first and first.read_text() == text
    play_from_file(recording_file, 20, ws, name="again", overwrite=True)
    assert "frame 20 " in first.read_text() and first.read_text() != text


def test_a_recording_of_another_division(ws: Workspace, tmp_path: Path) -> None:
    other = copy_workspace(tmp_path / "division_a")
    system = other.system_file
    system.write_text(system.read_text().replace("division: B ", "division: A ", 1))
    assert other.system().division == "A"
    path = tmp_path / "a.mcap"
    live_history(other, "simple_kick", seed=0, frames=10).save(path)
    before = plays_listing(ws)
    with pytest.raises(PlayFromFrameError, match="a recording of division A, but here the play would run on "
                                                 "division B"):
        play_from_file(path, 5, ws, name="from_a")
    assert plays_listing(ws) == before
    assert play_from_file(path, 5, other, name="from_a").exists()  # where it came from, it is fine


def test_a_recording_with_skills_the_workspace_lacks(ws: Workspace, recording_file: Path, tmp_path: Path) -> None:
    lacking = copy_workspace(tmp_path / "lacking")
    (lacking.skills_dir / "receive_pass.py").unlink()
    before = plays_listing(lacking)
    with pytest.raises(PlayFromFrameError, match=r"lacks: skills/receive_pass\.py; nothing written"):
        play_from_file(recording_file, 5, lacking, name="from_elsewhere")
    assert plays_listing(lacking) == before


def test_a_recording_without_the_plays_setup(ws: Workspace, recording_file: Path) -> None:
    rec = load_recording(recording_file)
    older = Recording(dataclasses.replace(rec.meta, skill=""), rec._frames, rec.markers(), path=rec.path)
    before = plays_listing(ws)
    with pytest.raises(PlayFromFrameError, match="record it again"):
        save_play_from_history(older, 3, ws, name="older")
    with pytest.raises(PlayFromFrameError, match="out of range"):
        save_play_from_history(rec, len(rec), ws, name="older")
    assert plays_listing(ws) == before


# ----- the browser's Save as play, server side (a real viser server, no page) -------------------


def test_save_play_panel_saves_the_live_frame_or_the_scrubbed_one(ws: Workspace) -> None:
    import socket

    import viser

    from workbench.ui.save_play import SavePlayPanel

    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    server = viser.ViserServer(host="127.0.0.1", port=port, verbose=False)
    try:
        history = live_history(ws, "receive_pass", seed=2, frames=40)
        notes: list[tuple[str, str]] = []
        cursor: list[tuple[Recording | None, int | None]] = [(None, None)]  # live: nothing scrubbed
        live_frame = [history.frame_number(len(history) - 1)]  # the session is at the newest recorded frame
        panel = SavePlayPanel(server, ws, cursor=lambda: cursor[0], take=lambda: history,
                              notify=lambda title, body, **_: notes.append((title, body)),
                              live_frame_number=lambda: live_frame[0])
        panel.name.value = "panel_live"
        panel.opponents.value = "as recorded"
        panel.jitter_deg.value = 5.0
        live = panel.save()
        assert live is not None and notes[-1][0] == "Play saved"
        newest = history.frame(-1)
        assert f"frame {newest.frame_number} (t = " in live.read_text()
        assert "the live run of receive_pass" in live.read_text()
        [passer] = play_of(ws, "panel_live").theirs
        assert passer.behaviour is Behaviour.KICK_TO and passer.heading_deg.hi - passer.heading_deg.lo == 10

        live_frame[0] = 0  # reset since: the field shows the play's start, which no recorded frame is
        panel.name.value = "panel_reset"
        assert panel.save() is None and notes[-1][0] == "Nothing to save"
        assert not (ws.plays_dir / "panel_reset.yaml").exists()

        cursor[0] = (history, 5)  # scrubbing frame 5 (what the field shows then, reset or not)
        panel.name.value = "panel_scrubbed"
        scrubbed = panel.save()
        assert scrubbed is not None and f"frame {history.frame_number(5)} (t = " in scrubbed.read_text()
        # The same name again with no page to ask on: nothing written, and said so.
        text = scrubbed.read_text()
        assert panel.save() is None and notes[-1][0] == "Cannot save the play" and "already exists" in notes[-1][1]
        assert scrubbed.read_text() == text
        panel.name.value = "no/slashes"
        assert panel.save() is None and "bad play name" in notes[-1][1]
    finally:
        server.stop()


def test_a_file_that_cannot_be_written_is_one_message(ws: Workspace, recording_file: Path, tmp_path: Path) -> None:
    odd = copy_workspace(tmp_path / "odd")
    (odd.plays_dir / "mine.yaml").mkdir()  # a folder where the play would go
    with pytest.raises(PlayExistsError):
        play_from_file(recording_file, 5, odd, name="mine")
    with pytest.raises(PlayFromFrameError, match=r"cannot write .*odd/plays/mine\.yaml: .*nothing written"):
        play_from_file(recording_file, 5, odd, name="mine", overwrite=True)
    assert (odd.plays_dir / "mine.yaml").is_dir()
    assert not [p for p in odd.plays_dir.iterdir() if p.name.endswith(".tmp")]  # no temporary file left
