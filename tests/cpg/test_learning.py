"""Teaching the 5-term Fourier height on the L in {0.4, 0.6, 0.8} s grid."""

import numpy as np
import pytest

from zmpwalk.cpg import FourierSignal, HopfParams, integrate, learn

P = HopfParams()


def _grid_signals(seed=6, per_period=2):
    """Seeded realistic heights: C in [0.23, 0.27] m, largest term 5-10 mm."""
    rng = np.random.default_rng(seed)
    out = []
    for L in (0.4, 0.6, 0.8):
        for _ in range(per_period):
            c = rng.uniform(-1.0, 1.0, 4)
            c *= rng.uniform(0.005, 0.01) / np.abs(c).max()
            out.append(FourierSignal.from_vector((rng.uniform(0.23, 0.27), *c), L))
    return out


@pytest.mark.parametrize("sig", _grid_signals(), ids=lambda s: f"L{s.period}")
def test_fourier_target_is_learned_and_each_oscillator_locks_to_a_harmonic(sig):
    res = learn(sig, max_duration=120.0)
    # 1 % of the amplitude, RMS over one stride, for two strides in a row (the bar).
    assert res.converged and res.final_error < 0.01 * res.amplitude
    assert res.duration < 60.0  # measured 10-32 s on this grid with the defaults
    assert np.all(np.isfinite(res.error_log)) and np.all(np.abs(res.state.radius - 1.0) < 0.05)
    # Keep teaching to a 0.1 % error: frequencies and phase differences settle.
    fine = learn(sig, res.state, tol_ratio=1e-3, max_duration=120.0)
    assert fine.converged
    st = fine.state
    harm = np.pi / sig.period * np.arange(1, 5)
    # Oscillators 0 and 1 carry the two terms and sit on pi/L and 2 pi/L (0.1 %); 2 and 3 have
    # no term to lock to: their weights stay below 1 % of the amplitude and their frequencies
    # only drift a little from 3 pi/L, 4 pi/L (they wait there for a faster gait).
    np.testing.assert_allclose(st.omega[:2], harm[:2], rtol=1e-3)
    assert np.all(np.abs(st.alpha[2:]) < 0.01 * fine.amplitude)
    np.testing.assert_allclose(st.omega[2:], harm[2:], rtol=0.2)
    later = integrate(st, sig, 4 * sig.period, P).state
    d1 = (st.omega[1] / st.omega[0]) * st.phase[0] - st.phase[1]
    assert abs(np.angle(np.exp(1j * (later.phi[1] - st.phi[1])))) < 1e-2  # phi_1 settled [rad]
    assert abs(np.angle(np.exp(1j * (d1 - st.phi[1])))) < 1e-2  # and equals the real offset (phi tracks D with a lag)


def test_learn_reports_non_convergence_without_raising():
    sig = _grid_signals()[0]
    res = learn(sig, max_duration=1.0)
    assert not res.converged and res.duration == pytest.approx(1.6)  # whole strides of 0.8 s
    assert res.error_log.shape == (2, 2)
