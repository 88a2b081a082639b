"""Recording and replay: frame-for-frame round trips, the ring buffer, markers, run from here,
bad files, and the command line (run --record, replay)."""

from __future__ import annotations

import dataclasses
import enum
import json
import math
from pathlib import Path

import pytest

from workbench.cli import main
from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.recording import (
    FORMAT_VERSION,
    MarkerKind,
    Recorder,
    Recording,
    RecordingError,
    load_recording,
    run_from_here,
)
from workbench.runtime.runner import Outcome, Session
from workbench.runtime.vision import VisionPreset
from workbench.workspace import Workspace

PROBE = """
import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, param


@dataclass(frozen=True)
class ProbeParams:
    speed_mps: float = param(doc="top speed on the way", min=0.1, max=3.0)
    stall_from_s: float = param(doc="evaluate() is False from this time on...", min=0.0, max=10.0)
    stall_for_s: float = param(doc="...for this long", min=0.0, max=10.0)


class Phase(enum.Enum):
    GO = "go"
    STALL = "stall"


class Probe(Skill):
    Params = ProbeParams

    def configure(self, *, target):
        self.target = (float(target[0]), float(target[1]))

    def execute(self):
        t = self.timer.elapsed_s()
        p = self.params
        self.state = Phase.STALL if p.stall_from_s <= t < p.stall_from_s + p.stall_for_s else Phase.GO
        tx, ty = self.target
        self.command.set_pose(tx, ty, 0.0)
        self.command.max_speed_mps = p.speed_mps
        me = self.me
        self.debug.point(tx, ty)
        self.debug.line(me.x, me.y, tx, ty, "cyan")
        self.debug.circle(tx, ty, 0.1, (0, 255, 0))
        self.debug.text(me.x, me.y + 0.2, f"t={t:.2f}")

    def evaluate(self):
        return self.state is not Phase.STALL

    def distance_m(self):
        return math.hypot(self.target[0] - self.me.x, self.target[1] - self.me.y)

    def is_finished(self, tolerance=0.0):
        return self.distance_m() < 0.05 + tolerance

    def exposed_values(self):
        return {"distance_m": self.distance_m(), "speed_mps": self.params.speed_mps, "never_m": math.inf}
"""

PROBE_PARAMS = "speed_mps: 1.5\nstall_from_s: 0.5\nstall_for_s: 0.3\n"

PROBE_PLAY = """
skill: probe
timeout_s: 4
ball: {position: [0.5, 0.3], speed_mps: [0.5, 1.5], direction_deg: 160}
ours:
  - id: 0
    position: [[-2.0, -1.0], [-1.0, 1.0]]
    heading_deg: [-90, 90]
    skill: probe
    args: {target: [1.0, 0.5]}
  - id: 1
    position: [-3.0, -2.0]
    heading_deg: 0
theirs:
  - id: 0
    position: [2.0, -1.0]
    heading_deg: 180
    behaviour: chase_ball
validations:
  - eventually: robot_near_point
    robot: 0
    point: [1.0, 0.5]
    distance_m: 0.05
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
"""

FILES = {"skills/probe.py": PROBE, "params/probe.yaml": PROBE_PARAMS, "plays/probe.yaml": PROBE_PLAY}


@pytest.fixture
def ws(workspace_factory):
    return workspace_factory(FILES)


def new_session(ws, *, seed: int = 4, vision: VisionPreset = VisionPreset.PERFECT) -> Session:
    catalog = ws.skills()
    play = load_play(ws.play_file("probe"), skill_names=set(catalog.classes))
    return Session(ws, play, seed=seed, vision=vision, catalog=catalog)


def recorded_run(ws, **kwargs) -> tuple[Session, Recorder]:
    session = new_session(ws, **kwargs)
    recorder = Recorder().attach(session)
    session.run_to_end()
    return session, recorder


def close(a: float, b: float) -> bool:
    return abs(a - b) <= 1e-6 or (math.isinf(a) and a == b)


# ----- round trip ----------------------------------------------------------------------


