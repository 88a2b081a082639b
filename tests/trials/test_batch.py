"""Batch trials: the same records whatever runs them (this process, a pool, a Dask cluster)."""

from __future__ import annotations

import io
import json
import os
import re
import socket
import subprocess
import sys
from pathlib import Path

import pytest

from workbench.plays.play import Play, load_play
from workbench.runtime.runner import Session
from workbench.runtime.vision import VisionPreset
from workbench.trials.batch import (
    Batch,
    BatchStopped,
    BatchSummary,
    Progress,
    TrialPool,
    check_batch,
    median_interval,
    params_hash,
    run_batch,
    wilson_interval,
)
from workbench.workspace import Workspace

REPO = Path(__file__).resolve().parents[2]


def workbench(*args: str, cwd: Path = REPO) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    return subprocess.run(
        [sys.executable, "-m", "workbench.cli", *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=300
    )


def the_play(ws: Workspace, name: str) -> Play:
    return load_play(ws.play_file(name), skill_names=set(ws.skills().classes))


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


# ----- statistics --------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("successes", "n", "lo", "hi"),
    [(0, 10, 0.0, 0.2775), (10, 10, 0.7225, 1.0), (5, 10, 0.2366, 0.7634), (37, 40, 0.8014, 0.9742)],
)
def test_wilson_interval_matches_the_textbook(successes: int, n: int, lo: float, hi: float) -> None:
    got = wilson_interval(successes, n)
    assert got == pytest.approx((lo, hi), abs=1e-4)


def test_wilson_interval_of_nothing_is_everything() -> None:
    assert wilson_interval(0, 0) == (0.0, 1.0)


def test_median_interval_brackets_the_median() -> None:
    xs = [float(i) for i in range(1, 101)]
    lo, hi = median_interval(xs)
    assert lo < 50.5 < hi and hi - lo < 25
    assert median_interval([3.0, 1.0]) == (1.0, 3.0)
    assert median_interval([]) is None


def test_params_hash_is_stable_and_sensitive() -> None:
    a = {"s": {"x_m": 0.1, "y_s": 2.0}}
    assert params_hash(a) == params_hash({"s": {"y_s": 2.0, "x_m": 0.1}})
    assert params_hash(a) != params_hash({"s": {"x_m": 0.1000001, "y_s": 2.0}})


# ----- same results whatever runs them ----------------------------------------------------


def session_results(ws: Workspace, play, *, trials: int, seed: int, vision: VisionPreset) -> list:  # noqa: ANN001
    """The trials run by hand on one Session, trial i on seed + i: what every pool must agree with."""
    session = Session(ws, play, seed=seed, vision=vision)
    out = []
    for i in range(trials):
        session.reset(seed + i)
        out.append(session.run_to_end())
    return out


def test_two_workers_give_the_records_of_one_and_of_the_runner(repo_workspace: Workspace) -> None:
    play = the_play(repo_workspace, "intercept_ball")
    kw = {"trials": 10, "seed": 5, "vision": VisionPreset.REALISTIC}
    one = run_batch(repo_workspace, play, workers=1, **kw)
    two = run_batch(repo_workspace, play, workers=2, **kw)
    assert [r.seed for r in two.records] == list(range(5, 15))
    assert two.records == one.records
    assert one.results == session_results(repo_workspace, play, **kw)  # a Session stepped here agrees
    assert two.to_json()["success_ci"] == [round(x, 4) for x in wilson_interval(two.successes, 10)]


def test_records_carry_exact_params_and_reproduce_one_by_one(repo_workspace: Workspace) -> None:
    play = the_play(repo_workspace, "move_to_ball")
    overrides = {"move_to_ball": {"approach_speed_mps": 0.6}}
    batch = run_batch(repo_workspace, play, trials=4, seed=2, overrides=overrides, workers=2)
    rec = batch.records[3]
    assert rec.params["move_to_ball"]["approach_speed_mps"] == 0.6
    assert rec.params_hash == params_hash(rec.params)
    assert len({r.params_hash for r in batch.records}) == 1
    plain = run_batch(repo_workspace, play, trials=1, seed=2, workers=1)
    assert plain.records[0].params_hash != rec.params_hash
    # Every value of the record as --set, on its seed alone: the same trial.
    sets = [f"{s}.{k}={v}" for s, vals in rec.params.items() for k, v in vals.items()]
    out = workbench("run", "move_to_ball", "--seed", str(rec.seed), "--json", *[a for x in sets for a in ("--set", x)])
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["trials_detail"][0] == rec.to_json()


def test_cli_run_with_workers_keeps_its_keys_and_adds_ci() -> None:
    one = json.loads(
        workbench("run", "intercept_ball", "--trials", "6", "--seed", "1", "--workers", "1", "--json").stdout
    )
    two = json.loads(
        workbench("run", "intercept_ball", "--trials", "6", "--seed", "1", "--workers", "2", "--json").stdout
    )
    assert one == two
    assert {"success_ci", "params_hash", "success_rate", "trials_detail", "params"} <= set(two)
    lo, hi = two["success_ci"]
    assert 0.0 <= lo <= two["success_rate"] <= hi <= 1.0
    assert {"params", "params_hash"} <= set(two["trials_detail"][0])


def test_the_pool_runs_the_files_as_they_were_when_it_opened(copied_repo_workspace: Path) -> None:
    ws = Workspace(copied_repo_workspace)
    params_file = copied_repo_workspace / "params" / "move_to_ball.yaml"
    before = check_batch(ws, the_play(ws, "move_to_ball"))["move_to_ball"]["approach_speed_mps"]
    with TrialPool(ws, workers=2) as pool:
        edited = re.sub(r"(?m)^approach_speed_mps: *[0-9.]+", "approach_speed_mps: 2.5", params_file.read_text())
        params_file.write_text(edited)
        records = pool.run([Batch.of("move_to_ball", trials=3)])[0]
    assert before != 2.5
    assert {r.params["move_to_ball"]["approach_speed_mps"] for r in records} == {before}


