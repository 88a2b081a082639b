"""Bad input on the wire: every kind is survived, counted and shown; the loop never stalls."""

from __future__ import annotations

import socket
import time

import pytest
from ssl_support import LOOPBACK, detection, send, session_on, vision_in_link, wait_until

from workbench.ssl.link import MAX_DATAGRAMS_A_POLL
from workbench.ssl.wire import control_pb, geometry_pb, grsim_pb, wrapper_pb

GOOD = dict(blue=[(0, -1500.0, 250.0, 0.0)], balls=[(500.0, 0.0)])


@pytest.fixture
def link():
    link = vision_in_link(vision_lost_s=0.2)
    yield link
    link.close()


def counters(link) -> dict[str, int]:
    return link.status()["vision_in"]["counters"]


def step_after(link, session, data: bytes) -> None:
    """Send ``data``, then a good frame; wait until both are read; step. The good frame is used."""
    before = counters(link)["packets"]
    send(link, data)
    send(link, detection(t_capture=time.time(), **GOOD))
    assert wait_until(lambda: counters(link)["packets"] >= before + 2, poll=link.vision_in.poll)
    session.step()
    assert session.vision.current.ours[0].x == pytest.approx(-1.5, abs=1e-6)


def grsim_bytes() -> bytes:
    packet = grsim_pb.grSim_Packet()
    packet.commands.timestamp, packet.commands.isteamyellow = 1.0, False
    return packet.SerializeToString()


def robot_control_bytes() -> bytes:
    packet = control_pb.RobotControl()
    packet.robot_commands.add(id=1, kick_speed=2.0)
    return packet.SerializeToString()


@pytest.mark.parametrize(
    ("data", "kind"),
    [
        (b"\xff\xfe garbage \x00\x01", "undecodable"),
        (detection(t_capture=1e9, **GOOD)[:-7], "undecodable"),  # truncated
        (grsim_bytes(), "wrong_type"),  # another protocol's message on the vision port
        (robot_control_bytes(), "wrong_type"),
        (b"", "wrong_type"),
        (b"\x0a" + b"\x00" * 20000, "oversized"),  # a huge datagram: dropped unread
    ],
    ids=["garbage", "truncated", "grsim-packet", "robot-control", "empty", "huge"],
)
def test_a_bad_datagram_is_counted_and_the_next_good_one_used(link, data: bytes, kind: str) -> None:
    session = session_on(link)
    step_after(link, session, data)
    assert counters(link)[kind] == 1
    assert counters(link)["detections"] == 1
    assert kind.replace("_", " ") in link.status_line()


def test_implausible_values_are_dropped(link) -> None:
    session = session_on(link)
    t = time.time()
    nan = float("nan")
    send(link, detection(t_capture=t, blue=[(0, nan, 0.0, 0.0), (99, 0.0, 0.0, 0.0), (1, 9e7, 0.0, 0.0)],
                         balls=[(nan, 1.0)]))
    bad_geometry = wrapper_pb.SSL_WrapperPacket()
    f = bad_geometry.geometry.field
    f.field_length, f.field_width, f.goal_width, f.goal_depth, f.boundary_width = 10**8, 6000, 1000, 180, 300
    send(link, bad_geometry.SerializeToString())
    step_after(link, session, b"")
    c = counters(link)
    assert c["implausible"] == 5  # NaN robot, id 99, 90 km away, NaN ball, a 100 km field
    assert "field_length_m" in link.status()["vision_in"]["field_problem"]
    assert session.system.field.field_length_m == 9.0  # the bad geometry changed nothing


def test_out_of_order_packets_are_dropped(link) -> None:
    session = session_on(link)
    t = time.time()
    send(link, detection(frame_number=10, t_capture=t, **GOOD))
    send(link, detection(frame_number=9, t_capture=t - 1 / 60, blue=[(0, 3000.0, 0.0, 0.0)]))  # late
    send(link, detection(frame_number=10, t_capture=t, blue=[(0, 3000.0, 0.0, 0.0)]))  # repeated
    assert wait_until(lambda: counters(link)["packets"] == 3, poll=link.vision_in.poll)
    session.step()
    assert counters(link)["out_of_order"] == 2
    assert session.vision.current.ours[0].x == pytest.approx(-1.5, abs=1e-6)


def test_two_sources_on_one_address(link) -> None:
    session = session_on(link)
    other = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        send(link, detection(t_capture=time.time(), **GOOD))
        for k in range(3):
            send(link, detection(t_capture=time.time() + k, blue=[(0, 3000.0, 0.0, 0.0)]), sender=other)
        assert wait_until(lambda: counters(link)["packets"] == 4, poll=link.vision_in.poll)
        session.step()
        assert counters(link)["other_source"] == 3
        assert session.vision.current.ours[0].x == pytest.approx(-1.5, abs=1e-6)  # kept to the first
        assert "2 sources" in link.status_line()
        # The first falls silent longer than vision_lost_s: the other is taken.
        time.sleep(0.25)
        send(link, detection(t_capture=time.time() + 10, blue=[(0, 3000.0, 0.0, 0.0)]), sender=other)
        assert wait_until(lambda: counters(link)["detections"] == 2, poll=link.vision_in.poll)
        session.step()
        assert session.vision.current.ours[0].x == pytest.approx(3.0, abs=1e-6)
    finally:
        other.close()


def test_a_camera_that_stops(link) -> None:
    session = session_on(link)
    t0 = time.time()
    send(link, detection(camera_id=1, t_capture=t0, balls=[(2000.0, 1000.0)]))
    for k in range(3):
        send(link, detection(camera_id=0, frame_number=k, t_capture=t0 + k / 60, **GOOD))
    assert wait_until(lambda: counters(link)["detections"] == 4, poll=link.vision_in.poll)
    time.sleep(1.05)  # camera 1 silent for over a second, camera 0 goes on
    send(link, detection(camera_id=0, frame_number=5, t_capture=time.time(), **GOOD))
    assert wait_until(lambda: counters(link)["detections"] == 5, poll=link.vision_in.poll)
    session.step()
    status = link.status()["vision_in"]
    assert status["cameras"] == [0] and status["stale_cameras"] == [1]
    assert "silent cameras 1" in link.status_line()
    assert session.vision.current.ours[0].x == pytest.approx(-1.5, abs=1e-6)


def test_a_flood_is_read_in_bounded_bites(link) -> None:
    session = session_on(link)
    flood = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        for _ in range(2 * MAX_DATAGRAMS_A_POLL):
            flood.sendto(b"\x00garbage", (LOOPBACK, link.vision_in.port))
        session.step()  # one frame reads one bite, not the whole flood
        assert counters(link)["undecodable"] == MAX_DATAGRAMS_A_POLL
        session.step()
        assert counters(link)["undecodable"] == 2 * MAX_DATAGRAMS_A_POLL
        assert session.frame_number == 2
    finally:
        flood.close()


def test_geometry_lines_are_the_protocols(link) -> None:
    """The geometry packet vision out writes decodes with the protocol's shape types."""
    from workbench.ssl.wire import cameras_for, geometry_packet

    field = session_on(link).system.field
    packet = wrapper_pb.SSL_WrapperPacket.FromString(geometry_packet(field, cameras_for(field, 4)))
    kinds = {line.type for line in packet.geometry.field.field_lines}
    assert geometry_pb.TopTouchLine in kinds and geometry_pb.HalfwayLine in kinds
    assert packet.geometry.field.field_arcs[0].type == geometry_pb.CenterCircle
    assert [c.camera_id for c in packet.geometry.calib] == [0, 1, 2, 3]
