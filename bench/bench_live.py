"""Live view cost: server time per frame on the scene and panels, and the loop's steadiness.

    python bench/bench_live.py [--seconds 60] [--no-browser] [--browser-nice N] [--json]

Runs the live server (``workbench.ui.server.Workbench``, a real viser server on a free port)
on a play with 12 of our robots, all running skills (bench_sim's crowd: move_to_ball,
intercept_ball, simple_kick, dribble_point in turn), the ball, destinations, every debug
overlay on, at 1x (60 frames a second), with a real headless Chromium (800x600) showing the
Skills tab (the live state panel). For ``--seconds`` it measures:

- the server's time on the view each frame: ``FieldScene.update`` (inside ``server.atomic()``,
  as the loop calls it), the panel refresh (10 Hz, in five parts on consecutive frames:
  status and validations, the state table in three slices of the robots, the plot) and the
  plot's per-frame sample, summed per simulated frame: mean and 99th percentile in
  wall ms, and in thread CPU ms (``time.thread_time``: other processes on the machine do not
  count) (target: scene + panels <= 2 ms a frame);
- the loop rate: frames simulated per wall second over the run against 60, and the worst
  1-second window (target: 60 Hz within 1 %); for the longest gaps between two frames, the
  CPU the loop thread and the whole process used in them (little: the process was waiting for
  a core, not working).

Chromium raises its own display threads to nice -8 where it may (as root): on a small machine
the browser then runs ahead of the server. ``--browser-nice`` sets them back (0) or lower.

Prints one JSON line per result, then a table. The helpers here (a workspace with the bench
play, a Chromium on the page) are shared with bench_reload.py and bench_memory.py.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import platform
import shutil
import socket
import statistics
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from bench_sim import play_text  # the same crowd of skill robots as the speed benchmark

REPO = Path(__file__).resolve().parents[1]
BENCH_PLAY = "bench_crowd_12"
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


# ----- shared helpers --------------------------------------------------------------------


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def machine() -> str:
    return f"{platform.machine()}, Python {platform.python_version()}, {os.cpu_count()} cores"


def load_average() -> str:
    return " ".join(f"{v:.2f}" for v in os.getloadavg())


def percentile(values: list[float], q: float) -> float:
    """The ``q`` quantile (0-1) by the nearest rank; nan for no values."""
    if not values:
        return math.nan
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, max(0, math.ceil(q * len(ordered)) - 1))]


def make_workspace(root: Path, *, timeout_s: float = 3600, extra: dict[str, str] | None = None) -> Path:
    """A copy of the repo's skills/, params/, plays/ in ``root``, plus the 12-robot bench play."""
    for sub in ("skills", "params", "plays"):
        shutil.copytree(REPO / sub, root / sub, ignore=shutil.ignore_patterns("__pycache__"))
    text = play_text(12, 0, "B").replace("timeout_s: 3600", f"timeout_s: {timeout_s:g}")
    (root / "plays" / f"{BENCH_PLAY}.yaml").write_text(text)
    for rel, content in (extra or {}).items():
        (root / rel).write_text(content)
    return root


@contextlib.contextmanager
def browser(url: str, *, tab: str | None = "Skills") -> Iterator[Any]:
    """A headless Chromium (800x600) on ``url``, the panel usable, ``tab`` shown; yields the page."""
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as profile, sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(
            profile,
            executable_path=CHROMIUM,
            headless=True,
            args=CHROMIUM_ARGS,
            viewport={"width": 800, "height": 600},
        )
        try:
            page = ctx.pages[0] if ctx.pages else ctx.new_page()
            page.set_default_timeout(60_000)
            page.goto(url)
            page.get_by_role("button", name="Start").wait_for()
            if tab is not None:
                page.get_by_role("tab", name=tab).click()
            yield page
        finally:
            ctx.close()


