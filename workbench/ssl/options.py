"""The SSL link's options, addresses and command-line flags (no protobuf here: ``serve`` and ``run``
register these flags at every start; :mod:`workbench.ssl.cli` opens the link only when asked).
"""

from __future__ import annotations

import argparse
import enum
import ipaddress
import re
import socket
from collections.abc import Sequence
from dataclasses import dataclass

__all__ = ["Address", "Color", "SslOptions", "add_arguments", "parse_address", "wanted"]

VISION_GROUP = "224.5.23.2"  # SSL-Vision's multicast group
DEFAULT_VISION = f"udp://{VISION_GROUP}:10006"
DEFAULT_PORTS = {"udp": 10006, "grsim": 20011}
SIM_PORTS = {"blue": 10301, "yellow": 10302}  # the simulation protocol's team control ports


class Color(enum.Enum):
    BLUE = "blue"
    YELLOW = "yellow"

    @property
    def other(self) -> Color:
        return Color.YELLOW if self is Color.BLUE else Color.BLUE


@dataclass(frozen=True, slots=True)
class Address:
    """``scheme://host:port``: where packets go or come from."""

    scheme: str
    host: str
    port: int

    def __str__(self) -> str:
        return f"{self.scheme}://{self.host}:{self.port}"

    @property
    def multicast(self) -> bool:
        try:
            return ipaddress.ip_address(self.host).is_multicast
        except ValueError:
            return False


def parse_address(text: str, schemes: Sequence[str], *, default_port: int | None = None) -> Address:
    """``scheme://HOST[:PORT]`` (one of ``schemes``) as an Address; ValueError saying what was
    expected, for a bad scheme, host or port (the host must resolve)."""
    match = re.fullmatch(r"([a-z]+)://([^\s/:\[\]]+)(?::(\d{1,5}))?/?", text.strip())  # IPv4 or a name
    expected = " or ".join(f"{s}://HOST:PORT" for s in schemes)
    if not match:
        raise ValueError(f"bad address {text!r}: expected {expected}")
    scheme, host, port_text = match.groups()
    if scheme not in schemes:
        raise ValueError(f"bad address {text!r}: expected {expected}")
    port = int(port_text) if port_text else DEFAULT_PORTS.get(scheme, default_port or 0)
    if not 1 <= port <= 65535:
        raise ValueError(f"bad address {text!r}: the port must be from 1 to 65535")
    try:  # resolved once, here: a send never waits on a name lookup
        host = socket.getaddrinfo(host, port, socket.AF_INET, socket.SOCK_DGRAM)[0][4][0]
    except OSError as exc:
        raise ValueError(f"bad address {text!r}: cannot resolve {host!r} ({exc.strerror or exc})") from None
    return Address(scheme, host, port)


@dataclass(frozen=True, slots=True)
class SslOptions:
    """How the link reads and talks: our colour, which half we defend, the time-outs."""

    team: Color = Color.BLUE
    flip: bool = False  # we defend SSL-Vision's +x half: the workbench frame is turned by pi
    vision_lost_s: float = 0.25  # no detection this long: our robots are told to stop
    command_timeout_s: float = 0.25  # commands in: a robot without a command this long stops
    cameras: int = 4  # vision out: cameras splitting the field
    geometry_period_s: float = 1.0  # vision out: a geometry packet this often


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The SSL flags of ``serve`` and ``run``."""
    g = p.add_argument_group("SSL networks (README: Running on grSim, ER-Force's simulator or a real field)")
    g.add_argument("--vision-in", nargs="?", const=DEFAULT_VISION, metavar="udp://HOST:PORT",
                   help=f"take the world from SSL-Vision packets instead of the simulator (default {DEFAULT_VISION})")
    g.add_argument("--vision-out", metavar="udp://HOST:PORT",
                   help="publish the simulated world as SSL-Vision packets (with geometry) at the vision rate")
    g.add_argument("--commands", default="none", metavar="grsim://HOST:PORT|sim://HOST:PORT|none",
                   help="send our robots' commands to grSim (port 20011) or a simulation-protocol simulator "
                   "(RobotControl, port 10301 blue / 10302 yellow); default none")
    g.add_argument("--team", choices=[c.value for c in Color], default="blue", help="our colour (default blue)")
    g.add_argument("--our-half", choices=["negative", "positive"], default="negative",
                   help="the half of SSL-Vision's field we defend (default negative x)")
    g.add_argument("--accept", metavar="COLOR[@HOST:PORT]",
                   help="with --vision-out: drive COLOR's simulated robots by RobotControl received on HOST:PORT "
                   "(default 127.0.0.1:10301 blue / 10302 yellow)")
    g.add_argument("--vision-lost-s", type=float, default=SslOptions().vision_lost_s,
                   help="our robots are told to stop after this long without vision (default %(default)s)")
    g.add_argument("--cameras", type=int, choices=[1, 2, 4], default=SslOptions().cameras,
                   help="cameras vision out splits the field into (default %(default)s)")


def wanted(args: argparse.Namespace) -> bool:
    """True when ``args`` ask for any SSL link."""
    return bool(getattr(args, "vision_in", None) or getattr(args, "vision_out", None)
                or getattr(args, "commands", "none") != "none" or getattr(args, "accept", None))
