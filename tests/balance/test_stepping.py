"""Capture-point step adjustment (pure NumPy): DCM weights, landing prediction, reach, rate limit,
and the controller's stepping: silent on the plan, outwards for a push towards the swing side."""

import numpy as np
import pytest

from zmpwalk.balance import (
    BalanceController,
    BalanceGains,
    Sensors,
    balance_reference,
    foot_geometry,
)
from zmpwalk.balance import stepping as st
from zmpwalk.errors import InvalidParameter


def test_dcm_weights_are_the_dcm_of_the_shares(stepping_walk):
    _, w, ref = stepping_walk
    s = ref.step
    # the shares split the ZMP reference between the feet; so do their DCM weights (a convex
    # average of future shares, exact up to round-off)
    assert np.allclose(s.share.sum(axis=1), 1.0, atol=1e-12)
    assert np.allclose(s.A.sum(axis=1), 1.0, atol=1e-12)
    assert s.A.min() >= 0.0 and s.A.max() <= 1.0
    # the weights are omega int exp(-omega (s - t)) share(s) ds: check one sample by quadrature
    i = np.flatnonzero(ref.support == 1)[3]
    om, dt = ref.omega[i], 0.005
    k = np.arange(i, len(ref.omega))
    quad = np.sum(np.exp(-om * (k - i) * dt) * (1 - np.exp(-om * dt)) * s.share[k, 0])
    assert s.A[i, 0] == pytest.approx(quad, abs=0.03)  # omega varies slightly with the swing height


def test_swing_timing(stepping_walk):
    _, _, ref = stepping_walk
    s = ref.step
    ss = np.flatnonzero(ref.support == 1)  # left support: the right foot swings
    assert np.all(s.swing[ss] == 1) and np.all(s.swing[ref.support == 2] == 0)
    assert np.all(s.swing[ref.support == 0] == -1) and np.all(s.tau[ref.support == 0] == 0)
    gaps = np.flatnonzero(np.diff(ss) > 1)
    first = ss[: gaps[0] + 1] if len(gaps) else ss  # the first left single support
    assert s.tau[first[-1]] == pytest.approx(0.005) and np.all(np.diff(s.tau[first]) < 0)
    assert np.all(s.A_land[first] == s.A[first[-1] + 1, 1])  # the right foot's weight at landing


def test_step_reference_equals_its_per_sample_loops(stepping_walk):
    """The recursion in Python floats and the vectorised timing give the per-sample NumPy loops'
    numbers bit for bit."""
    _, _, ref = stepping_walk
    s, n, dt = ref.step, len(ref.support), 0.005
    support, swing = ref.support, s.swing
    A = np.empty((n, 2))
    A[-1] = s.share[-1]
    decay = np.exp(-ref.omega * dt)
    for i in range(n - 2, -1, -1):
        A[i] = decay[i] * A[i + 1] + (1.0 - decay[i]) * s.share[i]
    tau, A_land, end = np.zeros(n), np.ones(n), n
    for i in range(n - 1, -1, -1):
        if i < n - 1 and support[i] != support[i + 1]:
            end = i + 1
        if swing[i] >= 0:
            tau[i] = (end - i) * dt
            A_land[i] = A[min(end, n - 1), swing[i]]
    assert np.array_equal(s.A, A) and np.array_equal(s.tau, tau) and np.array_equal(s.A_land, A_land)


def test_landing_error_decays_inside_the_sole_and_diverges_beyond():
    e = np.array([[0.01, 0.05]])
    c = np.array([[0.03, 0.03]])
    out = st.landing_error(e, c, c, np.array([6.0]), np.array([0.2]), 2.0)
    assert out[0, 0] == pytest.approx(0.01 * np.exp(-1.2))
    assert out[0, 1] == pytest.approx(0.03 * np.exp(-1.2) + 0.02 * np.exp(1.2))


