"""The live loop's direct viser writes (``workbench.ui.viser_writes``) against viser's own setters.

Each write is made twice on a real viser server: through viser's property setter on one
handle and through the helper on a twin; the handles then read the same and the messages
waiting for the browsers (viser's outgoing buffer, what a connecting browser is sent) carry
the same values.
"""

from __future__ import annotations

import socket
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest
import viser
from viser import _messages

from workbench.ui.viser_writes import set_markdown, set_position, set_prop, set_scene_props


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def server() -> Iterator[viser.ViserServer]:
    s = viser.ViserServer(port=free_port(), verbose=False)
    yield s
    s.stop()


def queued(server: viser.ViserServer, kind: type, key: str, value: str) -> list[Any]:
    """The messages of ``kind`` for the entity ``key == value`` in the outgoing buffer, oldest first."""
    buffer = server._websock_server.get_message_buffer()
    with buffer.buffer_lock:
        messages = [buffer.message_from_id[i] for i in sorted(buffer.message_from_id)]
    return [m for m in messages if isinstance(m, kind) and getattr(m, key) == value]


def updates(server: viser.ViserServer, node: Any) -> dict[str, Any]:
    """Every field the buffered update messages of ``node`` set, applied in order (as a browser would)."""
    out: dict[str, Any] = {}
    for m in queued(server, _messages.SceneNodeUpdateMessage, "name", node.name):
        out.update(m.updates)
    return out


def test_scene_props_match_viser_setters(server: viser.ViserServer) -> None:
    empty = np.zeros((1, 2, 3), np.float32)
    theirs = server.scene.add_line_segments("/a", empty, (255, 0, 0))
    ours = server.scene.add_line_segments("/b", empty, (255, 0, 0))
    points = np.arange(24, dtype=np.float64).reshape(4, 2, 3) / 7  # float64: stored as the handle's float32
    colors = np.full((4, 2, 3), 200, np.uint8)
    theirs.points, theirs.colors = points, colors
    set_scene_props(ours, {"points": points, "colors": colors})
    for handle in (theirs, ours):
        assert handle.points.dtype == np.float32 and handle.colors.dtype == np.uint8
    np.testing.assert_array_equal(ours.points, theirs.points)
    np.testing.assert_array_equal(ours.colors, theirs.colors)
    sent_theirs, sent_ours = updates(server, theirs), updates(server, ours)
    assert sent_ours.keys() == sent_theirs.keys() == {"points", "colors"}
    for k in sent_ours:
        assert sent_ours[k].dtype == sent_theirs[k].dtype
        np.testing.assert_array_equal(sent_ours[k], sent_theirs[k])
    # A later write of one field: the browser ends with the newest value of each.
    set_prop(ours, "points", points[:2].astype(np.float32))
    assert updates(server, ours)["points"].shape == (2, 2, 3) and ours.points.shape == (2, 2, 3)
    np.testing.assert_array_equal(updates(server, ours)["colors"], colors)


def test_batched_mesh_and_position(server: viser.ViserServer) -> None:
    verts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
    faces = np.array([[0, 1, 2]], np.uint32)
    pos0, wxyz0 = np.zeros((3, 3), np.float32), np.tile([1.0, 0, 0, 0], (3, 1)).astype(np.float32)
    kw = {"batched_wxyzs": wxyz0, "batched_positions": pos0}
    theirs = server.scene.add_batched_meshes_simple("/m1", verts, faces, **kw)
    ours = server.scene.add_batched_meshes_simple("/m2", verts, faces, **kw)
    pos = np.array([[1, 2, 0], [3, 4, 0], [5, 6, 0]], np.float64)
    theirs.batched_positions = pos
    set_scene_props(ours, {"batched_positions": pos})
    np.testing.assert_array_equal(ours.batched_positions, theirs.batched_positions)
    sent_ours, sent_theirs = updates(server, ours)["batched_positions"], updates(server, theirs)["batched_positions"]
    assert sent_ours.dtype == sent_theirs.dtype == np.float32
    np.testing.assert_array_equal(sent_ours, sent_theirs)

    ball_a = server.scene.add_icosphere("/ball_a", radius=0.02)
    ball_b = server.scene.add_icosphere("/ball_b", radius=0.02)
    ball_a.position = (0.5, -1.25, 0.02)
    set_position(ball_b, (0.5, -1.25, 0.02))
    np.testing.assert_array_equal(ball_b.position, ball_a.position)
    (sent_a,) = queued(server, _messages.SetPositionMessage, "name", "/ball_a")
    (sent_b,) = queued(server, _messages.SetPositionMessage, "name", "/ball_b")
    assert sent_b.position == sent_a.position == (0.5, -1.25, 0.02) and sent_b.owner == sent_a.owner


def test_markdown(server: viser.ViserServer) -> None:
    theirs = server.gui.add_markdown("start")
    ours = server.gui.add_markdown("start")
    text = "| a | b |\n|---|---|\n| 1 | 2 |"
    theirs.content = text
    set_markdown(ours, text)
    assert ours.content == theirs.content == text

    def sent(handle: Any) -> list[str]:
        return [m.updates["_markdown"] for m in queued(server, _messages.GuiUpdateMessage, "uuid", handle._impl.uuid)]

    assert sent(ours) == sent(theirs) == [text]
    set_markdown(ours, text)  # the same text again: nothing more to send
    assert sent(ours) == [text]
    set_markdown(ours, "changed")
    assert sent(ours)[-1] == "changed" and ours.content == "changed"


def test_a_removed_handle_refuses_writes(server: viser.ViserServer) -> None:
    node = server.scene.add_line_segments("/gone", np.zeros((1, 2, 3), np.float32), (0, 0, 0))
    node.remove()
    with pytest.raises(RuntimeError):
        set_scene_props(node, {"points": np.zeros((2, 2, 3), np.float32)})
    with pytest.raises(RuntimeError):
        set_position(node, (0.0, 0.0, 0.0))
