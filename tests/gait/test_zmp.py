"""ZMP reference: at the support foot, smooth transfers, inside the support polygon."""

import numpy as np
import pytest

from zmpwalk.gait import (
    FourierHeight,
    GaitParams,
    Support,
    plan_walk,
    polygon_margin,
    support_polygon,
)


@pytest.mark.parametrize("L,T", [(0.06, 0.4), (0.18, 0.4), (0.18, 0.8), (0.0, 0.6)])
def test_zmp_inside_support_polygon_at_every_sample(L, T):
    gp = GaitParams(step_length=L, step_period=T, zmp_offset_x=0.01)
    plan = plan_walk(gp, FourierHeight.fixed(0.26), 10.0)
    s = plan.samples()
    margins = np.array([
        polygon_margin(support_polygon(gp, c, lp[:2], rp[:2]), z)
        for c, lp, rp, z in zip(s.support, s.left_pos, s.right_pos, s.zmp, strict=True)
    ])
    # Single support: the ZMP sits 1 cm ahead of the sole centre -> margin = half width 0.045 m.
    # Double support: the straight path between two sole points stays >= 0.03 m from the hull.
    assert margins.min() > 0.03, margins.min()
    ss = s.support != Support.DOUBLE
    np.testing.assert_allclose(margins[ss], 0.045, atol=1e-12)


def test_zmp_at_support_foot_in_single_support():
    gp = GaitParams(step_length=0.1, step_period=0.4, zmp_offset_x=0.02)
    plan = plan_walk(gp, FourierHeight.fixed(0.26), 10.0)
    s = plan.samples()
    for code, foot in ((Support.LEFT, s.left_pos), (Support.RIGHT, s.right_pos)):
        m = s.support == code
        assert m.sum() > 100
        np.testing.assert_allclose(s.zmp[m], foot[m, :2] + [0.02, 0.0], atol=1e-12)
        np.testing.assert_array_equal(foot[m, 2], 0.0)  # the support foot is on the ground


def test_zmp_transfer_is_smooth_not_a_jump():
    gp = GaitParams(step_length=0.18, step_period=0.4)
    plan = plan_walk(gp, FourierHeight.fixed(0.26), 10.0)
    t = np.arange(0, 10, 1e-4)
    p = plan.zmp(t)
    # largest move between 0.1 ms samples: quintic slope 15/8 * |dp| / T_ds * dt
    dp = np.hypot(0.18, 0.10)
    bound = 15 / 8 * dp / (0.2 * 0.4) * 1e-4
    step = np.linalg.norm(np.diff(p, axis=0), axis=1)
    assert step.max() <= bound * 1.001
    assert step.max() > 0.9 * bound  # the bound is tight, so the check can fail


def test_start_and_stop_between_the_feet():
    gp = GaitParams(step_length=0.1, step_period=0.4)
    plan = plan_walk(gp, FourierHeight.fixed(0.26), 10.0)
    np.testing.assert_allclose(plan.zmp(0.0), [0.0, 0.0])
    last = plan.footsteps[-1].x
    np.testing.assert_allclose(plan.zmp(10.0), [last, 0.0], atol=1e-12)
    np.testing.assert_allclose(plan.foot_pos("left", 10.0), [last, 0.05, 0.0], atol=1e-12)
    np.testing.assert_allclose(plan.foot_pos("right", 10.0), [last, -0.05, 0.0], atol=1e-12)
