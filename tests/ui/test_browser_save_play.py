"""Save as play in a real headless Chromium, against a real ``workbench serve`` process.

Scrub the timeline to a frame, save it as a play, find the play in the Play dropdown and run
it; saving under the same name asks before overwriting; a bad name is one message. The
server, page and helpers are tests/ui/test_browser.py's (same Chromium, same waits on page state).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml
from test_browser import (  # noqa: F401 - server, page and workspace are fixtures used by name
    CLICK_S,
    choose,
    frame_number,
    notification,
    page,
    scrubbed_frame,
    server,
    status,
    tab,
    wait_until,
    workspace,
)

pytestmark = pytest.mark.browser


def text_box(pg, label: str):
    """viser's text input does not carry the id its label points at: the input in the label's row."""
    row = pg.locator("label:visible", has_text=label).first
    row.wait_for()
    return row.locator("xpath=ancestor::div[contains(@class, 'mantine-Flex-root')][1]//input")


def save_as_play(pg, name: str, *, jitter_m: str | None = None) -> None:
    box = text_box(pg, "Play name")
    box.fill(name)
    box.press("Enter")
    if jitter_m is not None:
        number = pg.get_by_label("Jitter m", exact=True)
        number.fill(jitter_m)
        number.press("Enter")
    pg.get_by_role("button", name="Save as play").click()


def test_save_a_timeline_frame_as_a_play_and_run_it(page, workspace: Path) -> None:  # noqa: F811
    tab(page, "Run")
    page.get_by_role("button", name="Start").click()
    wait_until(lambda: frame_number(page) > 60, 4 * CLICK_S, "the probe play runs a second")
    page.get_by_role("button", name="Pause").click()
    wait_until(lambda: "paused" in status(page), CLICK_S, "paused")

    tab(page, "Timeline")
    labels = page.locator("label:visible", has_text=re.compile(r"^Frame$"))
    labels.first.wait_for()
    slider = page.locator(f'[id="{labels.first.get_attribute("for")}"]').get_by_role("slider")
    slider.focus()
    slider.press("Home")
    wait_until(lambda: slider.get_attribute("aria-valuenow") == slider.get_attribute("aria-valuemin"), CLICK_S,
               "the slider at the first frame (it reads frame numbers: its minimum)")
    slider.blur()
    shown = wait_until(lambda: scrubbed_frame(page), CLICK_S, "scrubbing the first recorded frame")

    save_as_play(page, "zz_saved", jitter_m="0.05")
    notification(page, "Play saved")
    path = workspace / "plays" / "zz_saved.yaml"
    text = path.read_text()
    assert f"frame {shown} (t = " in text  # the frame under the cursor, and the header says so
    play = yaml.safe_load(text)
    (x_lo, x_hi), _ = play["ours"][0]["position"]
    assert x_hi - x_lo == pytest.approx(0.1, abs=1e-6)  # the jitter made a range
    assert play["skill"] == "zz_probe"

    # The watcher puts it in the Play list; it starts.
    notification(page, "New play: zz_saved")
    tab(page, "Run")
    choose(page, "Play", "zz_saved")
    page.locator("table", has_text="median time").filter(has_text="zz_saved").first.wait_for()

    # Live, before the new run's first frame: nothing to save yet (the field shows the play's start).
    tab(page, "Timeline")
    page.get_by_role("button", name="Save as play").click()
    notification(page, "this run has no frame yet")
    # The same name again, after a Step: asked first; Keep it writes nothing, Overwrite replaces the file.
    tab(page, "Run")
    page.get_by_role("button", name="Step").click()
    wait_until(lambda: frame_number(page) >= 1, CLICK_S, "one frame of the saved play")
    tab(page, "Timeline")
    page.get_by_role("button", name="Save as play").click()  # the live frame (choosing a play left the timeline)
    dialog = page.get_by_role("dialog")
    dialog.get_by_text("already exists").first.wait_for()
    dialog.get_by_role("button", name="Keep it").click()
    notification(page, "is unchanged")
    assert path.read_text() == text
    page.get_by_role("button", name="Save as play").click()
    page.get_by_role("dialog").get_by_role("button", name="Overwrite").click()
    wait_until(lambda: path.read_text() != text, CLICK_S, "the play replaced by the live frame's")
    assert "the live run of zz_saved" in path.read_text()

    # A name that is not a file name: one message, nothing written.
    before = sorted(p.name for p in (workspace / "plays").iterdir())
    save_as_play(page, "../escape")
    notification(page, "bad play name")
    assert sorted(p.name for p in (workspace / "plays").iterdir()) == before