def renice_children(nice: int) -> int:
    """Set every thread of our child processes (the Chromium we launched) to ``nice``; how many.

    Chromium raises its display threads to nice -8 where it may (as root): on a small machine
    the browser then runs ahead of the server it shows.
    """
    me, count = os.getpid(), 0
    parents: dict[int, int] = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        with contextlib.suppress(OSError, ValueError, IndexError):
            fields = stat.read_text().rsplit(")", 1)[1].split()
            parents[int(stat.parent.name)] = int(fields[1])
    for pid in parents:
        p = pid
        while p > 1 and p != me:
            p = parents.get(p, 0)
        if p != me or pid == me:
            continue
        for task in Path(f"/proc/{pid}/task").glob("[0-9]*"):
            with contextlib.suppress(OSError):
                os.setpriority(os.PRIO_PROCESS, int(task.name), nice)
                count += 1
    return count


def wait_for(pred: Callable[[], Any], what: str, bound_s: float = 30.0) -> Any:
    deadline = time.monotonic() + bound_s
    while not (value := pred()):
        if time.monotonic() > deadline:
            raise RuntimeError(f"not within {bound_s} s: {what}")
        time.sleep(0.01)
    return value


def pick_plot_series(app: Any, count: int = 3) -> list[str]:
    """Plot some series (as a user would) so the plot's data goes out at the panel rate too."""
    plot = app.plot
    wait_for(lambda: len(plot.known) > count and all(len(p.options) > 1 for p in plot.pickers), "plot series known")
    names = ["ball speed m/s", *[k for k in plot.known if k.startswith("r0 ")]][:count]
    for picker, name in zip(plot.pickers, names, strict=False):
        picker.value = name
    return names


# ----- instrumenting the live server -----------------------------------------------------


class ViewTimer:
    """Wraps the server's view calls; sums their wall and thread CPU time per simulated frame."""

    def __init__(self, app: Any) -> None:
        self.app = app
        self.wall: dict[int, float] = {}
        self.cpu: dict[int, float] = {}
        self.calls: dict[str, list[tuple[float, float]]] = {
            "scene": [],
            "panels": [],
            "panel part 0 (status, validations, timeline)": [],
            "panel part 1 (skill state table, sent)": [],
            "panel part 2 (plot, from the live history)": [],
            "live_frame": [],  # the live Frame, built once a pass for the scene and panels
        }
        self._depth = 0  # a timed call inside another (live_frame inside panels) counts once a frame
        self.frame_times: list[float] = []
        self.frame_cpu: list[float] = []
        self.frame_process_cpu: list[float] = []
        self.on = False
        self._wrap(app.scene, "update", "scene")
        self._wrap(app, "_refresh_panels", "panels")
        self._wrap(app, "_live", "live_frame")
        self._atomic = app.server.atomic
        app.server.atomic = self._timed_atomic  # the scene's messages are flushed as the block ends

    def _wrap(self, obj: Any, name: str, kind: str) -> None:
        inner = getattr(obj, name)

        def timed(*args: Any, **kwargs: Any) -> Any:
            if not self.on:
                return inner(*args, **kwargs)
            w0, c0 = time.perf_counter(), time.thread_time()
            self._depth += 1
            try:
                return inner(*args, **kwargs)
            finally:
                self._depth -= 1
                w, c = time.perf_counter() - w0, time.thread_time() - c0
                if self._depth:  # inside another timed call: its time is in that one's already
                    self.calls[kind].append((w, c))
                else:
                    self._add(kind, w, c)
                parts = args[1] if len(args) > 1 else None
                if kind == "panels" and isinstance(parts, range) and len(parts) == 1:
                    name = next(k for k in self.calls if k.startswith(f"panel part {parts[0]} "))
                    self.calls[name].append((w, c))

        setattr(obj, name, timed)

    @contextlib.contextmanager
    def _timed_atomic(self) -> Iterator[None]:
        if not self.on:
            with self._atomic():
                yield
            return
        # Time entering and leaving the block; the scene update inside is timed on its own.
        w0, c0 = time.perf_counter(), time.thread_time()
        cm = self._atomic()
        cm.__enter__()
        w1, c1 = time.perf_counter(), time.thread_time()
        try:
            yield
        finally:
            w2, c2 = time.perf_counter(), time.thread_time()
            cm.__exit__(None, None, None)
            w3, c3 = time.perf_counter(), time.thread_time()
            self._add("scene", (w1 - w0) + (w3 - w2), (c1 - c0) + (c3 - c2), count=False)

    def _add(self, kind: str, wall_s: float, cpu_s: float, *, count: bool = True) -> None:
        s = self.app.session
        frame = s.frame_number if s is not None else -1
        self.wall[frame] = self.wall.get(frame, 0.0) + wall_s
        self.cpu[frame] = self.cpu.get(frame, 0.0) + cpu_s
        if count:
            self.calls[kind].append((wall_s, cpu_s))
        elif self.calls[kind]:  # the atomic block's own cost belongs to the scene update in it
            w, c = self.calls[kind][-1]
            self.calls[kind][-1] = (w + wall_s, c + cpu_s)

    def on_frame(self, _frame: Any) -> None:
        if self.on:
            self.frame_times.append(time.perf_counter())
            self.frame_cpu.append(time.thread_time())  # the loop thread's: was a long gap work or waiting?
            self.frame_process_cpu.append(time.process_time())  # ...and this process's other threads?


