"""The closed loop on loopback: workbench A simulates and publishes its world as SSL-Vision and
takes RobotControl for blue; workbench B sees only those packets, runs intercept_ball on them and
sends RobotControl back. A judges the play on its true world. (20 trials, with the two as
separate `workbench run` processes: bench/bench_ssl_closed_loop.py.)"""

from __future__ import annotations

import time

from ssl_support import LOOPBACK, REPO, any_port, session_on

from workbench.runtime.runner import Outcome
from workbench.ssl.link import SslLink
from workbench.ssl.options import Address, Color, SslOptions
from workbench.workspace import Workspace

TRIALS = 5


def test_intercept_ball_over_the_wire() -> None:
    field = Workspace(REPO).system().field
    options = SslOptions(team=Color.BLUE)
    b_link = SslLink.open(options, vision_in=any_port(), field_geometry=field)
    a_link = SslLink.open(options, vision_out=Address("udp", LOOPBACK, b_link.vision_in.port),
                          accept=(Color.BLUE, any_port("sim")), field_geometry=field)
    b_link.commands_out = SslLink.open(options, commands=Address("sim", LOOPBACK, a_link.commands_in.port),
                                       field_geometry=field).commands_out
    outcomes = []
    try:
        for seed in range(TRIALS):
            a = session_on(a_link, seed=seed)
            b = session_on(b_link, seed=seed)
            next_frame = time.perf_counter()
            while a.outcome is None:  # A in real time; B steps on each frame A sends (its 4 cameras' packets)
                a.step()
                if b_link.wait_for_vision(0.01):
                    if b.outcome is not None:  # B judges its own copy: it starts its play again
                        b.reset(b.seed)
                    b.step()
                next_frame += a.frame_dt_s
                time.sleep(max(next_frame - time.perf_counter(), 0.0))
            outcomes.append((seed, a.outcome, a.reason))
    finally:
        a_link.close()
        b_link.close()
    successes = [o for o in outcomes if o[1] is Outcome.SUCCESS]
    assert len(successes) >= 0.8 * TRIALS, outcomes
    # Everything went over the wire: A's robot moved only by B's commands.
    assert a_link.commands_in.counters.detections > 100
    assert b_link.vision_in.counters.detections > 400 and not b_link.vision_in.counters.problems()
