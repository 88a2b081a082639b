"""Speculative robot contacts: the pre-solve that keeps robots from sinking into walls and each other.

Chipmunk moves bodies before it looks for contacts, so a robot at 3 m/s would sink one
substep's travel into a wall before anything stops it. Robots therefore collide through a
*hull* grown by a margin larger than a substep's travel, and every hull contact goes through a
pre-solve (see :func:`_python_pre_solve` for what it does) that makes it speculative.

That pre-solve runs for every hull contact in every substep: in Python it cost 10-12 us a call
and dominated crowded scenes (1.2 of 1.7 ms a frame with 12 robots around the ball). The same
arithmetic is in ``speculative.c``, compiled on first use with the machine's C compiler into a
cache folder (``$XDG_CACHE_HOME/skill-workbench``, else ``~/.cache/skill-workbench``), loaded
with ctypes and handed to Chipmunk as the handler's C function, so Python is never entered. It
needs no Chipmunk header and links against nothing: it calls Chipmunk through function pointers
taken from pymunk's own cffi library. Both versions do the same floating-point operations in
the same order, so they give bit-identical worlds (a test checks it); without a C compiler, or
with ``WORKBENCH_PURE_PYTHON_CONTACTS=1``, the Python version runs instead.
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import platform
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import pymunk

# Private pymunk names: the pre-solve reads and rewrites contact points one by one, which
# pymunk's public ContactPointSet setter cannot do (it copies point 0 into every point).
from pymunk._chipmunk_cffi import ffi, lib

__all__ = ["backend", "install"]

_SOURCE = Path(__file__).with_name("speculative.c")
_PURE_PYTHON_ENV = "WORKBENCH_PURE_PYTHON_CONTACTS"
# No -ffast-math, no fused multiply-add: the C version must round exactly as Python does.
_CFLAGS = ["-O2", "-shared", "-fPIC", "-ffp-contract=off", "-fno-fast-math"]
_CHIPMUNK_FUNCTIONS = (
    "cpArbiterGetContactPointSet",
    "cpArbiterSetContactPointSet",
    "cpArbiterGetBodies",
    "cpBodyGetVelocity",
    "cpBodyGetAngularVelocity",
    "cpBodyGetPosition",
    "cpArbiterSetProcessCollision",
    "cpArbiterSetRestitution",
)


class _Speculation(ctypes.Structure):
    """The C callback's data: the contact's margins and limits, and Chipmunk's functions."""

    _fields_ = [
        ("margin_a", ctypes.c_double),
        ("margin_b", ctypes.c_double),
        ("dt", ctypes.c_double),
        ("slack", ctypes.c_double),
        *((name, ctypes.c_void_p) for name in _CHIPMUNK_FUNCTIONS),
    ]


_loaded: ctypes.CDLL | None = None
_load_error: str | None = None


def _cache_dir() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "skill-workbench"


def _compile(source: bytes) -> Path:
    """Build the shared library (once per source, compiler flags and machine); its path."""
    compiler = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if compiler is None:
        raise OSError("no C compiler (cc or gcc) on PATH")
    key = hashlib.sha1(source + " ".join(_CFLAGS).encode() + platform.machine().encode()).hexdigest()[:16]
    target = None
    for folder in (_cache_dir(), Path(tempfile.gettempdir()) / "skill-workbench"):
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError:
            continue
        target = folder / f"speculative-{key}.so"
        if target.exists():
            return target
        break
    if target is None:
        raise OSError("no writable cache folder for the compiled contacts")
    # Build beside the target and rename: parallel workers never load a half-written file.
    fd, partial = tempfile.mkstemp(dir=target.parent, suffix=".so")
    os.close(fd)
    try:
        result = subprocess.run(
            [compiler, *_CFLAGS, "-o", partial, str(_SOURCE)], capture_output=True, text=True, check=False
        )
        if result.returncode != 0:
            raise OSError(f"{compiler} failed on {_SOURCE}: {result.stderr.strip()[:500]}")
        os.replace(partial, target)
    finally:
        if os.path.exists(partial):
            os.unlink(partial)
    return target


