"""Soak: many pages on the live server for a long time while files change and bad values arrive.

    python bench/bench_soak.py [--clients 10] [--minutes 10] [--json]

Starts ``workbench serve`` (a child process, on a copy of this repo's workspace), presses Start,
and connects ``--clients`` pages as viser's own client does (a websocket from the page's origin,
the camera report). Each page reads every message the server sends and, every couple of seconds,
sends one bad value (a Play outside the workspace, a Seed of 1e20 or NaN, a param far out of
bounds, a long string, an unknown element, a frame that is not msgpack, an upload over the
limit), in turn, and sometimes presses Start or Reset. Meanwhile the files change: a param value
every 3 s, a broken params file every 7 s (restored 1 s later), a play touched every 11 s, a
skill file edited every 13 s. Every 10 s it samples the server's resident memory and how many
messages each page received.

Reports the frames flowing (messages a page received per second: the slowest page's, in its
worst 10 s window), whether the server stayed up and accepted a new page at the end, and the
memory growth after the first minute (target < 5 %). JSON lines per sample, then a table.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import msgspec
import viser
import zstandard
from websockets.sync.client import connect

REPO = Path(__file__).resolve().parents[1]
SAMPLE_S = 10.0
ERROR_LINE = re.compile(r"^\w+(\.\w+)*(Error|Exception)\b")  # the last line of a traceback
PLAY = "move_to_ball"
CAMERA = {"type": "ViewerCameraMessage", "wxyz": [1.0, 0.0, 0.0, 0.0], "position": [0.0, 0.0, 9.0], "fov": 1.0,
          "near": 0.01, "far": 100.0, "image_height": 600, "image_width": 800, "look_at": [0.0, 0.0, 0.0],
          "up_direction": [0.0, 0.0, 1.0]}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def rss_mb(pid: int) -> float:
    m = re.search(r"VmRSS:\s+(\d+) kB", Path(f"/proc/{pid}/status").read_text())
    return int(m.group(1)) / 1024 if m else math.nan


def decode(raw: bytes) -> list[dict]:
    """The messages of one websocket frame of viser's (16-byte header, zstd msgpack, buffers)."""
    size, compressed = int.from_bytes(raw[:8], "little"), int.from_bytes(raw[8:16], "little")
    inner = zstandard.ZstdDecompressor().decompress(raw[16 : 16 + compressed], max_output_size=size)
    return list(msgspec.msgpack.decode(inner).get("messages", ()))


@dataclass
class Page:
    """One connected page: counts what it receives, knows the GUI elements by label."""

    index: int
    port: int
    received: int = 0
    reconnects: int = 0
    errors: list[str] = field(default_factory=list)
    elements: dict[str, tuple[str, str]] = field(default_factory=dict)  # label -> (uuid, message type)
    stop: threading.Event = field(default_factory=threading.Event)

    def run(self) -> None:
        while not self.stop.is_set():
            try:
                with connect(f"ws://127.0.0.1:{self.port}", origin=f"http://127.0.0.1:{self.port}",  # type: ignore[arg-type]
                             subprotocols=[f"viser-v{viser.__version__}"], open_timeout=10,  # type: ignore[list-item]
                             max_size=None) as ws:
                    ws.send(msgspec.msgpack.encode(CAMERA))
                    started = False
                    self._talk(ws, started)
            except Exception as exc:  # a dropped connection (the bad frame closes it): count, reconnect
                if self.stop.is_set():
                    return
                self.reconnects += 1
                self.errors.append(type(exc).__name__)
                time.sleep(0.2)

    def _talk(self, ws, started: bool) -> None:  # noqa: ANN001
        bad = BadValues(self)
        next_bad = time.monotonic() + 2.0 + self.index * 0.2
        while not self.stop.is_set():
            try:
                raw = ws.recv(timeout=0.5)
            except TimeoutError:
                raw = None
            if isinstance(raw, bytes):
                for m in decode(raw):
                    self.received += 1
                    label = (m.get("props") or {}).get("label")
                    if label and "uuid" in m:
                        self.elements[str(label)] = (m["uuid"], m["type"])
            if not started and "Run" in self.elements:  # every page presses Start once it sees the button
                bad.update(ws, "Run", "Start")
                started = True
            if time.monotonic() >= next_bad and self.elements:
                next_bad = time.monotonic() + 2.0
                bad.send_one(ws)


