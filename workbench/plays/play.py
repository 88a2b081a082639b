"""Skill plays: a setup, the skill under test, validations and a timeout (``plays/<name>.yaml``).

Wherever the setup takes a number, ``[lo, hi]`` draws it uniformly from the run's seed, so
one play file is a whole family of test situations. See ``plays/move_to_ball.yaml`` for a
commented example of every key.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from workbench.config.params import ParamsError, Problem, node_mapping, read_yaml_node
from workbench.model.system import SystemParams
from workbench.plays.validation import ARG_TYPES, KINDS, Mode, Validation

__all__ = ["Behaviour", "Play", "behaviour_keys", "load_play"]


class Behaviour(enum.Enum):
    """What an opponent robot does during a play."""

    STATIC = "static"  # stands still
    PATH = "path"  # drives its waypoints in a loop at speed_mps
    CHASE_BALL = "chase_ball"  # drives at the ball
    GOALIE = "goalie"  # on its goal line, following the ball's y
    BLOCK = "block"  # between the ball and its goal, distance_m from the ball
    KICK_TO = "kick_to"  # after wait_s, gets behind the ball and kicks it at target (a shot, a pass)
    HOLD_BALL = "hold_ball"  # takes the ball on its dribbler and keeps it, driving its path if it has one
    GUARD = "guard"  # holds the x it starts at, sliding across to stay between the ball and its goal


@dataclass(frozen=True, slots=True)
class Scalar:
    """A number, or a range drawn uniformly per run."""

    lo: float
    hi: float

    def draw(self, rng: np.random.Generator) -> float:
        return self.lo if self.lo == self.hi else float(rng.uniform(self.lo, self.hi))


@dataclass(frozen=True, slots=True)
class RobotSetup:
    robot_id: int
    x: Scalar
    y: Scalar
    heading_deg: Scalar | None  # None: face the ball
    skill: str | None = None  # ours only
    args: dict[str, Any] = field(default_factory=dict)
    behaviour: Behaviour = Behaviour.STATIC  # theirs only
    path: tuple[tuple[float, float], ...] = ()
    speed_mps: float = 1.0
    distance_m: float = 0.5
    target: tuple[Scalar, Scalar] | None = None  # kick_to
    kick_speed_mps: float = 4.0
    wait_s: float = 0.0
    velocity_mps: tuple[Scalar, Scalar] | None = None  # the velocity it starts with (global frame); None: at rest
    turn_rate_dps: Scalar | None = None  # the turn rate it starts with; None: not turning


@dataclass(frozen=True, slots=True)
class BallSetup:
    x: Scalar
    y: Scalar
    speed_mps: Scalar
    direction_deg: Scalar | None  # heading of the velocity; None: toward ``toward``
    toward: tuple[Scalar, Scalar] | None
    height_m: Scalar = Scalar(0.0, 0.0)  # of its bottom above the carpet (a chip in flight)
    vertical_speed_mps: Scalar = Scalar(0.0, 0.0)  # upward


def _start_motion(r: _Reader, m: dict[str, tuple[Any, yaml.Node]], key: str) -> dict[str, Any]:
    """A robot's optional starting motion: ``velocity_mps: [vx, vy]`` and ``turn_rate_dps``."""
    out: dict[str, Any] = {}
    if "velocity_mps" in m:
        out["velocity_mps"] = r.point(*m["velocity_mps"], f"{key}.velocity_mps", ranges=True)
    if "turn_rate_dps" in m:
        out["turn_rate_dps"] = r.scalar(*m["turn_rate_dps"], f"{key}.turn_rate_dps")
    return out


@dataclass(frozen=True, slots=True)
class Play:
    name: str
    file: Path
    description: str
    skill: str
    division: str | None
    timeout_s: float
    ball: BallSetup
    ours: tuple[RobotSetup, ...]
    theirs: tuple[RobotSetup, ...]
    params: dict[str, dict[str, Any]]
    validations: tuple[Validation, ...]


# A skill play tests one skill for seconds; an hour of simulated time is a typo (and, with a
# validation that never holds, a run that seems to hang).
MAX_TIMEOUT_S = 3600.0


