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
from zmpwalk.walking.gait_setup import robot_gait
from zmpwalk.walking.targets import JointTargets, joint_targets, walk_height


@dataclass(frozen=True)
class PlannedWalk:
    """A planned walk and its joint targets (see :func:`plan_and_targets`)."""

    plan: WalkPlan
    targets: JointTargets


def plan_speed(robot: Robot, step_length: float, step_period: float, terms,
               duration: float) -> WalkPlan:
    """The planned walk of ``robot`` at ``step_length`` [m] per ``step_period`` [s] with the
    Fourier height ``terms = (C, b1, b2, a1, a2)`` [m], from standing to standing in ``duration`` [s].

    Raises:
        InvalidParameter: a malformed walk (e.g. too short for one step).
        Infeasible: a height with ``z <= 0`` or ``g + zdd <= 0``.
    """
    gait = robot_gait(robot, step_length, step_period)
    seq = gait.steps_for(duration)
    last_landing = build_timeline(seq, duration).footsteps[-1].t_land
    height = walk_height(np.asarray(terms, float), step_period, gait.first_step_time, last_landing)
    return plan_walk(seq, height, duration)


def plan_and_targets(robot: Robot, step_length: float, step_period: float, terms,
                     duration: float) -> PlannedWalk:
    """:func:`plan_speed` and the whole-body IK of every control sample.

    Raises:
        Unreachable: a foot target out of reach or a joint limit violated.
        Infeasible: an infeasible height or a CoM placement that did not converge.
    """
    plan = plan_speed(robot, step_length, step_period, terms, duration)
    return PlannedWalk(plan, joint_targets(robot, plan))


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
