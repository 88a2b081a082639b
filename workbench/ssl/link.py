"""A Session's link to SSL networks: vision in, commands out, vision out, commands in.

:class:`SslLink` is the ``external`` hook a :class:`workbench.runtime.runner.Session` calls: at
the start of each frame (:meth:`SslLink.pull`) and after motion control (:meth:`SslLink.push`).

- **Vision in** (:class:`VisionIn`): ``SSL_WrapperPacket`` datagrams (multicast or unicast),
  from one source at a time; the cameras' detections merged into one alpha-beta track per
  object (the realistic vision preset's tracker, fed each camera's capture times), predicted
  to the moment of the frame; the field from geometry packets. ``pull`` puts that world into
  the session (``Session.restore_world``), so skills, validations, the scene and the recorder
  see it as they see a simulated one.
- **Commands out** (:class:`CommandsOut`): every one of our robots' drive command after motion
  control, with its dribbler and kick, as grSim's packets or the simulation protocol's
  ``RobotControl``; zero velocities for a robot not seen (or for all, when vision is lost)
  longer than ``vision_lost_s``.
- **Vision out** (:class:`VisionOut`): the session's simulated world as SSL-Vision packets,
  one per camera, every frame, with a geometry packet every second.
- **Commands in** (:class:`CommandsIn`): ``RobotControl`` for one team's robots of the
  session's simulator (a team's own AI, or a second workbench, drives them); a robot without a
  fresh command stands still. It answers each packet with a ``RobotControlResponse``.

Bad input on the wire is counted by kind (``Counters``) and shown in :meth:`SslLink.status_line`;
a receive drains at most ``MAX_DATAGRAMS_A_POLL`` datagrams, so a flood never stalls a frame.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import select
import socket
import struct
import time
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from google.protobuf.message import DecodeError

from workbench.config.params import ParamsError
from workbench.model.field import FieldGeometry
from workbench.model.world import BallState, RobotState, Team
from workbench.runtime.vision import Track
from workbench.ssl.options import Address, Color, SslOptions
from workbench.ssl.wire import (
    MAX_ROBOT_ID,
    MM,
    Camera,
    CommandOut,
    Frame,
    RobotSeen,
    cameras_for,
    common_pb,
    control_pb,
    detection_packets,
    error_pb,
    feedback_pb,
    field_from_geometry,
    geometry_packet,
    grsim_packet,
    robot_control,
    wrapper_pb,
)

if TYPE_CHECKING:
    from workbench.runtime.runner import Session
    from workbench.sim.physics import Action

__all__ = ["CommandsIn", "CommandsOut", "SslLink", "SslOptions", "VisionIn", "VisionOut"]

MAX_PACKET_BYTES = 16384  # an SSL-Vision packet is under 2 kB; geometry with 8 cameras under 4 kB
MAX_DATAGRAMS_A_POLL = 512
MAX_ROBOTS_A_COLOR = 2 * (MAX_ROBOT_ID + 1)  # more in one camera frame is not a real field
FIELD_LIMIT_MM = 20000.0  # |x|, |y| of a plausible detection
SAME_INSTANT_S = 0.004  # two cameras' views of one object closer in time than this: the first counts
RATE_WINDOW_S = 1.0
_ALPHA, _BETA = 0.5, 0.1  # the alpha-beta tracker's gains (as the realistic vision preset)
_SO_TIMESTAMPNS = getattr(socket, "SO_TIMESTAMPNS", 35)  # Linux: the kernel's receive time of each datagram
_STAMP_SPACE = socket.CMSG_SPACE(16)


@dataclass
class Counters:
    """Datagrams by what became of them (shown on the page; tests read them)."""

    packets: int = 0  # datagrams received
    detections: int = 0  # detection frames used
    geometry: int = 0  # geometry packets used
    undecodable: int = 0  # not protobuf of the expected message (garbage, truncated)
    wrong_type: int = 0  # decodes, but is not the expected message (required fields missing, empty)
    oversized: int = 0  # over MAX_PACKET_BYTES: dropped unread
    out_of_order: int = 0  # older than the camera's last frame
    other_source: int = 0  # from a second sender on the same address
    implausible: int = 0  # objects or values no field has (NaN, 50 m away, robot id 99, bad geometry)
    errors: int = 0  # socket errors (a peer's port closed, ...)

    def problems(self) -> dict[str, int]:
        """The counts of bad input that are not zero."""
        keys = ("undecodable", "wrong_type", "oversized", "out_of_order", "other_source", "implausible", "errors")
        return {k: getattr(self, k) for k in keys if getattr(self, k)}


def _receiver(address: Address) -> socket.socket:
    """A non-blocking UDP socket receiving on ``address`` (joining it when it is a multicast group)."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
    try:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 20)
        if address.multicast:
            sock.bind(("", address.port))
            group = struct.pack("4s4s", socket.inet_aton(address.host), socket.inet_aton("0.0.0.0"))
            sock.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP, group)
        else:
            sock.bind((address.host, address.port))
    except OSError:
        sock.close()
        raise
    with contextlib.suppress(OSError):  # without it, a datagram's arrival is when it is read
        sock.setsockopt(socket.SOL_SOCKET, _SO_TIMESTAMPNS, 1)
    sock.setblocking(False)
    return sock


