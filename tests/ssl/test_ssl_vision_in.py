"""Vision in: SSL_WrapperPackets built with protobuf from known values reach the skills' vision
frame with those values; the cameras merge, the tracker gives velocities, geometry sets the field."""

from __future__ import annotations

import math
import time

import pytest
from ssl_support import detection, send, session_on, vision_in_link, wait_until

from workbench.ssl.options import Color
from workbench.ssl.wire import geometry_packet


@pytest.fixture
def link():
    link = vision_in_link()
    yield link
    link.close()


def test_known_values_arrive_in_the_skills_frame(link) -> None:
    session = session_on(link)
    t = time.time()
    send(link, detection(t_capture=t, blue=[(0, -1234.5, 567.25, 0.5)], yellow=[(3, 2000.0, -1000.0, 3.0)],
                         balls=[(250.0, -125.0)]))
    session.step()
    frame = session.vision.current
    me = frame.ours[0]
    # Float32 on the wire: millimetres as sent, within a micrometre; heading as sent.
    assert (me.x, me.y, me.heading) == pytest.approx((-1.2345, 0.56725, 0.5), abs=1e-6)
    assert (frame.ball.x, frame.ball.y) == pytest.approx((0.25, -0.125), abs=1e-6)
    assert me.seen
    # The skill's own view is that frame: what it reads through self.frame.
    skill = session.assigned_skill(0)
    assert skill is not None and skill.frame.ours[0].x == pytest.approx(-1.2345, abs=1e-6)
    status = link.status()["vision_in"]
    assert status["counters"]["detections"] == 1 and status["cameras"] == [0]
    assert "SSL-Vision at udp://127.0.0.1:" in link.status_line()


def test_our_colour_and_half(link) -> None:
    link.close()
    yellow = vision_in_link(team=Color.YELLOW, flip=True)
    try:
        session = session_on(yellow)
        send(yellow, detection(t_capture=time.time(), blue=[(0, 500.0, 500.0, 0.0)], yellow=[(0, 1000.0, -250.0, 0.25)],
                               balls=[(100.0, 200.0)]))
        session.step()
        me = session.vision.current.ours[0]
        # Yellow is ours; we defend +x, so the workbench's frame is SSL-Vision's turned by pi.
        assert (me.x, me.y) == pytest.approx((-1.0, 0.25), abs=1e-6)
        assert me.heading == pytest.approx(0.25 - math.pi, abs=1e-6)
        assert (session.ball.x, session.ball.y) == pytest.approx((-0.1, -0.2), abs=1e-6)
    finally:
        yellow.close()


def test_cameras_merge_and_the_tracker_gives_velocity(link) -> None:
    session = session_on(link)
    t0 = time.time()
    for k in range(30):  # a robot at 1 m/s along +x, the ball at -0.5 m/s along y, two cameras
        t = t0 + k / 60
        x = -2000.0 + 1000.0 * k / 60
        send(link, detection(camera_id=0, frame_number=k, t_capture=t, blue=[(0, x, 0.0, 0.0)]))
        send(link, detection(camera_id=1, frame_number=k, t_capture=t + 0.001, blue=[(0, x + 0.5, 0.0, 0.0)],
                             balls=[(0.0, -500.0 * k / 60)]))
        assert wait_until(lambda k=k: link.vision_in.cameras.get(1) is not None
                          and link.vision_in.cameras[1].frame_number == k, poll=link.vision_in.poll)
    session.step()
    me = session.vision.current.ours[0]
    assert me.vx == pytest.approx(1.0, abs=0.05) and me.vy == pytest.approx(0.0, abs=0.05)
    assert session.vision.current.ball.vy == pytest.approx(-0.5, abs=0.05)
    status = link.status()["vision_in"]
    assert status["cameras"] == [0, 1] and status["counters"]["detections"] == 60
    # One robot from two cameras: still one of ours (the play's robot 0), not two.
    assert list(session.vision.current.ours) == [0]


def test_the_field_comes_from_geometry(link) -> None:
    session = session_on(link)
    division_a = session.workspace.system("A").field
    assert session.system.field != division_a
    send(link, geometry_packet(division_a, []))
    send(link, detection(t_capture=time.time(), blue=[(0, -1000.0, 0.0, 0.0)]))
    session.step()
    field = session.system.field  # the packet's sizes: the session now runs on them
    carried = ("field_length_m", "field_width_m", "goal_width_m", "goal_depth_m", "boundary_width_m",
               "defense_area_width_m", "defense_area_depth_m", "center_circle_radius_m", "penalty_mark_distance_m")
    assert {k: getattr(field, k) for k in carried} == {k: getattr(division_a, k) for k in carried}
    assert field.goal_boundary_width_m == 0.3  # not on the wire: the workspace's own value is kept
    assert link.status()["vision_in"]["field"] == [12.0, 9.0]
    assert session.vision.current.ours[0].x == pytest.approx(-1.0, abs=1e-6)
    again = session_on(link)  # a new session on the same link (the page's Reset, another play): the same field
    send(link, detection(t_capture=time.time() + 0.1, blue=[(0, -1000.0, 0.0, 0.0)]))
    again.step()
    assert again.system.field.field_length_m == 12.0


def test_an_unseen_robot_is_told_to_stop_and_a_seen_one_is_not() -> None:
    from ssl_support import REPO, any_port, receiver, to

    from workbench.ssl.link import SslLink
    from workbench.ssl.options import SslOptions
    from workbench.ssl.wire import control_pb
    from workbench.workspace import Workspace

    sim = receiver()
    link = SslLink.open(SslOptions(vision_lost_s=0.2), vision_in=any_port(), commands=to(sim, "sim"),
                        field_geometry=Workspace(REPO).system().field)
    try:
        session = session_on(link)
        send(link, detection(t_capture=time.time(), blue=[(0, -2000.0, 0.0, 0.0)], balls=[(1000.0, 500.0)]))
        session.step()
        moving = control_pb.RobotControl.FromString(sim.recv(65536))
        v = moving.robot_commands[0].move_command.local_velocity
        assert moving.robot_commands[0].id == 0 and (v.forward, v.left, v.angular) != (0.0, 0.0, 0.0)
        time.sleep(0.25)  # longer than vision_lost_s without a packet
        session.step()
        stopped = control_pb.RobotControl.FromString(sim.recv(65536))
        v = stopped.robot_commands[0].move_command.local_velocity
        assert (v.forward, v.left, v.angular) == (0.0, 0.0, 0.0)
        assert "vision lost" in link.status_line()
    finally:
        link.close()
        sim.close()
