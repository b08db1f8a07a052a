"""Kagami tridiagonal solve: exactness, closed-form LIP, O(dt^2) convergence."""

import numpy as np
from scipy.linalg import solve_banded

from zmpwalk.gait import solve_com
from zmpwalk.gait.pendulum import pendulum_gain

G = 9.81


def lip(t, T, x0, x1, p, z):
    """Closed-form linear inverted pendulum with x(0) = x0, x(T) = x1 and a constant ZMP p."""
    w = np.sqrt(G / z)
    return p + ((x0 - p) * np.sinh(w * (T - t)) + (x1 - p) * np.sinh(w * t)) / np.sinh(w * T)


def test_implied_zmp_equals_reference_for_varying_height():
    rng = np.random.default_rng(0)
    n, dt = 800, 0.005
    t = np.arange(n) * dt
    z = 0.26 + 0.01 * np.cos(2 * np.pi * t / 0.4)
    zdd = -0.01 * (2 * np.pi / 0.4) ** 2 * np.cos(2 * np.pi * t / 0.4)
    p = np.cumsum(rng.normal(0, 0.002, (n, 2)), axis=0)
    sol = solve_com(p, z, zdd, dt, p[0], p[-1])
    assert sol.info == 0
    # round-off only: |x| ~ 0.1 m, k ~ 1e3 -> ~1e-16 * 1e3 * 0.1 relative to the ZMP
    np.testing.assert_allclose(sol.implied_zmp(z, zdd, dt, G), p[1:-1], atol=1e-11)
    np.testing.assert_array_equal(sol.x[[0, -1]], p[[0, -1]])
    # same answer as a generic banded solver
    k = pendulum_gain(z, zdd, dt, G)[1:-1]
    ab = np.zeros((3, n - 2))
    ab[0, 1:] = -k[:-1]
    ab[1] = 1 + 2 * k
    ab[2, :-1] = -k[1:]
    rhs = p[1:-1].copy()
    rhs[0] += k[0] * p[0]
    rhs[-1] += k[-1] * p[-1]
    np.testing.assert_allclose(sol.x[1:-1], solve_banded((1, 1), ab, rhs), atol=1e-12)


def _lip_error(dt, T=0.4, z=0.26, x0=-0.02, x1=0.035, p=0.0):
    n = int(round(T / dt)) + 1
    t = np.arange(n) * dt
    sol = solve_com(np.full((n, 1), p), np.full(n, z), np.zeros(n), dt, [x0], [x1])
    return np.abs(sol.x[:, 0] - lip(t, T, x0, x1, p, z)).max()


def test_constant_height_reproduces_closed_form_lip():
    # The discrete solution with the same boundary values is exactly a LIP whose rate is
    # w_d = w (1 - (w dt)^2 / 24 + O(dt^4)), so the error is first order in dw = w (w dt)^2 / 24:
    # err ~ |dw * dx/dw|. The test demands the measured error within 20 % of that prediction
    # (the absolute size is 0.3 um for dt = 5 ms).
    z, T, dt, x0, x1 = 0.26, 0.4, 0.005, -0.02, 0.035
    w = np.sqrt(G / z)
    t = np.arange(int(round(T / dt)) + 1) * dt
    dw = w * (w * dt) ** 2 / 24
    zs = G / (w + 1e-6) ** 2  # height giving rate w + 1e-6
    dxdw = (lip(t, T, x0, x1, 0.0, zs) - lip(t, T, x0, x1, 0.0, z)) / 1e-6
    predicted = np.abs(dw * dxdw).max()
    err = _lip_error(dt)
    assert err < 1e-6
    assert abs(err / predicted - 1) < 0.2, (err, predicted)


def test_discretisation_error_is_second_order():
    e1, e2 = _lip_error(0.005), _lip_error(0.0025)
    assert 3.6 < e1 / e2 < 4.4, e1 / e2