def _sender() -> socket.socket:
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
    sock.setblocking(False)
    return sock


def _drain(sock: socket.socket, counters: Counters) -> list[tuple[bytes, Any, float]]:
    """The datagrams waiting on ``sock`` (at most MAX_DATAGRAMS_A_POLL): data, sender and when it
    arrived (the kernel's receive time, wall clock, where the socket has SO_TIMESTAMPNS; else now)."""
    out: list[tuple[bytes, Any, float]] = []
    for _ in range(MAX_DATAGRAMS_A_POLL):
        try:
            data, ancillary, _, sender = sock.recvmsg(65536, _STAMP_SPACE)
        except (BlockingIOError, InterruptedError):
            break
        except OSError:  # e.g. ECONNREFUSED: an earlier send reached a closed port
            counters.errors += 1
            continue
        arrived = time.time()
        for level, kind, value in ancillary:
            if level == socket.SOL_SOCKET and kind == _SO_TIMESTAMPNS and len(value) >= 16:
                seconds, nanoseconds = struct.unpack("qq", value[:16])
                arrived = seconds + nanoseconds * 1e-9
        counters.packets += 1
        if len(data) > MAX_PACKET_BYTES:
            counters.oversized += 1
            continue
        out.append((data, sender, arrived))
    return out


def _finite(*values: float) -> bool:
    return all(map(math.isfinite, values))


class _Object:
    """One tracked object: the alpha-beta track, the capture time of its last measurement and
    when (on this machine's clock) that measurement arrived."""

    __slots__ = ("track", "t_capture", "received")

    def __init__(self) -> None:
        self.track = Track()
        self.t_capture = -math.inf
        self.received = -math.inf

    def measure(self, t_capture: float, x: float, y: float, h: float, received: float) -> None:
        dt = t_capture - self.t_capture
        if self.track.started and dt < SAME_INSTANT_S:  # another camera's view of the same instant
            return
        if self.track.started and dt > 1.0:  # gone for a while: start afresh
            self.track = Track()
        self.track.update(x, y, h, dt if self.track.started else 0.0, _ALPHA, _BETA)
        self.t_capture, self.received = t_capture, received


@dataclass
class _CameraSeen:
    frames: int = 0
    frame_number: int = -1
    t_capture: float = -math.inf
    received: float = -math.inf


@dataclass(frozen=True, slots=True)
class SeenWorld:
    """The tracked world at one instant (SSL colours; the workbench's frame)."""

    ball: BallState | None
    robots: dict[tuple[Color, int], RobotState]


