"""Speculative robot contacts: the pre-solve that keeps robots from sinking into walls and each other.

Chipmunk moves bodies before it looks for contacts, so a robot at 3 m/s would sink one
substep's travel into a wall before anything stops it. Robots therefore collide through a
*hull* grown by a margin larger than a substep's travel, and every hull contact goes through a
pre-solve that makes it speculative: a contact the robot cannot reach this substep is ignored,
and one it can reach lets it close exactly the real gap (``speculative_pre_solve`` in
``native.c`` says how).

That pre-solve runs for every hull contact in every substep, so it is C, handed to Chipmunk as
the collision handler's function: Python is never entered (in Python it cost 10-12 us a call
and dominated crowded scenes).
"""

from __future__ import annotations

from typing import Any

import pymunk

from workbench.sim import native, pymunk_edge

__all__ = ["install"]


def install(
    space: pymunk.Space, type_a: int, type_b: int, margin_a_m: float, margin_b_m: float, slack_mps2: float
) -> Any:
    """Make contacts between collision types ``type_a`` (a hull grown by ``margin_a_m``) and
    ``type_b`` (a hull grown by ``margin_b_m``, or a static wall when 0) speculative.
    ``slack_mps2``: the most the relative normal velocity can change a second (the substep's
    length, which may change from frame to frame, is read from the space at each call).

    Returns what must stay alive as long as the space (the C callback's data).
    """
    data = native.speculation(margin_a_m, margin_b_m, slack_mps2)
    function = native.address(native.ffi.addressof(native.lib, "speculative_pre_solve"))
    pymunk_edge.set_pre_solve(space, type_a, type_b, function, native.address(data))
    return data
