"""The CPG's height floor (:class:`zmpwalk.transition.sources.FloorGuard`).

Tolerances: the guard is a closed-form C2 smooth maximum, so its derivatives match central
differences of its own output to the differencing error (1e-6 relative at the step used) and it
equals the source exactly above the corner. The paper-change case uses the learned nao-v5 heights
of the 00:26 regeneration (written out so that a new table does not move the test): without the
floor (and without the programme of zmpwalk.cpg.programming) the CPG's plan leaves LAnklePitch's
range (measured -1.2434 rad < -1.18944, sample 1060; its z runs 7.4 mm below the lowest height of
either table series), with either the IK stays in range.
"""

import numpy as np
import pytest

from zmpwalk.errors import Unreachable
from zmpwalk.gait import FourierHeight
from zmpwalk.transition import FloorGuard, TransitionSpec, fourier_floor, plan_trial
from zmpwalk.transition.perturb import Perturbation


class _Sine:
    """z = 0.23 + 0.01 sin(2 pi t) [m] with exact derivatives."""

    def predict(self, t_now, t):
        w = 2 * np.pi
        return 0.23 + 0.01 * np.sin(w * t), 0.01 * w * np.cos(w * t), -0.01 * w**2 * np.sin(w * t)


def test_guard_is_a_c2_floor_and_identity_above_the_corner():
    g = FloorGuard(_Sine(), floor=0.225, width=0.003)
    t = np.linspace(0.0, 1.0, 20001)
    z, zd, zdd = g.predict(0.0, t)
    raw = _Sine().predict(0.0, t)[0]
    assert z.min() >= 0.225 - 1e-12
    above = raw >= 0.228
    np.testing.assert_array_equal(z[above], raw[above])
    h = t[1] - t[0]
    np.testing.assert_allclose(np.gradient(z, h)[1:-1], zd[1:-1], atol=2e-5)
    np.testing.assert_allclose(np.gradient(zd, h)[1:-1], zdd[1:-1], atol=2e-3)
    assert np.max(np.abs(np.diff(zdd))) < 0.05  # no jump of zdd (C2): ~0.01 per sample here


def test_fourier_floor_is_the_lowest_point_of_either_series():
    a = FourierHeight(0.26, 0.0, -0.007, 0.0, 0.0, period=0.8)
    b = FourierHeight(0.234, 0.0, -0.003, 0.0, 0.0, period=0.4, t0=0.1)
    assert fourier_floor(a, b) == pytest.approx(0.231, abs=1e-8)
    assert fourier_floor(a) == pytest.approx(0.253, abs=1e-8)


TABLE = {(0.1, 0.8): [0.265766, 0.000260, -0.007210, 0.000710, 0.000750],
         (0.14, 0.4): [0.234437, -0.000720, -0.000430, 0.002580, 0.002130]}


@pytest.mark.parametrize("floor", [False, True])
@pytest.mark.parametrize("program", [False, True])
def test_paper_change_stays_in_the_ankle_range_with_the_floor_or_the_programme(floor, program):
    # Without either, the CPG's plan leaves the ankle's range (above); the floor alone holds z
    # at the lowest table point; programmed (zmpwalk.cpg.programming) the CPG reaches the new
    # speed's height within the first new step and stays within 1 mm of the lowest point
    # without the floor (measured 0.9 mm below it).
    from zmpwalk.sim.episode import prepare_plan
    from zmpwalk.walking import WalkSpec

    spec = TransitionSpec("nao-v5", (0.10, 0.8), (0.14, 0.4), at=4.0, trials=1, table=TABLE,
                          cpg_floor=floor, cpg_program=program)
    tp = plan_trial(spec, "cpg", 0, Perturbation(switch_jitter=0.027))
    z = tp.plan.samples().com_pos[:, 2]
    low = fourier_floor(*tp.heights)
    assert low == pytest.approx(0.22997, abs=5e-5)
    wspec = WalkSpec("nao-v5", 0.14, 0.4, duration=10.0)
    if not floor and not program:
        assert z.min() < low - 0.004  # measured 7.4 mm below
        with pytest.raises(Unreachable, match="AnklePitch"):
            prepare_plan(wspec, tp.plan)
        return
    assert z.min() >= low - (1e-9 if floor else 1.5e-3)
    prepare_plan(wspec, tp.plan)  # raises if out of reach or range
