"""Plays from recorded frames: one moment of a run (live or a saved recording) as a skill play.

:func:`play_text` turns a :class:`~workbench.runtime.frame.Frame` and its recording's
:class:`~workbench.recording.frame.RecordingMeta` into the text of ``plays/<name>.yaml``: the
ball where it was with its velocity (and height, if in flight), our robots' poses and
velocities with the skill each was assigned and its args, the opponents' poses with a
behaviour (static, or the one they had), the play's validations and timeout and the run's
params overrides. A :class:`Jitter` turns the positions and angles into ``[lo, hi]`` ranges,
so the play tests the neighbourhood of the moment. The file is commented with where it came
from (recording, frame, time, seed).

:func:`save_play_from_history` (the browser's "Save as play": a frame of the live history or
of an opened recording) and :func:`play_from_file` (``workbench play-from``) check everything
first (the name, the frame, the division, the skills, the play as the loader reads it) and
then write the file atomically, never over an existing play unless told to: any problem is
one :class:`PlayFromFrameError` and nothing is written.

What a play cannot hold is not carried over: the skills' inner state (they start afresh, as at
the start of any play), a ball on a dribbler (it is set loose where it was), an opponent's
progress along its path, and the run's clock (the play gets the full timeout). A kick_to
opponent waits what was left of its wait, and stands still if it had kicked already.
"""

from __future__ import annotations

import contextlib
import datetime
import enum
import json
import math
import os
import re
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from workbench.config.params import ParamsError, atomic_write_text
from workbench.model.world import Team
from workbench.plays.play import load_play, placement_problems
from workbench.recording import Frame, History, MarkerKind, RecordingError, RecordingMeta, load_recording
from workbench.workspace import SkillCatalog, Workspace

__all__ = [
    "MAX_JITTER_DEG",
    "MAX_JITTER_M",
    "Jitter",
    "OpponentChoice",
    "PlayExistsError",
    "PlayFromFrameError",
    "check_play_name",
    "play_from_file",
    "play_text",
    "save_play_from_history",
    "write_play",
]

MAX_JITTER_M = 2.0
MAX_JITTER_DEG = 180.0
_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]{0,79}")


class PlayFromFrameError(Exception):
    """Why no play was written (one line)."""


class PlayExistsError(PlayFromFrameError):
    """The play's file exists already: ask before writing over it (``overwrite=True``)."""

    def __init__(self, path: Path) -> None:
        super().__init__(f"{path} already exists; nothing written (--overwrite replaces it)")
        self.path = path


class OpponentChoice(enum.Enum):
    """What the opponents of a play written from a frame do."""

    STATIC = "static"  # stand where they were
    RECORDED = "recorded"  # keep the behaviour they had in the run


@dataclass(frozen=True, slots=True, kw_only=True)
class Jitter:
    """How far a written play's setup may stray from the frame: every position (and a kick_to
    target) by up to ``distance_m`` on each axis, every heading (and a moving ball's direction)
    by up to ``angle_deg``. Zero: the frame exactly."""

    distance_m: float = 0.0
    angle_deg: float = 0.0

    def __post_init__(self) -> None:
        for key, value, top in (("distance (m)", self.distance_m, MAX_JITTER_M),
                                ("angle (deg)", self.angle_deg, MAX_JITTER_DEG)):
            if isinstance(value, bool) or not isinstance(value, int | float) or not 0 <= value <= top:
                raise PlayFromFrameError(f"jitter {key}: got {value!r}, expected a number from 0 to {top:g}")


def check_play_name(name: str) -> str:
    """The play's name (a trailing ``.yaml`` dropped) if it can be a file name in ``plays/``."""
    text = name.strip() if isinstance(name, str) else ""
    if text.endswith(".yaml"):
        text = text[: -len(".yaml")]
    if not _NAME.fullmatch(text):
        shown = repr(name)[:60]
        raise PlayFromFrameError(f"bad play name {shown}: use letters, digits, '_' and '-' (at most 80, not starting "
                                 "with '-' or '_'); it becomes plays/<name>.yaml")
    return text


# ----- the play's text -------------------------------------------------------------------


def _num(value: float, digits: int = 6) -> float:
    got = round(float(value), digits)
    return 0.0 if got == 0 else got  # no "-0.0" in the file