@pytest.mark.parametrize("vision", [VisionPreset.PERFECT, VisionPreset.REALISTIC])
def test_a_saved_recording_equals_the_original_frame_for_frame(ws, tmp_path: Path, vision: VisionPreset) -> None:
    session = new_session(ws, vision=vision)
    recorder = Recorder().attach(session)
    live = []

    def snapshot(_frame: object) -> None:  # what the session itself held at the end of each frame
        s = session
        probe = s.assigned_skill(0)
        live.append(
            (
                s.frame_number,
                s.time_s,
                (s.ball.x, s.ball.y, s.ball.z, s.ball.vx, s.ball.vy, s.ball.vz),
                [(r.team, r.robot_id, r.x, r.y, r.heading, r.vx, r.vy, r.omega) for r in s.robot_list],
                {rid: (d.x, d.y, d.rotation, d.max_speed_mps) for rid, d in s.destinations.items()},
                (probe.timer.elapsed_s(), probe.last_evaluation, probe.frustrated_for_s, probe.state.name),
                (s.vision.current.frame_number, s.vision.current.ball.x, s.vision.current.ours[0].x),
                [v.holds for v in s.validation_status],
            )
        )

    session.add_frame_listener(snapshot)
    result = session.run_to_end()
    assert result.outcome is Outcome.SUCCESS
    assert len(recorder) == len(live) == result.frames

    # The history holds what the session held (to its 6 decimals).
    for i, (fn, t, ball, robots, dests, probe, seen, holds) in enumerate(live):
        f = recorder.frame(i)
        assert (f.frame_number, f.time_s) == (fn, t)
        got_ball = (f.ball.x, f.ball.y, f.ball.z, f.ball.vx, f.ball.vy, f.ball.vz)
        assert all(close(a, b) for a, b in zip(got_ball, ball, strict=True))
        for r, (team, rid, *pose) in zip(f.robot_list, robots, strict=True):
            assert (r.team, r.robot_id) == (team, rid)
            assert all(close(a, b) for a, b in zip((r.x, r.y, r.heading, r.vx, r.vy, r.omega), pose, strict=True))
        for rid, (x, y, rot, vmax) in dests.items():
            d = f.destinations[rid]
            assert close(d.x, x) and close(d.y, y) and close(d.rotation, rot) and close(d.max_speed_mps, vmax)
        row = f.skill(0, "probe")
        assert row is not None and row.has_been_run and row.initialized
        assert close(row.timer_s, probe[0]) and row.last_evaluation == probe[1]
        assert close(row.frustrated_for_s, probe[2]) and row.state == probe[3]
        assert row.exposed["never_m"] == math.inf and row.exposed["speed_mps"] == 1.5
        assert f.vision.frame_number == seen[0] and close(f.vision.ball.x, seen[1])
        assert close(f.vision.ours[0].x, seen[2])
        assert [v.holds for v in f.validation_status] == holds
        assert set(f.debug) == {0} and len(f.debug[0].lines) == 1 and f.debug[0].circles[0][3] == (0, 255, 0)
        assert 1 not in f.skills  # robot 1 runs no skill

    path = recorder.save(tmp_path / "run.mcap")
    loaded = load_recording(path)
    assert len(loaded) == len(recorder)
    for i in range(len(recorder)):
        assert loaded.frame(i) == recorder.frame(i), f"frame {i} differs"
    assert loaded.markers() == recorder.markers()
    meta = loaded.meta
    assert (meta.play, meta.seed, meta.vision, meta.format_version) == ("probe", 4, vision.value, FORMAT_VERSION)
    assert meta.params["probe"] == {"speed_mps": 1.5, "stall_from_s": 0.5, "stall_for_s": 0.3}
    assert meta.assignments == {0: "probe"} and meta.roster == ((Team.OURS, 0), (Team.OURS, 1), (Team.THEIRS, 0))
    assert meta.workbench_version and meta.reproduce == "workbench run probe --seed 4" + (
        "" if vision is VisionPreset.PERFECT else " --vision realistic"
    )
    last = loaded.frame(-1)
    assert last.outcome is Outcome.SUCCESS and last.reason == "all validations held"


def test_the_file_is_mcap_with_a_json_schema_per_channel(ws, tmp_path: Path) -> None:
    from mcap.reader import make_reader

    _, recorder = recorded_run(ws)
    path = recorder.save(tmp_path / "run.mcap")
    with path.open("rb") as stream:
        reader = make_reader(stream)
        summary = reader.get_summary()
        assert summary is not None
        topics = {c.topic: c for c in summary.channels.values()}
        assert {"/world", "/vision", "/destinations", "/skills", "/validations", "/debug", "/markers"} <= set(topics)
        for channel in topics.values():
            assert channel.message_encoding == "json"
            assert summary.schemas[channel.schema_id].encoding == "jsonschema"
        assert {c.compression for c in summary.chunk_indexes} == {"zstd"}
        metadata = {m.name: m.metadata for m in reader.iter_metadata()}
    assert metadata["skill_workbench"]["play"] == "probe"
    assert metadata["skill_workbench"]["format_version"] == str(FORMAT_VERSION)
    # Every message matches its channel's schema (types, required keys), so other tools read it.
    with path.open("rb") as stream:
        seen = set()
        for schema, channel, message in make_reader(stream).iter_messages():
            check_schema(json.loads(message.data), json.loads(schema.data), channel.topic)
            seen.add(channel.topic)
    assert {"/world", "/skills", "/debug", "/markers", "/outcome"} <= seen


_JSON_TYPES = {
    "object": dict,
    "array": list,
    "string": str,
    "boolean": bool,
    "null": type(None),
    "number": (int, float),
    "integer": int,
}


def check_schema(value, schema: dict, where: str) -> None:
    """A small JSON Schema check of what the generated schemas use: types, enums, required and
    additional properties, array items and fixed-length arrays, anyOf."""
    if "anyOf" in schema:
        failures = []
        for option in schema["anyOf"]:
            try:
                check_schema(value, option, where)
                break
            except AssertionError as exc:
                failures.append(str(exc))
        else:
            raise AssertionError(f"{where}: {value!r} matches none of anyOf: {failures}")
    kinds = schema.get("type")
    if kinds is not None:
        kinds = [kinds] if isinstance(kinds, str) else kinds
        ok = any(
            isinstance(value, _JSON_TYPES[k]) and not (k in ("number", "integer") and isinstance(value, bool))
            for k in kinds
        )
        assert ok, f"{where}: {value!r} is not {kinds}"
    if "enum" in schema:
        assert value in schema["enum"], f"{where}: {value!r} not in {schema['enum']}"
    if isinstance(value, dict) and "properties" in schema:
        for key in schema.get("required", []):
            assert key in value, f"{where}: missing {key}"
        for key, sub in schema["properties"].items():
            if key in value:
                check_schema(value[key], sub, f"{where}.{key}")
    if isinstance(value, dict) and "additionalProperties" in schema:
        for key, item in value.items():
            check_schema(item, schema["additionalProperties"], f"{where}[{key!r}]")
    if isinstance(value, list) and "items" in schema:
        for i, item in enumerate(value):
            check_schema(item, schema["items"], f"{where}[{i}]")
    if isinstance(value, list) and "prefixItems" in schema:
        count = len(schema["prefixItems"])
        assert len(value) == count, f"{where}: {value!r} has not {count} items"
        for i, (item, sub) in enumerate(zip(value, schema["prefixItems"], strict=True)):
            check_schema(item, sub, f"{where}[{i}]")


