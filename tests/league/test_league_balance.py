"""Attitude damping: tilt signs, the support share, the clip, and off means zero."""

import math

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.league.balance import BalanceGains, corrections, tilt, up_z


def quat(axis, angle):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    return np.r_[math.cos(angle / 2), math.sin(angle / 2) * a]


def yawed(q, yaw):  # world yaw applied after the tilt
    w1, x1, y1, z1 = quat([0, 0, 1], yaw)
    w2, x2, y2, z2 = q
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def test_tilt_signs_and_heading_independence():
    p, r = tilt(quat([0, 1, 0], 0.1))  # rotation about +y: nose down, forward lean
    assert p == pytest.approx(0.1) and r == pytest.approx(0.0, abs=1e-12)
    p, r = tilt(quat([1, 0, 0], 0.1))  # about +x: the top tips to -y, lean to the right
    assert r == pytest.approx(0.1) and p == pytest.approx(0.0, abs=1e-12)
    for yaw in (0.7, -2.0, math.pi):  # the tilt is read in the torso's heading frame
        assert tilt(yawed(quat([0, 1, 0], 0.1), yaw)) == pytest.approx((0.1, 0.0), abs=1e-9)
    assert up_z(quat([1, 0, 0], math.acos(0.6))) == pytest.approx(0.6)


def test_corrections_split_by_support_and_clip():
    g = BalanceGains(0.3, 0.02, limit=0.05)
    q = quat([0, 1, 0], 0.1)
    gyro = np.array([0.0, 0.5, 0.0])
    dp, dr = corrections(g, q, gyro, weight_left=1.0)
    assert dp[0] == pytest.approx(0.3 * 0.1 + 0.02 * 0.5) and dp[1] == 0.0  # swing leg: none
    assert np.allclose(dr, 0.0, atol=1e-12)
    dp, _ = corrections(g, q, gyro, weight_left=0.5)
    assert dp == pytest.approx([0.02, 0.02])
    dp, _ = corrections(g, quat([0, 1, 0], 1.0), gyro, weight_left=0.0)
    assert dp == pytest.approx([0.0, 0.05])  # clipped to the limit
    off = corrections(BalanceGains(0.0, 0.0), q, gyro, 1.0)
    assert not BalanceGains(0, 0).enabled and np.all(off[0] == 0) and np.all(off[1] == 0)


def test_bad_gain_names_value_and_range():
    with pytest.raises(InvalidParameter, match="k_att"):
        BalanceGains(k_att=9.0)
