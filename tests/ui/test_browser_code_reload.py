"""Live code in a real headless Chromium: a skill file edited on disk, seen in the Skills tab.

Reuses tests/ui/test_browser.py's fixtures (a ``workbench serve`` process on a copied workspace
with the zz_probe skill, a Chromium page on it); this module gets its own server and page.
Run: ``pytest -m browser tests/ui/test_browser_code_reload.py``. Every wait is on page state.
"""

from __future__ import annotations

import hashlib
import os
import re
from pathlib import Path

import pytest
from test_browser import PROBE_SKILL, page, server, tab, workspace  # noqa: F401 - fixtures

pytestmark = pytest.mark.browser

# A bound on each wait for the page: the Chromium here renders WebGL in software, and on a
# loaded machine one round trip has taken 30 s (measured at load 11-13 on 2 cores).
PAGE_S = 120.0


def short_hash(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()[:8]


def atomic_save(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.editor-tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def test_skill_file_edit_shows_in_the_skills_panel(page, workspace: Path) -> None:  # noqa: F811
    path = workspace / "skills" / "zz_probe.py"
    page.set_default_timeout(PAGE_S * 1000)
    tab(page, "Skills")
    page.locator("tr", has_text="code").filter(has_text=short_hash(path)).first.wait_for()
    page.locator("tr", has_text="speed_in_use_mps").first.wait_for()

    edited = PROBE_SKILL.replace('"speed_in_use_mps"', '"speed_after_edit_mps"')
    atomic_save(path, edited)
    page.get_by_text("Reloaded skills/zz_probe.py").first.wait_for()
    # The robot runs the new code: its version in the table, and what the new code exposes.
    page.locator("tr", has_text="code").filter(has_text=short_hash(path)).first.wait_for()
    page.locator("tr", has_text="speed_after_edit_mps").first.wait_for()

    broken = edited.replace("    def execute(self) -> None:", "    def execute(self) -> None")
    line = edited.splitlines().index("    def execute(self) -> None:") + 1
    good_hash = short_hash(path)
    atomic_save(path, broken)
    page.get_by_text(re.compile(rf"zz_probe\.py line {line}")).first.wait_for()
    page.get_by_text("The previous code keeps running").first.wait_for()
    assert page.locator("tr", has_text="code").filter(has_text=good_hash).count() >= 1

    atomic_save(path, PROBE_SKILL)  # fixed: the error goes, the original code runs again
    page.locator("tr", has_text="code").filter(has_text=short_hash(path)).first.wait_for()
    page.get_by_text("The previous code keeps running").first.wait_for(state="hidden")