def test_the_schema_check_fails_on_a_wrong_message() -> None:
    """check_schema is what the round trips rely on: it must catch a wrong type at any depth."""
    from workbench.recording.mcap import TOPICS

    good = {"frame_number": 1, "time_s": 0.5, "debug": {"0": {"points": [{"x": 0.0, "y": 1.0, "color": [0, 255, 0]}],
                                                             "lines": [], "circles": [], "texts": []}}}
    schema = TOPICS["/debug"].schema
    check_schema(good, schema, "/debug")
    bad = json.loads(json.dumps(good))
    bad["debug"]["0"]["points"][0]["color"] = {"r": 0}
    with pytest.raises(AssertionError, match="anyOf"):
        check_schema(bad, schema, "/debug")
    bad["debug"]["0"]["points"][0] = {"x": "0", "y": 1.0, "color": "red"}
    with pytest.raises(AssertionError, match="x"):
        check_schema(bad, schema, "/debug")


def _declared_names(cls) -> set[str]:
    from workbench.recording.codec import declared_fields, wire_name

    return {wire_name(f) for f in declared_fields(cls) if f.metadata.get("recorded", True)}


def _schema_objects(schema: dict):
    """Every object schema inside ``schema`` (with a title: one per declared dataclass)."""
    if not isinstance(schema, dict):
        return
    if schema.get("type") == "object" and "title" in schema:
        yield schema
    for key in ("additionalProperties", "items"):
        if key in schema:
            yield from _schema_objects(schema[key])
    for key in ("anyOf", "prefixItems"):
        for sub in schema.get(key, ()):
            yield from _schema_objects(sub)
    for sub in schema.get("properties", {}).values():
        yield from _schema_objects(sub)


def test_each_topic_schema_names_every_field_of_its_declaration() -> None:
    """The schemas are generated from the declaration: every field of Frame is on a topic,
    each topic's schema names the frame's head and its fields, and every dataclass inside names
    all of its own fields (with the docstring as description)."""
    import dataclasses as dc
    import typing

    from workbench.recording.codec import declared_fields
    from workbench.recording.frame import Marker
    from workbench.recording.mcap import MARKERS, TOPICS
    from workbench.runtime.frame import Frame, SkillRecord

    frame_fields = [f for f in declared_fields(Frame) if f.metadata.get("recorded", True)]
    head = {f.name for f in frame_fields if "topic" not in f.metadata}
    assert head == {"frame_number", "time_s"}
    on_topics = {f.name for f in frame_fields if "topic" in f.metadata}
    assert on_topics | head == set(Frame._fields) - {"index", "system"}  # not recorded: index, system
    assert {f.name for f in declared_fields(Frame) if not f.metadata.get("recorded", True)} == {"index", "system"}
    for f in frame_fields:
        if "topic" in f.metadata:
            schema = TOPICS[f.metadata["topic"]].schema
            assert f.name in schema["properties"] and f.name in schema["required"]
            assert head <= set(schema["properties"])
            assert schema["properties"][f.name]["description"] == f.metadata["doc"]
    assert set(TOPICS[MARKERS].schema["properties"]) == _declared_names(Marker)
    assert {f.metadata["topic"] for f in frame_fields if "topic" in f.metadata} | {MARKERS} == set(TOPICS)

    # Every declared dataclass (and NamedTuple) reached from the frame is described in full.
    def classes(tp, seen):
        for arg in typing.get_args(tp):
            classes(arg, seen)
        if isinstance(tp, type) and (dc.is_dataclass(tp) or hasattr(tp, "_fields")) and tp not in seen:
            seen.add(tp)
            for f in declared_fields(tp):
                classes(f.type, seen)
        return seen

    declared = set()
    for f in frame_fields:
        classes(f.type, declared)
    assert {"RobotState", "VisionFrame", "RobotObservation", "SkillRecord", "DebugRecord", "DebugLine",
            "Event", "ParamChange", "ValidationStatus", "Destination", "SkillAnswers"} <= {c.__name__ for c in declared}
    found = {}
    for topic in TOPICS.values():
        for obj in _schema_objects(topic.schema):
            found.setdefault(obj["title"], obj)
    for cls in declared:
        obj = found[cls.__name__]
        assert set(obj["properties"]) == _declared_names(cls), cls.__name__
        held = {f.name for f in declared_fields(cls) if f.metadata.get("held")}  # written where they change
        assert obj["required"] == [p for p in obj["properties"] if p not in held]
    assert {f.name for f in declared_fields(SkillRecord) if f.metadata.get("held")} == {"code"}
    assert found["SkillRecord"]["properties"]["timer_s"]["type"] == ["number", "null"]
    assert found["SkillRecord"]["properties"]["timer_s"]["description"].startswith("the skill's timer")
    assert found["RobotState"]["properties"]["team"]["enum"] == ["ours", "theirs"]


class _Mood(enum.Enum):
    CALM = "calm"
    CROSS = "cross"


@dataclasses.dataclass(frozen=True)
class _Pose:
    """Where a thing is."""

    x: float
    y: float
    seen: bool


@dataclasses.dataclass(frozen=True)
class _Thing:
    """A thing with a new field."""

    name: str
    mood: _Mood
    poses: tuple[_Pose, ...]
    by_id: dict[int, _Pose]
    added_m: float | None = dataclasses.field(default=None, metadata={"doc": "a field added later"})


