"""The one chain from a constant-speed walk to joint targets: gait -> steps -> height -> plan -> IK.

Every caller that needs the plan or the joint targets of a straight walk (the simulator, the
fixed-height rule, the CMA-ES search box, the learned-height reach guard) goes through
:func:`plan_speed` and :func:`plan_and_targets`, so they all plan the same walk: the robot's gait
(:func:`~zmpwalk.walking.gait_setup.robot_gait`), as many steps as fit in ``duration``, the Fourier
height phase-locked to the first step and faded in and out around the steps
(:func:`~zmpwalk.walking.targets.walk_height`), the receding-window planner, the whole-body IK.
Spec-level entry points (a :class:`~zmpwalk.walking.spec.WalkSpec`, the fixed-height rule resolved)
are in :mod:`zmpwalk.walking.walk`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.errors import Infeasible, Unreachable
from zmpwalk.gait import WalkPlan, build_timeline, plan_walk
from zmpwalk.robot import Robot
from zmpwalk.walking.gait_setup import MOTOR_SAFE_DEFAULT, robot_gait
from zmpwalk.walking.multibody import MultibodyCorrection, correct_plan
from zmpwalk.walking.targets import JointTargets, joint_targets, walk_height


@dataclass(frozen=True)
class PlannedWalk:
    """A planned walk and its joint targets (see :func:`plan_and_targets`); ``correction`` is the
    multi-body ZMP correction's record when it was applied (else None)."""

    plan: WalkPlan
    targets: JointTargets
    correction: MultibodyCorrection | None = None


def targets_for(robot: Robot, plan: WalkPlan, multibody: bool) -> PlannedWalk:
    """Joint targets of ``plan``; with ``multibody`` the plan is first corrected so that its
    whole-body ZMP follows the reference (:func:`~zmpwalk.walking.multibody.correct_plan`)."""
    if not multibody:
        return PlannedWalk(plan, joint_targets(robot, plan))
    c = correct_plan(robot, plan)
    return PlannedWalk(c.plan, c.targets, c)


def plan_speed(robot: Robot, step_length: float, step_period: float, terms,
               duration: float, foot_roll: bool | None = None, motor_safe: bool = MOTOR_SAFE_DEFAULT,
               gait_params=()) -> WalkPlan:
    """The planned walk of ``robot`` at ``step_length`` [m] per ``step_period`` [s] with the
    Fourier height ``terms = (C, b1, b2, a1, a2)`` [m], from standing to standing in ``duration`` [s];
    ``foot_roll`` and ``motor_safe`` as in :func:`~zmpwalk.walking.gait_setup.robot_gait`;
    ``gait_params``: ``(name, value)`` pairs replacing GaitParams fields (``WalkSpec.gait_params``).

    Raises:
        InvalidParameter: a malformed walk (e.g. too short for one step).
        Infeasible: a height with ``z <= 0`` or ``g + zdd <= 0``.
    """
    gait = robot_gait(robot, step_length, step_period, foot_roll, motor_safe, **dict(gait_params))
    seq = gait.steps_for(duration)
    last_landing = build_timeline(seq, duration).footsteps[-1].t_land
    height = walk_height(np.asarray(terms, float), step_period, gait.first_step_time, last_landing)
    return plan_walk(seq, height, duration)


def plan_and_targets(robot: Robot, step_length: float, step_period: float, terms,
                     duration: float, multibody: bool = False,
                     foot_roll: bool | None = None, motor_safe: bool = MOTOR_SAFE_DEFAULT,
                     gait_params=()) -> PlannedWalk:
    """:func:`plan_speed` and the whole-body IK of every control sample (:func:`targets_for`).

    ``multibody`` False (the default here) is the pendulum plan: the reach checks (the
    fixed-height rule, :func:`in_reach`) use it; a walk's episode follows
    :attr:`~zmpwalk.walking.WalkSpec.multibody` (:func:`~zmpwalk.walking.prepare_walk`).
    ``foot_roll``, ``motor_safe`` and ``gait_params`` as in :func:`plan_speed`.

    Raises:
        Unreachable: a foot target out of reach or a joint limit violated.
        Infeasible: an infeasible height or a CoM placement that did not converge.
    """
    return targets_for(robot, plan_speed(robot, step_length, step_period, terms, duration, foot_roll,
                                         motor_safe, gait_params), multibody)


def in_reach(robot: Robot, step_length: float, step_period: float, terms,
             duration: float) -> bool:
    """Whether the walk plans and every sample's whole-body IK is in reach (an episode's checks,
    without the simulation); ``False`` on :class:`Infeasible` or :class:`Unreachable`.

    Raises:
        InvalidParameter: the walk itself is malformed.
    """
    try:
        plan_and_targets(robot, step_length, step_period, terms, duration)
    except (Infeasible, Unreachable):
        return False
    return True
