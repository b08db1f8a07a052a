"""Both-leg IK with the shared HipYawPitch motor, and whole-body CoM placement."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest
from _robot_mj import ROBOTS, model, set_pose

from zmpwalk.errors import Infeasible, InvalidParameter
from zmpwalk.robot import get_robot, place_com, rot_z, solve_legs, static_com_height
from zmpwalk.robot.ik import solve_leg
from zmpwalk.robot.kinematics import forward_kinematics, rotation_angle, site_pose
from zmpwalk.robot.whole_body import solve_legs_moved


def walking_poses(robot, rng, n):
    """Random walking poses for a 0.10 m step: feet up to 5 cm ahead of or behind the CoM, the swing
    foot lifted up to 2 cm, feet turned outward up to 0.2 rad, CoM within +-2 cm of the feet
    midline laterally, up to 2 cm below the static double-support height at 0.5 rad."""
    hy = robot.legs["left"].hip[1]
    x = rng.uniform(-0.05, 0.05, n)
    pl = np.c_[x + rng.uniform(-0.05, 0.05, n), hy + rng.uniform(0, 0.01, n), rng.uniform(0, 0.02, n)]
    pr = np.c_[x + rng.uniform(-0.05, 0.05, n), -hy - rng.uniform(0, 0.01, n), np.zeros(n)]
    z = static_com_height(robot, 0.10, 0.5)
    com = np.c_[x, rng.uniform(-0.02, 0.02, n), z + rng.uniform(-0.02, 0.0, n)]
    return com, pl, rot_z(rng.uniform(0, 0.2, n)), pr, rot_z(-rng.uniform(0, 0.2, n))


@pytest.mark.parametrize("name", ROBOTS)
def test_com_placed_within_1e4_m_and_mujoco_agrees(name):
    robot, m = get_robot(name), model(name)
    com, pl, Rl, pr, Rr = walking_poses(robot, np.random.default_rng(5), 500)
    res = place_com(robot, com, pl, Rl, pr, Rr, tol=1e-6)
    assert res.converged and res.residual.max() < 1e-6  # issue: 1 mm; we ask 1 um
    assert list(res.residual_history) == sorted(res.residual_history, reverse=True)
    assert res.iterations <= 8
    d = mujoco.MjData(m)
    feet = {"left": (pl, Rl), "right": (pr, Rr)}
    poses = forward_kinematics(robot.tree, res.q, res.p_world_torso, np.eye(3))
    for side, (p, R) in feet.items():  # the feet are where they were asked to be
        sp, sR = site_pose(robot.tree, poses, robot.legs[side].foot_site)
        assert np.abs(sp - p).max() < 1e-9
        if not robot.shared_hip_yaw_pitch:
            assert rotation_angle(R, sR).max() < 1e-9
    for i in range(0, 500, 25):  # MuJoCo's CoM of the same pose
        set_pose(m, d, res.p_world_torso[i], [1, 0, 0, 0], res.q[i])
        assert np.linalg.norm(d.subtree_com[m.body("torso").id] - com[i]) < 1e-6
        assert np.linalg.norm(d.site(robot.constants.FOOT_SITES["left"]).xpos - pl[i]) < 1e-9


def test_v5_shared_angle_is_the_mean_and_the_residual_is_foot_yaw():
    robot = get_robot("nao-v5")
    hy = robot.legs["left"].hip[1]
    p_t = np.array([[0.0, 0.0, 0.30]] * 2)
    pl, pr = np.array([[0, hy, 0]] * 2), np.array([[0, -hy, 0]] * 2)
    Rl, Rr = rot_z(np.array([0.2, 0.2])), rot_z(np.array([-0.2, 0.0]))  # symmetric, then asymmetric
    sol = solve_legs(robot, p_t, np.eye(3), pl, Rl, pr, Rr)
    qj = {j: sol.q[:, robot.tree.joint(j)] for j in ("LHipYawPitch", "RHipYawPitch")}
    np.testing.assert_array_equal(qj["LHipYawPitch"], qj["RHipYawPitch"])
    exact = [solve_leg(robot.legs[s], pf - p_t, Rf).q[:, 0] for s, pf, Rf in (("left", pl, Rl), ("right", pr, Rr))]
    np.testing.assert_allclose(qj["LHipYawPitch"], 0.5 * (exact[0] + exact[1]), atol=1e-12)
    np.testing.assert_allclose(sol.foot_yaw_error[0], 0.0, atol=1e-12)  # symmetric: exact
    e = sol.foot_yaw_error[1]
    assert e[0] < -0.01 and e[1] < -0.01  # the left foot turns out less, the right turns out more...
    assert abs(e[0] - e[1]) < 0.02  # ...each about half the asymmetry
    imposed = solve_legs(robot, p_t, np.eye(3), pl, Rl, pr, Rr, hip_yaw_pitch=0.0)
    np.testing.assert_allclose(imposed.hip_yaw_pitch, 0.0)


def test_rcss3d_solves_each_leg_exactly():
    robot = get_robot("nao-rcss3d")
    hy = robot.legs["left"].hip[1]
    sol = solve_legs(robot, [0, 0, 0.36], np.eye(3), [0, hy, 0], rot_z(np.array([0.2])), [0, -hy, 0], np.eye(3))
    assert sol.hip_yaw_pitch[0, 0] < -0.1 and sol.hip_yaw_pitch[0, 1] == pytest.approx(0.0, abs=1e-12)
    np.testing.assert_array_equal(sol.foot_yaw_error, 0.0)
    with pytest.raises(InvalidParameter) as info:
        solve_legs(robot, [0, 0, 0.36], np.eye(3), [0, hy, 0], np.eye(3), [0, -hy, 0], np.eye(3), hip_yaw_pitch=0.0)
    assert str(info.value) == "nao-rcss3d has independent HipYawPitch joints; hip_yaw_pitch must be None"


def test_place_com_reports_non_convergence():
    robot = get_robot("nao-v5")
    hy = robot.legs["left"].hip[1]
    with pytest.raises(Infeasible, match=r"^CoM placement did not converge: residual .* m at sample 0 after 0 "
                       r"iterations \(tol 1e-05 m\)$"):  # fmt: skip
        place_com(robot, [0.02, 0.01, 0.25], [0.05, hy, 0], np.eye(3), [-0.05, -hy, 0], np.eye(3), max_iter=0)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"p_world_com": [[0, 0, 0.25], [0, 0, 0.25]]}, "p_world_com has 2 samples; expected 1"),
        ({"p_world_com": [0, 0, np.nan]}, "p_world_com[0, 2] = nan is not finite"),
        ({"tol": 0.0}, "tol = 0 m is out of range; expected 0 < tol"),
        ({"q_upper": np.zeros(3)}, "q_upper has shape (3,); expected (24,) or (1, 24)"),
        ({"p_world_rfoot": [[0, 0]]}, "p_world_rfoot has shape (1, 2); expected (N, 3)"),
    ],
)
def test_place_com_malformed_input_messages(kwargs, message):
    robot = get_robot("nao-v5")
    hy = robot.legs["left"].hip[1]
    args = {"p_world_com": [0, 0, 0.25], "p_world_lfoot": [0, hy, 0], "R_world_lfoot": np.eye(3),
            "p_world_rfoot": [0, -hy, 0], "R_world_rfoot": np.eye(3)} | kwargs  # fmt: skip
    with pytest.raises(InvalidParameter) as info:
        place_com(robot, **args)
    assert str(info.value) == message


@pytest.mark.parametrize("name", ROBOTS)
def test_fast_leg_com_equals_the_tree_walk(name):
    from zmpwalk.robot.kinematics import com_sum
    from zmpwalk.robot.leg_com import leg_com_sum

    robot = get_robot(name)
    lo, hi = robot.tree.joint_range.T
    q = np.random.default_rng(2).uniform(lo, hi, (300, len(lo)))
    for leg in robot.legs.values():
        fast = leg_com_sum(robot.tree, leg, q[:, leg.joint_index])
        np.testing.assert_allclose(fast, com_sum(robot.tree, q, leg.bodies), atol=1e-15)


def test_per_sample_arm_poses_are_honoured():
    robot, m = get_robot("nao-rcss3d"), model("nao-rcss3d")
    com, pl, Rl, pr, Rr = walking_poses(robot, np.random.default_rng(9), 20)
    q_upper = robot.upper_body_q(20)
    q_upper[:, robot.tree.joint("LShoulderPitch")] = np.linspace(-1.0, 1.5, 20)
    res = place_com(robot, com, pl, Rl, pr, Rr, q_upper=q_upper, tol=1e-7)
    d = mujoco.MjData(m)
    for i in range(20):
        set_pose(m, d, res.p_world_torso[i], [1, 0, 0, 0], res.q[i])
        assert np.linalg.norm(d.subtree_com[m.body("torso").id] - com[i]) < 1e-7
    default = place_com(robot, com, pl, Rl, pr, Rr, tol=1e-7)
    shift = res.p_world_torso[:, 2] - default.p_world_torso[:, 2]
    assert shift[0] < -0.01 and abs(shift[-1]) < 0.001  # left arm raised: the torso goes down


@pytest.mark.parametrize("name", ROBOTS)
def test_unchecked_legs_return_the_angles_beyond_a_limit(name):
    """check_limits=False (finite-difference derivatives at a limit, zmpwalk.balance.reference)
    gives the IK's own angles where the checked solve raises JointLimitError; in range both agree."""
    from zmpwalk.robot.ik import JointLimitError

    robot = get_robot(name)
    com, pl, Rl, pr, Rr = walking_poses(robot, np.random.default_rng(5), 20)
    torso = place_com(robot, com, pl, Rl, pr, Rr).p_world_torso  # poses within the ranges
    ok = solve_legs(robot, torso, np.eye(3), pl, Rl, pr, Rr)
    same = solve_legs(robot, torso, np.eye(3), pl, Rl, pr, Rr, check_limits=False)
    assert np.array_equal(ok.q, same.q)
    low = torso - [0.0, 0.0, 0.08]  # crouched: the knees bend past their range
    with pytest.raises(JointLimitError):
        solve_legs(robot, low, np.eye(3), pl, Rl, pr, Rr)
    q = solve_legs(robot, low, np.eye(3), pl, Rl, pr, Rr, check_limits=False).q
    lo, hi = robot.tree.joint_range[:, 0], robot.tree.joint_range[:, 1]
    assert ((q < lo - 1e-6) | (q > hi + 1e-6)).any()


