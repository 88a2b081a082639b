"""Recording and replay: every frame of a run kept in memory, saved to and loaded from MCAP.

A :class:`Recorder` listens to a :class:`~workbench.runtime.runner.Session` (``recorder.attach(session)``)
and keeps every frame of the current run in a ring buffer (the last ``max_duration_s`` of
simulated time, 120 s by default); a :class:`Recording` is a saved file loaded, or a snapshot
taken with :meth:`Recorder.take`. Both offer the same history API (:class:`History`): ``len``,
``frame(i)``, ``index_of_time``, ``markers``, ``next_marker``/``previous_marker``, ``save``.

The parts:

- ``frame.py``: the recording's own declarations (markers, the metadata); the frame itself is
  :class:`~workbench.runtime.frame.Frame`, the one description every other form is derived from;
- ``codec.py``: how a declared type is kept in memory and written (schema, JSON, compact form);
- ``history.py``: History, Recording, Recorder (the hot path) and markers; ``live_frame``, a
  Session's frame now, read back as a recorded one (what the browser draws live);
- ``mcap.py``: save and load (topics, schemas and messages derived from the declaration);
- ``replay.py``: run from a recorded frame, record trials headless, the terminal summary;
- ``errors.py``: :class:`RecordingError` (which file, and why).
"""

from workbench.recording.errors import RecordingError, workbench_version
from workbench.recording.frame import FORMAT_VERSION, Marker, MarkerKind, RecordingMeta, ValidationInfo
from workbench.recording.history import History, Recorder, Recording, live_frame
from workbench.recording.mcap import load_recording, save_recording
from workbench.recording.replay import format_recording_summary, record_trials, run_from_here
from workbench.runtime.frame import Frame, ParamChange, SkillRecord

__all__ = [
    "FORMAT_VERSION",
    "Frame",
    "History",
    "Marker",
    "MarkerKind",
    "ParamChange",
    "Recorder",
    "Recording",
    "RecordingError",
    "RecordingMeta",
    "SkillRecord",
    "ValidationInfo",
    "format_recording_summary",
    "live_frame",
    "load_recording",
    "record_trials",
    "run_from_here",
    "save_recording",
    "workbench_version",
]
