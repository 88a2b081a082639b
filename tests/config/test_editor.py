"""The headless params editor on real files: values checked against the schema, comments and
mode kept, atomic writes, conflicts with a change on disk, undo; and ``tune --apply`` through it."""

from __future__ import annotations

import enum
import os
import stat
from dataclasses import dataclass
from pathlib import Path

import pytest

from workbench.config.editor import EditConflict, ParamsEditor
from workbench.config.params import load_params_file, param
from workbench.config.yaml_edit import YamlEditError
from workbench.trials.tune import TuneError, apply_values


class Mode(enum.Enum):
    FLAT = "flat"
    CHIP = "chip"


@dataclass(frozen=True)
class KickParams:
    speed_mps: float = param(doc="how hard", min=0.5, max=6.5, step=0.1)
    tries_count: int = param(doc="attempts", min=1, max=5)
    chip: bool = param(doc="chip instead of a flat kick")
    mode: Mode = param(doc="kick mode")


TEXT = """\
# kick: hit the ball. Comments stay.
speed_mps: 3.0   # how hard
tries_count: 2   # attempts
chip: false
mode: flat
"""


@pytest.fixture
def editor(tmp_path: Path) -> ParamsEditor:
    (tmp_path / "kick.yaml").write_text(TEXT)
    return ParamsEditor(tmp_path, {"kick": KickParams})


def mode_of(path: Path) -> int:
    return stat.S_IMODE(os.stat(path).st_mode)


def test_a_write_keeps_comments_order_and_mode_and_replaces_the_file(editor: ParamsEditor) -> None:
    path = editor.path("kick")
    os.chmod(path, 0o640)
    inode = os.stat(path).st_ino
    edit = editor.write("kick", {"speed_mps": 4.5, "tries_count": 3.0})
    assert path.read_text() == TEXT.replace("3.0   #", "4.5   #").replace("tries_count: 2 ", "tries_count: 3 ")
    assert edit.values == {"speed_mps": 4.5, "tries_count": 3} and edit.problems == ()
    assert load_params_file(KickParams, path).tries_count == 3
    assert mode_of(path) == 0o640  # not the private mode of the temporary file it was written through
    assert os.stat(path).st_ino != inode  # a rename, not an in-place write
    assert sorted(p.name for p in path.parent.iterdir()) == ["kick.yaml"]  # no temporary file left
    assert editor.known("kick") == path.read_text() and not editor.changed_on_disk("kick")


@pytest.mark.parametrize(
    ("key", "raw", "value"),
    [
        ("tries_count", 3.0, 3),  # a slider sends floats
        ("speed_mps", 2, 2.0),
        ("speed_mps", 0.1 + 0.2 + 1.0, 1.3),  # no binary noise in the file
        ("mode", "chip", "chip"),  # the dropdown's text, as the file holds it
        ("chip", True, True),
    ],
)
def test_values_are_coerced_as_the_schema_says(editor: ParamsEditor, key: str, raw: object, value: object) -> None:
    got = editor.coerce("kick", key, raw)
    assert got == value and type(got) is type(value)


@pytest.mark.parametrize(
    ("key", "raw", "why"),
    [
        ("speed_mps", 9.0, "out of bounds"),
        ("tries_count", 0, "out of bounds"),
        ("chip", 1, "expected true or false"),
        ("mode", "lob", "expected one of"),
        ("spin_radps", 1.0, "no param 'spin_radps'"),
    ],
)
def test_a_value_the_schema_refuses_writes_nothing(editor: ParamsEditor, key: str, raw: object, why: str) -> None:
    with pytest.raises(ValueError, match=why):
        editor.write("kick", {key: raw})
    assert editor.path("kick").read_text() == TEXT


def test_a_change_on_disk_is_never_overwritten_unless_forced(editor: ParamsEditor) -> None:
    path = editor.path("kick")
    theirs = TEXT.replace("chip: false", "chip: true")
    path.write_text(theirs)  # someone's editor saved meanwhile
    assert editor.changed_on_disk("kick")
    with pytest.raises(EditConflict) as conflict:
        editor.write("kick", {"speed_mps": 2.0})
    assert conflict.value.what == "changed on disk" and conflict.value.disk == theirs and conflict.value.known == TEXT
    assert path.read_text() == theirs
    editor.write("kick", {"speed_mps": 2.0}, force=True)  # "Overwrite": the editor's text with the edit
    assert path.read_text() == TEXT.replace("speed_mps: 3.0 ", "speed_mps: 2.0 ")

    path.unlink()
    with pytest.raises(EditConflict) as conflict:
        editor.write("kick", {"speed_mps": 2.5})
    assert conflict.value.what == "was deleted" and not path.exists()


def test_a_file_that_never_loaded_is_edited_on_its_disk_text(editor: ParamsEditor) -> None:
    path = editor.path("kick")
    bad = TEXT.replace("speed_mps: 3.0", "speed_mps: 9.9")  # out of bounds
    path.write_text(bad)
    editor.loaded("kick", None)  # the session could not load it
    with pytest.raises(EditConflict) as conflict:
        editor.write("kick", {"speed_mps": 2.0})
    assert conflict.value.what == "did not load" and path.read_text() == bad
    edit = editor.write("kick", {"speed_mps": 2.0}, force=True)
    assert path.read_text() == TEXT.replace("speed_mps: 3.0 ", "speed_mps: 2.0 ") and edit.problems == ()


