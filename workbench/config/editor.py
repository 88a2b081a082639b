"""Editing skills' params files as a human would, headless: the one edit the Params panel and ``tune --apply`` share.

:class:`ParamsEditor` owns, for every skill with a ``Params`` dataclass, the file's text as the
editor last loaded or wrote it; with that it

- validates a value against the skill's schema (:meth:`ParamsEditor.coerce`: a slider's
  ``3.0`` for an int is ``3``, an enum's shown text is its value, out-of-bounds is refused);
- writes values keeping the humans' comments and key order (:mod:`workbench.config.yaml_edit`),
  atomically (a watcher or a running session never reads half a file) and keeping the file's
  mode;
- refuses to overwrite a change made on disk since (:class:`EditConflict`), unless forced;
- keeps the undo history of edits (a drag of one slider is one step).

It holds no widgets and no session: the panel shows what it says, and ``tune --apply`` turns
its refusals into one-line errors. Not thread-safe: its owner serialises the calls (the panel
holds its lock around every one).
"""

from __future__ import annotations

import enum
import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from workbench.config.params import (
    ParamsError,
    ParamSpec,
    Problem,
    atomic_write_text,
    build_params,
    param_specs,
    read_text_file,
    read_yaml_mapping,
)
from workbench.config.yaml_edit import apply_values

__all__ = ["Edit", "EditConflict", "ParamsEditor", "UndoStep"]

_DRAG_S = 1.5  # edits of one key closer together than this are one undo step (a slider drag)
_UNDO_STEPS = 200


class EditConflict(Exception):
    """The file is not the text the editor last loaded or wrote: nothing was written.

    ``disk`` is the file's text now (None: it is gone), ``known`` the editor's (None: it never loaded).
    """

    def __init__(self, skill: str, path: Path, *, disk: str | None, known: str | None) -> None:
        self.skill, self.path, self.disk, self.known = skill, path, disk, known
        super().__init__(f"params/{path.name} {self.what} since it was loaded: nothing written")

    @property
    def what(self) -> str:
        """What happened to the file, in words: "changed on disk", "was deleted", "is missing", "did not load"."""
        if self.known is None:
            return "is missing" if self.disk is None else "did not load"
        return "was deleted" if self.disk is None else "changed on disk"


@dataclass(frozen=True, slots=True)
class Edit:
    """A prepared edit of one skill's file: what :meth:`ParamsEditor.commit` writes.

    ``problems``: what is wrong with ``text`` as the skill's params (empty: the file will load).
    """

    skill: str
    path: Path
    values: Mapping[str, Any]
    text: str
    problems: tuple[Problem, ...]


@dataclass(slots=True)
class UndoStep:
    """One undoable edit: ``skill.key`` went from ``old`` to ``new`` (at ``at``, monotonic seconds)."""

    skill: str
    key: str
    old: Any
    new: Any
    at: float


