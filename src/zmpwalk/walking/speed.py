"""Joint-target speeds of a planned walk against the motors' speed limits (pure NumPy).

The servo (:mod:`zmpwalk.sim.servo`) moves each target linearly between control samples, so the
speed a motor is asked for is the first difference of the targets over the control period. A
position actuator cannot enforce a speed limit; the servo clips the targets that exceed it, which
makes the joint lag its plan. This module measures the planned speeds *before* that clip:
``peak_ratio <= 1`` means no joint target is ever faster than its motor.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.robot import Robot


@dataclass(frozen=True)
class SpeedReport:
    """Peak joint-target speeds of a walk.

    Attributes:
        peak_ratio: the largest target speed over its limit, all actuated joints and samples [-].
        joint: the joint where it occurs.
        t: when it occurs [s] (the start of the control interval).
        per_joint: peak speed over the limit for every actuated joint [-].
        over_samples: (sample, joint) pairs above the limit [-].
    """

    peak_ratio: float
    joint: str
    t: float
    per_joint: dict[str, float]
    over_samples: int

    def as_dict(self) -> dict:
        return {"peak_ratio": self.peak_ratio, "joint": self.joint, "t_s": self.t,
                "over_samples": self.over_samples, "per_joint": dict(self.per_joint)}


def target_speed_report(robot: Robot, t: np.ndarray, ctrl: np.ndarray) -> SpeedReport:
    """Speeds of the actuator targets ``ctrl (N, U)`` [rad] at times ``t (N,)`` [s] over the limits.

    Raises nothing for N < 2 (a ratio of 0: a single sample asks for no motion).
    """
    c = robot.constants
    joints = list(c.ACTUATOR_JOINTS.values())
    limits = np.array([c.JOINTS[j].speed_limit for j in joints])
    t = np.asarray(t, float)
    ctrl = np.asarray(ctrl, float)
    if len(t) < 2:
        return SpeedReport(0.0, joints[0], float(t[0]) if len(t) else 0.0, {j: 0.0 for j in joints}, 0)
    ratio = np.abs(np.diff(ctrl, axis=0)) / np.diff(t)[:, None] / limits
    i, j = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
    per = ratio.max(axis=0)
    return SpeedReport(float(ratio[i, j]), joints[j], float(t[i]),
                       {n: float(v) for n, v in zip(joints, per, strict=True)},
                       int((ratio > 1.0).sum()))
