"""Analytic leg IK: IK->FK round trips, the shared-motor mode, and the documented errors."""

from __future__ import annotations

import numpy as np
import pytest
from _robot_mj import ROBOTS

from zmpwalk.errors import InvalidParameter, Unreachable
from zmpwalk.robot import JointLimitError, forward_kinematics, get_robot, rot_z, solve_leg
from zmpwalk.robot.kinematics import rotation_angle, site_pose

N_POSES = 1500


def _leg_fk(robot, leg, q_leg):
    """Foot-frame pose in the torso frame from the leg angles (N, 6), via the tree FK."""
    q = np.zeros((len(q_leg), len(robot.joint_names)))
    q[:, leg.joint_index] = q_leg
    poses = forward_kinematics(robot.tree, q, bodies=np.r_[0, leg.bodies])
    return site_pose(robot.tree, poses, leg.foot_site)


def _random_leg_angles(leg, rng, n):
    """Uniform over the joint ranges, knee on its flexion side (the branch the IK returns)."""
    lo = leg.lower.copy()
    lo[3] = max(lo[3], 0.0)
    return rng.uniform(lo, leg.upper, (n, 6))


@pytest.mark.parametrize("name", ROBOTS)
@pytest.mark.parametrize("side", ["left", "right"])
def test_ik_fk_round_trip_on_random_reachable_poses(name, side):
    robot = get_robot(name)
    leg = robot.legs[side]
    q_true = _random_leg_angles(leg, np.random.default_rng(hash((name, side)) % 2**32), N_POSES)
    p, R = _leg_fk(robot, leg, q_true)
    sol = solve_leg(leg, p, R)
    p2, R2 = _leg_fk(robot, leg, sol.q)
    assert np.linalg.norm(p2 - p, axis=1).max() < 1e-6  # [m]
    assert rotation_angle(R, R2).max() < 1e-6  # [rad]
    # stronger: inside the joint ranges the solution is unique, the angles come back
    np.testing.assert_allclose(sol.q, q_true, atol=1e-8)
    assert np.all(sol.foot_yaw_error == 0.0)


@pytest.mark.parametrize("side", ["left", "right"])
def test_fixed_hip_yaw_pitch_is_exact_with_the_true_angle_and_reports_yaw_error_otherwise(side):
    robot = get_robot("nao-v5")
    leg = robot.legs[side]
    rng = np.random.default_rng(3)
    q_true = _random_leg_angles(leg, rng, 1000)
    q_true[:, 1] = np.clip(q_true[:, 1], -0.3, 0.3)  # keep the hip roll moderate
    p, R = _leg_fk(robot, leg, q_true)
    exact = solve_leg(leg, p, R, hip_yaw_pitch=q_true[:, 0], check_limits=False)
    np.testing.assert_allclose(exact.q, q_true, atol=1e-8)
    np.testing.assert_allclose(exact.foot_yaw_error, 0.0, atol=1e-9)
    off = solve_leg(leg, p, R, hip_yaw_pitch=q_true[:, 0] + 0.05, check_limits=False)
    p2, R2 = _leg_fk(robot, leg, off.q)
    assert np.linalg.norm(p2 - p, axis=1).max() < 1e-9  # position exact
    np.testing.assert_allclose(R2[:, :, 2], R[:, :, 2], atol=1e-9)  # sole normal exact
    np.testing.assert_allclose(rotation_angle(R, R2), np.abs(off.foot_yaw_error), atol=1e-9)
    assert np.median(np.abs(off.foot_yaw_error)) > 0.02  # a wrong angle really costs foot yaw


def test_straight_walking_needs_zero_hip_yaw_pitch():
    leg = get_robot("nao-v5").legs["left"]
    sol = solve_leg(leg, leg.hip + np.array([[0.03, 0.01, -0.22], [-0.04, -0.01, -0.21]]), np.eye(3))
    np.testing.assert_allclose(sol.q[:, 0], 0.0, atol=1e-12)


def test_unreachable_far_target_carries_the_distance():
    leg = get_robot("nao-v5").legs["left"]
    with pytest.raises(Unreachable) as info:
        solve_leg(leg, np.array([leg.hip + [0, 0, -0.2], leg.hip + [0, 0, -0.4]]), np.eye(3))
    assert str(info.value) == (
        "left foot target is out of reach by 151.9 mm at sample 1: hip to ankle distance 0.35481 m is "
        "beyond the stretched leg (reach 0.00290 to 0.20290 m)"
    )
    # 0.4 - 0.04519 (foot height) - (0.1 + 0.1029) (thigh + tibia)
    assert info.value.distance == pytest.approx(0.4 - 0.04519 - 0.2029, abs=1e-12)
    assert not isinstance(info.value, JointLimitError)


