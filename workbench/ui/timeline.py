"""The Timeline tab: scrub, step and replay a recorded history (live, paused; or a saved file).

The panel only keeps the history snapshot and the index under the cursor; whoever owns it (the
live loop, or the replay server's loop) calls :meth:`TimelinePanel.tick` 10-75 times a second
and draws the frame it returns (a :class:`~workbench.recording.FrameRecord`, drawn by the scene
and the panels as they draw the live frame). Widget writes happen at most at the panel period (~10 Hz).
"""

from __future__ import annotations

import contextlib
import os
import tempfile
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import viser

from workbench.recording import FrameRecord, History, MarkerKind, Recording, RecordingError, load_recording
from workbench.ui.panels import _fmt

__all__ = ["TimelinePanel", "REPLAY_SPEEDS"]

REPLAY_SPEEDS = ("0.1x", "0.25x", "0.5x", "1x", "2x", "3x")
_WIDGET_PERIOD_S = 0.1
_STRIP_PERIOD_S = 0.5
_STRIP_WIDTH = 48
_STRIP_SYMBOLS = {MarkerKind.OUTCOME: "◆", MarkerKind.PARAM_CHANGE: "P", MarkerKind.FRUSTRATED: "F",
                  MarkerKind.SKILL_ERROR: "E", MarkerKind.CODE_RELOAD: "C"}


def marker_strip(h: History, marks: list[Any], width: int = _STRIP_WIDTH) -> str:
    """A line of ``width`` cells along the slider, a marker's symbol in the cell of its frame."""
    n = len(h)
    if not marks or n < 2:
        return ""
    cells = ["·"] * width
    for m in marks:
        sym = _STRIP_SYMBOLS.get(m.kind)
        if sym is None:
            continue
        c = max(0, min(width - 1, round(m.index / (n - 1) * (width - 1))))
        if cells[c] == "·" or sym == "◆":
            cells[c] = sym
    legend = "◆ outcome · P param change · F frustrated · E skill error · C code reload"
    return f"`{''.join(cells)}`\n\n<small>{legend}</small>"


def load_upload(name: str, content: bytes) -> Recording:
    """A recording from an uploaded file's bytes (through a temporary file); RecordingError if bad."""
    fd, tmp = tempfile.mkstemp(suffix=".mcap", prefix="workbench-upload-")
    try:
        with os.fdopen(fd, "wb") as out:
            out.write(content)
        try:
            rec = load_recording(tmp)
        except RecordingError as exc:
            raise RecordingError(name, exc.reason) from None
        if rec.meta is None or not len(rec):
            raise RecordingError(name, "it holds no frames")
        rec.path = Path(name)  # the file as the user named it (the temporary copy is gone)
        return rec
    finally:
        with contextlib.suppress(OSError):
            os.unlink(tmp)


