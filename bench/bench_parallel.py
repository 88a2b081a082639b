"""Trials per second with 1 and 2 local workers, and the ratio (target: 1.8x or more on 2 cores).

    python bench/bench_parallel.py [--plays a,b] [--trials 50] [--repeats 3] [--vision perfect]

Runs the four first skill plays (or ``--plays``) ``--trials`` times each per measurement, in a pool that is already
started (the pool's start-up is reported on its own line), ``--repeats`` times for each worker
count, alternating 1 and 2 so a burst of load from elsewhere hits both. Prints each
measurement, the best and the median of each, and the load average: on a shared machine other
simulations take cores too, so read the ratio against it.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path

import psutil  # comes with dask.distributed

from workbench.runtime.vision import VisionPreset
from workbench.trials.batch import Batch, TrialPool
from workbench.workspace import Workspace

REPO = Path(__file__).resolve().parents[1]
PLAYS = ("move_to_ball", "intercept_ball", "simple_kick", "dribble_point")


def cpu_s() -> float:
    """CPU seconds used so far by this process and its live children (the pool's workers)."""
    me = psutil.Process()
    total = 0.0
    for p in [me, *me.children(recursive=True)]:
        try:
            t = p.cpu_times()
            total += t.user + t.system
        except psutil.NoSuchProcess:
            pass
    return total


def measure(pool: TrialPool, batches: list[Batch]) -> tuple[float, float]:
    """Trials per second of wall time, and CPU milliseconds per trial, for one run of the batches."""
    n = sum(len(b.seeds) for b in batches)
    cpu0, start = cpu_s(), time.perf_counter()
    pool.run(batches)
    wall, cpu = time.perf_counter() - start, cpu_s() - cpu0
    return n / wall, 1000 * cpu / n


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plays", default=",".join(PLAYS), help="comma-separated plays (default: %(default)s)")
    parser.add_argument("--trials", type=int, default=50, help="trials per play per measurement")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--vision", choices=[v.value for v in VisionPreset], default="perfect")
    args = parser.parse_args()
    ws = Workspace(REPO)
    vision = VisionPreset(args.vision)
    names = [n for n in args.plays.split(",") if n]
    unknown = sorted(set(names) - set(ws.play_names()))
    if unknown:
        parser.error(f"unknown plays: {', '.join(unknown)}")
    batches = [Batch.of(name, trials=args.trials, vision=vision) for name in names]
    total = sum(len(b.seeds) for b in batches)
    print(
        f"{len(batches)} plays x {args.trials} trials = {total} trials a measurement, {vision.value} vision, "
        f"{os.cpu_count()} cores, load average before {os.getloadavg()[0]:.2f}"
    )
    rates: dict[int, list[float]] = {1: [], 2: []}
    cpu_ms: dict[int, list[float]] = {1: [], 2: []}
    pools = {}
    for w in (1, 2):
        start = time.perf_counter()
        pools[w] = TrialPool(ws, workers=w)
        pools[w].run([Batch.of(b.play, trials=w, vision=vision) for b in batches])  # start and warm every worker
        print(f"workers={w}: pool start and warm-up {time.perf_counter() - start:.2f} s")
    try:
        for i in range(args.repeats):
            for w in (1, 2):
                rate, ms = measure(pools[w], batches)
                rates[w].append(rate)
                cpu_ms[w].append(ms)
                print(f"  run {i + 1} workers={w}: {rate:6.1f} trials/s, {ms:5.1f} CPU ms a trial")
    finally:
        for pool in pools.values():
            pool.close()
    for w in (1, 2):
        print(f"workers={w}: best {max(rates[w]):.1f} trials/s, median {statistics.median(rates[w]):.1f} trials/s")
    c1, c2 = statistics.median(cpu_ms[1]), statistics.median(cpu_ms[2])
    print(
        f"CPU per trial: {c1:.1f} ms with 1 worker, {c2:.1f} ms with 2: on two free cores the ratio would be "
        f"about {2 * c1 / c2:.2f}x (what the pool costs, without the other load of the machine)"
    )
    print(
        f"ratio 2/1: best {max(rates[2]) / max(rates[1]):.2f}x, "
        f"median {statistics.median(rates[2]) / statistics.median(rates[1]):.2f}x "
        f"(load average after {os.getloadavg()[0]:.2f})"
    )


if __name__ == "__main__":
    main()
