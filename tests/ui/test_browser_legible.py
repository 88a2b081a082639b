"""The page read at a glance, measured in a real headless Chromium at 1600 x 1000 (issue #16).

The default view shows the whole field beside the panel (its walls inside the canvas, none under
the panel) with a robot at least 20 px across, checked on a screenshot against the scene's own
camera projection; a pending ``eventually`` reads "pending"; the timeline's slider reads the
status line's frame number; the play's skill's params are open with each name on one line.
Same fixtures and rules as tests/test_browser.py (Debian's Chromium, every wait bounded).
"""

from __future__ import annotations

import io
import re
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from test_browser import CLICK_S, LOAD_S, opened, served, status, wait_until
from test_browser import workspace as workspace  # noqa: F401 - the fixture: the repo's content + the probe

from workbench.ui import camera

pytestmark = pytest.mark.browser

W, H = 1600, 1000


@pytest.fixture(scope="module")
def wide_server(workspace: Path) -> Iterator[str]:  # noqa: F811 - the imported fixture
    with served(workspace) as url:
        yield url


@pytest.fixture(scope="module")
def wide(wide_server: str, tmp_path_factory: pytest.TempPathFactory):
    # 1600 x 1000 in software rendering, on a loaded machine: longer bounds than the 800 x 600 page's.
    with opened(wide_server, tmp_path_factory.mktemp("chromium-wide"), W, H, 4 * CLICK_S) as pg:
        yield pg


def shot(page) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(page.screenshot(timeout=30_000))).convert("RGB")).astype(int)


def field_green(px: np.ndarray) -> np.ndarray:
    r, g, b = px[..., 0], px[..., 1], px[..., 2]
    return (g > r + 25) & (g > b + 15)


def panel_left(page) -> float:
    """The x where the control panel begins (its tab list's left edge, less the panel's padding)."""
    box = page.get_by_role("tablist").first.bounding_box()
    assert box is not None
    return box["x"] - 12


def test_the_default_view_fits_the_field_beside_the_panel_with_robots_20_px_across(wide) -> None:
    page = wide
    assert "paused" in status(page)
    view = camera.fit_field(4.8 + 0.02, 3.3 + 0.02, W, H)  # what the scene fits a 1600 x 1000 tab to (Division B)
    corners = np.array([camera.project(view, (sx * 4.82, sy * 3.32, z), W, H)
                        for sx in (-1, 1) for sy in (-1, 1) for z in (0.0, 0.16)])
    edge = panel_left(page)
    assert corners[:, 0].min() >= 0 and corners[:, 1].min() >= 0 and corners[:, 1].max() <= H
    assert corners[:, 0].max() < edge, (corners[:, 0].max(), edge)  # the field ends before the panel begins

    def measured() -> tuple[int, int, int, int] | None:
        green = field_green(shot(page))[:, : int(edge)]
        if green.mean() < 0.3:
            return None
        cols, rows = np.flatnonzero(green.any(axis=0)), np.flatnonzero(green.any(axis=1))
        return int(cols[0]), int(cols[-1]), int(rows[0]), int(rows[-1])

    x0, x1, y0, y1 = wait_until(measured, LOAD_S, "the fitted field on screen")
    # The screenshot's field is where the projection puts it (within a few pixels: the walls are grey).
    assert abs(x0 - corners[:, 0].min()) < 25 and abs(x1 - corners[:, 0].max()) < 25, (x0, x1, corners)
    assert abs(y0 - corners[:, 1].min()) < 25 and abs(y1 - corners[:, 1].max()) < 25, (y0, y1, corners)
    assert x1 - x0 > 0.85 * edge  # fitted: it fills the free part, not a small picture in it
    assert not field_green(shot(page))[:, int(x1) + 6 : int(edge)].any()  # nothing of it up to the panel

    # Our robot 0 of the probe play stands at (-1, 0): measure it across the column through its centre.
    cx, cy = camera.project(view, (-1.0, 0.0, 0.15), W, H)
    px = shot(page)
    column = ~field_green(px[:, int(round(cx))])
    lo = hi = int(round(cy))
    assert column[lo], "no robot where the projection puts it"
    while column[lo - 1]:
        lo -= 1
    while column[hi + 1]:
        hi += 1
    assert hi - lo + 1 >= 20, (lo, hi)
    scale = camera.px_per_m(view.position, view.look_at, view.fov_rad, H)
    assert hi - lo + 1 <= 0.18 * scale * 1.3  # that blob is the robot, not a line through it


