"""Saving a value into a params file keeps the humans' comments, key order and layout."""

from __future__ import annotations

import enum
import os
from pathlib import Path

import pytest

from workbench.config.yaml_edit import YamlEditError, set_value, set_values

TEXT = """\
# kick: hit the ball.
# Types and bounds: KickParams in skills/kick.py.

speed_mps: 3.0        # how hard; lower it if the ball flies over the goal
aim_tolerance_deg: 5  # heading error allowed before kicking
chip: false           # chip instead of a flat kick
mode: flat
"""


class Mode(enum.Enum):
    FLAT = "flat"
    CHIP = "chip"


@pytest.fixture
def path(tmp_path: Path) -> Path:
    p = tmp_path / "kick.yaml"
    p.write_text(TEXT)
    return p


def test_one_value_changes_nothing_else_does(path: Path) -> None:
    set_value(path, "speed_mps", 4.5)
    old, new = TEXT.splitlines(), path.read_text().splitlines()
    assert len(old) == len(new)
    changed = [(a, b) for a, b in zip(old, new, strict=True) if a != b]
    assert changed == [
        (
            "speed_mps: 3.0        # how hard; lower it if the ball flies over the goal",
            "speed_mps: 4.5        # how hard; lower it if the ball flies over the goal",
        )
    ]


def test_types_and_float_noise(path: Path) -> None:
    text = set_values(path, {"speed_mps": 0.1 + 0.2, "aim_tolerance_deg": 7, "chip": True, "mode": Mode.CHIP})
    assert text == path.read_text()
    assert "speed_mps: 0.3 " in text
    assert "aim_tolerance_deg: 7 " in text
    assert "chip: true " in text
    assert "mode: chip" in text
    assert "# chip instead of a flat kick" in text


def test_missing_key_is_added_at_the_end(path: Path) -> None:
    set_value(path, "new_key_m", 0.5)
    lines = path.read_text().splitlines()
    assert lines[-1] == "new_key_m: 0.5"
    assert lines[0] == "# kick: hit the ball."


def test_atomic_no_temp_left_and_inode_replaced(path: Path) -> None:
    before = os.stat(path).st_ino
    set_value(path, "speed_mps", 1.0)
    assert os.stat(path).st_ino != before  # a rename, not an in-place write
    assert sorted(p.name for p in path.parent.iterdir()) == ["kick.yaml"]


def test_broken_file_is_refused_and_left_alone(path: Path) -> None:
    path.write_text("speed_mps: [1.0\n")
    with pytest.raises(YamlEditError, match="does not parse"):
        set_value(path, "speed_mps", 2.0)
    assert path.read_text() == "speed_mps: [1.0\n"