def _js(value: Any) -> str:
    """A value in YAML flow style (JSON is YAML); tuples as lists."""
    return json.dumps(value, separators=(", ", ": "), default=list)


def _jittered(value: float, spread: float, *, lo: float = -math.inf, hi: float = math.inf,
              digits: int = 6) -> float | list[float]:
    """``value``, or the range ``value ± spread`` within [lo, hi]."""
    if spread <= 0:
        return _num(value, digits)
    return [_num(max(value - spread, lo), digits), _num(min(value + spread, hi), digits)]


def _comment(text: str) -> list[str]:
    return [f"# {line}".rstrip() for line in text.splitlines()]


def play_text(
    frame: Frame,
    meta: RecordingMeta,
    *,
    wall_x_m: float,
    wall_y_m: float,
    jitter: Jitter = Jitter(),
    opponents: OpponentChoice = OpponentChoice.STATIC,
    source: str = "",
    kicked: frozenset[int] = frozenset(),
) -> str:
    """The YAML of a play whose world is ``frame``'s (unchecked: :func:`save_play_from_history`
    checks it). ``wall_*_m``: the field's walls, which jittered positions stay within;
    ``source``: where the frame came from, for the header; ``kicked``: the opponents that
    had kicked by this frame (a kick_to keeps its behaviour only if it had not)."""
    dm, da = jitter.distance_m, jitter.angle_deg
    t = frame.time_s
    created = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC")
    where = source or f"a recording of {meta.play}"
    spread = ("the frame exactly (no jitter)" if dm == 0 and da == 0 else
              f"positions ±{dm:g} m, headings and the ball's direction ±{da:g}°, drawn per trial from the seed")
    lines = _comment(
        f"Saved as a play from {where},\n"
        f"frame {frame.frame_number} (t = {t:.3f} s) of play {meta.play}, seed {meta.seed}, {meta.vision} vision,\n"
        f"on {created}. The run it came from: {meta.reproduce}\n"
        f"The setup is that frame's world: {spread}.\n"
        f"Opponents: {'their recorded behaviours' if opponents is OpponentChoice.RECORDED else 'static'}. "
        f"Skills start afresh; the play gets its full timeout."
    )
    description = f"{meta.play} at frame {frame.frame_number} (t = {t:.2f} s), seed {meta.seed}"
    lines.append(f"description: {_js(description)}")
    lines.append(f"skill: {meta.skill}")
    if meta.division is not None:
        lines.append(f"division: {meta.division}")
    lines.append(f"timeout_s: {_num(meta.timeout_s)}")

    def place(x: float, y: float) -> str:
        return _js([_jittered(x, dm, lo=-wall_x_m, hi=wall_x_m), _jittered(y, dm, lo=-wall_y_m, hi=wall_y_m)])

    b = frame.ball
    lines += ["ball:", f"  position: {place(b.x, b.y)}"]
    speed = math.hypot(b.vx, b.vy)
    if _num(speed) > 0:
        lines.append(f"  speed_mps: {_num(speed)}")
        lines.append(f"  direction_deg: {_js(_jittered(math.degrees(math.atan2(b.vy, b.vx)), da, digits=5))}")
    if _num(b.z) > 0:  # in flight
        lines.append(f"  height_m: {_num(b.z)}")
        lines.append(f"  vertical_speed_mps: {_num(b.vz)}")

    def pose(r: Any) -> list[str]:
        out = [f"    position: {place(r.x, r.y)}",
               f"    heading_deg: {_js(_jittered(math.degrees(r.heading), da, digits=5))}"]
        if _num(r.vx) or _num(r.vy):
            out.append(f"    velocity_mps: {_js([_num(r.vx), _num(r.vy)])}")
        if _num(math.degrees(r.omega), 4):
            out.append(f"    turn_rate_dps: {_num(math.degrees(r.omega), 4)}")
        return out

    ours = sorted((r for r in frame.robot_list if r.team is Team.OURS), key=lambda r: r.robot_id)
    theirs = sorted((r for r in frame.robot_list if r.team is Team.THEIRS), key=lambda r: r.robot_id)
    lines.append("ours:")
    for r in ours:
        ran = [s for s in frame.skills.get(r.robot_id, ()) if s.has_been_run]
        if ran:
            what = ", ".join(s.name + (f" in {s.state}" if s.state else "") for s in ran)
            lines.append(f"  # at that frame robot {r.robot_id} ran {what}"
                         + (" (stopped by a skill error)" if r.robot_id in frame.stopped else ""))
        lines.append(f"  - id: {r.robot_id}")
        lines += pose(r)
        skill = meta.assignments.get(r.robot_id)
        if skill is not None:
            lines.append(f"    skill: {skill}")
            args = meta.skill_args.get(r.robot_id) or {}
            if args:
                lines.append(f"    args: {_js(args)}")
    if theirs:
        lines.append("theirs:")
    for r in theirs:
        keys: dict[str, Any] = {"behaviour": "static"}
        if opponents is OpponentChoice.RECORDED:
            keys = dict(meta.opponents.get(r.robot_id) or keys)
            if keys.get("behaviour") == "kick_to":
                if r.robot_id in kicked:
                    lines.append(f"  # robot {r.robot_id} had kicked by that frame: it stands (its kick_to is done)")
                    keys = {"behaviour": "static"}
                else:
                    keys["wait_s"] = _num(max(0.0, float(keys.get("wait_s", 0.0)) - t))
        lines.append(f"  - id: {r.robot_id}")
        lines += pose(r)
        for key, value in keys.items():
            shown = place(*value) if key == "target" else value if key == "behaviour" else _js(value)
            lines.append(f"    {key}: {shown}")
    if meta.overrides:
        lines.append("params:  # the run's overrides (the play's own and --set)")
        lines += [f"  {skill}: {_js(values)}" for skill, values in sorted(meta.overrides.items())]
    lines.append("validations:")
    for v in meta.validations:
        entry: dict[str, Any] = {v.mode: v.kind, **v.args}
        if v.mode == "eventually" and v.hold_s > 0:
            entry["hold_s"] = v.hold_s
        if v.mode == "always" and v.grace_s > 0:
            entry["grace_s"] = v.grace_s
        lines.append(f"  - {_js(entry)}")
    return "\n".join(lines) + "\n"


