"""The compact form a Recorder keeps: a frame reads back as the live frame it was, rounded.

The pack and unpack steps are written for speed (plain tuples for NamedTuples, the rounding
written out into each record's unpack, skill rows made with their held values in one call);
these tests hold them to a plain reference: every measured float of the live frame rounded to
6 decimals with ``round``, nothing else changed.
"""

from __future__ import annotations

import dataclasses
import enum
import math
import random
import struct
import sys
from pathlib import Path
from typing import Any

import pytest

from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.recording import Frame, Recorder
from workbench.recording.codec import _q, _q_source
from workbench.recording.history import pack_frame, pack_frame_value, unpack_frame
from workbench.runtime.runner import Session
from workbench.runtime.vision import VisionPreset

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
from bench_sim import GAME_6V6, play_text  # noqa: E402 (the benchmarks' crowd: every skill row busy)


def _bits(v: float) -> bytes:
    return struct.pack("d", v)


def test_the_rounding_written_out_is_round_to_6_decimals_bit_for_bit() -> None:
    written = eval("lambda v: " + _q_source("v"), {"_q": _q})  # noqa: S307 (our own source)
    rng = random.Random(7)
    values = [0.0, -0.0, 0.5e-6, -0.5e-6, 1.5e-6, 2.5e-6, -2.5e-6, 1e-7, -1e-7, 1.9999999e9, 2e9, -2e9,
              2.1e9, 5e11, 1e12, -1e12, 1e300, -1e300, 5e-324, math.inf, -math.inf]
    values += [k / 2e6 for k in range(-4001, 4001)]  # halves of the last decimal kept: ties, half to even
    values += [rng.uniform(-10.0, 10.0) for _ in range(20000)]
    values += [rng.uniform(-3e9, 3e9) for _ in range(5000)]
    values += [struct.unpack("d", struct.pack("Q", rng.getrandbits(64)))[0] for _ in range(20000)]
    differ = [v for v in values if _bits(written(v)) != _bits(_q(v)) and not (math.isnan(v) and math.isnan(written(v)))]
    assert differ == []
    assert math.isnan(written(math.nan))
    assert _bits(written(-1e-9)) == _bits(0.0)  # a negative zero comes back positive, as round() gives it


_EXACT = {"time_s"}  # Frame's own time is kept exactly (``exact`` in its declaration)


def _rounded(value: Any) -> Any:
    """The reference: ``value`` with every float rounded by ``_q`` (a plain walk, no codec)."""
    kind = type(value)
    if kind is float:
        return _q(value)
    if kind is bool or kind is int or kind is str or value is None or isinstance(value, enum.Enum):
        return value
    if isinstance(value, dict):
        return {k: _rounded(v) for k, v in value.items()}
    if isinstance(value, frozenset):
        return value
    if hasattr(value, "_fields"):  # a NamedTuple
        return type(value)._make(_rounded(v) for v in value)
    if isinstance(value, tuple | list):
        return tuple(_rounded(v) for v in value)
    if dataclasses.is_dataclass(value):
        return dataclasses.replace(value, **{f.name: _rounded(getattr(value, f.name))
                                             for f in dataclasses.fields(value) if f.init})
    raise AssertionError(f"no reference rounding for {value!r}")


def reference(frame: Frame) -> Frame:
    """What a frame reads back as: its fields rounded (its own time exact), without ``system``,
    the destinations' navigation flags and the index."""
    values = {name: v if name in _EXACT else _rounded(v) for name, v in frame._asdict().items()}
    values["destinations"] = {rid: dataclasses.replace(d, avoid_robots=True, avoid_ball=False,
                                                       avoid_defense_areas=False)
                              for rid, d in values["destinations"].items()}
    return Frame(**{**values, "index": 0, "system": None})


def _paths_as_tuples(frame: Frame) -> Frame:
    return frame._replace(paths={rid: tuple(p) for rid, p in frame.paths.items()})


def _session(ws, text: str, tmp_path: Path, vision: VisionPreset, seed: int) -> Session:
    path = tmp_path / "play.yaml"
    path.write_text(text)
    catalog = ws.skills()
    return Session(ws, load_play(path, skill_names=set(catalog.classes)), seed=seed, vision=vision, catalog=catalog)


@pytest.mark.parametrize("vision", [VisionPreset.PERFECT, VisionPreset.REALISTIC])
@pytest.mark.parametrize("case", ["crowd", "game"])
def test_every_recorded_frame_reads_back_as_the_live_frame_rounded(repo_workspace, tmp_path: Path, case: str,
                                                                    vision: VisionPreset) -> None:
    text = play_text(12, 0, "B") if case == "crowd" else GAME_6V6
    session = _session(repo_workspace, text, tmp_path, vision, seed=3)
    recorder = Recorder().attach(session)
    live: list[Frame] = []
    session.add_frame_listener(live.append)
    for _ in range(240):
        session.step()
    assert len(recorder) == len(live) == 240
    drawn = sum(bool(f.debug) for f in live)
    rows = sum(len(r) for f in live for r in f.skills.values())
    assert drawn > 200 and rows > 240 * 6  # the frames hold what is hard to pack: drawing, many rows
    for i, frame in enumerate(live):
        want = _paths_as_tuples(reference(frame))
        assert recorder.frame(i)._replace(index=0) == want, f"frame {i}"
        # Packed by name (as a file's frames are) or by position: the same compact frame.
        assert unpack_frame(pack_frame(**frame._asdict()), 0) == want
        assert unpack_frame(pack_frame_value(frame), 0) == want


def test_a_frame_read_lately_is_the_same_value_with_its_index_moved(repo_workspace, tmp_path: Path) -> None:
    session = _session(repo_workspace, play_text(4, 0, "B"), tmp_path, VisionPreset.PERFECT, seed=1)
    recorder = Recorder(max_duration_s=0.5).attach(session)  # 30 frames kept
    for _ in range(40):
        session.step()
    newest = recorder.frame(-1)
    assert recorder.frame(-1) is newest and recorder.frame(29) is newest
    assert recorder.fields(29, ("ball", "skills")) == {"ball": newest.ball, "skills": newest.skills}
    for _ in range(5):  # the buffer drops 5 frames: the same frame is 5 places older
        session.step()
    moved = recorder.frame(24)
    assert moved.frame_number == newest.frame_number and moved.index == 24
    assert moved == newest._replace(index=24)
    assert moved == unpack_frame(recorder.take()._frames[24], 24)
    for i in range(len(recorder)):  # more frames read than are kept as values: each still right
        assert recorder.frame(i) == unpack_frame(recorder.take()._frames[i], i)
    assert len(recorder._recent) <= 16


def test_the_planned_paths_are_each_path_without_its_start(repo_workspace, tmp_path: Path) -> None:
    session = _session(repo_workspace, play_text(12, 0, "B"), tmp_path, VisionPreset.REALISTIC, seed=2)
    navigation = session.navigation
    keys = [(Team.OURS, rid) for rid in session.destinations]
    indices = [navigation.index[k] for k in keys]
    vias = 0
    for _ in range(120):
        session.step()
        assert navigation.planned(indices) == [navigation.path(k)[1:] for k in keys]
        assert session.frame().paths == {rid: navigation.path((Team.OURS, rid))[1:] for rid in session.destinations}
        assert list(session.frame().paths) == list(session.destinations)
        vias += sum(len(p) == 2 for p in navigation.planned(indices))
    assert vias > 0  # some paths went through an intermediate point
