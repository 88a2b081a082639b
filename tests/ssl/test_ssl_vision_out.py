"""Vision out: a third-party SSL-Vision client from PyPI (``sslclient``, its own generated
modules, in its own process) decodes what the workbench publishes; commands in drive its robots."""

from __future__ import annotations

import importlib.util
import json
import os
import socket
import subprocess
import sys
import textwrap
import time

import pytest
from ssl_support import LOOPBACK, REPO, any_port, session_on

from workbench.model.world import Team
from workbench.ssl.link import SslLink
from workbench.ssl.options import Address, Color, SslOptions
from workbench.ssl.wire import control_pb, error_pb, feedback_pb
from workbench.workspace import Workspace

CLIENT = textwrap.dedent("""
    import json, socket, sys
    from google.protobuf.json_format import MessageToDict
    import sslclient
    class WholeDatagrams(socket.socket):
        # sslclient reads 1024 bytes a datagram; a geometry packet with 4 cameras' calibration is
        # 1070 (ssl-vision's own are over 1 kB too): read each whole.
        def recvfrom(self, bufsize, *args):
            return super().recvfrom(65536, *args)
    client = sslclient.client(ip="127.0.0.1", port=0)
    # sslclient's connect() joins a multicast group; here it listens on loopback unicast instead,
    # and decodes with its own receive() and generated modules.
    client.sock = WholeDatagrams(socket.AF_INET, socket.SOCK_DGRAM)
    client.sock.bind(("127.0.0.1", 0))
    client.sock.settimeout(5)
    print(client.sock.getsockname()[1], flush=True)
    packets = []
    while len(packets) < int(sys.argv[1]):
        packets.append(MessageToDict(client.receive(), preserving_proto_field_name=True))
    print(json.dumps(packets), flush=True)
""")


def start_client(count: int) -> tuple[subprocess.Popen[str], int]:
    env = {**os.environ, "PROTOCOL_BUFFERS_PYTHON_IMPLEMENTATION": "python"}  # its 2019 modules need it
    proc = subprocess.Popen([sys.executable, "-c", CLIENT, str(count)], stdout=subprocess.PIPE, text=True, env=env,
                            cwd="/")
    line = proc.stdout.readline() if proc.stdout else ""
    if not line.strip().isdigit():
        proc.kill()
        pytest.fail(f"the sslclient process did not start: {line!r}")
    return proc, int(line)


def test_a_third_party_client_decodes_what_the_workbench_publishes() -> None:
    # Not imported here: its modules declare the same messages in protobuf's one default pool.
    assert importlib.util.find_spec("sslclient"), "sslclient is in the test extras: pip install -e '.[test]'"
    proc, port = start_client(12)
    ws = Workspace(REPO)
    link = SslLink.open(SslOptions(team=Color.YELLOW, cameras=4), vision_out=Address("udp", LOOPBACK, port),
                        field_geometry=ws.system().field)
    try:
        session = session_on(link)
        true = []
        for _ in range(2):  # 2 frames x 4 cameras + a geometry packet, then more frames to fill 12
            true.append((session.robots[(Team.OURS, 0)], session.ball))
            session.step()
        for _ in range(2):
            session.step()
        out, _ = proc.communicate(timeout=20)
    finally:
        link.close()
        if proc.poll() is None:
            proc.kill()
    packets = json.loads(out.splitlines()[-1])
    geometry = [p["geometry"] for p in packets if "geometry" in p]
    detections = [p["detection"] for p in packets if "detection" in p]
    assert len(geometry) == 1 and geometry[0]["field"]["field_length"] == 9000
    assert geometry[0]["field"]["field_width"] == 6000 and len(geometry[0]["calib"]) == 4
    assert sorted({d["camera_id"] for d in detections}) == [0, 1, 2, 3]
    robot, ball = true[0]
    first = [d for d in detections if d["frame_number"] == 0]
    seen = [r for d in first for r in d.get("robots_yellow", [])]  # we are yellow: our robot 0 is yellow
    assert seen and all(r["robot_id"] == 0 for r in seen)
    assert seen[0]["x"] == pytest.approx(robot.x * 1000, abs=0.01)
    assert seen[0]["y"] == pytest.approx(robot.y * 1000, abs=0.01)
    assert seen[0]["orientation"] == pytest.approx(robot.heading, abs=1e-6)
    balls = [b for d in first for b in d.get("balls", [])]
    assert balls and balls[0]["x"] == pytest.approx(ball.x * 1000, abs=0.01)
    assert not any(d.get("robots_blue") for d in detections)  # the play has no opponents


def test_robot_control_in_drives_the_accepted_robots() -> None:
    ws = Workspace(REPO)
    link = SslLink.open(SslOptions(), vision_out=Address("udp", LOOPBACK, 9), accept=(Color.BLUE, any_port("sim")),
                        field_geometry=ws.system().field)
    ai = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    ai.settimeout(2)
    try:
        session = session_on(link)
        start = session.robots[(Team.OURS, 0)]
        command = control_pb.RobotControl()
        r = command.robot_commands.add(id=0)
        r.move_command.global_velocity.vel_x, r.move_command.global_velocity.vel_y = 0.0, 1.0  # +y, whatever heading
        r.move_command.global_velocity.vel_angular = 0.0
        wheel = command.robot_commands.add(id=1)
        wheel.move_command.wheel_velocity.front_right = 1.0
        wheel.move_command.wheel_velocity.back_right = wheel.move_command.wheel_velocity.back_left = 1.0
        wheel.move_command.wheel_velocity.front_left = 1.0
        for _ in range(40):
            ai.sendto(command.SerializeToString(), (LOOPBACK, link.commands_in.port))
            session.step()
            time.sleep(0.001)
        moved = session.robots[(Team.OURS, 0)]
        assert moved.y - start.y > 0.3 and abs(moved.x - start.x) < 0.05
        answer = feedback_pb.RobotControlResponse.FromString(ai.recv(65536))
        assert answer.feedback[0].id.id == 0
        assert answer.errors[0].unsupported_capability == \
            error_pb.SIMULATOR_CAPABILITY_MOVE_WHEEL_VELOCITY
        assert link.status()["commands_in"]["unsupported"] == 40
        # Commands stop: the robot stops (after command_timeout_s), it does not run on.
        time.sleep(0.3)
        for _ in range(30):
            session.step()
        assert abs(session.robots[(Team.OURS, 0)].vy) < 0.05
    finally:
        ai.close()
        link.close()
