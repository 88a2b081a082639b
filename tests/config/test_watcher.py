"""The params/plays watcher, with real watchdog on real files (every way editors save)."""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from workbench.config.watcher import FileChange, Watcher

BOUND_S = 3.0


class Recorder:
    def __init__(self) -> None:
        self.changes: list[FileChange] = []
        self._cond = threading.Condition()

    def __call__(self, change: FileChange) -> None:
        with self._cond:
            self.changes.append(change)
            self._cond.notify_all()

    def wait_for(self, pred: Callable[[list[FileChange]], bool], bound_s: float = BOUND_S) -> list[FileChange]:
        deadline = time.monotonic() + bound_s
        with self._cond:
            while not pred(self.changes):
                left = deadline - time.monotonic()
                if left <= 0:
                    raise AssertionError(f"condition not met within {bound_s} s; changes: {self.changes}")
                self._cond.wait(left)
            return list(self.changes)


@pytest.fixture
def folders(tmp_path: Path) -> dict[str, Path]:
    out = {"params": tmp_path / "params", "plays": tmp_path / "plays"}
    for folder in out.values():
        folder.mkdir()
    (out["params"] / "kick.yaml").write_text("speed_mps: 1.0  # how hard\n")
    (out["plays"] / "kick.yaml").write_text("skill: kick\n")
    return out


@pytest.fixture
def watched(folders: dict[str, Path]) -> Iterator[tuple[Recorder, dict[str, Path]]]:
    rec = Recorder()
    with Watcher(folders, rec):
        yield rec, folders


def reported(kind: str, name: str, exists: bool = True) -> Callable[[list[FileChange]], bool]:
    return lambda cs: any(c.kind == kind and c.name == name and c.exists is exists for c in cs)


def test_in_place_write(watched: tuple[Recorder, dict[str, Path]]) -> None:
    rec, folders = watched
    with open(folders["params"] / "kick.yaml", "w") as fh:
        fh.write("speed_mps: 2.0\n")
    changes = rec.wait_for(reported("params", "kick"))
    assert changes[0].path == (folders["params"] / "kick.yaml").resolve()


def test_atomic_replace(watched: tuple[Recorder, dict[str, Path]]) -> None:
    rec, folders = watched
    tmp = folders["params"] / ".kick.yaml.123.tmp"
    tmp.write_text("speed_mps: 3.0\n")
    os.replace(tmp, folders["params"] / "kick.yaml")
    rec.wait_for(reported("params", "kick"))
    # The temp file itself is never reported, and the file is not reported missing.
    assert all(c.name == "kick" and c.exists for c in rec.changes)


def test_vim_style_save_is_not_a_deletion(watched: tuple[Recorder, dict[str, Path]]) -> None:
    rec, folders = watched
    target = folders["params"] / "kick.yaml"
    os.rename(target, folders["params"] / "kick.yaml~")  # vim moves the original away...
    time.sleep(0.05)  # ...the editor's own pause between the two steps (not a wait on us)
    target.write_text("speed_mps: 4.0\n")  # ...then writes the new file
    (folders["params"] / "kick.yaml~").unlink()
    rec.wait_for(reported("params", "kick"))
    assert not any(not c.exists for c in rec.changes)


def test_deletion_is_reported(watched: tuple[Recorder, dict[str, Path]]) -> None:
    rec, folders = watched
    (folders["params"] / "kick.yaml").unlink()
    rec.wait_for(reported("params", "kick", exists=False))


def test_plays_folder_and_new_files(watched: tuple[Recorder, dict[str, Path]]) -> None:
    rec, folders = watched
    (folders["plays"] / "pass.yaml").write_text("skill: pass\n")
    rec.wait_for(reported("plays", "pass"))


def test_reading_does_not_report(folders: dict[str, Path]) -> None:
    rec = Recorder()
    with Watcher(folders, rec):
        (folders["params"] / "kick.yaml").read_text()
        (folders["params"] / "other.txt").write_text("not yaml")
        # A marker written last: once it is reported, anything the read caused would be too.
        (folders["plays"] / "marker.yaml").write_text("x: 1\n")
        rec.wait_for(reported("plays", "marker"))
    assert [c.name for c in rec.changes] == ["marker"]


def test_burst_is_debounced(watched: tuple[Recorder, dict[str, Path]]) -> None:
    rec, folders = watched
    path = folders["params"] / "kick.yaml"
    with open(path, "w") as fh:  # one save written in pieces
        for i in range(20):
            fh.write(f"# line {i}\n")
            fh.flush()
    rec.wait_for(reported("params", "kick"))
    (folders["plays"] / "marker.yaml").write_text("x: 1\n")
    rec.wait_for(reported("plays", "marker"))
    assert sum(c.name == "kick" for c in rec.changes) <= 2


def test_a_whole_file_is_reported_without_the_debounce(folders: dict[str, Path]) -> None:
    """An atomic save (moved onto the name) and a closed write need no debounce: the file is whole."""
    rec = Recorder()
    with Watcher(folders, rec, debounce_s=3600.0):  # a debounce no report could wait out here
        tmp = folders["params"] / ".kick.yaml.tmp"
        tmp.write_text("speed_mps: 5.0\n")
        os.replace(tmp, folders["params"] / "kick.yaml")
        rec.wait_for(reported("params", "kick"))
        with open(folders["plays"] / "kick.yaml", "w") as fh:
            fh.write("skill: kick\n")
        rec.wait_for(reported("plays", "kick"))
    assert all(c.exists for c in rec.changes)
