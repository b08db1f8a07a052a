"""Foot roll: toe-off before lift-off and heel-strike at touch-down (DESIGN 3.7; pure NumPy).

Pitch convention: the foot pitch ``theta`` is the rotation of the foot frame about the world y axis
(``R = Rz(yaw) Ry(theta)``); ``theta > 0`` tips the toe down (heel up), ``theta < 0`` lifts the toe.

* **Toe-off**: over the last ``toe_off_fraction`` of the double support before a swing, the rear
  foot pitches ``0 -> toe_off_angle`` about its toe line (the sole's front edge, ``x_toe`` ahead
  of the foot-frame origin), which stays on the ground.
* **Swing**: the foot-frame origin moves from the toe-off pose to the heel-strike pose along the
  swing profile plus the clearance bump; the pitch goes ``toe_off_angle -> -heel_strike_angle``
  along the same profile.
* **Heel-strike**: the swing lands on the heel line (the sole's rear edge, ``x_heel`` < 0 behind
  the origin) with the toe up, then rolls flat, ``-heel_strike_angle -> 0``, over the first
  ``heel_strike_fraction`` of the double support.

With the pivot at ``x_p`` (foot frame, on the sole plane) fixed on the ground at the foothold
``p``, the foot-frame origin is ``p + (x_p (1 - cos theta), 0, x_p sin theta)`` (world x forward;
the walk is straight, foot yaw 0). Every roll follows the quintic smoothstep, so the pitch rate and
acceleration are zero at the flat phases, at lift-off and at touch-down; the foot-frame origin's
velocity and acceleration, functions of the pitch and its rates, vanish there too.

Where the roll applies (set per swing when the timeline is built): toe-off only when the foot
lifts from behind the other foot (not from standing side by side), heel-strike only when it lands
ahead of the other foot (not on the closing step that brings the feet together).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: A foothold this far [m] behind (ahead of) the other foot counts as a rear (front) foot.
REAR_FRONT_TOLERANCE = 1e-6
#: Pitch magnitude [rad] below which a foot counts as flat on the ground (contact polygon).
FLAT_PITCH = 1e-9


@dataclass(frozen=True)
class FootRolls:
    """Per-segment roll of one foot, aligned with its :class:`~zmpwalk.gait.segments.Segments`.

    For a swing segment ``j``: ``lift[j]`` = pitch at lift-off [rad] (the toe-off angle, >= 0),
    ``land[j]`` = pitch at touch-down [rad] (minus the heel-strike angle, <= 0). For a stance
    segment: ``lift[j]`` = pitch reached at its end (toe-off) over the last ``lift_time[j]`` [s],
    ``land[j]`` = pitch at its start (heel-strike), rolled flat over the first ``land_time[j]`` [s].
    """

    lift: np.ndarray
    land: np.ndarray
    lift_time: np.ndarray
    land_time: np.ndarray

    @classmethod
    def flat(cls, m: int) -> FootRolls:
        """No roll on any of ``m`` segments."""
        z = np.zeros(m)
        return cls(z, z.copy(), z.copy(), z.copy())


def pivot_x(theta: np.ndarray, x_toe: float, x_heel: float) -> np.ndarray:
    """Pivot line in the foot frame [m]: the toe line for ``theta > 0``, the heel line otherwise."""
    return np.where(np.asarray(theta) > 0.0, x_toe, x_heel)


def roll_offset(theta, theta_d, theta_dd, x_p):
    """Foot-frame origin minus the flat foothold, and its rates, for a roll about ``x_p``.

    Returns ``(off, off_d, off_dd)``, each ``S + (2,)`` as (x, z) [m], [m/s], [m/s^2].
    """
    c, s = np.cos(theta), np.sin(theta)
    off = np.stack([x_p * (1.0 - c), x_p * s], axis=-1)
    d = np.stack([x_p * s, x_p * c], axis=-1)  # d off / d theta
    dd = np.stack([x_p * c, -x_p * s], axis=-1)
    td, tdd = np.asarray(theta_d)[..., None], np.asarray(theta_dd)[..., None]
    return off, d * td, dd * td * td + d * tdd


def roll_point(theta: float, x_toe: float, x_heel: float) -> np.ndarray:
    """(x, z) offset [m] of the foot-frame origin from its flat foothold at a pitch ``theta``."""
    th = np.asarray(theta, float)
    return roll_offset(th, 0.0, 0.0, pivot_x(th, x_toe, x_heel))[0]


def contact_points(pos: np.ndarray, pitch: float, x_toe: float, x_heel: float,
                   half_width: float) -> np.ndarray:
    """Ground contact of one foot in the ground plane ``(k, 2)`` [m].

    A flat foot touches with its sole rectangle (front ``x_toe``, back ``x_heel``, half width
    ``half_width`` around the origin's y); a foot pitched toe-down touches with its toe line, one
    pitched toe-up with its heel line, at ``origin_x + x_p cos(pitch)``. ``x_centre`` is unused
    (kept for symmetry with the planner's sole outline).
    """
    x, y = float(pos[0]), float(pos[1])
    if abs(pitch) <= FLAT_PITCH:
        return np.array([[x + x_heel, y - half_width], [x + x_toe, y - half_width],
                         [x + x_toe, y + half_width], [x + x_heel, y + half_width]])
    xp = x_toe if pitch > 0 else x_heel
    xl = x + xp * np.cos(pitch)
    return np.array([[xl, y - half_width], [xl, y + half_width]])
