"""Every play's success rate with perfect and realistic vision, as a Markdown table.

    python bench/success_table.py [--trials 50] [--seed 1] [--workspace DIR]

This is what the README's skill table is made with (paste its output there).
"""

from __future__ import annotations

import argparse
import platform
import time
from pathlib import Path

from workbench.play import load_play
from workbench.runner import run_trials
from workbench.vision import VisionPreset
from workbench.workspace import Workspace


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=50)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--workspace", default=str(Path(__file__).resolve().parents[1]))
    args = parser.parse_args()
    ws = Workspace(Path(args.workspace))
    names = set(ws.skills().classes)
    started = time.perf_counter()
    print(f"| play | skill | perfect | realistic | median time (perfect) |")
    print("|---|---|---|---|---|")
    for name in ws.play_names():
        play = load_play(ws.play_file(name), skill_names=names)
        cells = []
        median = None
        for vision in VisionPreset:
            summary = run_trials(ws, play, trials=args.trials, seed=args.seed, vision=vision)
            cells.append(f"{summary.successes}/{args.trials} ({100 * summary.successes / args.trials:.0f}%)")
            if vision is VisionPreset.PERFECT:
                median = summary.median_time_s()
        shown = f"{median:.2f} s" if median is not None else "-"
        print(f"| {name} | {play.skill} | {cells[0]} | {cells[1]} | {shown} |", flush=True)
    elapsed = time.perf_counter() - started
    print(f"\n{args.trials} trials a play and vision, seed {args.seed}; {elapsed:.0f} s on {platform.processor() or platform.machine()}, Python {platform.python_version()}")


if __name__ == "__main__":
    main()
