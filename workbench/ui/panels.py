"""The browser's control panel: run controls, live skill state, a plot, and the params panel.

Threads (see ``workbench.ui.server``): viser runs GUI callbacks on its own threads; they never
touch the Session. They send commands to the live loop (:meth:`Hooks.command`, one
:mod:`workbench.ui.commands` dataclass each) or submit a
change that runs at the next frame boundary (:meth:`Hooks.submit`). Every ``update_*`` /
``attach`` method here is called by the live loop thread, between frames, and only reads.

The params panel is generated from each skill's ``Params`` dataclass. Its file operations run
on one worker thread, in the order the edits were made, so a slider drag always ends with
its last value on disk.
"""

from __future__ import annotations

import enum
import math
import queue
import statistics
import threading
from collections import deque
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
import viser
import viser.uplot

from workbench.config.editor import EditConflict, ParamsEditor
from workbench.config.params import ParamsError, ParamSpec, Problem, load_params_file, params_to_dict
from workbench.config.yaml_edit import YamlEditError
from workbench.model.world import BallState, RobotState, Team
from workbench.plays.validation import Standing, failure_words, standing
from workbench.recording import Frame, History, MarkerKind, SkillRecord
from workbench.runtime.skill import Event
from workbench.runtime.vision import VisionPreset
from workbench.ui.commands import Command, NewSeed, Pause, Reset, SelectPlay, SetSpeed, SetVision, Start, Step
from workbench.ui.viser_writes import set_markdown, set_prop

if TYPE_CHECKING:
    from workbench.runtime.runner import Session
    from workbench.workspace import SkillCatalog

__all__ = [
    "ControlsPanel",
    "Hooks",
    "ParamsPanel",
    "PlotPanel",
    "SPEEDS",
    "StatePanel",
    "Tally",
    "problem_line",
    "skill_state_markdown",
]

SPEEDS: dict[str, float] = {
    "0.1x": 0.1,
    "0.25x": 0.25,
    "0.5x": 0.5,
    "1x": 1.0,
    "2x": 2.0,
    "5x": 5.0,
    "10x": 10.0,
    "as fast as possible": math.inf,
}


class Hooks(Protocol):
    """What the panels ask of the server (callable from any thread)."""

    def command(self, command: Command, /) -> None:
        """Queue a run command (:mod:`workbench.ui.commands`) for the live loop."""

    def submit(self, change: Callable[[Session], None]) -> None:
        """Run ``change(session)`` on the live loop thread at the next frame boundary."""

    def notify(self, title: str, body: str, *, kind: str = "info", client: Any = None) -> None:
        """Show a notification (to ``client``, or to every open tab)."""


def _fmt(value: Any) -> str:
    """A value as table text (called for every cell of the live state table: the common types first)."""
    kind = type(value)
    if kind is float:
        if value == math.inf:
            return "∞"
        if value == -math.inf:
            return "-∞"
        return f"{value:.3f}"
    if kind is bool:
        return "✓" if value else "✗"
    if value is None:
        return "–"
    return _fmt_other(value)


def _fmt_other(value: Any) -> str:
    if isinstance(value, bool):
        return "✓" if value else "✗"
    if isinstance(value, enum.Enum):
        return str(value.name)
    if isinstance(value, float):
        if math.isinf(value):
            return "∞" if value > 0 else "-∞"
        return f"{value:.3f}"
    return str(value).replace("|", "\\|").replace("\n", " ")


# ----- run controls, outcome and tally ---------------------------------------------------


@dataclass(slots=True)
class Tally:
    """Runs of one play in this session."""

    runs: int = 0
    successes: int = 0
    success_times_s: list[float] = field(default_factory=list)

    def add(self, success: bool, time_s: float) -> None:
        self.runs += 1
        if success:
            self.successes += 1
            self.success_times_s.append(time_s)

    def median_time_s(self) -> float | None:
        return statistics.median(self.success_times_s) if self.success_times_s else None


