"""The 2D physics simulator: robots, ball, walls and goals on a pymunk space, in metres.

One :meth:`Simulator.step` is one vision frame: ``system.loop.physics_substeps`` pymunk steps
of ``frame_dt / substeps`` each, or more when the ball is fast: a frame gets as many as keep
the ball's travel in one step within ``loop.max_ball_travel_m`` (under its radius), so a shot
never jumps into a wall or robot before the contact catches it, while the slow-ball frames
that make up most of a play pay for three. The ball's height (chips, the robot and goal
heights) is integrated beside the 2D physics.

How the pieces are modelled, and why:

- Robots are a flat-fronted circle (a polygon) driven through a kinematic *control body*
  joined by a ``PivotJoint`` and a ``GearJoint`` with ``max_bias = 0`` and a bounded force and
  torque: the robot follows the commanded velocity but walls and other robots always win.
- Chipmunk moves bodies before it looks for contacts, so a robot at 3 m/s would sink one
  substep's travel (16.7 mm at 180 Hz) into a wall before anything stops it. Robots therefore
  collide with walls and each other through a *hull*, the robot polygon grown by a margin
  larger than a substep's travel, and its contacts are made speculative in a pre-solve
  callback (see :mod:`workbench.sim.speculative`, C that Chipmunk calls directly): a contact
  the robot cannot reach this substep is ignored, and one it can reach lets it close exactly
  the real gap. The ball collides with an exact *skin* instead.
- Ground friction on the ball is a ``PivotJoint`` to the static body with ``max_bias = 0``
  and ``max_force = mass * deceleration`` (Coulomb friction in C: a constant deceleration
  that stops at zero without jitter). A Python ``velocity_func`` doing the same cost more
  than the whole 1-robot step; the force is set once a frame, blending the slide-to-roll
  change inside the frame where it happens. The Python ``velocity_func`` runs only while the
  ball is airborne, to integrate its height each substep.
- Height decides what the ball meets through its collision-filter mask (no callback on ball
  contacts): above ``robot.height_m`` it passes over robots, above ``goal_height_m`` over the
  goal walls; field walls always stop it.
- Restitution comes from shape elasticities (Chipmunk multiplies the pair): the ball has 1,
  walls ``ball.wall_restitution``, robot skins ``ball.robot_restitution``.

Reading every robot and driving every robot, once a frame, is compiled code
(``robots_read``/``robots_drive`` in ``native.c``, :mod:`workbench.sim.native`); pymunk's private
names it needs are in :mod:`workbench.sim.pymunk_edge`.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import pymunk

from workbench.model.system import SystemParams
from workbench.model.world import BallState, RobotCommand, RobotKey, RobotState, Team
from workbench.sim import native, pymunk_edge, speculative

__all__ = ["Action", "Simulator"]

# A robot's dribbler and kicker this frame: (robot index in the order added, dribble, kick
# speed in m/s (0: none), chip). A plain tuple: the frame loop builds a few every frame.
Action = tuple[int, bool, float, bool]

GRAVITY_MPS2 = 9.81
# A landing ball slower than this (vertically) stays on the carpet instead of bouncing again.
LANDING_SPEED_MPS = 0.3
# The most physics steps a frame, however fast the ball (20 a frame: 0.4 m at 0.02 m a step).
MAX_SUBSTEPS = 20
# The dribbler lets go once the ball is this far from the mouth point.
DRIBBLE_SLIP_DISTANCE_M = 0.02
# Robot drive force and torque as a multiple of what the rated acceleration needs: enough
# headroom to follow motion control, finite so walls and robots stop it. 5 (15 m/s^2 for
# the default robot) lets a hard stop shake off a ball the dribbler holds with 0.6 N
# (13 m/s^2 on a 46 g ball); 3 would make the ball impossible to lose by braking alone.
DRIVE_FORCE_FACTOR = 5.0
# Hull margin as a multiple of one substep's travel at top speed (robots rotate, and get
# pushed a little faster than their top speed).
HULL_SPEED_FACTOR = 1.3
# Safety factor on how much a robot's velocity can change within one substep.
SPECULATIVE_SLACK_FACTOR = 1.5
# Fraction of an overlap the solver removes per (longest) substep (Chipmunk's default is
# ~2.6 % at 240 Hz); robots never overlap, so this only matters for the ball.
OVERLAP_CORRECTION_PER_STEP = 0.2
ROBOT_POLY_VERTICES = 18
WALL_THICKNESS_M = 0.5
GOAL_WALL_THICKNESS_M = 0.02
# Behind each goal's back wall and outside its posts, ball-only plates stop a fast ball that
# would otherwise cross the 2 cm wall within one substep; robots do not see them.
GOAL_BACKING_DEPTH_M = 0.1
ROBOT_FRICTION = 0.5
WALL_FRICTION = 0.4

_get_position = pymunk_edge.get_position
_get_angle = pymunk_edge.get_angle
_get_velocity = pymunk_edge.get_velocity
_ffi, _lib = native.ffi, native.lib

# Collision categories (filter bits) and types (pre-solve handlers).
_CAT_HULL = 1
_CAT_SKIN = 2
_CAT_BALL = 4
_CAT_WALL = 8
_CAT_GOAL = 16
_TYPE_HULL = 1
_TYPE_WALL = 2


@dataclass(slots=True, eq=False)
class _Robot:
    """One simulated robot: its body, its control body and its two shapes."""

    key: RobotKey
    body: pymunk.Body
    control: pymunk.Body
    hull: pymunk.Poly
    skin: pymunk.Poly
    # Chipmunk pointers of body and control body: the per-frame loop calls Chipmunk directly
    # (a pymunk property costs 3-4 times as much, and it runs for every robot every frame).
    body_ptr: Any
    control_ptr: Any


def _robot_vertices(radius_m: float, front_distance_m: float) -> list[tuple[float, float]]:
    """Polygon of the robot outline: the circle with the chord at ``front_distance_m`` cut."""
    half_angle = math.acos(min(front_distance_m / radius_m, 1.0))
    span = 2.0 * math.pi - 2.0 * half_angle
    count = ROBOT_POLY_VERTICES
    return [
        (
            radius_m * math.cos(half_angle + span * k / (count - 1)),
            radius_m * math.sin(half_angle + span * k / (count - 1)),
        )
        for k in range(count)
    ]


class Simulator:
    """The true world of one trial: robots, ball, walls and goals, stepped one frame at a time.

    Deterministic: the same sequence of calls gives bit-identical states.

    It owns ``drive_commands``: forward, left (m/s) and omega (rad/s) of every robot in its own
    frame, in the order added, which :meth:`step` drives. Write them with :meth:`set_commands`
    (from :class:`RobotCommand` values), or from C (:class:`workbench.runtime.motion.MotionBatch`
    writes its output there directly).
    """

    def __init__(self, system: SystemParams) -> None:
        self.system = system
        self._robot_c = system.robot
        self._ball_c = system.ball
        self._field = system.field
        self._substeps = system.loop.physics_substeps
        self._frame_dt_s = system.loop.frame_dt_s
        self._dt_s = self._frame_dt_s / self._substeps  # the longest substep (a fast ball makes more)
        # Substeps needed per m/s of ball speed: it moves at most max_ball_travel_m in one.
        self._substeps_per_mps = self._frame_dt_s / system.loop.max_ball_travel_m
        self.substeps_last_frame = 0
        self.time_s: float = 0.0
        self.last_kick: tuple[RobotKey, float, bool] | None = None

        rc = self._robot_c
        self._vertices = _robot_vertices(rc.radius_m, rc.front_distance_m)
        self._moment = pymunk.moment_for_poly(rc.mass_kg, self._vertices)
        self._max_force_n = rc.mass_kg * rc.max_acceleration_mps2 * DRIVE_FORCE_FACTOR
        self._max_torque_nm = self._moment * rc.max_angular_acceleration_radps2 * DRIVE_FORCE_FACTOR
        self._hull_margin_m = HULL_SPEED_FACTOR * rc.max_speed_mps * self._dt_s
        self._mouth_anchor = (rc.front_distance_m + self._ball_c.radius_m, 0.0)
        self._max_speed_sq = rc.max_speed_mps**2
        self._mouth_depth_m = self._ball_c.radius_m + rc.mouth_catch_distance_m
        self._mouth_half_width_m = rc.mouth_half_width_m
        self._mouth_reach_sq = (rc.front_distance_m + self._mouth_depth_m) ** 2 + rc.mouth_half_width_m**2

        space = pymunk.Space()
        space.collision_slop = 1e-4
        space.collision_bias = (1.0 - OVERLAP_CORRECTION_PER_STEP) ** (1.0 / self._dt_s)
        self._space = space
        self._space_ptr = pymunk_edge.space_pointer(space)
        space.iterations = system.loop.solver_iterations
        slack_mps2 = (
            self._max_force_n / rc.mass_kg + self._max_torque_nm / self._moment * rc.radius_m
        ) * SPECULATIVE_SLACK_FACTOR
        margin = self._hull_margin_m
        self._contact_data = (
            speculative.install(space, _TYPE_HULL, _TYPE_WALL, margin, 0.0, slack_mps2),
            speculative.install(space, _TYPE_HULL, _TYPE_HULL, margin, margin, 2.0 * slack_mps2),
        )
        self._build_walls()
        # The airborne ball's velocity callback reaches this simulator through a weak reference:
        # a bound method would make a cycle (simulator -> ball body -> callback -> simulator),
        # freed only by a later garbage collection, which may run on any thread, even one whose
        # finalizers then touch Chipmunk while another space is stepping.
        this = weakref.ref(self)

        def height_callback(body: pymunk.Body, gravity: Any, damping: float, dt: float) -> None:
            sim = this()
            if sim is not None:
                sim._integrate_height(body, gravity, damping, dt)

        self._height_callback = height_callback

        self._robots: dict[RobotKey, _Robot] = {}
        self._idle = _ffi.new("unsigned char[]", 0)
        self._index_robots()
        self._build_ball()
        self._hold: pymunk.PivotJoint | None = None
        self._holder: RobotKey | None = None

    # ----------------------------------------------------------------------------- building

    def _add_box(self, x0: float, y0: float, x1: float, y1: float, *, category: int, mask: int) -> None:
        """A static wall box between two corners."""
        shape = pymunk.Poly(self._space.static_body, [(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
        shape.elasticity = self._ball_c.wall_restitution
        shape.friction = WALL_FRICTION
        shape.collision_type = _TYPE_WALL
        shape.filter = pymunk.ShapeFilter(categories=category, mask=mask)
        self._space.add(shape)

    def _build_walls(self) -> None:
        f = self._field
        wx, wy, t = f.wall_x_m, f.wall_y_m, WALL_THICKNESS_M
        solid = _CAT_HULL | _CAT_BALL
        for x0, y0, x1, y1 in (
            (wx, -wy - t, wx + t, wy + t),
            (-wx - t, -wy - t, -wx, wy + t),
            (-wx, wy, wx, wy + t),
            (-wx, -wy - t, wx, -wy),
        ):
            self._add_box(x0, y0, x1, y1, category=_CAT_WALL, mask=solid)
        hl, hw, depth, g = f.half_length_m, f.goal_width_m / 2, f.goal_depth_m, GOAL_WALL_THICKNESS_M
        back_m = hl + depth
        backing_m = min(back_m + g + GOAL_BACKING_DEPTH_M, wx)
        side_backing_m = min(hw + g + GOAL_BACKING_DEPTH_M, wy)
        # Ball-only plates start two ball radii behind the goal line: only a ball already
        # wholly out of the field meets them.
        plate_start_m = hl + 2.0 * self._ball_c.radius_m
        for side in (1.0, -1.0):
            for a0, b0, a1, b1, mask in (
                (hl, hw, back_m + g, hw + g, solid),  # left post
                (hl, -hw - g, back_m + g, -hw, solid),  # right post
                (back_m, -hw - g, back_m + g, hw + g, solid),  # back wall
                (back_m + g, -side_backing_m, backing_m, side_backing_m, _CAT_BALL),
                (plate_start_m, hw + g, back_m + g, side_backing_m, _CAT_BALL),
                (plate_start_m, -side_backing_m, back_m + g, -hw - g, _CAT_BALL),
            ):
                if a1 <= a0:
                    continue
                xs = sorted((side * a0, side * a1))
                self._add_box(xs[0], b0, xs[1], b1, category=_CAT_GOAL, mask=mask)

    def _build_ball(self) -> None:
        bc = self._ball_c
        body = pymunk.Body(bc.mass_kg, math.inf)
        shape = pymunk.Circle(body, bc.radius_m)
        shape.elasticity = 1.0  # the other shape's elasticity is the pair's restitution
        shape.friction = 0.0
        self._ball_masks = {
            (low_robot, low_goal): pymunk.ShapeFilter(
                categories=_CAT_BALL,
                mask=_CAT_WALL | (_CAT_SKIN if low_robot else 0) | (_CAT_GOAL if low_goal else 0),
            )
            for low_robot in (False, True)
            for low_goal in (False, True)
        }
        self._ball_mask_key = (True, True)
        shape.filter = self._ball_masks[self._ball_mask_key]
        friction = pymunk.PivotJoint(self._space.static_body, body, (0.0, 0.0), (0.0, 0.0))
        friction.max_bias = 0.0
        friction.max_force = bc.mass_kg * bc.rolling_deceleration_mps2
        self._ball_body = body
        self._ball_ptr = pymunk_edge.body_pointer(body)
        self._ball_shape = shape
        self._ball_friction = friction
        self._friction_force_n = friction.max_force
        self._space.add(body, shape, friction)
        self._z_m = 0.0
        self._vz_mps = 0.0
        self._airborne = False
        self._sliding = False
        self._slide_end_speed_mps = 0.0

    # ----------------------------------------------------------------------------- robots

    def add_robot(self, team: Team, robot_id: int, x: float, y: float, heading: float) -> None:
        """Put a new robot on the field at rest."""
        key: RobotKey = (team, robot_id)
        if key in self._robots:
            raise ValueError(f"robot {key} already exists")
        rc = self._robot_c
        body = pymunk.Body(rc.mass_kg, self._moment)
        body.position = (x, y)
        body.angle = heading
        hull = pymunk.Poly(body, self._vertices, radius=self._hull_margin_m)
        hull.collision_type = _TYPE_HULL
        hull.filter = pymunk.ShapeFilter(categories=_CAT_HULL, mask=_CAT_HULL | _CAT_WALL | _CAT_GOAL)
        hull.friction = ROBOT_FRICTION
        hull.elasticity = 0.0
        skin = pymunk.Poly(body, self._vertices)
        skin.filter = pymunk.ShapeFilter(categories=_CAT_SKIN, mask=_CAT_BALL)
        skin.elasticity = self._ball_c.robot_restitution
        skin.friction = 0.0
        control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        control.position = (x, y)
        drive = pymunk.PivotJoint(control, body, (0.0, 0.0), (0.0, 0.0))
        drive.max_bias = 0.0
        drive.max_force = self._max_force_n
        turn = pymunk.GearJoint(control, body, 0.0, 1.0)
        turn.max_bias = 0.0
        turn.max_torque = self._max_torque_nm
        self._space.add(body, hull, skin, control, drive, turn)
        self._robots[key] = _Robot(
            key, body, control, hull, skin, pymunk_edge.body_pointer(body), pymunk_edge.body_pointer(control)
        )
        self._index_robots()

    def _index_robots(self) -> None:
        """The robots' arrays for the compiled code, in the order added (again after each add)."""
        robots = list(self._robots.values())
        n = len(robots)
        idle = list(self._idle)  # a control body at rest, under a zero command: robots_drive skips it
        idle += [1] * (n - len(idle))
        self._idle = _ffi.new("unsigned char[]", idle)
        self._bodies = native.pointers([pymunk_edge.pointer_address(r.body_ptr) for r in robots])
        controls = native.pointers([pymunk_edge.pointer_address(r.control_ptr) for r in robots])
        self._states = _ffi.new("double[]", 6 * n)
        self._one_state = _ffi.new("double[6]")
        self.drive_commands = _ffi.new("double[]", 3 * n)
        self._state_count = 6 * n
        api = native.body_api()
        self._api = api
        self._controls = controls
        self._read_args = (api, self._bodies, n, self._states)
        self._drive_args = (
            api,
            self._bodies,
            controls,
            n,
            self.drive_commands,
            self._idle,
            0.5 * self._frame_dt_s,
            self._max_speed_sq,
            self._robot_c.max_angular_speed_radps,
        )
        self._robot_offsets = [(k, 6 * i) for i, k in enumerate(self._robots)]
        self._robot_index = {k: i for i, k in enumerate(self._robots)}
        self._robot_list = robots

    def place_robot(self, key: RobotKey, x: float, y: float, heading: float) -> None:
        """Teleport a robot and stop it; it drops the ball if its dribbler held it."""
        robot = self._robots[key]
        if self._holder == key:
            self._release()
        robot.body.position = (x, y)
        robot.body.angle = heading
        robot.body.velocity = (0.0, 0.0)
        robot.body.angular_velocity = 0.0
        robot.control.velocity = (0.0, 0.0)
        robot.control.angular_velocity = 0.0
        self._idle[self._robot_index[key]] = 1
        self._space.reindex_shapes_for_body(robot.body)

    def set_robot_velocity(self, key: RobotKey, vx: float, vy: float, omega: float) -> None:
        """Set a robot's velocity (global frame) and its drive's, so it keeps moving until the
        next command says otherwise (restoring a recorded world: "Run from here")."""
        robot = self._robots[key]
        robot.body.velocity = (vx, vy)
        robot.body.angular_velocity = omega
        robot.control.velocity = (vx, vy)
        robot.control.angular_velocity = omega
        self._idle[self._robot_index[key]] = vx == 0.0 and vy == 0.0 and omega == 0.0

    def robot_keys(self) -> list[RobotKey]:
        """Keys of all robots, in the order added."""
        return list(self._robots)

    def robots(self) -> list[RobotState]:
        """Every robot's true state, in the order added."""
        return self.robots_from(self.robot_values())

    def robot_values(self) -> list[float]:
        """Every robot's x, y, heading (in [-pi, pi)), vx, vy, omega, flat, in the order added:
        :meth:`robots` without building its objects (see :meth:`robots_from`)."""
        _lib.robots_read(*self._read_args)
        return _ffi.unpack(self._states, self._state_count)

    def robots_from(self, v: list[float], indices: Sequence[int] | None = None) -> list[RobotState]:
        """The :meth:`robots` of values read earlier by :meth:`robot_values` (only the robots at
        ``indices``, in the order added, when given)."""
        offsets = self._robot_offsets if indices is None else [self._robot_offsets[i] for i in indices]
        return [RobotState(t, i, v[k], v[k + 1], v[k + 2], v[k + 3], v[k + 4], v[k + 5]) for (t, i), k in offsets]

    def robot(self, key: RobotKey) -> RobotState:
        """One robot's true state."""
        v = self._one_state
        _lib.robots_read(self._api, self._bodies + self._robot_index[key], 1, v)
        return RobotState(key[0], key[1], v[0], v[1], v[2], v[3], v[4], v[5])

    # ----------------------------------------------------------------------------- ball

    def set_ball(self, x: float, y: float, z: float = 0.0, vx: float = 0.0, vy: float = 0.0, vz: float = 0.0) -> None:
        """Teleport the ball (z: height of its bottom above the carpet); the dribbler lets go.

        A ball set on the carpet rolls; one set above it, or rising, flies.
        """
        self._release()
        body = self._ball_body
        body.position = (x, y)
        body.velocity = (vx, vy)
        self._space.reindex_shapes_for_body(body)
        if z > 0.0 or vz > 0.0:
            self._z_m = max(z, 0.0)
            self._vz_mps = vz
            self._launch()
        else:
            self._leave_air()
            self._sliding = False
            self._set_friction(self._ball_c.mass_kg * self._ball_c.rolling_deceleration_mps2)

    def ball(self) -> BallState:
        """The ball's true state."""
        p = _get_position(self._ball_ptr)
        v = _get_velocity(self._ball_ptr)
        return BallState(p.x, p.y, self._z_m, v.x, v.y, self._vz_mps)

    def _launch(self) -> None:
        """The ball leaves the carpet: no ground friction, height integrated each substep."""
        self._airborne = True
        self._sliding = False
        self._set_friction(0.0)
        self._ball_body.velocity_func = self._height_callback
        self._update_ball_mask()

    def _leave_air(self) -> None:
        """Put the ball on the carpet: z = 0, no height integration."""
        if self._airborne:
            self._airborne = False
            self._ball_body.velocity_func = pymunk.Body.update_velocity
        self._z_m = 0.0
        self._vz_mps = 0.0
        self._update_ball_mask()

    def _land(self) -> None:
        """The ball stays on the carpet: it slides (down to 5/7 of its speed), then rolls."""
        self._leave_air()
        speed = self._ball_body.velocity.length
        self._sliding = speed > 0.0
        self._slide_end_speed_mps = speed * 5.0 / 7.0
        bc = self._ball_c
        self._set_friction(bc.mass_kg * bc.sliding_deceleration_mps2)

    def _integrate_height(self, body: pymunk.Body, gravity: Any, damping: float, dt: float) -> None:
        """Velocity callback while airborne: the horizontal velocity is free, z falls."""
        vz = self._vz_mps - GRAVITY_MPS2 * dt
        z = self._z_m + vz * dt
        if z <= 0.0:
            z = 0.0
            vz = -vz * self._ball_c.bounce_restitution
            if vz < LANDING_SPEED_MPS:
                self._land()
                return
        self._z_m = z
        self._vz_mps = vz
        self._update_ball_mask()

    def _update_ball_mask(self) -> None:
        """Pick what the ball can hit at its height (a new filter only when that changes)."""
        key = (self._z_m <= self._robot_c.height_m, self._z_m <= self._field.goal_height_m)
        if key != self._ball_mask_key:
            self._ball_mask_key = key
            self._ball_shape.filter = self._ball_masks[key]

    def _set_friction(self, force_n: float) -> None:
        if force_n != self._friction_force_n:
            self._friction_force_n = force_n
            self._ball_friction.max_force = force_n

    def _ground_friction(self) -> None:
        """Set this frame's ground friction; the slide-to-roll switch is blended in its frame."""
        if self._airborne:
            return
        bc = self._ball_c
        decel = bc.rolling_deceleration_mps2
        if self._sliding:
            v = _get_velocity(self._ball_ptr)
            speed = math.hypot(v.x, v.y)
            slide_s = (speed - self._slide_end_speed_mps) / bc.sliding_deceleration_mps2
            if slide_s >= self._frame_dt_s:
                decel = bc.sliding_deceleration_mps2
            else:
                self._sliding = False
                if slide_s > 0.0:
                    frame = self._frame_dt_s
                    decel = (bc.sliding_deceleration_mps2 * slide_s + decel * (frame - slide_s)) / frame
        self._set_friction(bc.mass_kg * decel)

    # ----------------------------------------------------------------------------- mouth

    def ball_in_mouth(self, key: RobotKey) -> bool:
        """True when the ball sits at the robot's flat front, low enough for the dribbler.

        Its centre is ahead of the front by at most ball radius + ``mouth_catch_distance_m``,
        within ``mouth_half_width_m`` sideways.
        """
        return self._mouth_offset(self._robots[key], *self._ball_xy()) is not None

    def _mouth_offset(self, robot: _Robot, ball_x: float, ball_y: float) -> float | None:
        """Distance of the ball centre ahead of the robot's front if it is in the mouth."""
        if self._z_m > self._ball_c.radius_m:
            return None
        rp = _get_position(robot.body_ptr)
        dx = ball_x - rp.x
        dy = ball_y - rp.y
        if dx * dx + dy * dy > self._mouth_reach_sq:
            return None
        angle = _get_angle(robot.body_ptr)
        c = math.cos(angle)
        s = math.sin(angle)
        ahead = dx * c + dy * s - self._robot_c.front_distance_m
        if 0.0 <= ahead <= self._mouth_depth_m and abs(dy * c - dx * s) <= self._mouth_half_width_m:
            return ahead
        return None

    def _ball_xy(self) -> tuple[float, float]:
        p = _get_position(self._ball_ptr)
        return p.x, p.y

    def possession(self) -> RobotKey | None:
        """The robot whose dribbler holds the ball, else the one whose mouth it touches."""
        if self._holder is not None:
            return self._holder
        best: RobotKey | None = None
        best_ahead = math.inf
        bx, by = self._ball_xy()
        for robot in self._robots.values():
            ahead = self._mouth_offset(robot, bx, by)
            if ahead is not None and ahead < best_ahead:
                best, best_ahead = robot.key, ahead
        return best

    def _grab(self, robot: _Robot) -> None:
        joint = pymunk.PivotJoint(robot.body, self._ball_body, self._mouth_anchor, (0.0, 0.0))
        joint.max_force = self._robot_c.dribbler_hold_force_n
        self._space.add(joint)
        self._hold = joint
        self._holder = robot.key
        self._sliding = False

    def _release(self) -> None:
        if self._hold is not None:
            self._space.remove(self._hold)
            self._hold = None
            self._holder = None

    def _kick(self, robot: _Robot, speed_mps: float, chip: bool) -> None:
        rc = self._robot_c
        speed_mps = min(speed_mps, rc.max_kick_speed_mps)
        self._release()
        body = robot.body
        c = math.cos(body.angle)
        s = math.sin(body.angle)
        rvx, rvy = body.velocity
        if chip:
            angle = math.radians(rc.chip_angle_deg)
            flat_mps = speed_mps * math.cos(angle)
            self._ball_body.velocity = (rvx + c * flat_mps, rvy + s * flat_mps)
            self._vz_mps = speed_mps * math.sin(angle)
            self._launch()
        else:
            vx = rvx + c * speed_mps
            vy = rvy + s * speed_mps
            self._ball_body.velocity = (vx, vy)
            self._sliding = True
            self._slide_end_speed_mps = math.hypot(vx, vy) * 5.0 / 7.0
        self.last_kick = (robot.key, speed_mps, chip)

    # ----------------------------------------------------------------------------- stepping

    def set_commands(self, commands: Mapping[RobotKey, RobotCommand]) -> list[Action]:
        """Write ``commands`` into :attr:`drive_commands` (a zero command for every robot without
        one) and return their dribbler and kicker :data:`Action` tuples, for :meth:`step`.
        KeyError, naming them, for robots this simulator does not have."""
        index = self._robot_index
        unknown = [key for key in commands if key not in index]
        if unknown:
            raise KeyError(f"commands for unknown robots: {unknown}")
        out = self.drive_commands
        out[0 : 3 * len(index)] = [0.0] * (3 * len(index))
        actions: list[Action] = []
        for key, command in commands.items():
            i = index[key]
            out[3 * i] = command.forward_mps
            out[3 * i + 1] = command.left_mps
            out[3 * i + 2] = command.angular_radps
            if command.dribble or command.kick_speed_mps > 0.0:
                actions.append((i, command.dribble, command.kick_speed_mps, command.chip))
        actions.sort()
        return actions

    def step(self, actions: Sequence[Action] = ()) -> None:
        """Advance one vision frame, driving every robot with its :attr:`drive_commands` (they
        stay as written: write them before every step).

        ``actions``: the dribbler and kicker of the robots that dribble or kick this frame, in
        the order added (:meth:`set_commands` makes them); a robot without one lets go of the
        ball. Kicks fire first (only with the ball in the mouth and on the carpet; one a frame,
        the first in that order), then dribblers catch (not in a frame with a kick), then each
        robot's control body takes its command (speed clipped to the robot's top speed and turn
        rate), rotated into the global frame with the heading expected halfway through the frame.
        """
        if self._holder is not None:
            holder = self._robot_index[self._holder]
            if not any(index == holder and dribble for index, dribble, _, _ in actions):
                self._release()
        if actions:
            kicked = False
            ball_x, ball_y = self._ball_xy()
            robots = self._robot_list
            for index, dribble, kick_speed_mps, chip in actions:
                kick = kick_speed_mps > 0.0 and not kicked and not self._airborne
                grab = dribble and self._holder is None
                if kick or grab:
                    robot = robots[index]
                    if self._mouth_offset(robot, ball_x, ball_y) is not None:
                        if kick:
                            self._kick(robot, kick_speed_mps, chip)
                            kicked = True
                        elif not kicked:
                            self._grab(robot)
        _lib.robots_drive(*self._drive_args)
        self._advance()

    def _advance(self) -> None:
        """The rest of a frame once the robots are driven: ground friction, the substeps."""
        self._ground_friction()
        substeps = self._substeps
        v = _get_velocity(self._ball_ptr)
        needed = math.sqrt(v.x * v.x + v.y * v.y) * self._substeps_per_mps
        if needed > substeps:  # a fast ball: shorter substeps, so it never jumps into a wall
            substeps = min(math.ceil(needed), MAX_SUBSTEPS)
        dt = self._frame_dt_s / substeps
        self.substeps_last_frame = substeps
        # pymunk's lock taken once for all substeps (its own step takes it for each, 2.5 us a time).
        pymunk_edge.step_space(self._space, self._space_ptr, dt, substeps)
        self.time_s += self._frame_dt_s
        if self._holder is not None:
            self._check_hold()

    def _check_hold(self) -> None:
        """Let go of a ball pushed or pulled too far from the mouth point."""
        holder = self._holder
        if holder is None:
            return
        robot = self._robots[holder]
        rp = _get_position(robot.body_ptr)
        angle = _get_angle(robot.body_ptr)
        reach = self._mouth_anchor[0]
        bx, by = self._ball_xy()
        dx = bx - rp.x - reach * math.cos(angle)
        dy = by - rp.y - reach * math.sin(angle)
        if dx * dx + dy * dy > DRIBBLE_SLIP_DISTANCE_M**2 or self._airborne:
            self._release()

    # ----------------------------------------------------------------------------- referee

    def goal_scored(self) -> Team | None:
        """The team whose goal the ball is in (wholly past the goal line, between the posts,
        below the goal's height), else None. The goal at +x is theirs."""
        f = self._field
        if self._z_m >= f.goal_height_m:
            return None
        x, y = self._ball_body.position
        r = self._ball_c.radius_m
        if abs(y) >= f.goal_width_m / 2:
            return None
        depth = abs(x)
        if depth - r > f.half_length_m and depth <= f.half_length_m + f.goal_depth_m:
            return Team.THEIRS if x > 0 else Team.OURS
        return None

    def ball_out_of_field(self) -> bool:
        """True when the ball is wholly beyond a touch or goal line and not in a goal."""
        f = self._field
        x, y = self._ball_body.position
        r = self._ball_c.radius_m
        beyond = abs(x) - r > f.half_length_m or abs(y) - r > f.half_width_m
        return beyond and self.goal_scored() is None
