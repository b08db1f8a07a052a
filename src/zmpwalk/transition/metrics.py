"""What a speed change does to the commanded vertical CoM: acceleration peak and continuity.

All three methods are measured the same way, on the height the planner actually executed
(``WalkPlan.samples().com_pos[:, 2]``, 5 ms samples), around the change = from ``t_command - 1 s``
to ``t_boundary + 1 s`` (``t_boundary``: the first step of the new speed, at or after the command):

* ``peak_zdd`` [m/s^2]: max of the central second difference ``|z[i+1] - 2 z[i] + z[i-1]| / dt^2``.
  A jump ``dz`` of the height reads as ``dz / dt^2`` (8 mm: 320 m/s^2): that is what the position
  servos are asked to do. The planner's analytic ``zdd`` (``com_acc[:, 2]``) does not see a jump,
  so it is reported separately as ``peak_zdd_analytic``.
* ``max_dz_step`` [m] and ``max_dzd_step`` [m/s]: the largest change of ``z`` and of the executed
  ``zd`` (``com_vel[:, 2]``) from one 5 ms sample to the next.
"""

from __future__ import annotations

import numpy as np

from zmpwalk.gait import WalkPlan

#: Half-width of the measuring window around the change [s].
WINDOW = 1.0


def change_window(t: np.ndarray, t_command: float, t_boundary: float) -> np.ndarray:
    """Mask of the samples ``t`` [s] within :data:`WINDOW` of the change."""
    lo, hi = min(t_command, t_boundary) - WINDOW, max(t_command, t_boundary) + WINDOW
    return (t >= lo - 1e-9) & (t <= hi + 1e-9)


def second_difference(z: np.ndarray, dt: float) -> np.ndarray:
    """``(z[i+1] - 2 z[i] + z[i-1]) / dt^2`` with 0 at both ends, shape of ``z``."""
    out = np.zeros_like(z, dtype=float)
    out[1:-1] = (z[2:] - 2.0 * z[1:-1] + z[:-2]) / (dt * dt)
    return out


def switch_metrics(plan: WalkPlan, t_command: float, t_boundary: float) -> dict[str, float]:
    """``peak_zdd``, ``peak_zdd_analytic``, ``max_dz_step``, ``max_dzd_step`` (module docstring)."""
    s = plan.samples()
    dt = plan.params.dt
    z, zd = s.com_pos[:, 2], s.com_vel[:, 2]
    w = change_window(s.t, t_command, t_boundary)
    pair = w[1:] & w[:-1]
    return {
        "peak_zdd": float(np.max(np.abs(second_difference(z, dt)[w]))),
        "peak_zdd_analytic": float(np.max(np.abs(s.com_acc[w, 2]))),
        "max_dz_step": float(np.max(np.abs(np.diff(z))[pair])),
        "max_dzd_step": float(np.max(np.abs(np.diff(zd))[pair])),
    }