class BadValues:
    """The bad inputs a page sends, one at a time, in turn."""

    def __init__(self, page: Page) -> None:
        self.page = page
        self.turn = page.index

    def update(self, ws, label: str, value: object) -> None:  # noqa: ANN001
        found = self.page.elements.get(label)
        uuid = found[0] if found else "no-such-element"
        ws.send(msgspec.msgpack.encode({"type": "GuiUpdateMessage", "uuid": uuid, "updates": {"value": value}}))

    def send_one(self, ws) -> None:  # noqa: ANN001
        self.turn += 1
        params = [label for label, (_, kind) in self.page.elements.items()
                  if kind in ("GuiSliderMessage", "GuiNumberMessage") and label != "Seed"]
        kind = self.turn % 10
        if kind == 0:
            self.update(ws, "Play", "../../../etc/passwd")
        elif kind == 1:
            self.update(ws, "Seed", 1e20)
        elif kind == 2:
            self.update(ws, "Seed", float("nan"))
        elif kind == 3 and params:
            self.update(ws, params[self.turn % len(params)], 1e9)
        elif kind == 4:
            self.update(ws, "Play", "x" * 100_000)
        elif kind == 5:
            self.update(ws, "no such label", 1)
        elif kind == 6:
            found = next((u for label, (u, k) in self.page.elements.items() if k == "GuiUploadButtonMessage"), "none")
            ws.send(msgspec.msgpack.encode({"type": "FileTransferStartUpload", "source_component_uuid": found,
                                            "transfer_uuid": f"soak-{self.turn}", "filename": "huge.mcap",
                                            "mime_type": "application/octet-stream", "part_count": 10**6,
                                            "size_bytes": 10**12}))
        elif kind == 7:
            self.update(ws, "Run", "Start")
        elif kind == 8:
            self.update(ws, "Reset", "Reset")
        else:
            ws.send(os.urandom(64))  # not msgpack: viser drops this page's connection; it reconnects


