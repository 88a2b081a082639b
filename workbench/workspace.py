"""A workspace: a folder with ``skills/``, ``params/`` and ``plays/``; the one content loader.

The framework reaches content only through here. Skills are found by globbing
``skills/*.py``: a file holding one :class:`Skill` subclass is a skill named by its stem.
``skills/_*.py`` are helper modules a skill imports relatively (``from ._geometry import x``).
Every workspace module is compiled from the bytes of its file, one module per content, and
each skill class carries the :class:`CodeVersion` it was loaded from (live code reload,
:mod:`workbench.runtime.code_reload`, loads files through here too).
"""

from __future__ import annotations

import ast
import hashlib
import importlib.abc
import importlib.machinery
import importlib.util
import linecache
import sys
import threading
import time
import traceback
import types
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from workbench.config.params import ParamsError, Problem
from workbench.model.system import SYSTEM_FILE, SystemParams, load_system
from workbench.runtime.skill import SKILL_FAILURES, Skill
from workbench.runtime.watchdog import Budget, SkillOverrun

__all__ = ["CodeVersion", "SkillCatalog", "UnknownPlayError", "Workspace", "WorkspaceError", "code_version"]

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


def _import_failure(exc: BaseException, path: Path) -> str:
    """What went wrong importing a skill file, without importlib's own frames."""
    if isinstance(exc, SkillOverrun):
        return f"importing it took longer than {IMPORT_BUDGET_S:g} s (an endless loop at import time?)"
    if isinstance(exc, SyntaxError):
        shown = (exc.text or "").strip()
        # A syntax error in a helper module the skill imports: say which file and line.
        where = f" in {exc.filename} line {exc.lineno}" if exc.filename and exc.filename != str(path) else ""
        return f"failed to import: {type(exc).__name__}{where}: {exc.msg}" + (f": {shown}" if shown else "")
    frames = [f for f in traceback.extract_tb(exc.__traceback__)
              if "importlib" not in f.filename and f.filename != __file__]
    trace = "".join(traceback.format_list(frames)) + "".join(traceback.format_exception_only(exc))
    return f"failed to import:\n{trace.rstrip()}"


def _exec_source(module: types.ModuleType, source: bytes, path: Path) -> None:
    """Run a workspace module from the bytes read; its lines go to ``linecache`` so tracebacks
    show this version of the file, not a later one."""
    code = compile(source, str(path), "exec", dont_inherit=True)
    text = source.decode("utf-8", errors="replace")
    linecache.cache[str(path)] = (len(source), None, text.splitlines(keepends=True), str(path))
    exec(code, module.__dict__)  # noqa: S102 - a skill file is code the user runs on purpose


def _class_line(source: bytes, class_name: str) -> int | None:
    """The line of ``class <class_name>`` in a source that compiled."""
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ClassDef) and node.name == class_name:
            return node.lineno
    return None


class _SourceLoader(importlib.abc.Loader):
    """Loads a workspace module from its source every time (never from a ``.pyc``)."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> None:
        return None  # the default module

    def exec_module(self, module: types.ModuleType) -> None:
        _exec_source(module, self.path.read_bytes(), self.path)


class _HelperFinder(importlib.abc.MetaPathFinder):
    """Finds ``<package>.<stem>`` as ``skills/<stem>.py`` of its workspace (the helper modules)."""

    def __init__(self) -> None:
        self.folders: dict[str, Path] = {}  # a workspace's package -> its skills/ folder

    def find_spec(self, fullname: str, path: Any = None, target: Any = None) -> importlib.machinery.ModuleSpec | None:
        head, _, stem = fullname.rpartition(".")
        folder = self.folders.get(head)
        if folder is None:
            return None
        file = folder / f"{stem}.py"
        if not file.is_file():
            return None
        return importlib.util.spec_from_file_location(fullname, file, loader=_SourceLoader(file))


_PACKAGE_LOCK = threading.Lock()
_FINDER = _HelperFinder()


@dataclass(frozen=True, slots=True)
class CodeVersion:
    """Which version of a skill file a class was loaded from: the source's SHA-256, and when."""

    file: str
    sha256: str
    loaded_at: float  # time.time() of the import

    @property
    def short(self) -> str:
        return self.sha256[:8]

    def label(self) -> str:
        """``1a2b3c4d · 14:05:09``: the hash and the local time it was loaded."""
        return f"{self.short} · {time.strftime('%H:%M:%S', time.localtime(self.loaded_at))}"