def _library() -> ctypes.CDLL | None:
    """The compiled pre-solve, or None (and why in ``_load_error``) to use the Python one."""
    global _loaded, _load_error
    if _loaded is not None or _load_error is not None:
        return _loaded
    if os.environ.get(_PURE_PYTHON_ENV, "") not in ("", "0"):
        _load_error = f"{_PURE_PYTHON_ENV} is set"
        return None
    try:
        dll = ctypes.CDLL(str(_compile(_SOURCE.read_bytes())))
        dll.speculative_sizes.restype = ctypes.c_int
        dll.speculative_sizes.argtypes = [ctypes.c_int]
        # The C structs mirror Chipmunk's: refuse to run if pymunk's layout ever differs.
        if dll.speculative_sizes(0) != ffi.sizeof("cpContactPointSet"):
            raise OSError("cpContactPointSet layout differs from speculative.c")
        if dll.speculative_sizes(1) != ctypes.sizeof(_Speculation):
            raise OSError("the Speculation struct differs between speculative.c and speculative.py")
    except OSError as exc:
        _load_error = str(exc)
        print(f"workbench: robot contacts run in Python (slower): {exc}", file=sys.stderr)
        return None
    _loaded = dll
    return dll


def backend() -> str:
    """``"c"`` when the compiled pre-solve is in use, else ``"python"``."""
    return "c" if _library() is not None else "python"


def install(
    space: pymunk.Space, type_a: int, type_b: int, margin_a_m: float, margin_b_m: float, dt_s: float, slack_mps: float
) -> Any:
    """Make contacts between collision types ``type_a`` (a hull grown by ``margin_a_m``) and
    ``type_b`` (a hull grown by ``margin_b_m``, or a static wall when 0) speculative.

    Returns what must stay alive as long as the space (the C callback's data).
    """
    dll = _library()
    if dll is None:
        space.on_collision(type_a, type_b, pre_solve=_python_pre_solve(margin_a_m, margin_b_m, dt_s, slack_mps))
        return None
    data = _Speculation(
        margin_a_m,
        margin_b_m,
        dt_s,
        slack_mps,
        *(int(ffi.cast("uintptr_t", ffi.addressof(lib, name))) for name in _CHIPMUNK_FUNCTIONS),
    )
    handler = lib.cpSpaceAddCollisionHandler(space._space, type_a, type_b)
    function = ctypes.cast(dll.speculative_pre_solve, ctypes.c_void_p).value
    handler.preSolveFunc = ffi.cast("cpCollisionPreSolveFunc", function)
    handler.userData = ffi.cast("void *", ctypes.addressof(data))
    return data


def _python_pre_solve(margin_a_m: float, margin_b_m: float, dt_s: float, slack_mps: float) -> Any:
    """Build a pre-solve callback that makes hull contacts speculative.

    Shape A of the handler is a hull grown by ``margin_a_m``; B is a hull grown by
    ``margin_b_m``, or a static wall (``margin_b_m`` = 0). For each contact point the real
    gap is the hull distance plus the margins. A point that cannot close its gap within this
    substep, even after the most its velocity can change (``slack_mps``), needs nothing: the
    contact is skipped. Otherwise the points are moved back to the real surfaces (so
    Chipmunk's overlap correction sees the real gap, not the hull overlap) and the
    restitution is set negative, so the solver allows at most ``gap / dt`` of approach: the
    robot arrives exactly touching, never inside.
    """
    out_a = ffi.new("cpBody *[1]")
    out_b = ffi.new("cpBody *[1]")
    margin_m = margin_a_m + margin_b_m
    inv_dt = 1.0 / dt_s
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

    def pre_solve(arbiter: pymunk.Arbiter, space: pymunk.Space, data: Any) -> None:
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
