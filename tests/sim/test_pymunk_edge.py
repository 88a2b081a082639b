"""The simulator's use of pymunk's private names (``workbench.sim.pymunk_edge``) against real pymunk.

Each thing the module relies on is used here the way the simulator uses it, on a plain pymunk
space, so a pymunk upgrade that renames or changes one fails here first: the Chipmunk pointers
behind bodies and spaces, the body getters, the lock around a step, a C pre-solve installed
without Python, and native.h's mirrors of Chipmunk's structs and function types.
"""

from __future__ import annotations

from typing import Any

import pymunk
import pytest

from workbench.sim import native, pymunk_edge, speculative


def test_body_pointers_and_getters_read_what_pymunk_reads() -> None:
    body = pymunk.Body(1.0, 1.0)
    body.position, body.velocity, body.angle, body.angular_velocity = (1.5, -2.0), (0.25, 3.0), 0.7, -1.25
    ptr = pymunk_edge.body_pointer(body)
    p, v = pymunk_edge.get_position(ptr), pymunk_edge.get_velocity(ptr)
    assert (p.x, p.y, v.x, v.y) == (1.5, -2.0, 0.25, 3.0)
    assert (pymunk_edge.get_angle(ptr), pymunk_edge.get_angular_velocity(ptr)) == (0.7, -1.25)
    other = pymunk.Body(1.0, 1.0)
    addresses = {pymunk_edge.pointer_address(ptr), pymunk_edge.pointer_address(pymunk_edge.body_pointer(other))}
    assert len(addresses) == 2 and 0 not in addresses


def test_the_compiled_robot_read_sees_the_bodies_through_their_addresses() -> None:
    body = pymunk.Body(1.0, 1.0)
    body.position, body.velocity, body.angle, body.angular_velocity = (1.5, -2.0), (0.25, 3.0), 0.5, -1.25
    bodies = native.pointers([pymunk_edge.pointer_address(pymunk_edge.body_pointer(body))])
    out = native.ffi.new("double[6]")
    native.lib.robots_read(native.body_api(), bodies, 1, out)
    assert list(out) == [1.5, -2.0, 0.5, 0.25, 3.0, -1.25]


def test_steps_under_the_lock_defer_adds_and_removes_until_they_are_over() -> None:
    space = pymunk.Space()
    ball = pymunk.Body(1.0, 1.0)
    space.add(ball, pymunk.Circle(ball, 0.1))
    extra = pymunk.Body(1.0, 1.0)
    seen_during: list[bool] = []

    def add_extra(body: pymunk.Body, gravity: object, damping: float, dt: float) -> None:
        if not seen_during:
            space.add(extra)  # Chipmunk would abort on a change mid-step: pymunk must defer it
        seen_during.append(extra in space.bodies)

    ball.velocity_func = add_extra
    pymunk_edge.step_space(space, pymunk_edge.space_pointer(space), 0.01, 3)
    assert seen_during == [False, False, False] and extra in space.bodies
    ball.velocity_func = lambda body, gravity, damping, dt: space.remove(extra) if extra in space.bodies else None
    pymunk_edge.step_space(space, pymunk_edge.space_pointer(space), 0.01, 3)
    assert extra not in space.bodies


def overlapping_pair(*, speculative_margin_m: float | None) -> float:
    """Two resting discs overlapping by 1 cm, stepped: how far apart their centres end up.

    With the speculative pre-solve and a hull margin of ``speculative_margin_m`` on each,
    the real gap is 2 * margin - 1 cm: wide enough to be ignored."""
    space = pymunk.Space()
    space.collision_slop = 1e-4  # as the simulator: Chipmunk corrects overlaps beyond 0.1 mm
    bodies = []
    for x in (0.0, 0.19):
        body = pymunk.Body(1.0, 1.0)
        body.position = (x, 0.0)
        shape = pymunk.Circle(body, 0.1)
        shape.collision_type = 1
        space.add(body, shape)
        bodies.append(body)
    keep = None
    if speculative_margin_m is not None:
        keep = speculative.install(space, 1, 1, speculative_margin_m, speculative_margin_m, 1.0)
    for _ in range(10):
        pymunk_edge.step_space(space, pymunk_edge.space_pointer(space), 1 / 180, 1)
    del keep
    return bodies[1].position.x - bodies[0].position.x


def test_a_c_pre_solve_installed_on_the_handler_is_what_chipmunk_calls() -> None:
    assert overlapping_pair(speculative_margin_m=None) > 0.19  # Chipmunk pushes them apart
    assert overlapping_pair(speculative_margin_m=0.05) == 0.19  # the pre-solve ignored the contact


def test_native_h_mirrors_chipmunks_structs_field_by_field() -> None:
    for ours, theirs in native.MIRRORED_STRUCTS.items():
        mine = pymunk_edge.struct_fields(ours, declared_by=native.ffi)
        pymunks = pymunk_edge.struct_fields(theirs)
        assert [(o, s) for _, o, s in mine] == [(o, s) for _, o, s in pymunks], (ours, mine, pymunks)
        normalize = str.maketrans("", "", "_")
        assert [n.translate(normalize).lower() for n, _, _ in mine] == [n.lower() for n, _, _ in pymunks]
        assert native.ffi.sizeof(ours) == pymunk_edge.ffi.sizeof(theirs)


def _shape(ffi: Any, ctype: Any) -> tuple[object, ...]:
    """What a C call depends on of a type: its kind and size (pointers: just "pointer")."""
    if ctype.kind == "pointer":
        return ("pointer",)
    if ctype.kind == "void":
        return ("void",)
    return (ctype.kind, ffi.sizeof(ctype))


@pytest.mark.parametrize(
    ("struct", "functions"),
    [("BodyApi", native.BODY_API_FUNCTIONS), ("Speculation", native.SPECULATION_FUNCTIONS)],
)
def test_native_h_function_pointers_have_chipmunks_signatures(struct: str, functions: dict[str, str]) -> None:
    fields = dict(native.ffi.typeof(struct).fields)
    assert set(functions) <= set(fields)
    for field, name in functions.items():
        ours = fields[field].type  # cffi types a pointer to a function as a "function"
        theirs = pymunk_edge.chipmunk_function_type(name)
        assert ours.kind == theirs.kind == "function", name
        assert _shape(native.ffi, ours.result) == _shape(pymunk_edge.ffi, theirs.result), name
        assert [_shape(native.ffi, a) for a in ours.args] == [_shape(pymunk_edge.ffi, a) for a in theirs.args], name
    data = native.speculation(0.01, 0.0, 1.0)
    assert native.address(data.get_points) == pymunk_edge.chipmunk_address("cpArbiterGetContactPointSet")