# ----- checking and writing ----------------------------------------------------------------


def _checked(text: str, name: str, workspace: Workspace, catalog: SkillCatalog, where: str) -> None:
    """Read ``text`` as the loader reads ``plays/<name>.yaml`` (from a temporary folder, so the
    plays folder's watcher sees nothing); PlayFromFrameError naming the first problem."""
    with tempfile.TemporaryDirectory(prefix="workbench-play-from-") as tmp:
        path = Path(tmp) / f"{name}.yaml"
        path.write_text(text, encoding="utf-8")
        try:
            play = load_play(path, skill_names=set(catalog.classes))
            problems = placement_problems(play, workspace.system(play.division))
        except ParamsError as exc:
            problems = exc.problems
    if problems:
        first = str(problems[0]).replace(str(path), f"plays/{name}.yaml")
        more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
        raise PlayFromFrameError(f"{where}: the play would not load: {first}{more}; nothing written")


def write_play(workspace: Workspace, name: str, text: str, *, overwrite: bool = False) -> Path:
    """Write ``plays/<name>.yaml`` atomically (never half-written); PlayExistsError if it exists
    and ``overwrite`` is False (checked in the same step that creates it: no race)."""
    path = workspace.plays_dir / f"{check_play_name(name)}.yaml"
    if overwrite:
        atomic_write_text(path, text)
        return path
    if path.exists():
        raise PlayExistsError(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o666 & ~_umask())
        try:
            os.link(tmp, path)  # fails if the name was taken meanwhile
        except FileExistsError:
            raise PlayExistsError(path) from None
    finally:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
    return path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _their_kickers(history: History, index: int) -> frozenset[int]:
    """The opponents whose kicker fired at or before frame ``index`` (the KICK markers)."""
    out = set()
    for m in history.markers(MarkerKind.KICK):
        got = re.match(rf"{Team.THEIRS.value} (\d+) ", m.label)
        if m.index <= index and got:
            out.add(int(got.group(1)))
    return frozenset(out)


