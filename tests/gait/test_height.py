"""Fourier height generator (DESIGN 3.3) and the feasibility check."""

import numpy as np
import pytest

from zmpwalk.errors import Infeasible, InvalidParameter
from zmpwalk.gait import FourierHeight, HeightSource, check_height

VEC = (0.26, 0.004, 0.005, -0.003, 0.002)


def test_formula_matches_design_3_3():
    h = FourierHeight.from_vector(VEC, 0.4)
    t = np.linspace(0, 2, 37)
    w = np.pi / 0.4
    C, b1, b2, a1, a2 = VEC
    expect = C + b1 * np.cos(w * t) + a1 * np.sin(w * t) + b2 * np.cos(2 * w * t) + a2 * np.sin(2 * w * t)
    np.testing.assert_allclose(h.pos(t), expect, rtol=0, atol=1e-15)


def test_vector_round_trip_order():
    h = FourierHeight.from_vector(VEC, 0.6)
    assert (h.C, h.b1, h.b2, h.a1, h.a2) == VEC
    np.testing.assert_array_equal(h.as_vector(), VEC)


def test_derivatives_match_finite_differences():
    # central differences with step 1e-5 s: truncation ~ h^2 z''' ~ 1e-10 * 1e3 (m/s^3) -> 1e-7
    h = FourierHeight.from_vector(VEC, 0.4)
    t = np.linspace(0, 1.6, 50)
    e = 1e-5
    np.testing.assert_allclose(h.vel(t), (h.pos(t + e) - h.pos(t - e)) / (2 * e), atol=1e-7)
    np.testing.assert_allclose(h.acc(t), (h.vel(t + e) - h.vel(t - e)) / (2 * e), atol=1e-5)


def test_period_is_a_stride_and_zero_amplitudes_are_fixed():
    h = FourierHeight.from_vector(VEC, 0.5)
    t = np.linspace(0, 1, 11)
    np.testing.assert_allclose(h.pos(t + 1.0), h.pos(t), atol=1e-14)  # 2 L = 1 s
    assert not np.allclose(h.pos(t + 0.5), h.pos(t), atol=1e-4)  # b1, a1 have period 2 L
    f = FourierHeight.fixed(0.3)
    np.testing.assert_array_equal(f.pos(t), 0.3)
    np.testing.assert_array_equal(f.acc(t), 0.0)


def test_predict_ignores_t_now_and_is_a_height_source():
    h = FourierHeight.from_vector(VEC, 0.4)
    assert isinstance(h, HeightSource)
    t = np.linspace(1, 2, 5)
    for a, b in zip(h.predict(0.0, t), h.predict(1.0, t), strict=True):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(h.predict(0.0, t)[2], h.acc(t))


def test_bad_parameters():
    with pytest.raises(Infeasible, match=r"^C = -0.1 m is infeasible; expected a CoM height C > 0$"):
        FourierHeight(-0.1, 0, 0, 0, 0, 0.4)
    with pytest.raises(InvalidParameter, match=r"^b1 = nan m is not finite$"):
        FourierHeight(0.26, float("nan"), 0, 0, 0, 0.4)
    with pytest.raises(InvalidParameter, match="expected 5"):
        FourierHeight.from_vector([0.26, 0.0], 0.4)


def test_check_height_names_value_and_time():
    t = np.array([0.0, 0.005, 0.01])
    with pytest.raises(Infeasible, match=r"^CoM height z = -0.01 m at t = 0.005 s is infeasible"):
        check_height(np.array([0.2, -0.01, 0.2]), np.zeros(3), t, 9.81)
    with pytest.raises(Infeasible, match=r"g \+ zdd = -0.19 m/s\^2 at t = 0.01 s is infeasible"):
        check_height(np.full(3, 0.2), np.array([0.0, 0.0, -10.0]), t, 9.81)
    check_height(np.full(3, 0.2), np.full(3, -9.8), t, 9.81)  # just feasible