def test_many_batches_at_once_come_back_each_in_seed_order(repo_workspace: Workspace) -> None:
    batches = [
        Batch.of("move_to_ball", trials=3, seed=0),
        Batch.of("move_to_ball", trials=3, seed=10, overrides={"move_to_ball": {"approach_speed_mps": 1.0}}),
    ]
    with TrialPool(repo_workspace, workers=2) as pool:
        got = pool.run(batches)
    assert [[r.seed for r in b] for b in got] == [[0, 1, 2], [10, 11, 12]]
    assert got[1][0].params["move_to_ball"]["approach_speed_mps"] == 1.0


def test_should_stop_cancels_and_says_what_finished(repo_workspace: Workspace) -> None:
    with TrialPool(repo_workspace, workers=1) as pool, pytest.raises(BatchStopped) as stopped:
        pool.run([Batch.of("move_to_ball", trials=40)], should_stop=lambda: True)
    assert sum(len(r) for r in stopped.value.records) < 40


def test_progress_draws_only_on_a_terminal() -> None:
    quiet = io.StringIO()
    p = Progress(4, "x", stream=quiet)
    p.advance()
    p.close()
    assert quiet.getvalue() == ""
    loud = io.StringIO()
    p = Progress(4, "x", stream=loud, enabled=True)
    for _ in range(4):
        p.advance()
    assert "4/4" in loud.getvalue()


# ----- a Dask cluster ----------------------------------------------------------------------


@pytest.fixture(scope="module")
def cluster():
    distributed = pytest.importorskip("distributed")
    # Real worker processes (like a team's machines); they start in a few seconds.
    with (
        distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as lc,
        distributed.Client(lc) as client,
    ):
        yield client


def test_a_local_cluster_gives_the_local_pools_records(repo_workspace: Workspace, cluster) -> None:
    play = the_play(repo_workspace, "intercept_ball")
    kw = {"trials": 6, "seed": 3, "vision": VisionPreset.REALISTIC}
    local = run_batch(repo_workspace, play, workers=2, **kw)
    with TrialPool(repo_workspace, cluster=cluster) as pool:
        assert "Dask" in pool.description and pool.workers == 2
        remote = run_batch(repo_workspace, play, pool=pool, **kw)
    assert remote.records == local.records


def test_cli_run_on_the_cluster_matches_the_local_run(repo_workspace: Workspace, cluster) -> None:
    address = cluster.scheduler.address
    remote = workbench("run", "move_to_ball", "--trials", "4", "--seed", "9", "--json", "--cluster", address)
    assert remote.returncode == 0, remote.stderr
    local = run_batch(repo_workspace, the_play(repo_workspace, "move_to_ball"), trials=4, seed=9, workers=1)
    assert json.loads(remote.stdout) == json.loads(json.dumps(local.to_json()))


def test_sweep_and_tune_on_the_cluster_match_the_local_pool(repo_workspace: Workspace, cluster) -> None:
    from workbench.trials.sweep import parse_param_range, run_sweep
    from workbench.trials.tune import Tuner, parse_tuned_params

    play = the_play(repo_workspace, "move_to_ball")
    ranges = [parse_param_range(repo_workspace, "move_to_ball.approach_speed_mps=0.4:1.2:3")]
    params = parse_tuned_params(repo_workspace, ["move_to_ball.approach_speed_mps"])
    results = []
    for where in ({"workers": 2}, {"cluster": cluster}):
        with TrialPool(repo_workspace, **where) as pool:
            sweep = run_sweep(repo_workspace, play, ranges, trials=3, pool=pool)
            tune = Tuner(repo_workspace, play, params, budget=3, trials=3).run(pool)
        results.append(([c.to_json() for c in sweep.cells], [(c.values, c.stats) for c in tune.candidates]))
    assert results[0] == results[1]


# ----- bad input ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("args", "expect"),
    [
        (("--workers", "0"), "--workers must be at least 1"),
        (("--cluster", "localhost"), "expected tcp://HOST:PORT"),
        (("--cluster", f"tcp://127.0.0.1:{free_port()}"), "cannot reach the Dask scheduler"),
        (("--workers", "2", "--cluster", "tcp://127.0.0.1:1"), "not both"),
    ],
)
def test_bad_pool_options_exit_2_before_any_work(args: tuple[str, ...], expect: str) -> None:
    out = workbench("run", "move_to_ball", "--trials", "3", *args)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and expect in lines[0], out.stderr
    assert out.stdout == ""


def test_batch_summary_json_has_the_promised_fields(repo_workspace: Workspace) -> None:
    play = the_play(repo_workspace, "move_to_ball")
    s = run_batch(repo_workspace, play, trials=2, workers=1)
    assert isinstance(s, BatchSummary)
    data = s.to_json()
    assert {"play", "trials", "seed", "vision", "successes", "success_rate", "success_ci", "median_time_s",
            "median_time_ci", "outcomes", "params_hash", "trials_detail", "params"} <= set(data)
    assert [t["seed"] for t in data["trials_detail"]] == [0, 1]
    assert [t["outcome"] for t in data["trials_detail"]] == [r.outcome.value for r in session_results(
        repo_workspace, play, trials=2, seed=0, vision=VisionPreset.PERFECT)]
    assert all({"error", "reason", "frames", "params", "params_hash"} <= set(t) for t in data["trials_detail"])
