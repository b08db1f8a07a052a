"""Toe-off and heel-strike: pitch boundary conditions, pivots on the ground, contact polygon."""

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait import FourierHeight, GaitParams, Support, plan_walk, polygon_margin
from zmpwalk.gait.footroll import roll_point
from zmpwalk.gait.zmp import contact_polygon, support_polygon

TOE, HEEL = 0.25, 0.15
ROLL = dict(toe_off_angle=TOE, heel_strike_angle=HEEL, double_support_ratio=0.3, sole_length=0.16,
            sole_center_x=0.03, sole_width=0.08, zmp_offset_x=0.015)


def _plan(L=0.14, T=0.8, **kw):
    gp = GaitParams(step_length=L, step_period=T, **{**ROLL, **kw})
    return gp, plan_walk(gp, FourierHeight.fixed(0.25, T), 10.0)


def test_pitch_boundary_conditions_at_every_lift_off_and_touch_down():
    gp, plan = _plan()
    steps = plan.footsteps[2:]
    for k, f in enumerate(steps):
        m = plan.foot_motion(f.side, np.array([f.t_lift, f.t_land]))
        first, closing = k == 0, k == len(steps) - 1
        # lift-off: on the toe, except the first step, which lifts from beside the other foot
        assert m.pitch[0] == pytest.approx(0.0 if first else TOE, abs=1e-12)
        # touch-down: on the heel, except the closing step, which lands beside the other foot
        assert m.pitch[1] == pytest.approx(0.0 if closing else -HEEL, abs=1e-12)
        np.testing.assert_allclose(m.pitch_rate, 0.0, atol=1e-9)
        np.testing.assert_allclose(m.pitch_acc, 0.0, atol=1e-6)
        np.testing.assert_allclose(m.vel, 0.0, atol=1e-9)
        np.testing.assert_allclose(m.acc, 0.0, atol=1e-6)


def test_flat_phases_have_zero_pitch_and_rate_and_rolls_are_smooth():
    gp, plan = _plan()
    t = np.arange(0.0, 10.0, 1e-3)
    for side in ("left", "right"):
        m = plan.foot_motion(side, t)
        flat = np.abs(m.pitch) < 1e-12
        assert flat.mean() > 0.3  # the foot stands flat most of the time
        np.testing.assert_allclose(m.pitch_rate[flat], 0.0, atol=1e-9)
        # pitch rate = derivative of the pitch (central differences, error ~ h^2 pitch''' ~ 1e-5)
        h = 1e-6
        fd = (plan.foot_pitch(side, t + h) - plan.foot_pitch(side, t - h)) / (2 * h)
        np.testing.assert_allclose(m.pitch_rate, fd, atol=1e-4)
        fdv = (plan.foot_pos(side, t + h) - plan.foot_pos(side, t - h)) / (2 * h)
        np.testing.assert_allclose(m.vel, fdv, atol=1e-4)
        # no step in the pitch anywhere (smoothstep peak rate 1.875 * angle / roll time)
        assert np.abs(np.diff(m.pitch)).max() < 1.875 * (TOE + HEEL) / (0.3 * 0.8 * 0.3) * 1e-3 * 1.01


def test_pivot_line_stays_on_the_ground_during_the_rolls():
    gp, plan = _plan()
    t = np.arange(0.0, 10.0, 2e-3)
    for side in ("left", "right"):
        m = plan.foot_motion(side, t)
        sup = plan.support(t)
        ground = (sup == Support.DOUBLE) & (np.abs(m.pitch) > 1e-6)
        assert ground.sum() > 20
        xp = np.where(m.pitch[ground] > 0, gp.x_toe, gp.x_heel)
        # the pivot point (foot frame (x_p, 0, 0)) in the world: origin + Ry(pitch) (x_p, 0, 0)
        z_pivot = m.pos[ground, 2] - xp * np.sin(m.pitch[ground])
        np.testing.assert_allclose(z_pivot, 0.0, atol=1e-12)
        # ... and still in x: it is the foothold's toe or heel line
        x_pivot = m.pos[ground, 0] + xp * np.cos(m.pitch[ground])
        j, _ = plan.timeline.feet[side].locate(t[ground])
        np.testing.assert_allclose(x_pivot, plan.timeline.feet[side].p0[j, 0] + xp, atol=1e-12)