def test_an_edit_that_leaves_the_file_in_error_says_so(editor: ParamsEditor) -> None:
    path = editor.path("kick")
    path.write_text(TEXT.replace("mode: flat", "mode: lob"))
    editor.loaded("kick", path.read_text())
    edit = editor.prepare("kick", {"speed_mps": 2.0})
    assert [p.key for p in edit.problems] == ["mode"]
    assert "speed_mps: 2.0 " in edit.text and "speed_mps: 3.0 " in path.read_text()  # prepared, not written


def test_a_broken_file_cannot_be_edited(editor: ParamsEditor) -> None:
    path = editor.path("kick")
    path.write_text("speed_mps: [3.0\n")
    editor.loaded("kick", path.read_text())
    with pytest.raises(YamlEditError, match="params/kick.yaml: cannot edit, the file does not parse"):
        editor.write("kick", {"speed_mps": 2.0})
    assert path.read_text() == "speed_mps: [3.0\n"


def test_a_missing_file_is_written_whole_from_the_values_in_use(tmp_path: Path) -> None:
    editor = ParamsEditor(tmp_path, {"kick": KickParams})
    assert editor.known("kick") is None
    fill = {"speed_mps": 3.0, "tries_count": 2, "chip": False, "mode": "flat"}
    edit = editor.write("kick", {"speed_mps": 4.0}, fill=fill)
    assert edit.problems == ()
    assert load_params_file(KickParams, editor.path("kick")) == KickParams(4.0, 2, False, Mode.FLAT)


def test_undo_steps_and_a_drag_is_one_step(editor: ParamsEditor) -> None:
    assert editor.last_step is None and editor.take_undo() is None
    editor.note("kick", {"speed_mps": 3.0}, {"speed_mps": 3.1}, now=10.0)
    editor.note("kick", {"speed_mps": 3.1}, {"speed_mps": 3.4}, now=10.5)  # the same drag
    editor.note("kick", {"tries_count": 2}, {"tries_count": 3}, now=10.6)
    editor.note("kick", {"speed_mps": 3.4}, {"speed_mps": 5.0}, now=20.0)  # a new drag
    steps = []
    while (step := editor.take_undo()) is not None:
        steps.append((step.key, step.old, step.new))
    assert steps == [("speed_mps", 3.4, 5.0), ("tries_count", 2, 3), ("speed_mps", 3.0, 3.4)]


def test_undoing_a_write_puts_the_text_back(editor: ParamsEditor) -> None:
    path = editor.path("kick")
    edit = editor.write("kick", {"speed_mps": 5.5, "mode": "chip"})
    editor.note("kick", {"speed_mps": 3.0, "mode": "flat"}, edit.values)
    old: dict[str, object] = {}
    while (step := editor.take_undo()) is not None:
        old[step.key] = step.old
    editor.write("kick", old)
    assert path.read_text() == TEXT


# ----- tune --apply writes through the same editor ----------------------------------------

SKILL = '''
from dataclasses import dataclass
from workbench.api import Skill, param

@dataclass(frozen=True)
class {name}Params:
    speed_mps: float = param(doc="drive speed", min=0.1, max=3.0, step=0.1)
    laps_count: int = param(doc="laps", min=1, max=10)

class {name}(Skill):
    """Stands still."""
    Params = {name}Params

    def execute(self):
        self.command.set_pose(self.me.x, self.me.y, 0.0)
'''
PARAMS = "# drive. Comments stay.\nspeed_mps: 1.0   # how fast\nlaps_count: 2\n"


def test_tune_apply_writes_every_file_or_none(workspace_factory) -> None:
    bad = PARAMS.replace("laps_count: 2", "laps_count: 0")
    ws = workspace_factory({"skills/go.py": SKILL.format(name="Go"), "skills/turn.py": SKILL.format(name="Turn"),
                            "params/go.yaml": PARAMS, "params/turn.yaml": bad})
    go, turn = ws.params_dir / "go.yaml", ws.params_dir / "turn.yaml"
    os.chmod(go, 0o644)
    with pytest.raises(TuneError, match=r"turn\.yaml.*laps_count"):  # turn's file is in error elsewhere
        apply_values(ws, {"go.speed_mps": 2.0, "turn.speed_mps": 2.0})
    assert go.read_text() == PARAMS and turn.read_text() == bad  # nothing written, not even go's good edit
    with pytest.raises(TuneError, match="out of bounds"):
        apply_values(ws, {"go.speed_mps": 7.0})
    assert apply_values(ws, {"go.speed_mps": 2.0, "go.laps_count": 3}) == [go]
    assert go.read_text() == PARAMS.replace("1.0 ", "2.0 ").replace("laps_count: 2", "laps_count: 3")
    assert mode_of(go) == 0o644