class ControlsPanel:
    """Play, Start/Pause/Step, Reset/New seed, speed, vision; status, outcome, tally, validations."""

    def __init__(self, server: viser.ViserServer, hooks: Hooks, plays: list[str], play: str, seed: int, vision: str):
        gui = server.gui
        self.hooks = hooks
        self.play = gui.add_dropdown("Play", options=plays or ["(no plays)"], initial_value=play,
                                     hint="the skill play to run (plays/<name>.yaml)")
        self.run_buttons = gui.add_button_group("Run", ["Start", "Pause", "Step"])
        self.reset_buttons = gui.add_button_group("Reset", ["Reset", "New seed"])
        self.seed = gui.add_number("Seed", initial_value=seed, min=0, max=2**53, step=1,
                                   hint="Reset draws the play's ranges from it")
        self.speed = gui.add_dropdown("Speed", options=list(SPEEDS), initial_value="1x",
                                      hint="real-time factor (60 vision frames a second at 1x)")
        self.vision = gui.add_dropdown("Vision", options=[p.value for p in VisionPreset], initial_value=vision,
                                       hint="realistic: noise, 35 ms delay, dropped frames; changing it resets")
        self.status = gui.add_markdown("starting…")
        self.outcome = gui.add_markdown("")
        self.validations = gui.add_markdown("")
        self.tally = gui.add_markdown("")
        self.tallies: dict[str, Tally] = {}

        buttons: dict[str, Command] = {"Start": Start(), "Pause": Pause(), "Step": Step(), "Reset": Reset(),
                                       "New seed": NewSeed()}
        presets = {p.value: p for p in VisionPreset}

        @self.play.on_update
        def _(event: viser.GuiEvent) -> None:
            if event.client is not None:  # the loop checks the name: it comes from the page as it is
                hooks.command(SelectPlay(str(self.play.value), client=event.client))

        def on_button(event: viser.GuiEvent) -> None:
            command = buttons.get(str(event.target.value))
            if command is not None:
                hooks.command(command)

        self.run_buttons.on_click(on_button)
        self.reset_buttons.on_click(on_button)

        @self.speed.on_update
        def _(event: viser.GuiEvent) -> None:
            if event.client is not None:
                hooks.command(SetSpeed(SPEEDS.get(self.speed.value, 1.0)))

        @self.vision.on_update
        def _(event: viser.GuiEvent) -> None:
            preset = presets.get(str(self.vision.value))
            if event.client is not None and preset is not None:
                hooks.command(SetVision(preset))

    def set_plays(self, names: list[str], current: str) -> None:
        options = tuple(names) if names else ("(no plays)",)
        if current not in options:
            options = (*options, current)
        if tuple(self.play.options) != options:
            self.play.options = options
        if self.play.value != current:
            self.play.value = current

    def update_status(self, text: str) -> None:
        set_markdown(self.status, text)

    def show_outcome(self, frame: Frame | None, validations: Sequence[Any] = ()) -> None:
        """The run's outcome as of ``frame`` (nothing while it runs); for a failure, which of the play's
        ``validations`` failed and where."""
        if frame is None or frame.outcome is None:
            self.outcome.content = ""
            return
        icon = {"success": "✓", "failure": "✗", "timeout": "⌛"}.get(frame.outcome.value, "")
        failed = failure_words(validations, frame.validation_status, frame)
        where = f"\n\n**Failed:** {failed} (the red ✕ on the field)" if failed else ""
        self.outcome.content = (
            f"### {icon} {frame.outcome.value.upper()} at {frame.time_s:.2f} s\n{_fmt(frame.reason)}{where}"
        )

    def record(self, session: Session) -> None:
        """Add an ended run to this play's tally."""
        assert session.outcome is not None
        t = self.tallies.setdefault(session.play.name, Tally())
        t.add(session.outcome.value == "success", session.time_s)
        self.show_tally(session.play.name)

    def show_tally(self, play: str) -> None:
        t = self.tallies.get(play, Tally())
        median = t.median_time_s()
        self.tally.content = (
            f"| {play} | runs | successes | median time |\n|---|---|---|---|\n"
            f"| this session | {t.runs} | {t.successes} | {f'{median:.2f} s' if median is not None else '–'} |"
        )

    def update_validations(self, validations: Sequence[Any], frame: Frame | None) -> None:
        """The play's validations (``label``s) with their status in ``frame``."""
        if frame is None:
            self.validations.content = ""
            return
        set_markdown(self.validations, validations_markdown(validations, frame))


_STANDING_SHOWN = {  # how each standing reads in the validations table (bold: the run's fate is decided)
    Standing.UNJUDGED: "–", Standing.PENDING: "pending", Standing.HOLDING: "holding", Standing.DONE: "**done**",
    Standing.NOT_REACHED: "**not reached**", Standing.HOLDS: "holds", Standing.LAPSED: "lapsed",
    Standing.FAILS: "**fails**",
}


def validations_markdown(validations: Sequence[Any], frame: Frame) -> str:
    """The play's validations with their standing in ``frame`` (live or recorded): an ``eventually``
    that has not held yet is pending, not failing."""
    ended = frame.outcome is not None
    rows = ["| now | validation |", "|---|---|"]
    for v, st in zip(validations, frame.validation_status, strict=False):
        word = standing(v, st, frame_number=frame.frame_number, ended=ended)
        shown = _STANDING_SHOWN[word]
        if word is Standing.HOLDING and st.since_s is not None and v.hold_s:
            shown += f" ({max(frame.time_s - st.since_s, 0.0):.1f} of {v.hold_s:g} s)"
        elif word is Standing.LAPSED and st.since_s is not None:
            shown += f" ({max(frame.time_s - st.since_s, 0.0):.1f} of {v.grace_s:g} s grace)"
        rows.append(f"| {shown} | {_fmt(v.label)} |")
    return "\n".join(rows)


# ----- live skill state ------------------------------------------------------------------


_NO_SKILLS = "_no robot runs a skill in this play_"


def skill_state_markdown(frame: Frame) -> str:
    """The skill state of a frame (live or recorded), one table per robot (skills as columns)."""
    parts: list[str] = []
    for robot_id in sorted(frame.skills):
        skills = frame.skills[robot_id]
        if not skills:
            continue
        stopped = " · **stopped by an error**" if robot_id in frame.stopped else ""
        parts.append(f"**Robot {robot_id}**{stopped}")
        keys: list[str] = []
        for s in skills:
            if isinstance(s.exposed, dict):
                keys += [k for k in s.exposed if k not in keys]
        rows = ["| | " + " | ".join(s.name for s in skills) + " |", "|---|" + "---|" * len(skills)]

        def row(label: str, values: list[Any], rows: list[str] = rows) -> None:
            rows.append(f"| {label} | " + " | ".join(_fmt(v) for v in values) + " |")

        row("initialized", [s.initialized for s in skills])
        row("has_been_run", [s.has_been_run for s in skills])
        row("timer s", [s.timer_s for s in skills])
        row("is_valid", [s.is_valid for s in skills])
        row("evaluate", [s.last_evaluation for s in skills])
        row("frustrated for s", [s.frustrated_for_s for s in skills])
        row("is_finished", [s.is_finished for s in skills])
        row("state", [s.state for s in skills])
        row("code", [s.code or "–" for s in skills])
        for k in keys:
            row(k, [s.exposed.get(k) if isinstance(s.exposed, dict) else s.exposed for s in skills])
        parts.append("\n".join(rows))
        for s in skills:
            if s.last_error:
                parts.append(f"**{s.name} raised** (robot {robot_id}):\n```\n{s.last_error.strip()}\n```")
    return "\n\n".join(parts) if parts else _NO_SKILLS


