"""Hot reload latency: from an editor's save of a params file to the first frame that uses it.

    python bench/bench_reload.py [--edits 200] [--browser] [--json]

Runs the live server (``workbench.ui.server.Workbench``, a real viser server on a free port) on
a play of 12 of our robots at 1x (60 frames a second): robot 0 runs a probe skill that drives
at its ``speed_mps`` param, the other 11 bench_sim's crowd of skills. Then it saves the probe's
params file ``--edits`` times, as an editor does (a temp file beside it, then ``os.replace``
onto the real file), each time with a new ``speed_mps``, 100-150 ms apart (jittered), and
measures from just before the ``os.replace`` to:

- the probe skill's ``execute`` in the first frame that ran with the new value (it stamps
  ``time.perf_counter()`` and the value it read; a frame listener picks the stamp up): the
  headline figure (target: median <= 20 ms, p99 <= 50 ms);
- the start of that frame (``Session.step`` called), for comparison.

Prints one JSON line per result, then a table.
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

PROBE = "zz_reload_probe"
PROBE_SKILL = '''"""The reload benchmark's probe: drives at its speed and stamps when it reads it."""

from __future__ import annotations

import time
from dataclasses import dataclass

from workbench.api import Skill, param


@dataclass(frozen=True)
class ZzReloadProbeParams:
    speed_mps: float = param(doc="drive speed", min=0.1, max=3.0, step=0.001)


class ZzReloadProbe(Skill):
    """Drives back and forth across the field at ``speed_mps``; remembers when it read it."""

    Params = ZzReloadProbeParams
    used_speed_mps = float("nan")
    ran_at_s = float("nan")

    def initialize(self) -> None:
        self.target_x = 2.0

    def execute(self) -> None:
        self.ran_at_s = time.perf_counter()
        self.used_speed_mps = self.params.speed_mps
        me = self.me
        if abs(self.target_x - me.x) < 0.2:
            self.target_x = -self.target_x
        self.command.set_pose(self.target_x, me.y, 0.0)
        self.command.max_speed_mps = self.used_speed_mps
'''
PARAMS_TEXT = "# the reload benchmark's probe\nspeed_mps: {value:.3f}   # rewritten by bench/bench_reload.py\n"


class Probe:
    """The frame listener: when the probe first runs with the awaited value, note the times."""

    def __init__(self, app: Any) -> None:
        self.app = app
        self.awaited: float | None = None
        self.saved_at = 0.0
        self.frame_started = 0.0
        self.done = threading.Event()
        self.to_run: list[float] = []
        self.to_frame: list[float] = []
        self.to_report: list[float] = []
        self._reported = False

    def wrap_watcher(self, watcher: Any) -> None:
        inner = watcher._callback

        def report(change: Any) -> None:
            if self.awaited is not None and not self._reported:
                self._reported = True
                self.to_report.append(time.perf_counter() - self.saved_at)
            inner(change)

        watcher._callback = report  # the watcher thread's report of the changed file

    def wrap_step(self, session: Any) -> None:
        inner = session.step

        def step() -> None:
            self.frame_started = time.perf_counter()
            inner()

        session.step = step  # the loop calls session.step(): stamp the start of each frame

    def on_frame(self, session: Any) -> None:
        awaited = self.awaited
        if awaited is None:
            return
        skill = session.assignments[0].skill
        if skill.used_speed_mps == awaited:
            self.to_run.append(skill.ran_at_s - self.saved_at)
            self.to_frame.append(self.frame_started - self.saved_at)
            self.awaited = None
            self.done.set()


def save(path: Path, value: float, probe: Probe) -> None:
    """An editor's atomic save of ``value``; the probe notes the time just before the ``os.replace``."""
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(PARAMS_TEXT.format(value=value))
    probe.awaited = value
    probe._reported = False
    probe.saved_at = time.perf_counter()
    os.replace(tmp, path)


def stats_ms(values_s: list[float]) -> dict[str, float]:
    ms = [v * 1000 for v in values_s]
    return {
        "median": round(statistics.median(ms), 2),
        "p90": round(percentile(ms, 0.90), 2),
        "p99": round(percentile(ms, 0.99), 2),
        "max": round(max(ms), 2),
        "min": round(min(ms), 2),
    }


def run(edits: int, *, with_browser: bool, seed: int = 1) -> dict[str, Any]:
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
                f"skills/{PROBE}.py": PROBE_SKILL,
                f"params/{PROBE}.yaml": PARAMS_TEXT.format(value=1.0),
                f"plays/{BENCH_PLAY}.yaml": play,
            },
        )
        ws = Workspace(root)
        path = ws.params_dir / f"{PROBE}.yaml"
        app = Workbench(ws, port=free_port(), play=BENCH_PLAY)
        probe = Probe(app)
        app.start()
        freeze_startup_objects()  # as `workbench serve` does
        missed = 0
        try:
            with browser(app.url) if with_browser else contextlib.nullcontext():
                session = app.session
                assert session.assignments[0].skill.get_name() == PROBE
                probe.wrap_step(session)
                probe.wrap_watcher(app.watcher)
                session.add_frame_listener(lambda _frame, s=session: probe.on_frame(s))
                app.command(Start())
                wait_for(lambda: session.frame_number > 60, "running")
                load0 = load_average()
                for i in range(edits):
                    value = round(1.0 + 0.001 * (i + 1), 3)  # a new value every time
                    probe.done.clear()
                    save(path, value, probe)
                    if not probe.done.wait(2.0):
                        missed += 1
                        probe.awaited = None
                    time.sleep(rng.uniform(0.10, 0.15))
                load1 = load_average()
                assert app.session is session and session.outcome is None
        finally:
            app.stop()
    return {
        "case": "hot reload, os.replace -> first frame using the value",
        "edits": edits,
        "missed": missed,
        "to_skill_run_ms": stats_ms(probe.to_run),
        "to_frame_start_ms": stats_ms(probe.to_frame),
        "to_watcher_report_ms": stats_ms(probe.to_report),
        "target_median_ms": 20,
        "target_p99_ms": 50,
        "robots": 12,
        "browser": with_browser,
        "load_avg": f"{load0} -> {load1}",
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--edits", type=int, default=200)
    parser.add_argument("--browser", action="store_true", help="a headless Chromium on the page too")
    parser.add_argument("--json", action="store_true", help="JSON lines only")
    args = parser.parse_args()
    r = run(args.edits, with_browser=args.browser)
    print(json.dumps(r), flush=True)
    if args.json:
        return
    cmd = "python bench/bench_reload.py " + " ".join(sys.argv[1:])
    print(f"\n`{cmd.strip()}` · machine: {machine()} · load average {r['load_avg']}")
    print(
        f"{r['edits']} atomic saves (temp file + os.replace), 100-150 ms apart, 12 robots at 1x "
        f"({'a headless Chromium connected' if args.browser else 'no browser'}); {r['missed']} not seen within 2 s\n"
    )
    print("| from os.replace to | median | p90 | p99 | max | target |")
    print("|---|---|---|---|---|---|")
    for label, key, target in (
        ("the skill's run with the new value", "to_skill_run_ms", "median <= 20, p99 <= 50"),
        ("the start of that frame", "to_frame_start_ms", ""),
        ("the watcher's report (its thread)", "to_watcher_report_ms", ""),
    ):
        s = r[key]
        print(f"| {label} | {s['median']} ms | {s['p90']} ms | {s['p99']} ms | {s['max']} ms | {target} |")


if __name__ == "__main__":
    main()