def frame_rate(times: list[float]) -> tuple[float, float]:
    """Frames per second over ``times`` (one stamp a frame), and the worst whole 1-second window."""
    if len(times) < 2:
        return math.nan, math.nan
    total = (len(times) - 1) / (times[-1] - times[0])
    worst = math.inf
    j = 0
    for i, t in enumerate(times):  # windows starting at each frame, while a whole second remains
        if t + 1.0 > times[-1]:
            break
        while j < len(times) and times[j] < t + 1.0:
            j += 1
        worst = min(worst, j - i)
    return total, worst


def ms_stats(values_s: list[float]) -> dict[str, float]:
    ms = [v * 1000 for v in values_s]
    return {
        "mean": round(statistics.fmean(ms), 3) if ms else math.nan,
        "p99": round(percentile(ms, 0.99), 3),
        "max": round(max(ms), 3) if ms else math.nan,
    }


def run(seconds: float, *, with_browser: bool, browser_nice: int | None = None) -> list[dict[str, Any]]:
    from workbench.ui.commands import Start
    from workbench.ui.server import Workbench, freeze_startup_objects
    from workbench.workspace import Workspace

    with tempfile.TemporaryDirectory() as tmp:
        ws = Workspace(make_workspace(Path(tmp) / "workspace"))
        app = Workbench(ws, port=free_port(), play=BENCH_PLAY)
        timer = ViewTimer(app)
        app.start()
        freeze_startup_objects()  # as `workbench serve` does
        try:
            with browser(app.url) if with_browser else contextlib.nullcontext() as page:
                if page is not None:
                    page.locator("tr", has_text="timer s").first.wait_for()
                    if browser_nice is not None:
                        renice_children(browser_nice)
                plotted = pick_plot_series(app)
                app.command(Start())
                wait_for(lambda: app.session.frame_number > 60, "running")
                app.session.add_frame_listener(timer.on_frame)
                load0 = load_average()
                time.sleep(2.0)  # settle: the browser's first frames of the running field
                timer.on = True
                time.sleep(seconds)
                timer.on = False
                load1 = load_average()
                if page is not None:  # still connected and showing the live table
                    assert page.locator("tr", has_text="timer s").count() > 0
                clients = len(app.server.get_clients())
                session = app.session
                assert session.outcome is None, "the bench play must not end"
                robots, drawn = len(session.robot_list), app.shown_fps
        finally:
            app.stop()
    frames = sorted(f for f in timer.wall if f >= 0)
    per_frame_wall = [timer.wall[f] for f in frames]
    per_frame_cpu = [timer.cpu[f] for f in frames]
    fps, worst = frame_rate(timer.frame_times)
    common = {
        "robots": robots,
        "browser_clients": clients,
        "browser_nice": browser_nice,
        "seconds": seconds,
        "load_avg": f"{load0} -> {load1}",
        "plotted": plotted,
    }
    results = [
        {
            "case": "view per frame (scene + panels + plot sample)",
            "wall_ms": ms_stats(per_frame_wall),
            "cpu_ms": ms_stats(per_frame_cpu),
            "frames": len(frames),
            "target_ms": 2.0,
        }
        | common,
    ]
    for kind, calls in timer.calls.items():
        results.append(
            {
                "case": f"{kind} per call",
                "calls": len(calls),
                "wall_ms": ms_stats([w for w, _ in calls]),
                "cpu_ms": ms_stats([c for _, c in calls]),
            }
            | common
        )
    times, cpu, pcpu = timer.frame_times, timer.frame_cpu, timer.frame_process_cpu
    gaps = sorted(
        ((times[i + 1] - times[i], cpu[i + 1] - cpu[i], pcpu[i + 1] - pcpu[i]) for i in range(len(times) - 1)),
        reverse=True,
    )
    results.append(
        {
            "case": "loop rate",
            "frames_per_s": round(fps, 2),
            "worst_1s_window_frames": worst,
            "longest_gaps_ms": [round(g * 1000, 1) for g, _, _ in gaps[:5]],
            "loop_cpu_in_those_gaps_ms": [round(c * 1000, 1) for _, c, _ in gaps[:5]],
            "process_cpu_in_those_gaps_ms": [round(p * 1000, 1) for _, _, p in gaps[:5]],
            "target_frames_per_s": 60,
            "within_1pct": bool(fps >= 59.4 and worst >= 59.4),
            "scene_draws_per_s": round(drawn, 1),
        }
        | common
    )
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=60.0, help="measured wall time")
    parser.add_argument("--no-browser", action="store_true", help="no Chromium connected")
    parser.add_argument("--browser-nice", type=int, help="renice every Chromium thread to this (it raises its own)")
    parser.add_argument("--json", action="store_true", help="JSON lines only")
    args = parser.parse_args()
    results = run(args.seconds, with_browser=not args.no_browser, browser_nice=args.browser_nice)
    for r in results:
        print(json.dumps(r), flush=True)
    if args.json:
        return
    cmd = "python bench/bench_live.py " + " ".join(sys.argv[1:])
    print(f"\n`{cmd.strip()}` · machine: {machine()} · load average {results[0]['load_avg']}")
    nice = f" reniced to {args.browser_nice}" if args.browser_nice is not None else ""
    print(
        f"12 robots running skills, debug drawing on, {results[0]['browser_clients']} headless Chromium "
        f"(800x600){nice} on the Skills tab, plot of 3 series, 1x\n"
    )
    print("| what | mean ms (wall) | p99 ms (wall) | mean ms (CPU) | p99 ms (CPU) | target |")
    print("|---|---|---|---|---|---|")
    for r in results[:-1]:
        target = f"<= {r['target_ms']} ms" if "target_ms" in r else ""
        w, c = r["wall_ms"], r["cpu_ms"]
        print(f"| {r['case']} | {w['mean']} | {w['p99']} | {c['mean']} | {c['p99']} | {target} |")
    lr = results[-1]
    print(
        f"\n| loop | frames/s | worst 1 s window | longest gaps between frames | target |\n|---|---|---|---|---|\n"
        f"| 1x, {lr['seconds']:g} s | {lr['frames_per_s']} | {lr['worst_1s_window_frames']} frames | "
        f"{', '.join(f'{g:g}' for g in lr['longest_gaps_ms'])} ms (loop thread CPU in them: "
        f"{', '.join(f'{c:g}' for c in lr['loop_cpu_in_those_gaps_ms'])} ms; whole process: "
        f"{', '.join(f'{c:g}' for c in lr['process_cpu_in_those_gaps_ms'])} ms) | 60 within 1 % |"
    )


if __name__ == "__main__":
    main()
