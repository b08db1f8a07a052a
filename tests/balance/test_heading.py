"""Balance law 10 (heading): its references, its arithmetic, and what it does to a walk that drifts."""

from dataclasses import replace

import numpy as np
import pytest

from zmpwalk.balance import (
    BalanceController,
    BalanceGains,
    Sensors,
    balance_reference,
    foot_geometry,
)
from zmpwalk.balance.controller import _swing_phase
from zmpwalk.errors import InvalidParameter
from zmpwalk.robot.kinematics import forward_kinematics, rot_z, site_pose

GAINS = BalanceGains(step=None)  # the default laws, law 10 on (heading 1, complete at half the swing)


def _foot_yaws(robot, q):
    """(N, 2) foot yaw about the torso's z axis and (N, 2, 3) foot positions (torso frame)."""
    poses = forward_kinematics(robot.tree, q)
    yaw, pos = [], []
    for side in ("left", "right"):
        p, R = site_pose(robot.tree, poses, robot.constants.FOOT_SITES[side])
        yaw.append(np.arctan2(R[:, 1, 0], R[:, 0, 0]))
        pos.append(p)
    return np.stack(yaw, 1), np.stack(pos, 1)


@pytest.fixture(scope="module")
def walk(planned_walk):
    robot, w = planned_walk
    return robot, w, balance_reference(robot, w.plan, w.targets.q, w.targets.p_world_torso)


def test_swing_phase_is_the_elapsed_share_of_each_single_support():
    sup = np.array([[0, 1, 1, 1, 1, 0, 0, 2, 2, 0]]).T
    assert _swing_phase(sup).ravel().tolist() == [0, 0.25, 0.5, 0.75, 1, 0, 0, 0.5, 1, 0]


def test_dq_dyaw_turns_the_feet_apart_about_the_torso_axis(walk):
    """A unit of ``dq_dyaw`` turns the left foot relative to the right by 1 rad (first order): at
    0.01 rad the feet's relative yaw is 0.01 within 0.1 % (measured 0.035 % on nao-rcss3d, 0.063 % on
    nao-v5), and the feet move by < 0.05 mm (measured < 0.005 mm). nao-rcss3d turns each foot by
    half (two motors: 0.4996-0.5004 measured); nao-v5's one HipYawPitch motor turns both, the
    left foot's share 0.41-0.62 as the legs' poses differ (bounds 0.3-0.7)."""
    robot, w, ref = walk
    q = w.targets.q
    y0, p0 = _foot_yaws(robot, q)
    y1, p1 = _foot_yaws(robot, q + 0.01 * ref.dq_dyaw)
    rel = ((y1 - y0)[:, 0] - (y1 - y0)[:, 1]) / 0.01
    assert np.abs(rel - 1.0).max() < 0.001
    share = (y1 - y0)[:, 0] / 0.01  # the left foot's part
    assert np.abs(share - 0.5).max() < (0.2 if robot.shared_hip_yaw_pitch else 0.001)
    assert np.abs(p1 - p0).max() < 5e-5


def test_yaw_jacobian_matches_finite_differences(walk):
    """``J_yaw dq`` predicts the feet's yaw change for random 1e-4 rad hinge moves to 1e-6 rad
    (measured ~1e-7, second-order terms, against changes of ~3e-4)."""
    robot, w, ref = walk
    q = w.targets.q
    dq = 1e-4 * np.random.default_rng(7).standard_normal(q.shape)
    dq[:, np.setdiff1d(np.arange(q.shape[1]), ref.leg_hinges)] = 0.0
    y0, _ = _foot_yaws(robot, q)
    y1, _ = _foot_yaws(robot, q + dq)
    pred = np.einsum("nfj,nj->nf", ref.J_yaw, dq)
    assert np.abs((y1 - y0) - pred).max() < 1e-6
    assert np.abs(y1 - y0).max() > 1e-4  # the moves do turn the feet


def _run_swing(robot, ref, gains, psi, side):
    """Step the controller through the first swing of ``side`` support (1 left, 2 right) and the
    double support after it, with the torso (and so every foot) yawed by ``psi`` and the joints on
    the plan; returns the controller, the sample indices and the commanded turns."""
    ctl = BalanceController([ref], foot_geometry(robot), gains, 0.005)
    ss = np.flatnonzero(ref.support == side)
    first = ss[: np.flatnonzero(np.diff(ss) > 1)[0] + 1] if (np.diff(ss) > 1).any() else ss
    idx = list(range(first[0], first[-1] + 4))  # the swing and three double-support samples
    touch = np.zeros((1, 2, 4))
    touch[0, side - 1] = 13.0
    turns = []
    for i in idx:
        ctl.step(i, np.array([0]), Sensors(rot_z(np.array([psi]))[:1], np.zeros((1, 3)), ref.q[i][None], touch))
        turns.append(ctl.turn[0])
    return ctl, idx, np.array(turns)