def test_a_declared_type_is_its_schema_its_file_form_and_its_reader_at_once() -> None:
    """The codec of a dataclass nobody wrote a schema, writer or reader for: a new field is in
    all of them, values of another type are refused, and the compact form reads back."""
    import dataclasses as dc

    from workbench.recording.codec import DeclarationError, codec_for

    Thing, Pose, Mood = _Thing, _Pose, _Mood
    codec = codec_for(Thing)
    assert codec.schema["properties"]["added_m"] == {"type": ["number", "null"], "description": "a field added later"}
    assert codec.schema["description"] == "A thing with a new field."
    thing = Thing("a", Mood.CROSS, (Pose(1.0, 2.0, True), Pose(0.1234567, 0.0, False)), {3: Pose(4.0, 5.0, True)}, 7.5)
    data = json.loads(json.dumps(codec.to_json(thing)))
    assert data["added_m"] == 7.5 and data["mood"] == "cross" and data["by_id"]["3"]["x"] == 4.0
    check_schema(data, codec.schema, "thing")
    assert codec.from_json(data) == thing
    # Kept in memory: floats to 6 decimals, everything else as it was.
    back = codec.unpack(codec.pack(thing))
    assert back.poses[1].x == 0.123457 and back.poses[1].seen is False and back.mood is Mood.CROSS
    assert dc.replace(back, poses=thing.poses) == thing
    # A file written before the field existed reads with its default.
    del data["added_m"]
    assert codec.from_json(data).added_m is None
    with pytest.raises(DeclarationError, match=r"poses\.\[1\]\.x: '1' \(str\) is not a float"):
        codec.to_json(dc.replace(thing, poses=(thing.poses[0], Pose("1", 2.0, True))))
    with pytest.raises(DeclarationError, match="mood"):
        codec.to_json(dc.replace(thing, mood="cross"))


def test_recording_does_not_change_the_run(ws) -> None:
    plain = new_session(ws, vision=VisionPreset.REALISTIC)
    result = plain.run_to_end()
    session, _ = recorded_run(ws, vision=VisionPreset.REALISTIC)
    assert session.run_to_end() == result
    assert (session.ball.x, session.robot_list[0].x) == (plain.ball.x, plain.robot_list[0].x)


def test_a_snapshot_can_be_taken_and_saved_from_another_thread(ws, tmp_path: Path) -> None:
    import threading

    session = new_session(ws)
    recorder = Recorder().attach(session)
    session.step()
    errors: list[BaseException] = []
    lengths: list[int] = []

    def reader() -> None:
        try:
            for _ in range(100):
                snap = recorder.take()
                lengths.append(len(snap))
                snap.frame(-1)
                snap.markers()
            recorder.save(tmp_path / "while-running.mcap")
        except BaseException as exc:  # noqa: BLE001 - reported below
            errors.append(exc)

    thread = threading.Thread(target=reader)
    thread.start()
    while session.outcome is None:
        session.step()
    thread.join(timeout=60)
    assert not thread.is_alive() and errors == []
    assert lengths == sorted(lengths) and len(load_recording(tmp_path / "while-running.mcap")) >= 1


# ----- what a frame holds once: code versions, paths -----------------------------------


def _reload_probe(ws, session: Session, target: str) -> None:
    """Save a new version of the probe skill and swap it in at the next frame (as the server does)."""
    from workbench.runtime.code_reload import CodeReloader, apply_code_change

    path = ws.skills_dir / "probe.py"
    path.write_text(PROBE.replace("self.target = (float(target[0]), float(target[1]))", target))
    change = CodeReloader(ws).prepare([path])
    assert "probe" in change.loaded, change.problems
    session.submit(lambda: apply_code_change(session, change))


def _file_rows(path: Path) -> list[dict]:
    """Every skill row of a file, as written (JSON), in frame order."""
    from mcap.reader import make_reader

    rows = []
    with path.open("rb") as stream:
        for _, channel, message in make_reader(stream).iter_messages():
            if channel.topic == "/skills":
                rows += [row for robot in json.loads(message.data)["skills"].values() for row in robot]
    return rows


def test_each_skill_row_says_its_code_version_after_a_reload_read_back_from_a_file(ws, tmp_path: Path,
                                                                                   monkeypatch) -> None:
    """The code version is written once per change (a robot's first row of the skill, the row
    after a reload), and every frame read back, from memory, a file, or a file with the version
    in every row (as files were written before), says which code each skill ran."""
    from workbench.recording import mcap
    from workbench.workspace import code_version

    session = new_session(ws)
    recorder = Recorder(max_duration_s=0.25).attach(session)  # 15 frames: the first ones are dropped
    old = code_version(type(session.assigned_skill(0))).label()
    for _ in range(20):
        session.step()
    _reload_probe(ws, session, "self.target = (float(target[0]), float(target[1])) if target else (0.0, 0.0)")
    for _ in range(5):
        session.step()
    new = code_version(type(session.assigned_skill(0))).label()
    assert new != old and len(recorder) == 15
    codes = [recorder.frame(i).skill(0, "probe").code for i in range(len(recorder))]
    assert codes == [old] * 10 + [new] * 5  # the oldest frame kept still says its code

    path = recorder.save(tmp_path / "reload.mcap")
    written = [row.get("code") for row in _file_rows(path)]
    assert written == [old] + [None] * 9 + [new] + [None] * 4  # once, then where it changed
    loaded = load_recording(path)
    assert [loaded.frame(i).skill(0, "probe").code for i in range(len(loaded))] == codes
    assert [loaded.frame(i) for i in range(len(loaded))] == [recorder.frame(i) for i in range(len(recorder))]

    monkeypatch.setattr(mcap, "_leave_out_held", lambda skills, written: None)  # the version in every row
    every = recorder.save(tmp_path / "every-row.mcap")
    assert [row["code"] for row in _file_rows(every)] == codes
    assert [f.skill(0, "probe").code for f in load_recording(every).frames()] == codes


def test_a_path_holds_what_follows_the_seen_position(ws) -> None:
    """A planned path leaves out where the robot was seen (the frame's vision has it); the live
    frame and the recorded one hold the same."""
    from workbench.recording import live_frame

    session = new_session(ws)
    recorder = Recorder().attach(session)
    for _ in range(10):
        session.step()
    frame = recorder.frame(-1)
    assert frame == live_frame(session)._replace(index=frame.index)
    seen = frame.vision.ours[0]
    route = session.navigation.path((Team.OURS, 0))
    assert close(route[0][0], seen.x) and close(route[0][1], seen.y)
    assert [(p.x, p.y) for p in frame.paths[0]] == [(round(x, 6), round(y, 6)) for x, y in route[1:]]
    assert set(frame.paths) == set(frame.destinations)