class StatePanel:
    """The Skills tab: the skill state of the frame shown (live, at 10 Hz, or the timeline's) and recent events."""

    def __init__(self, server: viser.ViserServer) -> None:
        self.code_md = server.gui.add_markdown("", visible=False)  # skill files that did not load
        self.table = server.gui.add_markdown("_waiting for the first frame_")
        self.events_md = server.gui.add_markdown("")
        self._events: deque[str] = deque(maxlen=8)
        self._recorded: tuple[Any, list[Event]] | None = None  # scrubbing: (the history, its events)
        self._last = ""

    def update(self, frame: Frame | None) -> None:
        """Show a frame's skill state (None: no session)."""
        self.show_text("_no session: see the Run tab_" if frame is None else skill_state_markdown(frame))

    def show_text(self, text: str) -> None:
        """Show ``text`` (the live state, or a recorded frame's) unless it is shown already."""
        if text != self._last:
            self._last = text
            set_markdown(self.table, text)

    def show_code(self, text: str) -> None:
        """Show the skill files in error (``""``: none), above the table."""
        if self.code_md.content != text:
            self.code_md.content = text
        self.code_md.visible = bool(text)

    def add_event(self, event: Event) -> None:
        self._events.appendleft(_event_line(event))
        if self._recorded is None:  # scrubbing shows the recorded frame's events instead
            self.events_md.content = "**Recent events**\n\n" + "\n".join(self._events)

    def show_recorded_events(self, history: Any, index: int) -> None:
        """Scrubbing: the events of the scrubbed run up to the frame under the cursor, never the live
        run's (call from the owner's loop; nothing is sent unless the list changed)."""
        if self._recorded is None or self._recorded[0] is not history:
            self._recorded = (history, list(history.events()))  # one pass over the history, once a snapshot
        t = history.time_s(index)
        lines = [_event_line(e) for e in self._recorded[1] if e.time_s <= t + 1e-9][-self._events.maxlen:][::-1]
        text = (f"**Events up to frame {history.frame_number(index)}** (recorded)\n\n"
                + ("\n".join(lines) or "_none_"))
        if self.events_md.content != text:
            self.events_md.content = text

    def show_live_events(self) -> None:
        """Back to live: the live run's recent events again (cheap when already shown)."""
        if self._recorded is not None:
            self._recorded = None
            self.events_md.content = "**Recent events**\n\n" + "\n".join(self._events) if self._events else ""


def _event_line(event: Event) -> str:
    return f"- `{event.time_s:7.2f} s` {event.kind.value}: {_fmt(event.message)}"


# ----- the plot --------------------------------------------------------------------------


