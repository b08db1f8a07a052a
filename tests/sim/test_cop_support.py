"""CoP inside the planned single-support polygon (sim.cop_support), on a planned walk."""

from __future__ import annotations

import numpy as np

from zmpwalk.gait import FourierHeight, Support, plan_walk
from zmpwalk.robot import get_robot
from zmpwalk.sim.cop_support import single_support_inside, single_support_margins
from zmpwalk.walking import robot_gait


def _plan():
    return plan_walk(robot_gait(get_robot("nao-v5"), 0.10, 0.6), FourierHeight.fixed(0.25, 0.6), 5.0)


def test_reference_is_inside_and_a_far_cop_is_outside():
    plan = _plan()
    s = plan.samples()
    ss = s.support != Support.DOUBLE
    assert 0 < ss.sum() < len(ss)
    m = single_support_margins(plan, s.zmp)
    assert len(m) == ss.sum() and np.all(m > 0.005)  # the reference sits >= 5 mm inside the sole
    assert single_support_inside(plan, s.zmp) == 1.0
    assert single_support_inside(plan, s.zmp + [0.0, 0.2]) == 0.0


def test_missing_cop_counts_outside_and_fallen_samples_are_left_out():
    plan = _plan()
    s = plan.samples()
    cop = s.zmp.copy()
    ss = np.flatnonzero(s.support != Support.DOUBLE)
    cop[ss[:10]] = np.nan
    assert single_support_inside(plan, cop) == 1.0 - 10 / len(ss)
    standing = np.ones(len(cop), bool)
    standing[:ss[10]] = False  # "fell" before: those samples do not count
    assert single_support_inside(plan, cop, standing) == 1.0
    assert np.isnan(single_support_inside(plan, cop[:ss[0]]))  # no single support at all


def test_vectorised_margins_equal_the_polygon_margins():
    from zmpwalk.gait import polygon_margin, support_polygon

    plan = _plan()
    s = plan.samples()
    rng = np.random.default_rng(0)
    cop = s.zmp + rng.normal(0.0, 0.05, s.zmp.shape)  # inside and outside, corners included
    ss = np.flatnonzero(s.support != Support.DOUBLE)
    loop = [polygon_margin(support_polygon(plan.params, int(s.support[i]), s.left_pos[i, :2],
                                           s.right_pos[i, :2]), cop[i]) for i in ss]
    assert np.allclose(single_support_margins(plan, cop), loop, atol=1e-12)