class VisionIn:
    """SSL-Vision in: receive, check, merge the cameras, track; :meth:`world` at any instant."""

    def __init__(self, address: Address, options: SslOptions, *, clock: Any = time.perf_counter) -> None:
        self.address = address
        self.options = options
        self.clock = clock
        self.sock = _receiver(address)
        self.counters = Counters()
        self.cameras: dict[int, _CameraSeen] = {}
        self.source: Any = None
        self.sources: dict[Any, float] = {}  # every sender seen, with when it last sent
        self.field: FieldGeometry | None = None  # from the last good geometry packet
        self.field_problem = ""
        self._base_field: FieldGeometry | None = None
        self._robots: dict[tuple[Color, int], _Object] = {}
        self._ball = _Object()
        self._ball_z = 0.0
        self._lag_s = 0.0  # t_sent - t_capture of the last detection (ssl-vision's own processing)
        self.last_detection = -math.inf  # when (this clock) the last detection frame was used
        self.last_detection_wall = -math.inf  # when (wall clock, the kernel's) it arrived
        self.newest_capture = -math.inf  # the newest t_capture used (any camera)
        self._recent: deque[float] = deque(maxlen=2000)

    def close(self) -> None:
        self.sock.close()

    def set_base_field(self, base: FieldGeometry) -> None:
        """The field whose other values (goal height, robots a team) a geometry packet lacks."""
        self._base_field = base

    @property
    def port(self) -> int:
        """The port bound (the address's, or the one the system chose for port 0)."""
        return int(self.sock.getsockname()[1])

    def poll(self) -> int:
        """Read and use every datagram waiting; how many detection frames were used."""
        before = self.counters.detections
        now = self.clock()
        for data, sender, arrived in _drain(self.sock, self.counters):
            self.receive(data, sender, now, arrived=arrived)
        return self.counters.detections - before

    def receive(self, data: bytes, sender: Any, received: float, *, arrived: float | None = None) -> None:
        """One datagram (read at ``received`` on this clock; ``arrived`` on the wall clock):
        checked, counted, and used when it is a wrapper packet from our source."""
        c = self.counters
        packet = wrapper_pb.SSL_WrapperPacket()
        try:
            packet.ParseFromString(data)
        except DecodeError:
            c.undecodable += 1
            return
        if not packet.IsInitialized() or not (packet.HasField("detection") or packet.HasField("geometry")):
            c.wrong_type += 1
            return
        self.sources[sender] = received
        if len(self.sources) > 64:  # a bound: keep the most recent senders
            for old in sorted(self.sources, key=self.sources.__getitem__)[:32]:
                del self.sources[old]
        if self.source != sender:
            last = self.sources.get(self.source, -math.inf) if self.source is not None else -math.inf
            if self.source is not None and received - last < self.options.vision_lost_s:
                c.other_source += 1  # two senders on one address: keep to the first while it sends
                return
            if self.source is not None:  # a new source: its cameras and clock start afresh
                self.cameras.clear()
                self._robots.clear()
                self._ball = _Object()
            self.source = sender
        if packet.HasField("geometry"):
            self._geometry(packet.geometry)
        if packet.HasField("detection") and self._detection(packet.detection, received):
            self.last_detection_wall = time.time() if arrived is None else arrived

    def _geometry(self, g: Any) -> None:
        base = self._base_field
        if base is None:
            return
        try:
            self.field = field_from_geometry(g.field, base)
        except ValueError as exc:
            self.counters.implausible += 1
            self.field_problem = str(exc)
            return
        self.counters.geometry += 1
        self.field_problem = ""

    def _detection(self, d: Any, received: float) -> bool:
        """Use one detection frame; False when it is refused (counted)."""
        c = self.counters
        t, t_sent = d.t_capture, d.t_sent
        if not (math.isfinite(t) and math.isfinite(t_sent)):
            c.implausible += 1
            return False
        cam = self.cameras.get(d.camera_id)
        if cam is None:
            if len(self.cameras) >= 16:
                c.implausible += 1
                return False
            cam = self.cameras[d.camera_id] = _CameraSeen()
        frame_number = d.frame_number
        if t <= cam.t_capture:
            restarted = frame_number < cam.frame_number and t < cam.t_capture - 10.0
            if not restarted:  # a late or repeated packet: the tracks have moved past it
                c.out_of_order += 1
                return False
        if t > self.newest_capture:
            self.newest_capture = t
        cam.frames += 1
        cam.frame_number, cam.t_capture, cam.received = frame_number, t, received
        c.detections += 1
        self.last_detection = received
        self._recent.append(received)
        self._lag_s = min(max(t_sent - t, 0.0), 0.1)
        sign = -1.0 if self.options.flip else 1.0
        turn = math.pi if self.options.flip else 0.0
        for color, robots in ((Color.BLUE, d.robots_blue), (Color.YELLOW, d.robots_yellow)):
            if len(robots) > MAX_ROBOTS_A_COLOR:
                c.implausible += 1
                continue
            for r in robots:
                x, y, robot_id, orientation = r.x, r.y, r.robot_id, r.orientation  # each read once (upb)
                if not (-FIELD_LIMIT_MM < x < FIELD_LIMIT_MM and -FIELD_LIMIT_MM < y < FIELD_LIMIT_MM
                        and math.isfinite(orientation) and robot_id <= MAX_ROBOT_ID and r.HasField("robot_id")):
                    c.implausible += 1  # (NaN fails the range tests too)
                    continue
                key = (color, robot_id)
                obj = self._robots.get(key)
                if obj is None:
                    obj = self._robots[key] = _Object()
                h = orientation + turn if r.HasField("orientation") else obj.track.h
                obj.measure(t, sign * x / MM, sign * y / MM, math.atan2(math.sin(h), math.cos(h)), received)
        best = None
        ball = self._ball
        px, py = ball.track.x, ball.track.y
        if ball.track.started:
            dt = min(max(t - ball.t_capture, 0.0), 1.0)
            px, py = px + ball.track.vx * dt, py + ball.track.vy * dt
        for b in d.balls:
            bx, by = b.x, b.y
            if not (-FIELD_LIMIT_MM < bx < FIELD_LIMIT_MM and -FIELD_LIMIT_MM < by < FIELD_LIMIT_MM
                    and math.isfinite(b.z)):
                c.implausible += 1
                continue
            x, y = sign * bx / MM, sign * by / MM
            # The ball the track expects (nearest its prediction), else the most confident.
            score = math.hypot(x - px, y - py) if ball.track.started else -b.confidence
            if best is None or score < best[0]:
                best = (score, x, y, b.z / MM if b.HasField("z") else 0.0)
        if best is not None:
            ball.measure(t, best[1], best[2], 0.0, received)
            self._ball_z = max(best[3], 0.0)
        return True

    # ----- reading ---------------------------------------------------------------------------

    def lost(self, now: float) -> bool:
        return now - self.last_detection > self.options.vision_lost_s

    def world(self, now: float) -> SeenWorld:
        """Every tracked object predicted to ``now`` (this clock), across ssl-vision's own lag."""
        lost_s = self.options.vision_lost_s
        robots: dict[tuple[Color, int], RobotState] = {}
        for (color, robot_id), obj in self._robots.items():
            age = now - obj.received
            if age > 10 * lost_s:
                continue
            tr, dt = obj.track, min(max(age, 0.0) + self._lag_s, lost_s)
            team = Team.OURS if color is self.options.team else Team.THEIRS
            robots[(color, robot_id)] = RobotState(team, robot_id, tr.x + tr.vx * dt, tr.y + tr.vy * dt,
                                                   math.atan2(math.sin(tr.h + tr.w * dt), math.cos(tr.h + tr.w * dt)),
                                                   tr.vx, tr.vy, tr.w)
        ball = None
        b = self._ball
        if b.track.started and now - b.received <= 10 * lost_s:
            tr, dt = b.track, min(max(now - b.received, 0.0) + self._lag_s, lost_s)
            ball = BallState(tr.x + tr.vx * dt, tr.y + tr.vy * dt, self._ball_z, tr.vx, tr.vy)
        return SeenWorld(ball, robots)

    def age_s(self, color: Color, robot_id: int, now: float) -> float:
        """How long ago the robot was last measured (infinite: never)."""
        obj = self._robots.get((color, robot_id))
        return math.inf if obj is None else now - obj.received

    def rate_hz(self, now: float) -> float:
        """Detection frames a second over the last second (every camera's)."""
        return sum(1 for t in self._recent if now - t <= RATE_WINDOW_S) / RATE_WINDOW_S

    def status(self, now: float) -> dict[str, Any]:
        active = sorted(i for i, cam in self.cameras.items() if now - cam.received <= RATE_WINDOW_S)
        stale = sorted(i for i, cam in self.cameras.items() if now - cam.received > RATE_WINDOW_S)
        senders = [s for s, t in self.sources.items() if now - t <= RATE_WINDOW_S]
        age = now - self.last_detection
        return {
            "address": str(self.address),
            "rate_hz": round(self.rate_hz(now), 1),
            "cameras": active,
            "stale_cameras": stale,
            "last_packet_age_s": None if math.isinf(age) else round(age, 3),
            "lost": self.lost(now),
            "sources": len(senders),
            "source": None if self.source is None else f"{self.source[0]}:{self.source[1]}",
            "field": None if self.field is None else [self.field.field_length_m, self.field.field_width_m],
            "field_problem": self.field_problem,
            "counters": dataclasses.asdict(self.counters),
        }


