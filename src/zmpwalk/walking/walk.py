"""A :class:`~zmpwalk.walking.spec.WalkSpec` turned into its plan and joint targets.

:func:`prepare_walk` is the one way from a walk's description to what a simulator needs to
follow it (the planned walk and the joint targets at every control sample); :func:`height_terms`
resolves ``height=None`` to the fixed-height rule. ``zmpwalk.sim`` takes the result and only
simulates (before issue 14 this lived in ``zmpwalk.sim.episode.prepare`` and
``EpisodeSpec.height_vector``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.gait import WalkPlan
from zmpwalk.robot import get_robot
from zmpwalk.walking.chain import plan_and_targets, plan_speed
from zmpwalk.walking.height_rule import fixed_height
from zmpwalk.walking.multibody import MultibodyCorrection
from zmpwalk.walking.spec import WalkSpec
from zmpwalk.walking.targets import JointTargets


@dataclass(frozen=True)
class PreparedWalk:
    """A walk ready to be followed.

    Attributes:
        spec: its description. height: the Fourier terms ``(C, b1, b2, a1, a2)`` [m] it uses
            (the rule's when ``spec.height`` is None). plan: the planned walk. targets: the joint
            targets at the plan's control samples. correction: the multi-body ZMP correction's
            record (None when ``spec.multibody`` is False).
    """

    spec: WalkSpec
    height: np.ndarray
    plan: WalkPlan
    targets: JointTargets
    correction: MultibodyCorrection | None = None


def height_terms(spec: WalkSpec) -> np.ndarray:
    """``(C, b1, b2, a1, a2)`` [m] of the walk: ``spec.height``, or the fixed-height rule's
    ``(C_rule, 0, 0, 0, 0)`` when it is None.

    Raises:
        Infeasible: no fixed height keeps the walk in reach (rule only).
    """
    if spec.height is not None:
        return np.array(spec.height)
    C = fixed_height(spec.robot, spec.step_length, spec.step_period, spec.duration,
                     foot_roll=spec.foot_roll, motor_safe=spec.motor_safe,
                     gait_params=spec.gait_params, multibody=spec.multibody)
    return np.array([C, 0.0, 0.0, 0.0, 0.0])


def plan_spec(spec: WalkSpec) -> WalkPlan:
    """The planned walk of ``spec`` (no IK; raises InvalidParameter / Infeasible)."""
    return plan_speed(get_robot(spec.robot), spec.step_length, spec.step_period,
                      height_terms(spec), spec.duration, spec.foot_roll, spec.motor_safe,
                      spec.gait_params)


def prepare_walk(spec: WalkSpec) -> PreparedWalk:
    """Plan and joint targets of ``spec``.

    Raises:
        Infeasible: no fixed-height rule, an infeasible height, or a CoM placement that failed.
        Unreachable: a foot target out of reach or a joint limit violated.
    """
    height = height_terms(spec)
    walk = plan_and_targets(get_robot(spec.robot), spec.step_length, spec.step_period, height,
                            spec.duration, spec.multibody, spec.foot_roll, spec.motor_safe,
                            spec.gait_params)
    return PreparedWalk(spec, height, walk.plan, walk.targets, walk.correction)
