"""The 3D field in the browser: the SSL field, robots, ball, destinations, debug drawing, validations.

Cheap by construction (FACTS.md): each team's robots are one batched mesh, every kind of
debug drawing is one node, and the live loop calls :meth:`FieldScene.update` once per shown
frame inside ``server.atomic()``. A write is skipped when its key (the value rounded, as
bytes) is the one sent last; the others go straight to viser's state, one update message a
node (``workbench.ui.viser_writes``: without viser's per-write casts and comparisons).

Interaction: drag the ball to move it, shift-drag it to shoot (direction and length of the
drag give the velocity); drag a robot to move it, shift-drag it to turn it. Every change
goes through the :class:`Interaction` the server hands in (which submits it to the Session).

Legibility: each tab opens on the whole field seen from (nearly) above, fitted to the part of
the window the panel leaves free (:mod:`workbench.ui.camera`); the View buttons switch to the
other presets (behind our goal, follow the ball) and back. Robots carry their id in their
team's ink, the ball a ring of constant screen size, and every overlay kind has its own
colour, listed in :data:`LEGEND` (shown under the buttons). Lighting is flat (ambient and a
hemisphere light, no environment map, no shadows): no light wedges on the carpet.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
import viser

from workbench.model.system import SystemParams
from workbench.model.world import Team
from workbench.plays.validation import Standing, failed_validation, standing, subject
from workbench.ui import camera
from workbench.ui.viser_writes import set_position, set_scene_props

if TYPE_CHECKING:
    from workbench.model.world import RobotState
    from workbench.runtime.frame import Frame

__all__ = ["ID_HEIGHT_FRAC", "LEGEND", "DrawOptions", "FieldScene", "Interaction", "legend_html", "parse_color"]

OURS_RGB = (40, 110, 235)
THEIRS_RGB = (245, 205, 30)
BALL_RGB = (255, 120, 0)
LINE_RGB = (245, 245, 245)
CARPET_RGB = (34, 110, 52)
RUNOFF_RGB = (28, 92, 44)
WALL_RGB = (70, 70, 78)
PASS_RGB = (30, 220, 80)
FAIL_RGB = (235, 40, 40)
DONE_RGB = (120, 255, 160)
UNJUDGED_RGB = (200, 200, 200)
PENDING_RGB = UNJUDGED_RGB  # an eventually that has not held yet: not a failure
DEST_RGB = (255, 255, 255)
DEST_DRIBBLE_RGB = (0, 230, 255)
DEST_KICK_RGB = (255, 60, 60)
PLANNED_PATH_RGB = (190, 120, 255)  # the planned path's colour (drawn by the navigation, when it plans one)
TRAJECTORY_RGB = (255, 170, 60)
BALL_MARKER_RGB = (255, 120, 0)
DEBUG_RGB = (255, 0, 255)  # a skill's debug drawing without a colour of its own
BALL_MARKER_PX = 26  # the ball's ring, across, at any zoom
ID_HEIGHT_FRAC = 1.1  # a robot's id digits, this many robot radii tall (12 px at the fitted Division B view)
TRAJECTORY_MAX_S = 4.0  # the ball's predicted path is drawn this far ahead at most

# What each colour on the field means (the legend under the View buttons): (name, rgb, meaning).
LEGEND: tuple[tuple[str, tuple[int, int, int], str], ...] = (
    ("our robots", OURS_RGB, "id in white, the arrow is the heading"),
    ("their robots", THEIRS_RGB, "id in black"),
    ("ball", BALL_MARKER_RGB, "the ring keeps its size on screen; a dark disk below it when airborne"),
    ("destination", DEST_RGB, "where a robot is sent (line from the robot; cyan: dribbling, red: kicking)"),
    ("planned path", PLANNED_PATH_RGB, "the route the navigation plans to the destination"),
    ("ball trajectory", TRAJECTORY_RGB, "where the ball rolls if nothing touches it"),
    ("debug drawing", DEBUG_RGB, "the skills' own points, lines, circles, text (their colours)"),
    ("validation holds", PASS_RGB, "light green once an eventually is done"),
    ("validation pending", PENDING_RGB, "an eventually that has not held yet"),
    ("validation fails", FAIL_RGB, "an always that broke; a red cross where the run failed"),
)


def legend_html() -> str:
    """The legend: a colour swatch and a few words for each kind of drawing."""
    rows = "".join(
        f'<div style="display:flex;gap:0.45em;align-items:baseline;margin:0.1em 0">'
        f'<span style="flex:none;display:inline-block;width:0.9em;height:0.9em;border:1px solid #888;'
        f'background:rgb{rgb}"></span><span><b>{name}</b> <span style="color:#666">{what}</span></span></div>'
        for name, rgb, what in LEGEND)
    return f'<div class="workbench-legend" style="font-size:0.8em;padding:0 0.75rem 0.5em">{rows}</div>'

_NAMED = {
    "magenta": (255, 0, 255),
    "yellow": (255, 235, 0),
    "cyan": (0, 230, 255),
    "orange": (255, 150, 0),
    "green": (0, 210, 60),
    "red": (240, 30, 30),
    "blue": (40, 90, 255),
    "white": (255, 255, 255),
    "black": (0, 0, 0),
    "gray": (150, 150, 150),
    "grey": (150, 150, 150),
    "purple": (160, 60, 220),
    "pink": (255, 120, 190),
    "lime": (160, 255, 0),
    "brown": (140, 80, 30),
}

_LINE_Z = 0.002
_VALIDATION_Z = 0.004
_DEBUG_Z = 0.008
_RING_Z = 0.01  # the ball's ring, above the carpet
_CIRCLE_SEGMENTS = 48
_SHOOT_GAIN_PER_S = 2.0  # a 1 m shift-drag shoots at 2 m/s
_UNSET = object()
_FOLLOWS_BALL = {"robot_near_ball", "ball_speed_below"}
_FOLLOWS_ROBOT = {"robot_faces_point", "robot_has_ball", "skill_finished", "not_frustrated_longer_than"}


_STANDING_RGB = {
    Standing.UNJUDGED: UNJUDGED_RGB, Standing.PENDING: PENDING_RGB, Standing.HOLDING: PASS_RGB,
    Standing.DONE: DONE_RGB, Standing.NOT_REACHED: FAIL_RGB, Standing.HOLDS: PASS_RGB, Standing.LAPSED: PENDING_RGB,
    Standing.FAILS: FAIL_RGB,
}


def parse_color(color: Any) -> tuple[int, int, int]:
    """A debug colour (a name, '#rrggbb' or an RGB tuple) as RGB 0-255; magenta if unknown."""
    if isinstance(color, str):
        c = color.strip().lower()
        if c in _NAMED:
            return _NAMED[c]
        if c.startswith("#") and len(c) == 7:
            try:
                return (int(c[1:3], 16), int(c[3:5], 16), int(c[5:7], 16))
            except ValueError:
                pass
        return _NAMED["magenta"]
    try:
        r, g, b = color
        if all(isinstance(v, float) for v in (r, g, b)) and max(r, g, b) <= 1.0:
            return (int(r * 255), int(g * 255), int(b * 255))
        return (int(r), int(g), int(b))
    except (TypeError, ValueError):
        return _NAMED["magenta"]


class Interaction(Protocol):
    """What the scene asks the server to do when the user moves things (from any thread)."""

    def move_ball(self, x: float, y: float, vx: float = 0.0, vy: float = 0.0) -> None: ...

    def move_robot(self, team: Team, robot_id: int, x: float, y: float, heading: float) -> None: ...


@dataclass(slots=True)
class DrawOptions:
    """Which overlays are drawn (the panel's toggles)."""

    points: bool = True
    lines: bool = True
    circles: bool = True
    texts: bool = True
    destinations: bool = True
    validations: bool = True
    labels: bool = True
    trajectory: bool = True
    planned_paths: bool = True


# ----- geometry helpers ------------------------------------------------------------------


def _yaws(headings: np.ndarray) -> np.ndarray:
    out = np.zeros((len(headings), 4), dtype=np.float32)
    out[:, 0] = np.cos(headings / 2)
    out[:, 3] = np.sin(headings / 2)
    return out


_UNIT_CIRCLES: dict[int, np.ndarray] = {}  # n -> the unit circle's n segments (n, 2, 2), built once


def _circle(x: float, y: float, r: float, z: float, n: int = _CIRCLE_SEGMENTS) -> np.ndarray:
    """A circle as ``n`` line segments (n, 2, 3) at height ``z``."""
    unit = _UNIT_CIRCLES.get(n)
    if unit is None:
        a = np.linspace(0.0, 2 * np.pi, n + 1)
        ring = np.stack([np.cos(a), np.sin(a)], axis=1)
        unit = _UNIT_CIRCLES[n] = np.stack([ring[:-1], ring[1:]], axis=1)
    out = np.empty((n, 2, 3))
    out[..., :2] = unit * r
    out[..., 0] += x
    out[..., 1] += y
    out[..., 2] = z
    return out


def _rect(x0: float, y0: float, x1: float, y1: float, z: float) -> np.ndarray:
    c = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    return np.array([[(*c[i], z), (*c[(i + 1) % 4], z)] for i in range(4)], dtype=np.float64)


def _segment(x0: float, y0: float, x1: float, y1: float, z: float) -> np.ndarray:
    return np.array([[[x0, y0, z], [x1, y1, z]]], dtype=np.float64)


# Seven-segment digits for robot ids: drawn as line segments in one node. HTML labels moved
# every frame cost a software-rendered browser most of its frame rate (measured 45 -> 4 fps).
_SEGMENTS = {
    "a": ((0, 1), (1, 1)),
    "b": ((1, 1), (1, 0.5)),
    "c": ((1, 0.5), (1, 0)),
    "d": ((0, 0), (1, 0)),
    "e": ((0, 0), (0, 0.5)),
    "f": ((0, 0.5), (0, 1)),
    "g": ((0, 0.5), (1, 0.5)),
}
_DIGITS = {
    "0": "abcdef", "1": "bc", "2": "abged", "3": "abgcd", "4": "fgbc",
    "5": "afgcd", "6": "afgedc", "7": "abc", "8": "abcdefg", "9": "abfgcd",
}


def digit_segments(text: str, height_m: float) -> np.ndarray:
    """Line segments (N, 2, 2) drawing ``text`` (digits only) centred on the origin, +y up."""
    w, gap = height_m * 0.55, height_m * 0.35
    total = len(text) * w + (len(text) - 1) * gap
    out = []
    for i, ch in enumerate(text):
        x0 = -total / 2 + i * (w + gap)
        for seg in _DIGITS.get(ch, ""):
            (ax, ay), (bx, by) = _SEGMENTS[seg]
            out.append(((x0 + ax * w, (ay - 0.5) * height_m), (x0 + bx * w, (by - 0.5) * height_m)))
    return np.array(out, dtype=np.float64).reshape(-1, 2, 2)


def robot_mesh(radius_m: float, front_m: float, height_m: float, n: int = 28) -> tuple[np.ndarray, np.ndarray]:
    """A robot body: a cylinder with its front (+x) cut flat at ``front_m`` from the centre."""
    half = math.acos(min(front_m / radius_m, 1.0))
    angles = np.linspace(half, 2 * math.pi - half, n)
    ring = np.stack([radius_m * np.cos(angles), radius_m * np.sin(angles)], axis=1)
    m = len(ring)  # the flat front closes the ring from the last point to the first
    bottom = np.hstack([ring, np.zeros((m, 1))])
    top = np.hstack([ring, np.full((m, 1), height_m)])
    verts = np.vstack([bottom, top, [[0, 0, 0]], [[0, 0, height_m]]])
    cb, ct = 2 * m, 2 * m + 1
    faces = []
    for i in range(m):
        j = (i + 1) % m
        faces += [[i, j, m + j], [i, m + j, m + i]]  # side (the last one is the flat front)
        faces += [[ct, m + i, m + j], [cb, j, i]]  # top and bottom fans
    return verts.astype(np.float32), np.array(faces, dtype=np.uint32)


def arrow_mesh(radius_m: float) -> tuple[np.ndarray, np.ndarray]:
    """A flat triangle at the front edge of a robot's top, pointing along +x (its heading).

    It leaves the middle of the top free for the robot's id.
    """
    verts = np.array(
        [[radius_m * 0.98, 0, 0], [radius_m * 0.66, radius_m * 0.36, 0], [radius_m * 0.66, -radius_m * 0.36, 0]],
        dtype=np.float32,
    )
    return verts, np.array([[0, 1, 2]], dtype=np.uint32)


def ray_to_ground(camera_pos: np.ndarray, through: np.ndarray, z: float) -> tuple[float, float]:
    """Where the ray from the camera through ``through`` meets the plane at height ``z``."""
    d = through - camera_pos
    if abs(d[2]) < 1e-9:
        return float(through[0]), float(through[1])
    t = (z - camera_pos[2]) / d[2]
    if t <= 0:
        return float(through[0]), float(through[1])
    p = camera_pos + t * d
    return float(p[0]), float(p[1])


# ----- the scene -------------------------------------------------------------------------


@dataclass(slots=True)
class _Team:
    keys: list[int] = field(default_factory=list)  # robot ids in instance order
    body: Any = None
    ids: dict[int, np.ndarray] = field(default_factory=dict)  # robot id -> its digits' segments


@dataclass(slots=True)
class _Drag:
    offset_x: float = 0.0
    offset_y: float = 0.0
    z: float = 0.0
    last: tuple[float, float] | None = None


class FieldScene:
    """Everything drawn in the 3D view, built from the system params and updated per frame."""

    def __init__(self, server: viser.ViserServer, system: SystemParams, interaction: Interaction) -> None:
        self.server = server
        self.scene = server.scene
        self.interaction = interaction
        self.options = DrawOptions()
        self.system = system
        self._teams: dict[Team, _Team] = {Team.OURS: _Team(), Team.THEIRS: _Team()}
        self._static: list[Any] = []
        self._text_labels: list[Any] = []
        self._drags: dict[tuple[int, str], _Drag] = {}
        self._ball_xy = (0.0, 0.0)
        self._poses: dict[tuple[Team, int], tuple[float, float, float]] = {}
        self._session_nodes: list[Any] = []
        self._validations: tuple[Any, ...] = ()
        self._sent: dict[tuple[int, str], Any] = {}
        self._pending: dict[int, tuple[Any, dict[str, Any]]] = {}  # node id -> (node, fields to send)
        self._order: list[tuple[Team, int]] = []
        self._slices: dict[Team, tuple[int, int]] = {}
        self._id_base = np.zeros((0, 2, 3), np.float32)
        self._id_owner = np.zeros(0, dtype=np.intp)
        self._id_colors = np.zeros((0, 2, 3), np.uint8)
        self.arrows: Any = None
        self.ids: Any = None
        self._n_arrows = 0
        self.dest_ghosts: Any = None
        self._marker_px_per_m = 0.0  # the scale the ball's ring was built for
        self._camera_px_per_m = 0.0  # the latest client camera's (the ring follows it)
        self._fitted: set[int] = set()  # clients whose camera was fitted to the field
        self._following: set[int] = set()  # clients whose camera follows the ball
        self.scene.set_up_direction("+z")
        # Flat light: the HDRI environment map and the default lights' shadows drew a lighter wedge
        # across the carpet; an ambient and a hemisphere light (sky above) light every top alike.
        self.scene.configure_environment_map(None)
        self.scene.configure_default_lights(enabled=False, cast_shadow=False)
        self.scene.add_light_ambient("/lights/ambient", intensity=1.1)
        self.scene.add_light_hemisphere("/lights/sky", sky_color=(255, 255, 255), ground_color=(90, 90, 90),
                                        intensity=1.6)
        self._build_static(system)
        self._build_dynamic(system)
        server.on_client_connect(self._on_connect)

    # ----- building ------------------------------------------------------------------------

    def _build_static(self, system: SystemParams) -> None:
        for node in self._static:
            node.remove()
        self._static = []
        f = system.field
        hl, hw = f.half_length_m, f.half_width_m
        wx, wy = f.wall_x_m, f.wall_y_m
        add = self._static.append
        sc = self.scene
        add(sc.add_box("/field/surface", color=RUNOFF_RGB, dimensions=(2 * wx, 2 * wy, 0.02), position=(0, 0, -0.01)))
        add(
            sc.add_box(
                "/field/carpet", color=CARPET_RGB, dimensions=(2 * hl, 2 * hw, 0.002), position=(0, 0, -0.0005)
            )
        )
        segs = [
            _rect(-hl, -hw, hl, hw, _LINE_Z),
            _segment(0, -hw, 0, hw, _LINE_Z),  # halfway line
            _segment(-hl, 0, hl, 0, _LINE_Z),  # centre line, goal to goal
            _circle(0, 0, f.center_circle_radius_m, _LINE_Z, 64),
        ]
        dw, dd = f.defense_area_width_m / 2, f.defense_area_depth_m
        for sign in (-1, 1):
            x_line, x_in = sign * hl, sign * (hl - dd)
            segs += [
                _segment(x_line, -dw, x_in, -dw, _LINE_Z),
                _segment(x_in, -dw, x_in, dw, _LINE_Z),
                _segment(x_in, dw, x_line, dw, _LINE_Z),
            ]
            px = sign * (hl - f.penalty_mark_distance_m) if f.penalty_mark_distance_m < f.field_length_m else 0
            segs.append(_circle(-px, 0, 0.02, _LINE_Z, 12))
        add(sc.add_line_segments("/field/lines", np.concatenate(segs), LINE_RGB, thickness=0.01))
        # Goals: inner width x depth, walls of goal height; ours (-x) blue, theirs (+x) yellow.
        t, gh, gw, gd = 0.02, f.goal_height_m, f.goal_width_m / 2, f.goal_depth_m
        for sign, rgb, name in ((-1, OURS_RGB, "ours"), (1, THEIRS_RGB, "theirs")):
            back_x = sign * (hl + gd + t / 2)
            add(sc.add_box(f"/field/goal_{name}/back", color=rgb, dimensions=(t, 2 * gw + 2 * t, gh),
                           position=(back_x, 0, gh / 2)))
            for side in (-1, 1):
                add(sc.add_box(f"/field/goal_{name}/side{side}", color=rgb, dimensions=(gd + t, t, gh),
                               position=(sign * (hl + (gd + t) / 2), side * (gw + t / 2), gh / 2)))
            add(sc.add_label(f"/field/goal_{name}/label", f"{name} goal", position=(sign * (hl + 0.1), 0, gh + 0.15),
                             anchor="bottom-center", font_screen_scale=0.7))
        # Run-off walls.
        wh = 0.1
        for sign in (-1, 1):
            add(sc.add_box(f"/field/wall_x{sign}", color=WALL_RGB, dimensions=(t, 2 * wy + 2 * t, wh),
                           position=(sign * (wx + t / 2), 0, wh / 2)))
            add(sc.add_box(f"/field/wall_y{sign}", color=WALL_RGB, dimensions=(2 * wx, t, wh),
                           position=(0, sign * (wy + t / 2), wh / 2)))
        # Before a tab reports its canvas size, the view for a 1600 x 1000 window; each tab's own
        # view is fitted when its camera first reports (see _on_camera).
        view = camera.fit_field(wx + 0.02, wy + 0.02, 1600, 1000)
        self.server.initial_camera.fov = view.fov_rad
        self.server.initial_camera.position = view.position
        self.server.initial_camera.look_at = view.look_at
        self.server.initial_camera.up = view.up
        self._camera_px_per_m = camera.px_per_m(view.position, view.look_at, view.fov_rad, 1000)

    def _build_dynamic(self, system: SystemParams) -> None:
        sc = self.scene
        r = system.ball.radius_m
        self.ball = sc.add_icosphere("/ball", radius=r, color=BALL_RGB, subdivisions=2, position=(0, 0, r))
        self.ball_marker = sc.add_cylinder(
            "/ball_marker", radius=r * 1.1, height=0.001, color=(20, 20, 20), position=(0, 0, 0.0015), visible=False,
            cast_shadow=False,
        )
        # The ball's ring: a unit circle, scaled to BALL_MARKER_PX on screen (see _ball_ring); a child of
        # the ball, so it moves with it (no message of its own a frame), kept at the carpet.
        self.ball_ring = sc.add_line_segments("/ball/ring", _circle(0, 0, 1.0, 0.0, 32).astype(np.float32),
                                              BALL_MARKER_RGB, thickness=0.012, position=(0, 0, _RING_Z - r))
        self.trajectory = sc.add_line_segments("/ball_trajectory", np.zeros((1, 2, 3), np.float32), TRAJECTORY_RGB,
                                               thickness=0.012, visible=False)
        self.shoot_preview = sc.add_line_segments(
            "/interaction/shoot", np.zeros((1, 2, 3)), (255, 60, 60), thickness=0.02, visible=False
        )
        empty = np.zeros((1, 2, 3), dtype=np.float32)
        self.validation_lines = sc.add_line_segments("/validations", empty, PASS_RGB, thickness=0.015, visible=False)
        self.dest_lines = sc.add_line_segments("/destinations/paths", empty, DEST_RGB, thickness=0.012,
                                               visible=False)
        self.planned_paths = sc.add_line_segments("/navigation/paths", empty, PLANNED_PATH_RGB, thickness=0.012,
                                                  visible=False)
        self.debug_lines = sc.add_line_segments("/debug/lines", empty, (255, 0, 255), thickness=0.008, visible=False)
        self.debug_circles = sc.add_line_segments("/debug/circles", empty, (255, 0, 255), thickness=0.008,
                                                  visible=False)
        self.debug_points = sc.add_point_cloud(
            "/debug/points", np.zeros((1, 3), dtype=np.float32), (255, 0, 255), point_size=0.05, point_shape="circle",
            visible=False, precision="float32",
        )
        self._ball_drag_bound = False
        self._bind_ball()

    def attach(self, system: SystemParams, robots: Sequence[RobotState], validations: Sequence[Any]) -> None:
        """(Re)create the per-run nodes: robots, their labels and destinations.

        ``robots``: the run's robots (a frame's ``robot_list``); ``validations``: the play's (or a
        recording's ValidationInfo: label, kind, args), drawn with each frame's status."""
        if system != self.system:
            self.system = system
            self._build_static(system)
        self._validations = tuple(validations)
        for node in self._session_nodes:
            node.remove()
        self._session_nodes = []
        self._sent.clear()
        self.arrows, self._n_arrows, self.dest_ghosts, self.ids = None, 0, None, None
        self._teams = {Team.OURS: _Team(), Team.THEIRS: _Team()}
        rob = system.robot
        verts, faces = robot_mesh(rob.radius_m, rob.front_distance_m, rob.height_m)
        for team, rgb in ((Team.OURS, OURS_RGB), (Team.THEIRS, THEIRS_RGB)):
            mine = sorted((r for r in robots if r.team is team), key=lambda r: r.robot_id)
            t = self._teams[team]
            t.keys = [r.robot_id for r in mine]
            if not mine:
                continue
            pos = np.array([[r.x, r.y, 0.0] for r in mine], dtype=np.float32)
            wxyz = _yaws(np.array([r.heading for r in mine]))
            t.body = self.scene.add_batched_meshes_simple(
                f"/robots/{team.value}", verts, faces, batched_wxyzs=wxyz, batched_positions=pos,
                batched_colors=rgb, flat_shading=True, lod="off",
            )
            self._session_nodes.append(t.body)
            self._bind_robots(team, t.body)
            t.ids = {r.robot_id: digit_segments(str(r.robot_id), rob.radius_m * ID_HEIGHT_FRAC) for r in mine}
        n_all = len(robots)
        if n_all:
            av, af = arrow_mesh(rob.radius_m)
            ink = np.array([(255, 255, 255) if team is Team.OURS else (20, 20, 20)
                            for team, t in self._teams.items() for _ in t.keys], dtype=np.uint8)
            self.arrows = self.scene.add_batched_meshes_simple(
                "/robots/heading", av, af, batched_wxyzs=np.tile([1, 0, 0, 0], (n_all, 1)).astype(np.float32),
                batched_positions=np.zeros((n_all, 3), dtype=np.float32), batched_colors=ink,
                lod="off", cast_shadow=False, side="double",
            )
            self._session_nodes.append(self.arrows)
            self._n_arrows = n_all
            self.ids = self.scene.add_line_segments(
                "/robots/ids", np.zeros((1, 2, 3), np.float32), (255, 255, 255), thickness=0.02,
                visible=self.options.labels,
            )
            self._session_nodes.append(self.ids)
        ours = self._teams[Team.OURS].keys
        if ours:
            n = len(ours)
            self.dest_ghosts = self.scene.add_batched_meshes_simple(
                "/destinations/targets", verts, faces, batched_wxyzs=np.tile([1, 0, 0, 0], (n, 1)).astype(np.float32),
                batched_positions=np.zeros((n, 3), dtype=np.float32), batched_colors=np.full((n, 3), 255, np.uint8),
                batched_scales=np.full((n, 3), (1.0, 1.0, 0.08), np.float32), opacity=0.55, lod="off",
                cast_shadow=False,
            )
            self._session_nodes.append(self.dest_ghosts)
        for label in self._text_labels:
            label.visible = False
        self._poses.clear()
        # Per-frame drawing works on all robots at once, in this order (the arrows' instance order).
        self._order = [(team, rid) for team, t in self._teams.items() for rid in t.keys]
        self._slices = {}
        lo = 0
        for team, t in self._teams.items():
            self._slices[team] = (lo, lo + len(t.keys))
            lo += len(t.keys)
        segs: list[np.ndarray] = []
        owner: list[np.ndarray] = []
        colors: list[np.ndarray] = []
        for i, (team, rid) in enumerate(self._order):
            digits = self._teams[team].ids.get(rid)
            if digits is None or not len(digits):
                continue
            placed = np.empty((len(digits), 2, 3))
            placed[..., :2] = digits
            placed[..., 2] = rob.height_m + 0.004  # on the robot's top, upright for the default camera
            segs.append(placed)
            owner.append(np.full(len(digits), i))
            ink = (255, 255, 255) if team is Team.OURS else (20, 20, 20)
            colors.append(np.broadcast_to(np.array(ink, np.uint8), placed.shape))
        self._id_base = np.concatenate(segs).astype(np.float32) if segs else np.zeros((0, 2, 3), np.float32)
        self._id_owner = np.concatenate(owner) if owner else np.zeros(0, dtype=np.intp)
        self._id_colors = np.concatenate(colors) if colors else np.zeros((0, 2, 3), np.uint8)

    # ----- per frame ---------------------------------------------------------------------

    def _put(self, node: Any, attr: str, key: Any, value: Any) -> None:
        """Set ``node.attr`` unless the same ``key`` was sent last time (cheaper than viser's check).

        ``value`` may be a callable building the value: it is only called when needed. A value
        sent is viser's from then on (see ``viser_writes``): build it fresh, never mutate it.
        """
        slot = (id(node), attr)
        if self._sent.get(slot, _UNSET) == key:
            return
        self._sent[slot] = key
        if callable(value):
            value = value()
        if attr == "visible":
            node.visible = value  # a plain flag: viser's own setter is cheap
        elif attr == "position":
            set_position(node, value)
        else:  # sent with the node's other fields by _flush, in one message
            pending = self._pending.get(id(node))
            if pending is None:
                self._pending[id(node)] = (node, {attr: value})
            else:
                pending[1][attr] = value

    def _flush(self) -> None:
        """Send the props fields :meth:`_put` collected: one message a node."""
        pending, self._pending = self._pending, {}
        for node, updates in pending.values():
            set_scene_props(node, updates)

    def _id_points(self, poses: np.ndarray) -> np.ndarray:
        """The robot ids' segments placed on the robots' tops (one array operation)."""
        pts = self._id_base.copy()
        owner = self._id_owner
        pts[..., 0] += poses[owner, 0][:, None]
        pts[..., 1] += poses[owner, 1][:, None]
        return pts

    def _update_robots_partly(self, robots: dict) -> None:
        for team, t in self._teams.items():
            if t.body is None:
                continue
            states = [robots.get((team, rid)) for rid in t.keys]
            if any(st is None for st in states):
                continue
            part = np.array([(st.x, st.y, st.heading) for st in states], dtype=np.float64)  # type: ignore[union-attr]
            for rid, pose in zip(t.keys, part.tolist(), strict=True):
                self._poses[(team, rid)] = tuple(pose)
            key = part.round(4).tobytes()
            self._put(t.body, "batched_positions", key,
                      lambda part=part: np.stack([part[:, 0], part[:, 1], np.zeros(len(part))], axis=1))
            self._put(t.body, "batched_wxyzs", key, lambda part=part: _yaws(part[:, 2]))
        if self.ids is not None:
            self._put(self.ids, "visible", False, False)

    def update(self, frame: Frame) -> None:
        """Draw a frame: the live one or a recorded one alike (call inside ``server.atomic()``)."""
        try:
            self._draw(frame)
        finally:
            self._flush()

    def _draw(self, frame: Frame) -> None:
        opts = self.options
        rob = self.system.robot
        ball = frame.ball
        r = self.system.ball.radius_m
        self._ball_xy = (ball.x, ball.y)
        put = self._put
        put(self.ball, "position", (round(ball.x, 4), round(ball.y, 4), round(ball.z, 4)), (ball.x, ball.y, r + ball.z))
        airborne = ball.z > 0.004
        put(self.ball_marker, "visible", airborne, airborne)
        if airborne:
            put(self.ball_marker, "position", (round(ball.x, 4), round(ball.y, 4)), (ball.x, ball.y, 0.0015))
        self._ball_ring(ball)
        self._update_trajectory(ball)
        robots = frame.robots
        # Every robot's pose in one array (the teams' instance order, ours first), keys as bytes:
        # one comparison per node instead of a tuple of rounded floats.
        states = [robots.get((team, rid)) for team, t in self._teams.items() for rid in t.keys]
        complete = bool(states) and all(st is not None for st in states)
        if complete:
            poses = np.array([(st.x, st.y, st.heading) for st in states], dtype=np.float64)  # type: ignore[union-attr]
            rounded = poses.round(4)
            self._poses = dict(zip(self._order, map(tuple, poses.tolist()), strict=True))
            for team, t in self._teams.items():
                if t.body is None:
                    continue
                lo, hi = self._slices[team]
                xy_key, heading_key = rounded[lo:hi, :2].tobytes(), rounded[lo:hi, 2].tobytes()
                part = poses[lo:hi]
                put(t.body, "batched_positions", xy_key,
                    lambda part=part: np.stack([part[:, 0], part[:, 1], np.zeros(len(part))], axis=1))
                put(t.body, "batched_wxyzs", heading_key, lambda part=part: _yaws(part[:, 2]))
            xy_key, heading_key = rounded[:, :2].tobytes(), rounded[:, 2].tobytes()
            if self.arrows is not None and len(poses) == self._n_arrows:
                z = rob.height_m + 0.002
                put(self.arrows, "batched_positions", xy_key,
                    lambda: np.stack([poses[:, 0], poses[:, 1], np.full(len(poses), z)], axis=1))
                put(self.arrows, "batched_wxyzs", heading_key, lambda: _yaws(poses[:, 2]))
            if self.ids is not None:
                show_ids = opts.labels and len(self._id_owner) > 0
                put(self.ids, "visible", show_ids, show_ids)
                if show_ids:
                    put(self.ids, "points", xy_key, lambda: self._id_points(poses))
                    put(self.ids, "colors", len(self._id_owner), self._id_colors)
        else:  # a robot without a state (a recording missing one): draw the teams that are whole
            self._update_robots_partly(robots)
        self._update_destinations(frame, robots)
        self._update_planned_paths(frame)
        self._update_debug(frame)
        self._update_validations(frame, robots)

    def _update_destinations(self, frame: Frame, robots: dict) -> None:
        ours = self._teams[Team.OURS].keys
        show = self.options.destinations and bool(ours)
        put = self._put
        put(self.dest_lines, "visible", show, show)
        if not ours or self.dest_ghosts is None:
            return
        put(self.dest_ghosts, "visible", show, show)
        if not show:
            return
        rows, colors, segs = [], [], []
        for rid in ours:
            d = frame.destinations.get(rid)
            me = robots.get((Team.OURS, rid))
            if d is None or me is None:
                rows.append((0.0, 0.0, -1.0, 0.0))
                colors.append((255, 255, 255))
                continue
            rows.append((d.x, d.y, 0.001, d.rotation))
            colors.append(DEST_KICK_RGB if d.kick_speed_mps > 0 else DEST_DRIBBLE_RGB if d.dribble else DEST_RGB)
            segs.append((me.x, me.y, d.x, d.y))
        arr = np.array(rows, dtype=np.float64)
        rounded = arr.round(4)
        put(self.dest_ghosts, "batched_positions", rounded[:, :3].tobytes(), lambda: arr[:, :3].astype(np.float32))
        put(self.dest_ghosts, "batched_wxyzs", rounded[:, 3].tobytes(), lambda: _yaws(arr[:, 3]))
        put(self.dest_ghosts, "batched_colors", tuple(colors), lambda: np.array(colors, dtype=np.uint8))
        if segs:
            path = np.array(segs, dtype=np.float64)

            def paths() -> np.ndarray:
                out = np.full((len(path), 2, 3), 0.012, dtype=np.float32)
                out[:, 0, :2] = path[:, :2]
                out[:, 1, :2] = path[:, 2:]
                return out

            put(self.dest_lines, "points", path.round(4).tobytes(), paths)

    def _update_planned_paths(self, frame: Frame) -> None:
        """Each of our robots' planned path (navigation): from where it was seen (the frame's
        vision), through its intermediate point if the straight way was blocked, to its target
        kept in the field."""
        seen, paths = frame.vision.ours, frame.paths
        segs = []
        for rid in self._teams[Team.OURS].keys if self.options.planned_paths else ():
            path = paths.get(rid)
            if not path:  # none planned yet (a frame before the first step)
                continue
            me = seen.get(rid)
            points = [(me.x, me.y), *path] if me is not None else path
            segs += [(a[0], a[1], b[0], b[1]) for a, b in zip(points, points[1:], strict=False)]
        show = bool(segs)
        self._put(self.planned_paths, "visible", show, show)
        if not show:
            return
        arr = np.array(segs, dtype=np.float64)

        def points() -> np.ndarray:
            out = np.full((len(arr), 2, 3), 0.014, dtype=np.float32)
            out[:, 0, :2] = arr[:, :2]
            out[:, 1, :2] = arr[:, 2:]
            return out

        self._put(self.planned_paths, "points", arr.round(4).tobytes(), points)

    def _update_debug(self, frame: Frame) -> None:
        opts = self.options
        put = self._put
        points, lines, circles, texts = [], [], [], []
        for d in frame.debug.values():
            if opts.points:
                points += d.points
            if opts.lines:
                lines += d.lines
            if opts.circles:
                circles += d.circles
            if opts.texts:
                texts += d.texts
        put(self.debug_points, "visible", bool(points), bool(points))
        if points:
            put(self.debug_points, "points", tuple(points),
                lambda: np.array([(x, y, _DEBUG_Z) for x, y, _ in points], dtype=np.float32))
            put(self.debug_points, "colors", tuple(c for *_, c in points),
                lambda: np.array([parse_color(c) for *_, c in points], np.uint8))
        put(self.debug_lines, "visible", bool(lines), bool(lines))
        if lines:
            put(self.debug_lines, "points", tuple(lines), lambda: np.array(
                [((x0, y0, _DEBUG_Z), (x1, y1, _DEBUG_Z)) for x0, y0, x1, y1, _ in lines], dtype=np.float32))
            put(self.debug_lines, "colors", tuple(c for *_, c in lines), lambda: np.repeat(
                np.array([parse_color(c) for *_, c in lines], dtype=np.uint8)[:, None, :], 2, axis=1))
        put(self.debug_circles, "visible", bool(circles), bool(circles))
        if circles:
            put(self.debug_circles, "points", tuple(circles), lambda: np.concatenate(
                [_circle(x, y, rad, _DEBUG_Z, 32) for x, y, rad, _ in circles]).astype(np.float32))
            put(self.debug_circles, "colors", tuple(c for *_, c in circles), lambda: np.concatenate(
                [np.broadcast_to(np.array(parse_color(c), np.uint8), (32, 2, 3)) for *_, c in circles]))
        while len(self._text_labels) < len(texts):
            i = len(self._text_labels)
            self._text_labels.append(
                self.scene.add_label(f"/debug/text_{i}", "", position=(0, 0, 0), font_screen_scale=0.7)
            )
        for i, label in enumerate(self._text_labels):
            if i < len(texts):
                x, y, text = texts[i]
                put(label, "text", str(text), str(text))
                put(label, "position", (round(x, 3), round(y, 3)), (x, y, _DEBUG_Z))
                put(label, "visible", True, True)
            else:
                put(label, "visible", False, False)

    def _update_validations(self, frame: Frame, robots: dict) -> None:
        validations = self._validations
        show = self.options.validations and bool(validations)
        put = self._put
        if not show:
            put(self.validation_lines, "visible", False, False)
            return
        ball = frame.ball
        unjudged = frame.frame_number == 0
        # Only the validations that follow the ball or a robot move; the others change colour only.
        key_parts: list[Any] = [frame.outcome]
        for v, status in zip(validations, frame.validation_status, strict=False):
            key_parts.append((status.holds, status.satisfied, unjudged))
            if v.kind in _FOLLOWS_BALL:
                key_parts.append((round(ball.x, 3), round(ball.y, 3)))
            if v.kind in _FOLLOWS_ROBOT and (me := robots.get((Team.OURS, v.args.get("robot")))) is not None:
                key_parts.append((round(me.x, 3), round(me.y, 3)))
        key = tuple(key_parts)
        if self._sent.get((id(self.validation_lines), "key")) == key:
            return
        self._sent[(id(self.validation_lines), "key")] = key
        f = self.system.field
        rr = self.system.robot.radius_m
        segs, colors = [], []
        for v, status in zip(validations, frame.validation_status, strict=False):
            geo = _validation_geometry(v.kind, v.args, rr, robots, ball, f)
            if geo is None:
                continue
            rgb = _STANDING_RGB[standing(v, status, frame_number=frame.frame_number, ended=frame.outcome is not None)]
            segs.append(geo)
            colors.append(np.broadcast_to(np.array(rgb, np.uint8), geo.shape))
        failed = failed_validation(validations, frame.validation_status) if frame.outcome is not None else None
        where = subject(validations[failed], frame) if failed is not None else None
        if where is not None:  # a red cross where the run failed
            _, x, y = where
            d = 0.16
            cross = np.array([[[x - d, y - d, _DEBUG_Z], [x + d, y + d, _DEBUG_Z]],
                              [[x - d, y + d, _DEBUG_Z], [x + d, y - d, _DEBUG_Z]]])
            segs += [cross, _circle(x, y, d * 1.5, _DEBUG_Z, 32)]
            colors += [np.broadcast_to(np.array(FAIL_RGB, np.uint8), g.shape) for g in segs[-2:]]
        put(self.validation_lines, "visible", bool(segs), bool(segs))
        if segs:
            set_scene_props(self.validation_lines, {"points": np.concatenate(segs).astype(np.float32),
                                                    "colors": np.concatenate(colors).astype(np.uint8)})

    def _ball_ring(self, ball: Any) -> None:
        """The ball's ring: BALL_MARKER_PX across on screen whatever the zoom (rebuilt when the zoom changes)."""
        scale = self._camera_px_per_m
        if scale > 0 and abs(scale - self._marker_px_per_m) > 0.08 * self._marker_px_per_m:
            self._marker_px_per_m = scale
            radius = max(BALL_MARKER_PX / 2 / scale, self.system.ball.radius_m * 1.6)
            set_scene_props(self.ball_ring, {"points": _circle(0, 0, radius, 0.0, 32).astype(np.float32),
                                             "thickness": 2.5 / scale})
        r = self.system.ball.radius_m  # relative to the ball's centre (r + z above the carpet)
        self._put(self.ball_ring, "position", (round(ball.z, 4), r), (0.0, 0.0, _RING_Z - r - ball.z))

    def _update_trajectory(self, ball: Any) -> None:
        """Where the ball rolls on its own: straight on, slowing at the rolling deceleration, to where it stops."""
        speed = math.hypot(ball.vx, ball.vy)
        decel = self.system.ball.rolling_deceleration_mps2
        show = self.options.trajectory and speed > 0.05
        self._put(self.trajectory, "visible", show, show)
        if not show:
            return
        t_stop = min(speed / decel if decel > 0 else TRAJECTORY_MAX_S, TRAJECTORY_MAX_S)
        length = speed * t_stop - 0.5 * decel * t_stop**2 if decel > 0 else speed * t_stop
        ux, uy = ball.vx / speed, ball.vy / speed
        f = self.system.field
        # dashes of 0.1 m with gaps, up to the wall
        n = max(1, min(int(length / 0.2), 200))
        starts = np.linspace(0.0, length, n, endpoint=False)
        xs0, ys0 = ball.x + ux * starts, ball.y + uy * starts
        xs1, ys1 = xs0 + ux * min(0.1, length), ys0 + uy * min(0.1, length)
        inside = (np.abs(xs1) <= f.wall_x_m) & (np.abs(ys1) <= f.wall_y_m)
        pts = np.zeros((int(inside.sum()) or 1, 2, 3), np.float32)
        if inside.any():
            pts[:, 0, 0], pts[:, 0, 1] = xs0[inside], ys0[inside]
            pts[:, 1, 0], pts[:, 1, 1] = xs1[inside], ys1[inside]
        pts[..., 2] = _DEBUG_Z
        self._put(self.trajectory, "points", (round(ball.x, 3), round(ball.y, 3), round(ball.vx, 2), round(ball.vy, 2)),
                  pts)

    # ----- the camera (viser threads) -----------------------------------------------------

    def _on_connect(self, client: Any) -> None:
        client.camera.on_update(self._on_camera)

    def _on_camera(self, cam: Any) -> None:
        """A tab's camera moved (or reported its canvas for the first time: then the field is fitted to it)."""
        cid = cam.client.client_id
        if cid not in self.server.get_clients():  # it has gone since
            return
        if cid not in self._fitted and cam.image_width > 0:
            self._fitted.add(cid)
            self.apply_view(cam.client, self.fit_view(cam.image_width, cam.image_height))
            return
        self._camera_px_per_m = camera.px_per_m(tuple(cam.position), tuple(cam.look_at), cam.fov, cam.image_height)

    def fit_view(self, image_w: int, image_h: int) -> camera.View:
        """The whole field, walls included, beside the panel of an ``image_w`` x ``image_h`` canvas."""
        f = self.system.field
        return camera.fit_field(f.wall_x_m + 0.02, f.wall_y_m + 0.02, image_w, image_h)  # the walls' outer faces

    def apply_view(self, client: Any, view: camera.View) -> None:
        """Move ``client``'s camera to ``view``."""
        cam = client.camera
        with client.atomic():
            cam.fov = view.fov_rad
            cam.up_direction = view.up
            cam.position = view.position
            cam.look_at = view.look_at
        self._camera_px_per_m = camera.px_per_m(view.position, view.look_at, view.fov_rad,
                                                cam.image_height if cam.image_height else 1000)

    def preset(self, client: Any, name: str) -> None:
        """A View button: 'Top-down' (the fitted field), 'Behind our goal', 'Follow ball' (until another)."""
        cid = client.client_id
        self._following.discard(cid)
        if name == "Follow ball":
            self._following.add(cid)
            self.apply_view(client, camera.follow_ball(*self._ball_xy))
        elif name == "Behind our goal":
            self.apply_view(client, camera.behind_goal(self.system.field.half_length_m))
        else:
            cam = client.camera
            self.apply_view(client, self.fit_view(cam.image_width or 1600, cam.image_height or 1000))

    def follow(self) -> None:
        """Keep the following tabs' cameras over the ball (the live loop, after a draw)."""
        if not self._following:
            return
        clients = self.server.get_clients()
        for cid in list(self._following):
            client = clients.get(cid)
            if client is None:
                self._following.discard(cid)
                continue
            at = client.camera.look_at
            x, y = self._ball_xy
            if math.hypot(at[0] - x, at[1] - y) > 0.03:
                self.apply_view(client, camera.follow_ball(x, y))

    def add_view_controls(self, gui: Any) -> None:
        """The View buttons and the legend (in the current GUI container)."""
        views = gui.add_button_group("View", ["Top-down", "Behind our goal", "Follow ball"],
                                     hint="Top-down fits the whole field beside this panel")

        @views.on_click
        def _(event: viser.GuiEvent) -> None:
            if event.client is not None:
                self.preset(event.client, str(event.target.value))

        gui.add_html(legend_html())

    # ----- interaction -------------------------------------------------------------------

    def _bind_ball(self) -> None:
        ball = self.ball

        @ball.on_drag("left")
        async def _move(event: viser.SceneNodeDragEvent) -> None:
            xy = self._drag_xy(event, ("ball", "move"), self._ball_xy)
            if xy is not None:
                self.interaction.move_ball(*xy)

        @ball.on_drag("left", modifier="shift")
        async def _shoot(event: viser.SceneNodeDragEvent) -> None:
            key = (event.client_id, "shoot")
            if event.phase == "start":
                self._drags[key] = _Drag(z=float(event.start_position[2]))
                return
            drag = self._drags.get(key)
            if drag is None:
                return
            x, y = ray_to_ground(np.asarray(event.client.camera.position), np.asarray(event.end_position), drag.z)
            bx, by = self._ball_xy
            if event.phase == "update":
                self.shoot_preview.points = np.array([[[bx, by, 0.03], [x, y, 0.03]]], dtype=np.float32)
                self.shoot_preview.visible = True
                return
            self._drags.pop(key, None)
            self.shoot_preview.visible = False
            dx, dy = x - bx, y - by
            length = math.hypot(dx, dy)
            if length < 0.02:
                return
            speed = min(_SHOOT_GAIN_PER_S * length, self.system.robot.max_kick_speed_mps)
            self.interaction.move_ball(bx, by, dx / length * speed, dy / length * speed)

    def _bind_robots(self, team: Team, body: Any) -> None:
        t = self._teams[team]

        @body.on_drag("left")
        async def _move(event: viser.SceneNodeDragEvent) -> None:
            idx = event.instance_index
            if idx is None or idx >= len(t.keys):
                return
            rid = t.keys[idx]
            pose = self._poses.get((team, rid))
            if pose is None:
                return
            xy = self._drag_xy(event, (team.value, rid), pose[:2])
            if xy is not None:
                self.interaction.move_robot(team, rid, xy[0], xy[1], pose[2])

        @body.on_drag("left", modifier="shift")
        async def _turn(event: viser.SceneNodeDragEvent) -> None:
            idx = event.instance_index
            if idx is None or idx >= len(t.keys) or event.phase == "start":
                return
            rid = t.keys[idx]
            pose = self._poses.get((team, rid))
            if pose is None:
                return
            x, y = ray_to_ground(np.asarray(event.client.camera.position), np.asarray(event.end_position), 0.1)
            if math.hypot(x - pose[0], y - pose[1]) > 0.05:
                self.interaction.move_robot(team, rid, pose[0], pose[1], math.atan2(y - pose[1], x - pose[0]))

    def _drag_xy(self, event: Any, what: Any, obj_xy: tuple[float, float]) -> tuple[float, float] | None:
        """The object's new (x, y) for a move-drag: it keeps the offset it was grabbed at."""
        key = (event.client_id, str(what))
        cam = np.asarray(event.client.camera.position, dtype=np.float64)
        if event.phase == "start":
            z = float(event.start_position[2])
            gx, gy = ray_to_ground(cam, np.asarray(event.start_position, dtype=np.float64), z)
            self._drags[key] = _Drag(gx - obj_xy[0], gy - obj_xy[1], z)
            return None
        drag = self._drags.get(key)
        if drag is None:
            return None
        x, y = ray_to_ground(cam, np.asarray(event.end_position, dtype=np.float64), drag.z)
        if event.phase == "end":
            self._drags.pop(key, None)
        return self._clamp(x - drag.offset_x, y - drag.offset_y)

    def _clamp(self, x: float, y: float) -> tuple[float, float]:
        f = self.system.field
        m = 0.1
        return (max(-f.wall_x_m + m, min(f.wall_x_m - m, x)), max(-f.wall_y_m + m, min(f.wall_y_m - m, y)))

    def on_field_click(self, handler: Callable[[float, float], None]) -> None:
        """Call ``handler(x, y)`` with the point of the carpet a click hits."""

        @self.scene.on_click()
        async def _click(event: viser.SceneClickEvent) -> None:
            o, d = np.asarray(event.ray_origin), np.asarray(event.ray_direction)
            if abs(d[2]) < 1e-9 or (t := -o[2] / d[2]) <= 0:
                return
            x, y = o[0] + t * d[0], o[1] + t * d[1]
            f = self.system.field
            if abs(x) <= f.wall_x_m and abs(y) <= f.wall_y_m:
                handler(float(x), float(y))


def _validation_geometry(kind: str, a: dict, rr: float, robots: dict, ball: Any, f: Any) -> np.ndarray | None:
    """Line segments showing one validation on the field (``rr``: the robot radius), or None if it has no place."""
    z = _VALIDATION_Z
    robot = robots.get((Team.OURS, a.get("robot"))) if "robot" in a else None
    if kind in ("robot_near_point", "ball_near_point"):
        return _circle(a["point"][0], a["point"][1], a["distance_m"], z)
    if kind == "robot_near_ball":
        return _circle(ball.x, ball.y, a["distance_m"], z)
    if kind == "robot_faces_point":
        px, py = a["point"]
        cross = _circle(px, py, 0.06, z, 16)
        if robot is None:
            return cross
        return np.concatenate([cross, _segment(robot.x, robot.y, px, py, z)])
    if kind in ("ball_in_goal", "ball_not_in_goal"):
        sign = 1 if a["goal"] == "theirs" else -1
        hl = f.half_length_m
        x0, x1 = sign * hl, sign * (hl + f.goal_depth_m)
        return _rect(min(x0, x1), -f.goal_width_m / 2, max(x0, x1), f.goal_width_m / 2, z)
    if kind in ("robot_in_field", "ball_in_field"):
        m = a.get("margin_m", 0.0)
        return _rect(-f.half_length_m - m, -f.half_width_m - m, f.half_length_m + m, f.half_width_m + m, z)
    if kind == "robot_outside_defense_areas":
        hl, dw, dd = f.half_length_m, f.defense_area_width_m / 2, f.defense_area_depth_m
        return np.concatenate([_rect(-hl, -dw, -hl + dd, dw, z), _rect(hl - dd, -dw, hl, dw, z)])
    if kind == "ball_speed_below":
        return _circle(ball.x, ball.y, 0.06, z, 24)
    if robot is not None:  # robot_has_ball, skill_finished, not_frustrated_longer_than, ...
        return _circle(robot.x, robot.y, rr + 0.04, z, 32)
    return None
