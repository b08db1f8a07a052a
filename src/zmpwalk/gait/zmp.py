"""ZMP reference and the support polygon.

The reference (built in :mod:`zmpwalk.gait.footsteps`) sits at ``foot origin + (zmp_offset_x, -+zmp_inward_y)`` (inward, towards the other foot)
of the support foot in single support, moves along a quintic smoothstep (continuous position,
velocity and acceleration) from one foot to the next in double support, and between the feet while
standing. Every point of a straight segment between two sole points lies in the convex hull of the
two soles, so the reference stays inside the support polygon; :func:`polygon_margin` measures it.
"""

from __future__ import annotations

import numpy as np

from zmpwalk.gait.footsteps import Support, Timeline
from zmpwalk.gait.hull import convex_hull, polygon_margin
from zmpwalk.gait.params import GaitParams

__all__ = ["convex_hull", "polygon_margin", "sole_corners", "support_polygon", "zmp_reference"]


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


def support_polygon(params: GaitParams, support: int, left_xy, right_xy) -> np.ndarray:
    """Support polygon ``(k, 2)`` [m] for a :class:`Support` code and the two foot origins."""
    soles = []
    if support in (Support.DOUBLE, Support.LEFT):
        soles.append(sole_corners(params, np.asarray(left_xy, float)))
    if support in (Support.DOUBLE, Support.RIGHT):
        soles.append(sole_corners(params, np.asarray(right_xy, float)))
    return convex_hull(np.concatenate(soles))
