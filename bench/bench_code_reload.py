"""Live code latency: from an editor's save of a skill file to the first frame that runs the new code.

    python bench/bench_code_reload.py [--saves 100] [--browser] [--json]

Runs the live server (``workbench.ui.server.Workbench``, a real viser server on a free port) on
a play of 12 of our robots at 1x (60 frames a second): robot 0 runs a probe skill, the other 11
bench_sim's crowd of skills. Then it saves the probe's skill file ``--saves`` times, as an
editor does (a temp file beside it, then ``os.replace`` onto the real file), each time with a
new ``VERSION`` constant, 150-250 ms apart (jittered), and measures from just before the
``os.replace`` to:

- the probe's ``execute`` in the first frame that ran the new code (it stamps
  ``time.perf_counter()`` and the ``VERSION`` it ran with; a frame listener picks the stamp up):
  the headline figure (target: median <= 100 ms, p99 <= 250 ms);
- the watcher's report of the file (its thread), and the new code loaded and checked there
  (``CodeReloader.prepare`` returned), for where the time goes.

Prints one JSON line, then a table.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import random
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

from bench_live import BENCH_PLAY, browser, free_port, load_average, machine, make_workspace, percentile, wait_for

PROBE = "zz_code_probe"
PROBE_SKILL = '''"""The code reload benchmark's probe: drives back and forth; stamps when it runs which VERSION."""

from __future__ import annotations

import time
from dataclasses import dataclass

from workbench.api import Skill, param

VERSION = {version}


@dataclass(frozen=True)
class ZzCodeProbeParams:
    speed_mps: float = param(doc="drive speed", min=0.1, max=3.0, step=0.1)


class ZzCodeProbe(Skill):
    """Drives back and forth across the field; remembers when it ran and as which version."""

    Params = ZzCodeProbeParams
    used_version = -1
    ran_at_s = float("nan")

    def initialize(self) -> None:
        self.target_x = 2.0

    def execute(self) -> None:
        self.ran_at_s = time.perf_counter()
        self.used_version = VERSION
        me = self.me
        if abs(self.target_x - me.x) < 0.2:
            self.target_x = -self.target_x
        self.command.set_pose(self.target_x, me.y, 0.0)
        self.command.max_speed_mps = self.params.speed_mps