def test_unreachable_too_close_target():
    leg = get_robot("nao-v5").legs["left"]
    with pytest.raises(Unreachable, match=r"^left foot target is out of reach by 2\.09 mm at sample 0: hip to ankle "
                       r"distance 0\.00081 m is closer than the folded leg \(reach 0\.00290 to 0\.20290 m\)$") as info:  # fmt: skip
        solve_leg(leg, leg.hip + [0, 0, -0.046], np.eye(3))
    assert info.value.distance == pytest.approx(0.0029 - 0.00081, abs=1e-12)


def test_joint_limit_violation_names_joint_value_and_range():
    """rcss3d hip yaw-pitch only turns the feet outward (-90..1 deg): toe-in is out of range."""
    leg = get_robot("nao-rcss3d").legs["left"]
    with pytest.raises(JointLimitError) as info:
        solve_leg(leg, leg.hip + [0, 0, -0.25], rot_z(np.array([-0.3])))
    e = info.value
    assert str(e) == (
        "LHipYawPitch = 0.412383 rad is out of range; expected -1.5708 <= LHipYawPitch <= 0.0174533 "
        "(sample 0, 0.395 rad beyond the limit)"
    )
    assert (e.joint, e.sample) == ("LHipYawPitch", 0)
    assert (e.lower, e.upper) == pytest.approx((-np.pi / 2, np.pi / 180), abs=1e-8)
    assert e.excess == pytest.approx(e.value - np.pi / 180)
    assert isinstance(e, Unreachable) and e.distance > 0


def test_full_stretch_boundary_gives_finite_angles():
    leg = get_robot("nao-v5").legs["right"]
    p = leg.hip + np.array([0.0, 0.0, -(0.2029 + 0.04519)])
    sol = solve_leg(leg, p, np.eye(3), check_limits=False)
    assert np.all(np.isfinite(sol.q))
    np.testing.assert_allclose(sol.q, 0.0, atol=1e-6)


def test_random_targets_never_give_nan():
    leg = get_robot("nao-rcss3d").legs["right"]
    rng = np.random.default_rng(11)
    for _ in range(200):
        p = leg.hip + rng.uniform([-0.25, -0.25, -0.35], [0.25, 0.25, 0.05], (1, 3))
        try:
            sol = solve_leg(leg, p, rot_z(rng.uniform(-1, 1, 1)))
        except Unreachable:
            continue
        assert np.all(np.isfinite(sol.q))


@pytest.mark.parametrize(
    ("p", "R", "message"),
    [
        (np.zeros((2, 2)), np.eye(3), "p_torso_foot has shape (2, 2); expected (N, 3)"),
        ([[0.0, np.nan, -0.3]], np.eye(3), "p_torso_foot[0, 1] = nan is not finite"),
        ([0.0, 0.0, -0.3], np.zeros((2, 3, 3)), "R_torso_foot has shape (2, 3, 3); expected (3, 3) or (1, 3, 3)"),
        ([0.0, 0.0, -0.3], np.zeros((3, 3)), "R_torso_foot[0] is not a rotation matrix (max |R^T R - I| = 1, det = 0)"),
        ([0.0, 0.0, -0.3], np.diag([1.0, 1.0, -1.0]),
         "R_torso_foot[0] is not a rotation matrix (max |R^T R - I| = 0, det = -1)"),
        ([0.0, 0.0, -0.3], np.full((3, 3), np.inf), "R_torso_foot[0, 0] = inf is not finite"),
    ],
)  # fmt: skip
def test_malformed_input_messages(p, R, message):
    leg = get_robot("nao-v5").legs["left"]
    with pytest.raises(InvalidParameter) as info:
        solve_leg(leg, p, R)
    assert str(info.value) == message


def test_nan_hip_yaw_pitch_is_rejected():
    leg = get_robot("nao-v5").legs["left"]
    with pytest.raises(InvalidParameter, match=r"^hip_yaw_pitch\[0\] = nan is not finite$"):
        solve_leg(leg, leg.hip + [0, 0, -0.25], np.eye(3), hip_yaw_pitch=np.nan)


