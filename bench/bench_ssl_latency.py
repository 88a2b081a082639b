"""Latency from an SSL-Vision packet received to the robot command sent (target: p99 <= 2 ms).

    python bench/bench_ssl_latency.py [--seconds 20] [--cameras 4] [--json]

A sender process plays SSL-Vision on loopback: every 1/60 s it sends one detection packet per
camera (the same capture instant) of a ball rolling across our robot's front, and listens
for the RobotControl that comes back. This process runs ``workbench run intercept_ball
--vision-in ... --commands sim://...`` as the command does (``workbench.ssl.cli.run_live``,
the play started again whenever it ends). Two figures:

- **received -> sent** (the headline): from the kernel's receive time stamp of the newest
  detection packet a frame used (SO_TIMESTAMPNS) to just after the RobotControl's ``sendto``:
  what the workbench adds (decode, merge, track, skills, motion control, encode);
- **round trip** (the sender's view): from the first camera's packet sent to the command
  received, two loopback hops included;
- the CPU time of each frame's step (``thread_time``): the part of the latency a loaded
  machine does not inflate.

Prints the numbers, and one JSON object with ``--json``.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import textwrap
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from workbench.plays.play import load_play  # noqa: E402
from workbench.runtime.runner import Session  # noqa: E402
from workbench.ssl.cli import run_live  # noqa: E402
from workbench.ssl.link import SslLink  # noqa: E402
from workbench.ssl.options import Address, SslOptions  # noqa: E402
from workbench.workspace import Workspace  # noqa: E402

SENDER = textwrap.dedent("""
    import json, math, socket, sys, time
    sys.path.insert(0, sys.argv[4])
    from workbench.ssl.wire import wrapper_pb, control_pb
    port, seconds, cameras = int(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3])
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1", 0))
    sock.setblocking(False)
    print(sock.getsockname()[1], flush=True)
    time.sleep(1.0)  # the workbench opens its session
    sent = {}
    trips = []
    start = time.perf_counter()
    k = 0
    while time.perf_counter() - start < seconds:
        due = start + k / 60
        while time.perf_counter() < due:
            try:
                data = sock.recv(65536)
                trips.append(time.perf_counter() - sent[max(sent)])
            except BlockingIOError:
                time.sleep(0.0002)
            except ValueError:
                pass
        t = time.time()
        phase = (k % 240) / 60  # the ball rolls for 4 s, then starts again
        for cam in range(cameras):
            p = wrapper_pb.SSL_WrapperPacket()
            d = p.detection
            d.frame_number, d.t_capture, d.t_sent, d.camera_id = k, t, t, cam
            r = d.robots_blue.add()
            r.confidence, r.robot_id, r.x, r.y, r.orientation, r.pixel_x, r.pixel_y = 1, 0, -2000, 0, 0, 0, 0
            b = d.balls.add()
            b.confidence, b.x, b.y, b.pixel_x, b.pixel_y = 1, 1000 - 800 * phase, 1500 - 600 * phase, 0, 0
            sock.sendto(p.SerializeToString(), ("127.0.0.1", port))
            if cam == 0:
                sent = {k: time.perf_counter()}
        k += 1
    print(json.dumps({"frames": k, "round_trips_s": trips}), flush=True)
""")


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(int(q * len(ordered)), len(ordered) - 1)]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--cameras", type=int, default=4, choices=[1, 2, 4])
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    ws = Workspace(REPO)
    catalog = ws.skills()
    play = load_play(ws.play_file("intercept_ball"), skill_names=set(catalog.classes))
    link = SslLink.open(SslOptions(), vision_in=Address("udp", "127.0.0.1", 0), field_geometry=ws.system().field)
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    sender = subprocess.Popen([sys.executable, "-c", SENDER, str(link.vision_in.port), str(args.seconds),
                               str(args.cameras), str(REPO)], stdout=subprocess.PIPE, text=True, env=env)
    assert sender.stdout is not None
    sender_port = int(sender.stdout.readline())
    commands = SslLink.open(SslOptions(), commands=Address("sim", "127.0.0.1", sender_port),
                            field_geometry=ws.system().field)
    link.commands_out = commands.commands_out
    session = Session(ws, play, seed=0, catalog=catalog, external=link)
    cpu: list[float] = []  # CPU time of each frame's step (the part of the latency the load does not inflate)
    step = session.step

    def timed_step() -> None:
        c0 = time.thread_time()
        step()
        cpu.append(time.thread_time() - c0)

    session.step = timed_step  # type: ignore[method-assign]
    try:
        while sender.poll() is None:
            run_live(session, link, stop=lambda: sender.poll() is not None)
            if session.outcome is not None:
                session.reset(session.seed + 1)
        out = json.loads(sender.stdout.read().splitlines()[-1])
    finally:
        link.close()
    lat = [1000 * s for s in list(link.latencies_s)[60:]]  # the first second warms up
    trips = [1000 * s for s in out["round_trips_s"][60:]]
    load = os.getloadavg()
    result = {
        "frames_sent": out["frames"], "frames_stepped": len(link.latencies_s), "cameras": args.cameras,
        "received_to_sent_ms": {"median": statistics.median(lat), "p99": percentile(lat, 0.99), "max": max(lat)},
        "round_trip_ms": {"median": statistics.median(trips), "p99": percentile(trips, 0.99), "max": max(trips)},
        "step_cpu_ms": {"median": 1000 * statistics.median(cpu[60:]), "p99": 1000 * percentile(cpu[60:], 0.99)},
        "load": [round(x, 2) for x in load],
    }
    r, t = result["received_to_sent_ms"], result["round_trip_ms"]
    print(f"vision packet received -> command sent: median {r['median']:.3f} ms, p99 {r['p99']:.3f} ms, "
          f"max {r['max']:.3f} ms over {len(lat)} frames ({args.cameras} cameras; target p99 <= 2 ms)")
    print(f"round trip (sender's view, 2 loopback hops): median {t['median']:.3f} ms, p99 {t['p99']:.3f} ms")
    c = result["step_cpu_ms"]
    print(f"CPU time of the frame's step (pull, skills, motion control, push): median {c['median']:.3f} ms, "
          f"p99 {c['p99']:.3f} ms")
    print(f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} (on {os.cpu_count()} cores)")
    if args.json:
        print(json.dumps(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