def test_target_offset_deadband_and_reach():
    g = st.StepGains()
    e = np.array([[0.01, 0.005], [0.3, 0.3], [-0.3, -0.3], [0.0, -0.3]])
    out = st.target_offset(e, np.full(4, 0.8), np.array([0, 0, 0, 1]), g)
    assert np.all(out[0] == 0.0)  # inside the deadband: the planned foothold
    assert out[1].tolist() == [g.max_forward, g.max_out]  # left foot, pushed left: outwards
    assert out[2].tolist() == [-g.max_back, -g.max_in]  # left foot towards the right foot: in <= max_in
    assert out[3].tolist() == [0.0, -g.max_out]  # right foot, pushed right: outwards
    assert st.target_offset(np.array([[0.04, 0.0]]), np.array([0.5]), np.array([0]),
                            g)[0, 0] == pytest.approx((0.04 - g.deadband_x) / 0.5)


def test_rate_limit():
    cur = np.zeros((2, 2))
    out = st.rate_limit(cur, np.array([[0.3, 0.4], [0.001, 0.0]]), 0.005)
    assert np.allclose(out, [[0.003, 0.004], [0.001, 0.0]])


def _sensors(ref, i, touch):
    return Sensors(R=np.eye(3)[None], gyro=np.zeros((1, 3)), q=ref.q[i][None], touch=touch)


def test_on_the_plan_stepping_changes_nothing(stepping_walk):
    robot, _, ref = stepping_walk
    geo = foot_geometry(robot)
    on = BalanceController([ref], geo, BalanceGains(), 0.005)
    off = BalanceController([ref], geo, BalanceGains(step=None), 0.005)
    touch = np.zeros((1, 2, 4))
    touch[0, 0] = 12.0  # left single support, the CoP at the sole's centre
    ss = np.flatnonzero(ref.support == 1)[:20]
    on.vel[:] = off.vel[:] = ref.com_vel[ss[0], :2]  # moving with the plan
    for i in ss:
        a, b = on.step(i, np.array([0]), _sensors(ref, i, touch)), off.step(i, np.array([0]), _sensors(ref, i, touch))
        assert np.array_equal(a, b)  # offsets 0: bit for bit the controller without law 6
    assert np.all(on.stepper.off == 0.0) and on.stepper.adjusted[0] == 0


def test_a_capture_point_beyond_the_sole_moves_the_swing_foot_outwards(stepping_walk):
    robot, _, ref = stepping_walk
    geo = foot_geometry(robot)
    g = BalanceGains()
    ctl = BalanceController([ref], geo, g, 0.005)
    ss = np.flatnonzero(ref.support == 1)  # left support, the right foot swings
    i = ss[5]
    touch = np.zeros((1, 2, 4))
    touch[0, 0] = 12.0
    roll = 0.15  # the torso rolled towards the right (swing) side: the CoM estimate moves right
    R = np.array([[1, 0, 0], [0, np.cos(roll), -np.sin(roll)], [0, np.sin(roll), np.cos(roll)]])
    q = ref.q[i][None]
    for k in range(4):
        ctl.step(i + k, np.array([0]), Sensors(R=R[None], gyro=np.zeros((1, 3)), q=q, touch=touch))
    off = ctl.stepper.off[0]
    assert np.all(off[0] == 0.0)  # the stance foot never moves
    assert off[1, 1] < 0.0  # the right foot goes right (outwards)
    # rate limit: at most max_speed * dt per period
    assert np.linalg.norm(off[1]) <= 4 * g.step.max_speed * 0.005 + 1e-12


def test_stepping_needs_its_reference_and_valid_gains(stepping_walk):
    robot, w, _ = stepping_walk
    plain = balance_reference(robot, w.plan, w.targets.q[:], w.targets.p_world_torso)
    with pytest.raises(InvalidParameter, match=r"stepping=True"):
        BalanceController([plain], foot_geometry(robot), BalanceGains(), 0.005)
    with pytest.raises(InvalidParameter, match="max_speed"):
        st.StepGains(max_speed=0.0)
    with pytest.raises(InvalidParameter, match="max_out"):
        st.StepGains(max_out=-0.01)
