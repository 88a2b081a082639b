"""Watch the workspace's ``params/`` and ``plays/`` folders (and ``skills/``) and say which file changed.

Editors save in different ways (FACTS.md): in place (``modified``, possibly before the write
ends), atomically (a temp file ``moved`` onto the target: no event on the target itself), or
vim-style (the file moved away, then written anew: briefly missing). So every event on a
``*.yaml`` file, under any of its names, schedules one report after a short debounce; a file
that is missing then is given a grace period to come back before it is reported deleted.
Reading a file fires ``opened``/``closed_no_write``: those are ignored, or a reload would
trigger itself. Two events say the file is whole, so they are reported without the debounce:
a file moved onto the name (an atomic save's last step) and ``closed`` after writing.

A folder's files are ``*.yaml`` unless ``suffixes`` says otherwise (``skills/``: ``*.py``);
editors' temporary, swap and backup files (``.x.py.swp``, ``x.py~``, ``#x.py#``, ``4913``) never
match. The callback runs on the watcher's own thread: it must not touch the Session (the server
hands the reload to ``Session.submit``).
"""

from __future__ import annotations

import threading
import time
import traceback
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path

from watchdog.events import FileSystemEvent, FileSystemEventHandler
from watchdog.observers import Observer

__all__ = ["FileChange", "Watcher"]

_IGNORED_EVENTS = {"opened", "closed_no_write"}


@dataclass(frozen=True, slots=True)
class FileChange:
    """A file in a watched folder changed (``exists``) or is gone (``not exists``)."""

    kind: str  # the folder's key: "params", "plays" or "skills"
    name: str  # the file stem: a skill's or a play's name
    path: Path
    exists: bool


@dataclass(slots=True)
class _Pending:
    kind: str
    due: float  # monotonic time of the next look at the file
    missing_since: float | None = None


class _Handler(FileSystemEventHandler):
    def __init__(self, watcher: Watcher) -> None:
        self._watcher = watcher

    def on_any_event(self, event: FileSystemEvent) -> None:
        if event.is_directory or event.event_type in _IGNORED_EVENTS:
            return
        dest = getattr(event, "dest_path", "")
        # A file moved onto its name (an atomic save) or closed after writing is whole: report it
        # without the debounce. A file moved away (vim) or still being written waits for more.
        self._watcher._touch(Path(str(event.src_path)), complete=event.event_type == "closed")
        if dest:
            self._watcher._touch(Path(str(dest)), complete=True)


class Watcher:
    """Reports changed ``*.yaml`` files of some folders to ``callback`` (on its own thread).

    ``folders`` maps a kind ("params", "plays") to a folder. ``debounce_s`` coalesces the
    bursts of events one save makes; ``missing_grace_s`` is how long a vanished file may
    take to reappear (a vim-style save) before it is reported deleted.
    """

    def __init__(
        self,
        folders: Mapping[str, Path],
        callback: Callable[[FileChange], None],
        *,
        debounce_s: float = 0.008,
        missing_grace_s: float = 0.3,
        suffixes: Mapping[str, str] | None = None,
    ) -> None:
        self._folders = {kind: Path(folder).resolve() for kind, folder in folders.items()}
        self._suffixes = {kind: (suffixes or {}).get(kind, ".yaml") for kind in self._folders}
        self._callback = callback
        self._debounce_s = debounce_s
        self._grace_s = missing_grace_s
        self._pending: dict[Path, _Pending] = {}
        self._cond = threading.Condition()
        self._stopped = False
        self._observer = Observer()
        handler = _Handler(self)
        for folder in self._folders.values():
            self._observer.schedule(handler, str(folder), recursive=False)
        self._thread = threading.Thread(target=self._run, name="workbench-watcher", daemon=True)

    def start(self) -> Watcher:
        self._observer.start()
        self._thread.start()
        return self

    def stop(self) -> None:
        with self._cond:
            self._stopped = True
            self._cond.notify_all()
        self._observer.stop()
        if self._observer.is_alive():
            self._observer.join(timeout=2)
        if self._thread.is_alive():
            self._thread.join(timeout=2)

    def __enter__(self) -> Watcher:
        return self.start()

    def __exit__(self, *_: object) -> None:
        self.stop()

    # ----- internals -----------------------------------------------------------------------

    def _kind_of(self, path: Path) -> str | None:
        """The folder kind of a file we report, None for other files (temp, swap, backup)."""
        name = path.name
        if name.startswith((".", "#")):
            return None
        parent = path.parent.resolve()
        for kind, folder in self._folders.items():
            if parent == folder and name.endswith(self._suffixes[kind]):
                return kind
        return None

    def _touch(self, path: Path, *, complete: bool = False) -> None:
        """An event on ``path``; ``complete``: the event says the file is whole (report it now)."""
        kind = self._kind_of(path)
        if kind is None:
            return
        with self._cond:
            entry = self._pending.get(path)
            due = time.monotonic() + (0.0 if complete else self._debounce_s)
            if entry is None:
                self._pending[path] = _Pending(kind, due)
            else:
                entry.due = due
            self._cond.notify_all()

    def _run(self) -> None:
        while True:
            ready: list[tuple[Path, _Pending]] = []
            with self._cond:
                while not self._stopped:
                    now = time.monotonic()
                    ready = [(p, e) for p, e in self._pending.items() if e.due <= now]
                    if ready:
                        break
                    wait = min((e.due for e in self._pending.values()), default=now + 3600) - now
                    self._cond.wait(timeout=max(wait, 0.0005))
                if self._stopped:
                    return
                reports: list[FileChange] = []
                for path, entry in ready:
                    exists = path.is_file()
                    if not exists:
                        if entry.missing_since is None:
                            entry.missing_since = now
                        if now - entry.missing_since < self._grace_s:
                            entry.due = entry.missing_since + self._grace_s
                            continue
                    del self._pending[path]
                    reports.append(FileChange(entry.kind, path.stem, path, exists))
            for change in reports:
                try:
                    self._callback(change)
                except Exception:  # a failing consumer must not kill the watcher
                    traceback.print_exc()
