"""The command line's text: aligned `list`, every failed seed of `run` with its reason, "did you mean"."""

from __future__ import annotations

import re
from pathlib import Path

from test_cli import workbench

from workbench.cli_text import aligned, nearest, unknown_name


def test_nearest_names_are_the_close_ones_only() -> None:
    plays = ["intercept_ball", "strip_ball", "move_to_ball", "receive_pass", "receive_pass_hard"]
    assert nearest("interceptball", plays) == ["intercept_ball"]
    assert nearest("recieve_pass", plays)[0] == "receive_pass"
    assert nearest("xyzzy", plays) == []
    message = unknown_name("play", "xyzzy", plays * 3)
    assert "no play has a name like it" in message and "intercept_ball" not in message


def test_aligned_pads_every_column_but_the_last() -> None:
    lines = aligned([["a", "bb", "tail"], ["cccc", "d", "x"]])
    assert lines == ["  a     bb  tail", "  cccc  d   x"]
    starts = [[m.start() for m in re.finditer(r"\S+", line)] for line in lines]
    assert starts[0] == starts[1]


def test_unknown_play_suggests_the_nearest_instead_of_listing_all() -> None:
    out = workbench("run", "interceptball")
    assert out.returncode == 2
    line = out.stderr.strip()
    assert "did you mean 'intercept_ball'?" in line
    assert "acquire_possession" not in line  # not the whole list


def test_unknown_skill_and_param_in_set_suggest_the_nearest() -> None:
    out = workbench("run", "intercept_ball", "--set", "intercept_bal.lead_time_s=0.2")
    assert out.returncode == 2 and "did you mean 'intercept_ball'?" in out.stderr
    out = workbench("run", "intercept_ball", "--set", "intercept_ball.lead_time=0.2")
    assert out.returncode == 2 and "did you mean 'lead_time_s'?" in out.stderr


def test_list_columns_line_up() -> None:
    out = workbench("list")
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    plays = lines[lines.index(next(line for line in lines if line.startswith("plays"))) + 1:]
    # Every play row's skill column starts where the header's "skill" does, even for the longest names.
    column = plays[0].index("skill")
    for row in plays[1:]:
        assert row[column - 2 : column] == "  " and row[column] != " ", row


def test_run_lists_every_failed_seed_with_its_reason(copied_repo_workspace: Path) -> None:
    play = copied_repo_workspace / "plays" / "move_to_ball.yaml"
    play.write_text(play.read_text().replace("timeout_s: 8", "timeout_s: 0.2"))  # no trial can make it
    out = workbench("run", "move_to_ball", "--workspace", str(copied_repo_workspace), "--trials", "23",
                    "--seed", "5", "--workers", "1")
    assert out.returncode == 0, out.stderr
    text = out.stdout
    assert "failed seeds (23;" in text
    listed = re.findall(r"^\s+seed (\d+)\s+timeout\s+at 0\.2\d s\s+\S", text, flags=re.M)
    assert listed == [str(s) for s in range(5, 25)]  # the first 20 in full, each with a reason
    assert "and 3 more: seeds 25, 26, 27" in text
