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