class CommandsOut:
    """Our robots' commands to grSim (``grsim://``) or a simulation-protocol simulator (``sim://``)."""

    def __init__(self, address: Address, options: SslOptions, *, chip_angle_deg: float) -> None:
        self.address = address
        self.options = options
        self.chip_angle_deg = chip_angle_deg
        self.sock = _sender()
        self.sent = 0
        self.counters = Counters()  # the simulator's answers (sim://) and send errors
        self.reported: deque[str] = deque(maxlen=5)  # the simulator's last error messages

    def close(self) -> None:
        self.sock.close()

    def send(self, commands: Sequence[CommandOut]) -> None:
        if self.address.scheme == "grsim":
            data = grsim_packet(commands, yellow=self.options.team is Color.YELLOW, timestamp=time.time(),
                                chip_angle_deg=self.chip_angle_deg)
        else:
            data = robot_control(commands, chip_angle_deg=self.chip_angle_deg)
        try:
            self.sock.sendto(data, (self.address.host, self.address.port))
            self.sent += 1
        except OSError:
            self.counters.errors += 1
        if self.address.scheme == "sim":
            self._read_answers()

    def _read_answers(self) -> None:
        for data, _, _ in _drain(self.sock, self.counters):
            answer = feedback_pb.RobotControlResponse()
            try:
                answer.ParseFromString(data)
            except DecodeError:
                self.counters.undecodable += 1
                continue
            if not answer.IsInitialized():
                self.counters.wrong_type += 1
                continue
            for error in answer.errors:
                self.reported.append(f"{error.code}: {error.message}"[:200])

    def status(self) -> dict[str, Any]:
        return {"address": str(self.address), "sent": self.sent, "simulator_errors": list(self.reported),
                "counters": dataclasses.asdict(self.counters)}


