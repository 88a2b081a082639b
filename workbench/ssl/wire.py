"""The SSL protocols on the wire: addresses, and the workbench's world and commands as messages.

Owns the conversions between the workbench's values (metres, radians, our goal at -x) and the
protocols' messages (millimetres on the wire; SSL-Vision's global frame, in which our team may
defend either half): the detection and geometry packets vision-out sends, the field read back
from geometry, grSim's command packets and the simulation protocol's ``RobotControl``. Sockets
and timing are in :mod:`workbench.ssl.link`; the messages are the ``_pb2`` modules compiled from
workbench/ssl/proto at install.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from workbench.config.params import param_specs
from workbench.model.field import FieldGeometry
from workbench.ssl.options import Color

try:
    from workbench.ssl.proto import grSim_Packet_pb2 as grsim_pb
    from workbench.ssl.proto import messages_robocup_ssl_geometry_pb2 as geometry_pb
    from workbench.ssl.proto import messages_robocup_ssl_wrapper_pb2 as wrapper_pb
    from workbench.ssl.proto import ssl_gc_common_pb2 as common_pb
    from workbench.ssl.proto import ssl_simulation_error_pb2 as error_pb
    from workbench.ssl.proto import ssl_simulation_robot_control_pb2 as control_pb
    from workbench.ssl.proto import ssl_simulation_robot_feedback_pb2 as feedback_pb
except ImportError as exc:  # the install compiles them (setup.py): say how to get them
    raise ImportError(
        f"workbench.ssl: the SSL protocol modules are not built ({exc}); install the workbench again "
        "(uv pip install -e .), which compiles workbench/ssl/proto/*.proto"
    ) from None

__all__ = [
    "CommandOut",
    "Frame",
    "common_pb",
    "error_pb",
    "RobotSeen",
    "control_pb",
    "detection_packets",
    "feedback_pb",
    "field_from_geometry",
    "geometry_packet",
    "grsim_packet",
    "grsim_pb",
    "robot_control",
    "wrapper_pb",
]

MM = 1000.0
ROBOT_HEIGHT_MM = 150.0
DRIBBLER_RPM = 1000.0  # what "dribble" is on the wire (the simulation protocol speaks rpm)
MAX_ROBOT_ID = 15  # SSL robot ids are 0-15


# ----- the world, as vision sees it ----------------------------------------------------------


@dataclass(frozen=True, slots=True)
class RobotSeen:
    """One robot in the workbench's frame (metres, radians; our goal at -x)."""

    color: Color
    robot_id: int
    x: float
    y: float
    heading: float
    vx: float = 0.0
    vy: float = 0.0
    omega: float = 0.0


@dataclass(frozen=True, slots=True)
class Frame:
    """The world one vision-out frame shows: the ball (None: not seen) and the robots."""

    ball: tuple[float, float, float] | None
    robots: Sequence[RobotSeen]


@dataclass(frozen=True, slots=True)
class Camera:
    """One camera of vision-out: the part of the field it sees (SSL frame, metres), with overlap."""

    camera_id: int
    x0: float
    x1: float
    y0: float
    y1: float

    def sees(self, x: float, y: float) -> bool:
        return self.x0 <= x <= self.x1 and self.y0 <= y <= self.y1

    @property
    def centre(self) -> tuple[float, float]:
        return (self.x0 + self.x1) / 2, (self.y0 + self.y1) / 2


def cameras_for(field: FieldGeometry, count: int, *, overlap_m: float = 0.3) -> list[Camera]:
    """``count`` cameras (1, 2 or 4) splitting the area inside the walls, overlapping by
    ``overlap_m``: a robot near a seam is in two cameras' frames, as on a real field."""
    if count not in (1, 2, 4):
        raise ValueError(f"cameras: got {count}, expected 1, 2 or 4")
    hx, hy = field.wall_x_m + 0.5, field.wall_y_m + 0.5  # a little beyond the walls: a ball on top of one
    xs = [(-hx, hx)] if count == 1 else [(-hx, overlap_m / 2), (-overlap_m / 2, hx)]
    ys = [(-hy, hy)] if count < 4 else [(-hy, overlap_m / 2), (-overlap_m / 2, hy)]
    return [Camera(i, x0, x1, y0, y1) for i, ((x0, x1), (y0, y1)) in enumerate((x, y) for x in xs for y in ys)]


