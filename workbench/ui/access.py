"""Who may talk to the workbench's server: the origin check and the token, at viser's edge.

Binding to loopback keeps other machines out, not other web sites: a page from any site open
in the same browser can open a websocket to ``ws://127.0.0.1:8080`` and do what the panel does
(change params, which the server writes to files; start runs). So every request is checked in
the websocket server's opening handshake, before viser sees it and before any message is sent:

- **Origin.** A browser always sends the page's origin with a websocket handshake. Accepted
  are the workbench's own: ``http://127.0.0.1:PORT``, ``http://localhost:PORT``,
  ``http://[::1]:PORT``, ``http://HOST:PORT`` for the ``--host`` given and, when bound to every
  address (``0.0.0.0``), the origin the request's own ``Host`` names. Anything else gets HTTP
  403 and is logged once per origin. A request without an Origin is not from a web page (a
  script, a test): it is accepted where no token is required.
- **Token.** With a ``--host`` other than loopback (or ``--token``), every request must carry
  the token: the URL printed at start has it (``/?token=...``, as Jupyter does); the page's
  answer sets it as a cookie (HttpOnly, SameSite=Strict) which the page's websocket then
  sends; a script may pass ``?token=`` on the websocket URL. Without it, HTTP 403.

viser has no hook for this: its websocket server is started inside a closure
(``viser.infra._infra``) that calls ``websockets.asyncio.server.serve(..., process_request=...)``.
:func:`start_viser` makes the server with that ``serve`` swapped, for the length of the
construction only, for a subclass that puts the check in front of viser's own
``process_request``; if viser ever starts its server another way, :func:`start_viser` raises
rather than serve unchecked (and ``tests/ui/test_access.py`` fails on the upgrade).
"""

from __future__ import annotations

import hmac
import inspect
import ipaddress
import math
import secrets
import sys
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from http import HTTPStatus
from http.cookies import SimpleCookie
from typing import Any
from urllib.parse import parse_qs, urlsplit

import viser
import websockets.asyncio.server as ws_server
from viser import _messages
from websockets.http11 import Request, Response

__all__ = ["MAX_UPLOAD_BYTES", "Access", "AccessError", "InboundFilter", "is_loopback", "new_token", "start_viser"]

_LOOPBACK_NAMES = ("127.0.0.1", "localhost", "[::1]")
_WILDCARD_HOSTS = ("0.0.0.0", "::", "")
_COOKIE = "workbench_token"


class AccessError(RuntimeError):
    """The access check could not be installed: the server is not started."""


def is_loopback(host: str) -> bool:
    """Is ``host`` (an address or a name) reachable only from this machine?"""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def new_token() -> str:
    """A fresh random token for a server's URL."""
    return secrets.token_urlsafe(24)


@dataclass
class Access:
    """What a request must show to reach the server bound to ``host``.

    ``token`` is required on every request when set (``None``: none is required, which only
    the CLI allows off loopback, with a warning).
    """

    host: str
    token: str | None = None
    log: Callable[[str], None] = field(default=lambda line: print(line, file=sys.stderr, flush=True))
    _logged: set[str] = field(default_factory=set, init=False, repr=False)
    _lock: threading.Lock = field(default_factory=threading.Lock, init=False, repr=False)

    def url(self, port: int) -> str:
        """The address to open in the browser (with the token, when one is required)."""
        host = "127.0.0.1" if self.host in _WILDCARD_HOSTS else self.host
        if ":" in host and not host.startswith("["):
            host = f"[{host}]"
        return f"http://{host}:{port}" + (f"/?token={self.token}" if self.token else "")

    def refusal(self, request: Request, port: int) -> str | None:
        """Why ``request`` (an HTTP request or a websocket handshake) is refused; ``None`` if it is not."""
        origin = request.headers.get("Origin")
        if origin is not None and not self._origin_allowed(origin, request, port):
            return f"origin {origin!r} is not this workbench's page"
        if self.token is not None and not self._has_token(request):
            return "no valid token (open the URL the workbench printed at start)"
        return None

    def _origin_allowed(self, origin: str, request: Request, port: int) -> bool:
        hosts = [*_LOOPBACK_NAMES]
        if self.host not in _WILDCARD_HOSTS:
            hosts.append(f"[{self.host}]" if ":" in self.host and not self.host.startswith("[") else self.host)
        allowed = {f"http://{h}:{port}" for h in hosts}
        if self.host in _WILDCARD_HOSTS and (host_header := request.headers.get("Host")):
            allowed.add(f"http://{host_header}")
        return origin.lower() in {a.lower() for a in allowed}

    def _has_token(self, request: Request) -> bool:
        assert self.token is not None
        offered = [*parse_qs(urlsplit(request.path).query).get("token", [])]
        cookies = SimpleCookie()
        for header in request.headers.get_all("Cookie"):
            try:
                cookies.load(header)
            except Exception:  # a malformed cookie header is no token
                continue
        if _COOKIE in cookies:
            offered.append(cookies[_COOKIE].value)
        return any(hmac.compare_digest(t.encode(), self.token.encode()) for t in offered)

    def guard(self, inner: Callable[..., Any] | None) -> Callable[[Any, Request], Any]:
        """A ``process_request`` for the websocket server: the check, then ``inner`` (viser's)."""

        def process_request(connection: Any, request: Request) -> Any:
            port = int(connection.local_address[1])
            reason = self.refusal(request, port)
            if reason is not None:
                self._log_once(reason)
                return connection.respond(HTTPStatus.FORBIDDEN, f"Skill Workbench: refused: {reason}\n")
            response = inner(connection, request) if inner is not None else None
            if isinstance(response, Response) and self.token is not None:
                response.headers["Set-Cookie"] = f"{_COOKIE}={self.token}; Path=/; HttpOnly; SameSite=Strict"
            return response

        return process_request

    def _log_once(self, reason: str) -> None:
        with self._lock:
            if reason in self._logged:
                return
            self._logged.add(reason)
        self.log(f"workbench: refused a connection: {reason} (further ones like it are not logged)")