def _finite(value: Any) -> float | None:
    """``value`` as a finite float, or None (not a number, a bool, NaN, infinite, beyond ±2^53)."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        return None
    if isinstance(value, int) and not -(2**53) <= value <= 2**53:
        return None
    got = float(value)
    return got if math.isfinite(got) else None


class _Reader:
    """Walks YAML nodes, collecting every problem with its key and line."""

    def __init__(self, file: str) -> None:
        self.file = file
        self.problems: list[Problem] = []

    def fail(self, key: str, message: str, node: yaml.Node | None) -> None:
        line = node.start_mark.line + 1 if node is not None else None
        self.problems.append(Problem(self.file, message, key=key, line=line))

    def mapping(
        self, node: yaml.Node, key: str, *, required: set[str], optional: set[str]
    ) -> dict[str, tuple[Any, yaml.Node]] | None:
        try:
            m = node_mapping(node, file=self.file, key=key)
        except ParamsError as exc:
            self.problems.extend(exc.problems)
            return None
        for k, (_, n) in m.items():
            if k not in required | optional:
                allowed = ", ".join(sorted(required | optional))
                self.fail(f"{key}.{k}" if key else k, f"unknown key (allowed: {allowed})", n)
        for k in sorted(required - m.keys()):
            self.fail(f"{key}.{k}" if key else k, "missing key", node)
        return m

    def unknown_skill(self, name: str, known: set[str] | None) -> str:
        """What to say of a skill name the workspace's skills do not have: its file may be there
        and fail to import (a syntax error), which is not the same as no such skill."""
        if (Path(self.file).parent.parent / "skills" / f"{name}.py").is_file():
            return f"skills/{name}.py does not load (its error: `workbench check`)"
        return f"no skill {name!r} in skills/" + (f" (known: {', '.join(sorted(known))})" if known else "")

    def number(self, value: Any, node: yaml.Node, key: str, *, lo: float = -math.inf) -> float | None:
        """A finite number (at least ``lo``), else None and a problem naming ``key`` and its line."""
        got = _finite(value)
        if got is None or got < lo:
            shown = repr(value) if len(repr(value)) <= 40 else repr(value)[:37] + "..."
            self.fail(key, f"got {shown}, expected a number" + (f" >= {lo}" if lo > -math.inf else "") + ", finite",
                      node)
            return None
        return got

    def scalar(self, value: Any, node: yaml.Node, key: str) -> Scalar:
        """A number or a [lo, hi] range."""
        if isinstance(value, list):
            ends = [_finite(v) for v in value]
            if len(ends) == 2 and ends[0] is not None and ends[1] is not None and ends[0] <= ends[1]:
                return Scalar(ends[0], ends[1])
            self.fail(key, f"got {value!r}, expected a number or a range [lo, hi] with lo <= hi (finite numbers)",
                      node)
            return Scalar(0.0, 0.0)
        v = self.number(value, node, key)
        return Scalar(v or 0.0, v or 0.0)

    def point(self, value: Any, node: yaml.Node, key: str, *, ranges: bool) -> tuple[Scalar, Scalar]:
        if not isinstance(value, list) or len(value) != 2:
            self.fail(key, f"got {value!r}, expected a point [x, y]", node)
            return (Scalar(0, 0), Scalar(0, 0))
        items = node.value if isinstance(node, yaml.SequenceNode) else [node, node]
        x, y = (self.scalar(v, n, f"{key}[{i}]") for i, (v, n) in enumerate(zip(value, items, strict=True)))
        if not ranges and (x.lo != x.hi or y.lo != y.hi):
            self.fail(key, "expected fixed numbers here, not ranges", node)
        return (x, y)


def placement_problems(play: Play, system: SystemParams) -> list[Problem]:
    """Where the play puts the ball or a robot (any value of its ranges) outside the walls of
    ``system``'s field: a problem per key. The walls depend on the division, so this is checked
    when a play meets its field, not when it is read."""
    field = system.field
    limit_x, limit_y = field.wall_x_m, field.wall_y_m  # centres: a ball set against a wall is fine
    problems = []
    places = [("ball.position", play.ball.x, play.ball.y)]
    for team, robots in (("ours", play.ours), ("theirs", play.theirs)):
        places += [(f"{team}[{i}].position", r.x, r.y) for i, r in enumerate(robots)]
    for key, x, y in places:
        if max(abs(x.lo), abs(x.hi)) > limit_x or max(abs(y.lo), abs(y.hi)) > limit_y:
            shown = f"x {x.lo:g}..{x.hi:g}, y {y.lo:g}..{y.hi:g}"
            problems.append(Problem(str(play.file), f"{shown} is outside the walls of division {system.division}: "
                                    f"expected |x| <= {limit_x:g} and |y| <= {limit_y:g}", key=key))
    return problems


def load_play(path: Path, *, skill_names: set[str] | None = None) -> Play:
    """Read and check a play file; ParamsError listing every problem if it is not usable.

    ``skill_names`` (the discovered skills), when given, is used to check skill references.
    """
    r = _Reader(str(path))
    root = read_yaml_node(path)
    if root is None:
        raise ParamsError([Problem(str(path), "empty play file")])
    m = r.mapping(
        root,
        "",
        required={"skill", "timeout_s", "ball", "ours", "validations"},
        optional={"description", "division", "theirs", "params"},
    )
    if m is None:
        raise ParamsError(r.problems)

    def get(key: str) -> tuple[Any, yaml.Node | None]:
        return m.get(key, (None, None))

    skill, skill_node = get("skill")
    if skill is not None and not isinstance(skill, str):
        r.fail("skill", f"got {skill!r}, expected a skill name", skill_node)
    elif skill_names is not None and skill is not None and skill not in skill_names:
        r.fail("skill", r.unknown_skill(skill, skill_names), skill_node)
    division, division_node = get("division")
    if division is not None and division not in ("A", "B"):
        r.fail("division", f"got {division!r}, expected A or B", division_node)
    timeout_value, timeout_node = get("timeout_s")
    timeout_s = 0.0
    if timeout_node is not None:
        timeout_s = r.number(timeout_value, timeout_node, "timeout_s", lo=0.01) or 0.0
        if timeout_s > MAX_TIMEOUT_S:
            r.fail("timeout_s", f"got {timeout_s:g}, expected at most {MAX_TIMEOUT_S:g} s (a skill play is short)",
                   timeout_node)

    ball = _ball(r, *get("ball")) if "ball" in m else None
    ours = _robots(r, *get("ours"), "ours", skill_names) if "ours" in m else ()
    theirs = _robots(r, *get("theirs"), "theirs", skill_names) if "theirs" in m else ()
    params = _params(r, *get("params"), skill_names) if "params" in m else {}
    validations = _validations(r, *get("validations"), {s.robot_id for s in ours}) if "validations" in m else ()
    if r.problems:
        raise ParamsError(r.problems)
    assert ball is not None
    return Play(
        name=path.stem,
        file=path,
        description=str(get("description")[0] or ""),
        skill=skill,
        division=division,
        timeout_s=timeout_s,
        ball=ball,
        ours=ours,
        theirs=theirs,
        params=params,
        validations=validations,
    )


def _ball(r: _Reader, _: Any, node: yaml.Node) -> BallSetup | None:
    m = r.mapping(node, "ball", required={"position"},
                  optional={"speed_mps", "direction_deg", "toward", "height_m", "vertical_speed_mps"})
    if m is None:
        return None
    x, y = r.point(*m["position"], "ball.position", ranges=True) if "position" in m else (Scalar(0, 0),) * 2
    speed = r.scalar(*m["speed_mps"], "ball.speed_mps") if "speed_mps" in m else Scalar(0, 0)
    direction = r.scalar(*m["direction_deg"], "ball.direction_deg") if "direction_deg" in m else None
    toward = r.point(*m["toward"], "ball.toward", ranges=True) if "toward" in m else None
    if direction is not None and toward is not None:
        r.fail("ball", "give direction_deg or toward, not both", node)
    if speed.hi > 0 and direction is None and toward is None:
        r.fail("ball", "a moving ball needs direction_deg or toward", node)
    height = r.scalar(*m["height_m"], "ball.height_m") if "height_m" in m else Scalar(0.0, 0.0)
    if height.lo < 0:
        r.fail("ball.height_m", f"got {height.lo:g}, expected a height >= 0", m["height_m"][1])
    rise = r.scalar(*m["vertical_speed_mps"], "ball.vertical_speed_mps") if "vertical_speed_mps" in m else Scalar(0, 0)
    return BallSetup(x, y, speed, direction, toward, height, rise)


def _robots(r: _Reader, value: Any, node: yaml.Node, team: str, skill_names: set[str] | None) -> tuple[RobotSetup, ...]:
    if not isinstance(value, list):
        r.fail(team, "expected a list of robots", node)
        return ()
    out = []
    seen: set[int] = set()
    ours = team == "ours"
    required = {"id", "position"}
    optional = (
        {"heading_deg", "skill", "args", "velocity_mps", "turn_rate_dps"}
        if ours
        else {"heading_deg", "behaviour", "path", "speed_mps", "distance_m", "target", "kick_speed_mps", "wait_s",
              "velocity_mps", "turn_rate_dps"}
    )
    for i, item in enumerate(node.value):
        key = f"{team}[{i}]"
        m = r.mapping(item, key, required=required, optional=optional)
        if m is None or "id" not in m:
            continue
        rid, rid_node = m["id"]
        if isinstance(rid, bool) or not isinstance(rid, int) or rid < 0:
            r.fail(f"{key}.id", f"got {rid!r}, expected a robot id >= 0", rid_node)
            continue
        if rid in seen:
            r.fail(f"{key}.id", f"robot id {rid} appears twice", rid_node)
        seen.add(rid)
        x, y = r.point(*m["position"], f"{key}.position", ranges=True) if "position" in m else (Scalar(0, 0),) * 2
        heading = r.scalar(*m["heading_deg"], f"{key}.heading_deg") if "heading_deg" in m else None
        setup = RobotSetup(rid, x, y, heading)
        if ours:
            skill, skill_node = m.get("skill", (None, None))
            if skill is not None and (
                not isinstance(skill, str) or (skill_names is not None and skill not in skill_names)
            ):
                r.fail(f"{key}.skill", r.unknown_skill(skill, None), skill_node)
            args, args_node = m.get("args", ({}, None))
            if not isinstance(args, dict):
                r.fail(f"{key}.args", f"got {args!r}, expected a mapping of the skill's arguments", args_node)
                args = {}
            setup = RobotSetup(rid, x, y, heading, skill=skill, args=args, **_start_motion(r, m, key))
        else:
            beh_value, beh_node = m.get("behaviour", ("static", None))
            try:
                behaviour = Behaviour(beh_value)
            except ValueError:
                allowed = ", ".join(b.value for b in Behaviour)
                r.fail(f"{key}.behaviour", f"got {beh_value!r}, expected one of {allowed}", beh_node)
                behaviour = Behaviour.STATIC
            path: list[tuple[float, float]] = []
            if "path" in m:
                pv, pn = m["path"]
                if not isinstance(pv, list) or not pv:
                    r.fail(f"{key}.path", "expected a list of points [x, y]", pn)
                else:
                    for j, (pt, ptn) in enumerate(zip(pv, pn.value, strict=True)):
                        px, py = r.point(pt, ptn, f"{key}.path[{j}]", ranges=False)
                        path.append((px.lo, py.lo))
            if behaviour is Behaviour.PATH and not path:
                r.fail(f"{key}.path", "behaviour 'path' needs a path", item)
            speed = r.number(*m["speed_mps"], f"{key}.speed_mps", lo=0.0) if "speed_mps" in m else 1.0
            dist = r.number(*m["distance_m"], f"{key}.distance_m", lo=0.0) if "distance_m" in m else 0.5
            target = r.point(*m["target"], f"{key}.target", ranges=True) if "target" in m else None
            if behaviour is Behaviour.KICK_TO and target is None:
                r.fail(f"{key}.target", "behaviour 'kick_to' needs a target [x, y]", item)
            kick = r.number(*m["kick_speed_mps"], f"{key}.kick_speed_mps", lo=0.0) if "kick_speed_mps" in m else 4.0
            wait = r.number(*m["wait_s"], f"{key}.wait_s", lo=0.0) if "wait_s" in m else 0.0
            setup = RobotSetup(
                rid,
                x,
                y,
                heading,
                behaviour=behaviour,
                path=tuple(path),
                speed_mps=speed or 0.0,
                distance_m=dist or 0.0,
                target=target,
                kick_speed_mps=kick or 0.0,
                wait_s=wait or 0.0,
                **_start_motion(r, m, key),
            )
        out.append(setup)
    return tuple(out)


def _params(r: _Reader, value: Any, node: yaml.Node, skill_names: set[str] | None) -> dict[str, dict[str, Any]]:
    if not isinstance(value, dict) or not all(isinstance(v, dict) for v in value.values()):
        r.fail("params", "expected skill: {param: value} overrides", node)
        return {}
    if skill_names is not None:
        for name in value:
            if name not in skill_names:
                r.fail(f"params.{name}", r.unknown_skill(name, None), node)
    return {str(k): dict(v) for k, v in value.items()}


def _validations(r: _Reader, value: Any, node: yaml.Node, robot_ids: set[int]) -> tuple[Validation, ...]:
    if not isinstance(value, list) or not value:
        r.fail("validations", "expected a non-empty list", node)
        return ()
    out = []
    for i, item in enumerate(node.value):
        key = f"validations[{i}]"
        entry = value[i]
        if not isinstance(entry, dict):
            r.fail(key, "expected {eventually|always: kind, ...args}", item)
            continue
        modes = [m for m in Mode if m.value in entry]
        if len(modes) != 1:
            r.fail(key, "give exactly one of 'eventually: KIND' or 'always: KIND'", item)
            continue
        mode = modes[0]
        kind_name = entry[mode.value]
        kind = KINDS.get(kind_name)
        if kind is None:
            r.fail(f"{key}.{mode.value}", f"unknown validation {kind_name!r} (known: {', '.join(KINDS)})", item)
            continue
        args: dict[str, Any] = dict(kind.optional)
        hold_s = grace_s = 0.0
        timing = "hold_s" if mode is Mode.EVENTUALLY else "grace_s"  # how long it must hold / may lapse
        for arg, arg_value in entry.items():
            if arg == mode.value:
                continue
            if arg == timing:
                seconds = r.number(arg_value, item, f"{key}.{timing}", lo=0.0) or 0.0
                hold_s, grace_s = (seconds, 0.0) if mode is Mode.EVENTUALLY else (0.0, seconds)
                continue
            if arg not in kind.args and arg not in kind.optional:
                allowed = ", ".join([*kind.args, *kind.optional, timing])
                r.fail(f"{key}.{arg}", f"unknown argument of {kind_name} (allowed: {allowed})", item)
                continue
            args[arg] = _arg(r, kind.args.get(arg, "float"), arg_value, f"{key}.{arg}", item, robot_ids)
        for arg in kind.args:
            if arg not in entry:
                r.fail(f"{key}.{arg}", f"missing argument of {kind_name}: {ARG_TYPES[kind.args[arg]]}", item)
        out.append(Validation(mode, kind_name, args, hold_s, grace_s))
    return tuple(out)


def _arg(r: _Reader, kind: str, value: Any, key: str, node: yaml.Node, robot_ids: set[int]) -> Any:
    if kind == "robot":
        if value not in robot_ids or isinstance(value, bool):
            r.fail(key, f"got {value!r}, expected one of our robots' ids {sorted(robot_ids)}", node)
        return value
    if kind == "point":
        if (
            isinstance(value, list)
            and len(value) == 2
            and all(isinstance(v, int | float) and not isinstance(v, bool) for v in value)
        ):
            return (float(value[0]), float(value[1]))
        r.fail(key, f"got {value!r}, expected a point [x, y]", node)
        return (0.0, 0.0)
    if kind == "goal":
        if value not in ("ours", "theirs"):
            r.fail(key, f"got {value!r}, expected 'ours' or 'theirs'", node)
        return value
    return r.number(value, node, key) or 0.0


def behaviour_keys(setup: RobotSetup, target: tuple[float, float] | None = None) -> dict[str, Any]:
    """An opponent's behaviour as the play file's keys (``behaviour`` and its settings), with
    ``target`` (the point a kick_to drew) for its range: what a play written from a recorded
    frame gives an opponent that keeps the behaviour it had. Plain values only (JSON-ready)."""
    keys: dict[str, Any] = {"behaviour": setup.behaviour.value, "speed_mps": setup.speed_mps}
    match setup.behaviour:
        case Behaviour.PATH | Behaviour.HOLD_BALL if setup.path:
            keys["path"] = [[x, y] for x, y in setup.path]
        case Behaviour.BLOCK:
            keys["distance_m"] = setup.distance_m
        case Behaviour.KICK_TO if target is not None:
            keys.update(target=[target[0], target[1]], kick_speed_mps=setup.kick_speed_mps, wait_s=setup.wait_s)
    return keys
