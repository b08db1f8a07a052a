"""Horizontal CoM from the ZMP reference: Kagami's variable-height tridiagonal solve (DESIGN 3.2).

Discretising ``p = x - z xdd / (g + zdd)`` (paper Eq. 2) at ``dt`` with the central second
difference gives, for every interior sample ``i``,

    ``-k_i x_{i-1} + (1 + 2 k_i) x_i - k_i x_{i+1} = p_i``,   ``k_i = z_i / ((g + zdd_i) dt^2)``.

The two end samples are pinned (Dirichlet). The matrix is strictly diagonally dominant when
``g + zdd_i > 0``, so LAPACK ``dgtsv`` (Gaussian elimination with partial pivoting, O(n)) solves it
stably; both horizontal axes are solved in one call as two right-hand sides.
The discretisation error is O(dt^2): for constant height the discrete solution is the exact one of
a pendulum whose rate ``w_d`` obeys ``cosh(w_d dt) = 1 + (w dt)^2 / 2``, ``w = sqrt(g / z)``, i.e.
``w_d = w (1 - (w dt)^2 / 24 + O(dt^4))``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import lapack

from zmpwalk.errors import Infeasible


@dataclass(frozen=True)
class PendulumSolution:
    """Result of :func:`solve_com`.

    Attributes:
        x: CoM positions at the samples ``(n, m)`` [m], the pinned ends included.
        info: LAPACK status (0 = success).
    """

    x: np.ndarray
    info: int

    def implied_zmp(self, z: np.ndarray, zdd: np.ndarray, dt: float, g: float) -> np.ndarray:
        """ZMP of Eq. 2 at the interior samples ``(n - 2, m)`` [m], by central differences."""
        x = self.x
        xdd = (x[:-2] - 2.0 * x[1:-1] + x[2:]) / (dt * dt)
        return x[1:-1] - (z[1:-1] / (g + zdd[1:-1]))[:, None] * xdd


def pendulum_gain(z: np.ndarray, zdd: np.ndarray, dt: float, g: float) -> np.ndarray:
    """``k_i = z_i / ((g + zdd_i) dt^2)`` [-] (heights assumed feasible)."""
    return z / ((g + zdd) * (dt * dt))


def solve_com(
    p: np.ndarray,
    z: np.ndarray,
    zdd: np.ndarray,
    dt: float,
    x_first: np.ndarray,
    x_last: np.ndarray,
    g: float = 9.81,
) -> PendulumSolution:
    """CoM positions whose implied ZMP equals ``p`` at every interior sample.

    Args:
        p: ZMP reference at the samples ``(n, m)`` [m] (``n >= 3``; the end rows are not used).
        z: CoM height ``(n,)`` [m]; zdd: vertical CoM acceleration ``(n,)`` [m/s^2].
        dt: sample period [s].
        x_first, x_last: pinned CoM positions at the first and last sample ``(m,)`` [m].
        g: gravity [m/s^2].

    Raises:
        Infeasible: LAPACK reports a singular system (only possible for infeasible heights,
            which the planner rejects beforehand).
    """
    p = np.asarray(p, float)
    x_first = np.asarray(x_first, float)
    x_last = np.asarray(x_last, float)
    n = p.shape[0]
    k = pendulum_gain(z, zdd, dt, g)
    b = np.array(p[1:-1], order="F", dtype=float, copy=True)
    b[0] += k[1] * x_first
    b[-1] += k[-2] * x_last
    off = -k[1:-1]
    _, _, _, xi, info = lapack.dgtsv(
        off[1:], 1.0 + 2.0 * k[1:-1], off[:-1].copy(), b,
        overwrite_dl=1, overwrite_d=1, overwrite_du=1, overwrite_b=1,
    )
    if info != 0:
        raise Infeasible(f"tridiagonal CoM system is singular (LAPACK dgtsv info = {info})")
    x = np.empty((n, p.shape[1]))
    x[0] = x_first
    x[-1] = x_last
    x[1:-1] = xi
    return PendulumSolution(x=x, info=int(info))
