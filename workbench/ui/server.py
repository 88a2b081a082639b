"""``workbench serve``: one live Session in the browser, shared by every open tab.

Threads:

- the **live loop** (:meth:`Workbench._loop`) owns the Session: it steps it at the chosen speed,
  runs the changes submitted to it between frames, draws the scene (at most 60 times a
  second) and refreshes the panels (10 times a second, one of five parts a frame); what one
  pass sends goes to the browsers in one flush (``server.atomic()``); between passes it
  collects young garbage (:func:`collect_between_frames`);
- viser's callback threads turn clicks into loop commands (:meth:`Workbench.command`: one
  :mod:`workbench.ui.commands` dataclass each, run by the loop's handler for its type) or
  submitted changes (:meth:`Workbench.submit` -> ``Session.submit``): they never touch the
  Session themselves;
- the watcher thread reports changed files; a params change becomes a submitted reload, so it
  is in use from the next frame; a skill file is loaded on the watcher's thread and its new
  class swapped in by a submitted change (:mod:`workbench.runtime.code_reload`);
- the params panel's worker thread saves browser edits, in order.
"""

from __future__ import annotations

import contextlib
import errno
import gc
import math
import queue
import signal
import socket
import sys
import threading
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import viser

from workbench.config.params import ParamsError
from workbench.config.watcher import FileChange, Watcher
from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.recording import Frame, History, Recorder, Recording, RecordingError, live_frame, run_from_here
from workbench.runtime.code_reload import CodeChange, CodeReloader, apply_code_change
from workbench.runtime.runner import External, Session
from workbench.runtime.skill import Event, EventKind
from workbench.runtime.vision import VisionPreset
from workbench.ui.access import Access, AccessError, start_viser
from workbench.ui.commands import (
    Command,
    NewSeed,
    Pause,
    PlaysChanged,
    Reset,
    RunFromHere,
    SelectPlay,
    SetSpeed,
    SetVision,
    Start,
    Step,
)
from workbench.ui.panels import ControlsPanel, ParamsPanel, PlotPanel, StatePanel, problem_line
from workbench.ui.save_play import SavePlayPanel
from workbench.ui.scene import FieldScene
from workbench.ui.timeline import TimelinePanel
from workbench.ui.tune_panel import TunePanel
from workbench.workspace import Workspace

__all__ = [
    "ReplayServer",
    "Workbench",
    "collect_between_frames",
    "freeze_startup_objects",
    "listen_problem",
    "port_is_free",
    "serve",
    "serve_replay",
]

_SCENE_PERIOD_S = 1 / 75  # under 1/60: a frame arriving a little early is still drawn
_PANEL_PERIOD_S = 1 / 10
_MAX_LAG_S = 0.25  # behind real time by more than this: drop the backlog instead of racing
_FAST_SLICE_S = 0.03  # "as fast as possible": step this long between draws
_LOOP_ERRORS_BEFORE_PAUSE = 50  # failed passes in a row (a second or more) before the run is paused
_PANEL_PARTS = range(3)  # see Workbench._refresh_panels: 3 parts, in the 6 frames of a refresh


@dataclass(slots=True)
class _LoopState:
    """The live loop's clocks between iterations."""

    fps_t0: float
    next_scene: float = 0.0
    next_panel: float = 0.0
    panel_part: int = len(_PANEL_PARTS)  # the next part of the panel refresh to do (see _refresh_panels)
    shown: int = 0  # scene draws since fps_t0
    frames_t0: int = 0  # the frame number at fps_t0


def listen_problem(host: str, port: int) -> str | None:
    """Why the server could not listen on (host, port), in words for the user; None if it can.
    (viser would silently take the next port if this one is taken.) Port 0 checks the host alone."""
    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)
    except (socket.gaierror, UnicodeError):
        return f"--host {host[:60]!r} is not an address or a name this machine can resolve"
    for family, kind, proto, _, addr in infos:
        with socket.socket(family, kind, proto) as sock:
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as the server will
            try:
                sock.bind(addr)
            except OSError as exc:
                if exc.errno == errno.EADDRINUSE:
                    return "the port is in use (choose another with --port)"
                return f"cannot listen there ({exc.strerror}): --host {host} is not an address of this machine"
    return None


def port_is_free(host: str, port: int) -> bool:
    """Can we listen on (host, port)?"""
    return listen_problem(host, port) is None


