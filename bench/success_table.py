"""Every play's success rate with perfect and realistic vision, as a Markdown table.

    python bench/success_table.py [--trials 50] [--seed 1] [--workspace DIR]

It runs `workbench run --all --trials N --seed S --json` once per vision preset (on all
cores) and prints the table the README's skill section shows.
"""

from __future__ import annotations

import argparse
import json
import platform
import subprocess
import sys
import time
from pathlib import Path


def run_all(trials: int, seed: int, vision: str, workspace: str | None) -> dict[str, dict]:
    cmd = [sys.executable, "-m", "workbench.cli", "run", "--all", "--trials", str(trials), "--seed", str(seed)]
    cmd += ["--vision", vision, "--json"] + (["--workspace", workspace] if workspace else [])
    out = subprocess.run(cmd, check=True, capture_output=True, text=True)
    return {p["play"]: p for p in json.loads(out.stdout)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=50)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--workspace")
    args = parser.parse_args()
    started = time.perf_counter()
    perfect = run_all(args.trials, args.seed, "perfect", args.workspace)
    realistic = run_all(args.trials, args.seed, "realistic", args.workspace)
    elapsed = time.perf_counter() - started
    with_skill = {}
    if args.workspace is None:
        from workbench.plays.play import load_play
        from workbench.workspace import Workspace

        ws = Workspace(Path(__file__).resolve().parents[1])
        with_skill = {name: load_play(ws.play_file(name)).skill for name in perfect}

    def cell(p: dict) -> str:
        return f"{p['successes']}/{p['trials']} ({100 * p['success_rate']:.0f}%)"

    def median(p: dict) -> str:
        return f"{p['median_time_s']:.2f} s" if p["median_time_s"] is not None else "-"

    print("| play | skill | perfect vision | realistic vision | median time (perfect / realistic) |")
    print("|---|---|---|---|---|")
    for name in sorted(perfect):
        p, r = perfect[name], realistic[name]
        print(f"| {name} | {with_skill.get(name, '')} | {cell(p)} | {cell(r)} | {median(p)} / {median(r)} |")
    worst_p = min(p["success_rate"] for p in perfect.values())
    worst_r = min(r["success_rate"] for r in realistic.values())
    print(
        f"\n{len(perfect)} plays, {args.trials} trials each, seed {args.seed}: lowest {100 * worst_p:.0f}% (perfect), "
        f"{100 * worst_r:.0f}% (realistic); {elapsed:.0f} s on {platform.machine()}, Python {platform.python_version()}"
    )


if __name__ == "__main__":
    main()
