"""Enum members read at plain class-attribute speed on Python 3.11, for every skill at once.

Skills are written plainly (``State.APPROACH``, not a module-level alias), so the framework makes
that fast. On Python 3.11 every attribute read on an Enum class goes through a slow path because
``EnumType`` defines ``__getattr__``: about 100 ns a ``State.X`` against 25 ns for a plain class
(measured here), many times a frame in every skill. That ``__getattr__`` only looks members up in
``_member_map_``, which 3.11 already places in the class's own dict (or behind ``enum.property``
for members named like an Enum attribute), so Python 3.12 removed it (member access there is a
plain read). This module does what 3.12 does, once, when the workbench is imported: on 3.11 only,
and only if ``EnumType.__getattr__`` is the member-map lookup this module expects.
"""

from __future__ import annotations

import enum
import sys

__all__ = ["plain_enum_access"]


def plain_enum_access() -> bool:
    """Drop Python 3.11's ``EnumType.__getattr__`` (3.12 has none); True if it was dropped now."""
    getattr_hook = enum.EnumType.__dict__.get("__getattr__")
    if sys.version_info[:2] != (3, 11) or getattr_hook is None:
        return False
    if "_member_map_" not in getattr_hook.__code__.co_names:  # not the lookup 3.12 removed: leave it
        return False
    del enum.EnumType.__getattr__
    return True


plain_enum_access()
