"""The run commands the panels, the timeline and the watcher send to the live loop: one frozen dataclass each.

A sender builds one and hands it to :meth:`Workbench.command <workbench.ui.server.Workbench.command>`
(any thread); the live loop runs it between frames, in the order sent, with the handler made for
its type. A command holds plain values the sender already checked or converted (a preset, a
factor): only the play's name comes from the page as it is, and the loop refuses one that is
not offered.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, TypeAlias

from workbench.runtime.vision import VisionPreset

if TYPE_CHECKING:
    from workbench.recording import History

__all__ = [
    "Command",
    "NewSeed",
    "Pause",
    "PlaysChanged",
    "Reset",
    "RunFromHere",
    "SelectPlay",
    "SetSpeed",
    "SetVision",
    "Start",
    "Step",
]


@dataclass(frozen=True, slots=True)
class Start:
    """Run (back to live from the timeline); after an end, first a new run of the play with the seed shown."""


@dataclass(frozen=True, slots=True)
class Pause:
    """Stop stepping; the world stays as it is."""


@dataclass(frozen=True, slots=True)
class Step:
    """Pause and step one frame (back to live from the timeline)."""


@dataclass(frozen=True, slots=True)
class Reset:
    """Pause and start the play anew from its file, with the seed shown."""


@dataclass(frozen=True, slots=True)
class NewSeed:
    """Pause and start the play anew with the next seed (shown in the Seed box)."""


@dataclass(frozen=True, slots=True)
class SelectPlay:
    """Load the play ``name`` (paused), if it is one of the workspace's plays.

    ``name`` is what the page sent; ``client`` the tab that sent it, told when it is refused.
    """

    name: str
    client: Any = None


@dataclass(frozen=True, slots=True)
class SetVision:
    """Start the play anew with the vision ``preset``, running if it ran."""

    preset: VisionPreset


@dataclass(frozen=True, slots=True)
class SetSpeed:
    """Step at ``factor`` times real time (``math.inf``: as fast as possible)."""

    factor: float


@dataclass(frozen=True, slots=True)
class PlaysChanged:
    """The watcher saw ``plays/<name>.yaml`` change (``exists``) or vanish."""

    name: str
    exists: bool


@dataclass(frozen=True, slots=True)
class RunFromHere:
    """Start a new live run (paused) from frame ``index`` of ``history``."""

    history: History
    index: int


Command: TypeAlias = (
    Start | Pause | Step | Reset | NewSeed | SelectPlay | SetVision | SetSpeed | PlaysChanged | RunFromHere
)
