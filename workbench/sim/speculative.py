"""Speculative robot contacts: the pre-solve that keeps robots from sinking into walls and each other.

Chipmunk moves bodies before it looks for contacts, so a robot at 3 m/s would sink one
substep's travel into a wall before anything stops it. Robots therefore collide through a
*hull* grown by a margin larger than a substep's travel, and every hull contact goes through a
pre-solve (see :func:`_python_pre_solve` for what it does) that makes it speculative.

That pre-solve runs for every hull contact in every substep: in Python it cost 10-12 us a call
and dominated crowded scenes (1.2 of 1.7 ms a frame with 12 robots around the ball). The same
arithmetic is ``speculative_pre_solve`` in ``native.c`` (see :mod:`workbench.sim.native`), handed
to Chipmunk as the handler's C function, so Python is never entered; the Python version runs
only where the C one cannot be built.
"""

from __future__ import annotations

import ctypes
from typing import Any

import pymunk

# Private pymunk names: the pre-solve reads and rewrites contact points one by one, which
# pymunk's public ContactPointSet setter cannot do (it copies point 0 into every point).
from pymunk._chipmunk_cffi import ffi, lib

from workbench.sim import native

__all__ = ["Speculation", "install"]

_CHIPMUNK_FUNCTIONS = (
    "cpArbiterGetContactPointSet",
    "cpArbiterSetContactPointSet",
    "cpArbiterGetBodies",
    "cpBodyGetVelocity",
    "cpBodyGetAngularVelocity",
    "cpBodyGetPosition",
    "cpArbiterSetProcessCollision",
    "cpArbiterSetRestitution",
    "cpSpaceGetCurrentTimeStep",
)


class Speculation(ctypes.Structure):
    """The C callback's data: the contact's margins and limits, and Chipmunk's functions."""

    _fields_ = [
        ("margin_a", ctypes.c_double),
        ("margin_b", ctypes.c_double),
        ("slack_rate", ctypes.c_double),
        *((name, ctypes.c_void_p) for name in _CHIPMUNK_FUNCTIONS),
    ]


def install(
    space: pymunk.Space, type_a: int, type_b: int, margin_a_m: float, margin_b_m: float, slack_mps2: float
) -> Any:
    """Make contacts between collision types ``type_a`` (a hull grown by ``margin_a_m``) and
    ``type_b`` (a hull grown by ``margin_b_m``, or a static wall when 0) speculative.
    ``slack_mps2``: the most the relative normal velocity can change a second (the substep's
    length, which may change from frame to frame, is read from the space at each call).

    Returns what must stay alive as long as the space (the C callback's data).
    """
    dll = native.library()
    if dll is None:
        space.on_collision(type_a, type_b, pre_solve=_python_pre_solve(margin_a_m, margin_b_m, slack_mps2))
        return None
    data = Speculation(margin_a_m, margin_b_m, slack_mps2, *map(native.address, _CHIPMUNK_FUNCTIONS))
    handler = lib.cpSpaceAddCollisionHandler(space._space, type_a, type_b)
    function = ctypes.cast(dll.speculative_pre_solve, ctypes.c_void_p).value
    handler.preSolveFunc = ffi.cast("cpCollisionPreSolveFunc", function)
    handler.userData = ffi.cast("void *", ctypes.addressof(data))
    return data


def _python_pre_solve(margin_a_m: float, margin_b_m: float, slack_mps2: float) -> Any:
    """Build a pre-solve callback that makes hull contacts speculative.

    Shape A of the handler is a hull grown by ``margin_a_m``; B is a hull grown by
    ``margin_b_m``, or a static wall (``margin_b_m`` = 0). For each contact point the real
    gap is the hull distance plus the margins. A point that cannot close its gap within this
    substep, even after the most its velocity can change (``slack_mps2`` times the substep's
    length), needs nothing: the contact is skipped. Otherwise the points are moved back to the real surfaces (so
    Chipmunk's overlap correction sees the real gap, not the hull overlap) and the
    restitution is set negative, so the solver allows at most ``gap / dt`` of approach: the
    robot arrives exactly touching, never inside.
    """
    out_a = ffi.new("cpBody *[1]")
    out_b = ffi.new("cpBody *[1]")
    margin_m = margin_a_m + margin_b_m
    b_is_static = margin_b_m == 0.0
    get_points = lib.cpArbiterGetContactPointSet
    set_points = lib.cpArbiterSetContactPointSet
    get_bodies = lib.cpArbiterGetBodies
    get_velocity = lib.cpBodyGetVelocity
    get_angular_velocity = lib.cpBodyGetAngularVelocity
    get_position = lib.cpBodyGetPosition
    set_process = lib.cpArbiterSetProcessCollision
    set_restitution = lib.cpArbiterSetRestitution
    addressof = ffi.addressof
    get_time_step = lib.cpSpaceGetCurrentTimeStep

    def pre_solve(arbiter: pymunk.Arbiter, space: pymunk.Space, data: Any) -> None:
        dt_s = get_time_step(space._space)
        inv_dt = 1.0 / dt_s
        slack_mps = slack_mps2 * dt_s
        arb = arbiter._arbiter
        point_set = get_points(arb)
        get_bodies(arb, out_a, out_b)
        body_a = out_a[0]
        va = get_velocity(body_a)
        wa = get_angular_velocity(body_a)
        pa = get_position(body_a)
        vax, vay, pax, pay = va.x, va.y, pa.x, pa.y
        if b_is_static:
            vbx = vby = wb = pbx = pby = 0.0
        else:
            body_b = out_b[0]
            vb = get_velocity(body_b)
            wb = get_angular_velocity(body_b)
            pb = get_position(body_b)
            vbx, vby, pbx, pby = vb.x, vb.y, pb.x, pb.y
        normal = point_set.normal
        nx = normal.x
        ny = normal.y
        count = point_set.count
        points = point_set.points
        needed = False
        restitution = -1.0
        for i in range(count):
            point = points[i]
            gap_m = point.distance + margin_m
            point_a = point.pointA
            point_b = point.pointB
            # Relative normal velocity at the point (B relative to A), as Chipmunk computes it.
            vrn = (vbx - wb * (point_b.y - pby) - vax + wa * (point_a.y - pay)) * nx + (
                vby + wb * (point_b.x - pbx) - vay - wa * (point_a.x - pax)
            ) * ny
            if gap_m >= (max(-vrn, 0.0) + slack_mps) * dt_s:
                continue
            needed = True
            e = 0.0 if gap_m <= 0.0 or vrn >= -1e-9 else max(gap_m * inv_dt / vrn, -1.0)
            if e > restitution:
                restitution = e
        set_process(arb, needed)
        if not needed:
            return
        set_restitution(arb, restitution)
        for i in range(count):
            point = points[i]
            point_a = point.pointA
            point_a.x -= nx * margin_a_m
            point_a.y -= ny * margin_a_m
            if not b_is_static:
                point_b = point.pointB
                point_b.x += nx * margin_b_m
                point_b.y += ny * margin_b_m
        set_points(arb, addressof(point_set))

    return pre_solve