def code_version(cls: type) -> CodeVersion | None:
    """The version of its file a skill class was loaded from (None for a class not loaded from a workspace)."""
    return getattr(cls, "__workbench_code__", None)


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

    def set_catalog(self, catalog: SkillCatalog) -> None:
        """The catalog :meth:`skills` hands out from now on (a live code reload's, see
        :mod:`workbench.runtime.code_reload`)."""
        self._catalog = catalog

    @property
    def module_prefix(self) -> str:
        """The package this workspace's modules live in: ``<prefix>.skills.<stem>``."""
        return f"workbench_content_{hashlib.sha1(str(self.root).encode()).hexdigest()[:12]}"

    def _discover(self) -> SkillCatalog:
        catalog = SkillCatalog()
        for path in self.skill_files():
            cls, problem = self.load_skill_file(path)
            if problem is not None:
                catalog.problems.append(problem)
            if cls is not None:
                catalog.classes[path.stem] = cls
        return catalog

    def load_skill_file(self, path: Path, *, fresh: bool = False) -> tuple[type[Skill] | None, Problem | None]:
        """The one Skill subclass of a skill file, or the problem (file, line, error) why not.

        One module per file content: the file is executed again only when its bytes changed (or
        ``fresh``: a helper module it may import changed), so a second Workspace on the same
        folder sees the same classes (enums in params are resolved in the module, and must be
        the module's own). The source is compiled from the bytes read, never from a cached
        ``.pyc`` (a save within the same second and of the same size would look unchanged to it).
        """
        name = path.stem
        if name in RESERVED_NAMES:
            return None, Problem(str(path), f"{name!r} is a reserved name; rename the file", line=1)
        self._ensure_package()
        module_name = f"{self.module_prefix}.skills.{name}"
        try:
            source = path.read_bytes()
        except OSError as exc:
            return None, Problem(str(path), f"cannot read: {exc.strerror}")
        sha = hashlib.sha256(source).hexdigest()
        module = sys.modules.get(module_name)
        if fresh or module is None or getattr(module, "__workbench_stamp__", None) != sha:
            budget = Budget(IMPORT_BUDGET_S)
            try:
                spec = importlib.util.spec_from_file_location(module_name, path, loader=_SourceLoader(path))
                assert spec is not None
                module = importlib.util.module_from_spec(spec)
                module.__workbench_stamp__ = sha  # type: ignore[attr-defined]
                module.__workbench_loaded_at__ = time.time()  # type: ignore[attr-defined]
                sys.modules[module_name] = module
                budget.arm()  # an endless loop at import time must not hang every command
                try:
                    _exec_source(module, source, path)
                finally:
                    budget.disarm()
            except SKILL_FAILURES as exc:
                sys.modules.pop(module_name, None)
                return None, Problem(str(path), _import_failure(exc, path), line=_error_line(exc, path))
        found = [
            obj
            for obj in vars(module).values()
            if isinstance(obj, type) and issubclass(obj, Skill) and obj.__module__ == module_name
        ]
        if len(found) != 1:
            what = "no Skill subclass" if not found else f"{len(found)} Skill subclasses"
            line = _class_line(source, found[1].__name__) if len(found) > 1 else 1
            return None, Problem(str(path), f"expected one Skill subclass, found {what}", line=line)
        cls = found[0]
        cls.name = name
        cls.__workbench_code__ = CodeVersion(str(path), sha, module.__workbench_loaded_at__)  # type: ignore[attr-defined]
        return cls, None

    def forget_helpers(self) -> list[str]:
        """Drop the workspace's helper modules (``skills/_*.py``) from ``sys.modules``, so the
        next import of each runs its file again; the names dropped."""
        prefix = f"{self.module_prefix}.skills._"
        gone = [name for name in sys.modules if name.startswith(prefix)]
        for name in gone:
            sys.modules.pop(name, None)
        return gone

    def _ensure_package(self) -> None:
        """Make ``skills/`` this workspace's package, so a skill imports the workspace's helper
        modules relatively (``from ._geometry import lead_point`` reads ``skills/_geometry.py``),
        each compiled from its source as the skills are."""
        prefix = self.module_prefix
        package = f"{prefix}.skills"
        with _PACKAGE_LOCK:
            if package in sys.modules:
                return
            top = types.ModuleType(prefix)
            top.__path__ = []
            sys.modules.setdefault(prefix, top)
            pkg = types.ModuleType(package)
            pkg.__path__ = [str(self.skills_dir)]
            pkg.__package__ = package
            sys.modules[package] = pkg
            _FINDER.folders[package] = self.skills_dir
            if _FINDER not in sys.meta_path:
                sys.meta_path.insert(0, _FINDER)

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
