"""From a walk's description to joint targets for a given robot: planner + whole-body IK (pure NumPy).

This package joins :mod:`zmpwalk.gait` and :mod:`zmpwalk.robot`; it never imports MuJoCo, so
everything up to the joint targets can be tested and reused without a simulator.

* :class:`WalkSpec` (:mod:`~zmpwalk.walking.spec`): the description of a walk;
* :func:`prepare_walk` (:mod:`~zmpwalk.walking.walk`): its plan and joint targets, the one path
  every simulation takes; :func:`height_terms`: its height, the fixed-height rule resolved;
* :mod:`~zmpwalk.walking.chain`: the same chain by parts (robot, speed, height terms), for the
  fixed-height rule and the reach checks of ``learn`` and ``generalize``;
* :func:`fixed_height` (:mod:`~zmpwalk.walking.height_rule`): the fixed walking height rule;
* :mod:`~zmpwalk.walking.multibody`: the multi-body ZMP correction of a plan (on by default,
  :attr:`WalkSpec.multibody`).
"""

from zmpwalk.walking.chain import PlannedWalk, in_reach, plan_and_targets, plan_speed, targets_for
from zmpwalk.walking.gait_setup import robot_gait
from zmpwalk.walking.height_rule import FIXED_HEIGHT_KNEE_MARGIN, fixed_height, min_knee_flexion
from zmpwalk.walking.spec import DURATION_RANGE, WalkSpec
from zmpwalk.walking.targets import JointTargets, joint_targets, walk_height
from zmpwalk.walking.walk import PreparedWalk, height_terms, plan_spec, prepare_walk

__all__ = [
    "DURATION_RANGE",
    "FIXED_HEIGHT_KNEE_MARGIN",
    "JointTargets",
    "PlannedWalk",
    "PreparedWalk",
    "WalkSpec",
    "fixed_height",
    "height_terms",
    "in_reach",
    "joint_targets",
    "min_knee_flexion",
    "plan_and_targets",
    "plan_speed",
    "plan_spec",
    "prepare_walk",
    "robot_gait",
    "targets_for",
    "walk_height",
]
