"""Servo inputs: first-order hold, velocity feed-forward, rate limiting (exact arithmetic)."""

import numpy as np
import pytest

from zmpwalk.sim.servo import rate_limit, servo_input


def test_first_order_hold_and_feedforward_on_a_ramp():
    # q*(t) = 0.1 + 2 t sampled at 5 ms, 5 substeps: u = q*(t_phys) + (kv/kp) * 2 exactly.
    dt, K = 0.005, 5
    t = np.arange(20) * dt
    q = (0.1 + 2.0 * t)[:, None]
    s = servo_input(q, dt, K, kp=np.array([600.0]), kv=np.array([6.0]), speed_limit=np.array([10.0]))
    tp = np.arange(20 * K) * (dt / K)
    expected = 0.1 + 2.0 * tp + 0.01 * 2.0
    assert s.u[: 19 * K, 0] == pytest.approx(expected[: 19 * K], abs=1e-12)
    assert s.speed_clipped == 0


def test_rate_limit_clips_to_the_speed_limit():
    q = np.array([[0.0], [0.0], [1.0], [1.0], [1.0]])
    out, n = rate_limit(q, 0.005, np.array([40.0]))  # 0.2 rad per sample at most
    assert n == 1
    assert out[:, 0] == pytest.approx([0.0, 0.0, 0.2, 0.4, 0.6])
    assert np.abs(np.diff(out[:, 0])).max() <= 0.2 + 1e-12
    same, n0 = rate_limit(q, 0.005, np.array([1000.0]))
    assert n0 == 0 and same is q


def test_hermite_hold_is_exact_for_quadratic_targets():
    # Central differences are exact for a quadratic, so is the cubic Hermite segment between
    # interior samples: u = q*(t) + (kv/kp) qd*(t) to round-off.
    dt, K = 0.005, 4
    t = np.arange(30) * dt
    q = np.column_stack([0.2 + 3.0 * t**2, -1.0 * t**2 + 0.5 * t])
    kp, kv = np.array([600.0, 600.0]), np.array([6.0, 3.0])
    s = servo_input(q, dt, K, kp=kp, kv=kv, speed_limit=np.array([10.0, 10.0]))
    tp = np.arange(30 * K) * (dt / K)
    qs = np.column_stack([0.2 + 3.0 * tp**2, -1.0 * tp**2 + 0.5 * tp])
    qds = np.column_stack([6.0 * tp, -2.0 * tp + 0.5])
    inner = slice(K, 28 * K)  # segments 1..27: both end samples have central differences
    assert s.u[inner] == pytest.approx((qs + (kv / kp) * qds)[inner], abs=1e-12)


def test_servo_input_has_no_sawtooth_at_the_samples():
    # A first-order hold jumps by (kv/kp) * qdd * dt at every sample; the Hermite hold is C1:
    # the input's step-to-step change at a sample is the same as inside a segment (to O(h^2)).
    dt, K = 0.005, 5
    t = np.arange(200) * dt
    q = (0.4 * np.sin(2 * np.pi * 1.5 * t))[:, None]  # qdd up to 35 rad/s^2
    s = servo_input(q, dt, K, kp=np.array([600.0]), kv=np.array([6.0]), speed_limit=np.array([10.0]))
    du = np.diff(s.u[: 199 * K, 0])
    at_samples = np.abs(du[K - 1::K])
    inside = np.abs(du).max()
    assert at_samples.max() <= inside * (1 + 1e-9)
    step = np.abs(np.diff(np.diff(s.u[: 199 * K, 0])))  # second difference: smooth everywhere
    assert step.max() < 2e-4  # an FOH gives (kv/kp) qdd dt ~ 1.8e-3 at the samples
