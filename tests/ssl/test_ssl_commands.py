"""Commands out: grSim's packets and the simulation protocol's RobotControl, as the protocols define them."""

from __future__ import annotations

import math
import time

import pytest
from ssl_support import REPO, any_port, detection, receiver, send, session_on, to

from workbench.ssl.link import SslLink
from workbench.ssl.options import Color, SslOptions
from workbench.ssl.wire import CommandOut, control_pb, grsim_packet, grsim_pb, robot_control
from workbench.workspace import Workspace


def test_grsim_packets_carry_our_robots_commands() -> None:
    grsim = receiver()
    link = SslLink.open(SslOptions(team=Color.YELLOW), vision_in=any_port(), commands=to(grsim, "grsim"),
                        field_geometry=Workspace(REPO).system().field)
    try:
        session = session_on(link)
        send(link, detection(t_capture=time.time(), yellow=[(0, -2000.0, 0.0, 0.0)], balls=[(1000.0, 1000.0)]))
        session.step()
        packet = grsim_pb.grSim_Packet.FromString(grsim.recv(65536))
        c = packet.commands
        assert c.isteamyellow and [r.id for r in c.robot_commands] == [0]
        r = c.robot_commands[0]
        drive = session.sim.drive_commands  # what motion control decided, before physics
        assert (r.veltangent, r.velnormal, r.velangular) == pytest.approx((drive[0], drive[1], drive[2]), abs=1e-5)
        assert not r.wheelsspeed and (r.veltangent, r.velnormal, r.velangular) != (0.0, 0.0, 0.0)
    finally:
        link.close()
        grsim.close()


def test_kicks_and_chips_on_the_wire() -> None:
    kick = CommandOut(3, 1.0, -0.5, 2.0, dribble=True, kick_speed_mps=4.0)
    chip = CommandOut(4, 0.0, 0.0, 0.0, kick_speed_mps=4.0, chip=True)
    g = grsim_pb.grSim_Packet.FromString(grsim_packet([kick, chip], yellow=False, timestamp=1.5, chip_angle_deg=45.0))
    a, b = g.commands.robot_commands
    assert (a.kickspeedx, a.kickspeedz, a.spinner) == (4.0, 0.0, True)
    assert b.kickspeedx == pytest.approx(4 / math.sqrt(2), abs=1e-5) and b.kickspeedz == pytest.approx(b.kickspeedx)
    rc = control_pb.RobotControl.FromString(robot_control([kick, chip], chip_angle_deg=45.0))
    a, b = rc.robot_commands
    assert (a.id, a.kick_speed, a.kick_angle, a.dribbler_speed > 0) == (3, 4.0, 0.0, True)
    assert (a.move_command.local_velocity.forward, a.move_command.local_velocity.left) == (1.0, -0.5)
    assert (b.kick_speed, b.kick_angle, b.dribbler_speed) == (4.0, 45.0, 0.0)
