"""Plays' success rates with perfect and realistic vision, as a Markdown table.

    python bench/success_table.py [--trials 50] [--seed 1] [--workspace DIR] [--workers W]
                                  [--plays NAME_OR_GLOB ...] [--skills SKILL ...] [--reasons]
                                  [--target-perfect 0.9] [--target-realistic 0.75]

Without ``--plays`` or ``--skills`` it runs every play (what ``workbench run --all --trials N
--seed S --json`` runs), once per vision preset, and prints the table the README's skill
section shows. ``--plays`` picks plays by name or shell pattern (``'dribble_point*'``,
``'*_edge_*'``), ``--skills`` every play whose skill under test is one of those; both may be
given (the union). All chosen trials of both visions go to the workers together.

``--reasons`` adds, under the table, each play that missed a trial with the reasons its
failed trials ended (``timeout``, or the validation that broke) and their seeds, so a single
trial is reproduced with ``workbench run PLAY --seed S [--vision realistic]``. The last line
names the plays below the targets (90% perfect, 75% realistic by default, issue 13's).
"""

from __future__ import annotations

import argparse
import collections
import fnmatch
import platform
import sys
import time
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

from workbench.plays.play import load_play
from workbench.runtime.runner import Outcome
from workbench.runtime.vision import VisionPreset
from workbench.trials.batch import Batch, BatchSummary, TrialPool, default_workers, summarize
from workbench.workspace import Workspace

VISIONS = (VisionPreset.PERFECT, VisionPreset.REALISTIC)


def choose_plays(ws: Workspace, patterns: list[str], skills: list[str]) -> list[str]:
    """The workspace's plays matching any pattern or testing any of ``skills`` (all if neither)."""
    names = ws.play_names()
    if not patterns and not skills:
        return names
    chosen = {n for n in names if any(fnmatch.fnmatchcase(n, pat) for pat in patterns)}
    if skills:
        chosen |= {n for n in names if load_play(ws.play_file(n)).skill in skills}
    missing = [pat for pat in patterns if not any(fnmatch.fnmatchcase(n, pat) for n in names)]
    if missing:
        sys.exit(f"success_table: no play matches {', '.join(missing)} in {ws.root / 'plays'}")
    return sorted(chosen)


def run(ws: Workspace, names: list[str], trials: int, seed: int, workers: int) -> dict[str, dict[str, dict]]:
    """vision -> play -> summary (``summarize``'s numbers), both visions' trials in one pool.

    A worker process that dies (it should not: see the note printed) breaks the pool; the
    plays it held are then run again in a fresh pool, once. Trials are seeded, so a re-run
    gives the same records as an unbroken run would have.
    """
    out: dict[str, dict[str, dict]] = {v.value: {} for v in VISIONS}
    pending = list(names)
    for attempt in range(2):
        batches = [Batch.of(n, trials=trials, seed=seed, vision=v) for v in VISIONS for n in pending]
        try:
            with TrialPool(ws, workers=min(workers, trials * len(batches))) as pool:
                results = pool.run(batches)
        except BrokenProcessPool as exc:
            if attempt == 1:
                raise
            print(f"note: a worker process died ({exc}); running {len(pending)} plays again", file=sys.stderr)
            continue
        for batch, records in zip(batches, results, strict=True):
            summary = BatchSummary.of(batch.play, seed, batch.vision, records)
            out[batch.vision.value][batch.play] = {**summarize(summary.records), "records": summary.records}
        break
    return out


def failure_lines(name: str, by_vision: dict[str, dict[str, dict]]) -> list[str]:
    """What ended each failed trial of ``name``, per vision: reason -> seeds."""
    lines = []
    for vision, plays in by_vision.items():
        reasons: dict[str, list[int]] = collections.defaultdict(list)
        for rec in plays[name]["records"]:
            r = rec.result
            if r.outcome is not Outcome.SUCCESS:
                reasons[f"{r.outcome.value}: {r.reason}" if r.reason else r.outcome.value].append(r.seed)
        for reason, seeds in sorted(reasons.items(), key=lambda kv: -len(kv[1])):
            shown = " ".join(map(str, seeds[:8])) + (" ..." if len(seeds) > 8 else "")
            lines.append(f"- {name} ({vision}) {len(seeds)}x {reason} (seeds {shown})")
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=50)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--workspace", help="folder with skills/, params/, plays/ (default: this repository)")
    parser.add_argument("--workers", type=int, default=default_workers(), help="local worker processes")
    parser.add_argument("--plays", nargs="+", default=[], metavar="NAME", help="play names or shell patterns")
    parser.add_argument("--skills", nargs="+", default=[], metavar="SKILL", help="every play of these skills")
    parser.add_argument("--reasons", action="store_true", help="list why the failed trials failed")
    parser.add_argument("--target-perfect", type=float, default=0.9)
    parser.add_argument("--target-realistic", type=float, default=0.75)
    args = parser.parse_args()
    ws = Workspace(Path(args.workspace) if args.workspace else Path(__file__).resolve().parents[1])
    names = choose_plays(ws, args.plays, args.skills)
    started = time.perf_counter()
    by_vision = run(ws, names, args.trials, args.seed, args.workers)
    elapsed = time.perf_counter() - started
    perfect, realistic = by_vision["perfect"], by_vision["realistic"]

    def cell(s: dict) -> str:
        return f"{s['successes']}/{s['trials']} ({100 * s['success_rate']:.0f}%)"

    def median(s: dict) -> str:
        return f"{s['median_time_s']:.2f} s" if s["median_time_s"] is not None else "-"

    print("| play | skill | perfect vision | realistic vision | median time (perfect / realistic) |")
    print("|---|---|---|---|---|")
    for name in names:
        p, r = perfect[name], realistic[name]
        skill = load_play(ws.play_file(name)).skill
        print(f"| {name} | {skill} | {cell(p)} | {cell(r)} | {median(p)} / {median(r)} |")
    worst_p = min(p["success_rate"] for p in perfect.values())
    worst_r = min(r["success_rate"] for r in realistic.values())
    print(
        f"\n{len(names)} plays, {args.trials} trials each, seed {args.seed}: lowest {100 * worst_p:.0f}% (perfect), "
        f"{100 * worst_r:.0f}% (realistic); {elapsed:.0f} s on {platform.machine()}, Python {platform.python_version()}"
    )
    if args.reasons:
        lines = [line for name in names for line in failure_lines(name, by_vision)]
        if lines:
            print("\nFailed trials (reproduce one: workbench run PLAY --seed S [--vision realistic]):")
            print("\n".join(lines))
    below = [
        n
        for n in names
        if perfect[n]["success_rate"] < args.target_perfect or realistic[n]["success_rate"] < args.target_realistic
    ]
    targets = f"{100 * args.target_perfect:.0f}% perfect / {100 * args.target_realistic:.0f}% realistic"
    print(f"below {targets}: {', '.join(below) if below else 'none'}")


if __name__ == "__main__":
    main()