class Workbench:
    """The browser workbench: the viser server, the live loop, the panels and the watcher."""

    def __init__(
        self,
        ws: Workspace,
        *,
        host: str = "127.0.0.1",
        port: int = 8080,
        token: str | None = None,
        play: str,
        seed: int = 0,
        vision: VisionPreset = VisionPreset.PERFECT,
        external: External | None = None,
    ) -> None:
        """``token``: required on every connection when given (see :mod:`workbench.ui.access`);
        ``external``: every Session's SSL link (:mod:`workbench.ssl.link`), shown in the status."""
        self.ws = ws
        self.external = external
        self.catalog = ws.skills()
        self.play_name = play
        self.seed = seed
        self.vision = vision
        self.session: Session | None = None
        self.running = False
        self.speed = 1.0
        self._commands: queue.SimpleQueue[Command] = queue.SimpleQueue()
        # The live loop's handler for each command type (see _run_commands).
        self._handlers: dict[type, Callable[[Any], None]] = {
            Start: self._start, Pause: self._pause, Step: self._step, Reset: self._reset, NewSeed: self._new_seed,
            SelectPlay: self._select_play, SetVision: self._set_vision, SetSpeed: self._set_speed,
            PlaysChanged: self._plays_changed, RunFromHere: self._install_run_from_here,
        }
        self._wake = threading.Event()
        self._stop = threading.Event()
        self._dirty = True
        self._anchor_wall = time.perf_counter()
        self._anchor_frame = 0
        self._recent_events: dict[str, float] = {}
        # Measured, shown in the status line.
        self.step_ms = 0.0
        self._frame: Frame | None = None  # the live frame, once built this pass (see _live)
        self._frame_of: Session | None = None
        self._scene_of: Session | Recording | None = None  # whose robots and validations the scene has
        self._changed_at: tuple[Session, int] | None = None  # the session and frame last changed between frames
        self.draw_ms = 0.0
        self.shown_fps = 0.0
        self.frames_per_s = 0.0
        self.recorder = Recorder(max_duration_s=120)  # the live run is always recorded

        self.access = Access(host, token)
        self.server = start_viser(self.access, port=port, label="Skill Workbench")
        self.host, self.port = host, self.server.get_port()
        gui = self.server.gui
        gui.configure_theme(control_width="large", show_share_button=False, show_logo=False)
        self.scene = FieldScene(self.server, ws.system(), self)
        tabs = gui.add_tab_group()
        with tabs.add_tab("Run", viser.Icon.PLAYER_PLAY):
            self.controls = ControlsPanel(self.server, self, ws.play_names(), play, seed, vision.value)
            self.scene.add_view_controls(gui)  # the camera presets and the legend
            with gui.add_folder("Field", expand_by_default=False):
                self._add_field_controls()
        with tabs.add_tab("Skills", viser.Icon.LIST_DETAILS):
            self.state = StatePanel(self.server)
        with tabs.add_tab("Plot", viser.Icon.CHART_LINE):
            self.plot = PlotPanel(self.server)
        with tabs.add_tab("Params", viser.Icon.ADJUSTMENTS):
            self.params = ParamsPanel(self.server, self, self.catalog, ws.params_dir,
                                      on_edit=self._note_edit)
        with tabs.add_tab("Tune", viser.Icon.ADJUSTMENTS_ALT):
            self.tune = TunePanel(self.server, ws, play=lambda: self.play_name, vision=lambda: self.vision,
                                  notify=self._notify_any)
        with tabs.add_tab("Timeline", viser.Icon.CLOCK):
            self.timeline = TimelinePanel(self.server, take=self._take, notify=self._notify_any, wake=self._wake.set,
                                          on_run_from_here=self._run_from_here, on_save=self._save_recording,
                                          on_open=self._open_recording)
            SavePlayPanel(self.server, ws, cursor=self.timeline.cursor, take=self._take,  # kept by its callbacks
                          notify=self._notify_any, catalog=self.catalog,
                          live_frame_number=lambda: self.session.frame_number if self.session else None)
        self._opened: Recording | None = None  # a file opened in the Timeline tab
        self._rebuild(play, seed)
        self.code = CodeReloader(ws)
        self._show_code_problems([])
        self.watcher = Watcher({"params": ws.params_dir, "plays": ws.plays_dir, "skills": ws.skills_dir},
                               self._on_file_change, suffixes={"skills": ".py"})
        self._thread = threading.Thread(target=self._loop, name="workbench-live-loop", daemon=True)
        self._started = False
        self._loop_errors = 0  # failed passes in a row
        self._loop_errors_seen: set[str] = set()

    @property
    def url(self) -> str:
        """The page's address, with the token when one is required."""
        return self.access.url(self.port)

    def start(self) -> Workbench:
        self.watcher.start()
        self._thread.start()
        self._started = True
        return self

    def stop(self) -> None:
        _stop_loop(self)
        self.watcher.stop()
        self.tune.stop()
        self.params.stop()
        self.server.stop()

    # ----- what the panels and the scene call (any thread) ---------------------------------

    def command(self, command: Command, /) -> None:
        """Queue ``command`` for the live loop (run between frames, in the order sent)."""
        if type(command) not in self._handlers:
            raise TypeError(f"not a workbench command: {command!r}")
        self._commands.put(command)
        self._wake.set()

    def submit(self, change: Callable[[Session], None]) -> None:
        session = self.session
        if session is None:
            return

        def run() -> None:
            self._changed_at = (session, session.frame_number)  # its recorded frame is not the world now
            try:
                change(session)
            except Exception as exc:
                traceback.print_exc()
                self.notify("A change failed", f"{type(exc).__name__}: {exc}", kind="error")
            self._dirty = True

        session.submit(run)
        self._wake.set()

    def notify(self, title: str, body: str, *, kind: str = "info", client: Any = None) -> None:
        color = {"error": "red", "ok": "green"}.get(kind, "blue")
        auto = 15.0 if kind == "error" else 4.0
        clients = [client] if client is not None else list(self.server.get_clients().values())
        for c in clients:
            with contextlib.suppress(Exception):  # a tab closing under us
                c.add_notification(title, body, auto_close_seconds=auto, color=color)

    def _notify_any(self, *args: Any, **kwargs: Any) -> None:
        self.notify(*args, **kwargs)  # late-bound: whatever ``notify`` is now (tests replace it)

    def move_ball(self, x: float, y: float, vx: float = 0.0, vy: float = 0.0) -> None:
        self.submit(lambda s: s.move_ball(x, y, vx, vy))

    def move_robot(self, team: Team, robot_id: int, x: float, y: float, heading: float) -> None:
        self.submit(lambda s: s.move_robot((team, robot_id), x, y, heading))

    # ----- building ------------------------------------------------------------------------

    def _add_field_controls(self) -> None:
        gui = self.server.gui
        gui.add_markdown(
            "Drag the ball to move it; **shift-drag** it to shoot (the drag's direction and length). "
            "Drag a robot to move it; **shift-drag** it to turn it."
        )
        click = gui.add_dropdown("Click on field", options=["does nothing", "places the ball", "shoots the ball there"],
                                 initial_value="does nothing")
        shot = gui.add_slider("Shot speed (m/s)", min=0.5, max=6.5, step=0.1, initial_value=3.0)

        def on_click(x: float, y: float) -> None:
            if click.value == "places the ball":
                self.move_ball(x, y)
            elif click.value == "shoots the ball there":
                bx, by = self.scene._ball_xy
                d = math.hypot(x - bx, y - by)
                if d > 1e-3:
                    v = shot.value
                    self.move_ball(bx, by, (x - bx) / d * v, (y - by) / d * v)

        self.scene.on_field_click(on_click)
        opts = self.scene.options
        for attr, label in (
            ("points", "Debug points"),
            ("lines", "Debug lines"),
            ("circles", "Debug circles"),
            ("texts", "Debug text"),
            ("destinations", "Destinations and paths"),
            ("trajectory", "Ball trajectory"),
            ("validations", "Validations"),
            ("labels", "Robot ids"),
            ("planned_paths", "Planned paths"),
        ):
            box = gui.add_checkbox(label, initial_value=getattr(opts, attr))

            def toggle(event: viser.GuiEvent, attr: str = attr) -> None:
                setattr(opts, attr, bool(event.target.value))
                self._dirty = True
                self._wake.set()

            box.on_update(toggle)

    def _rebuild(self, play_name: str, seed: int) -> bool:
        """A new Session for the play (read anew from its file); False (and why) if it cannot start."""
        try:
            play = load_play(self.ws.play_file(play_name), skill_names=set(self.catalog.classes))
            session = Session(self.ws, play, seed=seed, vision=self.vision, catalog=self.catalog,
                              external=self.external)
        except ParamsError as exc:
            body = "\n".join(problem_line(p) for p in exc.problems)
            self.notify(f"Cannot start {play_name}", body, kind="error")
            self.params.mark_errors(exc.problems)
            self.controls.update_status(f"**cannot start {play_name}**:\n\n" + body.replace("\n", "\n\n"))
            return False
        except FileNotFoundError:
            self.notify(f"Cannot start {play_name}", f"plays/{play_name}.yaml is gone", kind="error")
            return False
        self._install(session)
        return True

    def _install(self, session: Session) -> None:
        """Show and record ``session`` from now on."""
        session.add_listener(self._on_event)
        self.recorder.attach(session)
        self.timeline.leave()
        self.session = session
        self.play_name = session.play.name
        self.seed = session.seed
        frame = self._live(session)
        self._attach_scene(session, frame)
        self.params.attach(session)
        self.plot.attach(frame)
        self.tune.show_play(session.play.name)
        self.controls.show_outcome(frame, session.play.validations)
        self.controls.show_tally(session.play.name)
        self.controls.update_validations(session.play.validations, frame)
        self._anchor()
        self._dirty = True

    # ----- the timeline (viser threads) -----------------------------------------------------

    def _take(self) -> History | None:
        try:
            return self.recorder.take()
        except IndexError:
            return None

    def _open_recording(self, recording: Recording, client: Any = None) -> None:
        """Open recording (the upload button): scrub that file in the Timeline tab (the run pauses)."""
        meta = recording.meta
        s = self.session
        if s is None or meta is None:
            self.notify("Cannot open the recording", "no session to show it in", kind="error", client=client)
            return
        if (meta.division or s.system.division) != s.system.division:
            self.notify("Cannot open the recording", f"it is of division {meta.division}, this field of "
                        f"{s.system.division}: open it with `workbench replay`", kind="error", client=client)
            return
        self._opened = recording
        self.timeline.show(recording, 0)
        self._wake.set()
        self.notify("Recording opened", f"{meta.play} · {len(recording)} frames: Start, Step or Reset goes back "
                    "to the live run", client=client)

    def _note_edit(self, file: str, key: str, old: Any, new: Any) -> None:
        """A browser edit, for the recording: while paused it is stamped at the frame shown (where it was made)."""
        self.recorder.note_param_change(file, key, old, new, paused=not self.running)

    def _run_from_here(self, history: History, index: int) -> None:
        self.command(RunFromHere(history, index))

    def _save_recording(self, history: History, client: Any) -> None:
        meta = history.meta
        stamp = time.strftime("%Y%m%d-%H%M%S")
        name = f"{meta.play}-seed{meta.seed}-{stamp}.mcap" if meta is not None else f"recording-{stamp}.mcap"
        path = Path(self.ws.root) / "recordings" / name
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            saved = history.save(path)
        except (OSError, RecordingError) as exc:
            self.notify("Cannot save the recording", str(exc), kind="error", client=client)
            return
        self.notify("Recording saved", str(saved), kind="ok", client=client)

    def _anchor(self) -> None:
        self._anchor_wall = time.perf_counter()
        self._anchor_frame = self.session.frame_number if self.session is not None else 0

    # ----- the live loop -------------------------------------------------------------------

    def _loop(self) -> None:
        state = _LoopState(fps_t0=time.perf_counter())
        while not self._stop.is_set():
            self._wake.clear()
            # Everything an iteration sends goes to the browsers in one flush, after the frame:
            # a message sent on its own wakes viser's thread at once, which then holds the GIL
            # while the frame waits. Not at full speed: viser sends nothing while a block is
            # open, and that loop hardly ever sleeps.
            fast = math.isinf(self.speed)
            try:
                with contextlib.nullcontext() if fast else self.server.atomic():
                    wait_s = self._iterate(state)
                self._loop_errors = 0
            except Exception as exc:  # the loop never dies of one bad pass (viser's threads included)
                wait_s = self._loop_failed(exc)
            collect_between_frames()
            self._wake.wait(wait_s)

    def _loop_failed(self, exc: Exception) -> float:
        """A pass of the live loop raised: say so once per kind of error, keep going; after many
        failures in a row, pause the run (the page says why). The sleep before the next pass."""
        self._loop_errors += 1
        what = f"{type(exc).__name__}: {exc}"[:300]
        if what not in self._loop_errors_seen:
            self._loop_errors_seen.add(what)
            traceback.print_exc()
            self.notify("Live loop error", f"{what} (the loop goes on; please report it)", kind="error")
        if self._loop_errors == _LOOP_ERRORS_BEFORE_PAUSE and self.running:
            self.running = False
            self.notify("Run paused", f"the live loop failed {self._loop_errors} times in a row: {what}",
                        kind="error")
        return _PANEL_PERIOD_S

    def ensure_loop(self) -> bool:
        """Start the live loop again if its thread died (the watchdog the serve loop calls); True if it did."""
        if self._stop.is_set() or self._thread.is_alive() or not self._started:
            return False
        self._thread = threading.Thread(target=self._loop, name="workbench-live-loop", daemon=True)
        self._thread.start()
        self.notify("Live loop restarted", "its thread had stopped; the run goes on from where it was", kind="error")
        return True

    def _iterate(self, st: _LoopState) -> float:
        """One pass of the live loop: commands, frames due, the scene, a panel part; the sleep after."""
        try:
            self._run_commands()
        except Exception as exc:
            traceback.print_exc()
            self.notify("Command failed", f"{type(exc).__name__}: {exc}", kind="error")
        s = self.session
        if s is not None and self._show_timeline(s):
            return _SCENE_PERIOD_S if self.timeline.playing else _PANEL_PERIOD_S
        now = time.perf_counter()
        frames = 0
        if s is not None:
            t0 = time.perf_counter()
            if self.running and s.outcome is None:
                frames = self._advance(s, now)
            else:
                s.apply_pending()
            if frames:
                self.step_ms = 0.9 * self.step_ms + 0.1 * (time.perf_counter() - t0) * 1000 / frames
            self._frame = None  # stepped, or changed between frames: the live frame is built anew
            if self.running and s.outcome is not None:
                self._ended(s)
        now = time.perf_counter()
        if s is not None and (frames or self._dirty) and now >= st.next_scene:
            self._dirty = False
            t0 = time.perf_counter()
            frame = self._live(s)
            self._attach_scene(s, frame)
            with self.server.atomic():
                self.scene.update(frame)
            self.scene.follow()  # the tabs whose camera follows the ball
            self.draw_ms = 0.9 * self.draw_ms + 0.1 * (time.perf_counter() - t0) * 1000
            st.next_scene = now + _SCENE_PERIOD_S
            st.shown += 1
        if now >= st.next_panel:
            if st.panel_part < len(_PANEL_PARTS):  # fewer frames than parts in a period (slow speeds): finish now
                self._refresh_panels(s, range(st.panel_part, len(_PANEL_PARTS)))
            elapsed = now - st.fps_t0
            if elapsed >= 1.0:
                self.shown_fps = st.shown / elapsed
                frame_now = s.frame_number if s is not None else 0
                self.frames_per_s = max(frame_now - st.frames_t0, 0) / elapsed
                st.shown, st.fps_t0, st.frames_t0 = 0, now, frame_now
            st.panel_part = 0
            st.next_panel = now + _PANEL_PERIOD_S
        if st.panel_part < len(_PANEL_PARTS):
            if s is not None and self.running and s.outcome is None:  # one part a frame
                if frames:
                    self._refresh_panels(s, range(st.panel_part, st.panel_part + 1))
                    st.panel_part += 1
            else:  # paused or ended: the rest now
                self._refresh_panels(s, range(st.panel_part, len(_PANEL_PARTS)))
                st.panel_part = len(_PANEL_PARTS)
        return self._sleep_s(s, st.next_scene, st.next_panel)

    def _show_timeline(self, s: Session) -> bool:
        """Scrubbing: draw the frame under the cursor instead of the live world (True)."""
        if not self.timeline.scrubbing:
            self.state.show_live_events()
            return False
        self.running = False  # scrubbing pauses the run
        s.apply_pending()
        frame, changed = self.timeline.tick()
        if frame is None:  # left the timeline in the meantime
            self._dirty = True
            return False
        h, i = self.timeline.cursor()
        if h is not None and i is not None:
            self.plot.show(h, i)  # the recorded values before the frame under the cursor
        if changed:
            opened = self._opened
            self._attach_scene(opened if opened is not None and h is opened and opened.meta is not None else s, frame)
            with self.server.atomic():
                self.scene.update(frame)
            self.state.update(frame)
            shown = opened if opened is not None and h is opened and opened.meta is not None else None
            validations = shown.meta.validations if shown is not None else s.play.validations  # type: ignore[union-attr]
            if h is not None and i is not None:  # every panel shows the scrubbed frame, nothing later
                self.state.show_recorded_events(h, i)
            self.controls.update_validations(validations, frame)
            self.controls.show_outcome(frame, validations)
            self.controls.update_status(
                f"**timeline** · recorded t = {frame.time_s:.2f} s · frame {frame.frame_number} · live run paused at "
                f"t = {s.time_s:.2f} s (Start, Step or Reset goes back to it)")
            self._dirty = True  # the live world is drawn again on leaving
        return True

    def _advance(self, s: Session, now: float) -> int:
        """Step as many frames as the speed asks for by now; returns how many."""
        if math.isinf(self.speed):
            end = now + _FAST_SLICE_S
            n = 0
            while s.outcome is None and time.perf_counter() < end:
                s.step()
                n += 1
            self._anchor()
            return n
        rate = 1.0 / s.frame_dt_s
        due = self._anchor_frame + int((now - self._anchor_wall) * self.speed * rate) - s.frame_number
        if due > max(_MAX_LAG_S * self.speed * rate, 2):
            self._anchor()
            due = 1
        n = 0
        while n < due and s.outcome is None:
            s.step()
            n += 1
        return n

    def _sleep_s(self, s: Session | None, next_scene: float, next_panel: float) -> float:
        now = time.perf_counter()
        wake = next_panel
        if s is not None and self.running and s.outcome is None:
            if math.isinf(self.speed):
                return 0.0
            rate = 1.0 / s.frame_dt_s
            next_frame = self._anchor_wall + (s.frame_number + 1 - self._anchor_frame) / (self.speed * rate)
            wake = min(wake, max(next_frame, next_scene if self._dirty else next_frame))
        elif self._dirty:
            wake = min(wake, next_scene)
        return min(max(wake - now, 0.0), 0.1)

    def _ended(self, s: Session) -> None:
        self.running = False
        self.controls.record(s)
        frame = self._live(s)
        self.controls.show_outcome(frame, s.play.validations)
        self.controls.update_validations(s.play.validations, frame)
        assert s.outcome is not None
        kind = "ok" if s.outcome.value == "success" else "error" if s.outcome.value == "failure" else "info"
        self.notify(f"{s.play.name}: {s.outcome.value} at {s.time_s:.2f} s", s.reason, kind=kind)
        self._dirty = True

    def _run_commands(self) -> None:
        """Run the queued commands, in the order sent, each by the handler for its type."""
        while True:
            try:
                command = self._commands.get_nowait()
            except queue.Empty:
                return
            self._handlers[type(command)](command)

    # One handler per command type (the live loop, between frames).

    def _start(self, _: Start) -> None:
        self.timeline.leave()
        s = self.session
        ended = s is None or s.outcome is not None
        if ended and not self._rebuild(self.play_name, int(self.controls.seed.value)):
            return
        self.running = True
        self._anchor()

    def _pause(self, _: Pause) -> None:
        self.running = False

    def _step(self, _: Step) -> None:
        self.timeline.leave()
        self.running = False
        s = self.session
        if s is not None and s.outcome is None:
            s.step()
            self._dirty = True
            if s.outcome is not None:
                self.running = True  # so the loop records the end like any other

    def _reset(self, _: Reset) -> None:
        self.timeline.leave()
        self.running = False
        self._rebuild(self.play_name, int(self.controls.seed.value))

    def _new_seed(self, _: NewSeed) -> None:
        self.timeline.leave()
        self.running = False
        seed = int(self.controls.seed.value) + 1
        self.controls.seed.value = seed
        self._rebuild(self.play_name, seed)

    def _select_play(self, c: SelectPlay) -> None:
        if c.name not in self.ws.play_names():  # only the offered plays, never a path
            self.notify("Cannot start the play", f"{str(c.name)[:60]!r} is not one of the plays offered",
                        kind="error", client=c.client)
            self.controls.set_plays(self.ws.play_names(), self.play_name)
            return
        self.timeline.leave()
        self.running = False
        if not self._rebuild(c.name, int(self.controls.seed.value)):
            self.controls.set_plays(self.ws.play_names(), self.play_name)

    def _set_vision(self, c: SetVision) -> None:
        self.timeline.leave()
        self.vision = c.preset
        was_running = self.running
        if self._rebuild(self.play_name, self.seed):
            self.running = was_running

    def _set_speed(self, c: SetSpeed) -> None:
        self.speed = float(c.factor)
        self._anchor()

    def _plays_changed(self, c: PlaysChanged) -> None:
        known = set(self.controls.play.options)
        self.controls.set_plays(self.ws.play_names(), self.play_name)
        if c.exists and c.name not in known:
            self.notify(f"New play: {c.name}", f"plays/{c.name}.yaml is in the Play list")
        elif c.name == self.play_name:
            what = "changed" if c.exists else "was deleted"
            self.notify(f"plays/{c.name}.yaml {what}", "Reset or Start to run the new version"
                        if c.exists else "the loaded version keeps running", kind="info")

    def _install_run_from_here(self, c: RunFromHere) -> None:
        self.running = False
        try:
            new = run_from_here(c.history, c.index, self.ws, catalog=self.catalog)
        except (RecordingError, ParamsError) as exc:
            self.notify("Cannot run from here", str(exc), kind="error")
            return
        self._install(new)
        self.notify("Run from here", f"a new run of {new.play.name} from the chosen frame: press Start")

    def _refresh_panels(self, s: Session | None, parts: range = _PANEL_PARTS) -> None:
        """Refresh the panels' ``parts``: 0 the status, validations and timeline; 1 the skill
        state; 2 the plot (from the live history). The running loop does one part a frame, so
        no frame pays for all."""
        if s is None:
            return
        for part in parts:
            if part == 0:
                self._refresh_status(s)
            elif part == 1:
                self.state.update(self._live(s))
            elif (rec := self.recorder).session is s and len(rec) and rec.frame_number(-1) == s.frame_number:
                self.plot.show(rec, len(rec) - 1)

    def _attach_scene(self, source: Session | Recording, frame: Frame) -> None:
        """Give the scene the robots and validations of what it draws (the live run, or an opened
        file), when that changes."""
        if self._scene_of is source:
            return
        self._scene_of = source
        if isinstance(source, Session):
            self.scene.attach(source.system, frame.robot_list, source.play.validations)
        else:
            assert source.meta is not None
            self.scene.attach(self.scene.system, source.frame(0).robot_list, source.meta.validations)

    def _live(self, s: Session) -> Frame:
        """The live frame, once a pass for every part that draws it: the recorder's newest frame
        when it is the session's now (read back: a quarter of what building one costs), else
        (before the first frame, after a change between frames) built by ``live_frame``."""
        frame = self._frame
        if frame is None or self._frame_of is not s:
            rec = self.recorder
            current = (rec.session is s and len(rec) and rec.frame_number(-1) == s.frame_number
                       and self._changed_at != (s, s.frame_number))
            frame = self._frame = rec.frame(-1) if current else live_frame(s)
            self._frame_of = s
        return frame

    def _refresh_status(self, s: Session) -> None:
        state = "ended" if s.outcome is not None else "running" if self.running else "paused"
        speed = "max" if math.isinf(self.speed) else f"{self.speed:g}x"
        self.controls.update_status(
            f"**{state}** · {speed} · t = {s.time_s:.2f} s · frame {s.frame_number} · seed {s.seed} · "
            f"{s.vision_preset.value} vision\n\n"
            f"<small>step {self.step_ms:.2f} ms/frame · draw {self.draw_ms:.2f} ms · "
            f"{self.frames_per_s:.0f} frames/s · shown {self.shown_fps:.0f}/s</small>"
            + (f"\n\n<small>{self.external.status_line()}</small>" if hasattr(self.external, "status_line") else "")
        )
        self.controls.update_validations(s.play.validations, self._live(s))
        if self.recorder.session is s:
            self.timeline.follow(len(self.recorder), s.time_s, s.frame_number)

    # ----- events and files ----------------------------------------------------------------

    def _on_event(self, event: Event) -> None:
        """A runtime event (on the loop thread): the events list, and errors as notifications."""
        now = time.monotonic()
        if now - self._recent_events.get(event.message, -math.inf) < 1.0:
            return  # the same message every frame (a refused run) is one line, not sixty
        self._recent_events[event.message] = now
        if len(self._recent_events) > 200:
            self._recent_events.clear()
        self.state.add_event(event)
        if event.kind is EventKind.SKILL_ERROR:
            tail = "\n".join((event.traceback or "").strip().splitlines()[-3:])
            self.notify(event.message, tail, kind="error")

    def _on_file_change(self, change: FileChange) -> None:
        """From the watcher thread: hand everything to the loop."""
        if change.kind == "skills":
            self._code_changed([change.path])
            return
        if change.kind == "params" and change.name in self.code.held:  # new code waiting for this file
            self._code_changed([self.ws.skills_dir / f"{change.name}.py"])
        if change.kind == "plays":
            self.command(PlaysChanged(change.name, change.exists))
        elif self.session is None:  # nothing runs (a file was bad at start): try again
            self.command(Reset())
        elif change.name in self.params.skills:
            self.submit(lambda s, name=change.name: self.params.on_disk_change(s, name))
        elif change.name == "system":
            self.notify("params/system.yaml changed", "the field and robot constants apply from the next Reset")

    # ----- live code (see workbench.runtime.code_reload) -----------------------------------

    def _code_changed(self, paths: list[Path]) -> None:
        """Skill files changed (the watcher thread): load them here, swap them in at the next frame."""
        change = self.code.prepare(paths)
        if change.empty:
            return
        if self.session is None:  # nothing runs (it could not start): the next start uses the new code
            self.catalog = change.catalog
            self.command(Reset())
            return
        self.submit(lambda s: self._apply_code(s, change))

    def _apply_code(self, s: Session, change: CodeChange) -> None:
        """On the loop thread, between frames: the new code in the session, the panels and the page."""
        problems = apply_code_change(s, change)
        self.catalog = s.catalog
        changed = {n: c for n, c in change.loaded.items() if s.catalog.classes.get(n) is c}
        gone = [n for n in change.removed if n not in s.catalog.classes]
        if changed or gone:
            self.params.update_skills(s, changed, gone)
        self._show_code_problems(problems)
        if changed or gone:
            files = ", ".join(f"skills/{n}.py" for n in [*changed, *gone])
            what = []
            if changed:
                what.append("in use from this frame on every robot; their state starts fresh, params kept")
            if change.added:
                what.append("new in the Params tab: " + ", ".join(change.added))
            if gone:
                what.append("removed: " + ", ".join(gone))
            self.notify(f"Reloaded {files}", "; ".join(what), kind="ok")
        if problems:
            by_file: dict[str, list[Any]] = {}
            for p in problems:
                by_file.setdefault(p.file, []).append(p)
            for file, ps in by_file.items():
                lines = [problem_line(p).splitlines() for p in ps]
                body = "\n".join(ls[0] + (f" {ls[-1].strip()}" if len(ls) > 1 else "") for ls in lines)
                self.notify(f"{Path(file).name}: the new code did not load",
                            body + "\nThe previous code keeps running (traceback: Skills tab).", kind="error")

    def _show_code_problems(self, problems: list[Any]) -> None:
        """The Skills tab's code status: every skill file in error now, with its traceback."""
        session_own = [p for p in problems if p not in self.catalog.problems]
        shown = [p for p in self.catalog.problems if p.file.endswith(".py") or "new Params" in p.message]
        lines = []
        for p in [*shown, *session_own]:
            where = f"{Path(p.file).parent.name}/{Path(p.file).name}" + (f" line {p.line}" if p.line else "")
            head, _, rest = p.message.partition("\n")
            lines.append(f"⚠ **{where}**: {head}" + (f"\n```\n{rest.strip()}\n```" if rest.strip() else ""))
        if lines:
            lines.append("_The previous code keeps running; the next good save replaces it._")
        self.state.show_code("\n\n".join(lines))


