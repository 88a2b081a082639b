"""Headless simulation speed: simulated seconds per wall second (real-time factor), one core.

    python bench/bench_sim.py [--seconds 20] [--json] [--no-scaling]
    python bench/bench_sim.py --against DIR [--rounds 3] [--seconds 3]

Measures, at 60 Hz frames with perfect vision:
- a one-skill play: one robot running intercept_ball, the ball, one opponent (target >= 200x);
- 6 v 6 on Division B, all 12 robots running a skill (target >= 50x);
- 11 v 11 on Division A, all 22 robots running a skill (target >= 25x);
- the real-time factor against the number of robots (1, 2, 4, 8, 12, 22).

Every robot that "runs a skill" is one of ours (the runtime runs skills for our team only),
cycling through move_to_ball, intercept_ball, simple_kick and dribble_point, so robots crowd the
ball as in a game; the play never ends (a validation that cannot hold), and the world is reset
every 20 simulated seconds. Prints one JSON line per case and a table.

Both the wall-clock real-time factor and the one from the process's CPU time are printed: on
a shared machine the CPU figure is what the code costs, the wall figure what this run got.

``--against DIR`` compares this tree with another checkout (an older commit from ``git archive``,
its compiled parts built): the three main cases, each tree in its own process with its own
``bench_sim.measure`` and this interpreter, the two alternating ``--rounds`` times, so that a
machine whose speed drifts treats both alike. It prints the CPU real-time factors per round.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from workbench.plays.play import load_play
from workbench.runtime.runner import Session
from workbench.workspace import Workspace

REPO = Path(__file__).resolve().parents[1]
SKILLS = ["move_to_ball", "intercept_ball", "simple_kick", "dribble_point"]


def play_text(ours: int, theirs: int, division: str) -> str:
    half_x, half_y = (6.0, 4.5) if division == "A" else (4.5, 3.0)
    lines = [
        "skill: move_to_ball",
        f"division: {division}",
        "timeout_s: 3600",
        "ball: {position: [0.5, 0.3], speed_mps: 1.5, direction_deg: 160}",
        "ours:",
    ]
    for i in range(ours):
        x = -half_x + 0.5 + (i % 6) * (half_x - 1.0) / 6
        y = -half_y + 0.5 + (i // 6) * (2 * half_y - 1.0) / 4
        skill = SKILLS[i % len(SKILLS)]
        args = " args: {target: [1.5, 0.0]}," if skill == "dribble_point" else ""
        lines.append(f"  - {{id: {i}, position: [{x:.2f}, {y:.2f}], heading_deg: 0,{args} skill: {skill}}}")
    if theirs:
        lines.append("theirs:")
        for i in range(theirs):
            x = half_x - 0.5 - (i % 6) * (half_x - 1.0) / 6
            y = half_y - 0.5 - (i // 6) * (2 * half_y - 1.0) / 4
            behaviour = "goalie" if i == 0 else "chase_ball"
            lines.append(f"  - {{id: {i}, position: [{x:.2f}, {y:.2f}], heading_deg: 180, behaviour: {behaviour}}}")
    lines += ["validations:", "  - {eventually: ball_speed_below, speed_mps: -1.0}"]
    return "\n".join(lines) + "\n"


GAME_6V6 = """
skill: acquire_possession
timeout_s: 3600
ball: {position: [0.5, 0.3], speed_mps: 1.5, direction_deg: 160}
ours:
  - {id: 0, position: [-4.2, 0.0], heading_deg: 0, skill: shot_block}
  - {id: 1, position: [-3.0, 1.0], heading_deg: 0, skill: cut_goal}
  - {id: 2, position: [-2.0, -1.5], heading_deg: 0, skill: mark, args: {opponent_id: 2}}
  - {id: 3, position: [-1.0, 0.5], heading_deg: 0, skill: acquire_possession}
  - {id: 4, position: [-1.5, 2.0], heading_deg: 0, skill: simple_screen, args: {opponent_id: 3}}
  - {id: 5, position: [0.0, -2.0], heading_deg: 0, skill: intercept_ball}
theirs:
  - {id: 0, position: [4.2, 0.0], heading_deg: 180, behaviour: goalie}
  - {id: 1, position: [2.5, 1.0], heading_deg: 180, behaviour: block}
  - {id: 2, position: [1.0, -1.5], heading_deg: 180, behaviour: path, path: [[1.0, -1.5], [-1.0, -2.0], [0.5, 1.0]]}
  - {id: 3, position: [1.5, 2.0], heading_deg: 180, behaviour: chase_ball}
  - {id: 4, position: [2.0, -2.0], heading_deg: 180, behaviour: path, path: [[2.0, -2.0], [-2.0, 2.0]]}
  - {id: 5, position: [3.0, 0.0], heading_deg: 180, behaviour: chase_ball, speed_mps: 1.5}
validations:
  - {eventually: ball_speed_below, speed_mps: -1.0}