@pytest.mark.parametrize("name, hip_yaw_pitch", [("nao-v5", 0.0), ("nao-v5", None), ("nao-rcss3d", None)])
def test_moving_one_foot_gives_solve_legs_bit_for_bit(name, hip_yaw_pitch):
    """solve_legs_moved (one leg IK per move, the unmoved leg once; a full solve per move where
    the shared HipYawPitch couples the legs) equals solve_legs of the moved feet exactly."""
    robot = get_robot(name)
    com, pl, Rl, pr, Rr = walking_poses(robot, np.random.default_rng(7), 300)
    torso = place_com(robot, com, pl, Rl, pr, Rr).p_world_torso
    moves = [(0, [1e-3, 0.0, 0.0]), (1, [0.0, 0.0, 1e-3]), (1, [0.0, -1e-3, 0.0]), (0, [2e-3, 0.0, -1e-3])]
    got = solve_legs_moved(robot, torso, np.eye(3), pl, Rl, pr, Rr, moves, hip_yaw_pitch=hip_yaw_pitch,
                           check_limits=False)
    for (f, d), q in zip(moves, got, strict=True):
        d = np.array(d)
        want = solve_legs(robot, torso, np.eye(3), pl + (f == 0) * d, Rl, pr + (f == 1) * d, Rr,
                          hip_yaw_pitch=hip_yaw_pitch, check_limits=False).q
        assert np.array_equal(q, want)
