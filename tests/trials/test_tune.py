"""Tuning: bad input exits 2 before any work; candidates are the same whatever runs them;
resume from storage; --apply writes only the tuned values and keeps the comments."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import threading
from pathlib import Path

import pytest

from workbench.plays.play import Play, load_play
from workbench.templates import write_new_skill
from workbench.trials.batch import TrialPool, check_batch, run_batch, summarize
from workbench.trials.tune import Candidate, Sampler, TuneError, Tuner, TuneResult, parse_tuned_params, score_of
from workbench.workspace import Workspace

REPO = Path(__file__).resolve().parents[2]
PARAMS = "move_to_ball.approach_speed_mps,move_to_ball.clearance_m"


def workbench(*args: str, cwd: Path = REPO) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    return subprocess.run(
        [sys.executable, "-m", "workbench.cli", *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=300
    )


def probe_workspace(root: Path) -> Workspace:
    """The repo's content plus a skill ``probe`` with a bool param and an unbounded float."""
    ws = Workspace(root)
    write_new_skill(ws, "probe")
    skill = root / "skills" / "probe.py"
    extra = '    careful: bool = param(doc="slow down near the ball")\n    slack_s: float = param(doc="unbounded")\n'
    anchor = "    patience_s: float = param("
    skill.write_text(skill.read_text().replace(anchor, extra + anchor, 1))
    params = root / "params" / "probe.yaml"
    params.write_text(params.read_text() + "careful: false\nslack_s: 0.5\n")
    return Workspace(root)


def the_play(ws: Workspace, name: str = "move_to_ball") -> Play:
    return load_play(ws.play_file(name), skill_names=set(ws.skills().classes))


def tuner(ws: Workspace, **kw) -> Tuner:
    options = {"budget": 3, "trials": 3, "seed": 1, **kw}
    return Tuner(ws, the_play(ws), parse_tuned_params(ws, [PARAMS]), **options)


def outcome(result: TuneResult) -> list[tuple[dict, dict, float]]:
    return [(c.values, c.stats, c.score) for c in result.candidates]


# ----- bad input ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("args", "expect"),
    [
        (("--params", PARAMS, "--budget", "0"), "--budget: got 0, expected an integer from 1"),
        (("--params", PARAMS, "--trials", "0"), "--trials: got 0, expected an integer from 1"),
        (("--params", "move_to_ball.nope"), "has no param 'nope'"),
        (("--params", "nosuch.x_m"), "no skill 'nosuch'"),
        (("--params", "move_to_ball.clearance_m,move_to_ball.clearance_m"), "twice"),
        ((), "give the params to tune"),
        (("--params", PARAMS, "--set", "move_to_ball.clearance_m=0.1"), "both tuned"),
        (("--params", PARAMS, "--storage", "not a url"), "bad --storage"),
        (("--params", PARAMS, "--cluster", "tcp://127.0.0.1:1"), "cannot reach the Dask scheduler"),
        (("--params", PARAMS, "--cluster", "nonsense"), "expected tcp://HOST:PORT"),
    ],
)
def test_bad_tune_input_exits_2_with_one_line(args: tuple[str, ...], expect: str, tmp_path: Path) -> None:
    out = workbench("tune", "move_to_ball", "--report", str(tmp_path / "r.html"), *args)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and expect in lines[0], out.stderr
    assert out.stdout == "" and not (tmp_path / "r.html").exists()


@pytest.mark.parametrize(
    ("param", "expect"), [("probe.careful", "not numeric"), ("probe.slack_s", "declares no min and max")]
)
def test_params_that_cannot_be_searched_exit_2(copied_repo_workspace: Path, param: str, expect: str) -> None:
    probe_workspace(copied_repo_workspace)
    out = workbench("tune", "probe", "--workspace", str(copied_repo_workspace), "--params", param)
    assert out.returncode == 2 and expect in out.stderr, out.stderr


# ----- scoring -----------------------------------------------------------------------------


def test_the_score_puts_success_rate_first_and_time_second() -> None:
    def stats(successes: int, median: float | None) -> dict:
        return {"trials": 10, "success_rate": successes / 10, "median_time_s": median}

    assert score_of(stats(10, 5.9), 6.0) > score_of(stats(9, 0.1), 6.0)
    assert score_of(stats(9, 1.0), 6.0) > score_of(stats(9, 2.0), 6.0)
    assert score_of(stats(1, None), 6.0) > score_of(stats(0, None), 6.0)


# ----- the same candidates whatever runs them ----------------------------------------------


def test_one_or_two_workers_propose_and_score_the_same_candidates(repo_workspace: Workspace) -> None:
    with TrialPool(repo_workspace, workers=1) as pool:
        one = tuner(repo_workspace).run(pool)
    with TrialPool(repo_workspace, workers=2) as pool:
        two = tuner(repo_workspace).run(pool)
    assert len(one.candidates) == 3
    assert outcome(one) == outcome(two)
    # Every candidate and the current values ran on the same seeds (common random numbers).
    plain = run_batch(repo_workspace, the_play(repo_workspace), trials=3, seed=1, workers=1)
    assert one.current.stats == summarize(plain.records)
    in_file = check_batch(repo_workspace, the_play(repo_workspace))["move_to_ball"]
    assert one.current.values == {
        "move_to_ball.approach_speed_mps": in_file["approach_speed_mps"],
        "move_to_ball.clearance_m": in_file["clearance_m"],
    }
    for c in one.candidates:
        assert 0.1 <= c.values["move_to_ball.approach_speed_mps"] <= 3.0
        assert 0.05 <= c.values["move_to_ball.clearance_m"] <= 0.5
        assert c.stats["trials"] == 3


