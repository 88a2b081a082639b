"""Writes to viser handles for the live loop, without viser's per-write casting and checks.

A property write through a viser handle (``node.points = arr``) casts the value against the
props' type hints (building ``npt.NDArray[...]`` aliases to compare with, on every write),
compares it with the current value (``np.array_equal``, ``np.allclose`` for poses), copies
arrays twice and only then queues the update message: about 60 us a write, 11 or 12 writes a
shown frame. The live loop knows what changed (it keys its writes) and builds every value
fresh in the right dtype, so it needs none of that. These helpers do what viser's setter does
once it has decided to send: store the value in the handle's state (what a read returns) and
queue the same update message viser would (``SceneNodeUpdateMessage``, ``SetPositionMessage``,
``GuiUpdateMessage``), through the same queueing methods (the scene's owner stamp included).

The contract: a value handed in is owned by viser from then on; the caller never mutates it
(it is both the handle's state and the queued message, read later by viser's sending thread).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from viser import _messages

__all__ = ["set_markdown", "set_position", "set_prop", "set_scene_props"]


def set_prop(node: Any, attr: str, value: Any) -> None:
    """``node.attr = value`` for a scene node's or GUI element's props field, sent unconditionally.

    An array is converted to the dtype the handle holds for ``attr`` (no copy when it is
    already of it), as viser's setter would.
    """
    impl = node._impl
    if impl.removed:
        raise RuntimeError(f"Cannot assign to {attr!r} on a removed {type(node).__name__}.")
    props = impl.props
    if isinstance(value, np.ndarray):
        current = getattr(props, attr)
        if isinstance(current, np.ndarray) and value.dtype != current.dtype:
            value = value.astype(current.dtype)
    setattr(props, attr, value)
    node._queue_update(attr, value)


def set_scene_props(node: Any, updates: dict[str, Any]) -> None:
    """``node.k = v`` for every props field in ``updates`` of one scene node, in one message.

    The browser applies the message's fields together (``SceneNodeUpdateMessage`` carries a
    dict). Arrays as in :func:`set_prop`; ``updates`` itself is viser's too from then on.
    """
    impl = node._impl
    if impl.removed:
        raise RuntimeError(f"Cannot assign to {sorted(updates)} on a removed {type(node).__name__}.")
    props = impl.props
    for attr, value in updates.items():
        if isinstance(value, np.ndarray):
            current = getattr(props, attr)
            if isinstance(current, np.ndarray) and value.dtype != current.dtype:
                value = updates[attr] = value.astype(current.dtype)
        setattr(props, attr, value)
    impl.api._queue_scene_message(_messages.SceneNodeUpdateMessage(impl.name, updates))


def set_position(node: Any, xyz: tuple[float, float, float]) -> None:
    """``node.position = xyz`` for a scene node, sent unconditionally."""
    impl = node._impl
    if impl.removed:
        raise RuntimeError(f"Cannot assign to 'position' on a removed {type(node).__name__}.")
    value = (float(xyz[0]), float(xyz[1]), float(xyz[2]))
    impl.position[:] = value
    impl.api._queue_scene_message(_messages.SetPositionMessage(impl.name, value))


def set_markdown(handle: Any, text: str) -> None:
    """``handle.content = text`` for a markdown element; nothing is sent if it shows ``text`` already.

    viser's setter rewrites ``![..](path)`` images into data URLs first; text with an image
    goes through it.
    """
    if text == handle._content:
        return
    if "![" in text:
        handle.content = text
        return
    handle._content = text  # what ``handle.content`` reads
    set_prop(handle, "_markdown", text)
