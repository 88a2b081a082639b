"""Where the browser's camera looks: the field fitted beside the control panel, and the presets.

Pure geometry (no viser here): :func:`fit_field` computes the near-top-down view that shows the
whole field, walls included, in the part of the window the panel leaves free (viser's panel
floats over the right side of the canvas), with the field's middle in the middle of that part;
:func:`behind_goal` and :func:`follow_ball` are the other presets; :func:`project` maps a
world point to the pixel a view draws it at (what the browser tests measure against), and
:func:`px_per_m` says how many pixels a metre on the floor takes (what the scene sizes its
screen-constant ball marker by).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["PANEL_PX", "View", "behind_goal", "fit_field", "follow_ball", "project", "px_per_m"]

# viser's "large" control panel (24 em of 16 px), the 16 px it floats off the window's right
# edge and a gap of 8 px before it (measured in Chromium: the panel starts at x = 1200 of 1600).
PANEL_PX = 24 * 16 + 16 + 8
FOV_RAD = math.radians(40.0)  # narrow: little perspective, so a top-down view reads like a plan
TILT_DEG = 3.0  # "nearly" top-down: the orbit controls have a stable up direction


@dataclass(frozen=True, slots=True)
class View:
    """A camera pose in world coordinates (+z up): where it is, what it looks at, its vertical fov."""

    position: tuple[float, float, float]
    look_at: tuple[float, float, float]
    fov_rad: float = FOV_RAD
    up: tuple[float, float, float] = (0.0, 0.0, 1.0)


def _from_above(x: float, y: float, distance_m: float, *, tilt_deg: float = TILT_DEG,
                fov_rad: float = FOV_RAD) -> View:
    t = math.radians(tilt_deg)
    return View((x, y - distance_m * math.sin(t), distance_m * math.cos(t)), (x, y, 0.0), fov_rad)


def fit_field(half_x_m: float, half_y_m: float, image_w: int, image_h: int, *, panel_px: int = PANEL_PX,
              margin: float = 0.015, height_m: float = 0.16) -> View:
    """The near-top-down view showing the box x in [-half_x_m, half_x_m], y in [-half_y_m, half_y_m]
    (up to ``height_m``: the walls and goals) whole, as large as it fits beside a panel ``panel_px``
    wide on the right of an ``image_w`` x ``image_h`` canvas, centred in the part left free
    (``margin``: the share of that part left around it). Fitted through :func:`project`, so the
    slight tilt's perspective is taken into account."""
    free_w = max(image_w - panel_px, image_w * 0.5)  # a narrow window: the panel covers part of it
    target_w, target_h = free_w * (1 - 2 * margin), image_h * (1 - 2 * margin)
    s = min(target_w / (2 * half_x_m), target_h / (2 * half_y_m))  # px per m, first guess
    distance = image_h / (2 * s * math.tan(FOV_RAD / 2))
    x, y = (image_w - free_w) / 2 / s, 0.0
    corners = [(sx * half_x_m, sy * half_y_m, z) for sx in (-1, 1) for sy in (-1, 1) for z in (0.0, height_m)]
    for _ in range(6):
        view = _from_above(x, y, distance)
        px = np.array([project(view, c, image_w, image_h) for c in corners])
        (u0, v0), (u1, v1) = px.min(axis=0), px.max(axis=0)
        k = max((u1 - u0) / target_w, (v1 - v0) / target_h)
        scale = distance / (image_h / (2 * math.tan(FOV_RAD / 2)))  # metres per pixel at the look-at point
        # Move the box's middle to the free part's middle, then zoom to fit.
        x += ((u0 + u1) / 2 - free_w / 2) * scale
        y -= ((v0 + v1) / 2 - image_h / 2) * scale
        distance *= k
    return _from_above(x, y, distance)


def behind_goal(half_x_m: float, *, ours: bool = True) -> View:
    """From behind (and above) our goal, looking down the field toward theirs."""
    sign = -1.0 if ours else 1.0
    return View((sign * (half_x_m + 2.6), 0.0, 3.2), (-sign * 1.0, 0.0, 0.0), math.radians(55.0))


def follow_ball(x: float, y: float, *, height_m: float = 4.5) -> View:
    """Top-down over the ball, close: about 3 m of field across the window's height."""
    return _from_above(x, y, height_m)


def _basis(view: View) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The camera's right, up and forward unit vectors."""
    pos, at = np.asarray(view.position, float), np.asarray(view.look_at, float)
    forward = (at - pos) / np.linalg.norm(at - pos)
    right = np.cross(forward, np.asarray(view.up, float))
    if np.linalg.norm(right) < 1e-9:  # looking straight along up: +x is right
        right = np.array([1.0, 0.0, 0.0])
    right /= np.linalg.norm(right)
    return right, np.cross(right, forward), forward


def project(view: View, point: tuple[float, float, float], image_w: int, image_h: int) -> tuple[float, float]:
    """The pixel (from the canvas's top left) at which ``view`` draws the world ``point``."""
    right, up, forward = _basis(view)
    d = np.asarray(point, float) - np.asarray(view.position, float)
    depth = float(d @ forward)
    if depth <= 0:
        raise ValueError(f"{point} is behind the camera")
    f_px = image_h / (2 * math.tan(view.fov_rad / 2))
    return image_w / 2 + f_px * float(d @ right) / depth, image_h / 2 - f_px * float(d @ up) / depth


def px_per_m(position: tuple[float, float, float], look_at: tuple[float, float, float], fov_rad: float,
             image_h: int) -> float:
    """Pixels a metre takes on the floor where the camera looks (its look-at point's distance)."""
    distance = math.dist(position, look_at)
    return image_h / (2 * max(distance, 1e-6) * math.tan(fov_rad / 2))
