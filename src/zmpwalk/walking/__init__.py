"""From a walk command to joint targets for a given robot: planner + whole-body IK (pure NumPy).

This package joins :mod:`zmpwalk.gait` and :mod:`zmpwalk.robot`; it never imports MuJoCo, so
everything up to the joint targets can be tested and reused without a simulator.
"""

from zmpwalk.walking.gait_setup import robot_gait
from zmpwalk.walking.height_rule import FIXED_HEIGHT_KNEE_MARGIN, fixed_height, min_knee_flexion
from zmpwalk.walking.targets import JointTargets, joint_targets, walk_height

__all__ = [
    "FIXED_HEIGHT_KNEE_MARGIN",
    "JointTargets",
    "fixed_height",
    "joint_targets",
    "min_knee_flexion",
    "robot_gait",
    "walk_height",
]
