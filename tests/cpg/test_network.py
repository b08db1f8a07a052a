"""The oscillator equations: limit cycle, rotation sign, frequency learning, safety, RK4."""

import dataclasses

import numpy as np
import pytest

from zmpwalk.cpg import (
    CpgDiverged,
    CpgState,
    FourierSignal,
    HopfParams,
    _kernels,
    initial_state,
    initial_state_for,
    integrate,
    phase,
)

P = HopfParams()


def _free_state(r0, omega):
    s = initial_state(omega, P)
    v = np.array(s.vector)
    n = s.n
    v[:n] *= r0
    return CpgState(v, 0.0)


def test_free_oscillators_reach_sqrt_mu_and_advance_at_omega():
    # No input (P = 0, alpha = 0 so F = 0): r_i -> sqrt(mu) at rate 2 gamma mu, phase at omega.
    # Harmonic frequencies keep the coupling at rest; for arbitrary ones switch it off (with a
    # non-integer omega_i/omega_0 the wrapped R_0 makes sin(D_i - phi_i) jump once per cycle of
    # oscillator 0, which moves r_i by about 1 %).
    for omega, prm in (([4.0, 8.0, 12.0, 16.0], P), ([4.0, 7.5, 11.0, 15.0], dataclasses.replace(P, tau=0.0))):
        omega = np.array(omega)
        for r0 in (0.2, 2.5):
            tr = integrate(_free_state(r0, omega), lambda t: np.zeros_like(t), 5.0, prm)
            np.testing.assert_allclose(tr.state.radius, np.sqrt(P.mu), atol=1e-6)  # e^-80 left
    tr = integrate(_free_state(1.0, omega), lambda t: np.zeros_like(t), 5.0, prm)
    advance = np.unwrap(np.angle(np.exp(1j * (tr.state.phase - np.pi / 2))), period=2 * np.pi)
    expected = np.angle(np.exp(1j * omega * 5.0))
    np.testing.assert_allclose(np.angle(np.exp(1j * (advance - expected))), 0.0, atol=1e-6)


def test_rotation_sign_is_the_corrected_one():
    # dy = +omega x: at (1, 0) the state moves to +y; the printed -omega x gives a saddle.
    s = initial_state([5.0], P).vector.copy()
    out = np.empty_like(s)
    _kernels.rhs(s, 0.0, P.kernel_params(), out)
    assert out[1] == pytest.approx(5.0)
    jac_ours = np.array([[P.gamma * P.mu, -5.0], [5.0, P.gamma * P.mu]])
    jac_printed = np.array([[P.gamma * P.mu, -5.0], [-5.0, P.gamma * P.mu]])
    assert np.all(np.abs(np.linalg.eigvals(jac_ours).imag) == pytest.approx(5.0))
    assert np.all(np.linalg.eigvals(jac_printed).imag == 0.0)  # real eigenvalues: no rotation
    # Integrate the printed (typo) oscillator: it settles on a fixed point, never oscillates.
    x, y, h, w = 0.3, 0.1, 1e-3, 5.0
    for _ in range(20000):
        r2 = x * x + y * y
        x, y = x + h * (P.gamma * (P.mu - r2) * x - w * y), y + h * (P.gamma * (P.mu - r2) * y - w * x)
    x2, y2 = x, y
    for _ in range(2000):
        r2 = x * x + y * y
        x, y = x + h * (P.gamma * (P.mu - r2) * x - w * y), y + h * (P.gamma * (P.mu - r2) * y - w * x)
    assert abs(x - x2) + abs(y - y2) < 1e-9 and np.hypot(x, y) > 0.5  # parked off the origin


def test_single_sinusoid_frequency_converges_to_it():
    # One oscillator started 20 % low locks to a 6 rad/s, 5 mm sinusoid.
    target = 6.0
    sig = lambda t: 0.005 * np.sin(target * t)  # noqa: E731
    tr = integrate(initial_state([0.8 * target], P), sig, 40.0, P)
    assert tr.state.omega[0] == pytest.approx(target, rel=2e-3)
    assert abs(tr.state.alpha[0]) == pytest.approx(0.005, rel=0.02)


def test_arccos_without_sgn_folds_the_phase():
    th = np.linspace(-np.pi, np.pi, 721)[1:-1] + 1e-3
    x, y = np.cos(th), np.sin(th)
    r = phase(x, y)
    printed = np.sign(x) * np.arccos(-y / np.hypot(x, y))
    m = np.abs(x) > 1e-9
    np.testing.assert_allclose(r[m], printed[m], atol=1e-12)  # atan2 form == sgn(x) arccos
    assert np.all(np.diff(np.unwrap(r)) > 0)  # our phase advances monotonically
    folded = np.arccos(-y / np.hypot(x, y))
    assert folded.min() >= 0.0 and np.any(np.diff(folded) < 0)  # folded: goes back and forth


