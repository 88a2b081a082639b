"""Every discovered skill and play, checked the same way (like gymnasium's check_env)."""

from __future__ import annotations

import ast
import dataclasses
import math
import re
from pathlib import Path

import pytest

from workbench.config.params import param_specs, read_yaml_mapping
from workbench.plays.play import load_play
from workbench.runtime.runner import Session
from workbench.runtime.skill import EventKind
from workbench.runtime.vision import VisionPreset
from workbench.workspace import Workspace

REPO = Path(__file__).resolve().parents[2]
WORKSPACE = Workspace(REPO)
CATALOG = WORKSPACE.skills()
SKILLS = sorted(CATALOG.classes)
PLAYS = WORKSPACE.play_names()


def test_every_skill_file_loads() -> None:
    assert CATALOG.problems == []
    assert {"move_to_ball", "intercept_ball", "simple_kick", "dribble_point"} <= set(SKILLS)


@pytest.mark.parametrize("name", SKILLS)
def test_params_schema_is_documented_and_file_validates(name: str) -> None:
    cls = CATALOG.classes[name]
    assert cls.Params is not None, f"{name} declares no Params"
    assert dataclasses.is_dataclass(cls.Params) and cls.Params.__dataclass_params__.frozen
    for spec in param_specs(cls.Params):
        assert spec.doc, f"{name}.{spec.name} has no doc"
        if spec.type in (int, float):
            assert spec.min is not None and spec.max is not None, f"{name}.{spec.name} has no bounds"
    from workbench.runtime.skill_set import ParamSource

    ParamSource(WORKSPACE.params_dir).load(name, cls.Params)  # raises on any problem


@pytest.mark.parametrize("name", SKILLS)
def test_every_params_value_has_a_comment(name: str) -> None:
    path = WORKSPACE.params_dir / f"{name}.yaml"
    lines = path.read_text().splitlines()
    for key, (_, node) in read_yaml_mapping(path).items():
        line = lines[node.start_mark.line]
        assert re.search(r"#\s*\S", line), f"{path.name}: {key} has no comment saying what it does"


def _speed_idioms(source: str) -> list[str]:
    """Where a skill file binds a math function or one of its own Enum members to a name (the
    Python 3.11 speed idioms skills must not teach): a textbook skill writes ``math.atan2`` and
    ``State.GET_BALL`` where it uses them."""
    tree = ast.parse(source)
    enums = {
        node.name
        for node in tree.body
        if isinstance(node, ast.ClassDef) and any(ast.unparse(b).endswith("Enum") for b in node.bases)
    }

    def bound(value: ast.expr | None, *, enum_members: bool, unpacked: bool = True) -> bool:
        # A tuple bound to one name is a named group (``JUKING = (State.FAKE, ...)``), not a binding.
        values = value.elts if isinstance(value, ast.Tuple) and unpacked else [value]
        for v in values:
            if isinstance(v, ast.Attribute) and isinstance(v.value, ast.Name):
                if v.value.id == "math" and callable(getattr(math, v.attr, None)):
                    return True
                if enum_members and v.value.id in enums:
                    return True
        return False

    found = []
    top_level = {id(node) for node in tree.body}
    for node in ast.walk(tree):
        if isinstance(node, ast.Assign | ast.AnnAssign):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            unpacked = any(isinstance(t, ast.Tuple) for t in targets)
            if bound(node.value, enum_members=id(node) in top_level, unpacked=unpacked):
                found.append(f"line {node.lineno}: {ast.unparse(node)}")
        elif isinstance(node, ast.arguments):
            for default in [*node.defaults, *node.kw_defaults]:
                if bound(default, enum_members=True):
                    found.append(f"line {default.lineno}: default {ast.unparse(default)}")
    return found


def test_the_speed_idiom_check_finds_bound_names() -> None:
    source = """
import enum, math
class State(enum.Enum):
    A = "a"
_A = State.A
GROUP = (State.A,)
_atan2, _hypot = math.atan2, math.hypot
def f(x, sqrt=math.sqrt):
    cos = math.cos
    return math.pi
"""
    assert len(_speed_idioms(source)) == 4


@pytest.mark.parametrize("name", SKILLS)
def test_skills_bind_no_math_functions_or_enum_members_to_names(name: str) -> None:
    source = (WORKSPACE.root / "skills" / f"{name}.py").read_text()
    assert _speed_idioms(source) == []


@pytest.mark.parametrize("name", SKILLS)
def test_every_skill_has_a_play(name: str) -> None:
    skills_with_plays = {load_play(WORKSPACE.play_file(p)).skill for p in PLAYS}
    assert name in skills_with_plays


def world_snapshot(session: Session) -> tuple:
    b = session.sim.ball()
    robots = tuple((r.team, r.robot_id, r.x, r.y, r.heading, r.vx, r.vy, r.omega) for r in session.sim.robots())
    return (b.x, b.y, b.z, b.vx, b.vy, b.vz, robots, session.outcome, session.frame_number)


@pytest.mark.parametrize("vision", list(VisionPreset), ids=lambda v: v.value)
@pytest.mark.parametrize("play_name", PLAYS)
def test_a_seeded_run_is_deterministic(play_name: str, vision: VisionPreset) -> None:
    play = load_play(WORKSPACE.play_file(play_name), skill_names=set(SKILLS))
    snapshots = []
    for _ in range(2):
        session = Session(WORKSPACE, play, seed=11, vision=vision, catalog=CATALOG)
        for _ in range(90):
            session.step()
        snapshots.append(world_snapshot(session))
    assert snapshots[0] == snapshots[1]


@pytest.mark.parametrize("play_name", PLAYS)
def test_nested_skills_execute_at_most_once_a_frame(play_name: str) -> None:
    play = load_play(WORKSPACE.play_file(play_name), skill_names=set(SKILLS))
    session = Session(WORKSPACE, play, seed=5, catalog=CATALOG)
    counts: dict[tuple[int, str], int] = {}
    for robot_id, skill_set in session.skill_sets.items():
        for skill_name, skill in skill_set.skills.items():
            original = skill.execute

            def counting(original=original, key=(robot_id, skill_name)) -> None:
                counts[key] = counts.get(key, 0) + 1
                original()

            skill.execute = counting  # type: ignore[method-assign]
    for _ in range(120):
        counts.clear()
        session.step()
        assert all(n == 1 for n in counts.values()), counts
        if session.outcome is not None:
            break
    assert not [e for e in session.events if e.kind is EventKind.SKILL_ERROR]
