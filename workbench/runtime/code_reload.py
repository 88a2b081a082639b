"""Live code: a saved skill file is loaded again and its new class runs from the next frame.

This module owns the reload of skill code (the watcher says which file changed; the server, the
tests and ``workbench run --watch`` call this). It is validate-then-swap, in two halves:

- :meth:`CodeReloader.prepare`, off the stepping thread (the watcher's): imports the changed
  files through the workspace's one loader (:meth:`Workspace.load_skill_file`), checks every
  new class's ``Params`` against its params file, and returns a :class:`CodeChange`: the
  classes to swap in, the skills whose file is gone, and the problems of the files that did not
  load (a syntax error, an import error, an exception while the module runs, no ``Skill``
  subclass, a ``Params`` the file no longer fits), each with file and line. A broken file's
  previous class stays in the workspace's catalog: the previous code keeps running, and the
  next good save replaces it. A helper module (``skills/_*.py``) changing reloads every skill.
  It never touches a Session.
- :func:`apply_code_change`, on the stepping thread between frames (``Session.submit``): every
  SkillSet gets fresh instances of the new classes (their state starts afresh: they
  initialize on their next run), their params loaded from the file with the play's overrides
  (the values in force are kept; a file the new class refuses keeps the old code), the
  assigned skill configured again with the play's arguments; the world is not touched, so the
  run goes on from where it is. It reports a ``CODE_RELOADED`` event (a timeline marker) or a
  ``CODE_ERROR`` for what did not load.
"""

from __future__ import annotations

import hashlib
import threading
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from workbench.config.params import ParamsError, Problem, load_params_file, param_specs
from workbench.runtime.skill import SKILL_FAILURES, Event, EventKind, Skill
from workbench.workspace import SkillCatalog, Workspace, code_version

if TYPE_CHECKING:
    from workbench.runtime.runner import Session

__all__ = ["CodeChange", "CodeReloader", "apply_code_change", "describe_problems"]


@dataclass(frozen=True, slots=True)
class CodeChange:
    """What one save (or a burst of saves) of skill files changes; built off the loop thread."""

    catalog: SkillCatalog  # the workspace's skills after the change: a broken file's previous class kept
    loaded: Mapping[str, type[Skill]]  # skills with new code, or new skills; their params fit their file
    added: tuple[str, ...]  # of ``loaded``: the skills that are new
    removed: tuple[str, ...]  # skills whose file is gone
    problems: tuple[Problem, ...]  # the files that did not load: their previous code keeps running
    files: tuple[Path, ...]  # the files looked at

    @property
    def empty(self) -> bool:
        """Nothing to swap and nothing to report (a save that did not change the bytes)."""
        return not (self.loaded or self.removed or self.problems)


class CodeReloader:
    """Loads changed skill files of one workspace; the catalog it keeps is the workspace's.

    Thread-safe (one prepare at a time). ``held`` names the skills whose new code waits for
    its params file to fit: a save of that params file should prepare the skill file again.
    """

    def __init__(self, workspace: Workspace) -> None:
        self.workspace = workspace
        self.held: set[str] = set()
        self._by_file: dict[str, list[Problem]] | None = None
        self._helpers: dict[Path, str | None] = {}  # helper module -> the SHA-256 of its bytes last seen
        self._lock = threading.Lock()

    def prepare(self, paths: Iterable[Path]) -> CodeChange:
        """Load ``paths`` (skill files or helper modules, changed or gone): the change to apply."""
        ws = self.workspace
        with self._lock:
            before = ws.skills()
            classes = dict(before.classes)
            if self._by_file is None:  # the catalog's problems, by the skill file they are of
                self._by_file = {}
                for p in before.problems:
                    self._by_file.setdefault(p.file, []).append(p)
            by_file = self._by_file
            explicit = [Path(p) for p in paths]
            fresh = any(self._helper_changed(p) for p in explicit if p.name.startswith("_"))
            todo = [p for p in explicit if not p.name.startswith("_")]
            if fresh:  # a helper changed: any skill may import it, so every skill runs its file again
                ws.forget_helpers()
                todo += [p for p in ws.skill_files() if p not in todo]
            loaded: dict[str, type[Skill]] = {}
            removed: list[str] = []
            problems: list[Problem] = []
            for path in todo:
                name = path.stem
                by_file.pop(str(path), None)
                if not path.is_file():
                    self.held.discard(name)
                    if classes.pop(name, None) is not None:
                        removed.append(name)
                    continue
                cls, problem = ws.load_skill_file(path, fresh=fresh)
                found = [problem] if problem is not None else []
                if cls is not None and not found:
                    found = self._params_problems(name, cls, path)
                    if found:
                        self.held.add(name)
                if found:
                    problems += found
                    by_file[str(path)] = found
                    continue
                assert cls is not None
                self.held.discard(name)
                if classes.get(name) is cls:
                    continue  # the same bytes as the code in use (a touch, or a save that changed nothing)
                classes[name] = cls
                loaded[name] = cls
            catalog = SkillCatalog(dict(sorted(classes.items())), [p for ps in by_file.values() for p in ps])
            ws.set_catalog(catalog)
            added = tuple(n for n in loaded if n not in before.classes)
            return CodeChange(catalog, loaded, added, tuple(removed), tuple(problems), tuple(explicit))

    def _helper_changed(self, path: Path) -> bool:
        """A helper module's bytes differ from when it was last reported (one save fires several events)."""
        try:
            digest: str | None = hashlib.sha256(path.read_bytes()).hexdigest()
        except OSError:
            digest = None  # gone
        if self._helpers.get(path, "") == digest:
            return False
        self._helpers[path] = digest
        return True

    def _params_problems(self, name: str, cls: type[Skill], path: Path) -> list[Problem]:
        """The new class's ``Params`` against its params file: the problems (none: it fits)."""
        if cls.Params is None:
            return []
        try:
            param_specs(cls.Params)
        except (TypeError, NameError) as exc:  # not a dataclass, or a type hint that does not resolve
            return [Problem(str(path), f"Params of {cls.__name__} is not a params dataclass: {exc}")]
        try:
            load_params_file(cls.Params, self.workspace.params_dir / f"{name}.yaml")
        except ParamsError as exc:
            return [_for_new_code(p, path) for p in exc.problems]
        return []


