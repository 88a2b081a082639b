"""Start-up: from launching `workbench serve` to the page being served (target: 2 s at most).

python bench/bench_startup.py [--repeats 5]
"""

from __future__ import annotations

import argparse
import json
import shutil
import socket
import statistics
import subprocess
import sys
import time
import urllib.request


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def once() -> float:
    port = free_port()
    exe = shutil.which("workbench") or sys.executable
    cmd = (
        [exe, "serve", "--port", str(port)]
        if exe != sys.executable
        else [exe, "-m", "workbench.cli", "serve", "--port", str(port)]
    )
    started = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = started + 30
        while time.perf_counter() < deadline:
            try:
                urllib.request.urlopen(f"http://127.0.0.1:{port}/", timeout=0.5).read()
                return time.perf_counter() - started
            except OSError:
                time.sleep(0.01)
        raise RuntimeError("the page was not served within 30 s")
    finally:
        proc.terminate()
        proc.wait(timeout=10)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    times = [once() for _ in range(args.repeats)]
    print(json.dumps({"startup_s_median": round(statistics.median(times), 3), "startup_s_max": round(max(times), 3)}))
    print(
        f"workbench serve -> page served: median {statistics.median(times):.2f} s, max {max(times):.2f} s (target 2 s)"
    )


if __name__ == "__main__":
    main()