# A recording of the live history (two minutes, 12 robots) is about 11 MB: a hundred is generous.
MAX_UPLOAD_BYTES = 100_000_000
# Beyond int64 a value no longer serializes for the next page that connects (viser's msgpack):
# one such number, typed in a field, used to close every later connection.
_MAX_NUMBER = 2.0**63


class InboundFilter:
    """What a page may send, checked before viser handles it (wrapping viser's own handlers).

    - A GUI update carrying a number that is not finite or beyond int64 is dropped: viser would
      store it, send it to every other page, and fail to send its state to any new one.
    - An upload larger than :data:`MAX_UPLOAD_BYTES` (as declared, or as its parts add up) is
      refused, with a notification to the page, instead of being buffered in memory.
    """

    def __init__(self, server: viser.ViserServer, *, max_upload_bytes: int = MAX_UPLOAD_BYTES) -> None:
        self.server = server
        self.max_upload_bytes = max_upload_bytes
        self._uploads: dict[str, tuple[int, int]] = {}  # transfer -> (declared bytes, received bytes)
        self._lock = threading.Lock()
        handlers = server._websock_server._incoming_handlers  # viser's dispatch table (test_access checks)
        for kind, check in (
            (_messages.GuiUpdateMessage, self._update_ok),
            (_messages.FileTransferStartUpload, self._upload_start_ok),
            (_messages.FileTransferPart, self._upload_part_ok),
        ):
            if kind not in handlers:
                raise AccessError(
                    f"viser {viser.__version__} has no handler for {kind.__name__}: the inbound "
                    "filter cannot be installed"
                )
            handlers[kind] = [_guarded(handler, check) for handler in handlers[kind]]

    def _update_ok(self, client_id: int, message: Any) -> bool:
        for value in message.updates.values():
            number = isinstance(value, int | float) and not isinstance(value, bool)
            if number and (not math.isfinite(value) or abs(value) >= _MAX_NUMBER):
                self._tell(client_id, "Value refused", f"{value!r} is not a number the workbench can hold")
                return False
        return True

    def _upload_start_ok(self, client_id: int, message: Any) -> bool:
        if 0 <= message.size_bytes <= self.max_upload_bytes and message.part_count >= 0:
            with self._lock:
                self._uploads[message.transfer_uuid] = (int(message.size_bytes), 0)
            return True
        self._tell(
            client_id,
            "Upload refused",
            f"{message.filename[:60]!r} is {message.size_bytes / 1e6:.0f} MB; the limit is "
            f"{self.max_upload_bytes / 1e6:.0f} MB",
        )
        return False

    def _upload_part_ok(self, client_id: int, message: Any) -> bool:
        with self._lock:
            declared, received = self._uploads.get(message.transfer_uuid, (0, 0))
            received += len(message.content)
            if received > declared:  # more than announced (or an unknown transfer): not buffered
                self._uploads.pop(message.transfer_uuid, None)
                return False
            if received == declared:
                self._uploads.pop(message.transfer_uuid, None)
            else:
                self._uploads[message.transfer_uuid] = (declared, received)
        return True

    def _tell(self, client_id: int, title: str, body: str) -> None:
        client = self.server.get_clients().get(client_id)
        if client is not None:
            client.add_notification(title, body, auto_close_seconds=10.0, color="red")


def _guarded(handler: Callable[..., Any], ok: Callable[[int, Any], bool]) -> Callable[..., Any]:
    """``handler``, called only for messages ``ok`` accepts (async if ``handler`` is: viser awaits those)."""
    if inspect.iscoroutinefunction(handler):

        async def checked_async(client_id: int, message: Any) -> None:
            if ok(client_id, message):
                await handler(client_id, message)

        return checked_async

    def checked(client_id: int, message: Any) -> None:
        if ok(client_id, message):
            handler(client_id, message)

    return checked


_START_LOCK = threading.Lock()


def start_viser(access: Access, *, port: int, label: str) -> viser.ViserServer:
    """A started viser server on ``access.host:port`` whose every request goes through ``access``,
    and whose every inbound GUI update and upload goes through an :class:`InboundFilter`.

    Raises :class:`AccessError` (after stopping the server) if viser did not start its
    websocket server through ``websockets.asyncio.server.serve``, where the check is put.
    """
    original = ws_server.serve
    installed: list[bool] = []

    class _CheckedServe(original):  # type: ignore[misc, valid-type]
        def __init__(self, handler: Any, *args: Any, process_request: Any = None, **kwargs: Any) -> None:
            installed.append(True)
            super().__init__(handler, *args, process_request=access.guard(process_request), **kwargs)

    with _START_LOCK:  # the swap is process-wide: one server starts at a time
        ws_server.serve = _CheckedServe  # type: ignore[misc]
        try:
            server = viser.ViserServer(host=access.host, port=port, label=label, verbose=False)
        finally:
            ws_server.serve = original  # type: ignore[misc]
    if installed:
        try:
            InboundFilter(server)
        except AccessError:
            server.stop()
            raise
    if not installed:
        server.stop()
        raise AccessError(
            f"viser {viser.__version__} no longer starts its websocket server through "
            "websockets.asyncio.server.serve: the origin check cannot be installed"
        )
    return server
