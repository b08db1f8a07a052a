"""walking: the motor-safe gait (cruise swing + the fixed-height rule's speed condition), the default.

``motor_safe=True`` (the default, ``gait_setup.MOTOR_SAFE_DEFAULT``) switches both on;
``motor_safe=False`` is the quintic swing with the knee-only rule (``zmpwalk walk --gait quintic``).
"""

import math

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait import FourierHeight, plan_walk
from zmpwalk.robot import get_robot
from zmpwalk.walking import (
    FIXED_HEIGHT_KNEE_MARGIN,
    WalkSpec,
    fixed_height,
    joint_targets,
    min_knee_flexion,
    robot_gait,
)
from zmpwalk.walking.gait_setup import SWING_RAMP
from zmpwalk.walking.height_rule import HEIGHT_TOLERANCE, SPEED_LIMIT_FRACTION
from zmpwalk.walking.speed import target_speed_report


def _rule_terms(robot, L, T, height, motor_safe):
    """(knee margin [rad], peak target speed / limit [-]) of the walk at ``height``."""
    plan = plan_walk(robot_gait(robot, L, T, motor_safe=motor_safe), FourierHeight.fixed(height, T), 10.0)
    try:
        tg = joint_targets(robot, plan)
    except Exception:
        return -1.0, np.inf
    return min_knee_flexion(robot, tg.q), target_speed_report(robot, tg.t, tg.ctrl).peak_ratio


@pytest.mark.parametrize("name", ["nao-v5", "nao-rcss3d"])
def test_default_gait_is_the_cruise_swing_and_quintic_the_smoothstep(name):
    robot = get_robot(name)
    assert robot_gait(robot, 0.10, 0.6).swing_ramp == SWING_RAMP[name] > 0.0
    assert robot_gait(robot, 0.10, 0.6, motor_safe=True).swing_ramp == SWING_RAMP[name]
    assert robot_gait(robot, 0.10, 0.6, motor_safe=False).swing_ramp == 0.0


def test_default_rule_is_the_speed_keeping_rule_and_quintic_the_knee_rule():
    # the default is motor_safe's rule (the same cached search)
    assert fixed_height("nao-v5", 0.10, 0.6) == fixed_height("nao-v5", 0.10, 0.6, motor_safe=True,
                                                           speed_limit_fraction=SPEED_LIMIT_FRACTION)
    # speed_limit_fraction None without motor_safe = inf: the knee rule alone
    assert fixed_height("nao-v5", 0.10, 0.6, motor_safe=False) == fixed_height(
        "nao-v5", 0.10, 0.6, motor_safe=False, speed_limit_fraction=math.inf)


@pytest.mark.parametrize(("name", "L", "T"), [("nao-rcss3d", 0.06, 0.6), ("nao-v5", 0.10, 0.6)])
def test_motor_safe_height_is_the_highest_with_the_margin_and_the_speeds(name, L, T):
    robot = get_robot(name)
    h = fixed_height(robot, L, T, motor_safe=True)
    knee, speed = _rule_terms(robot, L, T, h, True)
    assert knee >= FIXED_HEIGHT_KNEE_MARGIN and speed <= SPEED_LIMIT_FRACTION
    # 2.5 bisection tolerances higher the rule is violated (or the walk is out of reach).
    knee, speed = _rule_terms(robot, L, T, h + 2.5 * HEIGHT_TOLERANCE, True)
    assert knee < FIXED_HEIGHT_KNEE_MARGIN or speed > SPEED_LIMIT_FRACTION


def test_speed_condition_lowers_the_height_where_the_motors_bind():
    robot = get_robot("nao-v5")
    knee_only = fixed_height(robot, 0.10, 0.6, motor_safe=True, speed_limit_fraction=math.inf)
    assert _rule_terms(robot, 0.10, 0.6, knee_only, True)[0] >= FIXED_HEIGHT_KNEE_MARGIN
    assert _rule_terms(robot, 0.10, 0.6, knee_only + 2.5 * HEIGHT_TOLERANCE, True)[0] < FIXED_HEIGHT_KNEE_MARGIN
    # here the motors bind first: the speed-keeping height is lower
    assert fixed_height(robot, 0.10, 0.6, motor_safe=True) < knee_only - HEIGHT_TOLERANCE


def test_walkspec_motor_safe_validated():
    assert WalkSpec("nao-v5", 0.1, 0.6).motor_safe is True
    assert WalkSpec("nao-v5", 0.1, 0.6, motor_safe=False).motor_safe is False
    with pytest.raises(InvalidParameter, match="motor_safe"):
        WalkSpec("nao-v5", 0.1, 0.6, motor_safe="yes")