'''
PARAMS_TEXT = "# the code reload benchmark's probe\nspeed_mps: 1.5\n"


class Probe:
    """The frame listener: when the probe first runs the awaited version, note the times."""

    def __init__(self) -> None:
        self.awaited: int | None = None
        self.saved_at = 0.0
        self.done = threading.Event()
        self.to_run: list[float] = []
        self.to_report: list[float] = []
        self.to_prepared: list[float] = []
        self._reported = False

    def wrap(self, app: Any) -> None:
        watcher, inner = app.watcher, app.watcher._callback
        code_changed = app._code_changed

        def report(change: Any) -> None:
            if change.kind == "skills" and self.awaited is not None and not self._reported:
                self._reported = True
                self.to_report.append(time.perf_counter() - self.saved_at)
            inner(change)

        def prepared(paths: list[Path]) -> None:
            code_changed(paths)  # loads the file and submits the swap
            if self.awaited is not None:
                self.to_prepared.append(time.perf_counter() - self.saved_at)

        watcher._callback = report  # the watcher thread's report of the changed file
        app._code_changed = prepared

    def on_frame(self, session: Any) -> None:
        awaited = self.awaited
        if awaited is None:
            return
        skill = session.assignments[0].skill
        if skill.used_version == awaited:
            self.to_run.append(skill.ran_at_s - self.saved_at)
            self.awaited = None
            self.done.set()


def save(path: Path, version: int, probe: Probe) -> None:
    """An editor's atomic save of the new version; the probe notes the time just before the ``os.replace``."""
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(PROBE_SKILL.format(version=version))
    probe.awaited = version
    probe._reported = False
    probe.saved_at = time.perf_counter()
    os.replace(tmp, path)


def stats_ms(values_s: list[float]) -> dict[str, float]:
    ms = [v * 1000 for v in values_s] or [float("nan")]
    return {
        "median": round(statistics.median(ms), 2),
        "p90": round(percentile(ms, 0.90), 2),
        "p99": round(percentile(ms, 0.99), 2),
        "max": round(max(ms), 2),
        "min": round(min(ms), 2),
    }


def run(saves: int, *, with_browser: bool, seed: int = 1) -> dict[str, Any]:
    from bench_sim import play_text

    from workbench.ui.commands import Start
    from workbench.ui.server import Workbench, freeze_startup_objects
    from workbench.workspace import Workspace

    rng = random.Random(seed)
    with tempfile.TemporaryDirectory() as tmp:
        play = play_text(12, 0, "B").replace("skill: move_to_ball", f"skill: {PROBE}", 2)  # the play's and robot 0's
        root = make_workspace(
            Path(tmp) / "workspace",
            extra={
                f"skills/{PROBE}.py": PROBE_SKILL.format(version=0),
                f"params/{PROBE}.yaml": PARAMS_TEXT,
                f"plays/{BENCH_PLAY}.yaml": play,
            },
        )
        ws = Workspace(root)
        path = ws.skills_dir / f"{PROBE}.py"
        app = Workbench(ws, port=free_port(), play=BENCH_PLAY)
        app.notify = lambda *a, **k: None  # type: ignore[method-assign]  # no toasts to build for each save
        probe = Probe()
        app.start()
        freeze_startup_objects()  # as `workbench serve` does
        missed = 0
        try:
            with browser(app.url) if with_browser else contextlib.nullcontext():
                session = app.session
                assert session.assignments[0].skill.get_name() == PROBE
                assert len(session.skill_sets) == 12
                probe.wrap(app)
                session.add_frame_listener(lambda _frame, s=session: probe.on_frame(s))
                app.command(Start())
                wait_for(lambda: session.frame_number > 60, "running")
                load0 = load_average()
                for i in range(saves):
                    probe.done.clear()
                    save(path, i + 1, probe)
                    if not probe.done.wait(2.0):
                        missed += 1
                        probe.awaited = None
                    time.sleep(rng.uniform(0.15, 0.25))
                load1 = load_average()
                assert app.session is session and session.outcome is None
                frames = session.frame_number
        finally:
            app.stop()
    return {
        "case": "live code, os.replace of a skill file -> first frame running the new code",
        "saves": saves,
        "missed": missed,
        "to_skill_run_ms": stats_ms(probe.to_run),
        "to_watcher_report_ms": stats_ms(probe.to_report),
        "to_loaded_ms": stats_ms(probe.to_prepared),
        "target_median_ms": 100,
        "target_p99_ms": 250,
        "robots": 12,
        "frames": frames,
        "browser": with_browser,
        "load_avg": f"{load0} -> {load1}",
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--saves", type=int, default=100)
    parser.add_argument("--browser", action="store_true", help="a headless Chromium on the page too")
    parser.add_argument("--json", action="store_true", help="JSON line only")
    args = parser.parse_args()
    r = run(args.saves, with_browser=args.browser)
    print(json.dumps(r), flush=True)
    if args.json:
        return
    cmd = "python bench/bench_code_reload.py " + " ".join(sys.argv[1:])
    print(f"\n`{cmd.strip()}` · machine: {machine()} · load average {r['load_avg']}")
    print(
        f"{r['saves']} atomic saves of a skill file (temp file + os.replace), 150-250 ms apart, 12 robots at 1x "
        f"({'a headless Chromium connected' if args.browser else 'no browser'}); {r['missed']} not seen within 2 s\n"
    )
    print("| from os.replace to | median | p90 | p99 | max | target |")
    print("|---|---|---|---|---|---|")
    for label, key, target in (
        ("the new code's first run (execute)", "to_skill_run_ms", "median <= 100, p99 <= 250"),
        ("the watcher's report (its thread)", "to_watcher_report_ms", ""),
        ("the new code loaded and checked (watcher thread)", "to_loaded_ms", ""),
    ):
        s = r[key]
        print(f"| {label} | {s['median']} ms | {s['p90']} ms | {s['p99']} ms | {s['max']} ms | {target} |")


if __name__ == "__main__":
    main()
