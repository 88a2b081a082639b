"""Shared fixtures: the repo's workspace, and throwaway workspaces built from files."""

from __future__ import annotations

import shutil
import textwrap
from pathlib import Path

import pytest

from workbench.workspace import Workspace

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture
def repo_workspace() -> Workspace:
    return Workspace(REPO)


def make_workspace(root: Path, files: dict[str, str]) -> Workspace:
    """A workspace in ``root`` with the repo's system params and the given files."""
    for sub in ("skills", "params", "plays"):
        (root / sub).mkdir(parents=True, exist_ok=True)
    shutil.copy(REPO / "params" / "system.yaml", root / "params" / "system.yaml")
    for rel, text in files.items():
        (root / rel).write_text(textwrap.dedent(text))
    return Workspace(root)


@pytest.fixture
def workspace_factory(tmp_path: Path):
    def factory(files: dict[str, str], name: str = "ws") -> Workspace:
        return make_workspace(tmp_path / name, files)

    return factory


@pytest.fixture
def copied_repo_workspace(tmp_path: Path) -> Path:
    """A copy of the repo's skills/, params/, plays/ in a temporary folder."""
    root = tmp_path / "workspace"
    for sub in ("skills", "params", "plays"):
        shutil.copytree(REPO / sub, root / sub, ignore=shutil.ignore_patterns("__pycache__"))
    return root