class PlotPanel:
    """Values the user picks, over the last seconds before the frame shown, with markers where a
    param changed or code was reloaded: drawn from a history (the live Recorder, or the timeline's snapshot or file),
    so the live plot and a recorded one are the same plot."""

    NONE = "(none)"
    SLOTS = 3
    COLORS = ("#1f77b4", "#d62728", "#2ca02c")
    MAX_POINTS = 240  # frames drawn per window at most (evenly spread, param changes always)

    def __init__(self, server: viser.ViserServer, *, window_s: float = 10.0) -> None:
        self.server = server
        self.window_s = window_s
        self._known: list[str] = []
        self._known_keys: set[str] = set()
        gui = server.gui
        self.pickers = [
            gui.add_dropdown(f"Plot {i + 1}", options=[self.NONE], initial_value=self.NONE) for i in range(self.SLOTS)
        ]
        self.folder = gui.add_folder("Plot", expand_by_default=True)
        self._selection: tuple[str, ...] = ()
        self._run: Any = None  # the run (its metadata) whose rows _rows holds, by frame number
        self._rows: dict[int, dict[str, float]] = {}
        self._shown: Any = None  # (history id, newest frame number, selection) last drawn
        self.plot: Any = None
        self._rebuild(())

    @property
    def known(self) -> list[str]:
        """Every series seen so far (sorted): what the pickers offer."""
        return self._known

    @known.setter
    def known(self, names: list[str]) -> None:
        self._known = names
        self._known_keys = set(names)

    def attach(self, frame: Frame) -> None:
        """A new run: offer its series (those of its first frame) before it has a history."""
        self._run, self._rows, self._shown = None, {}, None
        self.known = sorted(frame_row(frame.ball, frame.robot_list, frame.skills))
        self._pick()  # offered in the pickers now, before the first frame is drawn

    def _row(self, history: History, index: int, number: int) -> dict[str, float]:
        """The plot's row of the frame at ``index`` (its ``number``), read once a frame."""
        row = self._rows.get(number)
        if row is None:  # read once a frame: only the fields the plot draws
            row = self._rows[number] = frame_row(**history.fields(index, _PLOT_FIELDS))
            if not self._known_keys.issuperset(row):
                self.known = sorted(self._known_keys.union(row))
        return row

    def show(self, history: History, index: int) -> None:
        """Draw the picked series over the window before frame ``index`` of ``history``.

        Rows are cached by frame number for the run (cheap to call every tick: nothing is sent
        unless the frame or the picks changed)."""
        if history.meta is not self._run:
            self._run, self._rows = history.meta, {}
            self._shown = None
        row = self._row(history, index, history.frame_number(index))
        selection = self._pick()
        key = (id(history), history.frame_number(index), selection)
        if key == self._shown:
            return
        self._shown = key
        t_end = history.time_s(index)
        first = max(0, min(history.index_of_time(t_end - self.window_s), index))
        param = {m.index for m in history.markers(MarkerKind.PARAM_CHANGE) if first <= m.index <= index}
        code = {m.index for m in history.markers(MarkerKind.CODE_RELOAD) if first <= m.index <= index}
        # Every step-th frame by frame number (so the next refresh reuses these rows), the newest, the markers'.
        step = max(1, -(-(index - first + 1) // self.MAX_POINTS))  # rounded up: MAX_POINTS at most
        offset = history.frame_number(first) % step
        idx = sorted({*range(first + (step - offset) % step, index + 1, step), index} | param | code)
        if len(idx) < 2:
            t = np.array([t_end - 1e-3, t_end])
            ys = [np.full(2, row.get(k, math.nan)) for k in selection]
            set_prop(self.plot, "data", (t, *ys, np.array([0.0, float(index in param)]),
                                         np.array([0.0, float(index in code)])))
            return
        rows = [self._row(history, i, n) for i, n in zip(idx, history.frame_numbers(idx), strict=True)]
        t = np.array(history.times(idx), dtype=np.float64)
        ys = [np.array([r.get(k, math.nan) for r in rows], dtype=np.float64) for k in selection]
        marks = np.array([float(i in param) for i in idx], dtype=np.float64)
        code_marks = np.array([float(i in code) for i in idx], dtype=np.float64)
        set_prop(self.plot, "data", (t, *ys, marks, code_marks))  # fresh float64 arrays: viser's casts would copy them

    def _pick(self) -> tuple[str, ...]:
        """Offer the known series in the pickers; (re)build the plot for the picked ones."""
        options = (self.NONE, *self.known)
        for p in self.pickers:
            if tuple(p.options) != options:
                current = p.value
                p.options = options
                if current in options:
                    p.value = current
        selection = tuple(p.value for p in self.pickers if p.value != self.NONE)
        if selection != self._selection:
            self._rebuild(selection)
        return selection

    def _rebuild(self, selection: tuple[str, ...]) -> None:
        self._shown = None
        self._selection = selection
        if self.plot is not None:
            self.plot.remove()
        series: list[Any] = [viser.uplot.Series(label="t (s)")]
        for i, name in enumerate(selection):
            series.append(viser.uplot.Series(label=name, stroke=self.COLORS[i % len(self.COLORS)], width=2))
        series.append(viser.uplot.Series(label="param change", stroke="#ff9800", width=1, scale="mark",
                                         fill="rgba(255,152,0,0.15)"))
        series.append(viser.uplot.Series(label="code reload", stroke="#9c27b0", width=1, scale="mark",
                                         fill="rgba(156,39,176,0.15)"))
        data = (np.array([0.0, 1.0]), *[np.full(2, math.nan) for _ in selection], np.zeros(2), np.zeros(2))
        with self.folder:
            self.plot = self.server.gui.add_uplot(
                data,
                tuple(series),
                scales={"x": viser.uplot.Scale(time=False), "mark": viser.uplot.Scale(auto=False, range=(0.0, 1.0))},
                aspect=1.6,
            )


_PLOT_FIELDS = ("ball", "robot_list", "skills")  # the fields of a frame the plot reads


def frame_row(ball: BallState, robot_list: Sequence[RobotState],
              skills: Mapping[int, Sequence[SkillRecord]]) -> dict[str, float]:
    """A frame's plot values, by series name, from its ``ball``, ``robot_list`` and ``skills``."""
    row: dict[str, float] = {}
    row["ball speed m/s"] = math.hypot(ball.vx, ball.vy)
    row["ball height m"] = ball.z
    ours = {r.robot_id: r for r in robot_list if r.team is Team.OURS}  # (an Enum in a key hashes by a Python call)
    names, exposed_name = _SERIES.get, _EXPOSED.get
    for robot_id, rows in skills.items():
        if not rows:
            continue
        s = rows[0]  # the assigned one first
        got = names((robot_id, s.name))
        evaluate, timer, frustrated, distance, speed = got if got is not None else _series(robot_id, s.name)
        row[evaluate] = float(bool(s.last_evaluation)) if s.last_evaluation is not None else math.nan
        row[timer] = s.timer_s if isinstance(s.timer_s, int | float) else math.nan
        row[frustrated] = s.frustrated_for_s if isinstance(s.frustrated_for_s, int | float) else 0.0
        me = ours.get(robot_id)
        if me is not None:
            row[distance] = math.hypot(me.x - ball.x, me.y - ball.y)
            row[speed] = math.hypot(me.vx, me.vy)
        for sk in rows:
            if isinstance(sk.exposed, dict):
                for k, v in sk.exposed.items():
                    if isinstance(v, int | float):
                        name = exposed_name((robot_id, sk.name, k))
                        row[name if name is not None else _exposed(robot_id, sk.name, k)] = float(v)
    return row


# Series names, made once for each robot and skill (and exposed value): (robot id, skill) ->
# (evaluate, timer, frustrated, distance to ball, speed); (robot id, skill, key) -> its name.
_SERIES: dict[tuple[int, str], tuple[str, str, str, str, str]] = {}
_EXPOSED: dict[tuple[int, str, Any], str] = {}
_NAMES_KEPT = 20_000  # at most (a skill exposing new keys every frame must not grow them for ever)


def _series(robot_id: int, skill: str) -> tuple[str, str, str, str, str]:
    if len(_SERIES) > _NAMES_KEPT:
        _SERIES.clear()
    prefix = f"r{robot_id} {skill}"
    got = _SERIES[(robot_id, skill)] = (f"{prefix} evaluate", f"{prefix} timer s", f"{prefix} frustrated s",
                                        f"r{robot_id} distance to ball m", f"r{robot_id} speed m/s")
    return got


def _exposed(robot_id: int, skill: str, key: Any) -> str:
    if len(_EXPOSED) > _NAMES_KEPT:
        _EXPOSED.clear()
    name = _EXPOSED[(robot_id, skill, key)] = f"r{robot_id} {skill}.{key}"
    return name


# ----- the params panel ------------------------------------------------------------------


def _skill_in_use(session: Session, name: str) -> dict[str, Any] | None:
    """``session.params_in_use().get(name)`` without building every other skill's values."""
    for skill_set in session.skill_sets.values():
        skill = skill_set.skills.get(name)
        if skill is not None and skill.params is not None:
            return params_to_dict(skill.params)
    return None


def _same_specs(a: Mapping[str, ParamSpec] | None, b: Mapping[str, ParamSpec]) -> bool:
    """Two schemas show the same widgets (names, labels, bounds, docs; enums by their values)."""
    if a is None or list(a) != list(b):
        return False

    def shape(s: ParamSpec) -> tuple[Any, ...]:
        kind = s.type
        values = tuple(m.value for m in kind) if isinstance(kind, type) and issubclass(kind, enum.Enum) else kind
        return (values, s.doc, s.min, s.max, s.step)

    return all(shape(a[k]) == shape(b[k]) for k in a)


def _plain(value: Any) -> Any:
    return value.value if isinstance(value, enum.Enum) else value


def widget_label(spec: ParamSpec) -> str:
    """A param widget's own label: short (its unit, or what it holds), so it never breaks; the
    name, doc and bounds are on the full-width line above it (:func:`param_caption`)."""
    if isinstance(spec.type, type) and issubclass(spec.type, enum.Enum):
        return "choice"
    if spec.type is bool:
        return "on"
    if spec.type is str:
        return "text"
    return spec.unit or ("count" if spec.type is int else "value")


def _bound(v: float) -> str:
    return f"{v:g}"


def param_caption(spec: ParamSpec) -> str:
    """The line above a param's widget: its name (whole, on a line of its own), its doc, unit and bounds."""
    facts = []
    if spec.unit:
        facts.append(spec.unit)
    if spec.min is not None and spec.max is not None:
        facts.append(f"{_bound(spec.min)} to {_bound(spec.max)}")
    elif spec.min is not None:
        facts.append(f"at least {_bound(spec.min)}")
    elif spec.max is not None:
        facts.append(f"at most {_bound(spec.max)}")
    if spec.step is not None:
        facts.append(f"step {_bound(spec.step)}")
    if isinstance(spec.type, type) and issubclass(spec.type, enum.Enum):
        facts.append("one of " + ", ".join(str(m.value) for m in spec.type))
    tail = f" <small>({', '.join(facts)})</small>" if facts else ""
    return f"**{spec.name}**{tail}<br/><small>{_fmt(spec.doc)}</small>"


def _nice_step(span: float) -> float:
    raw = span / 100
    exp = math.floor(math.log10(raw))
    base = raw / 10**exp
    return (1 if base < 2 else 2 if base < 5 else 5) * 10**exp


@dataclass
class _SkillParams:
    name: str
    cls: type
    path: Path
    specs: dict[str, ParamSpec]
    folder: Any = None
    widgets: dict[str, Any] = field(default_factory=dict)
    error_md: Any = None
    note_md: Any = None
    in_use: dict[str, Any] = field(default_factory=dict)
    baseline: dict[str, Any] = field(default_factory=dict)  # the file's values when last loaded from disk
    errors: list[Problem] = field(default_factory=list)
    overridden: set[str] = field(default_factory=set)
    conflict: dict[str, Any] | None = None  # pending edit while the conflict dialog is open


class ParamsPanel:
    """One folder per skill, generated from its Params dataclass; edits saved to its YAML file.

    The widgets, the values in use and the play's overrides are the panel's; the files, the
    conflict check and the undo history are its :class:`~workbench.config.editor.ParamsEditor`'s
    (``self.editor``), called under the panel's lock.
    """

    def __init__(self, server: viser.ViserServer, hooks: Hooks, catalog: SkillCatalog, params_dir: Path,
                 *,
                 on_edit: Callable[[str, str, Any, Any], None] | None = None) -> None:
        self.server = server
        self.hooks = hooks
        self.params_dir = params_dir
        self.on_edit = on_edit or (lambda file, key, old, new: None)
        self._lock = threading.RLock()
        self._ops: queue.SimpleQueue[Callable[[], None] | None] = queue.SimpleQueue()
        schemas = {name: cls.Params for name, cls in catalog.classes.items() if cls.Params is not None}
        self.editor = ParamsEditor(params_dir, schemas)
        self.skills: dict[str, _SkillParams] = {}
        gui = server.gui
        self.reload_button = gui.add_button("Reload params", hint="load_skill_params on every robot's SkillSet")
        self.undo_button = gui.add_button("Undo last edit", disabled=True)
        self.status = gui.add_markdown("")
        self._box = gui.add_folder(None)  # the skills' folders (no header): rebuilt inside it, in place
        self.open_skill: str | None = None  # the skill whose folder is built open (the play's)
        for name, cls in sorted(catalog.classes.items()):
            if cls.Params is not None:
                self._add_skill(name, cls)

        @self.reload_button.on_click
        def _(_event: viser.GuiEvent) -> None:
            hooks.submit(self.reload_all)

        @self.undo_button.on_click
        def _(event: viser.GuiEvent) -> None:
            self._ops.put(lambda: self._undo_last(event.client))

        self._worker = threading.Thread(target=self._run_ops, name="workbench-params", daemon=True)
        self._worker.start()

    def stop(self) -> None:
        self._ops.put(None)

    # ----- building ------------------------------------------------------------------------

    def _add_skill(self, name: str, cls: type) -> _SkillParams:
        """The folder of one skill, generated from its Params dataclass (the editor knows its schema)."""
        specs = self.editor.specs(name)
        st = _SkillParams(name, cls, self.editor.path(name), specs)
        st.in_use = self._file_values(st)
        st.baseline = dict(st.in_use)
        self.skills[name] = st
        self._build_folder(st, expanded=name == self.open_skill)
        return st

    def update_skills(self, session: Session, classes: Mapping[str, type], removed: Iterable[str]) -> None:
        """Skill code was reloaded (on the loop thread): a new skill gets its folder, a removed
        one loses it, a skill whose Params changed shape gets its folder generated again."""
        with self._lock:
            for name in removed:
                st = self.skills.pop(name, None)
                self.editor.forget(name)
                if st is not None:
                    st.folder.remove()
            for name, cls in classes.items():
                if cls.Params is None:
                    continue
                st = self.skills.get(name)
                old_specs = st.specs if st is not None else None
                self.editor.define(name, cls.Params)
                if st is not None and _same_specs(old_specs, self.editor.specs(name)):
                    st.cls = cls  # same widgets; the new class's enums and types from now on
                    st.specs = self.editor.specs(name)
                    continue
                if st is not None:
                    st.folder.remove()
                st = self._add_skill(name, cls)
                values = _skill_in_use(session, name)
                self._after_load(st, values, [], external=True)
            self.skills = dict(sorted(self.skills.items()))  # the folders' order (attach) is by name
        self.attach(session)

    def _file_values(self, st: _SkillParams) -> dict[str, Any]:
        try:
            params = load_params_file(st.cls.Params, st.path)
        except ParamsError:
            return {k: self._fallback(s) for k, s in st.specs.items()}
        return {k: _plain(getattr(params, k)) for k in st.specs}

    @staticmethod
    def _fallback(spec: ParamSpec) -> Any:
        if isinstance(spec.type, type) and issubclass(spec.type, enum.Enum):
            return next(iter(spec.type)).value
        if spec.type is bool:
            return False
        if spec.type is str:
            return ""
        return spec.type(spec.min if spec.min is not None else 0)

    def _build_folder(self, st: _SkillParams, *, expanded: bool) -> None:
        """(Re)build ``st``'s folder, open or closed: a browser keeps a folder's open state from when
        it first drew it, so opening the play's skill's folder means building it anew."""
        gui = self.server.gui
        if st.folder is not None:
            st.folder.remove()
        st.widgets = {}
        order = 0.0 if expanded else 1.0 + list(self.skills).index(st.name)
        with self._box:
            st.folder = gui.add_folder(st.name, expand_by_default=expanded, order=order)
            with st.folder:
                st.error_md = gui.add_markdown("", visible=False)
                st.note_md = gui.add_markdown("", visible=False)
                for spec in st.specs.values():
                    gui.add_markdown(param_caption(spec))
                    st.widgets[spec.name] = self._add_widget(st, spec)
                reset = gui.add_button("Reset to file values", hint="the values the file had when last loaded from "
                                       "disk, before your browser edits")
                reset.on_click(lambda e, n=st.name: self._ops.put(lambda: self._reset_to_file(n, e.client)))
        self._show(st)

    def _open_first(self, play_skill: str | None) -> None:
        """The play's skill's folder open and first, the one open before closed in its place."""
        if play_skill == self.open_skill:
            return
        before, self.open_skill = self.open_skill, play_skill
        for name in (before, play_skill):
            if name in self.skills:
                self._build_folder(self.skills[name], expanded=name == play_skill)

    def _add_widget(self, st: _SkillParams, spec: ParamSpec) -> Any:
        gui = self.server.gui
        value = st.in_use.get(spec.name)
        hint = f"{spec.name}: {spec.doc} (expects {spec.expected()})"
        label = widget_label(spec)
        kind = spec.type
        if isinstance(kind, type) and issubclass(kind, enum.Enum):
            options = [str(m.value) for m in kind]
            h = gui.add_dropdown(label, options=options, initial_value=str(value), hint=hint)
        elif kind is bool:
            h = gui.add_checkbox(label, initial_value=bool(value), hint=hint)
        elif kind is str:
            h = gui.add_text(label, initial_value=str(value), hint=hint)
        elif kind in (int, float) and spec.min is not None and spec.max is not None:
            step = spec.step or (1 if kind is int else _nice_step(spec.max - spec.min))
            v = min(max(value, spec.min), spec.max)
            h = gui.add_slider(label, min=spec.min, max=spec.max, step=step, initial_value=v, hint=hint)
        else:
            step = spec.step or (1 if kind is int else 0.001)
            h = gui.add_number(label, initial_value=value, min=spec.min, max=spec.max, step=step, hint=hint)

        async def on_update(event: viser.GuiEvent, skill: str = st.name, key: str = spec.name) -> None:
            if event.client is None:  # our own assignment (a reload showing the new value)
                return
            self._ops.put(lambda: self._edit(skill, {key: h.value}, event.client))

        h.on_update(on_update)
        return h

    # ----- called by the loop thread -----------------------------------------------------

    def attach(self, session: Session | None) -> None:
        """A new session: every skill's values in use, its file's text, the play's overrides."""
        in_use = session.params_in_use() if session is not None else {}
        play_skill = session.play.skill if session is not None else None
        with self._lock:
            for name, st in self.skills.items():
                self.editor.loaded(name, self.editor.read(name))
                st.errors = []
                if session is not None and name not in in_use:
                    try:  # a skill the play does not assign may start with its file in error
                        session.params.load(name, st.cls.Params)
                    except ParamsError as exc:
                        st.errors = exc.problems
                        self.editor.loaded(name, None)  # nothing of it was loaded: a browser edit asks first
                st.overridden = set(session.params.overrides.get(name, {})) if session is not None else set()
                st.in_use = dict(in_use.get(name) or self._file_values(st))
                st.baseline = {k: v for k, v in st.in_use.items() if k not in st.overridden}
                self._show(st)
            self._open_first(play_skill)
            names = list(self.skills)
            for name, st in self.skills.items():  # the play's skill first, then by name
                order = 0.0 if name == self.open_skill else 1.0 + names.index(name)
                if st.folder.order != order:
                    st.folder.order = order
            self._show_status(play_skill)

    def mark_errors(self, problems: list[Problem]) -> None:
        """Show files in error when no session could load them (a play that cannot start)."""
        by_skill: dict[str, list[Problem]] = {}
        for p in problems:
            by_skill.setdefault(Path(p.file).stem, []).append(p)
        with self._lock:
            for name, st in self.skills.items():
                if name in by_skill:
                    st.errors = by_skill[name]
                    self._show(st)
        self._show_status(None)

    def reload_all(self, session: Session) -> None:
        """The Reload params button: ``reload_params()`` on every SkillSet."""
        with self._lock:  # no browser edit writes between reading the files and recording them
            texts = {name: self.editor.read(name) for name in self.skills}
            problems = session.reload_params()
            by_skill: dict[str, list[Problem]] = {}
            for p in problems:
                by_skill.setdefault(Path(p.file).stem, []).append(p)
            in_use = session.params_in_use()
            for name, st in self.skills.items():
                if name not in by_skill:
                    self.editor.loaded(name, texts[name])
                self._after_load(st, in_use.get(name), by_skill.get(name, []), external=True)
        bad = sorted(self._rel(Path(f)) for f in {p.file for p in problems})
        if bad:
            self._notify_problems(problems)
            self.hooks.notify("Params reloaded", f"{len(self.skills) - len(bad)} skills' files loaded; in error "
                              f"(previous values kept): {', '.join(bad)}", kind="error")
        else:
            self.hooks.notify("Params reloaded", f"all {len(self.skills)} skills' files loaded", kind="ok")
        self._show_status(session.play.skill)

    def on_disk_change(self, session: Session | None, skill: str) -> None:
        """The watcher saw ``params/<skill>.yaml`` change (or vanish)."""
        st = self.skills.get(skill)
        if st is None or session is None:
            return
        with self._lock:  # read and compare with no browser edit writing in between
            if self.editor.known(skill) is not None and not self.editor.changed_on_disk(skill) and not st.errors:
                return  # our own save, already applied (or a touch without a change)
            self._reload(session, skill, external=True)

    def _reload(self, session: Session, skill: str, *, external: bool) -> None:
        st = self.skills[skill]
        with self._lock:  # no browser edit writes between reading the file and recording it
            text = self.editor.read(skill)
            problems = session.reload_params([skill])
            mine = [p for p in problems if Path(p.file).stem == skill] or problems
            values = _skill_in_use(session, skill)
            if not mine:
                self.editor.loaded(skill, text)
            diff = self._after_load(st, values, mine, external=external)
        if mine:
            self._notify_problems(mine)
        elif external and diff:
            body = ", ".join(f"{k} = {_fmt(v)}" for k, v in diff.items())
            self.hooks.notify(f"Reloaded {self._rel(st.path)}", body + " (in use from the next frame)", kind="ok")
        self._show_status(session.play.skill)

    def _after_load(self, st: _SkillParams, values: dict[str, Any] | None, problems: list[Problem],
                    *, external: bool) -> dict[str, Any]:
        """Record a load's result in the panel; returns the values in use that changed."""
        diff: dict[str, Any] = {}
        if problems:
            st.errors = problems
        else:
            st.errors = []
            if values is not None:
                diff = {k: v for k, v in values.items() if st.in_use.get(k) != v}
                st.in_use = dict(values)
                if external:
                    st.baseline = {k: v for k, v in values.items() if k not in st.overridden}
                    self.editor.follow_file(st.name, values)  # the history says what the file holds
        self._show(st)
        return diff

    # ----- showing -------------------------------------------------------------------------

    def _show(self, st: _SkillParams) -> None:
        for key, h in st.widgets.items():
            v = st.in_use.get(key)
            if v is None:
                continue
            spec = st.specs[key]
            if isinstance(spec.type, type) and issubclass(spec.type, enum.Enum):
                v = str(v)
            elif spec.min is not None and spec.max is not None and spec.type in (int, float):
                v = min(max(v, spec.min), spec.max)
            if h.value != v:
                h.value = v
        if st.errors:
            lines = "\n".join(f"- {problem_line(p)}" for p in st.errors)
            st.error_md.content = (
                f"⚠ **{self._rel(st.path)} is in error**; the skill keeps its previous values:\n{lines}"
            )
            st.error_md.visible = True
            st.folder.label = f"⚠ {st.name} (file in error)"
        else:
            st.error_md.visible = False
            st.folder.label = st.name
        if st.overridden:
            st.note_md.content = "This play overrides " + ", ".join(f"`{k}`" for k in sorted(st.overridden)) + \
                " (edits to those apply to this session only, not saved)."
            st.note_md.visible = True
        else:
            st.note_md.visible = False

    def _show_status(self, play_skill: str | None) -> None:
        bad = [st for st in self.skills.values() if st.errors]
        lines = []
        if play_skill:
            lines.append(f"This play tunes **{play_skill}** (its folder is first).")
        if bad:
            lines.append("⚠ Files in error: " + ", ".join(f"**{self._rel(st.path)}**" for st in bad))
        else:
            lines.append("All params files load.")
        steps = self.editor.recent_steps(3)
        if steps:
            lines.append("Edits, newest first (Undo takes back the top one):\n"
                         + "\n".join(f"- `{u.skill}.{u.key}` {_fmt(u.old)} → {_fmt(u.new)}" for u in steps))
        self.status.content = "\n\n".join(lines)
        self.undo_button.disabled = not steps

    def _rel(self, path: Path) -> str:
        return f"params/{path.name}"

    def _notify_problems(self, problems: list[Problem]) -> None:
        by_file: dict[str, list[Problem]] = {}
        for p in problems:
            by_file.setdefault(p.file, []).append(p)
        for file, ps in by_file.items():
            body = "\n".join(problem_line(p) for p in ps) + "\nThe skill keeps running on its previous values."
            self.hooks.notify(f"{self._rel(Path(file))} has errors", body, kind="error")

    # ----- file operations (the worker thread, in order) ---------------------------------

    def _run_ops(self) -> None:
        while True:
            op = self._ops.get()
            if op is None:
                return
            try:
                op()
            except Exception as exc:  # keep the worker alive; say what went wrong
                self.hooks.notify("Params edit failed", f"{type(exc).__name__}: {exc}", kind="error")

    def _edit(self, skill: str, raw: dict[str, Any], client: Any, *, undoable: bool = True,
              force: bool = False) -> None:
        """Apply a browser edit: play-overridden keys to the session only, the others to the file (then reloaded)."""
        st = self.skills[skill]
        editor = self.editor
        try:
            values = {k: editor.coerce(skill, k, v) for k, v in raw.items()}
        except ValueError as exc:
            self.hooks.notify(f"{skill}: value refused", str(exc), kind="error", client=client)
            with self._lock:
                self._show(st)
            return
        with self._lock:
            values = {k: v for k, v in values.items() if st.in_use.get(k) != v or force}
            if not values:
                return
            session_only = {k: v for k, v in values.items() if k in st.overridden}
            to_file = {k: v for k, v in values.items() if k not in st.overridden}
            old = {k: st.in_use.get(k) for k in values}
            if session_only:
                self.hooks.submit(lambda s: self._apply_overrides(s, skill, session_only))
            if to_file:
                fill = {k: v for k, v in st.in_use.items() if k not in st.overridden}
                try:
                    editor.write(skill, to_file, force=force, fill=fill)
                except EditConflict as conflict:
                    self._open_conflict(st, to_file, client, conflict)
                    return
                except YamlEditError as exc:
                    self.hooks.notify("Cannot save", str(exc), kind="error", client=client)
                    return
                st.in_use.update(to_file)  # shown at once; the reload confirms it next frame
            for k, v in values.items():
                self.on_edit(str(st.path), k, old[k], v)  # the recording's param-change marker
            if undoable:
                editor.note(skill, old, values)
        if to_file:
            self.hooks.submit(lambda s: self._reload(s, skill, external=False))

    def _apply_overrides(self, session: Session, skill: str, values: dict[str, Any]) -> None:
        session.params.overrides.setdefault(skill, {}).update(values)
        self._reload(session, skill, external=False)

    def _undo_last(self, client: Any) -> None:
        with self._lock:
            entry = self.editor.take_undo()
        if entry is None:
            return
        self._edit(entry.skill, {entry.key: entry.old}, client, undoable=False)
        self.hooks.notify("Undone", f"{entry.skill}.{entry.key} back to {_fmt(entry.old)}", kind="info", client=client)

    def _reset_to_file(self, skill: str, client: Any) -> None:
        st = self.skills[skill]
        with self._lock:
            values = {k: v for k, v in st.baseline.items() if st.in_use.get(k) != v}
        if not values:
            self.hooks.notify(f"{skill}", "already at the file's values", kind="info", client=client)
            return
        self._edit(skill, values, client)

    def _open_conflict(self, st: _SkillParams, values: dict[str, Any], client: Any, conflict: EditConflict) -> None:
        """The file changed on disk since we loaded it: never overwrite silently; ask."""
        if st.conflict is not None:
            st.conflict.update(values)
            self._show(st)  # the widget shows the values in use until the user chooses
            return
        st.conflict = dict(values)
        self._show(st)
        what = conflict.what
        if st.errors and conflict.disk is not None:
            what += " and is in error"
        target = client if client is not None else next(iter(self.server.get_clients().values()), None)
        if target is None:
            st.conflict = None
            return
        edit = ", ".join(f"`{k}` = {_fmt(v)}" for k, v in values.items())
        modal = target.gui.add_modal(f"{self._rel(st.path)} {what}")
        with modal:
            target.gui.add_markdown(
                f"{self._rel(st.path)} {what} since the workbench loaded it. Your edit: {edit}.\n\n"
                "**Overwrite** saves the workbench's version with your edit (the disk change is lost; a file "
                "that never loaded gets your edit on its disk text). "
                "**Take the disk version** drops your edit and loads the file as it is now."
            )
            overwrite = target.gui.add_button("Overwrite with my edit", color="red")
            take = target.gui.add_button("Take the disk version")

        def choose(keep_mine: bool) -> None:
            modal.close()
            with self._lock:
                pending, st.conflict = st.conflict or {}, None
            if keep_mine:
                self._ops.put(lambda: self._edit(st.name, pending, target, force=True))
            else:
                self.hooks.submit(lambda s: self._reload(s, st.name, external=True))

        overwrite.on_click(lambda _e: choose(True))
        take.on_click(lambda _e: choose(False))


def problem_line(p: Problem) -> str:
    """One problem for a notification: file, line, key and what was expected."""
    where = p.file.split("/")[-1] + (f" line {p.line}" if p.line else "")
    key = f", key '{p.key}'" if p.key else ""
    return f"{where}{key}: {p.message}"
