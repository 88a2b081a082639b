"""The browser workbench in a real headless Chromium, against a real ``workbench serve`` process.

Run: ``pytest -m browser tests/ui/test_browser.py`` (about half a minute). They need Debian's
Chromium at /usr/bin/chromium (installed here with apt-get when missing and we are root)
and Python playwright; never ``playwright install`` (FACTS.md). Every wait is on page state,
with a bound.
"""

from __future__ import annotations

import contextlib
import io
import os
import re
import shutil
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

pytestmark = pytest.mark.browser

CHROMIUM = Path("/usr/bin/chromium")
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
LOAD_S = 45.0  # page to a usable panel (2-4 s measured on an idle machine; software rendering)
CLICK_S = 15.0  # one round trip through the server (0.4-2 s measured on an idle machine)
# The tests' own skill, added to the copied workspace, so the checks do not depend on values
# in the repo's params files. It drives toward a point and shows the speed it runs with.
PROBE_SKILL = '''"""Probe: the browser tests' skill; drives to a point at its speed."""

from __future__ import annotations

import math
from dataclasses import dataclass

from workbench.api import Skill, param


@dataclass(frozen=True)
class ZzProbeParams:
    speed_mps: float = param(doc="drive speed", min=0.1, max=3.0, step=0.1)
    stop_m: float = param(doc="stops this far from the target", min=0.0, max=1.0, step=0.01)
    wiggle: bool = param(doc="turns as it drives")


class ZzProbe(Skill):
    """Drives back and forth between two points, forever."""

    Params = ZzProbeParams

    def initialize(self) -> None:
        self.target = (2.0, 0.0)

    def execute(self) -> None:
        me = self.me
        if math.hypot(self.target[0] - me.x, self.target[1] - me.y) <= self.params.stop_m + 0.05:
            self.target = (-self.target[0], 0.0)
        self.command.set_pose(*self.target, me.heading + (0.5 if self.params.wiggle else 0.0))
        self.command.max_speed_mps = self.params.speed_mps
        self.debug.line(me.x, me.y, self.target[0], self.target[1], "cyan")

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {"speed_in_use_mps": self.params.speed_mps}
'''
PROBE_PARAMS = """\
# zz_probe: the browser tests' skill. Comments must survive every save.

speed_mps: 1.0   # how fast it drives
stop_m: 0.30     # how far from the target it turns back
wiggle: false    # turns as it drives
"""
PROBE_PLAY = """\
# A play that never ends on its own: for watching the loop keep running.
description: drive back and forth (never succeeds)
skill: zz_probe
timeout_s: 600
ball:
  position: [0.0, 2.0]
ours:
  - id: 0
    position: [-1.0, 0.0]
    heading_deg: 0
    skill: zz_probe
validations:
  - eventually: ball_near_point
    point: [4.0, 2.5]
    distance_m: 0.01
"""


def ensure_chromium() -> None:
    if CHROMIUM.exists():
        return
    if shutil.which("apt-get") and os.geteuid() == 0:
        install = ["apt-get", "install", "-y", "chromium"]
        for cmd in (install, ["apt-get", "update"], install):
            if CHROMIUM.exists():
                break
            subprocess.run(cmd, check=False, capture_output=True, timeout=900)
    if not CHROMIUM.exists():
        pytest.skip("needs Debian's chromium at /usr/bin/chromium (apt-get install -y chromium)")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_until(pred, bound_s: float, what: str):
    deadline = time.monotonic() + bound_s
    while True:
        value = pred()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"not within {bound_s} s: {what}")
        time.sleep(0.05)  # polling interval of a bounded wait, not a wait on its own


@pytest.fixture(scope="module")
def workspace(tmp_path_factory: pytest.TempPathFactory) -> Path:
    repo = Path(__file__).resolve().parents[2]
    root = tmp_path_factory.mktemp("browser") / "workspace"
    for sub in ("skills", "params", "plays"):
        shutil.copytree(repo / sub, root / sub, ignore=shutil.ignore_patterns("__pycache__"))
    (root / "skills" / "zz_probe.py").write_text(PROBE_SKILL)
    (root / "params" / "zz_probe.yaml").write_text(PROBE_PARAMS)
    (root / "plays" / "zz_probe.yaml").write_text(PROBE_PLAY)
    return root


