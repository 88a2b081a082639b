"""The page's status says where the world comes from and what goes out (serve --vision-in)."""

from __future__ import annotations

import socket
import time

import pytest
from ssl_support import REPO, any_port, detection, send, wait_until

from workbench.ssl.link import SslLink
from workbench.ssl.options import SslOptions
from workbench.ui.commands import Start
from workbench.ui.server import Workbench
from workbench.workspace import Workspace


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_the_status_line_shows_the_vision_source_and_what_goes_out() -> None:
    ws = Workspace(REPO)
    link = SslLink.open(SslOptions(vision_lost_s=5.0), vision_in=any_port(), field_geometry=ws.system().field)
    app = Workbench(ws, port=free_port(), play="intercept_ball", external=link).start()
    try:
        assert app.session is not None and app.session.external is link
        app.command(Start())
        t0 = time.time()
        for k in range(20):
            send(link, detection(camera_id=k % 2, frame_number=k, t_capture=t0 + k / 60,
                                 blue=[(0, -1500.0, 300.0, 0.0)], balls=[(800.0, 0.0)]))
        send(link, b"garbage")
        status = lambda: app.controls.status.content  # noqa: E731
        assert wait_until(lambda: "SSL-Vision at udp://127.0.0.1:" in status() and "undecodable 1" in status()
                          and "cameras 0,1" in status(), timeout_s=10), status()
        assert "commands: none" in status()
        assert wait_until(lambda: abs(app.session.vision.current.ours[0].x + 1.5) < 1e-6, timeout_s=5)
        # The timeline records the external run as it records a simulated one: the skills' frame as seen.
        recording = app.recorder.take()
        seen = recording.frame(len(recording) - 1).vision
        assert seen.ours[0].x == pytest.approx(-1.5, abs=1e-6) and seen.ball.x == pytest.approx(0.8, abs=1e-6)
    finally:
        app.stop()
        link.close()
