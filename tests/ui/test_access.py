"""Who may connect (``workbench.ui.access``), with a real websocket client against a real viser server.

A browser sends its page's origin with every websocket handshake; a page of another site must
be refused before a single message is sent, and off loopback every connection needs the token.
Each test connects as a browser or a script would and checks what came back: scene messages
for the accepted, HTTP 403 and nothing else for the refused.
"""

from __future__ import annotations

import http.client
import socket
from collections.abc import Iterator
from pathlib import Path

import pytest
import viser
from websockets.exceptions import InvalidStatus
from websockets.sync.client import connect

from workbench.ui.access import Access, AccessError, is_loopback, start_viser


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def serve(host: str, token: str | None = None) -> tuple[viser.ViserServer, int, list[str]]:
    logged: list[str] = []
    server = start_viser(Access(host, token, log=logged.append), port=free_port(), label="test")
    server.scene.add_icosphere("/ball", radius=0.02)  # scene data a refused client must never see
    return server, server.get_port(), logged


@pytest.fixture
def loopback() -> Iterator[tuple[viser.ViserServer, int, list[str]]]:
    server, port, logged = serve("127.0.0.1")
    yield server, port, logged
    server.stop()


@pytest.fixture
def wildcard_with_token() -> Iterator[tuple[viser.ViserServer, int, list[str]]]:
    server, port, logged = serve("0.0.0.0", token="s3cret-token-123")
    yield server, port, logged
    server.stop()


def first_message(port: int, *, origin: str | None, path: str = "/", cookie: str | None = None) -> bytes:
    """Connect as viser's page does and return the first message the server sends."""
    headers = {"Cookie": cookie} if cookie else None
    with connect(
        f"ws://127.0.0.1:{port}{path}",
        origin=origin,  # type: ignore[arg-type]
        subprotocols=[f"viser-v{viser.__version__}"],  # type: ignore[list-item]
        additional_headers=headers,
        open_timeout=5,
    ) as ws:
        message = ws.recv(timeout=5)
    assert isinstance(message, bytes)
    return message


def refused_status(port: int, **kwargs: str | None) -> int:
    with pytest.raises(InvalidStatus) as refused:
        first_message(port, **kwargs)  # type: ignore[arg-type]
    return refused.value.response.status_code


@pytest.mark.parametrize("origin", ["http://127.0.0.1:{port}", "http://localhost:{port}", "http://[::1]:{port}", None])
def test_own_origin_and_scripts_connect_on_loopback(loopback, origin: str | None) -> None:
    _, port, logged = loopback
    assert len(first_message(port, origin=origin.format(port=port) if origin else None)) > 0
    assert logged == []


@pytest.mark.parametrize(
    "origin",
    [
        "http://evil.example",
        "http://evil.example:{port}",  # DNS rebinding: a foreign name that now resolves to 127.0.0.1
        "https://127.0.0.1:{port}",  # another scheme is another origin
        "http://127.0.0.1:{other}",  # another port on this machine: another site
        "null",  # a sandboxed iframe or a file:// page
    ],
)
def test_foreign_origin_is_refused_before_any_message(loopback, origin: str) -> None:
    _, port, logged = loopback
    assert refused_status(port, origin=origin.format(port=port, other=port + 1)) == 403
    assert len(logged) == 1 and "is not this workbench's page" in logged[0]


def test_a_refused_origin_is_logged_once(loopback) -> None:
    _, port, logged = loopback
    for _ in range(3):
        refused_status(port, origin="http://evil.example")
    refused_status(port, origin="http://other.example")
    assert len(logged) == 2


def test_off_loopback_a_token_is_required(wildcard_with_token) -> None:
    _, port, logged = wildcard_with_token
    assert refused_status(port, origin=None) == 403  # a script without the token
    assert refused_status(port, origin=None, path="/?token=wrong-token-1234") == 403
    assert refused_status(port, origin=f"http://127.0.0.1:{port}") == 403  # the own page, no token
    assert refused_status(port, origin="http://evil.example", path="/?token=s3cret-token-123") == 403
    assert any("no valid token" in line for line in logged)
    assert len(first_message(port, origin=None, path="/?token=s3cret-token-123")) > 0