def collect_between_frames() -> None:
    """Collect young garbage now, between two passes of the loop, if the collector would start soon on its own.

    CPython collects once allocations outnumber deallocations by a threshold (700), in whatever
    code allocates then: in the live loop mostly a frame's scene and panel work, which then
    waits for it (measured with 12 robots: 0.13 ms for the youngest generation, every 14
    frames or so; 1.1 ms when the middle one is due too, every 10th time). Past half the
    threshold the loop collects after its pass instead, the generation the collector would
    choose (the middle one once its count passes its threshold), so young collections hardly
    ever run inside a frame. When the oldest generation is due, the collector keeps its own
    rule (a full collection only once a quarter of the old objects are new; one took 15 ms
    with a browser connected): the loop leaves that collection to it.
    """
    if not gc.isenabled():
        return
    t0, t1, t2 = gc.get_threshold()
    c0, c1, c2 = gc.get_count()
    if t0 <= 0 or c0 < t0 // 2:
        return
    if c1 <= t1:
        gc.collect(0)
    elif c2 <= t2:
        gc.collect(1)


def _stop_loop(app: Workbench | ReplayServer) -> None:
    """Stop a server's loop thread: tell it, wake it, wait for it (at most 3 s)."""
    app._stop.set()
    app._wake.set()
    if app._thread.is_alive():
        app._thread.join(timeout=3)


