"""Setting values in a params text keeps the humans' comments, key order and layout."""

from __future__ import annotations

import enum

import pytest

from workbench.config.yaml_edit import YamlEditError, apply_values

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


def test_one_value_changes_nothing_else_does() -> None:
    old, new = TEXT.splitlines(), apply_values(TEXT, {"speed_mps": 4.5}).splitlines()
    assert len(old) == len(new)
    changed = [(a, b) for a, b in zip(old, new, strict=True) if a != b]
    assert changed == [
        (
            "speed_mps: 3.0        # how hard; lower it if the ball flies over the goal",
            "speed_mps: 4.5        # how hard; lower it if the ball flies over the goal",
        )
    ]


def test_types_and_float_noise() -> None:
    text = apply_values(TEXT, {"speed_mps": 0.1 + 0.2, "aim_tolerance_deg": 7, "chip": True, "mode": Mode.CHIP})
    assert "speed_mps: 0.3 " in text
    assert "aim_tolerance_deg: 7 " in text
    assert "chip: true " in text
    assert "mode: chip" in text
    assert "# chip instead of a flat kick" in text


def test_missing_key_is_added_at_the_end() -> None:
    lines = apply_values(TEXT, {"new_key_m": 0.5}).splitlines()
    assert lines[-1] == "new_key_m: 0.5"
    assert lines[0] == "# kick: hit the ball."


def test_empty_text_becomes_a_mapping() -> None:
    assert apply_values("", {"speed_mps": 1.0, "chip": False}) == "speed_mps: 1.0\nchip: false\n"


@pytest.mark.parametrize(("text", "why"), [("speed_mps: [1.0\n", "does not parse"), ("- 1\n- 2\n", "not a mapping")])
def test_a_text_that_is_not_a_mapping_is_refused(text: str, why: str) -> None:
    with pytest.raises(YamlEditError, match=why) as err:
        apply_values(text, {"speed_mps": 2.0}, file="params/kick.yaml")
    assert str(err.value).startswith("params/kick.yaml: ")
