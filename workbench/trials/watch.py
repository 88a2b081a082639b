"""``workbench run PLAY --watch``: run the play's trials again on every save, beside the last rate.

Owns the headless edit -> measure loop of live code (issue 14). It watches the workspace's
``skills/*.py``, ``params/*.yaml`` and ``plays/*.yaml`` with the same watcher the browser uses
(every way editors save), and after each burst of saves runs the trials again on the files as
they are now: a fresh :class:`Workspace` (so a fresh catalog: the new code), a fresh pool (its
workers load the new snapshot), the same seeds. It prints each play's summary with the success
rate of the round before (``(last 90% -> now 96%, +6 points)``). A file that does not load is
printed with its file and line (what ``workbench check`` says) and the loop waits for the next
save: broken code never ends the watch.
"""

from __future__ import annotations

import argparse
import json
import queue
import time
from collections.abc import Callable
from pathlib import Path

from workbench.config.params import ParamsError
from workbench.config.watcher import FileChange, Watcher
from workbench.runtime.vision import VisionPreset
from workbench.trials.batch import Batch, BatchSummary, check_batch
from workbench.workspace import Workspace

__all__ = ["watch_run"]

_BURST_S = 0.3  # saves closer together than this (an editor's, a git checkout's) are one round


def watch_run(args: argparse.Namespace, *, after_round: Callable[[], bool] | None = None) -> int:
    """Run ``args``' trials now and again after every save until Ctrl-C; the exit status.

    ``after_round``: called after each round (before waiting for the next save); False stops
    the watch (for tests and scripts).
    """
    from workbench import cli

    if args.record or args.record_failures:
        raise cli.UsageError("--watch does not record: run without --watch to --record")
    ws = cli.open_workspace(args.workspace)
    changes: queue.SimpleQueue[FileChange] = queue.SimpleQueue()
    watcher = Watcher({"skills": ws.skills_dir, "params": ws.params_dir, "plays": ws.plays_dir}, changes.put,
                      suffixes={"skills": ".py"})
    last: dict[str, float] = {}
    with watcher:
        while True:
            _round(args, ws.root, last)
            if after_round is not None and not after_round():
                return 0
            print("watching skills/, params/ and plays/: save a file to run again (Ctrl-C to stop)", flush=True)
            seen = [changes.get()]
            deadline = time.monotonic() + _BURST_S
            while (left := deadline - time.monotonic()) > 0:
                try:
                    seen.append(changes.get(timeout=left))
                except queue.Empty:
                    break
            names = sorted({f"{c.kind}/{c.path.name}" + ("" if c.exists else " (removed)") for c in seen})
            print(f"\nchanged: {', '.join(names)}", flush=True)


def _round(args: argparse.Namespace, root: Path, last: dict[str, float]) -> None:
    """One run of the trials on the files as they are now; prints the summaries or the problems."""
    from workbench import cli

    ws = Workspace(root)
    problems = [str(p) for p in ws.skills().problems]
    for line in problems:
        print(line, flush=True)
    try:
        names = ws.play_names() if args.all else [args.play]
        plays = [cli.load_named_play(ws, n) for n in names]
        overrides = cli.parse_sets(ws, args.set or [])
        vision = VisionPreset(args.vision)
        for play in plays:
            try:
                check_batch(ws, play, vision=vision, overrides=overrides)
            except ParamsError as exc:
                raise cli.UsageError(f"play {play.name!r} cannot start: {exc}") from None
        batches = [Batch.of(p.name, trials=args.trials, seed=args.seed, vision=vision, overrides=overrides)
                   for p in plays]
        with cli.open_pool(ws, args, trials=args.trials * len(plays)) as pool:
            results = pool.run(batches)
    except cli.UsageError as exc:
        shown = [line for line in str(exc).splitlines() if line not in problems]
        print("not run: " + "\n".join(shown), flush=True)
        return
    for play, records in zip(plays, results, strict=True):
        summary = BatchSummary.of(play.name, args.seed, vision, records)
        rate = summary.to_json()["success_rate"]
        before = last.get(play.name)
        beside = "" if before is None else \
            f"  (last {100 * before:.0f}% -> now {100 * rate:.0f}%, {100 * (rate - before):+.0f} points)"
        last[play.name] = rate
        if args.json:
            print(json.dumps({**summary.to_json(), "last_success_rate": before}), flush=True)
        else:
            text = cli.format_summary(summary).splitlines()
            print("\n".join([text[0] + beside, *text[1:]]), flush=True)
