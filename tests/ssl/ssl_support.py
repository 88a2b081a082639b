"""Shared pieces of the SSL tests: loopback sockets, packets built from known values, sessions on a link."""

from __future__ import annotations

import socket
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from workbench.plays.play import load_play
from workbench.runtime.runner import Session
from workbench.ssl.link import SslLink
from workbench.ssl.options import Address, SslOptions
from workbench.ssl.wire import wrapper_pb
from workbench.workspace import Workspace

REPO = Path(__file__).resolve().parents[2]
LOOPBACK = "127.0.0.1"


def any_port(scheme: str = "udp") -> Address:
    """Loopback, port 0: the system picks a free port when the link binds it."""
    return Address(scheme, LOOPBACK, 0)


def receiver() -> socket.socket:
    """A UDP socket on a free loopback port (what grSim or an AI would listen with)."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind((LOOPBACK, 0))
    sock.settimeout(2.0)
    return sock


def to(sock: socket.socket, scheme: str) -> Address:
    return Address(scheme, LOOPBACK, sock.getsockname()[1])


def session_on(link: SslLink, play: str = "intercept_ball", *, seed: int = 0) -> Session:
    ws = Workspace(REPO)
    catalog = ws.skills()
    return Session(ws, load_play(ws.play_file(play), skill_names=set(catalog.classes)), seed=seed, catalog=catalog,
                   external=link)


def vision_in_link(**options: Any) -> SslLink:
    ws = Workspace(REPO)
    return SslLink.open(SslOptions(**options), vision_in=any_port(), field_geometry=ws.system().field)


def detection(
    *,
    camera_id: int = 0,
    frame_number: int = 1,
    t_capture: float,
    blue: Sequence[tuple[int, float, float, float]] = (),
    yellow: Sequence[tuple[int, float, float, float]] = (),
    balls: Sequence[tuple[float, float]] = (),
) -> bytes:
    """A serialized SSL_WrapperPacket with one detection frame (positions in mm, as on the wire)."""
    packet = wrapper_pb.SSL_WrapperPacket()
    d = packet.detection
    d.frame_number, d.t_capture, d.t_sent, d.camera_id = frame_number, t_capture, t_capture, camera_id
    for robots, out in ((blue, d.robots_blue), (yellow, d.robots_yellow)):
        for robot_id, x, y, orientation in robots:
            r = out.add()
            r.confidence, r.robot_id, r.x, r.y, r.orientation, r.pixel_x, r.pixel_y = 1.0, robot_id, x, y, \
                orientation, 0.0, 0.0
    for x, y in balls:
        b = d.balls.add()
        b.confidence, b.x, b.y, b.pixel_x, b.pixel_y = 1.0, x, y, 0.0, 0.0
    return packet.SerializeToString()


_SENDER = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)  # one source, as one SSL-Vision is


def send(link: SslLink, data: bytes, sender: socket.socket | None = None) -> None:
    """``data`` to the link's vision in, from the one test source (or from ``sender``)."""
    assert link.vision_in is not None
    (sender or _SENDER).sendto(data, (LOOPBACK, link.vision_in.port))


def wait_until(condition: Callable[[], bool], *, timeout_s: float = 5.0,
               poll: Callable[[], object] = lambda: None) -> bool:
    """Poll until ``condition()`` holds (True) or ``timeout_s`` passes (False)."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        poll()
        if condition():
            return True
        time.sleep(0.002)
    return False