class VisionOut:
    """The session's simulated world as SSL-Vision packets to ``udp://HOST:PORT``."""

    def __init__(self, address: Address, options: SslOptions, field_geometry: FieldGeometry) -> None:
        self.address = address
        self.options = options
        self.sock = _sender()
        if address.multicast:
            self.sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 1)
        self.set_field(field_geometry)
        self.frames = 0
        self.sent = 0
        self.errors = 0
        self._next_geometry = -math.inf

    def set_field(self, field_geometry: FieldGeometry) -> None:
        self.field = field_geometry
        self.cameras: list[Camera] = cameras_for(field_geometry, self.options.cameras)
        self._geometry = geometry_packet(field_geometry, self.cameras)
        self._next_geometry = -math.inf

    def close(self) -> None:
        self.sock.close()

    def publish(self, session: Session, now: float) -> None:
        """One frame of the session's true world, a packet per camera (and geometry when due)."""
        if session.system.field != self.field:
            self.set_field(session.system.field)
        ours, theirs = self.options.team, self.options.team.other
        ball = session.ball
        robots = [RobotSeen(ours if r.team is Team.OURS else theirs, r.robot_id, r.x, r.y, r.heading)
                  for r in session.robot_list]
        wall = time.time()
        n = self.frames
        packets = detection_packets(Frame((ball.x, ball.y, ball.z), robots), self.cameras,
                                    frame_numbers=[n] * len(self.cameras), t_capture=wall, t_sent=wall,
                                    flip=self.options.flip)
        self.frames += 1
        if now >= self._next_geometry:
            packets.append(self._geometry)
            self._next_geometry = now + self.options.geometry_period_s
        for data in packets:
            try:
                self.sock.sendto(data, (self.address.host, self.address.port))
                self.sent += 1
            except OSError:
                self.errors += 1

    def status(self) -> dict[str, Any]:
        return {"address": str(self.address), "frames": self.frames, "packets": self.sent,
                "cameras": len(self.cameras), "errors": self.errors}


