"""The Timeline tab: scrub, step and replay a recorded history (live, paused; or a saved file).

The panel only keeps the history snapshot and the index under the cursor; whoever owns it (the
live loop, or the replay server's loop) calls :meth:`TimelinePanel.tick` 10-75 times a second
and draws the frame it returns (a :class:`~workbench.recording.Frame`, drawn by the scene
and the panels as they draw the live frame). Widget writes happen at most at the panel period (~10 Hz).
"""

from __future__ import annotations

import contextlib
import html
import os
import tempfile
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import viser

from workbench.recording import Frame, History, MarkerKind, Recording, RecordingError, load_recording
from workbench.ui.panels import _fmt

__all__ = ["TimelinePanel", "REPLAY_SPEEDS"]

REPLAY_SPEEDS = ("0.1x", "0.25x", "0.5x", "1x", "2x", "3x")
_WIDGET_PERIOD_S = 0.1
_STRIP_PERIOD_S = 0.5
# The markers' colours on the strip under the slider, and their legend's words.
MARKER_COLORS = {
    MarkerKind.OUTCOME: ("#2e7d32", "outcome"),
    MarkerKind.PARAM_CHANGE: ("#ef6c00", "param change"),
    MarkerKind.FRUSTRATED: ("#8e24aa", "frustrated"),
    MarkerKind.SKILL_ERROR: ("#d32f2f", "skill error"),
    MarkerKind.KICK: ("#1565c0", "kick"),
    MarkerKind.CODE_RELOAD: ("#00838f", "code reload"),
}
# The slider's track in viser's panel: after its label column (7.25em), before its number box
# (3rem and a gap); the strip is laid out the same way so that a mark sits under its frame.
_TRACK_LEFT = "calc(7.25em + 0.625rem)"
_TRACK_RIGHT = "calc(3rem + 1.25rem)"


def marker_strip(h: History, marks: list[Any], cursor: int | None = None) -> str:
    """An HTML strip under the slider's track: a coloured tick at each marker's frame (its label as
    the tooltip), a black line at the cursor, and the legend of the kinds present."""
    n = len(h)
    if n < 2:
        return ""
    ticks = []
    kinds = []
    for m in marks:
        color = MARKER_COLORS.get(m.kind)
        if color is None:
            continue
        if m.kind not in kinds:
            kinds.append(m.kind)
        x = 100.0 * max(0, min(n - 1, m.index)) / (n - 1)
        title = html.escape(f"frame {h.frame_number(max(0, min(n - 1, m.index)))}: {m.label}")
        ticks.append(f'<div title="{title}" data-kind="{m.kind.value}" style="position:absolute;left:{x:.2f}%;'
                     f'top:0;width:3px;margin-left:-1px;height:12px;background:{color[0]}"></div>')
    if cursor is not None:
        x = 100.0 * max(0, min(n - 1, cursor)) / (n - 1)
        ticks.append(f'<div style="position:absolute;left:{x:.2f}%;top:-2px;width:1px;height:16px;'
                     'background:#000"></div>')
    legend = " ".join(
        f'<span style="white-space:nowrap"><span style="display:inline-block;width:9px;height:9px;'
        f'background:{MARKER_COLORS[k][0]}"></span> {MARKER_COLORS[k][1]}</span>' for k in kinds)
    return (f'<div class="workbench-marker-strip" style="padding:0 {_TRACK_RIGHT} 0 {_TRACK_LEFT};'
            'margin:-0.3em 0 0.5em 0">'
            '<div style="position:relative;height:12px;background:#eceff1;border-radius:2px">'
            f'{"".join(ticks)}</div><div style="margin-top:3px;color:#555;font-size:0.75em">'
            f'{legend or "no markers yet"}</div></div>')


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
        # The slider reads the frame number the status lines say (not an index into the history).
        self.slider = gui.add_slider("Frame", min=0, max=1, step=1, initial_value=0,
                                     hint="the frame shown: the same number as the status line's")
        self.strip = gui.add_html("")  # the markers at their places along the slider's track
        self._next_strip = 0.0
        self._strip_cursor: int | None = None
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
            self._go(lambda h, i: self._index_of(h, int(self.slider.value)))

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

    @staticmethod
    def _index_of(h: History, frame_number: int) -> int:
        """The index of the frame numbered ``frame_number`` in ``h`` (clamped to what it keeps)."""
        if not len(h):
            return 0
        first = h.frame_number(0)
        i = h.index_of_frame_number(frame_number)
        return i if i is not None else (0 if frame_number < first else len(h) - 1)

    def _set_range(self, first: int, last: int, value: int) -> None:
        """The slider over frame numbers ``first``..``last`` (at least two apart), at ``value``."""
        last = max(last, first + 1)
        if first > self.slider.max:  # never min > max on the way
            self.slider.max = last
        if self.slider.min != first:
            self.slider.min = first
        if self.slider.max != last:
            self.slider.max = last
        if self.slider.value != value:
            self.slider.value = value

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

    def follow(self, n: int, time_s: float, frame_number: int | None = None) -> None:
        """Not scrubbing: the slider sits at the live end of ``n`` recorded frames, the newest numbered
        ``frame_number`` (the session's; default ``n``), as the status line says (call at ~10 Hz)."""
        if self.index is not None or n <= 0:
            return
        if self.strip.content:
            self.strip.content = ""  # the markers strip is for a scrubbed history
        last = n if frame_number is None else frame_number
        self._set_range(last - n + 1, last, last)
        text = (f"**live** · frame {last} · t = {time_s:.2f} s · {n} frames kept: pause, then move the slider "
                "to look back")
        if self.status.content != text:
            self.status.content = text

    @property
    def scrubbing(self) -> bool:
        return self.index is not None

    def cursor(self) -> tuple[History | None, int | None]:
        """(the history scrubbed, the index under the cursor), read together; (None, None) when live."""
        with self._lock:
            return self.history, self.index

    def tick(self) -> tuple[Frame | None, bool]:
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
        self._set_range(h.frame_number(0), h.frame_number(n - 1), h.frame_number(i))
        t = h.time_s(i)
        state = "playing" if self.playing else "scrubbing"
        self.status.content = (f"**{state}** · frame {h.frame_number(i)} · t = {t:.2f} s "
                               f"of {h.start_time_s:.2f}–{h.end_time_s:.2f} s · {n} frames kept")
        self.play_btn.label = "Stop replay" if self.playing else "Play replay"
        marks = h.markers(list(MARKER_COLORS))
        if now >= self._next_strip or self._strip_cursor != i:
            self._next_strip = now + _STRIP_PERIOD_S
            self._strip_cursor = i
            strip = marker_strip(h, marks, cursor=i)
            if self.strip.content != strip:
                self.strip.content = strip
        if marks:
            lines = [f"- frame {h.frame_number(max(0, min(n - 1, m.index)))} · `{m.time_s:6.2f} s` "
                     f"{m.kind.value}: {_fmt(m.label)}" for m in marks[-8:]]
            text = "**Markers**\n\n" + "\n".join(lines)
        else:
            text = ""
        if self.markers_md.content != text:
            self.markers_md.content = text