# ----- the ring buffer and the history API ---------------------------------------------


def test_the_ring_buffer_drops_the_oldest_frames(ws) -> None:
    session = new_session(ws)
    recorder = Recorder(max_duration_s=0.5).attach(session)
    for _ in range(100):
        session.step()
    assert recorder.capacity == 30 and len(recorder) == 30
    assert [recorder.frame_number(i) for i in range(30)] == list(range(71, 101))
    assert recorder.frame(0).frame_number == 71 and recorder.frame(-1).frame_number == 100
    # The frustration onset at 0.5 s (frame 31) was dropped with its frame.
    assert recorder.markers(MarkerKind.FRUSTRATED) == []
    assert recorder.index_of_time(0.0) == 0 and recorder.index_of_time(99.0) == 29
    assert recorder.index_of_time(recorder.time_s(12) + 0.001) == 12
    assert recorder.index_of_frame_number(80) == 9 and recorder.index_of_frame_number(5) is None
    with pytest.raises(IndexError):
        recorder.frame(30)


def test_a_reset_starts_a_new_recording_and_keeps_the_last_one(ws) -> None:
    session = new_session(ws)
    recorder = Recorder().attach(session)
    for _ in range(20):
        session.step()
    session.reset(7)
    for _ in range(5):
        session.step()
    assert len(recorder) == 5 and recorder.meta.seed == 7 and recorder.frame(0).frame_number == 1
    assert recorder.previous is not None and len(recorder.previous) == 20 and recorder.previous.meta.seed == 4


def test_a_recorder_follows_the_session_it_was_last_attached_to(ws) -> None:
    first, second = new_session(ws), new_session(ws, seed=9)
    recorder = Recorder().attach(first).attach(first)  # twice: still one listener
    for _ in range(10):
        first.step()
    assert len(recorder) == 10
    recorder.attach(second)
    for _ in range(3):
        first.step()  # no longer followed
        second.step()
    assert len(recorder) == 3 and recorder.meta.seed == 9
    assert recorder.previous is not None and len(recorder.previous) == 10


# ----- markers --------------------------------------------------------------------------


def test_markers_for_frustration_outcome_and_param_changes(ws) -> None:
    session = new_session(ws)
    recorder = Recorder().attach(session)
    for _ in range(10):
        session.step()
    # A change from the browser: noted, then reloaded; it is marked once, not twice.
    params_file = ws.params_dir / "probe.yaml"
    params_file.write_text(PROBE_PARAMS.replace("speed_mps: 1.5", "speed_mps: 1.2"))
    recorder.note_param_change(params_file, "speed_mps", 1.5, 1.2)
    session.submit(lambda: session.reload_params(["probe"]))
    for _ in range(10):
        session.step()
    # An edit nobody noted (an editor, the file watcher): found at the reload.
    params_file.write_text(PROBE_PARAMS.replace("speed_mps: 1.5", "speed_mps: 1.1"))
    session.submit(lambda: session.reload_params(["probe"]))
    session.run_to_end()
    assert session.outcome is Outcome.SUCCESS

    changes = recorder.param_changes()
    assert [(Path(c.file).name, c.key, c.old, c.new, c.frame_number) for c in changes] == [
        ("probe.yaml", "speed_mps", 1.5, 1.2, 11),
        ("probe.yaml", "speed_mps", 1.2, 1.1, 21),
    ]
    kinds = [m.kind for m in recorder.markers()]
    assert kinds.count(MarkerKind.PARAM_CHANGE) == 2 and kinds.count(MarkerKind.RELOAD) == 2
    frustrated = recorder.markers(MarkerKind.FRUSTRATED)
    assert len(frustrated) == 1 and frustrated[0].robot_id == 0 and frustrated[0].skill == "probe"
    onset = recorder.frame(frustrated[0].index)
    assert onset.skill(0, "probe").last_evaluation is False
    assert recorder.frame(frustrated[0].index - 1).skill(0, "probe").last_evaluation is True
    assert onset.skill(0, "probe").frustrated_for_s == 0.0 and onset.vision.time_s == pytest.approx(0.5, abs=0.02)
    outcome = recorder.outcome_marker()
    assert outcome is not None and outcome.index == len(recorder) - 1 and outcome.label.startswith("success")

    # Stepping through markers, as a timeline's buttons do.
    assert recorder.next_marker(0, MarkerKind.PARAM_CHANGE).frame_number == 11
    assert recorder.next_marker(10, MarkerKind.PARAM_CHANGE).frame_number == 21
    assert recorder.previous_marker(len(recorder) - 1, MarkerKind.PARAM_CHANGE).frame_number == 21
    assert recorder.next_marker(0, MarkerKind.FRUSTRATED) == frustrated[0]
    assert recorder.next_marker(frustrated[0].index, MarkerKind.FRUSTRATED) is None
    both = recorder.next_marker(0, {MarkerKind.OUTCOME, MarkerKind.FRUSTRATED})
    assert both == frustrated[0]
    assert recorder.frame(recorder.index_of_frame_number(11)).param_changes[0].new == 1.2
    summary = recorder.summary()
    assert summary["markers"]["param_change"] == 2 and summary["outcome"].startswith("success")


# ----- run from here --------------------------------------------------------------------