def test_zero_radius_is_safe_and_divergence_raises():
    s = initial_state([4.0, 8.0], P)
    v = np.array(s.vector)
    v[:4] = 0.0  # x = y = 0 for both oscillators
    out = np.empty_like(v)
    _kernels.rhs(v, 0.01, P.kernel_params(), out)
    assert np.all(np.isfinite(out))
    tr = integrate(CpgState(v), lambda t: 0.25 + 0.005 * np.sin(4 * t), 3.0, P)
    assert np.all(np.isfinite(tr.state.vector)) and np.all(tr.state.radius > 0.5)
    wild = dataclasses.replace(P, eps=1e6)
    with pytest.raises(CpgDiverged, match=r"exceeded the divergence guards at t = "):
        integrate(initial_state([4.0], wild), lambda t: 0.3 * np.sin(4 * t), 5.0, wild)


# With tau > 0 and a non-integer omega_i / omega_0 the right-hand side jumps whenever R_0 wraps
# (Righetti's scaled phase difference); smoothness checks therefore switch the coupling off.
SMOOTH = dataclasses.replace(P, tau=0.0)


def test_output_derivatives_match_finite_differences():
    sig = FourierSignal(0.25, 0.004, -0.003, 0.006, 0.002, 0.6)
    tr = integrate(initial_state_for(sig, 4, SMOOTH), sig, 3.0, SMOOTH)
    h = P.step  # central differences of 1 ms samples: O(h^2) ~ 1e-6 * |z'''| and |z''''|
    np.testing.assert_allclose(tr.zd[1:-1], (tr.z[2:] - tr.z[:-2]) / (2 * h), atol=2e-5)
    np.testing.assert_allclose(tr.zdd[1:-1], (tr.zd[2:] - tr.zd[:-2]) / (2 * h), atol=2e-3)


def test_rk4_converges_at_fourth_order_and_is_deterministic():
    sig = FourierSignal(0.25, 0.004, -0.003, 0.006, 0.002, 0.6)
    s0 = initial_state_for(sig, 4, P)
    smooth = np.r_[0:16, 20]  # x, y, omega, alpha, alpha_bias; phi only feels the wraps

    def final(prm, h):
        return integrate(s0, sig, 1.0, dataclasses.replace(prm, step=h)).state.vector[smooth]

    ref = final(SMOOTH, 1.25e-4)
    errs = [np.max(np.abs(final(SMOOTH, h) - ref)) for h in (4e-3, 2e-3, 1e-3)]
    ratios = np.array(errs[:-1]) / np.array(errs[1:])
    assert np.all(ratios > 12.0), ratios  # 2^4 = 16 for a fourth-order method
    # With the coupling on, the wraps cost the order but the 1 ms error stays tiny.
    assert np.max(np.abs(final(P, 1e-3) - final(P, 1.25e-4))) < 1e-4
    a = integrate(s0, sig, 2.0, P)
    b = integrate(s0, sig, 2.0, P)
    assert np.array_equal(a.state.vector, b.state.vector) and np.array_equal(a.zdd, b.zdd)


def test_uses_the_error_not_the_raw_target():
    # Where Q already equals P the learning rules are at rest (they are driven by F = P - Q)...
    s = initial_state([4.0], P).vector.copy()
    s[3], s[5] = 0.01, 0.25
    out = np.empty_like(s)
    q = s[5] + s[3] * s[0]
    f = _kernels.rhs(s, q, P.kernel_params(), out)
    assert f == 0.0 and out[2] == 0.0 and out[3] == 0.0 and out[5] == 0.0
    # ...whereas feeding the raw target as the error makes alpha grow without bound.
    sig = lambda t: 0.005 * np.sin(4.0 * t)  # noqa: E731
    prm, h = P.kernel_params(), 2e-3
    v = initial_state([4.0], P).vector.copy()
    k = [np.empty_like(v) for _ in range(4)]
    alphas = []
    for j in range(15000):  # 30 s, RK4 with p_eff = P + Q so that the kernel's F equals P
        t = j * h
        def f_raw(state, tt, out):
            return _kernels.rhs(state, float(sig(tt)) + state[5] + state[3] * state[0], prm, out)
        f_raw(v, t, k[0])
        f_raw(v + 0.5 * h * k[0], t + h / 2, k[1])
        f_raw(v + 0.5 * h * k[1], t + h / 2, k[2])
        f_raw(v + h * k[2], t + h, k[3])
        v = v + h / 6 * (k[0] + 2 * k[1] + 2 * k[2] + k[3])
        alphas.append(abs(v[3]))
    assert alphas[-1] > 10 * 0.005 and alphas[-1] > 1.5 * alphas[len(alphas) // 2]
    ours = integrate(initial_state([4.0], P), sig, 30.0, P).state
    assert abs(ours.alpha[0]) == pytest.approx(0.005, rel=0.05)
