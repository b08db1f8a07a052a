"""Swing-foot trajectories: smooth lift-off and touch-down, with optional foot roll.

During a swing of duration ``T_ss`` with phase ``s = (t - t_lift) / T_ss``:

* horizontal: ``p(s) = A + (B - A) f(s)``, ``f(s) = 10 s^3 - 15 s^4 + 6 s^5`` (peak speed 1.875
  times the mean), or with ``swing_ramp > 0`` the cruise profile (speed ramps up and down over
  that fraction of the swing, peak ``1 / (1 - ramp)`` times the mean; :func:`cruise_profile`);
* vertical: ``z(s) = A_z + (B_z - A_z) f(s) + h * 64 s^3 (1 - s)^3``, apex ``h = swing_height``
  above the straight line at mid-swing;
* pitch: ``theta(s) = theta_lift + (theta_land - theta_lift) f(s)``.

``A``/``B`` are the foot-frame origin at lift-off and touch-down: the footholds themselves for flat
feet, raised and shifted by the toe-off / heel-strike roll otherwise (:mod:`zmpwalk.gait.footroll`).
Everything has zero velocity and zero acceleration at lift-off (``s = 0``) and touch-down
(``s = 1``), so the foot leaves and meets the ground without an impact in the plan. Outside swings
the foot stands on its foothold, flat or rolling about its toe or heel line. Positions are those of
the foot-frame origin [m].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.gait.footroll import FootRolls, pivot_x, roll_offset
from zmpwalk.gait.segments import Segments, bump6, cruise_profile, smoothstep5


@dataclass(frozen=True)
class FootMotion:
    """One foot's planned motion at query times ``S``.

    Attributes:
        pos, vel, acc: foot-frame origin ``S + (3,)`` [m], [m/s], [m/s^2].
        pitch, pitch_rate, pitch_acc: foot pitch ``S`` [rad], [rad/s], [rad/s^2] (> 0 toe down).
    """

    pos: np.ndarray
    vel: np.ndarray
    acc: np.ndarray
    pitch: np.ndarray
    pitch_rate: np.ndarray
    pitch_acc: np.ndarray


def foot_motion(feet: Segments, swing_height: float, t: np.ndarray, rolls: FootRolls | None = None,
                x_toe: float = 0.0, x_heel: float = 0.0, ramp: float = 0.0) -> FootMotion:
    """Foot pose and its rates at times ``t``.

    Args:
        feet: one foot's horizontal segments (``code`` 1 on swings), from the timeline.
        swing_height: apex height of the clearance bump [m], or one per segment of ``feet``.
        t: query times, any shape ``S`` [s].
        rolls: the foot's roll table (None: flat feet).
        x_toe, x_heel: toe and heel lines ahead of the foot-frame origin [m] (``x_heel`` < 0).
        ramp: 0 for the quintic swing profile ``f``; else the ramp fraction of
            :func:`~zmpwalk.gait.segments.cruise_profile` (horizontal and pitch; lower peak speed);
            a scalar, or one per segment of ``feet`` (a walk whose steps set their own).
    """
    t = np.asarray(t, float)
    flat_feet = rolls is None or not (np.any(rolls.lift) or np.any(rolls.land))
    if flat_feet and not np.any(np.asarray(ramp, float) > 0.0):
        return _flat_motion(feet, swing_height, t)
    if rolls is None:
        rolls = FootRolls.flat(len(feet.t0))
    j, s = feet.locate(t)
    swinging = feet.code[j] == 1
    dur = np.where(np.isfinite(feet.t1[j] - feet.t0[j]), feet.t1[j] - feet.t0[j], 1.0)
    f, df, ddf = _profile(s, ramp, j)
    b, db, ddb = bump6(s)
    # pitch: along the swing profile in a swing; toe-off / heel-strike windows on the ground
    th_a, th_b = rolls.lift[j], rolls.land[j]
    th_sw = th_a + (th_b - th_a) * f
    thd_sw = (th_b - th_a) * df / dur
    thdd_sw = (th_b - th_a) * ddf / (dur * dur)
    th_g, thd_g, thdd_g = _ground_pitch(feet, rolls, j, t)
    pitch = np.where(swinging, th_sw, th_g)
    rate = np.where(swinging, thd_sw, thd_g)
    pacc = np.where(swinging, thdd_sw, thdd_g)
    # origin on the ground: the foothold plus the roll offset about the pivot in use
    off, off_d, off_dd = roll_offset(th_g, thd_g, thdd_g, pivot_x(th_g, x_toe, x_heel))
    zero = np.zeros_like(th_a)
    A = roll_offset(th_a, zero, zero, pivot_x(th_a, x_toe, x_heel))[0]
    B = roll_offset(th_b, zero, zero, pivot_x(th_b, x_toe, x_heel))[0]
    p0, p1 = feet.p0[j], feet.p1[j]
    ax, bx = p0[..., 0] + A[..., 0], p1[..., 0] + B[..., 0]
    h = np.where(swinging, _apex(swing_height, j), 0.0)
    sw_x = np.stack([ax + (bx - ax) * f, (bx - ax) * df / dur, (bx - ax) * ddf / dur**2], -1)
    sw_y = np.stack([p0[..., 1] + (p1[..., 1] - p0[..., 1]) * f, (p1[..., 1] - p0[..., 1]) * df / dur,
                     (p1[..., 1] - p0[..., 1]) * ddf / dur**2], -1)
    az, bz = A[..., 1], B[..., 1]
    sw_z = np.stack([az + (bz - az) * f + h * b, ((bz - az) * df + h * db) / dur,
                     ((bz - az) * ddf + h * ddb) / dur**2], -1)
    gr_x = np.stack([p0[..., 0] + off[..., 0], off_d[..., 0], off_dd[..., 0]], -1)
    gr_y = np.stack([p0[..., 1], zero, zero], -1)
    gr_z = np.stack([off[..., 1], off_d[..., 1], off_dd[..., 1]], -1)
    sw = swinging[..., None]
    x = np.where(sw, sw_x, gr_x)
    y = np.where(sw, sw_y, gr_y)
    z = np.where(sw, sw_z, gr_z)
    pos, vel, acc = (np.stack([x[..., k], y[..., k], z[..., k]], -1) for k in range(3))
    return FootMotion(pos, vel, acc, pitch, rate, pacc)


def _profile(s: np.ndarray, ramp, j: np.ndarray):
    """The swing's horizontal profile at phases ``s``: quintic where the ramp is 0, else cruise;
    ``ramp`` a scalar or one per segment (indexed by the segment indices ``j``)."""
    r = np.asarray(ramp, float)
    if r.ndim == 0:
        return cruise_profile(s, float(r)) if r > 0.0 else smoothstep5(s)
    r = r[j]
    on = r > 0.0
    if not np.any(on):
        return smoothstep5(s)
    cruise = cruise_profile(s, np.where(on, r, 0.5))
    if np.all(on):
        return cruise
    quintic = smoothstep5(s)
    return tuple(np.where(on, c, q) for c, q in zip(cruise, quintic, strict=True))


def _apex(swing_height, j: np.ndarray):
    """The swing apex [m] at segment indices ``j``: the scalar itself, or its per-segment entry."""
    h = np.asarray(swing_height, float)
    return h[j] if h.ndim else swing_height


def _flat_motion(feet: Segments, swing_height: float, t: np.ndarray) -> FootMotion:
    """Flat feet: the horizontal segments plus the clearance bump, pitch 0."""
    xy, vxy, axy = feet.evaluate(t)
    j, s = feet.locate(t)
    swinging = feet.code[j] == 1
    b, db, ddb = bump6(s)
    dur = np.where(swinging, feet.t1[j] - feet.t0[j], 1.0)
    h = np.where(swinging, _apex(swing_height, j), 0.0)
    pos = np.concatenate([xy, (h * b)[..., None]], axis=-1)
    vel = np.concatenate([vxy, (h * db / dur)[..., None]], axis=-1)
    acc = np.concatenate([axy, (h * ddb / (dur * dur))[..., None]], axis=-1)
    z = np.zeros(t.shape)
    return FootMotion(pos, vel, acc, z, z, z)


def _ground_pitch(feet: Segments, rolls: FootRolls, j: np.ndarray, t: np.ndarray):
    """Pitch and rates of a foot on the ground: heel roll after the segment start, toe roll before its end."""
    t0, t1 = feet.t0[j], feet.t1[j]
    out = []
    for angle, width, start in ((rolls.land[j], rolls.land_time[j], t0),
                                (rolls.lift[j], rolls.lift_time[j], t1 - rolls.lift_time[j])):
        w = np.where(width > 0, width, 1.0)
        u = np.where(width > 0, (t - start) / w, 0.0)
        g, dg, ddg = smoothstep5(u)
        out.append((angle, g, dg / w, ddg / (w * w)))
    (a_h, g_h, dg_h, ddg_h), (a_t, g_t, dg_t, ddg_t) = out
    # heel: -phi (1 - g) -> 0; toe: 0 -> theta g. The windows never overlap.
    pitch = a_h * (1.0 - g_h) + a_t * g_t
    rate = -a_h * dg_h + a_t * dg_t
    acc = -a_h * ddg_h + a_t * ddg_t
    return pitch, rate, acc


def foot_trajectory(
    feet: Segments, swing_height: float, t: np.ndarray, rolls: FootRolls | None = None,
    x_toe: float = 0.0, x_heel: float = 0.0,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Foot position, velocity and acceleration at times ``t`` (see :func:`foot_motion`).

    Returns:
        ``(pos, vel, acc)``, each ``S + (3,)`` in [m], [m/s], [m/s^2].
    """
    m = foot_motion(feet, swing_height, t, rolls, x_toe, x_heel)
    return m.pos, m.vel, m.acc
