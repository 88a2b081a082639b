"""Sweeps: grid parsing, bad input (exit 2 before any work), a real sweep, its JSON and report."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from workbench.plays.play import load_play
from workbench.templates import write_new_skill
from workbench.trials.batch import TrialPool, check_batch
from workbench.trials.sweep import SweepError, parse_param_range, rank_key, run_sweep, sweep_report_html
from workbench.workspace import Workspace

REPO = Path(__file__).resolve().parents[2]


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
    text = skill.read_text()
    anchor = "    patience_s: float = param("
    extra = (
        '    careful: bool = param(doc="slow down near the ball")\n'
        '    slack_s: float = param(doc="an unbounded float")\n'
    )
    skill.write_text(text.replace(anchor, extra + anchor, 1))
    params = root / "params" / "probe.yaml"
    params.write_text(params.read_text() + "careful: false\nslack_s: 0.5\n")
    return Workspace(root)


def test_a_range_gives_evenly_spaced_values_ends_included(repo_workspace: Workspace) -> None:
    r = parse_param_range(repo_workspace, "intercept_ball.lead_time_s=0.1:0.5:5")
    assert r.key == "intercept_ball.lead_time_s"
    assert r.values == (0.1, 0.2, 0.3, 0.4, 0.5)  # no 0.30000000000000004


def test_an_integer_range_rounds_and_drops_repeats(repo_workspace: Workspace) -> None:
    r = parse_param_range(repo_workspace, "intercept_ball.search_steps_count=1:4:7")
    assert r.values == (1, 2, 3, 4)
    assert all(isinstance(v, int) for v in r.values)


@pytest.mark.parametrize(
    ("item", "expect"),
    [
        ("intercept_ball.lead_time_s=0.5:0.1:3", "is not a range"),
        ("intercept_ball.lead_time_s=0.2:0.2:3", "is not a range"),
        ("intercept_ball.lead_time_s=0.1:0.5:1", "STEPS must be at least 2"),
        ("intercept_ball.lead_time_s=0.1:9:3", "declared bounds"),
        ("intercept_ball.lead_time_s=a:b:3", "must be numbers"),
        ("intercept_ball.lead_time_s=0.1:0.5", "expected SKILL.PARAM=LO:HI:STEPS"),
        ("intercept_ball.nope=0.1:0.5:3", "has no param 'nope'"),
        ("nosuch.lead_time_s=0.1:0.5:3", "no skill 'nosuch'"),
        ("intercept_ball.lead_time_s", "expected SKILL.PARAM=LO:HI:STEPS"),
    ],
)
def test_bad_ranges_are_refused(repo_workspace: Workspace, item: str, expect: str) -> None:
    with pytest.raises(SweepError, match=expect):
        parse_param_range(repo_workspace, item)


def test_a_non_numeric_param_is_refused(copied_repo_workspace: Path) -> None:
    ws = probe_workspace(copied_repo_workspace)
    with pytest.raises(SweepError, match="not numeric"):
        parse_param_range(ws, "probe.careful=0:1:2")


@pytest.mark.parametrize(
    ("args", "expect"),
    [
        (("--param", "intercept_ball.lead_time_s=0.5:0.1:3"), "is not a range"),
        (("--param", "intercept_ball.nope=0:1:3"), "has no param 'nope'"),
        (
            ("--param", "intercept_ball.lead_time_s=0.1:0.3:3", "--param", "intercept_ball.lead_time_s=0.1:0.5:3"),
            "names a param twice",
        ),
        (
            ("--param", "intercept_ball.lead_time_s=0.1:0.3:3", "--set", "intercept_ball.lead_time_s=0.2"),
            "both swept",
        ),
        ((), "give at least one --param"),
        (("--param", "intercept_ball.lead_time_s=0.1:0.3:3", "--trials", "0"), "--trials: got 0, expected an"),
        (("--param", "intercept_ball.lead_time_s=0.1:0.3:3", "--workers", "0"), "--workers must be at least 1"),
        (("--param", "intercept_ball.lead_time_s=0.1:0.3:3", "--cluster", "tcp://127.0.0.1:1"), "cannot reach"),
    ],
)
def test_bad_sweep_input_exits_2_with_one_line(args: tuple[str, ...], expect: str) -> None:
    out = workbench("sweep", "intercept_ball", *args)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and expect in lines[0], out.stderr
    assert out.stdout == ""


def test_cli_refuses_a_non_numeric_param(copied_repo_workspace: Path) -> None:
    probe_workspace(copied_repo_workspace)
    out = workbench("sweep", "probe", "--workspace", str(copied_repo_workspace), "--param", "probe.careful=0:1:2")
    assert out.returncode == 2 and "not numeric" in out.stderr


def test_a_sweep_scores_every_cell_on_the_same_seeds(repo_workspace: Workspace) -> None:
    play = load_play(repo_workspace.play_file("move_to_ball"), skill_names=set(repo_workspace.skills().classes))
    ranges = [
        parse_param_range(repo_workspace, "move_to_ball.approach_speed_mps=0.3:1.2:3"),
        parse_param_range(repo_workspace, "move_to_ball.clearance_m=0.08:0.12:2"),
    ]
    with TrialPool(repo_workspace, workers=2) as pool:
        result = run_sweep(repo_workspace, play, ranges, trials=3, seed=4, pool=pool)
    assert len(result.cells) == 6
    for cell in result.cells:
        assert [r.seed for r in cell.records] == [4, 5, 6]
        for r in cell.records:
            used = r.params["move_to_ball"]
            assert used["approach_speed_mps"] == cell.values["move_to_ball.approach_speed_mps"]
            assert used["clearance_m"] == cell.values["move_to_ball.clearance_m"]
    keys = [rank_key(c.stats()) for c in result.cells]
    assert keys[result.best_index] == min(keys)
    in_file = check_batch(repo_workspace, play)["move_to_ball"]
    assert result.current_values == {
        "move_to_ball.approach_speed_mps": in_file["approach_speed_mps"],
        "move_to_ball.clearance_m": in_file["clearance_m"],
    }
    data = result.to_json()
    assert data["best"]["index"] == result.best_index
    assert "--set move_to_ball.approach_speed_mps=" in data["best"]["reproduce"]
    page = sweep_report_html(result)
    assert page.count("<svg") == 4  # success rate and median time for each param
    assert page.count("<tr") == 1 + 6 + 1  # header, cells, the current values
    assert 'class="best"' in page


def test_the_best_cell_is_the_highest_rate_then_the_shortest_time() -> None:
    a = {"success_rate": 0.9, "median_time_s": 1.0}
    b = {"success_rate": 1.0, "median_time_s": 3.0}
    c = {"success_rate": 1.0, "median_time_s": 2.0}
    d = {"success_rate": 1.0, "median_time_s": None}
    assert sorted([a, b, c, d], key=rank_key) == [c, b, d, a]


def test_cli_sweep_json_and_report(tmp_path: Path) -> None:
    report = tmp_path / "sweep.html"
    out = workbench(
        "sweep", "intercept_ball", "--param", "intercept_ball.lead_time_s=0.1:0.5:3", "--trials", "3",
        "--json", "--report", str(report),
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert [c["values"]["intercept_ball.lead_time_s"] for c in data["cells"]] == [0.1, 0.3, 0.5]
    assert {"success_ci", "median_time_s", "successes", "params_hash"} <= set(data["cells"][0])
    play = load_play(REPO / "plays" / "intercept_ball.yaml")
    in_file = check_batch(Workspace(REPO), play)["intercept_ball"]["lead_time_s"]
    assert data["current"]["trials"] == 3 and data["params"][0]["current"] == in_file
    text = report.read_text()
    assert (
        text.startswith("<!DOCTYPE html>")
        and "<script" not in text
        and "http" not in text.replace('xmlns="http://www.w3.org/2000/svg"', "")
    )
