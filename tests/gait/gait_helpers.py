"""Shared helpers for the gait tests."""

import numpy as np


def implied_zmp(plan):
    """Eq. 2 at the interior samples with central finite differences of the planned CoM [m]."""
    s = plan.samples()
    dt, g = plan.params.dt, plan.params.g
    x = s.com_pos[:, :2]
    z = s.com_pos[:, 2]
    zdd = s.com_acc[:, 2]
    xdd = (x[:-2] - 2 * x[1:-1] + x[2:]) / dt**2
    p = x[1:-1] - (z[1:-1] / (g + zdd[1:-1]))[:, None] * xdd
    return np.linalg.norm(p - s.zmp[1:-1], axis=1)
