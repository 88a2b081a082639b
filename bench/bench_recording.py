"""Recording cost: time per frame to record, file size of a minute, memory of the ring buffer.

    python bench/bench_recording.py [--seconds 60] [--json]

Runs a play with 12 of our robots, each running a skill (move_to_ball, intercept_ball,
simple_kick, dribble_point in turn, so the skill panel, Destinations and debug drawing are all
busy), and a 6 v 6 play (6 of ours running skills, 6 opponents), for ``--seconds`` of simulated
time at 60 Hz, with perfect and with realistic vision. For each it measures:

- what recording costs the frame loop (``record_cpu_ms_per_frame_mean``; target <= 0.2 ms with
  12 robots): the thread CPU time of a recorded session's step less that of the same play and
  seed unrecorded, stepped alternately frame by frame (the same work but for the recording:
  the frame's every part, the panel's skill rows among them, and the recorder keeping it),
  garbage collection included; the recorder's frame listener alone (``listener_*``, timed by
  listeners on either side of it: mean, 99th percentile, wall median) and the garbage
  collector's time during the run (per frame, and its longest pause);
- the MCAP file of the whole run (target: a minute of 12 robots in a few MB) and the time to
  save and to load it;
- the memory the recorder keeps, scaled to its 120 s ring buffer.

Prints one JSON line per case, then a table (with --json only the JSON lines).
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import platform
import statistics
import tempfile
import time
import timeit
import tracemalloc
from pathlib import Path

from bench_sim import play_text  # the same crowd of skill robots as the speed benchmark

from workbench.plays.play import load_play
from workbench.recording import Recorder, load_recording
from workbench.runtime.runner import Session
from workbench.runtime.vision import VisionPreset
from workbench.workspace import Workspace

REPO = Path(__file__).resolve().parents[1]
TARGET_MS_PER_FRAME = 0.2
TARGET_MB_PER_MINUTE = 5.0  # "a few MB"


def make_session(ws: Workspace, ours: int, theirs: int, vision: VisionPreset, tmp: Path) -> Session:
    path = tmp / f"bench_recording_{ours}_{theirs}.yaml"
    path.write_text(play_text(ours, theirs, "B"))
    play = load_play(path, skill_names=set(ws.skills().classes))
    return Session(ws, play, seed=1, vision=vision)


def measure(ws: Workspace, ours: int, theirs: int, vision: VisionPreset, seconds: float, tmp: Path) -> dict:
    session = make_session(ws, ours, theirs, vision, tmp)
    frames = round(seconds / session.frame_dt_s)
    recorder = Recorder(max_duration_s=max(120.0, seconds + 1.0))
    costs_ns: list[int] = []
    cpu_ns: list[int] = []
    started = [0, 0]
    wall, cpu = time.perf_counter_ns, time.thread_time_ns

    def before(_frame: object) -> None:
        started[0] = wall()
        started[1] = cpu()

    def after(_frame: object) -> None:
        cpu_ns.append(cpu() - started[1])
        costs_ns.append(wall() - started[0])

    session.add_frame_listener(before)
    recorder.attach(session)
    session.add_frame_listener(after)
    pauses: list[float] = []
    gc_started = [0.0]

    def on_gc(phase: str, _info: dict) -> None:
        if phase == "start":
            gc_started[0] = time.perf_counter()
        else:
            pauses.append(time.perf_counter() - gc_started[0])

    gc.collect()
    gc.callbacks.append(on_gc)
    t0 = time.perf_counter()
    plain = make_session(ws, ours, theirs, vision, tmp)  # the same run, not recorded
    plain_cpu_ns: list[int] = []
    step_cpu_ns: list[int] = []
    for _ in range(frames):
        c = cpu()
        plain.step()
        c2 = cpu()
        session.step()
        step_cpu_ns.append(cpu() - c2)
        plain_cpu_ns.append(c2 - c)
    step_s = time.perf_counter() - t0
    gc.callbacks.remove(on_gc)
    # The empty listener pair alone, to subtract its own cost.
    for _ in range(2000):
        before(session)
        after(session)
    wall_overhead_ns = statistics.median(costs_ns[-2000:])
    cpu_overhead_ns = statistics.median(cpu_ns[-2000:])
    del costs_ns[-2000:], cpu_ns[-2000:]
    ms = sorted((c - wall_overhead_ns) / 1e6 for c in costs_ns)
    cpu_ms = sorted((c - cpu_overhead_ns) / 1e6 for c in cpu_ns)

    path = tmp / f"minute_{ours}_{theirs}_{vision.value}.mcap"
    t0 = time.perf_counter()
    recorder.save(path)
    save_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    loaded = load_recording(path)
    load_s = time.perf_counter() - t0
    assert len(loaded) == len(recorder) == frames
    t0 = time.perf_counter()
    for i in range(0, frames, max(1, frames // 200)):
        loaded.frame(i)
    frame_ms = (time.perf_counter() - t0) * 1000 / len(range(0, frames, max(1, frames // 200)))
    size_mb = path.stat().st_size / 1e6
    return {
        "case": f"{ours} ours with skills + {theirs} theirs",
        "robots": ours + theirs,
        "vision": vision.value,
        "frames": frames,
        "record_cpu_ms_per_frame_mean": round(
            (statistics.fmean(step_cpu_ns) - statistics.fmean(plain_cpu_ns)) / 1e6, 4),
        "step_cpu_ms_per_frame_unrecorded": round(statistics.fmean(plain_cpu_ns) / 1e6, 4),
        "listener_ms_per_frame_median": round(ms[len(ms) // 2], 4),
        "listener_cpu_ms_per_frame_mean": round(statistics.fmean(cpu_ms), 4),
        "listener_cpu_ms_per_frame_p99": round(cpu_ms[int(len(cpu_ms) * 0.99)], 4),
        "gc_ms_per_frame": round(sum(pauses) * 1000 / frames, 4),
        "gc_max_pause_ms": round(max(pauses, default=0.0) * 1000, 2),
        "step_ms_per_frame": round(step_s * 1000 / frames, 4),
        "file_mb": round(size_mb, 3),
        "file_mb_per_minute": round(size_mb * 60.0 / seconds, 3),
        "save_s": round(save_s, 3),
        "load_s": round(load_s, 3),
        "read_frame_ms": round(frame_ms, 4),
        "target_ms_per_frame": TARGET_MS_PER_FRAME,
        "target_mb_per_minute": TARGET_MB_PER_MINUTE,
    }


def buffer_memory_mb(ws: Workspace, ours: int, theirs: int, tmp: Path, seconds: float = 10.0) -> float:
    """Memory the recorder keeps for ``seconds``, scaled to a full 120 s ring buffer."""
    session = make_session(ws, ours, theirs, VisionPreset.REALISTIC, tmp)
    for _ in range(30):
        session.step()
    recorder = Recorder()
    gc.collect()
    tracemalloc.start()
    base = tracemalloc.get_traced_memory()[0]
    recorder.attach(session)
    frames = round(seconds / session.frame_dt_s)
    for _ in range(frames):
        session.step()
    gc.collect()
    kept = tracemalloc.get_traced_memory()[0] - base
    tracemalloc.stop()
    return kept / frames * recorder.capacity / 1e6


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=60.0, help="simulated seconds per case (default 60)")
    parser.add_argument("--json", action="store_true", help="only the JSON lines")
    args = parser.parse_args()
    ws = Workspace(REPO)
    rows = []
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        for ours, theirs in ((12, 0), (6, 6)):
            for vision in (VisionPreset.PERFECT, VisionPreset.REALISTIC):
                row = measure(ws, ours, theirs, vision, args.seconds, tmp)
                row["python"] = platform.python_version()
                print(json.dumps(row), flush=True)
                rows.append(row)
        memory = {
            "case": "12 ours with skills, realistic vision",
            "buffer_mb_120s": round(buffer_memory_mb(ws, 12, 0, tmp), 1),
        }
        print(json.dumps(memory), flush=True)
    if args.json:
        return
    print()
    head = (
        f"{'case':34s} {'vision':9s} {'record ms/fr':>12s} {'step ms':>7s} {'listener':>8s} {'p99':>7s} "
        f"{'gc ms/fr':>8s} {'gc max':>7s} {'MB/min':>7s} {'save s':>7s} {'load s':>7s}"
    )
    print(head)
    print("-" * len(head))
    for r in rows:
        print(
            f"{r['case']:34s} {r['vision']:9s} {r['record_cpu_ms_per_frame_mean']:12.4f} "
            f"{r['step_cpu_ms_per_frame_unrecorded']:7.4f} {r['listener_cpu_ms_per_frame_mean']:8.4f} "
            f"{r['listener_cpu_ms_per_frame_p99']:7.4f} {r['gc_ms_per_frame']:8.4f} {r['gc_max_pause_ms']:7.2f} "
            f"{r['file_mb_per_minute']:7.2f} {r['save_s']:7.2f} {r['load_s']:7.2f}"
        )
    calibration = timeit.timeit("sum(range(1000))", number=2000) / 2000 * 1e6
    load = " ".join(f"{v:.2f}" for v in os.getloadavg())
    print(f"this machine: sum(range(1000)) takes {calibration:.1f} us (about 8-10 us on an idle modern core); "
          f"load average {load}")
    print(f"targets: <= {TARGET_MS_PER_FRAME} ms a frame, a minute of 12 robots <= {TARGET_MB_PER_MINUTE} MB")
    print(f"ring buffer (120 s, 12 robots with skills): about {memory['buffer_mb_120s']} MB in memory")


if __name__ == "__main__":
    main()
