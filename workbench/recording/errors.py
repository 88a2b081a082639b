"""The recording's error (which file, and why) and the version a recording names."""

from __future__ import annotations

import os

__all__ = ["RecordingError", "workbench_version"]


class RecordingError(Exception):
    """A recording cannot be read (or written, or run from): which file, and why, in one line."""

    def __init__(self, path: str | os.PathLike[str], reason: str) -> None:
        self.path = str(path)
        self.reason = reason
        super().__init__(f"{self.path}: {reason}")


def workbench_version() -> str:
    """The installed skill-workbench version ('0.1.0' when run from a source tree)."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("skill-workbench")
    except PackageNotFoundError:
        return "0.1.0"