class TimelinePanel:
    """Slider over a history, frame steps, marker jumps, replay at 0.1x-3x, Run from here, Save.

    ``take()`` returns the history to scrub (a fresh snapshot; None if nothing is recorded);
    ``on_run_from_here(history, index)`` and ``on_save(history)`` run on viser's threads.
    """

    def __init__(
        self,
        server: viser.ViserServer,
        *,
        take: Callable[[], History | None],
        notify: Callable[..., None],
        wake: Callable[[], None],
        on_run_from_here: Callable[[History, int], None] | None = None,
        on_save: Callable[[History, Any], None] | None = None,
        on_open: Callable[[Recording, Any], None] | None = None,
    ) -> None:
        gui = server.gui
        self._take = take
        self._notify = notify
        self._wake = wake
        self._lock = threading.Lock()
        self.history: History | None = None
        self.index: int | None = None  # None: not scrubbing (the live session is shown)
        self.playing = False
        self._play_anchor = (0.0, 0.0)  # (wall, recorded time) when replay started
        self._dirty = False
        self._next_widgets = 0.0
        self.status = gui.add_markdown("_pause the run, then move the slider to look back_")
        self.slider = gui.add_slider("Frame", min=0, max=1, step=1, initial_value=0)
        self.strip = gui.add_markdown("")  # the markers at their places along the slider
        self._next_strip = 0.0
        self.steps = gui.add_button_group("Step", options=["◀ frame", "frame ▶"])
        self.outcome_btn = gui.add_button("Jump to outcome")
        self.param_btns = gui.add_button_group("Param change", options=["Prev param change", "Next param change"])
        self.frustration_btn = gui.add_button("Next frustration")
        self.speed = gui.add_dropdown("Replay speed", options=list(REPLAY_SPEEDS), initial_value="1x")
        self.play_btn = gui.add_button("Play replay")
        self.run_btn = gui.add_button("Run from here", visible=on_run_from_here is not None)
        self.save_btn = gui.add_button("Save recording", visible=on_save is not None)
        self.open_btn = gui.add_upload_button("Open recording", mime_type="*/*", visible=on_open is not None,
                                              hint="load a saved .mcap recording into this view")
        self.markers_md = gui.add_markdown("")

        @self.slider.on_update
        def _(event: viser.GuiEvent) -> None:
            if event.client is None:
                return  # our own write
            self._go(lambda h, i: int(self.slider.value))

        @self.steps.on_click
        def _(event: viser.GuiEvent) -> None:
            d = -1 if str(event.target.value).startswith("◀") else 1
            self._go(lambda h, i: i + d)

        @self.outcome_btn.on_click
        def _(event: viser.GuiEvent) -> None:
            def to(h: History, i: int) -> int | None:
                m = h.outcome_marker()
                if m is None:
                    self._notify("No outcome", "this run has not ended in the recording", client=event.client)
                return None if m is None else m.index
            self._go(to)

        @self.param_btns.on_click
        def _(event: viser.GuiEvent) -> None:
            nxt = str(event.target.value).startswith("Next")
            self._go(lambda h, i: self._marker(h, i, MarkerKind.PARAM_CHANGE, nxt, event.client))

        @self.frustration_btn.on_click
        def _(event: viser.GuiEvent) -> None:
            self._go(lambda h, i: self._marker(h, i, MarkerKind.FRUSTRATED, True, event.client))

        @self.play_btn.on_click
        def _(event: viser.GuiEvent) -> None:
            self.toggle_play()

        if on_run_from_here is not None:
            @self.run_btn.on_click
            def _(event: viser.GuiEvent) -> None:
                with self._lock:
                    h, i = self.history, self.index
                if h is None or i is None:
                    self._notify("Run from here", "move the timeline to a frame first", client=event.client)
                    return
                on_run_from_here(h, i)

        if on_save is not None:
            @self.save_btn.on_click
            def _(event: viser.GuiEvent) -> None:
                with self._lock:
                    h = self.history
                h = h if h is not None else self._take()
                if h is None or not len(h):
                    self._notify("Nothing recorded", "run the play first", client=event.client)
                    return
                on_save(h, event.client)

        if on_open is not None:
            @self.open_btn.on_upload
            def _(event: viser.GuiEvent) -> None:
                f = self.open_btn.value
                self.open_upload(f.name, f.content, on_open, event.client)

    def open_upload(self, name: str, content: bytes, on_open: Callable[[Recording, Any], None],
                    client: Any = None) -> Recording | None:
        """Load an uploaded file as a recording and hand it on; a bad file is a notification only."""
        try:
            rec = load_upload(name, content)
        except RecordingError as exc:
            self._notify("Cannot open the recording", str(exc), kind="error", client=client)
            return None
        on_open(rec, client)
        return rec

    # ----- state changes (viser threads) ----------------------------------------------------

    def _fresh(self) -> None:
        """Take a new snapshot (the run went on since the last one). Under the lock."""
        self.history = self._take()

    def _marker(self, h: History, i: int, kind: MarkerKind, nxt: bool, client: Any) -> int | None:
        m = h.next_marker(i, kind) if nxt else h.previous_marker(i, kind)
        if m is None:
            what = "param change" if kind is MarkerKind.PARAM_CHANGE else "frustration"
            self._notify(f"No {'next' if nxt else 'previous'} {what}", "none in the recording", client=client)
            return None
        return m.index

    def _go(self, where: Callable[[History, int], int | None]) -> None:
        with self._lock:
            if self.index is None or self.history is None:
                self._fresh()
            h = self.history
            if h is None or not len(h):
                return
            current = self.index if self.index is not None else len(h) - 1
            target = where(h, current)
            if target is None:
                return
            self.index = max(0, min(int(target), len(h) - 1))
            self.playing = False
            self._dirty = True
        self._wake()

    def toggle_play(self) -> None:
        """Play the history from the cursor at the replay speed (from the start at the end); or stop."""
        with self._lock:
            if self.playing:
                self.playing = False
            else:
                if self.history is None or self.index is None:
                    self._fresh()
                h = self.history
                if h is None or not len(h):
                    return
                if self.index is None or self.index >= len(h) - 1:
                    self.index = 0
                self.playing = True
                self._play_anchor = (time.perf_counter(), h.time_s(self.index))
            self._dirty = True
        self._wake()

    def leave(self) -> None:
        """Back to live: forget the snapshot (a new one is taken on the next scrub)."""
        with self._lock:
            self.index = None
            self.history = None
            self.playing = False
            self._dirty = True

    def show(self, history: History, index: int = 0) -> None:
        """Scrub ``history`` (replay server)."""
        with self._lock:
            self.history = history
            self.index = max(0, min(index, len(history) - 1))
            self._dirty = True

    # ----- the owner's loop -----------------------------------------------------------------

    def follow(self, n: int, time_s: float) -> None:
        """Not scrubbing: the slider sits at the live end of ``n`` recorded frames (call at ~10 Hz)."""
        if self.index is not None or n <= 0:
            return
        if self.strip.content:
            self.strip.content = ""  # the markers strip is for a scrubbed history
        top = max(n - 1, 1)
        if self.slider.max != top:
            self.slider.max = top
        self.slider.value = n - 1
        text = f"**live** · t = {time_s:.2f} s · {n} frames kept: pause, then move the slider to look back"
        if self.status.content != text:
            self.status.content = text

    @property
    def scrubbing(self) -> bool:
        return self.index is not None

    def cursor(self) -> tuple[History | None, int | None]:
        """(the history scrubbed, the index under the cursor), read together; (None, None) when live."""
        with self._lock:
            return self.history, self.index

    def tick(self) -> tuple[FrameRecord | None, bool]:
        """(the frame under the cursor or None, whether it changed since the last tick)."""
        with self._lock:
            h, i = self.history, self.index
            if h is None or i is None:
                changed, self._dirty = self._dirty, False
                return None, changed
            if self.playing:
                factor = float(self.speed.value.rstrip("x"))
                wall0, t0 = self._play_anchor
                t = t0 + (time.perf_counter() - wall0) * factor
                j = h.index_of_time(t)
                if j >= len(h) - 1:
                    j = len(h) - 1
                    self.playing = False
                if j != i:
                    self.index, i = j, j
                    self._dirty = True
            changed, self._dirty = self._dirty, False
        if changed or time.perf_counter() >= self._next_widgets:
            self._update_widgets(h, i)
        return h.frame(i), changed

    def _update_widgets(self, h: History, i: int) -> None:
        now = time.perf_counter()
        if now < self._next_widgets:
            return
        self._next_widgets = now + _WIDGET_PERIOD_S
        n = len(h)
        if self.slider.max != max(n - 1, 1):
            self.slider.max = max(n - 1, 1)
        self.slider.value = i
        t = h.time_s(i)
        state = "playing" if self.playing else "scrubbing"
        self.status.content = (f"**{state}** · frame {h.frame_number(i)} · t = {t:.2f} s "
                               f"of {h.start_time_s:.2f}–{h.end_time_s:.2f} s · {n} frames kept")
        self.play_btn.label = "Stop replay" if self.playing else "Play replay"
        marks = h.markers([MarkerKind.OUTCOME, MarkerKind.PARAM_CHANGE, MarkerKind.FRUSTRATED,
                           MarkerKind.SKILL_ERROR, MarkerKind.CODE_RELOAD])
        if now >= self._next_strip:
            self._next_strip = now + _STRIP_PERIOD_S
            strip = marker_strip(h, marks)
            if self.strip.content != strip:
                self.strip.content = strip
        if marks:
            lines = [f"- `{m.time_s:6.2f} s` {m.kind.value}: {_fmt(m.label)}" for m in marks[-8:]]
            text = "**Markers**\n\n" + "\n".join(lines)
        else:
            text = ""
        if self.markers_md.content != text:
            self.markers_md.content = text
