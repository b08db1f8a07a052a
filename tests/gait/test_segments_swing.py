"""Smooth profiles and swing-foot boundary conditions."""

import numpy as np

from zmpwalk.gait import FourierHeight, GaitParams, plan_walk
from zmpwalk.gait.segments import bump6, smoothstep5
from zmpwalk.gait.swing import foot_trajectory


def test_profiles_boundary_values_and_derivatives():
    s = np.array([0.0, 1.0])
    f, df, ddf = smoothstep5(s)
    np.testing.assert_array_equal(f, [0, 1])
    np.testing.assert_array_equal(df, 0)
    np.testing.assert_array_equal(ddf, 0)
    b, db, ddb = bump6(s)
    np.testing.assert_array_equal(b, 0)
    np.testing.assert_array_equal(db, 0)
    np.testing.assert_array_equal(ddb, 0)
    assert bump6(np.array(0.5))[0] == 1.0
    u = np.linspace(0.05, 0.95, 19)
    e = 1e-6  # central differences: error ~ e^2 * f''' ~ 1e-12 * 1e3
    for fn in (smoothstep5, bump6):
        v, dv, ddv = fn(u)
        np.testing.assert_allclose(dv, (fn(u + e)[0] - fn(u - e)[0]) / (2 * e), atol=1e-7)
        np.testing.assert_allclose(ddv, (fn(u + e)[1] - fn(u - e)[1]) / (2 * e), atol=1e-6)


def test_swing_zero_velocity_and_acceleration_at_lift_off_and_touch_down():
    gp = GaitParams(step_length=0.14, step_period=0.6, swing_height=0.03)
    plan = plan_walk(gp, FourierHeight.fixed(0.26), 10.0)
    tl = plan.timeline
    for f in plan.footsteps[2:]:
        seg = tl.feet[f.side]
        pos, vel, acc = foot_trajectory(seg, gp.swing_height, np.array([f.t_lift, f.t_land]))
        np.testing.assert_allclose(vel, 0, atol=1e-12)
        np.testing.assert_allclose(acc, 0, atol=1e-9)
        np.testing.assert_allclose(pos[1], [f.x, f.y, 0.0], atol=1e-12)
        mid = plan.foot_pos(f.side, 0.5 * (f.t_lift + f.t_land))
        assert abs(mid[2] - 0.03) < 1e-12  # apex = swing_height at mid-swing
        # the foot is on the ground and still outside its swing
        assert plan.foot_pos(f.side, f.t_land + 1e-3)[2] == 0.0


def test_foot_velocity_matches_finite_difference():
    gp = GaitParams(step_length=0.10, step_period=0.4)
    plan = plan_walk(gp, FourierHeight.fixed(0.26), 5.0)
    t = np.linspace(1.0, 4.0, 301)
    e = 1e-6
    fd = (plan.foot_pos("left", t + e) - plan.foot_pos("left", t - e)) / (2 * e)
    np.testing.assert_allclose(plan.foot_vel("left", t), fd, atol=1e-5)


def test_cruise_profile_boundaries_peak_speed_and_derivatives():
    from zmpwalk.gait.segments import cruise_profile

    for ramp in (0.1, 0.25, 0.5):
        p, v, a = cruise_profile(np.array([0.0, 1.0]), ramp)
        np.testing.assert_allclose(p, [0.0, 1.0], atol=1e-15)
        np.testing.assert_allclose(v, 0.0, atol=1e-15)
        np.testing.assert_allclose(a, 0.0, atol=1e-12)
        u = np.linspace(0.0, 1.0, 20001)
        p, v, a = cruise_profile(u, ramp)
        assert abs(v.max() - 1.0 / (1.0 - ramp)) < 1e-12  # the cruise speed, below 1.875
        assert np.all(np.diff(p) >= 0)
        e = 1e-6
        w = np.linspace(0.01, 0.99, 97)
        np.testing.assert_allclose(cruise_profile(w, ramp)[1],
                                   (cruise_profile(w + e, ramp)[0] - cruise_profile(w - e, ramp)[0]) / (2 * e),
                                   atol=1e-7)
        np.testing.assert_allclose(cruise_profile(w, ramp)[2],
                                   (cruise_profile(w + e, ramp)[1] - cruise_profile(w - e, ramp)[1]) / (2 * e),
                                   atol=1e-5)


def test_swing_with_the_cruise_profile_keeps_zero_end_rates():
    gp = GaitParams(step_length=0.14, step_period=0.5, swing_ramp=0.2)
    plan = plan_walk(gp, FourierHeight.fixed(0.26), 10.0)
    for f in plan.footsteps[2:]:
        m = plan.foot_motion(f.side, np.array([f.t_lift, f.t_land]))
        np.testing.assert_allclose(m.vel, 0, atol=1e-12)
        np.testing.assert_allclose(m.acc, 0, atol=1e-9)
        np.testing.assert_allclose(m.pos[1], [f.x, f.y, 0.0], atol=1e-12)
    # the peak forward foot speed is 1 / (1 - 0.2) = 1.25 x the mean (smoothstep: 1.875 x)
    f = plan.footsteps[5]
    t = np.linspace(f.t_lift, f.t_land, 4001)
    vx = plan.foot_vel(f.side, t)[:, 0]
    mean = (f.x - plan.foot_pos(f.side, f.t_lift)[0]) / (f.t_land - f.t_lift)
    assert abs(vx.max() / mean - 1.25) < 1e-6
