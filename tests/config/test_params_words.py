"""The params panel's words: a YAML break named at its own line in plain words (loading and
editing), the edit history following the file, and each param's caption (name, doc, unit, bounds)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pytest
from test_editor import TEXT, KickParams

from workbench.config.editor import ParamsEditor
from workbench.config.params import ParamsError, load_params_file, param, param_specs
from workbench.config.yaml_edit import YamlEditError, apply_values
from workbench.ui.panels import param_caption, widget_label

# Line 3 of TEXT is "tries_count: 2   # attempts": each break is made on it.
BREAKS = [
    ("tries_count 2", "has no ':' after its key"),
    ('tries_count: "two', "a quote opened on this line is never closed"),
    ("tries_count: [1, 2", "a list opened on this line is not closed with ']'"),
    ("tries_count: {a: 1", "a mapping opened on this line is not closed with '}'"),
    ("   tries_count: 2", "indented more than the keys above it"),
    ("\ttries_count: 2", "YAML indents with spaces only"),
    ("tries_count: a: b", "a second ':' in this line's value"),
]


@pytest.mark.parametrize(("line", "why"), BREAKS)
def test_a_yaml_break_is_named_at_its_line_in_plain_words(tmp_path: Path, line: str, why: str) -> None:
    lines = TEXT.splitlines()
    lines[2] = line
    text = "\n".join(lines) + "\n"
    path = tmp_path / "kick.yaml"
    path.write_text(text)
    with pytest.raises(ParamsError) as caught:
        load_params_file(KickParams, path)
    (problem,) = caught.value.problems
    assert problem.line == 3, problem
    assert why in problem.message and "but got" not in problem.message and "''" not in problem.message
    with pytest.raises(YamlEditError) as edit:
        apply_values(text, {"chip": True}, file="params/kick.yaml")
    assert "(line 3)" in str(edit.value) and why in str(edit.value)


def test_the_edit_history_follows_the_file(tmp_path: Path) -> None:
    (tmp_path / "kick.yaml").write_text(TEXT)
    editor = ParamsEditor(tmp_path, {"kick": KickParams})
    editor.note("kick", {"speed_mps": 3.0}, {"speed_mps": 4.0}, now=0.0)
    editor.note("kick", {"tries_count": 2}, {"tries_count": 3}, now=10.0)
    assert [(u.key, u.new) for u in editor.recent_steps()] == [("tries_count", 3), ("speed_mps", 4.0)]
    # The file on disk changed speed_mps back to 3.0 (an editor, git checkout): that step is gone.
    dropped = editor.follow_file("kick", {"speed_mps": 3.0, "tries_count": 3, "chip": False, "mode": "flat"})
    assert [u.key for u in dropped] == ["speed_mps"]
    assert [(u.key, u.new) for u in editor.recent_steps()] == [("tries_count", 3)]
    assert editor.take_undo().key == "tries_count" and editor.take_undo() is None


def test_each_param_shows_its_whole_name_doc_unit_and_bounds() -> None:
    specs = {s.name: s for s in param_specs(KickParams)}
    caption = param_caption(specs["speed_mps"])
    assert caption.startswith("**speed_mps**") and "how hard" in caption
    assert "m/s" in caption and "0.5 to 6.5" in caption and "step 0.1" in caption
    assert "one of flat, chip" in param_caption(specs["mode"])
    # The widget's own label is short (its unit), so the narrow label column never breaks a name.
    assert [widget_label(specs[k]) for k in ("speed_mps", "tries_count", "chip", "mode")] == [
        "m/s", "count", "on", "choice"]


@dataclass(frozen=True)
class GainParams:
    gain: float = param(doc="x")


def test_caption_of_a_param_without_bounds() -> None:
    (spec,) = param_specs(GainParams)
    assert GainParams(gain=2.0).gain == 2.0
    assert param_caption(spec) == "**gain**<br/><small>x</small>" and widget_label(spec) == "value"