@dataclass
class _Command:
    forward: float
    left: float
    angular: float
    local: bool
    dribble: bool
    kick_speed: float
    chip: bool
    received: float


class CommandsIn:
    """``RobotControl`` for one colour's robots of the session's simulator, on ``HOST:PORT``."""

    def __init__(self, color: Color, address: Address, options: SslOptions, *, clock: Any = time.perf_counter) -> None:
        self.color = color
        self.address = address
        self.options = options
        self.clock = clock
        self.sock = _receiver(address)
        self.counters = Counters()
        self.latest: dict[int, _Command] = {}
        self.unsupported = 0

    def close(self) -> None:
        self.sock.close()

    @property
    def port(self) -> int:
        return int(self.sock.getsockname()[1])

    def poll(self, session: Session) -> None:
        now = self.clock()
        for data, sender, _ in _drain(self.sock, self.counters):
            packet = control_pb.RobotControl()
            try:
                packet.ParseFromString(data)
            except DecodeError:
                self.counters.undecodable += 1
                continue
            if not packet.IsInitialized():
                self.counters.wrong_type += 1
                continue
            self.counters.detections += 1  # here: RobotControl packets used
            answer = feedback_pb.RobotControlResponse()
            for cmd in packet.robot_commands[:MAX_ROBOTS_A_COLOR]:
                if cmd.id > MAX_ROBOT_ID:
                    self.counters.implausible += 1
                    continue
                move = cmd.move_command
                kind = move.WhichOneof("command") if cmd.HasField("move_command") else None
                if kind == "wheel_velocity":
                    self.unsupported += 1
                    error = answer.errors.add()
                    error.code, error.message = "UNSUPPORTED_WHEEL_VELOCITY", "move with local or global velocity"
                    error.unsupported_capability = error_pb.SIMULATOR_CAPABILITY_MOVE_WHEEL_VELOCITY
                    continue
                if kind == "global_velocity":
                    v = move.global_velocity
                    values = (v.vel_x, v.vel_y, v.vel_angular, False)
                elif kind == "local_velocity":
                    v = move.local_velocity
                    values = (v.forward, v.left, v.angular, True)
                else:
                    values = (0.0, 0.0, 0.0, True)
                kick = cmd.kick_speed if _finite(cmd.kick_speed) and cmd.kick_speed > 0 else 0.0
                if not _finite(*values[:3]):
                    self.counters.implausible += 1
                    continue
                self.latest[cmd.id] = _Command(*values, cmd.dribbler_speed > 0, kick, cmd.kick_angle > 0, now)
                fb = answer.feedback.add()
                fb.id.id, fb.id.team = cmd.id, common_pb.BLUE if self.color is Color.BLUE else common_pb.YELLOW
                key = (Team.OURS if self.color is self.options.team else Team.THEIRS, cmd.id)
                if key in session.motion.index:
                    fb.dribbler_ball_contact = session.sim.ball_in_mouth(key)
            try:
                self.sock.sendto(answer.SerializeToString(), sender)
            except OSError:
                self.counters.errors += 1

    def apply(self, session: Session, actions: list[Action]) -> None:
        """Drive this colour's robots with their commands (zero without a fresh one)."""
        now = self.clock()
        team = Team.OURS if self.color is self.options.team else Team.THEIRS
        out = session.sim.drive_commands
        sign = -1.0 if self.options.flip else 1.0
        driven = {i for (t, _), i in session.motion.index.items() if t is team}
        kept = [a for a in actions if a[0] not in driven]  # the session's own for these robots: dropped
        for (t, robot_id), i in session.motion.index.items():
            if t is not team:
                continue
            cmd = self.latest.get(robot_id)
            if cmd is None or now - cmd.received > self.options.command_timeout_s:
                out[3 * i], out[3 * i + 1], out[3 * i + 2] = 0.0, 0.0, 0.0
                continue
            if cmd.local:
                forward, left = cmd.forward, cmd.left
            else:  # a global velocity in SSL-Vision's frame: into the robot's own
                heading = session.sim.robot((t, robot_id)).heading
                vx, vy = sign * cmd.forward, sign * cmd.left
                forward = vx * math.cos(heading) + vy * math.sin(heading)
                left = -vx * math.sin(heading) + vy * math.cos(heading)
            out[3 * i], out[3 * i + 1], out[3 * i + 2] = forward, left, cmd.angular
            if cmd.dribble or cmd.kick_speed:
                kept.append((i, cmd.dribble, cmd.kick_speed, cmd.chip))
                cmd.kick_speed = 0.0  # a kick is a one-shot: this packet's is used
        actions[:] = sorted(kept)

    def status(self) -> dict[str, Any]:
        return {"address": str(self.address), "team": self.color.value, "robots": sorted(self.latest),
                "unsupported": self.unsupported, "counters": dataclasses.asdict(self.counters)}


