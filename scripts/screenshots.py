"""Screenshots of every tab of the browser workbench at 1600x1000, in Debian's real Chromium.

    .venv/bin/python scripts/screenshots.py [--out docs] [--play intercept_ball]

Starts ``workbench serve`` on a free port with this repository's workspace, opens the page in
headless Chromium (software WebGL, as the browser tests do), starts the play at 1x, pauses it
after a couple of seconds so the field shows robots, paths and validations mid-run, and writes
``OUT/tab-<name>.png`` for each tab (the Timeline one scrubbed back a little). Needs
/usr/bin/chromium and the ``playwright`` package (the test extras); never ``playwright install``.
"""

from __future__ import annotations

import argparse
import re
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
CHROMIUM = "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]
TABS = ("Run", "Skills", "Plot", "Params", "Tune", "Timeline")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def start_server(play: str) -> tuple[subprocess.Popen[str], str]:
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "workbench.cli", "serve", "--port", str(port), "--workspace",
                             str(REPO), "--play", play], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert proc.stdout is not None
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        if m := re.search(r"Skill Workbench: (http://\S+)", line):
            return proc, m.group(1)
        if not line and proc.poll() is not None:
            break
    proc.kill()
    raise SystemExit("screenshots.py: workbench serve did not print its URL")


def frame_of(page) -> int:
    text = page.locator("p", has_text=re.compile(r"· frame \d+")).first.inner_text()
    m = re.search(r"frame (\d+)", text)
    return int(m.group(1)) if m else 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(REPO / "docs"), help="folder for the PNG files")
    parser.add_argument("--play", default="intercept_ball")
    parser.add_argument("--run-s", type=float, default=1.6, help="simulated seconds to run before pausing")
    args = parser.parse_args()
    from playwright.sync_api import sync_playwright

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    proc, url = start_server(args.play)
    try:
        with sync_playwright() as p, tempfile.TemporaryDirectory() as profile:
            ctx = p.chromium.launch_persistent_context(profile, executable_path=CHROMIUM, headless=True, args=ARGS,
                                                       viewport={"width": 1600, "height": 1000})
            page = ctx.pages[0] if ctx.pages else ctx.new_page()
            page.set_default_timeout(60_000)  # a loaded 2-core machine is slow
            page.goto(url)
            page.get_by_role("button", name="Start").wait_for(timeout=60_000)
            warning = page.get_by_text("Software WebGL rendering detected")  # headless Chromium's own note
            if warning.count():
                warning.locator("xpath=ancestor::div[contains(@class,'Notification-root')][1]//button").first.click()
            page.get_by_role("button", name="Start").click()
            frames = int(args.run_s * 60)
            deadline = time.monotonic() + 120
            while frame_of(page) < frames and time.monotonic() < deadline:
                page.wait_for_timeout(100)
            page.get_by_role("button", name="Pause").click()
            page.get_by_text(re.compile(r"^(paused|ended) ·")).first.wait_for()
            page.wait_for_timeout(1500)  # the last frame drawn by software WebGL
            for name in TABS:
                page.get_by_role("tab", name=name).click()
                if name == "Timeline":  # scrub back 20 frames (typed: arrow keys would turn the camera too)
                    label = page.locator("label:visible", has_text=re.compile(r"^Frame$")).first
                    box = page.locator(f'[id="{label.get_attribute("for")}"]').locator(
                        "xpath=following-sibling::div//input")
                    box.fill(str(max(int(box.input_value()) - 20, 1)))
                    box.press("Enter")
                    page.get_by_text(re.compile(r"scrubbing · frame \d+")).first.wait_for()
                page.wait_for_timeout(1200)
                path = out / f"tab-{name.lower()}.png"
                page.screenshot(path=str(path))
                print(f"wrote {path}")
            ctx.close()
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
