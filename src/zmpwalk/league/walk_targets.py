"""The walk an agent follows: the same planner and whole-body IK as ``zmpwalk walk`` (pure NumPy).

A constant-speed walk is a :class:`zmpwalk.walking.WalkSpec` through
:func:`zmpwalk.walking.prepare_walk`, the one chain every simulated walk takes, with the height
``fixed`` (the baseline fixed height), ``rule`` (the reach rule), ``learned`` (the learned-height
model) or given Fourier terms;
a schedule goes through :func:`zmpwalk.schedule.plan_schedule` (the CPG heights). The result is
sampled at the planner's 5 ms; :meth:`WalkTargets.at` interpolates it at any time.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.errors import Infeasible, InvalidParameter, Unreachable, ZmpWalkError
from zmpwalk.gait import WalkPlan
from zmpwalk.robot import get_robot
from zmpwalk.walking import JointTargets, WalkSpec, joint_targets, prepare_walk


@dataclass(frozen=True)
class WalkTargets:
    """Joint targets of a planned walk.

    Attributes:
        t: (N,) sample times [s] from the plan's start. ctrl: (N, J) joint targets [rad], joints
        in the robot's actuator order. plan: the planned walk. height_m: (5,) Fourier terms of
        the (first) speed. height_rule: ``fixed``, ``rule``, ``learned`` or ``given``. height_model: the
        learned model's spec or None. commanded_distance_m: planned travel of the feet midpoint.
        schedule: the scheduled plan (None for a constant speed). spec: the walk's
        description for the simulator (robot, duration). targets: the IK targets.
    """

    t: np.ndarray
    ctrl: np.ndarray
    plan: WalkPlan
    height_m: tuple[float, ...]
    height_rule: str
    height_model: str | None
    commanded_distance_m: float
    schedule: object = None
    spec: WalkSpec | None = None
    targets: JointTargets | None = None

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


def constant_walk(robot_name: str, step_length: float, step_period: float, height="fixed",
                  duration: float = 10.0) -> WalkTargets:
    """A straight walk at one speed; ``height`` is ``"fixed"``, ``"rule"``, ``"learned"`` or 5
    values [m], as in ``zmpwalk walk``: ``fixed`` is the baseline fixed height
    (:func:`zmpwalk.sim.baseline_height.baseline_height`, the highest 2 mm step at or below the
    reach rule whose walk stays up in our simulator), ``rule`` the reach rule itself.

    Goes through :func:`zmpwalk.walking.prepare_walk` (multi-body ZMP correction on, the
    default), the path of every simulated walk.
    """
    WalkSpec(robot_name, step_length, step_period, duration=duration)  # ranges, named
    model = None
    try:
        if isinstance(height, str) and height == "fixed":
            from zmpwalk.sim.baseline_height import baseline_height

            base = baseline_height(WalkSpec(robot_name, step_length, step_period, None, duration),
                                   nthread=2)
            vec, rule = (base.height, 0.0, 0.0, 0.0, 0.0), "fixed"
        elif isinstance(height, str) and height == "rule":
            vec, rule = None, "rule"
        elif isinstance(height, str) and height == "learned":
            from zmpwalk.generalize import load_model

            m = load_model(robot_name)
            vec, rule, model = tuple(m.predict(step_length, step_period, duration=duration)), \
                "learned", m.spec
        else:
            vec, rule = tuple(np.asarray(height, float).ravel()), "given"
        spec = WalkSpec(robot_name, step_length, step_period, vec, duration)
        pw = prepare_walk(spec)
    except (Unreachable, Infeasible) as exc:
        raise ZmpWalkError(f"cannot plan {robot_name} at {step_length:g} m / "
                           f"{step_period:g} s: {exc}") from None
    return WalkTargets(pw.targets.t, pw.targets.ctrl, pw.plan,
                       tuple(float(v) for v in pw.height), rule, model, _commanded(pw.plan),
                       spec=spec, targets=pw.targets)


def scheduled_walk(robot_name: str, commands, duration: float, height: str = "learned"
                   ) -> WalkTargets:
    """A walk whose speed command changes (:func:`zmpwalk.schedule.plan_schedule`)."""
    from zmpwalk.schedule import plan_schedule

    if height not in ("learned", "fixed"):
        raise InvalidParameter("--schedule takes --height learned or fixed; expected no "
                               "Fourier coefficients (each speed has its own)")
    try:
        sp = plan_schedule(robot_name, commands, duration, height)
        jt = joint_targets(get_robot(robot_name), sp.plan)
    except (Unreachable, Infeasible) as exc:
        raise ZmpWalkError(f"cannot plan {robot_name} on the schedule: {exc}") from None
    last = sp.commands[-1]
    spec = WalkSpec(robot_name, last.step_length, last.step_period, tuple(sp.heights[-1]),
                    duration)  # robot and duration for the simulator (as run_schedule does)
    return WalkTargets(jt.t, jt.ctrl, sp.plan, tuple(float(v) for v in sp.heights[0]), height,
                       sp.model, _commanded(sp.plan), sp, spec, jt)
