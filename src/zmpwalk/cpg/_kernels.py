"""Numba kernels of the adaptive Hopf network: right-hand side, output derivatives, fixed-step RK4.

State vector layout, shape ``(5 N + 1,)``: ``[x_0..x_{N-1}, y_.., omega_.., alpha_.., phi_..,
alpha_bias]``. Parameters come by name in a :class:`~zmpwalk.cpg.params.KernelParams`
(:meth:`HopfParams.kernel_params`; numba compiles a NamedTuple of floats).

Equations (DESIGN 3.4, after Righetti & Ijspeert 2006), for i = 0..N-1::

    R_i      = sgn(x_i) arccos(-y_i / r_i) = atan2(x_i, -y_i)      (phase; safe at r_i = 0)
    D_i      = (omega_i / omega_0) R_0 - R_i                        (scaled phase difference to 0)
    Q        = alpha_bias + sum_i alpha_i x_i,   F = P - Q
    dx_i     = gamma (mu - r_i^2) x_i - omega_i y_i + eps F + tau sin(D_i - phi_i)  (i >= 1)
    dy_i     = gamma (mu - r_i^2) y_i + omega_i x_i
    domega_i = -g eps F y_i / r_i      if omega_i > min_omega or -eps F y_i / r_i > 0
             = 0                       otherwise (the frequency never falls below min_omega)
    dalpha_i = eta x_i F
    dphi_i   = sin(D_i - phi_i)        (phi_0 = 0 and no coupling term on i = 0)
    dalpha_bias = eta_bias F

with ``g = omega_gain`` (1, or 0 while the frequencies are held), ``r_i = sqrt(x_i^2 + y_i^2)``
(``y_i / r_i`` and the phase taken as 0 below :data:`R_FLOOR`). The divergence guards
(:func:`_check`) stop an integration when a state is non-finite, ``r_i^2 > r2_max``,
``|omega_i| > omega_max`` or ``|alpha_i|``, ``|alpha_bias| > weight_max``.

The offset ``alpha_bias`` exists because every Hopf output ``x_i`` has zero mean: without it the
constant term C of the Fourier height could never be learned. It follows the same error-driven
rule as the amplitudes with ``x = 1``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

R_FLOOR = 1e-12
"""Below this radius the phase and ``y / r`` are taken as 0 (no division by zero, no NaN)."""

OK, NON_FINITE, EXPLODED = 0, 1, 2


@njit(cache=True)
def _ratio(w_i, w_0):
    return w_i / w_0 if abs(w_0) > 1e-12 else 0.0


@njit(cache=True)
def rhs(s, p, prm, out, lg=1.0):
    """Write ``ds/dt`` into ``out`` for teaching value ``p`` [u] and constants ``prm``
    (:class:`~zmpwalk.cpg.params.KernelParams`); return ``F = p - Q`` [u]. ``lg`` [-] scales
    every learning rule and the coupling (``eps, eta, eta_bias, tau`` and the phase-difference
    rule ``dphi``: a programme's pause; 1.0: unchanged bit for bit)."""
    n = (s.shape[0] - 1) // 5
    gamma, mu = prm.gamma, prm.mu
    eps, eta, eta_b, tau = lg * prm.eps, lg * prm.eta, lg * prm.eta_bias, lg * prm.tau
    q = s[5 * n]
    for i in range(n):
        q += s[3 * n + i] * s[i]
    f = p - q
    r0_phase = math.atan2(s[0], -s[n])
    for i in range(n):
        x, y, w = s[i], s[n + i], s[2 * n + i]
        r2 = x * x + y * y
        r = math.sqrt(r2)
        y_over_r = y / r if r > R_FLOOR else 0.0
        cpl = 0.0
        dphi = 0.0
        if i > 0:
            d = _ratio(w, s[2 * n]) * r0_phase - math.atan2(x, -y)
            dphi = math.sin(d - s[4 * n + i])
            cpl = tau * dphi
        out[i] = gamma * (mu - r2) * x - w * y + eps * f + cpl
        out[n + i] = gamma * (mu - r2) * y + w * x
        dw = -eps * f * y_over_r
        # the min_omega clamp; omega_gain 1.0 leaves dw bit for bit
        out[2 * n + i] = dw * prm.omega_gain if (w > prm.min_omega or dw > 0.0) else 0.0
        out[3 * n + i] = eta * x * f
        out[4 * n + i] = lg * dphi
    out[5 * n] = eta_b * f
    return f


@njit(cache=True)
def add_program(s, sp, delta, out):
    """Add the programming drive to ``out = ds/dt`` (in place): ``sp`` [1/s] is the rate
    ``s'(t)`` of the programme's quintic, ``delta`` (4 N + 1,) ``[dtheta (N) [rad], domega (N)
    [rad/s], dalpha (N) [u], dphi (N) [rad], dalpha_bias [u]]`` the total moves. Oscillator i
    turns by ``sp dtheta_i`` on top of ``omega_i`` (``dx -= sp dtheta y``, ``dy += sp dtheta x``);
    omega, alpha, phi and alpha_bias move by ``sp`` times their delta. With ``sp = 0`` every
    term is an exact zero, so ``out`` is unchanged bit for bit."""
    n = (s.shape[0] - 1) // 5
    for i in range(n):
        turn = sp * delta[i]
        out[i] -= turn * s[n + i]
        out[n + i] += turn * s[i]
        out[2 * n + i] += sp * delta[n + i]
        out[3 * n + i] += sp * delta[2 * n + i]
        out[4 * n + i] += sp * delta[3 * n + i]
    out[5 * n] += sp * delta[4 * n]


@njit(cache=True)
def output_derivs(s, p, pd, prm, ds, sp, spp, delta, lg, dlg):
    """Return ``(Q, dQ/dt, d2Q/dt2)`` [u, u/s, u/s^2] analytically from the ODE.

    ``pd`` is ``dP/dt`` [u/s]; ``ds`` is scratch of the state's shape; ``sp``, ``spp``
    [1/s, 1/s^2] are the programme's ``s'``, ``s''``, ``delta`` its moves
    (:func:`add_program`; zeros: no programme) and ``lg``, ``dlg`` [-, 1/s] the learning gain
    of :func:`rhs` and its rate. Exact wherever the right-hand side is smooth (not at a jump of
    P, nor when R_0 wraps while omega_i/omega_0 is not an integer).
    """
    n = (s.shape[0] - 1) // 5
    gamma, mu = prm.gamma, prm.mu
    eps, eta, eta_b, tau = lg * prm.eps, lg * prm.eta, lg * prm.eta_bias, lg * prm.tau
    f = rhs(s, p, prm, ds, lg)
    add_program(s, sp, delta, ds)
    q = p - f
    qd = ds[5 * n]
    for i in range(n):
        qd += ds[3 * n + i] * s[i] + s[3 * n + i] * ds[i]
    fd = pd - qd
    x0, y0 = s[0], s[n]
    r20 = x0 * x0 + y0 * y0
    r0_phase = math.atan2(x0, -y0)
    r0_rate = (x0 * ds[n] - y0 * ds[0]) / r20 if r20 > R_FLOOR * R_FLOOR else 0.0
    w0, dw0 = s[2 * n], ds[2 * n]
    qdd = eta_b * fd + spp * delta[4 * n] + dlg * prm.eta_bias * f
    for i in range(n):
        x, y, w, a = s[i], s[n + i], s[2 * n + i], s[3 * n + i]
        dx, dy, dw, da = ds[i], ds[n + i], ds[2 * n + i], ds[3 * n + i]
        r2 = x * x + y * y
        r2d = 2.0 * (x * dx + y * dy)
        ddx = gamma * (mu - r2) * dx - gamma * r2d * x - dw * y - w * dy + eps * fd
        ddx += dlg * prm.eps * f
        if i > 0 and abs(w0) > 1e-12:
            ri_rate = (x * dy - y * dx) / r2 if r2 > R_FLOOR * R_FLOOR else 0.0
            ratio = w / w0
            ratio_d = (dw * w0 - w * dw0) / (w0 * w0)
            arg = ratio * r0_phase - math.atan2(x, -y) - s[4 * n + i]
            arg_d = ratio_d * r0_phase + ratio * r0_rate - ri_rate - ds[4 * n + i]
            ddx += tau * math.cos(arg) * arg_d + dlg * prm.tau * math.sin(arg)
        ddx -= spp * delta[i] * y + sp * delta[i] * dy
        dda = eta * (dx * f + x * fd) + spp * delta[2 * n + i] + dlg * prm.eta * x * f
        qdd += dda * x + 2.0 * da * dx + a * ddx
    return q, qd, qdd


@njit(cache=True)
def _check(s, prm):
    n = (s.shape[0] - 1) // 5
    for k in range(s.shape[0]):
        if not math.isfinite(s[k]):
            return NON_FINITE
    for i in range(n):
        if s[i] * s[i] + s[n + i] * s[n + i] > prm.r2_max:
            return EXPLODED
        if abs(s[2 * n + i]) > prm.omega_max or abs(s[3 * n + i]) > prm.weight_max:
            return EXPLODED
    if abs(s[5 * n]) > prm.weight_max:
        return EXPLODED
    return OK


@njit(cache=True)
def integrate(s0, h, p_half, pd_full, prm, z, zd, zdd, sp_half, spp_full, lg_half, dlg_full,
              delta):
    """RK4 over ``n = len(pd_full) - 1`` steps of ``h`` [s], in place on ``s0``.

    ``p_half`` (2 n + 1,) holds P at ``t0 + k h / 2``; ``pd_full`` (n + 1,) holds dP/dt at
    ``t0 + k h``; ``sp_half`` (2 n + 1,) and ``spp_full`` (n + 1,) the programme's ``s'`` and
    ``s''`` on the same grids, ``lg_half`` (2 n + 1,) and ``dlg_full`` (n + 1,) the learning
    gain and its rate (:func:`rhs`; ones and zeros: none) and ``delta`` the programme's moves
    (:func:`add_program`; all zeros: none).
    Writes Q, dQ/dt, d2Q/dt2 at the n + 1 full steps into ``z, zd, zdd``.
    Returns ``(status, k)``: status OK, or NON_FINITE / EXPLODED first seen after step ``k``.
    """
    m = s0.shape[0]
    n = pd_full.shape[0] - 1
    k1, k2, k3, k4 = np.empty(m), np.empty(m), np.empty(m), np.empty(m)
    tmp = np.empty(m)
    z[0], zd[0], zdd[0] = output_derivs(s0, p_half[0], pd_full[0], prm, tmp, sp_half[0],
                                        spp_full[0], delta, lg_half[0], dlg_full[0])
    for k in range(n):
        rhs(s0, p_half[2 * k], prm, k1, lg_half[2 * k])
        add_program(s0, sp_half[2 * k], delta, k1)
        for j in range(m):
            tmp[j] = s0[j] + 0.5 * h * k1[j]
        rhs(tmp, p_half[2 * k + 1], prm, k2, lg_half[2 * k + 1])
        add_program(tmp, sp_half[2 * k + 1], delta, k2)
        for j in range(m):
            tmp[j] = s0[j] + 0.5 * h * k2[j]
        rhs(tmp, p_half[2 * k + 1], prm, k3, lg_half[2 * k + 1])
        add_program(tmp, sp_half[2 * k + 1], delta, k3)
        for j in range(m):
            tmp[j] = s0[j] + h * k3[j]
        rhs(tmp, p_half[2 * k + 2], prm, k4, lg_half[2 * k + 2])
        add_program(tmp, sp_half[2 * k + 2], delta, k4)
        for j in range(m):
            s0[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        status = _check(s0, prm)
        if status != OK:
            return status, k + 1
        z[k + 1], zd[k + 1], zdd[k + 1] = output_derivs(
            s0, p_half[2 * k + 2], pd_full[k + 1], prm, tmp, sp_half[2 * k + 2],
            spp_full[k + 1], delta, lg_half[2 * k + 2], dlg_full[k + 1])
    return OK, n
