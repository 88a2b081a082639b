"""Navigation: the path beneath every Destination, planned each frame for each of our robots.

A skill says *where* (its :class:`~workbench.model.destination.Destination`'s pose) and *what
to keep clear of* (``avoid_robots``, ``avoid_ball``, ``avoid_defense_areas``); this module, run
by the Session between the skills and motion control, decides *how*: it keeps the target inside
the field and its run-off (and out of the defense areas when asked), checks the straight way
against every robot, ours and theirs, and the ball, and when something is in the way picks an
intermediate point to go through. Motion control (:mod:`workbench.runtime.motion`) then drives
at that point within the robot's speed and acceleration limits. Opponents are not planned:
they keep their play's simple behaviour, and are obstacles for ours.

The planner is the one most SSL teams run, after TIGERs Mannheim's and ER-Force's trajectory
planners: bang-bang (time-optimal, acceleration-limited) motion to the target, checked against
the obstacles *moving on their velocities*, and, only when that straight trajectory is blocked,
a handful of sampled intermediate points, each tried as a two-leg path (to the point, then on
to the target), the shortest free one kept; last frame's point is tried first and preferred by
a few centimetres, so the choice holds from frame to frame instead of flickering. It was chosen
over ERRT/RRT (CMDragons' and the 2002 system's family) and over potential fields because it
costs one straight-line test per obstacle in the common case, samples only when blocked, needs
no tree or grid, and yields paths that are already dynamically feasible; an RRT replanned
every frame wanders, and fields have local minima between two robots.

How a moving obstacle is tested: the robot's leg, at its bang-bang time, is a straight segment
in the obstacle's own frame (from where the robot starts relative to the obstacle to where it
ends relative to where the obstacle will then be, predicted at most ``HORIZON_S`` ahead); the
leg is blocked if that segment passes closer than the two bodies' reach. A robot that starts
inside an obstacle's reach and moves away from it is free to (it was pushed there); on the last
leg an obstacle that covers the target is ignored (the skill asked to be there: a tackle, a
screen, a ball by a robot), so contact is decided by physics.

The field boundary is said here, once: every one of our robots' targets is kept within the
field lines plus ``PLAY_MARGIN_M``, or, for a target at the ball (within ``BALL_ZONE_M``) of a
robot near the ball (within ``ROBOT_ZONE_M``) or stopped at the field's edge where that target
was kept to (a ball deep in a corner; the others come through the field),
plus ``run_off_m`` (the run-off to the wall: what a robot needs to reach a ball lying there);
out of the goals;
two of ours that want one spot do not both aim at it (the one further away takes the place
beside it); intermediate points stay inside the field; a robot out in the run-off whose
target is not at the ball by it first drives straight back in (past team-mates if it must: a
crowd pressed it out, or the ball it followed went), and one that waits for a team-mate waits
inside the field; and a robot that could not stop before its box's edge brakes first.
Skills do not each clamp their own targets.

The work is ``navigate`` in ``native.c`` (one call a frame for every robot, before
``motion_control``): the Session packs each robot's velocity and flags beside the motion
inputs, and navigation rewrites the motion inputs' destination to the point to drive at.
"""

from __future__ import annotations

import struct
from collections.abc import Iterable
from typing import Any

from workbench.model.destination import Destination
from workbench.model.system import SystemParams
from workbench.sim.native import ffi, lib

__all__ = ["HORIZON_S", "PLAY_MARGIN_M", "NavigationBatch", "flags_of", "run_off_m"]

ROBOT_CLEARANCE_M = 0.03  # between two robots' surfaces on a planned path
BALL_CLEARANCE_M = 0.05  # between a robot's surface and the ball's, when a skill avoids it
DEFENSE_CLEARANCE_M = 0.03  # between a robot's surface and a defense area's edge
HORIZON_S = 1.0  # moving obstacles are predicted at most this far ahead
VIA_BONUS_M = 0.05  # last frame's intermediate point wins over a new one unless this much shorter
WALL_GAP_M = 0.005  # a robot's surface keeps this far from the wall
PLAY_MARGIN_M = 0.05  # how far beyond the field lines a robot goes when its target is not at the ball
BALL_ZONE_M = 0.35  # a target this close to the ball may lie in the run-off (the ball by the wall),
ROBOT_ZONE_M = 0.5  # for a robot this close to the ball (robots_in_field's default ball_zone_m)

PLAN, ROBOTS, BALL, DEFENSE_AREAS = lib.NAV_PLAN, lib.NAV_ROBOTS, lib.NAV_BALL, lib.NAV_DEFENSE_AREAS


def run_off_m(system: SystemParams) -> tuple[float, float]:
    """How far beyond the goal lines (x) and the touch lines (y) a robot's centre may go when its
    target is at the ball: to a robot radius (and half a centimetre) short of that wall, which
    lets it reach a ball lying against the wall or in a corner (each axis its own run-off:
    Division A has 0.6 m behind the goal lines, 0.3 m along the touch lines). Any other target
    stays within ``PLAY_MARGIN_M``."""
    f, r = system.field, system.robot.radius_m
    return f.goal_boundary_width_m - r - WALL_GAP_M, f.boundary_width_m - r - WALL_GAP_M