def test_run_from_here_restores_the_world_and_continues_deterministically(ws, tmp_path: Path) -> None:
    _, recorder = recorded_run(ws)
    index = 40
    frame = recorder.frame(index)

    first = run_from_here(recorder, index, ws)
    assert first.frame_number == 0 and first.seed == 4
    for r in frame.robot_list:
        now = first.robots[(r.team, r.robot_id)]
        assert (now.x, now.y, now.vx, now.vy, now.omega) == (r.x, r.y, r.vx, r.vy, r.omega)
        assert now.heading == pytest.approx(r.heading, abs=1e-12)
    assert (first.ball.x, first.ball.y, first.ball.vx, first.ball.vy) == (
        frame.ball.x,
        frame.ball.y,
        frame.ball.vx,
        frame.ball.vy,
    )
    assert first.destinations[1].x == frame.destinations[1].x  # the idle robot holds where it was told to

    def run(session: Session) -> list:
        rec = Recorder().attach(session)
        session.run_to_end()
        return [rec.frame(i) for i in range(len(rec))]

    a = run(first)
    b = run(run_from_here(recorder, index, ws))
    assert a == b and a[-1].outcome is not None
    # The moving robot keeps moving: its first restored frame starts from the recorded velocity.
    start, after = frame.robot(Team.OURS, 0), a[0].robot(Team.OURS, 0)
    assert math.hypot(after.x - start.x, after.y - start.y) > 0.0
    # From the saved file: the same run (the history holds exactly what the file holds).
    loaded = load_recording(recorder.save(tmp_path / "run.mcap"))
    assert run(run_from_here(loaded, index, ws)) == a


def test_run_from_here_with_the_current_params(ws) -> None:
    _, recorder = recorded_run(ws)
    (ws.params_dir / "probe.yaml").write_text(PROBE_PARAMS.replace("speed_mps: 1.5", "speed_mps: 0.7"))
    session = run_from_here(recorder, 10, ws)
    assert session.params_in_use()["probe"]["speed_mps"] == 0.7


def test_run_from_here_reports_a_missing_play(ws) -> None:
    _, recorder = recorded_run(ws)
    (ws.plays_dir / "probe.yaml").unlink()
    with pytest.raises(RecordingError, match="not in"):
        run_from_here(recorder, 10, ws)


# ----- bad files ------------------------------------------------------------------------


@pytest.fixture
def saved(ws, tmp_path: Path) -> Path:
    _, recorder = recorded_run(ws)
    return recorder.save(tmp_path / "good.mcap")


@pytest.mark.parametrize("keep", [0.5, 0.9, -20, 40, 8, 3])
def test_a_truncated_file_is_reported_not_crashed_on(saved: Path, tmp_path: Path, keep: float) -> None:
    data = saved.read_bytes()
    n = int(len(data) * keep) if isinstance(keep, float) else (len(data) + keep if keep < 0 else keep)
    bad = tmp_path / "truncated.mcap"
    bad.write_bytes(data[:n])
    with pytest.raises(RecordingError) as info:
        load_recording(bad)
    assert info.value.path == str(bad) and str(bad) in str(info.value)
    assert "truncated" in info.value.reason or "not an MCAP file" in info.value.reason


def test_a_damaged_chunk_is_reported(saved: Path, tmp_path: Path) -> None:
    from mcap.records import Chunk
    from mcap.stream_reader import StreamReader

    data = bytearray(saved.read_bytes())
    with saved.open("rb") as f:  # the middle of the first chunk's compressed frames
        reader = StreamReader(f, emit_chunks=True)
        end = next(f.tell() for record in reader.records if isinstance(record, Chunk))
    middle = end - 2000
    data[middle : middle + 64] = bytes(64)
    bad = tmp_path / "damaged.mcap"
    bad.write_bytes(bytes(data))
    with pytest.raises(RecordingError, match="damaged|truncated"):
        load_recording(bad)


def test_a_file_written_before_the_judged_fields_reads_them_as_their_defaults(workspace_factory, tmp_path) -> None:
    """Files from before the frame held what the validations judged (possession, goal, ball out,
    an opponent's kick, the skills' answers, the error count) still read, those fields empty."""
    from mcap.reader import make_reader

    from workbench.recording import mcap
    from workbench.recording.history import unpack_frame

    asks = PROBE_PLAY + "  - always: not_frustrated_longer_than\n    robot: 0\n    seconds: 60\n"
    _, recorder = recorded_run(workspace_factory({**FILES, "plays/probe.yaml": asks}))
    saved = recorder.save(tmp_path / "asks.mcap")

    judged = {"possession", "goal", "ball_out_of_field", "opponent_kicked", "answers", "errors"}
    with saved.open("rb") as f:
        messages = [(channel.topic, message.data) for _, channel, message in make_reader(f).iter_messages()]

    def before(data: bytes) -> bytes:
        return json.dumps({k: v for k, v in json.loads(data).items() if k not in judged}).encode()

    now, _ = mcap._read_frames(messages)
    old, _ = mcap._read_frames([(topic, before(data)) for topic, data in messages])
    assert len(old) == len(now) > 0
    last_now, last_old = unpack_frame(now[-1], 0), unpack_frame(old[-1], 0)
    assert last_now.answers[0].frustrated_for_s == 0.0 and last_now.robot_list  # the play asks its skill
    assert (last_old.possession, last_old.goal, last_old.answers, last_old.errors) == (None, None, {}, 0)
    assert last_old._replace(**{k: getattr(last_now, k) for k in judged}) == last_now


def test_a_foreign_file_is_reported(tmp_path: Path) -> None:
    text = tmp_path / "notes.mcap"
    text.write_text("these are not the frames you are looking for\n")
    with pytest.raises(RecordingError, match="not an MCAP file"):
        load_recording(text)
    # An MCAP file from another tool: valid, but not ours.
    from mcap.writer import Writer

    other = tmp_path / "other.mcap"
    with other.open("wb") as stream:
        writer = Writer(stream)
        writer.start()
        schema = writer.register_schema("x", "jsonschema", b'{"type": "object"}')
        channel = writer.register_channel("/x", "json", schema)
        writer.add_message(channel, 0, b"{}", 0)
        writer.finish()
    with pytest.raises(RecordingError, match="not a Skill Workbench recording"):
        load_recording(other)
    with pytest.raises(RecordingError, match="no such file"):
        load_recording(tmp_path / "missing.mcap")


