"""Vision presets: perfect is the truth; realistic is noisy, late, lossy, and tracks velocity."""

from __future__ import annotations

import math

import numpy as np
import pytest

from workbench.model.world import BallState, RobotState, Team
from workbench.runtime.vision import VisionModule, VisionPreset

DT = 1 / 60


def run(preset: VisionPreset, seed: int, frames: int, ball_at, robot_at=None):
    vision = VisionModule(preset, frame_dt_s=DT, rng=np.random.default_rng(seed))
    out = []
    for i in range(frames):
        t = i * DT
        bx, by, bvx, bvy = ball_at(t)
        rx, ry = robot_at(t) if robot_at else (0.0, 0.0)
        robots = [RobotState(Team.OURS, 0, rx, ry, 0.3), RobotState(Team.THEIRS, 1, 1.0, 1.0, 3.0)]
        out.append(vision.observe(i, t, BallState(bx, by, 0.0, bvx, bvy), robots))
    return out


def rolling(t: float) -> tuple[float, float, float, float]:
    return (-2.0 + 1.5 * t, 0.5, 1.5, 0.0)


def test_perfect_vision_is_the_truth() -> None:
    frames = run(VisionPreset.PERFECT, 0, 30, rolling)
    last = frames[-1]
    assert (last.ball.x, last.ball.vx) == rolling(29 * DT)[::2]
    assert last.ours[0].heading == 0.3 and last.theirs[1].x == 1.0
    assert all(f.ball.seen for f in frames)


def test_realistic_vision_is_late_by_about_35_ms() -> None:
    frames = run(VisionPreset.REALISTIC, 1, 120, rolling)
    lags = [(rolling(f.time_s)[0] - f.ball.x) / 1.5 for f in frames[60:]]
    assert 0.025 <= float(np.median(lags)) <= 0.045


def test_realistic_vision_is_noisy_and_drops_detections() -> None:
    frames = run(VisionPreset.REALISTIC, 2, 600, lambda t: (0.0, 0.0, 0.0, 0.0))
    xs = np.array([f.ours[0].x for f in frames[10:]])
    assert 0.0003 < xs.std() < 0.005  # millimetres of jitter, not centimetres
    dropped = sum(not f.ball.seen for f in frames)
    assert 10 <= dropped <= 60  # about 5 %


def test_velocity_is_estimated_not_copied() -> None:
    frames = run(VisionPreset.REALISTIC, 3, 120, rolling)
    vx = np.array([f.ball.vx for f in frames[60:]])
    assert abs(vx.mean() - 1.5) < 0.1
    assert vx.std() > 0  # an estimate, with noise


def test_velocity_follows_a_kick_within_a_few_frames() -> None:
    def kicked(t: float) -> tuple[float, float, float, float]:
        return (0.0, 0.0, 0.0, 0.0) if t < 1.0 else (5.0 * (t - 1.0), 0.0, 5.0, 0.0)

    frames = run(VisionPreset.REALISTIC, 4, 90, kicked)
    kick_frame = 60 + 2 + 2  # one second, the vision delay, and a frame to see it move
    speeds = [math.hypot(f.ball.vx, f.ball.vy) for f in frames[kick_frame + 2 : kick_frame + 10]]
    assert min(speeds) > 4.0


@pytest.mark.parametrize("preset", list(VisionPreset), ids=lambda p: p.value)
def test_same_seed_same_frames(preset: VisionPreset) -> None:
    a = run(preset, 9, 50, rolling)
    b = run(preset, 9, 50, rolling)
    assert [(f.ball.x, f.ours[0].y) for f in a] == [(f.ball.x, f.ours[0].y) for f in b]
