"""pymunk's private names, all in one place: what the simulator relies on beyond pymunk's public API.

The simulator calls Chipmunk directly where pymunk's Python layer costs too much per frame, and
hands Chipmunk pointers to its C code (:mod:`workbench.sim.native`). That rests on:

- ``pymunk._chipmunk_cffi.ffi`` and ``lib``: pymunk's cffi binding of Chipmunk. Its ``lib``
  functions are called with ``cpBody *`` / ``cpSpace *`` pointers (a pymunk property costs 3-4
  times as much), and their addresses are handed to the C code;
- ``Body._body`` and ``Space._space``: the Chipmunk pointers behind a pymunk body and space;
- ``Space._locked``, ``Space._add_later``, ``Space._remove_later`` and ``Space._remove``:
  pymunk's lock around a step, under which adds and removes from Python callbacks are deferred
  (:func:`step_space` takes it once for all substeps; pymunk's own step takes it for each);
- ``cpSpaceAddCollisionHandler`` and its handler's ``preSolveFunc`` and ``userData`` fields:
  a C pre-solve installed without a Python callback (:func:`set_pre_solve`);
- the layout of ``cpVect`` and ``cpContactPointSet``, mirrored by ``native.h`` (checked field
  by field at import, :func:`struct_fields`).

pyproject.toml pins pymunk's range; ``tests/sim/test_pymunk_edge.py`` fails if an upgrade breaks any
of this. Nothing else in the workbench touches pymunk's private names.
"""

from __future__ import annotations

from typing import Any

import pymunk
from pymunk._chipmunk_cffi import ffi, lib

__all__ = [
    "body_pointer",
    "chipmunk_address",
    "get_angle",
    "get_angular_velocity",
    "get_position",
    "get_velocity",
    "pointer_address",
    "set_pre_solve",
    "space_pointer",
    "step_space",
    "struct_fields",
]

# Chipmunk's body getters, called with a body_pointer (they return a cpVect with .x and .y, or a float).
get_position = lib.cpBodyGetPosition
get_velocity = lib.cpBodyGetVelocity
get_angle = lib.cpBodyGetAngle
get_angular_velocity = lib.cpBodyGetAngularVelocity
_space_step = lib.cpSpaceStep


def body_pointer(body: pymunk.Body) -> Any:
    """The ``cpBody *`` behind a pymunk body (for the getters above)."""
    return body._body


def space_pointer(space: pymunk.Space) -> Any:
    """The ``cpSpace *`` behind a pymunk space."""
    return space._space


def pointer_address(pointer: Any) -> int:
    """The address a Chipmunk pointer (a :func:`body_pointer`, :func:`space_pointer`) holds."""
    return int(ffi.cast("uintptr_t", pointer))


def chipmunk_address(name: str) -> int:
    """The address of Chipmunk's function ``name`` in pymunk's library."""
    return int(ffi.cast("uintptr_t", ffi.addressof(lib, name)))


def chipmunk_function_type(name: str) -> Any:
    """pymunk's cffi type of Chipmunk's function ``name`` (a cffi ``CType``, kind "function")."""
    return ffi.typeof(getattr(lib, name))


def struct_fields(name: str, *, declared_by: Any = ffi) -> list[tuple[str, int, int]]:
    """(field, offset, size) of the struct ``name`` as a cffi FFI declares it (pymunk's unless
    ``declared_by`` says otherwise), nested structs and arrays flattened to their leaves
    (``points[1].distance``)."""
    return _leaves(declared_by, declared_by.typeof(name), "", 0)


def _leaves(module_ffi: Any, ctype: Any, prefix: str, offset: int) -> list[tuple[str, int, int]]:
    if ctype.kind == "struct":
        out = []
        for field_name, field in ctype.fields:
            name = f"{prefix}.{field_name}" if prefix else field_name
            out += _leaves(module_ffi, field.type, name, offset + field.offset)
        return out
    if ctype.kind == "array":
        size = module_ffi.sizeof(ctype.item)
        return [
            leaf
            for i in range(ctype.length)
            for leaf in _leaves(module_ffi, ctype.item, f"{prefix}[{i}]", offset + i * size)
        ]
    return [(prefix, offset, module_ffi.sizeof(ctype))]


def set_pre_solve(space: pymunk.Space, type_a: int, type_b: int, function_address: int, data_address: int) -> None:
    """Make the C function at ``function_address`` the pre-solve of contacts between collision
    types ``type_a`` and ``type_b``, called with ``data_address`` as its data (Chipmunk calls it
    directly: Python is never entered)."""
    handler = lib.cpSpaceAddCollisionHandler(space._space, type_a, type_b)
    handler.preSolveFunc = ffi.cast("cpCollisionPreSolveFunc", function_address)
    handler.userData = ffi.cast("void *", data_address)


def step_space(space: pymunk.Space, space_ptr: Any, dt: float, substeps: int) -> None:
    """``substeps`` Chipmunk steps of ``dt`` under pymunk's lock, taken once for all of them.

    An add or remove from a Python callback during the steps waits until they are over, and is
    done then, as pymunk's own ``Space.step`` does it.
    """
    space._locked = True
    try:
        for _ in range(substeps):
            _space_step(space_ptr, dt)
    finally:
        space._locked = False
    if space._add_later:
        space.add(*space._add_later)
        space._add_later.clear()
    while space._remove_later:
        deferred, _ = space._remove_later.popitem()
        space._remove(deferred)
