"""A workspace: a folder with ``skills/``, ``params/`` and ``plays/``; the one content loader.

The framework reaches content only through here. Skills are found by globbing
``skills/*.py``: a file holding one :class:`Skill` subclass is a skill named by its stem.
"""

from __future__ import annotations

import hashlib
import importlib.util
import sys
import traceback
from dataclasses import dataclass, field
from pathlib import Path

from workbench.config.params import ParamsError, Problem
from workbench.model.system import SYSTEM_FILE, SystemParams, load_system
from workbench.runtime.skill import SKILL_FAILURES, Skill
from workbench.runtime.watchdog import Budget, SkillOverrun

__all__ = ["SkillCatalog", "UnknownPlayError", "Workspace", "WorkspaceError"]

RESERVED_NAMES = {"system"}


class WorkspaceError(Exception):
    """The workspace itself cannot be used (missing folders)."""


# Wall-clock seconds a skill file may take to import (a skill file defines classes: milliseconds).
IMPORT_BUDGET_S = 10.0


def _error_line(exc: BaseException, path: Path) -> int | None:
    """The line of ``path`` where the import failed: a syntax error's, else the deepest frame in the file."""
    if isinstance(exc, SyntaxError) and exc.filename == str(path):
        return exc.lineno
    line = None
    for frame in traceback.extract_tb(exc.__traceback__):
        if frame.filename == str(path):
            line = frame.lineno
    return line


def _import_failure(exc: BaseException) -> str:
    """What went wrong importing a skill file, without importlib's own frames."""
    if isinstance(exc, SkillOverrun):
        return f"importing it took longer than {IMPORT_BUDGET_S:g} s (an endless loop at import time?)"
    if isinstance(exc, SyntaxError):
        shown = (exc.text or "").strip()
        return f"failed to import: {type(exc).__name__}: {exc.msg}" + (f": {shown}" if shown else "")
    frames = [f for f in traceback.extract_tb(exc.__traceback__) if "importlib" not in f.filename]
    trace = "".join(traceback.format_list(frames)) + "".join(traceback.format_exception_only(exc))
    return f"failed to import:\n{trace.rstrip()}"


class UnknownPlayError(FileNotFoundError):
    """A play name that is not one of the workspace's plays (a name from the page or a file, not a path)."""


@dataclass(slots=True)
class SkillCatalog:
    """Discovered skill classes by name, and the problems of files that did not load."""

    classes: dict[str, type[Skill]] = field(default_factory=dict)
    problems: list[Problem] = field(default_factory=list)


class Workspace:
    def __init__(self, root: Path) -> None:
        self.root = root.resolve()
        for sub in ("skills", "params", "plays"):
            if not (self.root / sub).is_dir():
                raise WorkspaceError(f"{self.root} is not a workspace: it has no {sub}/ folder")
        self.skills_dir = self.root / "skills"
        self.params_dir = self.root / "params"
        self.plays_dir = self.root / "plays"
        self._catalog: SkillCatalog | None = None

    @property
    def system_file(self) -> Path:
        return self.params_dir / SYSTEM_FILE

    def system(self, division: str | None = None) -> SystemParams:
        return load_system(self.system_file, division=division)

    def skill_files(self) -> list[Path]:
        return sorted(p for p in self.skills_dir.glob("*.py") if not p.name.startswith("_"))

    def play_names(self) -> list[str]:
        return sorted(p.stem for p in self.plays_dir.glob("*.yaml"))

    def play_file(self, name: str) -> Path:
        """The file of the play ``name``: one of :meth:`play_names`, else :class:`UnknownPlayError`.

        A play is named by its file's stem in ``plays/``; a name is never a path, so nothing
        read through here lies outside the workspace whatever the name (``../../x`` included).
        """
        if not isinstance(name, str) or name not in self.play_names():
            shown = repr(name)[:80]
            raise UnknownPlayError(f"no play {shown} in {self.plays_dir}")
        return self.plays_dir / f"{name}.yaml"

    def skills(self) -> SkillCatalog:
        """Import every skill file once (cached for this Workspace object)."""
        if self._catalog is None:
            self._catalog = self._discover()
        return self._catalog

    def _discover(self) -> SkillCatalog:
        catalog = SkillCatalog()
        for path in self.skill_files():
            name = path.stem
            if name in RESERVED_NAMES:
                catalog.problems.append(Problem(str(path), f"{name!r} is a reserved name; rename the file"))
                continue
            module_name = f"workbench_content_{hashlib.sha1(str(self.root).encode()).hexdigest()[:12]}.skills.{name}"
            stamp = path.stat().st_mtime_ns
            module = sys.modules.get(module_name)
            # One module per file version: a second Workspace on the same folder must see the same
            # classes (enums in params are resolved in the module, and must be the module's own).
            if module is None or getattr(module, "__workbench_stamp__", None) != stamp:
                budget = Budget(IMPORT_BUDGET_S)
                try:
                    spec = importlib.util.spec_from_file_location(module_name, path)
                    assert spec is not None and spec.loader is not None
                    module = importlib.util.module_from_spec(spec)
                    module.__workbench_stamp__ = stamp  # type: ignore[attr-defined]
                    sys.modules[module_name] = module
                    budget.arm()  # an endless loop at import time must not hang every command
                    try:
                        spec.loader.exec_module(module)
                    finally:
                        budget.disarm()
                except SKILL_FAILURES as exc:
                    sys.modules.pop(module_name, None)
                    catalog.problems.append(Problem(str(path), _import_failure(exc), line=_error_line(exc, path)))
                    continue
            found = [
                obj
                for obj in vars(module).values()
                if isinstance(obj, type) and issubclass(obj, Skill) and obj.__module__ == module_name
            ]
            if len(found) != 1:
                what = "no Skill subclass" if not found else f"{len(found)} Skill subclasses"
                catalog.problems.append(Problem(str(path), f"expected one Skill subclass, found {what}"))
                continue
            cls = found[0]
            cls.name = name
            catalog.classes[name] = cls
        return catalog

    def check_params_files(self, catalog: SkillCatalog) -> list[Problem]:
        """Problems with every skill's params file (missing files and bad values)."""
        from workbench.runtime.skill_set import ParamSource

        source = ParamSource(self.params_dir)
        problems: list[Problem] = []
        for name, cls in catalog.classes.items():
            if cls.Params is None:
                continue
            try:
                source.load(name, cls.Params)
            except ParamsError as exc:
                problems.extend(exc.problems)
        for path in sorted(self.params_dir.glob("*.yaml")):
            if path.stem not in catalog.classes and path.name != SYSTEM_FILE:
                problems.append(Problem(str(path), f"no skill named {path.stem!r} uses this file"))
        return problems
