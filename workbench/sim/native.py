"""The simulator's compiled code: ``native.c``, built at install, bound to Python through cffi.

``native.c`` is the one implementation of the speculative robot contact
(:mod:`workbench.sim.speculative`), of reading and driving every robot once a frame
(:class:`workbench.sim.physics.Simulator`) and of every robot's motion control
(:class:`workbench.runtime.motion.MotionBatch`). ``native.h`` declares its structs and functions
for ``native.c`` and for this binding alike; setuptools compiles the module ``_native`` at install
(``setup.py``, ``workbench/native_build.py``). Chipmunk's functions reach the C code as pointers taken from
pymunk's library (:mod:`workbench.sim.pymunk_edge`).

``ffi`` and ``lib`` are the binding; :func:`body_api` the Chipmunk body functions the robot
calls need. Importing this module fails, with one line saying how to build it, where the
compiled module is missing or was built from other sources than the native.c and native.h
beside it, and where native.h's mirror of a Chipmunk struct does not match pymunk's.
"""

from __future__ import annotations

import functools
from typing import Any

from workbench import native_build
from workbench.sim import pymunk_edge

try:
    from workbench.sim._native import ffi, lib
except ImportError as exc:  # not built (or built for another Python): there is nothing to run instead
    raise ImportError(
        "workbench.sim._native (the simulator's C code, workbench/sim/native.c) is not built for this Python: "
        "install the workbench with a C compiler present (`uv pip install -e .` or scripts/install.sh)"
    ) from exc

__all__ = ["address", "body_api", "ffi", "lib", "pointers", "speculation"]


def _check_build() -> None:
    built, now = ffi.string(lib.native_source_hash()).decode(), native_build.source_hash()
    if now is not None and built != now:
        raise ImportError(
            "workbench.sim._native was built from another native.c/native.h than the ones beside it: "
            "install again (`uv pip install -e .` or scripts/install.sh) to rebuild it"
        )


_check_build()

# native.h's mirrors of Chipmunk's structs, by pymunk's names.
MIRRORED_STRUCTS = {"Vect": "cpVect", "ContactPointSet": "cpContactPointSet"}


def _check_mirrors() -> None:
    for ours, theirs in MIRRORED_STRUCTS.items():
        mine = [(offset, size) for _, offset, size in pymunk_edge.struct_fields(ours, declared_by=ffi)]
        if mine != [(offset, size) for _, offset, size in pymunk_edge.struct_fields(theirs)]:
            raise ImportError(f"native.h's {ours} does not match pymunk's {theirs}: update native.h for this pymunk")


_check_mirrors()


def _fill(struct: Any, type_name: str, chipmunk_names: dict[str, str]) -> None:
    """Set ``struct``'s function-pointer fields to Chipmunk's functions (field -> Chipmunk name)."""
    fields = dict(ffi.typeof(type_name).fields)
    for field, name in chipmunk_names.items():
        setattr(struct, field, ffi.cast(fields[field].type, pymunk_edge.chipmunk_address(name)))


# Field of native.h's structs -> the Chipmunk function it points to.
BODY_API_FUNCTIONS = {
    "get_position": "cpBodyGetPosition",
    "get_velocity": "cpBodyGetVelocity",
    "get_angle": "cpBodyGetAngle",
    "get_angular_velocity": "cpBodyGetAngularVelocity",
    "set_velocity": "cpBodySetVelocity",
    "set_angular_velocity": "cpBodySetAngularVelocity",
}
SPECULATION_FUNCTIONS = {
    "get_points": "cpArbiterGetContactPointSet",
    "set_points": "cpArbiterSetContactPointSet",
    "get_bodies": "cpArbiterGetBodies",
    "get_velocity": "cpBodyGetVelocity",
    "get_angular_velocity": "cpBodyGetAngularVelocity",
    "get_position": "cpBodyGetPosition",
    "set_process": "cpArbiterSetProcessCollision",
    "set_restitution": "cpArbiterSetRestitution",
    "get_time_step": "cpSpaceGetCurrentTimeStep",
}


@functools.cache
def body_api() -> Any:
    """The ``BodyApi *`` for ``robots_read`` / ``robots_drive`` (one for the process)."""
    api = ffi.new("BodyApi *")
    _fill(api, "BodyApi", BODY_API_FUNCTIONS)
    return api


def speculation(margin_a_m: float, margin_b_m: float, slack_mps2: float) -> Any:
    """A new ``Speculation *`` (the pre-solve's data); keep it alive as long as its handler."""
    data = ffi.new("Speculation *", {"margin_a": margin_a_m, "margin_b": margin_b_m, "slack_rate": slack_mps2})
    _fill(data, "Speculation", SPECULATION_FUNCTIONS)
    return data


def address(pointer: Any) -> int:
    """The address a pointer of this binding holds (to hand it to pymunk's side)."""
    return int(ffi.cast("uintptr_t", pointer))


def pointers(addresses: list[int]) -> Any:
    """A ``void *[]`` of these addresses (Chipmunk pointers, for the robot calls)."""
    return ffi.new("void *[]", [ffi.cast("void *", a) for a in addresses])