def serve(
    ws: Workspace,
    *,
    host: str = "127.0.0.1",
    port: int = 8080,
    token: str | None = None,
    play: str,
    seed: int = 0,
    vision: VisionPreset = VisionPreset.PERFECT,
    external: External | None = None,
) -> int:
    """Run the browser workbench until Ctrl-C; the exit status (2: the port is taken)."""
    if problem := listen_problem(host, port):
        print(f"workbench: error: cannot listen on {host}:{port}: {problem}", file=sys.stderr)
        return 2
    try:
        app = Workbench(ws, host=host, port=port, token=token, play=play, seed=seed, vision=vision, external=external)
    except (OSError, AccessError) as exc:
        print(f"workbench: error: cannot start the server on {host}:{port}: {exc}", file=sys.stderr)
        return 2
    if app.port != port:  # lost a race for the port: still never leave the user guessing
        print(f"workbench: port {port} was taken; serving on {app.port} instead", file=sys.stderr)
    app.start()
    freeze_startup_objects()
    print(f"Skill Workbench: {app.url}  (workspace {Path(ws.root)}; Ctrl-C to stop)", flush=True)
    return _run_until_stopped(app)


def freeze_startup_objects() -> None:
    """Keep the garbage collector's full passes off everything built at start-up (for a server process).

    The modules, the viser server and the panels live as long as the process: moved out of the
    collector's generations (``gc.freeze``), a full collection no longer walks them. Measured
    with 12 robots: 32-41 ms of CPU a full collection (a stall of two or three frames of the
    live loop), under 10 ms after the freeze.
    """
    gc.collect()
    gc.freeze()


