"""Energy and fall measurements against hand-computed values."""

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.sim.measure import GRAVITY, centre_of_pressure, detect_fall, energy_terms, rms


def test_energy_terms_analytic():
    # Two joints, constant torques 1 and 2 N m for 1 s at 1 ms physics / 5 ms control:
    # 200 control steps -> sum_tau2 = 200 * (1 + 4) = 1000; Joule = (0.35*1 + 0.82*4) * 1 s.
    T = 1000
    tau = np.tile([1.0, 2.0], (T, 1))
    qd = np.tile([0.5, -1.0], (T, 1))
    e = energy_terms(tau, qd, np.array([0.35, 0.82]), 0.001, 0.005, mass=5.0, distance=2.0)
    assert e.sum_tau2 == pytest.approx(1000.0, rel=1e-12)
    assert e.joule_energy_J == pytest.approx(0.35 + 0.82 * 4, rel=1e-12)
    assert e.mech_work_J == pytest.approx(0.5 + 2.0, rel=1e-12)
    assert e.cot == pytest.approx(e.joule_energy_J / (5.0 * GRAVITY * 2.0), rel=1e-12)


def test_cot_without_progress_is_inf_not_nan():
    e = energy_terms(np.ones((5, 1)), np.ones((5, 1)), np.ones(1), 0.001, 0.005, 5.0, 0.0)
    assert e.cot == float("inf")


def test_energy_shape_mismatch_message():
    with pytest.raises(InvalidParameter, match=r"^shapes tau \(5, 2\), qd \(5, 1\), r_over_kt2 \(2,\) do not match"):
        energy_terms(np.ones((5, 2)), np.ones((5, 1)), np.ones(2), 0.001, 0.005, 5.0, 1.0)


def test_detect_fall_first_time():
    t = np.arange(10) * 0.1
    up = np.ones(10)
    up[6:] = 0.5
    assert detect_fall(t, up, np.full(10, 0.3)) == (True, pytest.approx(0.6))
    assert detect_fall(t, np.ones(10), np.full(10, 0.3)) == (False, pytest.approx(0.9))
    h = np.full(10, 0.3)
    h[3] = 0.1
    assert detect_fall(t, np.ones(10), h) == (True, pytest.approx(0.3))


def test_cop_weighted_mean_and_rms():
    p = np.array([[0.0, 0.0], [0.1, 0.0]])
    assert centre_of_pressure(p, np.array([10.0, 30.0])) == pytest.approx([0.075, 0.0])
    assert np.isnan(centre_of_pressure(p, np.array([0.2, 0.3]))).all()
    assert rms(np.array([[3.0, 4.0], [np.nan, 0.0], [3.0, 4.0]])) == pytest.approx(5.0)
