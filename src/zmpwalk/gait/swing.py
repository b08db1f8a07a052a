"""Swing-foot trajectories: smooth lift-off and touch-down.

During a swing of duration ``T_ss`` with phase ``s = (t - t_lift) / T_ss``:

* horizontal: ``p(s) = p_from + (p_to - p_from) f(s)``, ``f(s) = 10 s^3 - 15 s^4 + 6 s^5``;
* vertical: ``z(s) = h * 64 s^3 (1 - s)^3``, apex ``h = swing_height`` at mid-swing.

Both have zero velocity and zero acceleration at lift-off (``s = 0``) and touch-down (``s = 1``),
so the foot leaves and meets the ground without an impact in the plan. Outside swings the foot
stands still on the ground (``z = 0``). Positions are those of the foot-frame origin [m].
"""

from __future__ import annotations

import numpy as np

from zmpwalk.gait.segments import Segments, bump6


def foot_trajectory(
    feet: Segments, swing_height: float, t: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Foot position, velocity and acceleration at times ``t``.

    Args:
        feet: one foot's horizontal segments (``code`` 1 on swings), from the timeline.
        swing_height: apex height of the sole above the ground [m].
        t: query times, any shape ``S`` [s].

    Returns:
        ``(pos, vel, acc)``, each ``S + (3,)`` in [m], [m/s], [m/s^2].
    """
    t = np.asarray(t, float)
    xy, vxy, axy = feet.evaluate(t)
    j, s = feet.locate(t)
    swinging = feet.code[j] == 1
    b, db, ddb = bump6(s)
    dur = np.where(swinging, feet.t1[j] - feet.t0[j], 1.0)
    h = np.where(swinging, swing_height, 0.0)
    z = h * b
    vz = h * db / dur
    az = h * ddb / (dur * dur)
    pos = np.concatenate([xy, z[..., None]], axis=-1)
    vel = np.concatenate([vxy, vz[..., None]], axis=-1)
    acc = np.concatenate([axy, az[..., None]], axis=-1)
    return pos, vel, acc