@contextlib.contextmanager
def served(workspace: Path) -> Iterator[str]:
    """``workbench serve`` of ``workspace`` (the probe play) in its own process; its URL."""
    port = free_port()
    proc = subprocess.Popen(
        [sys.executable, "-m", "workbench.cli", "serve", "--port", str(port), "--workspace", str(workspace),
         "--play", "zz_probe"],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    assert proc.stdout is not None
    url = None
    deadline = time.monotonic() + 30
    lines = []
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        if not line:
            break
        lines.append(line)
        if m := re.search(r"Skill Workbench: (http://\S+)", line):
            url = m.group(1)
            break
    if url is None:
        proc.kill()
        pytest.fail("workbench serve did not print its URL:\n" + "".join(lines))
    assert url.endswith(f":{port}")
    try:
        yield url
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()


@contextlib.contextmanager
def opened(url: str, profile: Path, width: int, height: int, timeout_s: float) -> Iterator[Any]:
    """A page of Debian's Chromium on ``url`` at ``width`` x ``height``, once its panel is usable."""
    ensure_chromium()
    sync_api = pytest.importorskip("playwright.sync_api")
    with sync_api.sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(
            str(profile),
            executable_path=str(CHROMIUM),
            headless=True,
            args=CHROMIUM_ARGS,
            viewport={"width": width, "height": height},
        )
        try:
            pg = ctx.pages[0] if ctx.pages else ctx.new_page()
            pg.set_default_timeout(timeout_s * 1000)
            pg.goto(url)
            pg.get_by_role("button", name="Start").wait_for(timeout=LOAD_S * 1000)
            yield pg
        finally:
            ctx.close()


@pytest.fixture(scope="module")
def server(workspace: Path) -> Iterator[str]:
    with served(workspace) as url:
        yield url


@pytest.fixture(scope="module")
def page(server: str, tmp_path_factory: pytest.TempPathFactory):
    with opened(server, tmp_path_factory.mktemp("chromium-profile"), 800, 600, CLICK_S) as pg:
        yield pg


# ----- helpers on the page ---------------------------------------------------------------


def tab(page, name: str) -> None:
    page.get_by_role("tab", name=name).click()


def choose(page, label: str, option: str) -> None:
    page.get_by_label(label, exact=True).first.click()
    page.get_by_role("option", name=option, exact=True).click()


def status(page) -> str:
    return page.locator("p", has_text=re.compile(r"· frame \d+")).first.inner_text()


def frame_number(page) -> int:
    m = re.search(r"frame (\d+)", status(page))
    assert m, status(page)
    return int(m.group(1))


def param_row(page, skill: str, label: str):
    """The slider (role) and its number box of a generated param widget of ``skill``."""
    page.get_by_role("button", name="Reload params").wait_for()  # the Params tab is on screen
    # Each param's name is on a full-width line of its own above its widget (whose label is its unit).
    captions = page.locator("strong:visible", has_text=re.compile(f"^{re.escape(label)}$"))
    if captions.count() == 0:  # the play's own skill folder is open; others open on their title
        page.get_by_text(skill, exact=True).filter(visible=True).first.click()
        captions.first.wait_for()
    for_id = captions.first.locator("xpath=following::label[1]").get_attribute("for")
    root = page.locator(f'[id="{for_id}"]')
    return root.get_by_role("slider"), root.locator("xpath=following-sibling::div//input")


def notification(page, text: str):
    loc = page.get_by_text(text).first
    loc.wait_for(timeout=CLICK_S * 1000)
    return loc


# ----- the tests -------------------------------------------------------------------------


def test_page_loads_and_field_renders(page) -> None:
    from PIL import Image

    def field_pixels() -> float:
        img = Image.open(io.BytesIO(page.screenshot(timeout=30_000))).convert("RGB").crop((0, 100, 420, 600))
        px = np.asarray(img).astype(int)
        r, g, b = px[..., 0], px[..., 1], px[..., 2]
        return float(((g > r + 25) & (g > b + 15)).mean())

    share = wait_until(lambda: (v := field_pixels()) > 0.2 and v, LOAD_S, "the green field on screen")
    assert share > 0.2
    gray = np.asarray(Image.open(io.BytesIO(page.screenshot(timeout=30_000))).convert("L"), dtype=float)
    assert gray.std() > 20  # lines, robots, panel: not a blank page
    assert "paused" in status(page)


def test_choose_play_and_start_shows_outcome(page) -> None:
    tab(page, "Run")
    choose(page, "Play", "move_to_ball")
    page.locator("table", has_text="median time").filter(has_text="move_to_ball").first.wait_for()
    choose(page, "Speed", "10x")
    page.get_by_role("button", name="Start").click()
    outcome = page.get_by_text(re.compile(r"(SUCCESS|FAILURE|TIMEOUT) at \d+\.\d+ s")).first
    outcome.wait_for(timeout=30_000)
    assert "ended" in status(page)
    tally = page.locator("table", has_text="median time").first.inner_text()
    assert re.search(r"this session\s+1\s+[01]", tally), tally
    choose(page, "Speed", "1x")


def test_slider_and_number_edits_save_the_file(page, workspace: Path) -> None:
    path = workspace / "params" / "zz_probe.yaml"
    tab(page, "Run")
    choose(page, "Play", "zz_probe")
    page.locator("table", has_text="median time").filter(has_text="zz_probe").first.wait_for()
    tab(page, "Params")
    slider, number = param_row(page, "zz_probe", "stop_m")
    slider.focus()
    slider.press("ArrowRight")  # one step (0.01) up
    wait_until(lambda: "stop_m: 0.31 " in path.read_text(), CLICK_S, "the slider's value on disk")
    number.fill("0.42")
    number.press("Enter")
    wait_until(lambda: "stop_m: 0.42 " in path.read_text(), CLICK_S, "the number box's value on disk")
    # Comments, layout and key order kept; only that line changed.
    assert path.read_text() == PROBE_PARAMS.replace("stop_m: 0.30 ", "stop_m: 0.42 ")
    page.get_by_role("button", name="Undo last edit").click()
    # Edits of one param within 1.5 s are one undo step: back to 0.31, or to 0.3 if coalesced.
    wait_until(lambda: re.search(r"stop_m: 0\.31? ", path.read_text()), CLICK_S, "undo restored it")


def test_disk_edit_reaches_panel_and_skill(page, workspace: Path) -> None:
    path = workspace / "params" / "zz_probe.yaml"
    tab(page, "Params")
    _, number = param_row(page, "zz_probe", "speed_mps")
    text = path.read_text()
    tmp = path.with_name(".zz_probe.yaml.editor-tmp")
    tmp.write_text(text.replace("speed_mps: 1.0 ", "speed_mps: 1.3 "))
    os.replace(tmp, path)  # an editor's atomic save
    notification(page, "speed_mps = 1.300")  # what the Session runs with after the reload
    wait_until(lambda: number.input_value() == "1.3", CLICK_S, "the panel shows the disk value")
    # The running skill uses it: its exposed value in the live state table.
    tab(page, "Run")
    page.get_by_role("button", name="Step").click()
    tab(page, "Skills")
    page.locator("tr", has_text="speed_in_use_mps").filter(has_text="1.300").first.wait_for()


def test_added_play_appears_and_bad_file_keeps_running(page, workspace: Path) -> None:
    (workspace / "plays" / "zz_probe_2.yaml").write_text(PROBE_PLAY.replace("[-1.0, 0.0]", "[-1.5, 0.5]"))
    notification(page, "New play: zz_probe_2")
    tab(page, "Run")
    choose(page, "Play", "zz_probe_2")
    page.locator("table", has_text="median time").filter(has_text="zz_probe_2").first.wait_for()
    page.get_by_role("button", name="Start").click()
    wait_until(lambda: frame_number(page) > 10, CLICK_S, "the play runs")

    path = workspace / "params" / "zz_probe.yaml"
    good = path.read_text()
    path.write_text(good.replace("stop_m: 0.3", "stop_m: 7.5"))  # out of bounds
    notification(page, "params/zz_probe.yaml has errors")
    page.get_by_text(re.compile(r"key 'stop_m'.*out of bounds")).first.wait_for()
    first = frame_number(page)
    wait_until(lambda: frame_number(page) > first + 10, CLICK_S, "frames advance with the file in error")
    assert "running" in status(page)
    tab(page, "Params")
    page.get_by_text("⚠ params/zz_probe.yaml").first.wait_for()

    # A browser edit now would overwrite the broken disk version: it asks first.
    slider, _ = param_row(page, "zz_probe", "speed_mps")
    slider.focus()
    slider.press("ArrowRight")
    dialog = page.get_by_role("dialog")
    dialog.get_by_text("changed on disk").first.wait_for()
    dialog.get_by_role("button", name="Take the disk version").click()
    assert "stop_m: 7.5" in path.read_text()  # the disk version stays

    path.write_text(good)  # fixed in the editor
    page.get_by_text("All params files load.").first.wait_for()
    page.get_by_role("button", name="Reload params").click()
    notification(page, "Params reloaded")
    tab(page, "Run")
    page.get_by_role("button", name="Pause").click()
    wait_until(lambda: "paused" in status(page), CLICK_S, "paused")


def shown_timer(page) -> float:
    row = page.locator("tr:visible", has_text="timer s").first.inner_text()
    m = re.search(r"timer s\s+([0-9.]+)", row)
    assert m, row
    return float(m.group(1))


def scrubbed_frame(page) -> int | None:
    """The frame number the Timeline tab says it shows, or None while it is not scrubbing."""
    shown = page.locator("p:visible", has_text=re.compile(r"scrubbing · frame \d+"))
    if shown.count() == 0:
        return None
    m = re.search(r"scrubbing · frame (\d+)", shown.first.inner_text())
    return int(m.group(1)) if m else None


def test_timeline_rewind_shows_an_earlier_timer(page) -> None:
    tab(page, "Run")
    choose(page, "Play", "zz_probe")
    page.locator("table", has_text="median time").filter(has_text="zz_probe").first.wait_for()
    page.get_by_role("button", name="Start").click()
    # Wait on the skill's own timer (a frame counter may still show the previous run's frames).
    tab(page, "Skills")
    page.locator("tr:visible", has_text="timer s").first.wait_for()
    wait_until(lambda: shown_timer(page) > 1.5, 4 * CLICK_S, "the skill has run for 1.5 s")
    tab(page, "Run")
    page.get_by_role("button", name="Pause").click()
    wait_until(lambda: "paused" in status(page), CLICK_S, "paused")
    tab(page, "Skills")
    live = shown_timer(page)
    assert live > 1.5

    tab(page, "Timeline")
    labels = page.locator("label:visible", has_text=re.compile(r"^Frame$"))
    labels.first.wait_for()
    slider = page.locator(f'[id="{labels.first.get_attribute("for")}"]').get_by_role("slider")
    slider.focus()
    slider.press("Home")  # the first recorded frame (the slider reads frame numbers: its minimum)
    wait_until(lambda: slider.get_attribute("aria-valuenow") == slider.get_attribute("aria-valuemin"), CLICK_S,
               "the slider at the first frame")
    # Leave the slider before clicking: its blur sends the slider's value once more, and if that
    # came after the click it would move the cursor back to the first frame.
    slider.blur()
    # The page may still say the frame it showed before the Home key reached the server: wait
    # for the first recorded frame itself (a step from a later one would never pass it).
    first = int(slider.get_attribute("aria-valuemin"))
    wait_until(lambda: scrubbed_frame(page) == first, CLICK_S, "scrubbing the first recorded frame")
    for attempt in range(3):  # a click the slider's own late event undid is clicked again
        page.get_by_role("button", name="frame ▶").click()
        try:
            wait_until(lambda: (scrubbed_frame(page) or first) > first, CLICK_S / 3, "a frame on")
            break
        except AssertionError:
            if attempt == 2:
                raise
    tab(page, "Skills")
    wait_until(lambda: shown_timer(page) < live - 1.0, CLICK_S, "the panel shows an earlier timer value")

    tab(page, "Run")  # back to live: Step leaves the timeline
    page.get_by_role("button", name="Step").click()
    tab(page, "Skills")
    wait_until(lambda: shown_timer(page) >= live, CLICK_S, "the live timer again")


def test_tune_tab_reports_bad_params(page) -> None:
    tab(page, "Tune")
    page.get_by_text("Params to tune").first.wait_for()
    page.get_by_text("speed_mps", exact=True).filter(visible=True).first.wait_for()  # the play's skill's, offered
    page.get_by_role("button", name="Start tune").click()  # none ticked
    notification(page, "Cannot tune")
    page.get_by_text("tick at least one param").first.wait_for()
    tab(page, "Run")
