"""The walk an agent follows: the same planner and whole-body IK as ``zmpwalk walk`` (pure NumPy).

A constant-speed walk uses the robot's gait (:func:`zmpwalk.walking.robot_gait`), the height
``fixed`` (the fixed-height rule), ``learned`` (the learned-height model) or given Fourier terms,
the planner and :func:`zmpwalk.walking.joint_targets`, exactly as the episode runner does; a
schedule goes through :func:`zmpwalk.schedule.plan_schedule` (the CPG heights). The result is
sampled at the planner's 5 ms; :meth:`WalkTargets.at` interpolates it at any time.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.errors import Infeasible, InvalidParameter, Unreachable, ZmpWalkError
from zmpwalk.gait import WalkPlan, build_timeline, plan_walk
from zmpwalk.gait.params import STEP_LENGTH_RANGE, STEP_PERIOD_RANGE
from zmpwalk.robot import get_robot
from zmpwalk.validate import check_range
from zmpwalk.walking import fixed_height, joint_targets, robot_gait, walk_height


@dataclass(frozen=True)
class WalkTargets:
    """Joint targets of a planned walk.

    Attributes:
        t: (N,) sample times [s] from the plan's start. ctrl: (N, J) joint targets [rad], joints
        in the robot's actuator order. plan: the planned walk. height_m: (5,) Fourier terms of
        the (first) speed. height_rule: ``fixed``, ``learned`` or ``given``. height_model: the
        learned model's spec or None. commanded_distance_m: planned travel of the feet midpoint.
        schedule: the scheduled plan (None for a constant speed).
    """

    t: np.ndarray
    ctrl: np.ndarray
    plan: WalkPlan
    height_m: tuple[float, ...]
    height_rule: str
    height_model: str | None
    commanded_distance_m: float
    schedule: object = None

    @property
    def duration(self) -> float:
        return float(self.t[-1])

    def at(self, t: float) -> np.ndarray:
        """Targets (J,) [rad] at time ``t`` [s] (linear between samples, held outside)."""
        i = np.clip(np.searchsorted(self.t, t) - 1, 0, len(self.t) - 2)
        w = float(np.clip((t - self.t[i]) / (self.t[i + 1] - self.t[i]), 0.0, 1.0))
        return (1.0 - w) * self.ctrl[i] + w * self.ctrl[i + 1]

    def velocity(self, t0: float, t1: float) -> np.ndarray:
        """Mean target speed (J,) over ``[t0, t1]`` [rad/s]."""
        return (self.at(t1) - self.at(t0)) / (t1 - t0)


def _commanded(plan: WalkPlan) -> float:
    s = plan.samples()
    return float(0.5 * (s.left_pos[-1, 0] + s.right_pos[-1, 0])
                 - 0.5 * (s.left_pos[0, 0] + s.right_pos[0, 0]))


def _targets(robot_name: str, plan: WalkPlan, height, rule: str, model, schedule=None):
    try:
        jt = joint_targets(get_robot(robot_name), plan)
    except (Unreachable, Infeasible) as exc:
        raise ZmpWalkError(f"cannot plan {robot_name}: {exc}") from None
    return WalkTargets(jt.t, jt.ctrl, plan, tuple(float(v) for v in height), rule, model,
                       _commanded(plan), schedule)


def constant_walk(robot_name: str, step_length: float, step_period: float, height="fixed",
                  duration: float = 10.0) -> WalkTargets:
    """A straight walk at one speed; ``height`` is ``"fixed"``, ``"learned"`` or 5 values [m]."""
    check_range("step_length", step_length, *STEP_LENGTH_RANGE, "m")
    check_range("step_period", step_period, *STEP_PERIOD_RANGE, "s")
    check_range("duration", duration, 2.0, 120.0, "s")
    model = None
    try:
        if isinstance(height, str) and height == "fixed":
            vec, rule = np.array([fixed_height(robot_name, step_length, step_period, duration),
                                  0, 0, 0, 0], float), "fixed"
        elif isinstance(height, str) and height == "learned":
            from zmpwalk.generalize import load_model

            m = load_model(robot_name)
            vec, rule, model = np.asarray(m.predict(step_length, step_period, duration=duration),
                                          float), "learned", m.spec
        else:
            vec, rule = np.asarray(height, float).ravel(), "given"
            if vec.shape != (5,) or not np.isfinite(vec).all():
                raise InvalidParameter(f"height {height!r}: expected 5 finite values C,b1,b2,a1,a2 [m]")
        gait = robot_gait(get_robot(robot_name), step_length, step_period)
        seq = gait.steps_for(duration)
        timeline = build_timeline(seq, duration)
        src = walk_height(vec, step_period, gait.first_step_time, timeline.footsteps[-1].t_land)
        plan = plan_walk(seq, src, duration)
    except (Unreachable, Infeasible) as exc:
        raise ZmpWalkError(f"cannot plan {robot_name} at {step_length:g} m / "
                           f"{step_period:g} s: {exc}") from None
    return _targets(robot_name, plan, vec, rule, model)


def scheduled_walk(robot_name: str, commands, duration: float, height: str = "learned"
                   ) -> WalkTargets:
    """A walk whose speed command changes (:func:`zmpwalk.schedule.plan_schedule`)."""
    from zmpwalk.schedule import plan_schedule

    if height not in ("learned", "fixed"):
        raise InvalidParameter("--schedule takes --height learned or fixed; expected no "
                               "Fourier coefficients (each speed has its own)")
    try:
        sp = plan_schedule(robot_name, commands, duration, height)
    except (Unreachable, Infeasible) as exc:
        raise ZmpWalkError(f"cannot plan {robot_name} on the schedule: {exc}") from None
    return _targets(robot_name, sp.plan, sp.heights[0], height, sp.model, sp)
