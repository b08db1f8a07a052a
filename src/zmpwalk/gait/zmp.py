"""ZMP reference and the support polygon.

The reference (built in :mod:`zmpwalk.gait.footsteps`) sits at ``foot origin + (zmp_offset_x, -+zmp_inward_y)`` (inward, towards the other foot)
of the support foot in single support, moves along a quintic smoothstep (continuous position,
velocity and acceleration) from one foot to the next in double support, and between the feet while
standing. Every point of a straight segment between two sole points lies in the convex hull of the
two soles, so the reference stays inside the support polygon; :func:`support_margin` measures it.
"""

from __future__ import annotations

import numpy as np

from zmpwalk.gait.footsteps import Support, Timeline
from zmpwalk.gait.params import GaitParams


def zmp_reference(timeline: Timeline, t: np.ndarray) -> np.ndarray:
    """ZMP reference ``p_world_zmp`` at times ``t`` (shape ``S``): ``S + (2,)`` [m]."""
    return timeline.zmp.evaluate(t)[0]


def sole_corners(params: GaitParams, foot_xy: np.ndarray) -> np.ndarray:
    """Corners ``(4, 2)`` [m] of the sole rectangle of a foot whose origin is at ``foot_xy``."""
    cx = foot_xy[0] + params.sole_center_x
    hx, hy = 0.5 * params.sole_length, 0.5 * params.sole_width
    return np.array(
        [[cx - hx, foot_xy[1] - hy], [cx + hx, foot_xy[1] - hy],
         [cx + hx, foot_xy[1] + hy], [cx - hx, foot_xy[1] + hy]]
    )


def convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull ``(k, 2)`` of 2-D points (Andrew's monotone chain)."""
    pts = np.unique(np.asarray(points, float), axis=0)
    if len(pts) < 3:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list = []
    for q in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], q) <= 0:
            lower.pop()
        lower.append(q)
    upper: list = []
    for q in pts[::-1]:
        while len(upper) >= 2 and cross(upper[-2], upper[-1], q) <= 0:
            upper.pop()
        upper.append(q)
    return np.array(lower[:-1] + upper[:-1])


def support_polygon(params: GaitParams, support: int, left_xy, right_xy) -> np.ndarray:
    """Support polygon ``(k, 2)`` [m] for a :class:`Support` code and the two foot origins."""
    soles = []
    if support in (Support.DOUBLE, Support.LEFT):
        soles.append(sole_corners(params, np.asarray(left_xy, float)))
    if support in (Support.DOUBLE, Support.RIGHT):
        soles.append(sole_corners(params, np.asarray(right_xy, float)))
    return convex_hull(np.concatenate(soles))


def polygon_margin(polygon: np.ndarray, point) -> float:
    """Signed distance [m] from ``point`` to the edges of a CCW convex polygon (> 0 inside)."""
    a = polygon
    b = np.roll(polygon, -1, axis=0)
    edge = b - a
    normal = np.stack([edge[:, 1], -edge[:, 0]], axis=1)  # outward for CCW
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    return float(np.min(np.einsum("ij,ij->i", a - np.asarray(point, float), normal)))
