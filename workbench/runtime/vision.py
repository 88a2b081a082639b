"""The vision module: all that skills know of the world, one frame at a time.

``perfect`` hands over the true world. ``realistic`` behaves like SSL-Vision plus a team's
tracker: Gaussian position and heading noise, about 35 ms of delay, dropped detections, and
velocities estimated by an alpha-beta filter from the noisy positions (never the true ones).
"""

from __future__ import annotations

import enum
import math
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from workbench.model.geometry import wrap_angle
from workbench.model.world import BallState, RobotState, Team

__all__ = ["BallObservation", "RobotObservation", "Track", "VisionFrame", "VisionModule", "VisionPreset"]


class VisionPreset(enum.Enum):
    PERFECT = "perfect"
    REALISTIC = "realistic"


@dataclass(slots=True)
class BallObservation:
    x: float
    y: float
    z: float
    vx: float
    vy: float
    seen: bool = True  # False: not detected this frame, the tracker's estimate

    @property
    def speed(self) -> float:
        return math.hypot(self.vx, self.vy)


@dataclass(slots=True)
class RobotObservation:
    team: Team
    robot_id: int
    x: float
    y: float
    heading: float
    vx: float
    vy: float
    omega: float
    seen: bool = True


@dataclass(slots=True)
class VisionFrame:
    """One vision frame: what the skills see this frame."""

    frame_number: int
    time_s: float
    ball: BallObservation
    ours: dict[int, RobotObservation] = field(default_factory=dict)
    theirs: dict[int, RobotObservation] = field(default_factory=dict)

    def robot(self, team: Team, robot_id: int) -> RobotObservation:
        return (self.ours if team is Team.OURS else self.theirs)[robot_id]


@dataclass(frozen=True, slots=True)
class _Realism:
    position_noise_m: float = 0.002
    ball_noise_m: float = 0.002
    heading_noise_rad: float = 0.01
    delay_s: float = 0.035
    drop_probability: float = 0.05
    alpha: float = 0.5  # alpha-beta tracker gains
    beta: float = 0.1


class Track:
    """Alpha-beta tracker for one object's (x, y[, heading]): the realistic preset's and SSL vision in's.

    A measurement far from the prediction (a kick, a collision, a robot moved by hand) is a
    new motion, not noise: the tracker restarts from it, with the velocity of the last two
    measurements, instead of taking seconds to catch up.
    """

    __slots__ = ("x", "y", "h", "vx", "vy", "w", "started", "last_x", "last_y", "since_s")

    JUMP_M = 0.02  # 10 sigma of the position noise

    def __init__(self) -> None:
        self.x = self.y = self.h = self.vx = self.vy = self.w = 0.0
        self.last_x = self.last_y = self.since_s = 0.0
        self.started = False

    def update(self, x: float | None, y: float, h: float, dt: float, a: float, b: float) -> None:
        if not self.started:
            if x is not None:
                self.x, self.y, self.h, self.started = x, y, h, True
                self.last_x, self.last_y, self.since_s = x, y, 0.0
            return
        self.since_s += dt
        px, py, ph = self.x + self.vx * dt, self.y + self.vy * dt, self.h + self.w * dt
        if x is None:  # dropped: coast on the prediction
            self.x, self.y, self.h = px, py, ph
            return
        rx, ry, rh = x - px, y - py, wrap_angle(h - ph)
        if rx * rx + ry * ry > self.JUMP_M * self.JUMP_M:
            self.vx, self.vy = (x - self.last_x) / self.since_s, (y - self.last_y) / self.since_s
            self.x, self.y, self.h = x, y, wrap_angle(ph + a * rh)
        else:
            self.x, self.y, self.h = px + a * rx, py + a * ry, wrap_angle(ph + a * rh)
            self.vx += b * rx / dt
            self.vy += b * ry / dt
        self.w += b * rh / dt
        self.last_x, self.last_y, self.since_s = x, y, 0.0


class OwnView:
    """One of our robots in the current vision frame, for its skills: ``me``, the robot itself (what
    they read as ``Skill.me``; None if the frame has no such robot), and ``ball``, the ball seen
    from it as (ahead, left) in metres, which ``Skill.has_ball`` works out for all of the robot's
    skills the first time one asks in a frame (None until then). The VisionModule renews both
    with every frame it makes."""

    __slots__ = ("me", "ball")

    def __init__(self, me: RobotObservation | None) -> None:
        self.me = me
        self.ball: tuple[float, float] | None = None


