"""The command line: run's JSON, check, list, new-skill, and exit status 2 on bad input."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

PLAY_KEYS = {
    "play",
    "trials",
    "seed",
    "successes",
    "success_rate",
    "median_time_s",
    "outcomes",
    "trials_detail",
    "params",
}


def workbench(*args: str, cwd: Path = REPO) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    return subprocess.run(
        [sys.executable, "-m", "workbench.cli", *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=300
    )


def test_run_json_has_the_promised_fields() -> None:
    out = workbench("run", "move_to_ball", "--trials", "3", "--seed", "7", "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data.keys() >= PLAY_KEYS
    assert data["trials"] == 3 and data["seed"] == 7
    assert [t["seed"] for t in data["trials_detail"]] == [7, 8, 9]
    assert set(data["trials_detail"][0]) >= {"seed", "outcome", "time_s", "frames", "reason"}
    assert sum(data["outcomes"].values()) == 3
    assert data["success_rate"] == data["successes"] / 3
    assert data["params"]["move_to_ball"]["behind_distance_m"] > 0


def test_a_trial_reproduces_from_its_seed() -> None:
    many = json.loads(workbench("run", "intercept_ball", "--trials", "3", "--seed", "4", "--json").stdout)
    one = json.loads(workbench("run", "intercept_ball", "--seed", "6", "--json").stdout)
    assert one["trials_detail"][0] == many["trials_detail"][2]


def test_set_overrides_a_param_and_shows_in_params() -> None:
    out = workbench("run", "move_to_ball", "--set", "move_to_ball.approach_speed_mps=0.5", "--json")
    assert json.loads(out.stdout)["params"]["move_to_ball"]["approach_speed_mps"] == 0.5


def test_run_all_gives_a_list_with_every_play() -> None:
    out = workbench("run", "--all", "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    plays = sorted(p.stem for p in (REPO / "plays").glob("*.yaml"))
    assert [d["play"] for d in data] == plays


@pytest.mark.parametrize(
    ("args", "expect"),
    [
        (("run", "no_such_play"), "unknown play 'no_such_play'"),
        (("run", "move_to_ball", "--set", "move_to_ball.nope=1"), "has no param 'nope'"),
        (("run", "move_to_ball", "--set", "nosuch.x=1"), "no skill 'nosuch'"),
        (("run", "move_to_ball", "--set", "move_to_ball.approach_speed_mps=99"), "out of bounds"),
        (("run", "move_to_ball", "--set", "garbage"), "expected SKILL.PARAM=VALUE"),
        (("run", "move_to_ball", "--workspace", "/nonexistent"), "is not a workspace"),
        (("run", "move_to_ball", "--trials", "0"), "--trials: got 0, expected an integer from 1"),
    ],
)
def test_bad_input_exits_2_with_one_clear_line(args: tuple[str, ...], expect: str) -> None:
    out = workbench(*args)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and expect in lines[0], out.stderr


def test_check_passes_on_the_repo() -> None:
    out = workbench("check")
    assert out.returncode == 0, out.stdout + out.stderr
    assert "no problems" in out.stdout


def test_check_reports_every_problem_at_once(copied_repo_workspace: Path) -> None:
    ws = copied_repo_workspace
    (ws / "params" / "move_to_ball.yaml").write_text("behind_distance_m: 9\n")
    (ws / "plays" / "broken.yaml").write_text("skill: nope\n")
    (ws / "skills" / "bad.py").write_text("import nonexistent_module\n")
    out = workbench("check", "--workspace", str(ws))
    assert out.returncode == 1
    text = out.stdout
    assert "move_to_ball.yaml" in text and "out of bounds" in text and "missing key" in text
    assert "broken.yaml" in text and "bad.py" in text and "failed to import" in text


def test_list_json_names_skills_and_plays() -> None:
    data = json.loads(workbench("list", "--json").stdout)
    names = {s["name"] for s in data["skills"]}
    assert {"move_to_ball", "intercept_ball", "simple_kick", "dribble_point"} <= names
    assert {"move_to_ball", "intercept_ball"} <= {p["name"] for p in data["plays"]}


def test_new_skill_writes_three_files_that_check_and_run(copied_repo_workspace: Path) -> None:
    ws = copied_repo_workspace
    out = workbench("new-skill", "go_to_ball", "--workspace", str(ws))
    assert out.returncode == 0, out.stderr
    for rel in ("skills/go_to_ball.py", "params/go_to_ball.yaml", "plays/go_to_ball.yaml"):
        assert (ws / rel).is_file()
    assert workbench("check", "--workspace", str(ws)).returncode == 0
    run = workbench("run", "go_to_ball", "--workspace", str(ws), "--trials", "3", "--json")
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout)["successes"] == 3
    again = workbench("new-skill", "go_to_ball", "--workspace", str(ws))
    assert again.returncode == 2 and "already exists" in again.stderr
