"""Helpers the skill tests share (imported as ``from helpers import ...``; pytest puts tests/ on
the path): the repo's own skill and params files for a throwaway workspace, and stepping a
session until something happens."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from workbench.runtime.runner import Session

REPO = Path(__file__).resolve().parents[1]


def repo_skill_files(*names: str) -> dict[str, str]:
    """The repo's ``skills/<name>.py`` and ``params/<name>.yaml`` for each name, by workspace path."""
    files = {f"skills/{n}.py": (REPO / "skills" / f"{n}.py").read_text() for n in names}
    files |= {f"params/{n}.yaml": (REPO / "params" / f"{n}.yaml").read_text() for n in names}
    return files


def step_until(s: Session, done: Callable[[], bool], seconds: float) -> None:
    """Step until ``done()`` holds; AssertionError if it does not within ``seconds``."""
    for _ in range(int(seconds / s.frame_dt_s)):
        s.step()
        if done():
            return
    raise AssertionError("condition not reached in time")