def mutate_files(root: Path, stop: threading.Event) -> dict[str, int]:
    """Change the workspace's files on a schedule until ``stop``; the counts of each change."""
    counts = {"param edits": 0, "broken params": 0, "play touches": 0, "skill edits": 0}
    params = root / "params" / f"{PLAY}.yaml"
    good = params.read_text()
    value = re.search(r"^(\w+_mps):\s*([0-9.]+)", good, re.M)
    skill = root / "skills" / f"{PLAY}.py"
    play = root / "plays" / f"{PLAY}.yaml"
    t0 = time.monotonic()
    tick = 0
    while not stop.wait(1.0):
        tick += 1
        if tick % 3 == 0 and value:
            new = float(value.group(2)) * (0.9 if tick % 6 else 1.1)
            params.write_text(good.replace(value.group(0), f"{value.group(1)}: {new:.3f}"))
            counts["param edits"] += 1
        if tick % 7 == 0:
            params.write_text(good + "\nnot: [valid\n")
            counts["broken params"] += 1
            stop.wait(1.0)
            params.write_text(good)
        if tick % 11 == 0:
            play.write_text(play.read_text())
            counts["play touches"] += 1
        if tick % 13 == 0:
            with skill.open("a") as f:
                f.write(f"\n# soak edit at {time.monotonic() - t0:.0f} s\n")
            counts["skill edits"] += 1
    params.write_text(good)
    return counts


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clients", type=int, default=10)
    parser.add_argument("--minutes", type=float, default=10.0)
    parser.add_argument("--json", action="store_true", help="JSON lines only")
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp) / "workspace"
        for sub in ("skills", "params", "plays"):
            shutil.copytree(REPO / sub, root / sub, ignore=shutil.ignore_patterns("__pycache__"))
        port = free_port()
        server = subprocess.Popen([sys.executable, "-m", "workbench.cli", "serve", "--port", str(port),
                                   "--workspace", str(root), "--play", PLAY],
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        assert server.stdout is not None
        log: list[str] = []
        while "Skill Workbench:" not in (line := server.stdout.readline()):
            if not line:
                raise SystemExit("workbench serve did not start:\n" + "".join(log))
            log.append(line)
        threading.Thread(target=lambda: log.extend(server.stdout), daemon=True).start()  # type: ignore[arg-type]

        pages = [Page(i, port) for i in range(args.clients)]
        threads = [threading.Thread(target=p.run, daemon=True) for p in pages]
        for t in threads:
            t.start()
        stop_files = threading.Event()
        counts: dict[str, int] = {}
        mutator = threading.Thread(target=lambda: counts.update(mutate_files(root, stop_files)), daemon=True)
        mutator.start()

        samples = []
        start = time.monotonic()
        last = [0] * len(pages)
        while time.monotonic() - start < args.minutes * 60:
            time.sleep(SAMPLE_S)
            now = [p.received for p in pages]
            rates = [(n - b) / SAMPLE_S for n, b in zip(now, last, strict=True)]
            last = now
            sample = {"t_s": round(time.monotonic() - start, 1), "rss_mb": round(rss_mb(server.pid), 1),
                      "slowest_page_msgs_per_s": round(min(rates), 1),
                      "mean_msgs_per_s": round(sum(rates) / len(rates), 1),
                      "server_alive": server.poll() is None, "reconnects": sum(p.reconnects for p in pages),
                      "load_avg_1m": os.getloadavg()[0]}
            samples.append(sample)
            print(json.dumps({"sample": sample}), flush=True)
            if server.poll() is not None:
                break

        stop_files.set()
        mutator.join(timeout=5)
        for p in pages:
            p.stop.set()
        for t in threads:
            t.join(timeout=5)
        fresh = Page(len(pages), port)
        try:
            with connect(f"ws://127.0.0.1:{port}", origin=f"http://127.0.0.1:{port}",  # type: ignore[arg-type]
                         subprotocols=[f"viser-v{viser.__version__}"], open_timeout=10) as ws:  # type: ignore[list-item]
                fresh.received = len(decode(ws.recv(timeout=10)))  # type: ignore[arg-type]
        except Exception as exc:
            fresh.errors.append(repr(exc))
        alive = server.poll() is None
        server.terminate()
        server.wait(timeout=20)

    after = [s for s in samples if s["t_s"] >= 60] or samples
    growth = (after[-1]["rss_mb"] - after[0]["rss_mb"]) / after[0]["rss_mb"] * 100 if after else math.nan
    result = {
        "clients": args.clients, "minutes": args.minutes, "server_alive_at_end": alive,
        "new_page_after_soak_got_messages": fresh.received, "new_page_errors": fresh.errors,
        "worst_window_slowest_page_msgs_per_s": min(s["slowest_page_msgs_per_s"] for s in samples),
        "mean_msgs_per_s": round(sum(s["mean_msgs_per_s"] for s in samples) / len(samples), 1),
        "rss_mb_at_1_min": after[0]["rss_mb"], "rss_mb_at_end": after[-1]["rss_mb"],
        "rss_growth_pct": round(growth, 2), "reconnects": sum(p.reconnects for p in pages),
        "file_changes": counts, "tracebacks_in_server_log": sum("Traceback" in line for line in log),
        "errors_in_server_log": sorted({line.strip()[:120] for line in log if ERROR_LINE.match(line)}),
        "load_avg_1m_mean": round(sum(s["load_avg_1m"] for s in samples) / len(samples), 2),
    }
    print(json.dumps({"result": result}), flush=True)
    if not args.json:
        print()
        print("| what | measured | target |")
        print("|---|---|---|")
        print(f"| server up through the soak, and a new page served at the end | {alive}, "
              f"{fresh.received} messages | yes |")
        print(f"| messages/s the slowest page received, worst 10 s window (mean over pages) | "
              f"{result['worst_window_slowest_page_msgs_per_s']} ({result['mean_msgs_per_s']}) | > 0 |")
        print(f"| resident memory, 1 min -> end | {result['rss_mb_at_1_min']} -> {result['rss_mb_at_end']} MB "
              f"({result['rss_growth_pct']} %) | < 5 % |")
        print(f"| file changes | {counts} | |")
        print(f"| page reconnects (the bad frames close a page's connection) | {result['reconnects']} | |")
        print(f"| tracebacks in the server's log | {result['tracebacks_in_server_log']} | |")


if __name__ == "__main__":
    main()
