"""Recordings put to use: run from a recorded frame, record trials headless, summarize a file.

:func:`run_from_here` builds a new Session whose world is a recorded frame's, with the
workspace's current parameters: a failure can be retried after a change.
:func:`record_trials` runs trials one after another (``workbench run --record``), recording
each; :func:`format_recording_summary` is what ``workbench replay --summary`` prints.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from workbench.recording.errors import RecordingError
from workbench.recording.history import DEFAULT_MAX_DURATION_S, History, Recorder
from workbench.runtime.runner import Outcome, Session, TrialResult
from workbench.runtime.skill import Event
from workbench.runtime.vision import VisionPreset

if TYPE_CHECKING:
    from workbench.plays.play import Play
    from workbench.trials.batch import TrialRecord
    from workbench.workspace import SkillCatalog, Workspace

__all__ = ["format_recording_summary", "record_trials", "run_from_here"]


def run_from_here(
    history: History,
    index: int,
    workspace: Workspace,
    *,
    overrides: Mapping[str, Mapping[str, Any]] | None = None,
    catalog: SkillCatalog | None = None,
    on_event: Callable[[Event], None] | None = None,
) -> Session:
    """A new Session of the recorded play, with the world of frame ``index``, ready to step.

    The play is read anew from the workspace, with the current params files (and
    ``overrides``), the recording's seed and vision preset; the ball and every robot are
    put where they were in that frame, with their velocities, and our robots' Destinations
    as they were. The new run's clock starts at 0 (a full timeout), its skills start
    uninitialized, realistic vision's tracker starts afresh. It is deterministic: two
    sessions built from the same frame step identically.

    RecordingError if the play is gone, cannot start, or no longer has the recorded robots.
    """
    from workbench.config.params import ParamsError
    from workbench.plays.play import load_play

    meta = history._meta()
    frame = history.frame(index)
    where = getattr(history, "path", None) or f"recording of {meta.play}"
    if meta.play not in workspace.play_names():
        raise RecordingError(where, f"the recorded play {meta.play!r} is not in {workspace.plays_dir}")
    catalog = catalog or workspace.skills()
    try:
        play = load_play(workspace.play_file(meta.play), skill_names=set(catalog.classes))
        session = Session(
            workspace,
            play,
            seed=meta.seed,
            vision=VisionPreset(meta.vision),
            overrides=overrides,
            catalog=catalog,
            on_event=on_event,
        )
        session.restore_world(frame.ball, frame.robot_list, destinations=frame.destinations)
    except ParamsError as exc:
        raise RecordingError(where, f"play {meta.play!r} cannot start: {exc}") from None
    except KeyError as exc:
        raise RecordingError(where, f"play {meta.play!r} changed since it was recorded: {exc.args[0]}") from None
    return session


def record_trials(
    workspace: Workspace,
    play: Play,
    *,
    trials: int,
    seed: int = 0,
    vision: VisionPreset = VisionPreset.PERFECT,
    overrides: Mapping[str, Mapping[str, Any]] | None = None,
    directory: str | os.PathLike[str],
    only_failures: bool = False,
    on_trial: Callable[[TrialRecord, Path | None], None] | None = None,
) -> list[tuple[TrialRecord, Path | None]]:
    """Run trials here, one after another, recording each; save every one (or only those that
    did not succeed) as ``DIR/<play>-seed<S>-<outcome>.mcap``. Trial i uses seed ``seed + i``.

    The recorder keeps the whole trial (the play's timeout plus a second, at least 120 s).
    Returns each trial's record and the file written (None when not written).
    """
    from workbench.trials.batch import TrialRecord, params_hash

    out_dir = Path(directory)
    recorder = Recorder(max_duration_s=max(DEFAULT_MAX_DURATION_S, play.timeout_s + 1.0))
    session: Session | None = None
    results: list[tuple[TrialRecord, Path | None]] = []
    for i in range(trials):
        if session is None:
            session = Session(workspace, play, seed=seed + i, vision=vision, overrides=overrides)
            recorder.attach(session)
        else:
            session.reset(seed + i)
        result: TrialResult = session.run_to_end()
        params = session.params_in_use()
        record = TrialRecord(result, params, params_hash(params))
        written: Path | None = None
        if len(recorder) and not (only_failures and result.outcome is Outcome.SUCCESS):
            written = recorder.save(out_dir / f"{play.name}-seed{result.seed}-{result.outcome.value}.mcap")
        results.append((record, written))
        if on_trial is not None:
            on_trial(record, written)
    return results


def format_recording_summary(history: History) -> str:
    """A few lines for the terminal: what, how long, the outcome and the markers."""
    s = history.summary()
    where = getattr(history, "path", None)
    head = f"{where}: " if where else ""
    lines = [
        f"{head}play {s['play']}, seed {s['seed']}, {s['vision']} vision, {s['frames']} frames, "
        f"{s['duration_s']:.2f} s ({s['start_time_s']:.2f}-{s['end_time_s']:.2f} s), "
        f"outcome {s['outcome'] or '(none: the run had not ended)'}",
        f"recorded by skill-workbench {s['workbench_version']} (format {s['format_version']}); "
        f"reproduce: {s['reproduce']}",
    ]
    counts = ", ".join(f"{k} {v}" for k, v in s["markers"].items() if v)
    lines.append(f"markers: {counts or 'none'}")
    shown = history.markers()
    for m in shown[:20]:
        lines.append(f"  {m.time_s:7.2f} s  {m.kind.value:13s} {m.label}")
    if len(shown) > 20:
        lines.append(f"  ... and {len(shown) - 20} more")
    return "\n".join(lines)
