"""Standing CoM height and the fixed walking height rule."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest
from _robot_mj import ROBOTS, model

from zmpwalk.errors import InvalidParameter
from zmpwalk.robot import get_robot, keyframe, standing_com_height, static_com_height
from zmpwalk.robot.height import height_for_knee, zero_pose_com_height


@pytest.mark.parametrize("name", ROBOTS)
def test_standing_com_height_equals_mujoco_keyframe(name):
    robot, m = get_robot(name), model(name)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, m.key(robot.constants.KEYFRAME).id)
    mujoco.mj_forward(m, d)
    soles = np.mean([d.site(s).xpos[2] for s in robot.constants.FOOT_SITES.values()])
    expected = d.subtree_com[m.body("torso").id][2] - soles
    assert standing_com_height(robot) == pytest.approx(expected, abs=1e-9)
    np.testing.assert_allclose(keyframe(robot)[0], m.key_qpos[0], atol=0)


@pytest.mark.parametrize("name", ROBOTS)
def test_keyframe_is_upright_with_bent_knees(name):
    robot = get_robot(name)
    qpos, _ = keyframe(robot)
    np.testing.assert_allclose(qpos[3:7], [1, 0, 0, 0])
    for j in ("LKneePitch", "RKneePitch"):
        assert qpos[7 + robot.tree.joint(j)] == pytest.approx(0.35)


@pytest.mark.parametrize("name", ROBOTS)
def test_static_height_puts_the_knee_at_the_margin(name):
    robot = get_robot(name)
    steps = np.array([0.0, 0.06, 0.10, 0.14, 0.18])
    z = static_com_height(robot, steps, knee_margin=0.5)
    assert np.all(np.diff(z) < 0)  # longer steps -> lower CoM
    assert z[0] < zero_pose_com_height(robot)
    _, res = height_for_knee(robot, steps, 0.5)
    knees = res.q[:, [robot.tree.joint("LKneePitch"), robot.tree.joint("RKneePitch")]]
    np.testing.assert_allclose(knees.min(axis=1), 0.5, atol=1e-6)
    assert static_com_height(robot, 0.10, knee_margin=0.6) < z[2]  # more margin -> lower


def test_static_height_errors():
    robot = get_robot("nao-v5")
    with pytest.raises(InvalidParameter) as info:
        static_com_height(robot, 0.10, knee_margin=0.0)
    assert str(info.value) == "knee_margin = 0 rad is out of range; expected 0 < knee_margin <= 2"
    with pytest.raises(InvalidParameter) as info:
        static_com_height(robot, -0.1, 0.5)
    assert str(info.value) == "step_length = -0.1 m is out of range; expected 0 <= step_length <= 0.3"
    with pytest.raises(InvalidParameter) as info:
        keyframe(robot, "sitting")
    assert str(info.value) == "keyframe 'sitting' is not in nao_v5.xml"