def test_the_page_opened_with_the_token_gets_a_cookie_its_websocket_sends(wildcard_with_token) -> None:
    _, port, _ = wildcard_with_token
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=5)
    conn.request("GET", "/")
    assert conn.getresponse().status == 403  # the page itself is not served without the token
    conn.close()
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=5)
    conn.request("GET", "/?token=s3cret-token-123")
    response = conn.getresponse()
    body = response.read()
    cookie = response.getheader("Set-Cookie") or ""
    conn.close()
    assert response.status == 200 and b"<html" in body.lower()
    assert "HttpOnly" in cookie and "SameSite=Strict" in cookie
    # The page's websocket (to the URL without the query, as viser's client builds it) sends the cookie.
    own = f"http://127.0.0.1:{port}"
    assert len(first_message(port, origin=own, cookie=cookie.split(";")[0])) > 0
    assert refused_status(port, origin=own, cookie="workbench_token=forged-token-99") == 403


def test_the_page_is_served_on_loopback_without_a_token(loopback) -> None:
    _, port, _ = loopback
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=5)
    conn.request("GET", "/")
    response = conn.getresponse()
    assert response.status == 200 and response.getheader("Set-Cookie") is None
    conn.close()


def test_url_carries_the_token() -> None:
    assert Access("127.0.0.1").url(8080) == "http://127.0.0.1:8080"
    assert Access("0.0.0.0", "abcdefgh").url(8081) == "http://127.0.0.1:8081/?token=abcdefgh"
    assert Access("::1").url(8080) == "http://[::1]:8080"


@pytest.mark.parametrize(
    ("host", "loop"),
    [
        ("127.0.0.1", True),
        ("127.3.4.5", True),
        ("localhost", True),
        ("::1", True),
        ("0.0.0.0", False),
        ("192.168.1.9", False),
        ("example.org", False),
    ],
)
def test_is_loopback(host: str, loop: bool) -> None:
    assert is_loopback(host) is loop


def test_contract_viser_starts_its_server_through_the_checked_serve(monkeypatch) -> None:
    """If a viser upgrade starts its websocket server another way, nothing may be served unchecked."""
    import viser.infra._infra as infra

    assert "websockets.asyncio.server.serve(" in Path(infra.__file__).read_text()  # the hook start_viser swaps

    class Elsewhere:  # a viser that serves without ``websockets.asyncio.server.serve``
        def __init__(self, **kwargs: object) -> None:
            self.stopped = False

        def stop(self) -> None:
            self.stopped = True

    monkeypatch.setattr(viser, "ViserServer", Elsewhere)
    with pytest.raises(AccessError, match="origin check cannot be installed"):
        start_viser(Access("127.0.0.1"), port=free_port(), label="test")


