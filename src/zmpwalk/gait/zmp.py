"""ZMP reference and the support polygon.

The reference (built in :mod:`zmpwalk.gait.footsteps`) sits at ``foot origin + (zmp_offset_x, -+zmp_inward_y)`` (inward, towards the other foot)
of the support foot in single support, moves along a quintic smoothstep (continuous position,
velocity and acceleration) from one foot to the next in double support, and between the feet while
standing. Every point of a straight segment between two sole points lies in the convex hull of the
two soles, so the reference stays inside the support polygon; :func:`polygon_margin` measures it.
"""

from __future__ import annotations

import numpy as np

from zmpwalk.gait.footroll import contact_points
from zmpwalk.gait.footsteps import Support, Timeline
from zmpwalk.gait.hull import convex_hull, polygon_margin
from zmpwalk.gait.params import GaitParams

__all__ = ["contact_polygon", "convex_hull", "polygon_margin", "sole_corners", "support_polygon",
           "zmp_reference"]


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


def contact_polygon(params: GaitParams, support: int, left_pos, right_pos, left_pitch: float = 0.0,
                    right_pitch: float = 0.0) -> np.ndarray:
    """Support polygon ``(k, 2)`` [m] of the real contact, foot roll included.

    The feet on the ground (both in double support, the support foot in single support) touch
    with their sole rectangle when flat, with the toe line when pitched toe-down (toe-off) and with
    the heel line when pitched toe-up (heel-strike); see
    :func:`zmpwalk.gait.footroll.contact_points`. ``left_pos``/``right_pos`` are the foot-frame
    origins (x, y[, z]) [m], the pitches in [rad]. With flat feet this is :func:`support_polygon`.
    """
    half = 0.5 * params.sole_width
    pts = []
    if support in (Support.DOUBLE, Support.LEFT):
        pts.append(contact_points(np.asarray(left_pos, float), float(left_pitch), params.x_toe,
                                  params.x_heel, half))
    if support in (Support.DOUBLE, Support.RIGHT):
        pts.append(contact_points(np.asarray(right_pos, float), float(right_pitch), params.x_toe,
                                  params.x_heel, half))
    return convex_hull(np.concatenate(pts))

