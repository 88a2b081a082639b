"""The closed loop as two `workbench run` processes on loopback (target: >= 80 % of 20 trials).

    python bench/bench_ssl_closed_loop.py [--trials 20] [--play intercept_ball]

Workbench A simulates the play and publishes its world as SSL-Vision packets (4 cameras and
geometry), taking RobotControl for blue; workbench B sees only those packets, runs the play's
skill on them and sends RobotControl back. A judges each trial on its true world; B starts its
play again whenever its own copy ends. The commands are the README's:

    workbench run intercept_ball --trials 20 --vision-out udp://127.0.0.1:P1 --accept blue@127.0.0.1:P2
    workbench run intercept_ball --trials 1000000 --vision-in udp://127.0.0.1:P1 --commands sim://127.0.0.1:P2

Prints A's summary line, the success rate and the load average; a JSON object with ``--json``.
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
WORKBENCH = [sys.executable, "-c", "import sys; from workbench.cli import main; sys.exit(main())"]


def free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=20)
    parser.add_argument("--play", default="intercept_ball")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    vision, control = free_udp_port(), free_udp_port()
    b = subprocess.Popen([*WORKBENCH, "run", args.play, "--trials", "1000000", "--vision-in",
                          f"udp://127.0.0.1:{vision}", "--commands", f"sim://127.0.0.1:{control}"],
                         cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    time.sleep(2.0)  # B listening before A starts sending
    t0 = time.monotonic()
    try:
        a = subprocess.run([*WORKBENCH, "run", args.play, "--trials", str(args.trials), "--json", "--vision-out",
                            f"udp://127.0.0.1:{vision}", "--accept", f"blue@127.0.0.1:{control}"],
                           cwd=REPO, capture_output=True, text=True, timeout=60 + 15 * args.trials)
    finally:
        b.terminate()
        try:
            b.wait(timeout=10)
        except subprocess.TimeoutExpired:
            b.kill()
    if a.returncode != 0:
        print(a.stderr, file=sys.stderr)
        return 1
    result = json.loads(a.stdout)
    load = os.getloadavg()
    rate = result["success_rate"]
    outcomes: dict[str, int] = {}
    for t in result["trials_detail"]:
        outcomes[t["outcome"]] = outcomes.get(t["outcome"], 0) + 1
    print(f"{args.play} over the wire, A simulating and B playing: {result['successes']}/{result['trials']} "
          f"succeeded ({100 * rate:.0f}%; target >= 80%), {outcomes}, {time.monotonic() - t0:.0f} s")
    print(f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")
    if args.json:
        print(json.dumps({"successes": result["successes"], "trials": result["trials"], "success_rate": rate,
                          "outcomes": outcomes, "ssl": result["ssl"], "load": load}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
