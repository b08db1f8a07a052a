"""HopfParams validation and the teaching signals (Fourier form, schedules, sampling)."""

import dataclasses

import numpy as np
import pytest

from zmpwalk.cpg import FourierSignal, HopfParams, TeachingSchedule, sample
from zmpwalk.errors import InvalidParameter


def test_params_validate_with_shared_messages():
    with pytest.raises(InvalidParameter, match=r"^gamma = -1 1/s is out of range; expected 0 < gamma$"):
        HopfParams(gamma=-1.0)
    with pytest.raises(InvalidParameter, match=r"^step = 0.1 s is out of range"):
        HopfParams(step=0.1)
    with pytest.raises(InvalidParameter, match=r"gamma \* mu \* step"):
        HopfParams(gamma=900.0, step=0.001)
    with pytest.raises(TypeError):
        dataclasses.replace(HopfParams(), nonsense=1.0)  # unknown fields are rejected


def test_fourier_order_and_analytic_derivatives():
    # (C, b1, b2, a1, a2) order of DESIGN 3.3: at t = 0 only C + b1 + b2 remain.
    s = FourierSignal.from_vector((0.25, 0.004, -0.003, 0.006, 0.002), 0.6)
    assert s.pos(0.0) == pytest.approx(0.25 + 0.004 - 0.003, abs=1e-15)
    t = np.linspace(0.0, 2.0, 101)
    h = 1e-5  # central differences: error ~h^2 * z''' ~ 1e-10 * 10, far below the tolerances
    np.testing.assert_allclose(s.vel(t), (s.pos(t + h) - s.pos(t - h)) / (2 * h), atol=1e-8)
    np.testing.assert_allclose(s.acc(t), (s.vel(t + h) - s.vel(t - h)) / (2 * h), atol=1e-6)
    np.testing.assert_allclose(s.harmonics, [np.pi / 0.6, 2 * np.pi / 0.6])
    with pytest.raises(InvalidParameter, match="expected 5"):
        FourierSignal.from_vector((1.0, 2.0), 0.6)


def test_schedule_switches_abruptly_and_sample_accepts_callables():
    a = FourierSignal(0.25, 0.0, 0.0, 0.01, 0.0, 0.8)
    b = FourierSignal(0.27, 0.0, 0.0, 0.0, 0.01, 0.4)
    sch = TeachingSchedule((0.0,), (a,)).then(4.0, b)
    t = np.array([-1.0, 3.999, 4.0, 5.0])
    np.testing.assert_allclose(sch.pos(t), [a.pos(-1.0), a.pos(3.999), b.pos(4.0), b.pos(5.0)])
    assert sch.then(2.0, a).times == (0.0, 2.0)  # a later command replaces the pending one
    p, pd = sample(lambda tt: 2.0 * tt, np.array([0.0, 1.0]))  # vectorised callable, FD rate
    np.testing.assert_allclose(pd, [2.0, 2.0], rtol=1e-8)
    p, _ = sample(lambda tt: float(tt) ** 2, np.array([0.5, 2.0]))  # scalar-only callable
    np.testing.assert_allclose(p, [0.25, 4.0])
    with pytest.raises(InvalidParameter, match="not finite"):
        sample(lambda tt: np.full_like(tt, np.nan), np.array([0.0]))


def test_blended_schedule_is_continuous_with_consistent_rate():
    a = FourierSignal(0.25, 0.0, 0.0, 0.01, 0.0, 0.8)
    b = FourierSignal(0.27, 0.0, 0.0, 0.0, 0.01, 0.4)
    sch = TeachingSchedule((0.0, 4.0), (a, b), blend_duration=0.2)
    t = np.linspace(3.9, 4.3, 4001)
    # |vel| <= 1.875 * 2 cm / 0.2 s + the signals' own ~0.16 m/s: < 5e-5 m per 0.1 ms sample,
    # where the abrupt schedule jumps by 2 cm at 4 s.
    assert np.abs(np.diff(sch.pos(t))).max() < 5e-5
    h = 1e-6
    np.testing.assert_allclose(sch.vel(t), (sch.pos(t + h) - sch.pos(t - h)) / (2 * h), atol=1e-5)
    assert sch.breakpoints == (4.0, 4.2)
