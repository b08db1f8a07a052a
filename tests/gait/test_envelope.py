"""FadedHeight: analytic derivatives match finite differences; rest at both ends."""

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait import FourierHeight
from zmpwalk.gait.envelope import FadedHeight


def _h():
    base = FourierHeight(0.25, 0.004, -0.006, 0.003, 0.005, period=0.4, t0=1.3)
    return FadedHeight(base, 0.8, 1.3, 8.5, 9.0)


def test_derivatives_match_central_differences():
    # Central differences with h = 1e-5 s have O(h^2) truncation ~1e-10 relative and roundoff
    # ~1e-16 / h^2 = 1e-6 m/s^2 on zdd; 1e-5 absolute bounds both for mm-scale signals.
    h = _h()
    t = np.linspace(0.0, 10.0, 2001)
    e = 1e-5
    z, zd, zdd = h.predict(0.0, t)
    zp, zm = h.pos(t + e), h.pos(t - e)
    assert np.max(np.abs((zp - zm) / (2 * e) - zd)) < 1e-6
    assert np.max(np.abs((zp - 2 * z + zm) / e**2 - zdd)) < 1e-4


def test_still_before_and_after_full_inside():
    h = _h()
    z, zd, zdd = h.predict(0.0, np.array([0.0, 0.8, 9.0, 9.5]))
    assert z == pytest.approx([0.25] * 4, abs=1e-15)
    assert zd == pytest.approx([0.0] * 4, abs=1e-15)
    assert zdd == pytest.approx([0.0] * 4, abs=1e-15)
    t = np.linspace(1.3, 8.5, 500)
    assert h.pos(t) == pytest.approx(h.base.pos(t), abs=1e-15)


def test_bad_times_message():
    with pytest.raises(InvalidParameter, match=r"^fade times \(1.0, 0.5, inf, inf\) s are not increasing"):
        FadedHeight(FourierHeight.fixed(0.25), 1.0, 0.5)
