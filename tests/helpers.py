"""Helpers the tests share (imported as ``from helpers import ...``; pytest puts tests/ on the
path): the repo's own skill and params files for a throwaway workspace, stepping a session until
something happens, and the error a fresh Python's import ends with."""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Callable, Iterable
from pathlib import Path

from workbench.plays.play import load_play
from workbench.runtime.runner import Session

REPO = Path(__file__).resolve().parents[1]


def repo_skill_files(*names: str) -> dict[str, str]:
    """The repo's ``skills/<name>.py`` and ``params/<name>.yaml`` for each name, by workspace path."""
    files = {f"skills/{n}.py": (REPO / "skills" / f"{n}.py").read_text() for n in names}
    files |= {f"params/{n}.yaml": (REPO / "params" / f"{n}.yaml").read_text() for n in names}
    return files


def play_session(workspace_factory: Callable, skills: Iterable[str], play: str, *, name: str, seed: int = 1) -> Session:
    """A Session of the play text ``play`` (saved as ``plays/<name>.yaml``) in a throwaway
    workspace holding the repo's files of ``skills`` (``workspace_factory``: the fixture)."""
    files = repo_skill_files(*skills)
    files[f"plays/{name}.yaml"] = play
    ws = workspace_factory(files)
    return Session(ws, load_play(ws.play_file(name)), seed=seed)


def step_until(s: Session, done: Callable[[], bool], seconds: float) -> None:
    """Step until ``done()`` holds; AssertionError if it does not within ``seconds``."""
    for _ in range(int(seconds / s.frame_dt_s)):
        s.step()
        if done():
            return
    raise AssertionError("condition not reached in time")


def import_error(setup: str, module: str) -> str:
    """The last stderr line of a fresh Python that fails to import ``module`` after ``setup`` ran
    (how a compiled module that is missing or stale is refused)."""
    code = f"{setup}\nimport {module}\n"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert result.returncode != 0
    return result.stderr.strip().splitlines()[-1]


def without_module(name: str) -> str:
    """Setup code for :func:`import_error`: importing ``name`` fails as an unbuilt module does."""
    return (
        "import sys\n"
        "class Block:\n"
        "    def find_spec(self, name, path=None, target=None):\n"
        f"        if name == {name!r}: raise ImportError('not built')\n"
        "sys.meta_path.insert(0, Block())"
    )