def test_camera_presets_and_back_to_the_fitted_field(wide) -> None:
    page = wide
    page.get_by_role("tab", name="Run").click()
    before = field_green(shot(page))[:, : int(panel_left(page))].mean()
    page.get_by_role("button", name="Behind our goal").click()
    wait_until(lambda: abs(field_green(shot(page))[:, : int(panel_left(page))].mean() - before) > 0.05, CLICK_S,
               "the view from behind our goal")
    page.get_by_role("button", name="Top-down").click()
    wait_until(lambda: abs(field_green(shot(page))[:, : int(panel_left(page))].mean() - before) < 0.02, CLICK_S,
               "the fitted field again")
    page.get_by_text("planned path").first.wait_for()  # the legend names every kind of drawing
    page.get_by_text("ball trajectory").first.wait_for()


def test_a_pending_eventually_reads_pending(wide) -> None:
    page = wide
    page.get_by_role("tab", name="Run").click()
    page.get_by_role("button", name="Step").click()
    row = page.locator("tr", has_text="eventually ball_near_point").first
    wait_until(lambda: row.inner_text().strip().startswith("pending"), CLICK_S, "the eventually reads pending")
    assert "fails" not in page.locator("table", has_text="eventually ball_near_point").first.inner_text()


def slider_value(page) -> int:
    label = page.locator("label:visible", has_text=re.compile(r"^Frame$")).first
    slider = page.locator(f'[id="{label.get_attribute("for")}"]').get_by_role("slider")
    return int(slider.get_attribute("aria-valuenow"))


def status_frame(page) -> int:
    m = re.search(r"frame (\d+)", status(page))
    assert m, status(page)
    return int(m.group(1))


def test_the_timelines_frame_number_is_the_status_lines(wide) -> None:
    page = wide
    page.get_by_role("tab", name="Run").click()
    # A running 1600 x 1000 software-rendered page is slow to answer: clicks wait longer, not for navigations.
    page.get_by_role("button", name="Start").click(timeout=4 * CLICK_S * 1000, no_wait_after=True)
    wait_until(lambda: status_frame(page) > 40, 4 * CLICK_S, "the run goes on")
    page.get_by_role("button", name="Pause").click(timeout=4 * CLICK_S * 1000, no_wait_after=True)
    wait_until(lambda: "paused" in status(page), 4 * CLICK_S, "paused")
    live = status_frame(page)
    page.get_by_role("tab", name="Timeline").click()
    wait_until(lambda: slider_value(page) == live, CLICK_S, "the live slider at the status line's frame")
    # Type a frame number into the slider's box: that frame is shown, and named the same everywhere.
    label = page.locator("label:visible", has_text=re.compile(r"^Frame$")).first
    box = page.locator(f'[id="{label.get_attribute("for")}"]').locator("xpath=following-sibling::div//input")
    box.fill(str(live - 15))
    box.press("Enter")
    shown = page.locator("p:visible", has_text=re.compile(r"scrubbing · frame \d+")).first
    shown.wait_for()
    wait_until(lambda: f"frame {live - 15} " in shown.inner_text() + " ", CLICK_S, "the scrubbed frame")
    assert slider_value(page) == live - 15
    page.get_by_role("tab", name="Run").click()
    wait_until(lambda: status_frame(page) == live - 15, CLICK_S, "the status line names the scrubbed frame")
    page.get_by_role("button", name="Step").click()  # back to live


def test_the_plays_skill_params_are_open_with_whole_names_and_docs(wide) -> None:
    page = wide
    page.get_by_role("tab", name="Params").click()
    name = page.locator("strong:visible", has_text=re.compile(r"^speed_mps$")).first
    name.wait_for()  # open without a click: it is the play's skill
    box = name.bounding_box()
    assert box is not None and box["height"] < 26  # one line: the name never breaks
    page.get_by_text("drive speed").first.wait_for()  # its doc
    page.get_by_text(re.compile(r"m/s, 0\.1 to 3, step 0\.1")).first.wait_for()  # unit and bounds