@pytest.mark.parametrize("side,sign", [(1, 1.0), (2, -1.0)])
def test_heading_turns_the_swing_foot_by_the_stance_yaw_error_by_half_the_swing(walk, side, sign):
    """Torso (and stance foot) yawed by 0.02 rad, joints on the plan: over the swing the feet's
    relative yaw moves from 0 along the smoothstep to +0.02 (left stance: the right foot turns
    back to world yaw 0) or -0.02 (right stance), complete at half the swing, then held through
    the double support."""
    robot, w, ref = walk
    psi = 0.02
    ctl, idx, turns = _run_swing(robot, ref, GAINS, psi, side)
    n = len(idx) - 3
    x = np.minimum(1.0, (np.arange(1, n + 1) / n) / 0.5)
    want = sign * psi * x * x * (3 - 2 * x)
    assert turns[:n] == pytest.approx(want, abs=1e-12)
    assert turns[n:] == pytest.approx(sign * psi, abs=1e-12)  # held with both feet down


def test_heading_output_is_the_turn_along_dq_dyaw_and_is_limited(walk):
    robot, w, ref = walk
    psi = 0.02
    on = BalanceController([ref], foot_geometry(robot), GAINS, 0.005)
    off = BalanceController([ref], foot_geometry(robot), replace(GAINS, heading=0.0), 0.005)
    i = np.flatnonzero(ref.support == 1)[30]
    touch = np.zeros((1, 2, 4))
    touch[0, 0] = 13.0
    s = Sensors(rot_z(np.array([psi]))[:1], np.zeros((1, 3)), ref.q[i][None], touch)
    diff = on.step(i, np.array([0]), s) - off.step(i, np.array([0]), s)
    assert np.allclose(diff[0], on.turn[0] * ref.dq_dyaw[i], rtol=0, atol=1e-15)
    assert on.turn[0] > 0
    capped, _, turns = _run_swing(robot, ref, replace(GAINS, max_heading=0.005), psi, 1)
    assert turns.max() == pytest.approx(0.005, abs=1e-15)


def test_heading_needs_its_references_and_validates_its_gains(walk):
    robot, w, ref = walk
    lean = balance_reference(robot, w.plan, w.targets.q, w.targets.p_world_torso, heading=False)
    assert lean.dq_dyaw is None and lean.J_yaw is None
    with pytest.raises(InvalidParameter, match=r"^heading > 0 needs references built with heading=True$"):
        BalanceController([lean], foot_geometry(robot), GAINS, 0.005)
    BalanceController([lean], foot_geometry(robot), replace(GAINS, heading=0.0), 0.005)  # off: fine
    with pytest.raises(InvalidParameter, match=r"^heading_end = 0 is out of range"):
        BalanceGains(heading_end=0.0)
    with pytest.raises(InvalidParameter, match=r"^max_heading = -0.1 is out of range"):
        BalanceGains(max_heading=-0.1)


def test_v5_turn_stays_well_conditioned_with_pitched_swing_feet():
    """nao-v5 with a 0.25 rad toe-off (a pitched swing foot): turning the feet symmetrically with
    the shared HipYawPitch free asked 10-28 rad of it per rad of turn (and the toe-off walk of
    tests/sim/test_sim_gait_params.py fell at 2.7 s); moving the motor itself and dividing by
    the turn it gives keeps every hinge under 1 rad per rad (measured 0.707, the same as flat
    feet)."""
    from zmpwalk.robot import get_robot
    from zmpwalk.walking import WalkSpec, prepare_walk

    robot = get_robot("nao-v5")
    w = prepare_walk(WalkSpec("nao-v5", 0.18, 0.6, duration=4.0, foot_roll=True,
                              gait_params={"toe_off_angle": 0.25, "toe_off_fraction": 0.6,
                                           "heel_strike_fraction": 0.2}))
    ref = balance_reference(robot, w.plan, w.targets.q, w.targets.p_world_torso)
    assert np.abs(w.plan.samples().left_pitch).max() > 0.2  # the feet do pitch
    assert np.abs(ref.dq_dyaw).max() < 1.0
    rel = np.einsum("nj,nj->n", ref.J_yaw[:, 0] - ref.J_yaw[:, 1], ref.dq_dyaw)
    assert rel == pytest.approx(np.ones(len(rel)), abs=1e-9)  # a unit relative turn, by J_yaw
