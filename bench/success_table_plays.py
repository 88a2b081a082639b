"""The success table of chosen plays only (``bench/success_table.py`` runs every play).

    python bench/success_table_plays.py [--trials 50] [--seed 1] PATTERN [PATTERN ...]

Each PATTERN is a play name or a shell glob over play names (``'*_edge_*'``). It runs
``workbench run PLAY --trials N --seed S --json`` with each vision preset and prints the same
Markdown table as ``bench/success_table.py``, then the plays below 90% (perfect) / 75%
(realistic), the targets of issue 13.
"""

from __future__ import annotations

import argparse
import fnmatch
import json
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def run(play: str, trials: int, seed: int, vision: str) -> dict:
    cmd = [sys.executable, "-m", "workbench.cli", "run", play, "--trials", str(trials), "--seed", str(seed)]
    out = subprocess.run([*cmd, "--vision", vision, "--json"], check=True, capture_output=True, text=True, cwd=ROOT)
    return json.loads(out.stdout)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("patterns", nargs="+")
    parser.add_argument("--trials", type=int, default=50)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    from workbench.plays.play import load_play

    names = sorted(p.stem for p in (ROOT / "plays").glob("*.yaml"))
    chosen = [n for n in names if any(fnmatch.fnmatch(n, pat) for pat in args.patterns)]
    if not chosen:
        sys.exit(f"no play matches {' '.join(args.patterns)}")
    started = time.perf_counter()
    print("| play | skill | perfect vision | realistic vision | median time (perfect / realistic) |")
    print("|---|---|---|---|---|")
    misses = []
    for name in chosen:
        p, r = (run(name, args.trials, args.seed, v) for v in ("perfect", "realistic"))
        skill = load_play(ROOT / "plays" / f"{name}.yaml").skill
        cells = [f"{x['successes']}/{x['trials']} ({100 * x['success_rate']:.0f}%)" for x in (p, r)]
        times = [f"{x['median_time_s']:.2f} s" if x["median_time_s"] is not None else "-" for x in (p, r)]
        print(f"| {name} | {skill} | {cells[0]} | {cells[1]} | {times[0]} / {times[1]} |", flush=True)
        if p["success_rate"] < 0.9 or r["success_rate"] < 0.75:
            misses.append(name)
    print(f"\n{len(chosen)} plays, {args.trials} trials each, seed {args.seed}, {time.perf_counter() - started:.0f} s")
    print("below 90% / 75%: " + (", ".join(misses) if misses else "none"))


if __name__ == "__main__":
    main()