def test_a_recording_from_a_newer_version_is_refused(ws, tmp_path: Path) -> None:
    _, recorder = recorded_run(ws)
    newer = recorder.take()
    future = Recording(
        dataclasses.replace(newer.meta, format_version=FORMAT_VERSION + 1, workbench_version="9.0.0"),
        newer._frames,
        newer._markers,
    )
    path = future.save(tmp_path / "future.mcap")
    with pytest.raises(RecordingError, match="newer") as info:
        load_recording(path)
    assert "9.0.0" in info.value.reason


def test_a_recording_from_an_older_format_is_refused_with_the_command_to_record_it_again(ws, tmp_path: Path) -> None:
    _, recorder = recorded_run(ws)
    now = recorder.take()
    old = Recording(dataclasses.replace(now.meta, format_version=FORMAT_VERSION - 1), now._frames, now._markers)
    path = old.save(tmp_path / "old.mcap")
    with pytest.raises(RecordingError, match="older") as info:
        load_recording(path)
    assert "record it again" in info.value.reason and "workbench run probe --seed 4" in info.value.reason


def test_a_value_of_another_type_than_declared_is_refused_when_written(workspace_factory, tmp_path: Path) -> None:
    """A skill that draws a text that is not a str: the file is not written, and the error
    names the frame, the topic and the field."""
    bad = workspace_factory({**FILES, "skills/probe.py": PROBE.replace('f"t={t:.2f}"', "42")}, name="bad")
    session = new_session(bad)
    recorder = Recorder().attach(session)
    for _ in range(3):
        session.step()
    assert recorder.frame(0).debug[0].texts[0].text == 42  # kept as drawn: refused when written
    target = tmp_path / "out" / "bad.mcap"
    with pytest.raises(RecordingError) as info:
        recorder.save(target)
    reason = info.value.reason
    assert "frame 1" in reason and "/debug" in reason and "texts" in reason and "42 (int) is not a str" in reason
    assert list(target.parent.iterdir()) == []  # nothing written, no temporary file left


# ----- the command line -----------------------------------------------------------------


def cli(*args: str) -> int:
    try:
        return main(list(args))
    except SystemExit as exc:
        return int(exc.code)


def test_run_record_writes_every_trial_and_replay_summarizes_it(ws, tmp_path: Path, capsys) -> None:
    out = tmp_path / "recordings"
    assert cli("run", "probe", "--workspace", str(ws.root), "--trials", "2", "--seed", "4", "--record", str(out)) == 0
    files = sorted(out.glob("*.mcap"))
    assert [f.name for f in files] == ["probe-seed4-success.mcap", "probe-seed5-success.mcap"]
    assert "2/2 succeeded" in capsys.readouterr().out
    assert len(load_recording(files[0])) > 0

    assert cli("replay", str(files[0]), "--workspace", str(ws.root), "--summary") == 0
    text = capsys.readouterr().out
    assert "play probe, seed 4" in text and "frames" in text and "outcome success" in text
    assert "markers:" in text and "frustrated" in text


def test_run_record_failures_writes_only_those_that_did_not_succeed(ws, tmp_path: Path, capsys) -> None:
    out = tmp_path / "failures"
    (ws.params_dir / "probe.yaml").write_text(PROBE_PARAMS.replace("speed_mps: 1.5", "speed_mps: 0.1"))  # too slow
    args = ("run", "probe", "--workspace", str(ws.root), "--trials", "2", "--json", "--record-failures", str(out))
    assert cli(*args) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["outcomes"]["timeout"] == 2 and len(data["recordings"]) == 2
    assert sorted(p.name for p in out.glob("*.mcap")) == ["probe-seed0-timeout.mcap", "probe-seed1-timeout.mcap"]

    (ws.params_dir / "probe.yaml").write_text(PROBE_PARAMS)
    ok = tmp_path / "none"
    assert cli("run", "probe", "--workspace", str(ws.root), "--record-failures", str(ok)) == 0
    assert not list(ok.glob("*.mcap"))


