"""walking: robot-fitted gait, height source of a walk, joint targets, the fixed-height rule."""

import numpy as np
import pytest

from zmpwalk.errors import Infeasible
from zmpwalk.gait import FourierHeight, plan_walk
from zmpwalk.gait.envelope import FadedHeight
from zmpwalk.robot import get_robot
from zmpwalk.walking import (
    FIXED_HEIGHT_KNEE_MARGIN,
    fixed_height,
    joint_targets,
    min_knee_flexion,
    robot_gait,
    walk_height,
)
from zmpwalk.walking.height_rule import HEIGHT_TOLERANCE
from zmpwalk.walking.swing_choice import preset_fields


@pytest.mark.parametrize(("name", "spacing"), [("nao-v5", 0.100), ("nao-rcss3d", 0.110)])
def test_gait_uses_hip_width_and_sole(name, spacing):
    g = robot_gait(get_robot(name), 0.10, 0.6)
    assert g.foot_spacing == pytest.approx(spacing, abs=1e-9)  # 2 x HipOffsetY (facts 1.1, 5.2)
    assert g.sole_center_x == pytest.approx(0.03, abs=1e-9)  # (front 0.110 - back 0.050) / 2
    assert robot_gait(get_robot(name), 0.10, 0.6, swing_height=0.03).swing_height == 0.03


def test_walk_height_fixed_and_faded():
    assert isinstance(walk_height([0.25, 0, 0, 0, 0], 0.4, 1.3, 8.8), FourierHeight)
    h = walk_height([0.25, 0.004, -0.005, 0.0, 0.003], 0.4, 1.3, 8.8)
    assert isinstance(h, FadedHeight)
    z, zd, zdd = h.predict(0.0, np.array([0.0, 0.79, 9.4]))
    assert z == pytest.approx([0.25] * 3, abs=1e-15)  # still before the fade-in and after the fade-out
    assert zd == pytest.approx([0.0] * 3, abs=1e-15)
    t = np.linspace(1.3, 8.8, 300)
    assert h.pos(t) == pytest.approx(h.base.pos(t), abs=1e-15)


def test_joint_targets_place_the_whole_body_com():
    robot = get_robot("nao-v5")
    plan = plan_walk(robot_gait(robot, 0.06, 0.6), FourierHeight.fixed(0.26, 0.6), 4.0)
    jt = joint_targets(robot, plan)
    assert jt.q.shape == (len(plan.samples().t), len(robot.joint_names))
    assert jt.ctrl.shape[1] == len(robot.actuator_names)
    assert jt.com_residual < 1e-4  # place_com's tolerance is 1e-5 m; 10x margin
    hyp = [robot.tree.joint("LHipYawPitch"), robot.tree.joint("RHipYawPitch")]
    assert np.abs(jt.q[:, hyp]).max() == 0.0  # straight walking holds the shared motor at 0


@pytest.mark.parametrize(("name", "L", "T"), [("nao-rcss3d", 0.06, 0.6), ("nao-v5", 0.10, 0.6)])
def test_fixed_height_is_the_highest_with_the_margin(name, L, T):
    # the knee rule alone = the quintic gait's (motor_safe=False); the default motor-safe rule's
    # speed condition is tested in test_walking_motor_safe.py
    robot = get_robot(name)
    h = fixed_height(robot, L, T, motor_safe=False)

    def margin(height):
        plan = plan_walk(robot_gait(robot, L, T, motor_safe=False), FourierHeight.fixed(height, T), 10.0)
        try:
            return min_knee_flexion(robot, joint_targets(robot, plan).q)
        except Exception:
            return -1.0

    assert margin(h) >= FIXED_HEIGHT_KNEE_MARGIN
    # 2.5 bisection tolerances higher the rule is violated (or the walk is out of reach).
    assert margin(h + 2.5 * HEIGHT_TOLERANCE) < FIXED_HEIGHT_KNEE_MARGIN


def test_fixed_height_infeasible_message():
    # the standard swing pinned: with its own swing preset this speed is plannable
    standard = tuple(sorted(preset_fields("nao-v5", "standard").items()))
    with pytest.raises(Infeasible) as exc:
        fixed_height("nao-v5", 0.18, 0.4, gait_params=standard)
    assert str(exc.value).startswith("no fixed height between 0.181 and 0.261 m keeps the walk in "
                                     "reach, within the joint limits and the knees flexed by 0.3 rad "
                                     "at step length 0.18 m, period 0.4 s")