def test_swing_sole_never_below_the_ground():
    gp, plan = _plan(L=0.18, T=0.6)
    t = np.arange(0.0, 10.0, 1e-3)
    for side in ("left", "right"):
        m = plan.foot_motion(side, t)
        for x_p in (gp.x_toe, gp.x_heel):
            z = m.pos[:, 2] - x_p * np.sin(m.pitch)  # toe and heel lines
            assert z.min() > -1e-12


def test_roll_offset_formula():
    # toe roll of 90 deg: the origin ends x_toe above the toe line and x_toe behind it
    np.testing.assert_allclose(roll_point(np.pi / 2, 0.11, -0.05), [0.11, 0.11], atol=1e-15)
    np.testing.assert_allclose(roll_point(-np.pi / 2, 0.11, -0.05), [-0.05, 0.05], atol=1e-15)
    np.testing.assert_allclose(roll_point(0.0, 0.11, -0.05), [0.0, 0.0])


@pytest.mark.parametrize("L,T", [(0.06, 0.4), (0.14, 0.6), (0.18, 0.8)])
def test_zmp_reference_inside_the_real_contact_polygon(L, T):
    gp, plan = _plan(L, T, zmp_travel_x=0.03)
    s = plan.samples()
    margins = np.array([
        polygon_margin(contact_polygon(gp, int(c), lp, rp, a, b), z)
        for c, lp, rp, a, b, z in zip(s.support, s.left_pos, s.right_pos, s.left_pitch,
                                      s.right_pitch, s.zmp, strict=True)
    ])
    # single support: 15 mm + 15 mm travel ahead of the ankle, the sole reaches from -50 to
    # +110 mm and +-40 mm sideways -> the margin is the lateral one, 40 mm; double support keeps
    # the reference on a flat sole while the other foot rolls
    assert margins.min() >= 0.03, margins.min()


def test_contact_polygon_follows_the_rolled_feet():
    gp = GaitParams(**ROLL)
    left, right = np.array([0.14, 0.05]), np.array([0.0, -0.05])
    flat = contact_polygon(gp, Support.DOUBLE, left, right)
    np.testing.assert_allclose(flat, support_polygon(gp, Support.DOUBLE, left, right))
    # rear (right) foot on its toe: its contact is the toe line at x = x_toe cos(pitch) ahead of
    # the origin; front (left) on its heel line
    th = 0.3
    rp = right + roll_point(th, gp.x_toe, gp.x_heel)[:1].tolist() + [0.0]
    lp = left + roll_point(-th, gp.x_toe, gp.x_heel)[:1].tolist() + [0.0]
    poly = contact_polygon(gp, Support.DOUBLE, lp[:2], rp[:2], -th, th)
    xs = np.sort(np.unique(np.round(poly[:, 0], 12)))
    np.testing.assert_allclose(xs, [left[0] + gp.x_heel, right[0] + gp.x_toe], atol=1e-12)
    # a point on the rear heel is inside the flat polygon, outside the rolled one
    heel = right + [gp.x_heel + 0.01, 0.0]
    assert polygon_margin(flat, heel) > 0 > polygon_margin(poly, heel)


def test_roll_fractions_validated():
    with pytest.raises(InvalidParameter, match="toe_off_fraction \\+ heel_strike_fraction"):
        GaitParams(toe_off_fraction=0.5, heel_strike_fraction=0.5, toe_off_angle=0.1, heel_strike_angle=0.1)
    with pytest.raises(InvalidParameter, match="toe_off_angle"):
        GaitParams(toe_off_angle=0.7)
    with pytest.raises(InvalidParameter, match="zmp_travel_x"):
        GaitParams(zmp_travel_x=0.15, sole_length=0.16, zmp_offset_x=0.01)


def test_flat_feet_unchanged_by_the_roll_code():
    gp = GaitParams(step_length=0.1, step_period=0.4)
    plan = plan_walk(gp, FourierHeight.fixed(0.26), 10.0)
    s = plan.samples()
    np.testing.assert_array_equal(s.left_pitch, 0.0)
    np.testing.assert_array_equal(s.right_pitch, 0.0)