def test_serve_off_loopback_prints_a_url_with_a_token_and_refuses_without_it(tmp_path) -> None:
    import re
    import subprocess
    import sys
    import time

    port = free_port()
    proc = subprocess.Popen(
        [sys.executable, "-m", "workbench.cli", "serve", "--host", "0.0.0.0", "--port", str(port)],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    try:
        assert proc.stdout is not None
        url = None
        seen: list[str] = []
        deadline = time.monotonic() + 60
        while url is None and time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line:
                break
            seen.append(line)
            if m := re.search(r"Skill Workbench: (http://\S+)", line):
                url = m.group(1)
        assert url is not None, "".join(seen)
        assert (m := re.fullmatch(rf"http://127\.0\.0\.1:{port}/\?token=([\w-]+)", url)), url
        token = m.group(1)
        assert refused_status(port, origin=None) == 403
        assert len(first_message(port, origin=None, path=f"/?token={token}")) > 0
    finally:
        proc.terminate()
        proc.wait(timeout=10)


def test_token_options_are_checked(capsys) -> None:
    from workbench.cli import main

    for argv, said in (
        (["serve", "--token", "abcdefgh12", "--no-token"], "exclude each other"),
        (["serve", "--token", "short"], "--token: 8 to 128"),
    ):
        with pytest.raises(SystemExit) as exited:
            main(argv)
        assert exited.value.code == 2
        assert said in capsys.readouterr().err


CAMERA = {
    "type": "ViewerCameraMessage",
    "wxyz": [1.0, 0.0, 0.0, 0.0],
    "position": [0.0, 0.0, 5.0],
    "fov": 1.0,
    "near": 0.01,
    "far": 100.0,
    "image_height": 600,
    "image_width": 800,
    "look_at": [0.0, 0.0, 0.0],
    "up_direction": [0.0, 0.0, 1.0],
}


def open_page(port: int):  # noqa: ANN201 - a websockets connection
    """A page as viser's client is one: connected, scene received, camera reported (viser counts
    a client from its first camera message)."""
    import msgspec

    ws = connect(
        f"ws://127.0.0.1:{port}",
        origin=f"http://127.0.0.1:{port}",  # type: ignore[arg-type]
        subprotocols=[f"viser-v{viser.__version__}"],
        open_timeout=5,
    )  # type: ignore[list-item]
    ws.recv(timeout=5)
    ws.send(msgspec.msgpack.encode(CAMERA))
    return ws


def until(pred, what: str, bound_s: float = 5.0) -> None:  # noqa: ANN001
    import time

    deadline = time.monotonic() + bound_s
    while not pred():
        assert time.monotonic() < deadline, f"not within {bound_s} s: {what}"
        time.sleep(0.01)  # polling interval of a bounded wait


@pytest.mark.parametrize("value", [1e20, -1e30, float("inf"), float("nan")])
def test_a_number_no_page_could_be_sent_is_refused_and_new_pages_still_connect(loopback, value: float) -> None:
    """A Seed of 1e20 typed in the page used to close every later connection (1011): viser stored
    the int and could no longer serialize its state for a new page."""
    import msgspec

    server, port, _ = loopback
    seed = server.gui.add_number("Seed", initial_value=3, step=1)
    good = server.gui.add_number("Other", initial_value=1, step=1)
    page = open_page(port)
    until(lambda: server.get_clients(), "the page counted as connected")
    for handle, sent in ((seed, value), (good, 7)):
        page.send(
            msgspec.msgpack.encode({"type": "GuiUpdateMessage", "uuid": handle._impl.uuid, "updates": {"value": sent}})
        )
    until(lambda: good.value == 7, "the good update applied")  # sent after the bad one: both were handled
    assert seed.value == 3
    page.close()
    assert len(first_message(port, origin=f"http://127.0.0.1:{port}")) > 0  # a new page gets the state


def test_an_upload_over_the_limit_is_refused_before_it_is_buffered(loopback) -> None:
    import msgspec

    from workbench.ui.access import MAX_UPLOAD_BYTES

    server, port, _ = loopback
    button = server.gui.add_upload_button("Open recording")
    uploads = server.gui._current_file_upload_states
    page = open_page(port)
    until(lambda: server.get_clients(), "the page counted as connected")
    start = {
        "type": "FileTransferStartUpload",
        "source_component_uuid": button._impl.uuid,
        "transfer_uuid": "big",
        "filename": "huge.mcap",
        "mime_type": "application/octet-stream",
        "part_count": 400,
        "size_bytes": MAX_UPLOAD_BYTES + 1,
    }
    page.send(msgspec.msgpack.encode(start))
    liar = {**start, "transfer_uuid": "liar", "size_bytes": 10, "part_count": 2}
    page.send(msgspec.msgpack.encode(liar))
    until(lambda: "liar" in uploads, "the small upload started")
    part = {
        "type": "FileTransferPart",
        "source_component_uuid": button._impl.uuid,
        "transfer_uuid": "liar",
        "part_index": 0,
        "content": b"x" * 1_000_000,
    }  # more than it announced
    page.send(msgspec.msgpack.encode(part))
    page.send(msgspec.msgpack.encode({**part, "transfer_uuid": "big"}))
    fine = server.gui.add_number("Probe", initial_value=0, step=1)
    page.send(msgspec.msgpack.encode({"type": "GuiUpdateMessage", "uuid": fine._impl.uuid, "updates": {"value": 1}}))
    until(lambda: fine.value == 1, "the messages after the parts handled")
    assert "big" not in uploads and uploads["liar"]["transferred_bytes"] == 0
    page.close()


def test_contract_viser_dispatches_inbound_messages_through_its_handler_table(loopback) -> None:
    """The inbound filter wraps viser's handlers in ``_incoming_handlers``: it must hold them."""
    from viser import _messages

    server, _, _ = loopback
    handlers = server._websock_server._incoming_handlers
    for kind in (_messages.GuiUpdateMessage, _messages.FileTransferStartUpload, _messages.FileTransferPart):
        assert handlers.get(kind), kind
        assert all(h.__qualname__.startswith("_guarded.") for h in handlers[kind])