@dataclass
class SslLink:
    """The Session's external hook: any of vision in, commands out, vision out, commands in."""

    options: SslOptions = field(default_factory=SslOptions)
    vision_in: VisionIn | None = None
    commands_out: CommandsOut | None = None
    vision_out: VisionOut | None = None
    commands_in: CommandsIn | None = None
    clock: Any = time.perf_counter
    latencies_s: deque[float] = field(default_factory=lambda: deque(maxlen=100_000))
    problem: str = ""  # the last thing the link could not do (shown on the page)
    _pushed_detections: int = 0  # vision in's detection count at the last push
    _applied_field: tuple[FieldGeometry | None, int] | None = None

    @classmethod
    def open(
        cls,
        options: SslOptions,
        *,
        vision_in: Address | None = None,
        commands: Address | None = None,
        vision_out: Address | None = None,
        accept: tuple[Color, Address] | None = None,
        field_geometry: FieldGeometry,
        chip_angle_deg: float = 45.0,
    ) -> SslLink:
        """Open every socket asked for; OSError (closing those opened) if one cannot be."""
        link = cls(options)
        try:
            if vision_in is not None:
                link.vision_in = VisionIn(vision_in, options)
                link.vision_in.set_base_field(field_geometry)
            if commands is not None:
                link.commands_out = CommandsOut(commands, options, chip_angle_deg=chip_angle_deg)
            if vision_out is not None:
                link.vision_out = VisionOut(vision_out, options, field_geometry)
            if accept is not None:
                link.commands_in = CommandsIn(accept[0], accept[1], options)
        except OSError:
            link.close()
            raise
        return link

    def close(self) -> None:
        for part in (self.vision_in, self.commands_out, self.vision_out, self.commands_in):
            if part is not None:
                part.close()

    # ----- the Session's hook ------------------------------------------------------------------

    def pull(self, session: Session) -> None:
        """Frame start: publish the simulated world; read vision and put it into the session."""
        now = self.clock()
        if self.vision_out is not None:
            self.vision_out.publish(session, now)
        if self.commands_in is not None:
            self.commands_in.poll(session)
        vin = self.vision_in
        if vin is None:
            return
        vin.poll()
        applied = (vin.field, id(session))
        if vin.field is not None and vin.field != session.system.field and applied != self._applied_field:
            self._applied_field = applied  # once a session and field: a play that does not fit stays as it was
            self._use_field(session, vin.field)
        seen = vin.world(now)
        index = session.motion.index
        robots = [r for r in seen.robots.values() if (r.team, r.robot_id) in index]
        if seen.ball is not None or robots:
            # Motion control goes on from the velocities it commanded (as a team's controller
            # does), not from the tracker's estimates, which lag behind a turning robot.
            motion = session.motion
            commanded = [(key, motion.velocity(key)) for key in motion.keys]
            session.restore_world(seen.ball or session.ball, robots, destinations=session.destinations)
            for key, velocity in commanded:
                motion.set_velocity(key, *velocity)

    def _use_field(self, session: Session, field_geometry: FieldGeometry) -> None:
        """The field of the geometry packets: the session runs on it from now (a new run)."""
        old = session.system
        session.system = dataclasses.replace(old, field=field_geometry)
        try:
            session.reset()
        except ParamsError as exc:
            session.system = old
            session.reset()
            self.problem = f"the field from geometry does not fit the play: {exc}"[:300]

    def push(self, session: Session, actions: list[Action]) -> None:
        """After motion control: our robots' commands out; the accepted team's commands in."""
        if self.commands_in is not None:
            self.commands_in.poll(session)
            self.commands_in.apply(session, actions)
        out = self.commands_out
        if out is None:
            return
        now = self.clock()
        vin = self.vision_in
        lost = vin.lost(now) if vin is not None else False
        drive = session.sim.drive_commands
        acts = {a[0]: a for a in actions}
        commands = []
        color = self.options.team
        for robot_id in session.destinations:
            i = session.motion.index[(Team.OURS, robot_id)]
            age = vin.age_s(color, robot_id, now) if vin is not None else 0.0
            if lost or age > self.options.vision_lost_s:
                commands.append(CommandOut(robot_id, 0.0, 0.0, 0.0))
                continue
            _, dribble, kick, chip = acts.get(i, (i, False, 0.0, False))
            commands.append(CommandOut(robot_id, drive[3 * i], drive[3 * i + 1], drive[3 * i + 2], dribble, kick, chip))
        out.send(commands)
        if vin is not None and vin.counters.detections != self._pushed_detections:
            # From the newest packet's arrival (the kernel's time stamp) to its commands sent.
            self.latencies_s.append(time.time() - vin.last_detection_wall)
            self._pushed_detections = vin.counters.detections

    # ----- pacing and status -------------------------------------------------------------------

    def wait_for_vision(self, timeout_s: float) -> bool:
        """Block until a datagram is waiting for vision in (True) or ``timeout_s`` passes."""
        if self.vision_in is None:
            time.sleep(max(timeout_s, 0.0))
            return False
        ready, _, _ = select.select([self.vision_in.sock], [], [], max(timeout_s, 0.0))
        return bool(ready)

    def status(self) -> dict[str, Any]:
        now = self.clock()
        return {
            "vision_in": None if self.vision_in is None else self.vision_in.status(now),
            "commands_out": None if self.commands_out is None else self.commands_out.status(),
            "vision_out": None if self.vision_out is None else self.vision_out.status(),
            "commands_in": None if self.commands_in is None else self.commands_in.status(),
            "team": self.options.team.value,
            "problem": self.problem,
        }

    def status_line(self) -> str:
        """Where the world comes from and what goes out, in one line of markdown."""
        s = self.status()
        parts = []
        vin = s["vision_in"]
        if vin is None:
            parts.append("world: simulator")
        else:
            age = "never" if vin["last_packet_age_s"] is None else f"{1000 * vin['last_packet_age_s']:.0f} ms ago"
            cams = ",".join(map(str, vin["cameras"])) or "none"
            text = (f"world: SSL-Vision at {vin['address']} · {vin['rate_hz']:.0f} packets/s · cameras {cams}"
                    f" · last packet {age}")
            if vin["stale_cameras"]:
                text += f" · silent cameras {','.join(map(str, vin['stale_cameras']))}"
            if vin["lost"]:
                text += " · **vision lost: robots told to stop**"
            if vin["sources"] > 1:
                text += f" · **{vin['sources']} sources** (using {vin['source']})"
            parts.append(text)
            bad = Counters(**vin["counters"]).problems()
            if bad:
                parts.append("dropped: " + ", ".join(f"{k.replace('_', ' ')} {v}" for k, v in bad.items()))
        out = s["commands_out"]
        parts.append(f"commands: {out['address']} ({out['sent']} sent, {s['team']})" if out else "commands: none")
        if s["vision_out"]:
            v = s["vision_out"]
            parts.append(f"vision out: {v['address']} ({v['frames']} frames, {v['cameras']} cameras)")
        if s["commands_in"]:
            c = s["commands_in"]
            parts.append(f"accepting {c['team']} RobotControl on {c['address']} (robots {c['robots']})")
        if s["problem"]:
            parts.append(f"**{s['problem']}**")
        return " · ".join(parts)