"""


def measure(ws: Workspace, ours: int, theirs: int, division: str, seconds: float, text: str | None = None) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / f"bench_{ours}_{theirs}.yaml"
        path.write_text(text or play_text(ours, theirs, division))
        play = load_play(path, skill_names=set(ws.skills().classes))
    session = Session(ws, play, seed=1)
    frames_per_reset = int(20 * 60)
    for _ in range(60):  # warm up
        session.step()
    frames = 0
    started = time.perf_counter()
    cpu_started = time.process_time()
    while time.perf_counter() - started < seconds:
        session.reset(1 + frames // frames_per_reset)
        for _ in range(frames_per_reset):
            session.step()
        frames += frames_per_reset
    elapsed = time.perf_counter() - started
    cpu_s = time.process_time() - cpu_started
    sim_s = frames * session.frame_dt_s
    return {
        "robots": ours + theirs,
        "skill_robots": ours,
        "division": division,
        "frames_per_s": round(frames / elapsed),
        "us_per_frame_cpu": round(cpu_s / frames * 1e6),
        "real_time_factor": round(sim_s / elapsed, 1),
        "real_time_factor_cpu": round(sim_s / cpu_s, 1),
    }


AGAINST_CHILD = """
import json, sys
from pathlib import Path
tree = Path.cwd()
sys.path[:0] = [str(tree / "bench"), str(tree)]
import bench_sim
from workbench.workspace import Workspace
ws = Workspace(tree)
cases = ((1, 1, "B"), (12, 0, "B"), (22, 0, "A"))
print(json.dumps([bench_sim.measure(ws, *case, float(sys.argv[1]))["real_time_factor_cpu"] for case in cases]))
"""


def against(other: Path, rounds: int, seconds: float) -> None:
    """This tree and ``other`` alternately, ``rounds`` times: the three main cases' CPU factors."""
    print("| round | tree | load | one-skill play | 12 robots | 22 robots |")
    print("|---|---|---|---|---|---|")
    for round_number in range(1, rounds + 1):
        for tree in (other, REPO):
            load = os.getloadavg()[0]
            run = subprocess.run(
                [sys.executable, "-c", AGAINST_CHILD, str(seconds)],
                cwd=tree,
                env=os.environ | {"PYTHONPATH": str(tree)},
                capture_output=True,
                text=True,
                check=False,
            )
            if run.returncode != 0:
                sys.exit(f"bench_sim: the run in {tree} failed:\n{run.stderr[-2000:]}")
            factors = json.loads(run.stdout.strip().splitlines()[-1])
            print(
                f"| {round_number} | {tree} | {load:.1f} | " + " | ".join(f"{f}x" for f in factors) + " |", flush=True
            )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=10.0, help="wall time per case")
    parser.add_argument("--json", action="store_true", help="JSON lines only")
    parser.add_argument("--no-scaling", action="store_true", help="only the four cases, not the robot-count sweep")
    parser.add_argument("--against", type=Path, help="another checkout to alternate with (the three main cases)")
    parser.add_argument("--rounds", type=int, default=3, help="with --against: how many times each tree runs")
    args = parser.parse_args()
    if args.against is not None:
        against(args.against.resolve(), args.rounds, args.seconds)
        return
    ws = Workspace(REPO)
    cases = [
        ("one-skill play (1 robot + 1 opponent)", 1, 1, "B", 200),
        ("6 v 6 Division B, 12 running skills", 12, 0, "B", 50),
        ("11 v 11 Division A, 22 running skills", 22, 0, "A", 25),
    ]
    rows = []
    for label, ours, theirs, division, target in cases:
        result = measure(ws, ours, theirs, division, args.seconds) | {"case": label, "target_rtf": target}
        rows.append(result)
        print(json.dumps(result), flush=True)
    game = measure(ws, 6, 6, "B", args.seconds, GAME_6V6) | {
        "case": "6 v 6 game: 6 ours running defense/attack skills, 6 opponent behaviours",
        "target_rtf": 50,
    }
    rows.append(game)
    print(json.dumps(game), flush=True)
    scaling = []
    for n in () if args.no_scaling else (1, 2, 4, 8, 12, 22):
        result = measure(ws, n, 0, "A" if n > 12 else "B", args.seconds / 2) | {"case": f"scaling {n} robots"}
        scaling.append(result)
        print(json.dumps(result), flush=True)
    if args.json:
        return
    load = " / ".join(f"{x:.1f}" for x in os.getloadavg())
    print(f"\nmachine: {platform.machine()}, Python {platform.python_version()}, one process, load {load}")
    print("| case | robots | real-time factor (wall) | (CPU time) | target |")
    print("|---|---|---|---|---|")
    for r in rows:
        print(
            f"| {r['case']} | {r['robots']} | {r['real_time_factor']}x | {r['real_time_factor_cpu']}x"
            f" | {r['target_rtf']}x |"
        )
    if not scaling:
        return
    print("\n| robots | division | real-time factor (wall) | (CPU time) | RTF x robots (CPU) |")
    print("|---|---|---|---|---|")
    for r in scaling:
        rtf = r["real_time_factor_cpu"]
        print(f"| {r['robots']} | {r['division']} | {r['real_time_factor']}x | {rtf}x | {rtf * r['robots']:.0f} |")


if __name__ == "__main__":
    main()
