"""Memory of the live server over a long session: resident memory growth after the first minute.

    python bench/bench_memory.py [--minutes 30] [--no-browser] [--json]

Starts the live server (``workbench.ui.server.Workbench``) in a child process on a play with
12 of our robots running skills (bench_sim's crowd), which times out after ``--play-s``
simulated seconds and is started again at once, over and over, at 1x. A headless Chromium
(800x600) shows the Skills tab (the live state panel) the whole time, and the plot shows
three series, so the panels' traffic runs as in use. Every 10 s it reads the child's resident
memory (VmRSS in /proc/<pid>/status). Reports RSS at 1 minute and at the end, the growth
after the first minute in % (target <= 5 %), and the trend (a least-squares line through the
samples after the first minute, in MB per hour).

Prints one JSON line per sample and one for the result, then a table.
"""

from __future__ import annotations

import argparse
import json
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from bench_live import BENCH_PLAY, browser, free_port, load_average, machine, make_workspace, pick_plot_series

SAMPLE_S = 10.0


def rss_mb(pid: int) -> float:
    text = Path(f"/proc/{pid}/status").read_text()
    m = re.search(r"VmRSS:\s+(\d+) kB", text)
    assert m, text
    return int(m.group(1)) / 1024


def child(workspace: Path, port: int) -> None:
    """The server process: the Workbench, started again whenever its play ends."""
    from workbench.ui.commands import Start
    from workbench.ui.server import Workbench, freeze_startup_objects
    from workbench.workspace import Workspace

    app = Workbench(Workspace(workspace), port=port, play=BENCH_PLAY)
    app.start()
    freeze_startup_objects()  # as `workbench serve` does
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    pick_plot_series(app)
    app.command(Start())
    print(f"URL {app.url}", flush=True)
    runs = 0
    ended: object = None
    while not stop.wait(0.1):
        s = app.session
        if s is not None and s.outcome is not None and not app.running and s is not ended:
            ended = s
            runs += 1
            app.command(Start())  # a new run of the play (the recorder starts over)
    print(f"RUNS {runs}", flush=True)
    app.stop()


def trend_mb_per_h(samples: list[tuple[float, float]]) -> float:
    n = len(samples)
    if n < 2:
        return 0.0
    mt = sum(t for t, _ in samples) / n
    mr = sum(r for _, r in samples) / n
    var = sum((t - mt) ** 2 for t, _ in samples)
    cov = sum((t - mt) * (r - mr) for t, r in samples)
    return cov / var * 3600 if var else 0.0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=30.0)
    parser.add_argument("--play-s", type=float, default=20.0, help="the play's timeout (simulated s)")
    parser.add_argument("--no-browser", action="store_true")
    parser.add_argument("--json", action="store_true", help="JSON lines only")
    parser.add_argument("--child", nargs=2, metavar=("WORKSPACE", "PORT"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(Path(args.child[0]), int(args.child[1]))
        return
    with tempfile.TemporaryDirectory() as tmp:
        root = make_workspace(Path(tmp) / "workspace", timeout_s=args.play_s)
        port = free_port()
        proc = subprocess.Popen(
            [sys.executable, __file__, "--child", str(root), str(port)],
            stdout=subprocess.PIPE,
            text=True,
            cwd=Path(__file__).parent,
        )
        assert proc.stdout is not None
        seen = []
        while (line := proc.stdout.readline()) and not line.startswith("URL "):
            seen.append(line)  # viser's banner
        if not line:
            proc.kill()
            raise SystemExit("the server did not start:\n" + "".join(seen))
        url = line.split()[1]
        samples: list[tuple[float, float]] = []
        try:
            cm = browser(url) if not args.no_browser else None
            page = cm.__enter__() if cm is not None else None
            try:
                t0 = time.monotonic()
                end = t0 + args.minutes * 60
                next_at = t0
                while True:
                    now = time.monotonic()
                    if now >= next_at:
                        r = rss_mb(proc.pid)
                        samples.append((now - t0, r))
                        sample = {"t_s": round(now - t0, 1), "rss_mb": round(r, 1), "load_avg": load_average()}
                        print(json.dumps(sample), flush=True)
                        next_at += SAMPLE_S
                    if now >= end:
                        break
                    if page is not None:
                        page.wait_for_timeout(min(1000, max(next_at - now, 0.0) * 1000))  # keeps playwright served
                    else:
                        time.sleep(max(min(next_at, end) - now, 0.0))
                shown = page.locator("tr", has_text="timer s").count() if page is not None else 0
            finally:
                if cm is not None:
                    cm.__exit__(None, None, None)
        finally:
            proc.send_signal(signal.SIGTERM)
            out, _ = proc.communicate(timeout=30)
        runs = int(m.group(1)) if (m := re.search(r"RUNS (\d+)", out or "")) else -1
    after = [(t, r) for t, r in samples if t >= 60.0 - 1e-6]
    at_1min = after[0][1] if after else samples[0][1]
    at_end = samples[-1][1]
    growth = (at_end - at_1min) / at_1min * 100
    result = {
        "case": "live server RSS",
        "minutes": args.minutes,
        "runs_of_the_play": runs,
        "play_s": args.play_s,
        "browser": not args.no_browser,
        "state_table_rows_shown": shown,
        "rss_start_mb": round(samples[0][1], 1),
        "rss_1min_mb": round(at_1min, 1),
        "rss_end_mb": round(at_end, 1),
        "rss_max_mb": round(max(r for _, r in samples), 1),
        "growth_after_1min_pct": round(growth, 2),
        "trend_mb_per_h": round(trend_mb_per_h(after), 2),
        "target_growth_pct": 5.0,
        "load_avg_end": load_average(),
        "samples": len(samples),
    }
    print(json.dumps(result), flush=True)
    if args.json:
        return
    cmd = "python bench/bench_memory.py " + " ".join(sys.argv[1:])
    print(f"\n`{cmd.strip()}` · machine: {machine()} · load average at the end {result['load_avg_end']}")
    print(
        f"12 robots running skills, the play restarted every {args.play_s:g} s ({runs} runs), "
        f"{'a headless Chromium on the Skills tab' if not args.no_browser else 'no browser'}, plot of 3 series\n"
    )
    print("| RSS at 1 min | RSS at the end | max | growth after 1 min | trend | target |")
    print("|---|---|---|---|---|---|")
    print(
        f"| {at_1min:.1f} MB | {at_end:.1f} MB | {result['rss_max_mb']} MB | {growth:+.2f} % | "
        f"{result['trend_mb_per_h']:+.2f} MB/h | <= 5 % |"
    )


if __name__ == "__main__":
    main()