def flags_of(dest: Destination) -> int:
    """The navigation flags of one of our robots' Destination (always planned)."""
    return PLAN | (ROBOTS if dest.avoid_robots else 0) | (BALL if dest.avoid_ball else 0) | (
        DEFENSE_AREAS if dest.avoid_defense_areas else 0
    )


class NavigationBatch:
    """Navigation of every robot of a session, once a frame, in one call (``navigate`` in C).

    Each frame, for robot ``i`` (in the motion batch's ``keys`` order), :meth:`pack` its
    velocity and flags (:func:`flags_of`; 0 for an opponent: not planned, an obstacle only) into
    ``inputs`` at ``offsets[i]``; :meth:`run`, given the ball, then
    rewrites each planned robot's destination in ``motion_inputs`` (the packed inputs of
    :class:`~workbench.runtime.motion.MotionBatch`, already holding its pose and Destination)
    to the point motion control should drive at. :meth:`path` is the planned path of a robot.
    """

    _INPUT = struct.Struct("3d")

    def __init__(self, keys: list[Any], system: SystemParams, *, motion_inputs: Any) -> None:
        self.keys = list(keys)
        self.index = {key: i for i, key in enumerate(self.keys)}
        n = len(self.keys)
        if n > lib.NAV_MAX_ROBOTS:
            raise ValueError(f"navigation plans at most {lib.NAV_MAX_ROBOTS} robots a session, not {n}")
        f, rc = system.field, system.robot
        reach = 2 * rc.radius_m
        grown = rc.radius_m + DEFENSE_CLEARANCE_M
        run_off_x, run_off_y = run_off_m(system)
        self._limits = ffi.new(
            "NavLimits *",
            {
                "robot_reach": reach + ROBOT_CLEARANCE_M,
                "ball_reach": rc.radius_m + system.ball.radius_m + BALL_CLEARANCE_M,
                "v_max": rc.max_speed_mps,
                "a_max": rc.max_acceleration_mps2,
                "horizon": HORIZON_S,
                "box_x": f.half_length_m + run_off_x,
                "box_y": f.half_width_m + run_off_y,
                "play_x": f.half_length_m + PLAY_MARGIN_M,
                "play_y": f.half_width_m + PLAY_MARGIN_M,
                "ball_zone": BALL_ZONE_M,
                "robot_zone": ROBOT_ZONE_M,
                "goal_line_x": f.half_length_m,
                "goal_mouth_y": f.goal_width_m / 2 + rc.radius_m,
                "defense_x": f.half_length_m - f.defense_area_depth_m - grown,
                "defense_y": f.defense_area_width_m / 2 + grown,
                "via_bonus": VIA_BONUS_M,
            },
        )
        self._inputs = ffi.new("double[]", 3 * n)
        self.inputs = ffi.buffer(self._inputs)
        self.offsets = [self._INPUT.size * i for i in range(n)]
        self.pack = self._INPUT.pack_into  # pack(inputs, offsets[i], vx, vy, flags)
        self._via = ffi.new("double[]", 5 * n)
        self._motion_view = ffi.from_buffer(motion_inputs)  # kept: the pointer below lives on it
        self._motion = ffi.cast("double *", self._motion_view)
        self._args = (self._limits, n, self._motion, self._inputs)
        self.has_run = False  # no path is planned before the first run

    def run(self, ball_x: float, ball_y: float, ball_vx: float, ball_vy: float) -> None:
        """Plan every robot from the packed inputs and the ball (as seen): rewrite the motion
        inputs' destinations."""
        lib.navigate(*self._args, ball_x, ball_y, ball_vx, ball_vy, self._via)
        self.has_run = True

    def planned(self, indices: Iterable[int]) -> list[list[tuple[float, float]]]:
        """The planned paths of the robots at ``indices`` (their places in ``keys``) as
        :meth:`path` has them, but for their start (where each was seen): every robot of a frame
        at once (a Session's frame value holds them). Before the first run, none: empty paths."""
        if not self.has_run:
            return [[] for _ in indices]
        via = ffi.unpack(self._via, 5 * len(self.keys))  # a list: cheap to index
        out = []
        for i in indices:
            j = 5 * i
            if via[j + 2] != 0.0:
                out.append([(via[j], via[j + 1]), (via[j + 3], via[j + 4])])
            else:
                out.append([(via[j + 3], via[j + 4])])
        return out

    def path(self, key: object) -> list[tuple[float, float]]:
        """The robot's planned path as last run: from where it was seen, through the
        intermediate point if the straight way was blocked, to its (kept-in-field) target."""
        i = self.index[key]
        return [(self._motion[7 * i], self._motion[7 * i + 1]), *self.planned([i])[0]]