class _NoInteraction:
    """A replay's field does not move: drags are ignored."""

    def move_ball(self, *args: Any) -> None:
        pass

    def move_robot(self, *args: Any) -> None:
        pass


class ReplayServer:
    """A saved recording in the browser: the field, the skill state and the Timeline tab."""

    def __init__(self, recording: Recording, *, host: str = "127.0.0.1", port: int = 8080,
                 token: str | None = None, workspace: Workspace | None = None) -> None:
        from workbench.model.system import load_system

        if recording.meta is None or not len(recording):
            raise RecordingError(getattr(recording, "path", "recording"), "it holds no frames")
        self.recording = recording
        meta = recording.meta
        if workspace is not None:
            system = workspace.system(meta.division)
        else:
            system = load_system(Path(__file__).resolve().parents[2] / "params" / "system.yaml", division=meta.division)
        self.system = system
        self.validations = meta.validations
        self._stop = threading.Event()
        self._wake = threading.Event()
        self.access = Access(host, token)
        self.server = start_viser(self.access, port=port, label="Skill Workbench replay")
        self.host, self.port = host, self.server.get_port()
        gui = self.server.gui
        gui.configure_theme(control_width="large", show_share_button=False, show_logo=False)
        self.scene = FieldScene(self.server, system, _NoInteraction())  # type: ignore[arg-type]
        tabs = gui.add_tab_group()
        with tabs.add_tab("Timeline", viser.Icon.CLOCK):
            self.header = gui.add_markdown(self._header(recording))
            self.timeline = TimelinePanel(self.server, take=lambda: self.recording, notify=self.notify,
                                          wake=self._wake.set, on_open=self._open)
            if workspace is not None:  # a frame of the replay as a play of that workspace
                SavePlayPanel(self.server, workspace, cursor=self.timeline.cursor,
                              take=lambda: self.recording, notify=self.notify)
        with tabs.add_tab("Skills", viser.Icon.LIST_DETAILS):
            self.state = StatePanel(self.server)
        self._attached: Recording | None = None  # whose robots the scene has (see _loop)
        self.timeline.show(recording, 0)
        self._thread = threading.Thread(target=self._loop, name="workbench-replay-loop", daemon=True)

    @property
    def url(self) -> str:
        """The page's address, with the token when one is required."""
        return self.access.url(self.port)

    @staticmethod
    def _header(recording: Recording) -> str:
        meta = recording.meta
        assert meta is not None
        return (f"**Replay** of `{meta.play}` · seed {meta.seed} · {meta.vision} vision\n\n"
                f"<small>{meta.reproduce}</small>")

    def _open(self, recording: Recording, client: Any = None) -> None:
        """Open recording (the upload button): show that file instead, from its first frame."""
        meta = recording.meta
        assert meta is not None
        if (meta.division or self.system.division) != self.system.division:
            self.notify("Cannot open the recording", f"it is of division {meta.division}, this field of "
                        f"{self.system.division}: replay it on its own", kind="error", client=client)
            return
        self.validations = meta.validations
        self.recording = recording
        self.header.content = self._header(recording)
        self.timeline.show(recording, 0)
        self._wake.set()
        self.notify("Recording opened", f"{meta.play} · {len(recording)} frames", client=client)

    def notify(self, title: str, body: str, *, kind: str = "info", client: Any = None) -> None:
        clients = [client] if client is not None else list(self.server.get_clients().values())
        for c in clients:
            with contextlib.suppress(Exception):
                c.add_notification(title, body, auto_close_seconds=4.0, color="red" if kind == "error" else "blue")

    def start(self) -> ReplayServer:
        self._thread.start()
        return self

    def stop(self) -> None:
        _stop_loop(self)
        self.server.stop()

    def _loop(self) -> None:
        while not self._stop.is_set():
            self._wake.clear()
            try:
                frame, changed = self.timeline.tick()
                if frame is None:  # never leaves the timeline: back to the start
                    self.timeline.show(self.recording, 0)
                elif changed:
                    recording = self.recording
                    if recording is not self._attached:  # a file opened: its robots, its validations
                        self._attached = recording
                        self.scene.attach(self.system, recording.frame(0).robot_list, self.validations)
                    with self.server.atomic():
                        self.scene.update(frame)
                    self.state.update(frame)
            except Exception:
                traceback.print_exc()
            self._wake.wait(_SCENE_PERIOD_S if self.timeline.playing else _PANEL_PERIOD_S)