def detection_packets(
    frame: Frame,
    cameras: Sequence[Camera],
    *,
    frame_numbers: Sequence[int],
    t_capture: float,
    t_sent: float,
    flip: bool,
) -> list[bytes]:
    """The frame as one serialized ``SSL_WrapperPacket`` per camera (each with what that camera
    sees). ``flip``: our team defends SSL-Vision's +x half, so x, y and headings turn by pi."""
    sign = -1.0 if flip else 1.0
    out = []
    for camera, number in zip(cameras, frame_numbers, strict=True):
        packet = wrapper_pb.SSL_WrapperPacket()
        d = packet.detection
        d.frame_number, d.t_capture, d.t_sent, d.camera_id = number, t_capture, t_sent, camera.camera_id
        cx, cy = camera.centre
        if frame.ball is not None:
            bx, by, bz = sign * frame.ball[0], sign * frame.ball[1], frame.ball[2]
            if camera.sees(bx, by):
                b = d.balls.add()
                b.confidence, b.area = 1.0, 80
                b.x, b.y, b.z = bx * MM, by * MM, bz * MM
                b.pixel_x, b.pixel_y = _pixel(bx - cx, by - cy)
        for r in frame.robots:
            x, y = sign * r.x, sign * r.y
            if not camera.sees(x, y):
                continue
            seen = (d.robots_blue if r.color is Color.BLUE else d.robots_yellow).add()
            seen.confidence, seen.robot_id = 1.0, r.robot_id
            seen.x, seen.y = x * MM, y * MM
            seen.orientation = _wrap(r.heading + (math.pi if flip else 0.0))
            seen.pixel_x, seen.pixel_y = _pixel(x - cx, y - cy)
            seen.height = ROBOT_HEIGHT_MM
        packet.source = wrapper_pb.SSL_SOURCE_OTHER
        out.append(packet.SerializeToString())
    return out


def _pixel(dx_m: float, dy_m: float) -> tuple[float, float]:
    """A plausible image position (a 780x580 image, 100 px a metre from the camera's centre)."""
    return 390.0 + 100.0 * dx_m, 290.0 - 100.0 * dy_m


def _wrap(a: float) -> float:
    return math.atan2(math.sin(a), math.cos(a))


# ----- geometry --------------------------------------------------------------------------------


def geometry_packet(field: FieldGeometry, cameras: Sequence[Camera], *, line_mm: float = 10.0) -> bytes:
    """The field as a serialized geometry-only ``SSL_WrapperPacket``: its sizes, the lines and the
    centre circle as ssl-vision generates them, and each camera's calibration (looking straight
    down from 4 m above the centre of its part of the field)."""
    packet = wrapper_pb.SSL_WrapperPacket()
    g = packet.geometry
    f = g.field
    hl, hw = field.half_length_m * MM, field.half_width_m * MM
    f.field_length, f.field_width = round(field.field_length_m * MM), round(field.field_width_m * MM)
    f.goal_width, f.goal_depth = round(field.goal_width_m * MM), round(field.goal_depth_m * MM)
    f.boundary_width = round(field.boundary_width_m * MM)
    f.penalty_area_depth, f.penalty_area_width = (round(field.defense_area_depth_m * MM),
                                                  round(field.defense_area_width_m * MM))
    f.center_circle_radius = round(field.center_circle_radius_m * MM)
    f.line_thickness = round(line_mm)
    f.goal_center_to_penalty_mark = round(field.penalty_mark_distance_m * MM)
    f.goal_height = round(field.goal_height_m * MM)
    f.ball_radius, f.max_robot_radius = 21.5, 90.0
    da_d, da_w = field.defense_area_depth_m * MM, field.defense_area_width_m * MM / 2
    t = geometry_pb
    lines = [
        ("TopTouchLine", t.TopTouchLine, (-hl, hw), (hl, hw)),
        ("BottomTouchLine", t.BottomTouchLine, (-hl, -hw), (hl, -hw)),
        ("LeftGoalLine", t.LeftGoalLine, (-hl, -hw), (-hl, hw)),
        ("RightGoalLine", t.RightGoalLine, (hl, -hw), (hl, hw)),
        ("HalfwayLine", t.HalfwayLine, (0.0, -hw), (0.0, hw)),
        ("CenterLine", t.CenterLine, (-hl, 0.0), (hl, 0.0)),
        ("LeftPenaltyStretch", t.LeftPenaltyStretch, (-hl + da_d, -da_w), (-hl + da_d, da_w)),
        ("RightPenaltyStretch", t.RightPenaltyStretch, (hl - da_d, -da_w), (hl - da_d, da_w)),
        ("LeftFieldLeftPenaltyStretch", t.LeftFieldLeftPenaltyStretch, (-hl, -da_w), (-hl + da_d, -da_w)),
        ("LeftFieldRightPenaltyStretch", t.LeftFieldRightPenaltyStretch, (-hl, da_w), (-hl + da_d, da_w)),
        ("RightFieldLeftPenaltyStretch", t.RightFieldLeftPenaltyStretch, (hl, da_w), (hl - da_d, da_w)),
        ("RightFieldRightPenaltyStretch", t.RightFieldRightPenaltyStretch, (hl, -da_w), (hl - da_d, -da_w)),
    ]
    for name, kind, p1, p2 in lines:
        line = f.field_lines.add()
        line.name, line.type, line.thickness = name, kind, line_mm
        line.p1.x, line.p1.y = p1
        line.p2.x, line.p2.y = p2
    arc = f.field_arcs.add()
    arc.name, arc.type, arc.thickness = "CenterCircle", t.CenterCircle, line_mm
    arc.center.x, arc.center.y = 0.0, 0.0
    arc.radius, arc.a1, arc.a2 = field.center_circle_radius_m * MM, 0.0, 2 * math.pi
    for camera in cameras:
        cx, cy = camera.centre
        c = g.calib.add()
        c.camera_id, c.focal_length = camera.camera_id, 390.0
        c.principal_point_x, c.principal_point_y, c.distortion = 390.0, 290.0, 0.0
        c.q0, c.q1, c.q2, c.q3 = 1.0, 0.0, 0.0, 0.0  # looking straight down
        c.tx, c.ty, c.tz = -cx * MM, cy * MM, 4000.0
        c.derived_camera_world_tx, c.derived_camera_world_ty, c.derived_camera_world_tz = cx * MM, cy * MM, 4000.0
        c.pixel_image_width, c.pixel_image_height = 780, 580
    packet.source = wrapper_pb.SSL_SOURCE_OTHER
    return packet.SerializeToString()