def test_a_tune_from_a_thread_can_be_stopped_and_matches(repo_workspace: Workspace) -> None:
    """The browser's Tune tab runs tunes on a background thread (workers then start by forkserver)."""
    stop = threading.Event()
    seen: list[Candidate] = []

    def on_candidate(c: Candidate, _result: TuneResult) -> None:
        seen.append(c)
        if not c.current:
            stop.set()

    box: dict[str, TuneResult] = {}

    def work() -> None:
        with TrialPool(repo_workspace, workers=2) as pool:
            box["result"] = tuner(repo_workspace).run(pool, on_candidate=on_candidate, should_stop=stop.is_set)

    thread = threading.Thread(target=work)
    thread.start()
    thread.join(timeout=120)
    result = box["result"]
    assert result.stopped and len(result.candidates) == 1 and seen[0].current
    with TrialPool(repo_workspace, workers=1) as pool:
        ref = tuner(repo_workspace, budget=1).run(pool)
    assert outcome(result) == outcome(ref)


def test_cmaes_searches_inside_the_bounds(repo_workspace: Workspace) -> None:
    with TrialPool(repo_workspace, workers=2) as pool:
        result = tuner(repo_workspace, sampler=Sampler.CMAES).run(pool)
    assert len(result.candidates) == 3
    assert all(0.1 <= c.values["move_to_ball.approach_speed_mps"] <= 3.0 for c in result.candidates)


# ----- storage: resume, Ctrl-C -------------------------------------------------------------


def test_a_stored_study_resumes_and_an_interrupt_loses_nothing_finished(repo_workspace: Workspace, tmp_path) -> None:
    import optuna

    url = f"sqlite:///{tmp_path / 'tune.db'}"
    with TrialPool(repo_workspace, workers=2) as pool:
        first = tuner(repo_workspace, budget=2, storage=url).run(pool)
        records = 0

        def ctrl_c(_record: object) -> None:
            nonlocal records
            records += 1
            if records == 5:  # inside the first new candidate (after the current values' 3 trials)
                raise KeyboardInterrupt

        cut = tuner(repo_workspace, budget=4, storage=url).run(pool, on_record=ctrl_c)
        assert cut.interrupted and outcome(cut) == outcome(first)
        study = optuna.load_study(study_name=cut.study_name, storage=url)
        states = [t.state for t in study.trials]
        assert optuna.trial.TrialState.RUNNING not in states
        assert states.count(optuna.trial.TrialState.FAIL) == 1
        calls: list[Candidate] = []
        done = tuner(repo_workspace, budget=3, storage=url).run(pool, on_candidate=lambda c, _r: calls.append(c))
    assert len(done.candidates) == 3 and outcome(done)[:2] == outcome(first)
    assert [c.current for c in calls] == [True, False]  # the current values, then only the one missing candidate


def test_a_stored_study_with_other_settings_is_refused(repo_workspace: Workspace, tmp_path) -> None:
    url = f"sqlite:///{tmp_path / 'tune.db'}"
    with TrialPool(repo_workspace, workers=1) as pool:
        tuner(repo_workspace, budget=1, storage=url, study_name="mine").run(pool)
    with pytest.raises(TuneError, match="other settings"):
        tuner(repo_workspace, trials=5, storage=url, study_name="mine")


# ----- the command line and --apply --------------------------------------------------------


def test_cli_tune_reports_and_applies_only_with_apply(copied_repo_workspace: Path) -> None:
    ws = copied_repo_workspace
    params_file = ws / "params" / "move_to_ball.yaml"
    slow = re.sub(r"(?m)^approach_speed_mps: [0-9.]+", "approach_speed_mps: 0.2", params_file.read_text())
    assert "approach_speed_mps: 0.2 " in slow and "#" in slow
    params_file.write_text(slow)  # a slow approach: almost anything faster scores better
    args = ("tune", "move_to_ball", "--workspace", str(ws), "--params", "move_to_ball.approach_speed_mps")
    args += ("--budget", "4", "--trials", "3", "--seed", "2")

    report = ws / "report.html"
    out = workbench(*args, "--report", str(report), "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert params_file.read_text() == slow  # nothing on disk changed but the report
    assert report.read_text().count("<svg") == 3 and data["report"] == str(report)
    assert data["improved"] and data["applied"] == []
    assert data["current"]["values"] == {"move_to_ball.approach_speed_mps": 0.2}
    assert len(data["candidates"]) == 4 and data["best"]["score"] > data["current"]["score"]

    out = workbench(*args, "--apply", cwd=ws)
    assert out.returncode == 0, out.stderr
    assert "best " in out.stdout and "current values " in out.stdout and "applied to" in out.stdout
    assert (ws / "tune-move_to_ball.html").is_file()  # the default report, in the current folder
    best = data["best"]["values"]["move_to_ball.approach_speed_mps"]
    new = params_file.read_text().splitlines()
    old = slow.splitlines()
    changed = [(a, b) for a, b in zip(old, new, strict=True) if a != b]
    assert len(changed) == 1  # one line; every comment and every other value kept
    before, after = changed[0]
    assert after.startswith(f"approach_speed_mps: {best:g}")
    assert after.split("#", 1)[1] == before.split("#", 1)[1]