def test_replay_of_a_bad_file_exits_2_with_one_clear_line(saved: Path, ws, tmp_path: Path, capsys) -> None:
    bad = tmp_path / "truncated.mcap"
    bad.write_bytes(saved.read_bytes()[: len(saved.read_bytes()) // 2])
    assert cli("replay", str(bad), "--workspace", str(ws.root)) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(bad) in err[0] and "truncated" in err[0]

    foreign = tmp_path / "foreign.mcap"
    foreign.write_text("hello")
    assert cli("replay", str(foreign), "--workspace", str(ws.root)) == 2
    assert "not an MCAP file" in capsys.readouterr().err


def test_replay_of_a_recording_whose_play_is_missing_exits_2(saved: Path, workspace_factory, capsys) -> None:
    other = workspace_factory({"skills/probe.py": PROBE, "params/probe.yaml": PROBE_PARAMS}, name="other")
    assert cli("replay", str(saved), "--workspace", str(other.root), "--summary") == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "'probe' is not in" in err[0]


def test_a_kick_is_marked(repo_workspace) -> None:
    catalog = repo_workspace.skills()
    play = load_play(repo_workspace.play_file("simple_kick"), skill_names=set(catalog.classes))
    session = Session(repo_workspace, play, seed=0, catalog=catalog)
    recorder = Recorder().attach(session)
    session.run_to_end()
    kicks = recorder.markers(MarkerKind.KICK)
    if session.sim.last_kick is None:
        assert kicks == []
    else:
        (team, robot_id), _, _ = session.sim.last_kick
        assert kicks and kicks[-1].label.startswith(f"{team.value} {robot_id} ")


_REPO_WS = Workspace(Path(__file__).resolve().parents[2])
_ROUND_TRIP_FRAMES = 150  # 2.5 s: past the kicks, passes and first contacts of every play


@pytest.mark.parametrize("vision", [VisionPreset.PERFECT, VisionPreset.REALISTIC], ids=lambda v: v.value)
@pytest.mark.parametrize("play_name", _REPO_WS.play_names())
def test_every_play_records_and_reloads_in_every_vision_preset(play_name: str, vision: VisionPreset,
                                                               tmp_path: Path) -> None:
    """A short trial of each shipped play, recorded, saved, read back: every message matches its
    channel's declared schema (no value of another type slips through) and every frame reads back
    equal to the one recorded."""
    from mcap.reader import make_reader

    play = load_play(_REPO_WS.play_file(play_name), skill_names=set(_REPO_WS.skills().classes))
    session = Session(_REPO_WS, play, seed=3, vision=vision, catalog=_REPO_WS.skills())
    recorder = Recorder().attach(session)
    while session.outcome is None and session.frame_number < _ROUND_TRIP_FRAMES:
        session.step()
    path = recorder.save(tmp_path / f"{play_name}.mcap")
    loaded = load_recording(path)
    assert len(loaded) == len(recorder) == session.frame_number
    for i in range(len(recorder)):
        assert loaded.frame(i) == recorder.frame(i), f"frame {i} differs"
    with path.open("rb") as stream:
        for schema, channel, message in make_reader(stream).iter_messages():
            check_schema(json.loads(message.data), json.loads(schema.data), channel.topic)


def test_a_realistic_vision_frame_holds_plain_python_values(repo_workspace) -> None:
    play = load_play(repo_workspace.play_file("simple_screen"), skill_names=set(repo_workspace.skills().classes))
    session = Session(repo_workspace, play, seed=5, vision=VisionPreset.REALISTIC)
    for _ in range(30):
        session.step()
    frame = session.vision.current
    for obs in (frame.ball, *frame.ours.values(), *frame.theirs.values()):
        values = [getattr(obs, k) for k in ("x", "y", "vx", "vy")]
        assert all(type(v) is float for v in values), values
        assert type(obs.seen) is bool
    assert all(type(v.holds) is bool for v in session.validation_status)


def test_run_record_with_realistic_vision_writes_every_trial(workspace_factory, tmp_path: Path, capsys) -> None:
    """The command of issue 19 (it crashed with a numpy bool in the validations), on the repo's
    simple_screen with a timeout near its median time, so that some trials fail."""
    from helpers import REPO, repo_skill_files

    play = (REPO / "plays" / "simple_screen.yaml").read_text().replace("timeout_s: 8", "timeout_s: 3.2")
    assert "timeout_s: 3.2" in play
    ws = workspace_factory({**repo_skill_files("simple_screen"), "plays/simple_screen.yaml": play})
    out = tmp_path / "rec"
    assert cli("run", "simple_screen", "--trials", "6", "--seed", "5", "--vision", "realistic",
               "--record", str(out), "--workspace", str(ws.root)) in (0, 1)
    files = sorted(out.glob("simple_screen-seed*.mcap"))
    assert len(files) == 6
    assert all(len(load_recording(f)) > 0 for f in files)
    capsys.readouterr()
    only = tmp_path / "failures"
    assert cli("run", "simple_screen", "--trials", "6", "--seed", "5", "--vision", "realistic",
               "--record-failures", str(only), "--workspace", str(ws.root)) in (0, 1)
    failed = [f.name for f in files if "-failure" in f.name or "-timeout" in f.name]
    assert failed and sorted(f.name for f in only.glob("*.mcap")) == failed


def test_a_recording_path_that_is_a_fifo_is_refused_unopened(tmp_path: Path) -> None:
    import os

    fifo = tmp_path / "run.mcap"
    os.mkfifo(fifo)
    with pytest.raises(RecordingError, match="not a regular file"):
        load_recording(fifo)  # opening a FIFO would wait for a writer forever


def test_a_recording_that_unpacks_to_more_than_the_bound_is_refused(saved: Path, monkeypatch) -> None:
    """A zstd bomb: a small file whose chunks declare (and unpack to) a huge size."""
    import workbench.recording.mcap as mcap_io

    monkeypatch.setattr(mcap_io, "MAX_UNPACKED_BYTES", 1000)  # a bound the good file passes 1000 times over
    with pytest.raises(RecordingError, match="unpacks to more than"):
        load_recording(saved)


def test_deeply_nested_json_in_a_recording_is_reported(saved: Path, tmp_path: Path) -> None:
    from mcap.reader import make_reader
    from mcap.writer import Writer

    bad = tmp_path / "nested.mcap"
    with saved.open("rb") as src, bad.open("wb") as out:
        reader = make_reader(src)
        writer = Writer(out)
        writer.start(profile="skill-workbench", library="test")
        for m in reader.iter_metadata():
            writer.add_metadata(m.name, dict(m.metadata))
        ids: dict[str, int] = {}
        for schema, channel, message in reader.iter_messages():
            if channel.topic not in ids:
                sid = writer.register_schema(schema.name, schema.encoding, schema.data)
                ids[channel.topic] = writer.register_channel(channel.topic, channel.message_encoding, sid)
            data = message.data
            if channel.topic == "/world":
                data = b"[" * 200_000 + b"]" * 200_000  # past any recursion limit
            writer.add_message(ids[channel.topic], message.log_time, data, message.publish_time)
        writer.finish()
    with pytest.raises(RecordingError) as info:
        load_recording(bad)
    assert "damaged recording" in str(info.value) or "damaged MCAP" in str(info.value)