class ParamsEditor:
    """The params files of ``schemas`` (skill name -> its Params dataclass) in ``params_dir``.

    Each file's text is read when the editor is built: that is the text an edit expects to find
    until :meth:`loaded` or :meth:`commit` says otherwise.
    """

    def __init__(self, params_dir: Path, schemas: Mapping[str, type]) -> None:
        self.params_dir = params_dir
        self._schemas = dict(schemas)
        self._specs = {name: {s.name: s for s in param_specs(cls)} for name, cls in self._schemas.items()}
        self._known: dict[str, str | None] = {name: self.read(name) for name in self._schemas}
        self._undo: list[UndoStep] = []

    # ----- the files ---------------------------------------------------------------------------

    @property
    def skills(self) -> tuple[str, ...]:
        return tuple(self._schemas)

    def path(self, skill: str) -> Path:
        return self.params_dir / f"{skill}.yaml"

    def define(self, skill: str, schema: type) -> None:
        """A new skill, or a skill's new ``Params`` (its code was reloaded): edits validate against it.
        A new skill's file is expected as it is on disk now."""
        self._schemas[skill] = schema
        self._specs[skill] = {s.name: s for s in param_specs(schema)}
        if skill not in self._known:
            self._known[skill] = self.read(skill)

    def forget(self, skill: str) -> None:
        """A skill that is gone (its file was removed): no more edits of its params."""
        self._schemas.pop(skill, None)
        self._specs.pop(skill, None)
        self._known.pop(skill, None)

    def specs(self, skill: str) -> dict[str, ParamSpec]:
        """The skill's params by name, in declaration order."""
        return self._specs[skill]

    def read(self, skill: str) -> str | None:
        """The file's text on disk now (None: missing, unreadable, or not a small UTF-8 text file)."""
        try:
            return read_text_file(self.path(skill))
        except ParamsError:
            return None

    def known(self, skill: str) -> str | None:
        """The text the editor expects on disk: as last loaded or written (None: never loaded)."""
        return self._known[skill]

    def loaded(self, skill: str, text: str | None) -> None:
        """The session loaded ``text`` from the file (None: the file did not load): edits expect it from now on."""
        self._known[skill] = text

    def changed_on_disk(self, skill: str) -> bool:
        """Is the file now other than the text the editor expects?"""
        return self.read(skill) != self._known[skill]

    # ----- values ------------------------------------------------------------------------------

    def coerce(self, skill: str, key: str, raw: Any) -> Any:
        """``raw`` (from a widget or the command line) as the file will hold it; ValueError if the schema refuses it.

        A slider sends floats (an int param's ``3.0`` is ``3``), a dropdown the enum's shown text
        (mapped back to its value), a float keeps 12 significant digits (``0.1 + 0.2`` is ``0.3``).
        """
        spec = self._specs[skill].get(key)
        if spec is None:
            raise ValueError(f"{skill} has no param {key!r} (known: {', '.join(self._specs[skill])})")
        kind = spec.type
        if isinstance(kind, type) and issubclass(kind, enum.Enum) and isinstance(raw, str):
            # The dropdown shows str(value): map it back (an enum's values need not be strings).
            raw = next((m.value for m in kind if str(m.value) == raw), raw)
        if kind is int and isinstance(raw, float):
            raw = int(round(raw))
        if kind is float and isinstance(raw, int) and not isinstance(raw, bool):
            raw = float(raw)
        if kind is float and isinstance(raw, float):
            raw = float(f"{raw:.12g}")
        value = spec.coerce(raw)
        return value.value if isinstance(value, enum.Enum) else value

    def problems(self, skill: str, text: str) -> tuple[Problem, ...]:
        """What is wrong with ``text`` as the skill's params file (empty: it loads)."""
        path = self.path(skill)
        try:
            build_params(self._schemas[skill], dict(read_yaml_mapping(path, text=text)), file=str(path))
        except ParamsError as exc:
            return tuple(exc.problems)
        return ()

    # ----- editing -----------------------------------------------------------------------------

    def prepare(self, skill: str, values: Mapping[str, Any], *, force: bool = False,
                fill: Mapping[str, Any] | None = None) -> Edit:
        """The file's text with ``values`` set (validated by :meth:`coerce`), comments and key order kept.

        The edit is made on the file as it is on disk, which must be the text the editor expects
        (:class:`EditConflict` otherwise). ``force`` edits the expected text instead (the disk change
        is lost), or the disk's when the file never loaded. With no file at all, ``fill`` (the values
        the skill runs on) is written with ``values``. ValueError for a refused value,
        :class:`~workbench.config.yaml_edit.YamlEditError` for a file that does not parse.
        """
        coerced = {k: self.coerce(skill, k, v) for k, v in values.items()}
        disk = self.read(skill)
        known = self._known[skill]
        if not force and disk != known:
            raise EditConflict(skill, self.path(skill), disk=disk, known=known)
        base = known if force else disk
        if base is None:
            base = disk  # never loaded (in error from the start): edit the disk's text
        to_write: Mapping[str, Any] = coerced
        if base is None:  # no file to edit: write every value the skill runs on
            base, to_write = "", {**(fill or {}), **coerced}
        text = apply_values(base, to_write, file=f"params/{self.path(skill).name}")
        return Edit(skill, self.path(skill), coerced, text, self.problems(skill, text))

    def commit(self, edit: Edit) -> None:
        """Write ``edit`` atomically, keeping the file's mode; the editor expects its text from now on."""
        atomic_write_text(edit.path, edit.text)  # it keeps the file's mode
        self._known[edit.skill] = edit.text

    def write(self, skill: str, values: Mapping[str, Any], *, force: bool = False,
              fill: Mapping[str, Any] | None = None) -> Edit:
        """:meth:`prepare` then :meth:`commit`; the edit written (its ``problems`` say if the file now loads)."""
        edit = self.prepare(skill, values, force=force, fill=fill)
        self.commit(edit)
        return edit

    # ----- undo --------------------------------------------------------------------------------

    def note(self, skill: str, old: Mapping[str, Any], new: Mapping[str, Any], *, now: float | None = None) -> None:
        """Record an edit (``old`` and ``new`` values by key) for undo; a key edited again within 1.5 s
        (one slider drag) extends its last step instead of adding one."""
        at = time.monotonic() if now is None else now
        for key, value in new.items():
            last = self._undo[-1] if self._undo else None
            if last is not None and (last.skill, last.key) == (skill, key) and at - last.at < _DRAG_S:
                last.new, last.at = value, at
            else:
                self._undo.append(UndoStep(skill, key, old.get(key), value, at))
        del self._undo[:-_UNDO_STEPS]

    @property
    def last_step(self) -> UndoStep | None:
        """The step :meth:`take_undo` would return, or None."""
        return self._undo[-1] if self._undo else None

    def recent_steps(self, n: int = 3) -> list[UndoStep]:
        """The last ``n`` undo steps, newest first (what the panel lists as the edit history)."""
        return self._undo[::-1][:n]

    def follow_file(self, skill: str, values: Mapping[str, Any]) -> list[UndoStep]:
        """The file of ``skill`` now holds ``values`` (loaded from disk): forget the steps whose new
        value is no longer there (a disk edit changed it again, or back), so undo never reverts a
        change made outside the browser and the history says what the file holds. Returns the steps dropped."""
        def plain(v: Any) -> Any:
            return v.value if isinstance(v, enum.Enum) else v

        stale = [u for u in self._undo if u.skill == skill and u.key in values and plain(values[u.key]) != plain(u.new)]
        gone = {id(u) for u in stale}
        self._undo = [u for u in self._undo if id(u) not in gone]
        return stale

    def take_undo(self) -> UndoStep | None:
        """Remove and return the latest undo step (None: nothing to undo): its owner puts ``old`` back."""
        return self._undo.pop() if self._undo else None