class VisionModule:
    """Turns the true world into the frame skills see; ``current`` is the latest frame (made only
    by ``observe``: our robots' own views follow it)."""

    def __init__(self, preset: VisionPreset, *, frame_dt_s: float, rng: np.random.Generator) -> None:
        self.preset = preset
        self._perfect = preset is VisionPreset.PERFECT
        self.frame_dt_s = frame_dt_s
        self._rng = rng
        self._realism = _Realism()
        self._delay_frames = round(self._realism.delay_s / frame_dt_s)
        # Frames between the world and what a frame shows of it (motion control predicts across it).
        self.latency_frames = 0 if preset is VisionPreset.PERFECT else self._delay_frames
        self._pending: deque[tuple[BallState, list[RobotState]]] = deque()
        self._tracks: dict[tuple[Team, int], Track] = {}
        self._ball_track = Track()
        self._own_views: dict[int, OwnView] = {}
        self.current: VisionFrame = VisionFrame(0, 0.0, BallObservation(0, 0, 0, 0, 0, seen=False))

    def own_view(self, robot_id: int) -> OwnView:
        """Our robot ``robot_id``'s view of every frame from now on (one a robot, shared by its skills)."""
        view = self._own_views.get(robot_id)
        if view is None:
            view = self._own_views[robot_id] = OwnView(self.current.ours.get(robot_id))
        return view

    def _show(self, frame: VisionFrame) -> VisionFrame:
        """Make ``frame`` the current one, and each robot's own view of it."""
        self.current = frame
        ours = frame.ours
        for robot_id, view in self._own_views.items():
            view.me = ours.get(robot_id)
            view.ball = None
        return frame

    def forget(self) -> None:
        """Drop the delayed frames and the trackers' estimates: the world jumped (a restored
        recording), so the next frame is seen afresh instead of blending into the old one."""
        self._pending.clear()
        self._tracks.clear()
        self._ball_track = Track()

    def observe(self, frame_number: int, time_s: float, ball: BallState, robots: Sequence[RobotState]) -> VisionFrame:
        """Build (and keep as ``current``) the frame for this instant of the true world."""
        if self._perfect:  # the frame loop calls observe_values directly (no states built)
            keys = [(r.team, r.robot_id) for r in robots]
            values = [v for r in robots for v in (r.x, r.y, r.heading, r.vx, r.vy, r.omega)]
            return self.observe_values(frame_number, time_s, ball, keys, values)
        return self._show(self._realistic(frame_number, time_s, ball, robots))

    @property
    def perfect(self) -> bool:
        return self._perfect

    def observe_values(
        self,
        frame_number: int,
        time_s: float,
        ball: BallState,
        keys: Sequence[tuple[Team, int]],
        values: Sequence[float],
    ) -> VisionFrame:
        """Perfect vision's :meth:`observe` from the simulator's flat robot values
        (``Simulator.robot_values``; robot ``keys`` in the same order), with no states built."""
        assert self._perfect, "realistic vision observes states: use observe()"
        ours: dict[int, RobotObservation] = {}
        theirs: dict[int, RobotObservation] = {}
        v = iter(values)  # six values a robot: zip takes them in turn
        for (team, robot_id), x, y, heading, vx, vy, omega in zip(keys, v, v, v, v, v, v, strict=True):
            (ours if team is Team.OURS else theirs)[robot_id] = RobotObservation(
                team, robot_id, x, y, heading, vx, vy, omega
            )
        return self._show(
            VisionFrame(frame_number, time_s, BallObservation(ball.x, ball.y, ball.z, ball.vx, ball.vy), ours, theirs)
        )

    def _realistic(
        self, frame_number: int, time_s: float, ball: BallState, robots: Sequence[RobotState]
    ) -> VisionFrame:
        cfg, rng, dt = self._realism, self._rng, self.frame_dt_s
        # Snapshot copies: the simulator's objects change under us.
        self._pending.append(
            (
                BallState(ball.x, ball.y, ball.z),
                [RobotState(r.team, r.robot_id, r.x, r.y, r.heading) for r in robots],
            )
        )
        if len(self._pending) <= self._delay_frames:
            seen_ball, seen_robots = self._pending[0]
        else:
            seen_ball, seen_robots = self._pending.popleft()
        # One draw of every random number a frame, in a fixed order: reproducible by seed.
        n = len(seen_robots)
        # As plain floats and bools (``tolist``): a vision frame holds Python values only, never
        # numpy scalars (a numpy bool in a skill's result once broke saving a recording).
        noise = rng.normal(size=3 * n + 2).tolist()
        drops = (rng.random(n + 1) < cfg.drop_probability).tolist()
        bt = self._ball_track
        if not bt.started:  # an object is always detected in the first frame it is seen
            drops[n] = False
        if drops[n]:
            bt.update(None, 0.0, 0.0, dt, cfg.alpha, cfg.beta)
        else:
            bt.update(
                seen_ball.x + noise[3 * n] * cfg.ball_noise_m,
                seen_ball.y + noise[3 * n + 1] * cfg.ball_noise_m,
                0.0,
                dt,
                cfg.alpha,
                cfg.beta,
            )
        frame = VisionFrame(
            frame_number,
            time_s,
            BallObservation(bt.x, bt.y, seen_ball.z, bt.vx, bt.vy, seen=not drops[n]),
        )
        for i, r in enumerate(seen_robots):
            track = self._tracks.get((r.team, r.robot_id))
            if track is None:
                track = self._tracks[(r.team, r.robot_id)] = Track()
            if not track.started:
                drops[i] = False
            if drops[i]:
                track.update(None, 0.0, 0.0, dt, cfg.alpha, cfg.beta)
            else:
                track.update(
                    r.x + noise[3 * i] * cfg.position_noise_m,
                    r.y + noise[3 * i + 1] * cfg.position_noise_m,
                    r.heading + noise[3 * i + 2] * cfg.heading_noise_rad,
                    dt,
                    cfg.alpha,
                    cfg.beta,
                )
            obs = RobotObservation(
                r.team, r.robot_id, track.x, track.y, track.h, track.vx, track.vy, track.w, seen=not drops[i]
            )
            (frame.ours if r.team is Team.OURS else frame.theirs)[r.robot_id] = obs
        return frame