def save_play_from_history(
    history: History,
    index: int,
    workspace: Workspace,
    *,
    name: str,
    jitter: Jitter = Jitter(),
    opponents: OpponentChoice = OpponentChoice.STATIC,
    overwrite: bool = False,
    catalog: SkillCatalog | None = None,
    source: str | None = None,
) -> Path:
    """Write ``plays/<name>.yaml`` from frame ``index`` of ``history``; its path.

    Checks first, writes nothing on any problem (PlayFromFrameError; PlayExistsError when only
    the existing file stands in the way): the name, the frame, that the recording holds the
    play's setup, that it ran on the field this workspace gives its play, that every skill it
    names is in ``skills/``, and that the play written loads (inside the walls).
    """
    name = check_play_name(name)
    path_of_file = getattr(history, "path", None)
    where = str(path_of_file) if path_of_file else f"the recording of {history.meta.play if history.meta else '?'}"
    meta = history.meta
    if meta is None or not len(history):
        raise PlayFromFrameError(f"{where}: nothing recorded yet; nothing written")
    if not -len(history) <= index < len(history):
        raise PlayFromFrameError(f"{where}: frame index {index} is out of range (0..{len(history) - 1}); "
                                 "nothing written")
    index %= len(history)
    if not meta.skill:
        raise PlayFromFrameError(f"{where}: recorded before recordings carried the play's setup (skill, args, "
                                 f"opponents); record it again ({meta.reproduce}); nothing written")
    target = workspace.plays_dir / f"{name}.yaml"
    if target.exists() and not overwrite:
        raise PlayExistsError(target)
    try:
        system = workspace.system(meta.division)
    except ParamsError as exc:
        raise PlayFromFrameError(f"{where}: division {meta.division}: {exc}; nothing written") from None
    if meta.field_division and system.division != meta.field_division:
        raise PlayFromFrameError(
            f"{where}: a recording of division {meta.field_division}, but here the play would run on division "
            f"{system.division} (params/system.yaml); nothing written")
    catalog = catalog or workspace.skills()
    needed = {meta.skill, *meta.assignments.values(), *meta.overrides}
    lacking = sorted(needed - set(catalog.classes))
    if lacking:
        files = ", ".join(f"skills/{s}.py" for s in lacking)
        raise PlayFromFrameError(f"{where}: the recording runs skills this workspace lacks: {files}; nothing written")
    frame = history.frame(index)
    text = play_text(frame, meta, wall_x_m=system.field.wall_x_m, wall_y_m=system.field.wall_y_m, jitter=jitter,
                     opponents=opponents, source=source or where, kicked=_their_kickers(history, index))
    _checked(text, name, workspace, catalog, where)
    try:
        return write_play(workspace, name, text, overwrite=overwrite)
    except OSError as exc:  # a read-only or full disk: the temporary file is gone, the target untouched
        raise PlayFromFrameError(f"cannot write {target}: {exc.strerror or exc}; nothing written") from None


def play_from_file(
    recording: str | os.PathLike[str],
    frame_number: int,
    workspace: Workspace,
    *,
    name: str,
    jitter: Jitter = Jitter(),
    opponents: OpponentChoice = OpponentChoice.STATIC,
    overwrite: bool = False,
) -> Path:
    """``workbench play-from``: write ``plays/<name>.yaml`` from the frame numbered
    ``frame_number`` (as the timeline and ``replay --summary`` number them) of a saved recording."""
    check_play_name(name)
    try:
        rec = load_recording(recording)
    except RecordingError as exc:
        raise PlayFromFrameError(f"{exc}; nothing written") from None
    index = rec.index_of_frame_number(frame_number)
    if index is None:
        first, last = rec.frame_number(0), rec.frame_number(len(rec) - 1)
        raise PlayFromFrameError(f"{recording}: no frame {frame_number} in the recording (frames {first}..{last}); "
                                 "nothing written")
    return save_play_from_history(rec, index, workspace, name=name, jitter=jitter, opponents=opponents,
                                  overwrite=overwrite, source=str(recording))


def play_from_command(
    workspace: Workspace,
    recording: str,
    *,
    frame_number: int,
    name: str,
    jitter_m: float = 0.0,
    jitter_deg: float = 0.0,
    opponents: str = OpponentChoice.STATIC.value,
    overwrite: bool = False,
) -> str:
    """What ``workbench play-from`` does and prints (PlayFromFrameError: exit 2, nothing written)."""
    path = play_from_file(recording, frame_number, workspace, name=name,
                          jitter=Jitter(distance_m=jitter_m, angle_deg=jitter_deg),
                          opponents=OpponentChoice(opponents), overwrite=overwrite)
    stem = path.stem
    return f"wrote {path}\ntry it: workbench run {stem} --trials 50"
