"""Joint-target speed report against the motors' limits."""

import numpy as np

from zmpwalk.robot import get_robot
from zmpwalk.walking.speed import target_speed_report


def test_peak_ratio_joint_and_time_of_a_known_ramp():
    robot = get_robot("nao-v5")
    joints = list(robot.constants.ACTUATOR_JOINTS.values())
    k = joints.index("LKneePitch")
    limit = robot.constants.JOINTS["LKneePitch"].speed_limit
    t = np.arange(11) * 0.005
    ctrl = np.zeros((11, len(joints)))
    ctrl[6:, k] = 1.5 * limit * 0.005  # one 5 ms step at 1.5x the limit, starting at t = 25 ms
    rep = target_speed_report(robot, t, ctrl)
    assert rep.joint == "LKneePitch"
    assert rep.peak_ratio == np.float64(1.5) or abs(rep.peak_ratio - 1.5) < 1e-12
    assert abs(rep.t - 0.025) < 1e-12
    assert rep.over_samples == 1
    assert rep.per_joint["RKneePitch"] == 0.0
    ctrl[6:, k] *= 0.5  # 0.75x: under the limit
    assert target_speed_report(robot, t, ctrl).over_samples == 0