def serve_replay(recording: Recording, host: str = "127.0.0.1", port: int = 8080,
                 workspace: Workspace | None = None, token: str | None = None) -> int:
    """Show a saved recording in the browser (the Timeline view) until Ctrl-C; the exit status."""
    if problem := listen_problem(host, port):
        print(f"workbench: error: cannot listen on {host}:{port}: {problem}", file=sys.stderr)
        return 2
    try:
        app = ReplayServer(recording, host=host, port=port, token=token, workspace=workspace)
    except (OSError, AccessError, RecordingError, ParamsError) as exc:
        print(f"workbench: error: cannot show the recording: {exc}", file=sys.stderr)
        return 2
    app.start()
    freeze_startup_objects()
    print(f"Skill Workbench replay: {app.url}  ({len(recording)} frames; Ctrl-C to stop)", flush=True)
    return _run_until_stopped(app)


def _run_until_stopped(app: Workbench | ReplayServer) -> int:
    """Wait for Ctrl-C or SIGTERM, then stop ``app``; the exit status (0)."""
    stopped = threading.Event()
    previous = signal.signal(signal.SIGTERM, lambda *_: stopped.set())
    try:
        while not stopped.wait(0.5):
            if isinstance(app, Workbench):
                app.ensure_loop()
    except KeyboardInterrupt:
        pass
    finally:
        signal.signal(signal.SIGTERM, previous)
        app.stop()
    print("workbench: stopped", flush=True)
    return 0