def _for_new_code(p: Problem, skill_file: Path) -> Problem:
    note = f" (the new Params of skills/{skill_file.name} expects this; its previous code keeps running)"
    return Problem(p.file, p.message + note, key=p.key, line=p.line)


def apply_code_change(session: Session, change: CodeChange) -> list[Problem]:
    """Swap ``change`` into ``session`` (between frames, on its stepping thread); every problem.

    The problems are the change's (files that did not load) and this session's own: a play
    override or argument the new code refuses (that skill keeps its old code here), a removed
    skill the play assigns (it keeps running until another play is chosen).
    """
    problems: list[Problem] = list(change.problems)
    classes = dict(session.catalog.classes)
    setups = {r.robot_id: r for r in session.play.ours}
    swapped: list[str] = []
    for name, cls in change.loaded.items():
        if cls.Params is not None:
            session.params.invalidate([name])
            try:
                session.params.load(name, cls.Params)
            except ParamsError as exc:
                session.params.invalidate([name])  # the old class loads its values again, not this error
                problems += [_for_new_code(p, session.workspace.skills_dir / f"{name}.py") for p in exc.problems]
                continue
        fresh: dict[int, Skill] = {}
        try:
            for rid, skill_set in session.skill_sets.items():
                skill = skill_set.new_skill(cls)
                skill.load_values(session.params)
                a = session.assignments.get(rid)
                if a is not None and a.skill.get_name() == name:
                    skill.configure(**setups[rid].args)
                fresh[rid] = skill
        except SKILL_FAILURES as exc:  # the new code refuses the play's arguments, or its __init__ raised
            problems.append(Problem(str(session.play.file), f"the new code of {name} cannot start: "
                                    f"{type(exc).__name__}: {exc}; its previous code keeps running"))
            continue
        for rid, skill in fresh.items():
            session.skill_sets[rid].install_skill(name, skill)
            a = session.assignments.get(rid)
            if a is not None and a.skill.get_name() == name:
                a.skill, a.stopped = skill, False  # the fixed code runs again on a robot an error stopped
        classes[name] = cls
        swapped.append(name)
    removed: list[str] = []
    for name in change.removed:
        users = sorted(rid for rid, a in session.assignments.items() if a.skill.get_name() == name)
        if users:
            problems.append(Problem(str(session.workspace.skills_dir / f"{name}.py"),
                                    f"the file was removed, but play {session.play.name} assigns {name} to robot "
                                    f"{', '.join(map(str, users))}: the loaded code keeps running here; "
                                    "the play cannot start again"))
            continue
        for skill_set in session.skill_sets.values():
            skill_set.remove_skill(name)
        classes.pop(name, None)
        removed.append(name)
    session.catalog = SkillCatalog(classes, list(change.catalog.problems))
    if swapped or removed:
        parts = [f"{n} {v.short}" if (v := code_version(classes[n])) else n for n in swapped]
        parts += [f"{n} removed" for n in removed]
        session.strategy.report(Event(EventKind.CODE_RELOADED, "code reloaded: " + ", ".join(parts) +
                              (" (skill state starts fresh; params kept)" if swapped else ""), session.time_s,
                              skill=",".join(swapped + removed)))
    if problems:
        session.strategy.report(Event(EventKind.CODE_ERROR, describe_problems(problems), session.time_s,
                              traceback="\n\n".join(p.message for p in problems)))
    return problems


def describe_problems(problems: Iterable[Problem]) -> str:
    """Every problem as ``file:line: message`` lines (what ``workbench check`` prints too)."""
    return "\n".join(str(p) for p in problems)