def _pitched_walking_targets(leg, rng, n):
    """Foot targets of a walk with toe-off / heel-strike: the foot pitched -0.35..0.45 rad (toe up
    .. toe down), ahead/behind and beside the hip, the leg leaning sideways, in reach."""
    pitch = rng.uniform(-0.35, 0.45, n)
    c, s = np.cos(pitch), np.sin(pitch)
    R = np.zeros((n, 3, 3))
    R[:, 0, 0], R[:, 0, 2], R[:, 1, 1], R[:, 2, 0], R[:, 2, 2] = c, s, 1.0, -s, c
    p = leg.hip + np.column_stack([rng.uniform(-0.09, 0.09, n), rng.uniform(-0.03, 0.03, n),
                                   -rng.uniform(0.17, 0.20, n)])
    return p, R


@pytest.mark.parametrize("name", ROBOTS)
@pytest.mark.parametrize("side", ["left", "right"])
def test_pitched_foot_round_trip(name, side):
    """Full 6-D targets with pitched feet: IK then FK gives the pose back (10 nm, 1 nrad)."""
    robot = get_robot(name)
    leg = robot.legs[side]
    p, R = _pitched_walking_targets(leg, np.random.default_rng(11), 2000)
    sol = solve_leg(leg, p, R, check_limits=False)
    p2, R2 = _leg_fk(robot, leg, sol.q)
    assert np.linalg.norm(p2 - p, axis=1).max() < 1e-8
    assert rotation_angle(R, R2).max() < 1e-9
    # a pitched foot under a leg leaning sideways needs some hip yaw: Rx(hr) Ry(phi) Rx(-hr) is
    # no pure pitch, so this is not a trivial zero
    assert np.abs(sol.q[:, 0]).max() > 0.01


@pytest.mark.parametrize("side", ["left", "right"])
def test_pitched_foot_with_the_shared_hip_motor_at_zero(side):
    """nao-v5 walks with HipYawPitch = 0: position and sole normal exact, yaw error reported."""
    robot = get_robot("nao-v5")
    leg = robot.legs[side]
    p, R = _pitched_walking_targets(leg, np.random.default_rng(12), 2000)
    sol = solve_leg(leg, p, R, hip_yaw_pitch=0.0, check_limits=False)
    p2, R2 = _leg_fk(robot, leg, sol.q)
    assert np.linalg.norm(p2 - p, axis=1).max() < 1e-9
    np.testing.assert_allclose(R2[:, :, 2], R[:, :, 2], atol=1e-9)
    np.testing.assert_allclose(rotation_angle(R, R2), np.abs(sol.foot_yaw_error), atol=1e-9)


@pytest.mark.parametrize("side", ["left", "right"])
def test_yaw_free_solution_keeps_hip_yaw_pitch_in_range(side):
    """nao-rcss3d's HipYawPitch range ends 1 deg past 0: where the exact solution leaves it, the
    foot yaw is freed; position and sole normal stay exact and the turn is reported."""
    from zmpwalk.robot.ik import solve_leg_yaw_free

    robot = get_robot("nao-rcss3d")
    leg = robot.legs[side]
    p, R = _pitched_walking_targets(leg, np.random.default_rng(13), 2000)
    exact = solve_leg(leg, p, R, check_limits=False)
    out = (exact.q[:, 0] > leg.upper[0]) | (exact.q[:, 0] < leg.lower[0])
    assert out.sum() > 100  # the case is common, not contrived
    sol = solve_leg_yaw_free(leg, p, R, check_limits=False)
    assert np.all(sol.q[:, 0] <= leg.upper[0] + 1e-9) and np.all(sol.q[:, 0] >= leg.lower[0] - 1e-9)
    np.testing.assert_allclose(sol.q[out, 0], np.clip(exact.q[out, 0], leg.lower[0], leg.upper[0]),
                               atol=1e-9)
    np.testing.assert_allclose(sol.q[~out], exact.q[~out], atol=0)  # untouched where in range
    p2, R2 = _leg_fk(robot, leg, sol.q)
    assert np.linalg.norm(p2 - p, axis=1).max() < 1e-9
    np.testing.assert_allclose(R2[:, :, 2], R[:, :, 2], atol=1e-9)
    np.testing.assert_allclose(rotation_angle(R, R2), np.abs(sol.foot_yaw_error), atol=1e-9)
    assert np.abs(sol.foot_yaw_error).max() < 0.2  # a small turn, not a different foot pose
