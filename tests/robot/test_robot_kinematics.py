"""NumPy forward kinematics and CoM against MuJoCo's own kinematics of the same MJCF."""

from __future__ import annotations

import subprocess
import sys

import mujoco
import numpy as np
import pytest
from _robot_mj import ROBOTS, model, set_pose

from zmpwalk.robot import forward_kinematics, get_robot, whole_body_com
from zmpwalk.robot.kinematics import rotation_angle, site_pose
from zmpwalk.robot.mjcf_tree import quat_to_matrix


def _random_poses(robot, rng, n):
    lo, hi = robot.tree.joint_range.T
    q = rng.uniform(lo, hi, (n, len(lo)))
    quat = rng.normal(size=(n, 4))
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    p = rng.uniform(-1, 1, (n, 3))
    return p, quat, q


@pytest.mark.parametrize("name", ROBOTS)
def test_fk_bodies_sites_and_com_equal_mujoco_on_random_poses(name):
    robot, m = get_robot(name), model(name)
    d = mujoco.MjData(m)
    p, quat, q = _random_poses(robot, np.random.default_rng(7), 50)
    R = np.array([quat_to_matrix(x) for x in quat])
    poses = forward_kinematics(robot.tree, q, p, R)
    com = whole_body_com(robot.tree, q, p, R)
    ids = [m.body(b).id for b in robot.tree.body_names]
    for i in range(len(q)):
        set_pose(m, d, p[i], quat[i], q[i])
        np.testing.assert_allclose(poses.p[i], d.xpos[ids], atol=1e-12)
        np.testing.assert_allclose(poses.R[i], d.xmat[ids].reshape(-1, 3, 3), atol=1e-12)
        np.testing.assert_allclose(com[i], d.subtree_com[m.body("torso").id], atol=1e-12)
        for site in robot.tree.sites:
            sp, sR = site_pose(robot.tree, poses, site)
            np.testing.assert_allclose(sp[i], d.site(site).xpos, atol=1e-12)
            np.testing.assert_allclose(sR[i], d.site(site).xmat.reshape(3, 3), atol=1e-12)


def test_v5_zero_pose_com_is_the_facts_value():
    """Facts 3.2: V5 zero-pose whole-body CoM (+21.2, 0.0, -35.6) mm in the torso frame."""
    robot = get_robot("nao-v5")
    com = whole_body_com(robot.tree, np.zeros((1, len(robot.joint_names))))[0]
    np.testing.assert_allclose(com * 1e3, [21.2, 0.0, -35.6], atol=0.05)


def test_rotation_angle_is_exact():
    from zmpwalk.robot.kinematics import rot_z

    np.testing.assert_allclose(rotation_angle(np.eye(3)[None], rot_z(np.array([0.3]))), [0.3], atol=1e-15)
    np.testing.assert_allclose(rotation_angle(np.eye(3)[None], rot_z(np.array([1e-9]))), [1e-9], rtol=1e-6)


def test_robot_package_never_imports_mujoco():
    code = (
        "import sys, numpy as np\n"
        "from zmpwalk.robot import get_robot, place_com, static_com_height\n"
        "r = get_robot('nao-v5'); static_com_height(r, 0.1, 0.5)\n"
        "import zmpwalk.cli.robot_cmd as c; c.robot_info('nao-rcss3d')\n"
        "assert 'mujoco' not in sys.modules, 'mujoco imported'\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)
