"""The "Save as play" folder of the Timeline tab: the frame on the field as ``plays/<name>.yaml``.

It saves the frame the field shows: the one under the timeline's cursor (live history or an
opened recording), or the newest frame of the live run when nothing is scrubbed. The dialog
asks a name, what the opponents do (static, or their recorded behaviour) and the jitter; an
existing play is replaced only after a confirmation. The work (checks, text, atomic write) is
:mod:`workbench.plays.from_frame`'s; the plays folder's watcher puts the new play in the Play
list.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import viser

from workbench.plays.from_frame import (
    MAX_JITTER_DEG,
    MAX_JITTER_M,
    Jitter,
    OpponentChoice,
    PlayExistsError,
    PlayFromFrameError,
    save_play_from_history,
)
from workbench.recording import History
from workbench.workspace import SkillCatalog, Workspace

__all__ = ["SavePlayPanel"]

_OPPONENTS = {"static": OpponentChoice.STATIC, "as recorded": OpponentChoice.RECORDED}


class SavePlayPanel:
    """Name, opponents, jitter and the Save as play button.

    ``cursor()`` gives (history, index) under the timeline's cursor, (None, None) when live;
    ``take()`` the live history (None if nothing is recorded yet); ``live_frame_number()`` the
    live session's frame number, so that a run reset since its last recorded frame (the field
    shows its start, not that frame) saves nothing. Runs on viser's threads.
    """

    def __init__(
        self,
        server: viser.ViserServer,
        workspace: Workspace,
        *,
        cursor: Callable[[], tuple[History | None, int | None]],
        take: Callable[[], History | None],
        notify: Callable[..., None],
        catalog: SkillCatalog | None = None,
        live_frame_number: Callable[[], int | None] | None = None,
    ) -> None:
        self._server = server
        self._ws = workspace
        self._cursor = cursor
        self._take = take
        self._notify = notify
        self._catalog = catalog
        self._live_frame_number = live_frame_number
        gui = server.gui
        with gui.add_folder("Save as play"):
            gui.add_markdown("<small>The frame on the field (under the cursor, or the live one) as a skill play "
                             "in plays/: a test to run fifty times and tune against.</small>")
            self.name = gui.add_text("Play name", initial_value="", hint="becomes plays/<name>.yaml")
            self.opponents = gui.add_dropdown("Opponents", options=list(_OPPONENTS), initial_value="static",
                                              hint="stand still, or keep the behaviour they had")
            self.jitter_m = gui.add_number("Jitter m", initial_value=0.0, min=0.0, max=MAX_JITTER_M, step=0.01,
                                           hint="positions drawn within ± this per trial (0: the frame exactly)")
            self.jitter_deg = gui.add_number("Jitter deg", initial_value=0.0, min=0.0, max=MAX_JITTER_DEG, step=1.0,
                                             hint="headings and the ball's direction drawn within ± this")
            self.button = gui.add_button("Save as play", icon=viser.Icon.DEVICE_FLOPPY)

        @self.button.on_click
        def _(event: viser.GuiEvent) -> None:
            self.save(event.client)

    def _frame(self) -> tuple[History | None, int | None]:
        history, index = self._cursor()
        if history is None or index is None:
            history = self._take()
            index = len(history) - 1 if history is not None and len(history) else None
            live = self._live_frame_number() if self._live_frame_number is not None else None
            if history is not None and index is not None and live is not None and history.frame_number(index) != live:
                return None, None  # the newest recorded frame is an earlier run's
        return history, index

    def save(self, client: Any = None) -> Path | None:
        """Save the frame on the field with the dialog's settings; an existing play asks first."""
        history, index = self._frame()
        if history is None or index is None:
            self._notify("Nothing to save", "this run has no frame yet (the field shows the play's start): Step or "
                         "Start it first", kind="error", client=client)
            return None
        name = str(self.name.value)
        try:
            jitter = Jitter(distance_m=float(self.jitter_m.value), angle_deg=float(self.jitter_deg.value))
        except (PlayFromFrameError, TypeError, ValueError) as exc:
            self._notify("Cannot save the play", str(exc), kind="error", client=client)
            return None
        opponents = _OPPONENTS.get(str(self.opponents.value), OpponentChoice.STATIC)
        return self._write(history, index, name, jitter, opponents, client, overwrite=False)

    def _write(self, history: History, index: int, name: str, jitter: Jitter, opponents: OpponentChoice,
               client: Any, *, overwrite: bool) -> Path | None:
        where = getattr(history, "path", None)
        meta = history.meta
        source = f"recording {where}" if where else f"the live run of {meta.play if meta else '?'} (not saved)"
        try:
            path = save_play_from_history(history, index, self._ws, name=name, jitter=jitter, opponents=opponents,
                                          overwrite=overwrite, catalog=self._catalog, source=source)
        except PlayExistsError as exc:
            target = client if client is not None else next(iter(self._server.get_clients().values()), None)
            if target is None:  # no page to ask on
                self._notify("Cannot save the play", str(exc), kind="error", client=client)
                return None
            self._confirm(exc.path, target, lambda: self._write(history, index, name, jitter, opponents, target,
                                                                overwrite=True))
            return None
        except (PlayFromFrameError, OSError) as exc:
            self._notify("Cannot save the play", str(exc), kind="error", client=client)
            return None
        self._notify("Play saved", f"plays/{path.name} (frame {history.frame_number(index)}): pick "
                     f"{path.stem} in the Play list", kind="ok", client=client)
        return path

    def _confirm(self, path: Path, target: Any, overwrite: Callable[[], Path | None]) -> None:
        """Ask ``target`` (the page that asked, else any open one) before writing over a play."""
        modal = target.gui.add_modal(f"plays/{path.name} exists")
        with modal:
            target.gui.add_markdown(f"**plays/{path.name}** already exists. **Overwrite** replaces it with this "
                                    "frame's play; **Keep it** writes nothing.")
            yes = target.gui.add_button("Overwrite", color="red")
            no = target.gui.add_button("Keep it")

        def choose(replace: bool) -> None:
            modal.close()
            if replace:
                overwrite()
            else:
                self._notify("Nothing written", f"plays/{path.name} is unchanged", client=target)

        yes.on_click(lambda _e: choose(True))
        no.on_click(lambda _e: choose(False))