def field_from_geometry(size: geometry_pb.SSL_GeometryFieldSize, base: FieldGeometry) -> FieldGeometry:
    """The field a geometry packet describes, the values it lacks taken from ``base``. ValueError
    naming the field and its bounds when a value is outside what :class:`FieldGeometry` allows."""
    values = {
        "field_length_m": size.field_length / MM,
        "field_width_m": size.field_width / MM,
        "goal_width_m": size.goal_width / MM,
        "goal_depth_m": size.goal_depth / MM,
        "boundary_width_m": size.boundary_width / MM,
    }
    optional = {
        "penalty_area_depth": "defense_area_depth_m",
        "penalty_area_width": "defense_area_width_m",
        "center_circle_radius": "center_circle_radius_m",
        "goal_center_to_penalty_mark": "penalty_mark_distance_m",
        "goal_height": "goal_height_m",
    }
    for wire, name in optional.items():
        if size.HasField(wire):
            values[name] = getattr(size, wire) / MM
    specs = {s.name: s for s in param_specs(FieldGeometry)}
    for name, value in values.items():
        spec = specs[name]
        lo, hi = spec.min, spec.max
        if not math.isfinite(value) or (lo is not None and value < lo) or (hi is not None and value > hi):
            raise ValueError(f"geometry {name} = {value:g} m is outside {lo:g} to {hi:g} m")
    return dataclasses.replace(base, **values)


# ----- commands out ----------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class CommandOut:
    """What one robot is told this frame: local velocities (forward along its heading, left
    across it, counter-clockwise turn) and its dribbler and kicker."""

    robot_id: int
    forward_mps: float
    left_mps: float
    angular_radps: float
    dribble: bool = False
    kick_speed_mps: float = 0.0
    chip: bool = False


def grsim_packet(commands: Iterable[CommandOut], *, yellow: bool, timestamp: float, chip_angle_deg: float) -> bytes:
    """grSim's command packet (``grSim_Packet.commands``) for one team's robots."""
    packet = grsim_pb.grSim_Packet()
    c = packet.commands
    c.timestamp, c.isteamyellow = timestamp, yellow
    angle = math.radians(chip_angle_deg)
    for cmd in commands:
        r = c.robot_commands.add()
        r.id = cmd.robot_id
        r.veltangent, r.velnormal, r.velangular = cmd.forward_mps, cmd.left_mps, cmd.angular_radps
        speed = cmd.kick_speed_mps
        r.kickspeedx = speed * math.cos(angle) if cmd.chip else speed
        r.kickspeedz = speed * math.sin(angle) if cmd.chip else 0.0
        r.spinner, r.wheelsspeed = cmd.dribble, False
    return packet.SerializeToString()


def robot_control(commands: Iterable[CommandOut], *, chip_angle_deg: float) -> bytes:
    """The simulation protocol's ``RobotControl`` for one team's robots (local velocities)."""
    packet = control_pb.RobotControl()
    for cmd in commands:
        r = packet.robot_commands.add()
        r.id = cmd.robot_id
        v = r.move_command.local_velocity
        v.forward, v.left, v.angular = cmd.forward_mps, cmd.left_mps, cmd.angular_radps
        if cmd.kick_speed_mps > 0.0:
            r.kick_speed = cmd.kick_speed_mps
            r.kick_angle = chip_angle_deg if cmd.chip else 0.0
        r.dribbler_speed = DRIBBLER_RPM if cmd.dribble else 0.0
    return packet.SerializeToString()
