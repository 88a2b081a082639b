"""``serve`` and ``run`` on SSL networks: the link the flags ask for, and real-time trials.

:func:`open_link` turns the flags of :func:`workbench.ssl.options.add_arguments` into an open
:class:`workbench.ssl.link.SslLink` (or one line saying what is wrong). :func:`run_live` steps
a Session in real time on it: on each vision packet when the world comes from SSL-Vision (so a
command leaves as soon as the packet that caused it is in), else at the loop's frame rate (the
world goes out at the vision rate). :func:`cmd_run` is ``workbench run PLAY`` with those flags.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from collections.abc import Callable
from typing import Any

from workbench.model.system import SystemParams
from workbench.plays.play import Play
from workbench.runtime.runner import Outcome, Session, TrialResult
from workbench.runtime.vision import VisionPreset
from workbench.ssl.link import SslLink
from workbench.ssl.options import SIM_PORTS, Address, Color, SslOptions, parse_address
from workbench.workspace import Workspace

__all__ = ["LinkError", "cmd_run", "open_link", "run_live"]


class LinkError(Exception):
    """A bad SSL flag or a socket that cannot be opened: one line for the command line (exit 2)."""


def options_from(args: argparse.Namespace) -> SslOptions:
    if not (0.01 <= args.vision_lost_s <= 10.0):
        raise LinkError(f"--vision-lost-s must be from 0.01 to 10 s, got {args.vision_lost_s:g}")
    return SslOptions(team=Color(args.team), flip=args.our_half == "positive", vision_lost_s=args.vision_lost_s,
                      cameras=args.cameras)


def open_link(args: argparse.Namespace, system: SystemParams) -> SslLink:
    """The link ``args`` ask for, its sockets open. LinkError (one line) on a bad flag or a port
    that cannot be bound."""
    options = options_from(args)
    if args.vision_in and args.vision != VisionPreset.PERFECT.value:
        raise LinkError("--vision-in: the world is SSL-Vision's; drop --vision (realistic vision simulates it)")
    if args.vision_in and args.vision_out:
        raise LinkError("give --vision-in or --vision-out (not both): the world comes from one place")
    if args.accept and not args.vision_out:
        raise LinkError("--accept drives simulated robots: it needs --vision-out, so their AI can see them")
    try:
        vision_in = parse_address(args.vision_in, ("udp",)) if args.vision_in else None
        vision_out = parse_address(args.vision_out, ("udp",)) if args.vision_out else None
        commands = None
        if args.commands != "none":
            commands = parse_address(args.commands, ("grsim", "sim"), default_port=SIM_PORTS[options.team.value])
        accept = _accept(args.accept) if args.accept else None
    except ValueError as exc:
        raise LinkError(str(exc)) from None
    if commands is not None and vision_in is None:
        raise LinkError("--commands sends what the skills decide on SSL-Vision's world: give --vision-in too")
    try:
        return SslLink.open(options, vision_in=vision_in, commands=commands, vision_out=vision_out, accept=accept,
                            field_geometry=system.field, chip_angle_deg=system.robot.chip_angle_deg)
    except OSError as exc:
        raise LinkError(f"cannot open the SSL sockets: {exc.strerror or exc}") from None


def _accept(text: str) -> tuple[Color, Address]:
    color_text, _, where = text.partition("@")
    try:
        color = Color(color_text)
    except ValueError:
        raise ValueError(f"bad --accept {text!r}: expected blue or yellow, then @HOST:PORT if not the default") \
            from None
    address = parse_address(f"sim://{where or '127.0.0.1'}", ("sim",), default_port=SIM_PORTS[color.value])
    return color, address


def run_live(session: Session, link: SslLink, *, stop: Callable[[], bool] = lambda: False) -> None:
    """Step ``session`` in real time until its play has an outcome (or ``stop()``).

    With vision in, a frame is stepped as soon as a packet of a new capture instant arrives (the
    other cameras' packets of that instant are merged into it), so the command leaves within
    the frame's own computing time; without vision for a frame and a half, on a timer (the
    robots are then told to stop). Otherwise at the loop's frame rate.
    """
    dt = session.frame_dt_s
    limit = math.ceil(session.play.timeout_s / dt) + 2
    deadline = time.perf_counter()
    stepped_capture = -math.inf
    vin = link.vision_in
    while session.outcome is None and session.frame_number < limit and not stop():
        if vin is not None:
            if link.wait_for_vision(deadline - time.perf_counter()):
                vin.poll()
                if vin.newest_capture < stepped_capture + dt / 2 and time.perf_counter() < deadline:
                    continue  # the rest of an instant already stepped on (another camera's), or no vision
            elif time.perf_counter() < deadline:
                continue
            stepped_capture = vin.newest_capture
            session.step()
            now = time.perf_counter()
            deadline = now + (dt if vin.lost(now) else 1.5 * dt)
        else:
            now = time.perf_counter()
            if deadline > now:
                time.sleep(deadline - now)
            session.step()
            deadline = max(deadline + dt, time.perf_counter() - dt)  # fell behind: no burst to catch up


def cmd_run(args: argparse.Namespace, ws: Workspace, plays: list[Play], overrides: dict[str, dict[str, Any]]) -> int:
    """``workbench run PLAY --vision-in/--vision-out/...``: the trials one after another, live.
    LinkError (one line) for bad usage, before anything runs."""
    if len(plays) != 1:
        raise LinkError("the SSL flags run one play (not --all)")
    if args.workers is not None or args.cluster is not None or args.record or args.record_failures:
        raise LinkError("the SSL flags run the trials here, live, one after another: drop --workers, --cluster "
                        "and --record")
    play = plays[0]
    link = open_link(args, ws.system(play.division))
    results: list[TrialResult] = []
    try:
        session = Session(ws, play, seed=args.seed, vision=VisionPreset(args.vision), overrides=overrides,
                          external=link)
        for i in range(args.trials):
            if i:
                session.reset(args.seed + i)
            run_live(session, link)
            result = TrialResult(session.seed, session.outcome or Outcome.TIMEOUT, round(session.time_s, 6),
                                 session.frame_number, session.reason, session.first_error)
            results.append(result)
            if not args.json:
                print(f"seed {result.seed}: {result.outcome.value} at {result.time_s:.2f} s: {result.reason}",
                      flush=True)
    except KeyboardInterrupt:
        pass
    finally:
        status = link.status()
        line = link.status_line()
        link.close()
    successes = sum(r.outcome is Outcome.SUCCESS for r in results)
    if args.json:
        print(json.dumps({"play": play.name, "trials": len(results), "seed": args.seed, "successes": successes,
                          "success_rate": successes / len(results) if results else 0.0,
                          "trials_detail": [r.to_json() for r in results], "ssl": status}, indent=2))
    else:
        print(f"{play.name}: {successes}/{len(results)} succeeded, live on SSL networks")
        print(line.replace("**", ""))
    return 0
