"""The planned walk: trajectories answered by time, and all arrays at the control samples.

CoM quantities are defined at the control samples ``t_i = i dt`` (``i = 0 .. round(duration/dt)``)
and interpolated linearly between them. The horizontal CoM velocity and acceleration are the
central first and second differences of the solved positions, the same discretisation as the
pendulum equation, so Eq. 2 evaluated with :meth:`WalkPlan.com_acc` at a sample reproduces the ZMP
of the solve. Before ``t = 0`` the robot is taken to stand still. The vertical CoM quantities are
those of the height source. The ZMP reference, the feet and the support phase are analytic in time.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.gait.footsteps import SIDES, Footstep, Timeline
from zmpwalk.gait.params import StepSequence
from zmpwalk.gait.swing import FootMotion, foot_motion
from zmpwalk.gait.zmp import zmp_reference
from zmpwalk.validate import check_choice


@dataclass(frozen=True)
class WalkSamples:
    """Every planned quantity at the control samples (``N`` of them), world frame.

    Attributes:
        t: sample times ``(N,)`` [s], ``t[i] = i dt``.
        com_pos, com_vel, com_acc: CoM ``(N, 3)`` [m], [m/s], [m/s^2].
        zmp: ZMP reference ``(N, 2)`` [m].
        left_pos, right_pos: foot-frame origins ``(N, 3)`` [m].
        left_yaw, right_yaw: foot yaw ``(N,)`` [rad] (0: straight walking).
        left_pitch, right_pitch: foot pitch ``(N,)`` [rad] (> 0 toe down; 0 for flat feet;
            see :mod:`zmpwalk.gait.footroll`).
        support: support phase ``(N,)`` (:class:`~zmpwalk.gait.footsteps.Support` codes).
    """

    t: np.ndarray
    com_pos: np.ndarray
    com_vel: np.ndarray
    com_acc: np.ndarray
    zmp: np.ndarray
    left_pos: np.ndarray
    right_pos: np.ndarray
    left_yaw: np.ndarray
    right_yaw: np.ndarray
    support: np.ndarray
    left_pitch: np.ndarray
    right_pitch: np.ndarray


@dataclass(frozen=True)
class ResolveLog:
    """Continuity of the executed CoM at each re-solve (the first solve at t = 0 excluded).

    Attributes:
        t: re-solve times ``(K,)`` [s].
        pos_jump: new minus previous window's CoM at ``t`` ``(K, 2)`` [m].
        vel_jump: the same for the central-difference velocity ``(K, 2)`` [m/s].
    """

    t: np.ndarray
    pos_jump: np.ndarray
    vel_jump: np.ndarray


def plan_foot_motion(timeline: Timeline, side: str, t) -> FootMotion:
    """The planned motion of one foot from the timeline (swing profile, clearance, foot roll)."""
    p = timeline.params
    h = p.swing_height if timeline.swing_heights is None else timeline.swing_heights[side]
    ramp = p.swing_ramp if timeline.swing_ramps is None else timeline.swing_ramps[side]
    return foot_motion(timeline.feet[side], h, t, timeline.rolls[side], p.x_toe, p.x_heel, ramp)


class WalkPlan:
    """A planned walk (built by :func:`zmpwalk.gait.plan_walk`)."""

    def __init__(self, steps: StepSequence, timeline: Timeline, samples: WalkSamples,
                 resolves: ResolveLog) -> None:
        self.steps = steps
        self.params = steps.params
        self.timeline = timeline
        self._s = samples
        self.resolves = resolves

    @property
    def duration(self) -> float:
        """End of the walk [s]."""
        return self.timeline.duration

    @property
    def footsteps(self) -> tuple[Footstep, ...]:
        """Footholds in order: standing right and left, each step's landing, the closing one."""
        return self.timeline.footsteps

    def samples(self) -> WalkSamples:
        """All arrays at the control samples (read them, do not write)."""
        return self._s

    def _interp(self, t, arr: np.ndarray) -> np.ndarray:
        t = np.asarray(t, float)
        cols = [np.interp(t, self._s.t, arr[:, c]) for c in range(arr.shape[1])]
        return np.stack(cols, axis=-1)

    def com_pos(self, t) -> np.ndarray:
        """CoM position ``(..., 3)`` [m] at times ``t`` (shape ``...``) [s]."""
        return self._interp(t, self._s.com_pos)

    def com_vel(self, t) -> np.ndarray:
        """CoM velocity ``(..., 3)`` [m/s]."""
        return self._interp(t, self._s.com_vel)

    def com_acc(self, t) -> np.ndarray:
        """CoM acceleration ``(..., 3)`` [m/s^2]."""
        return self._interp(t, self._s.com_acc)

    def zmp(self, t) -> np.ndarray:
        """ZMP reference ``(..., 2)`` [m]."""
        return zmp_reference(self.timeline, t)

    def foot_motion(self, side: str, t) -> FootMotion:
        """Pose and rates of the foot ``side`` (``"left"``/``"right"``) at times ``t``."""
        check_choice("side", side, SIDES)
        return plan_foot_motion(self.timeline, side, t)

    def foot_pos(self, side: str, t) -> np.ndarray:
        """Foot-frame origin of ``side`` ``(..., 3)`` [m]."""
        return self.foot_motion(side, t).pos

    def foot_vel(self, side: str, t) -> np.ndarray:
        """Foot-frame origin velocity ``(..., 3)`` [m/s]."""
        return self.foot_motion(side, t).vel

    def foot_pitch(self, side: str, t) -> np.ndarray:
        """Foot pitch ``(...)`` [rad] (> 0 toe down)."""
        return self.foot_motion(side, t).pitch

    def foot_yaw(self, side: str, t) -> np.ndarray:
        """Foot yaw ``(...)`` [rad]; 0 for straight walking."""
        check_choice("side", side, SIDES)
        return np.zeros(np.shape(t))

    def support(self, t) -> np.ndarray:
        """Support phase code ``(...)`` (:class:`~zmpwalk.gait.footsteps.Support`)."""
        j, _ = self.timeline.support.locate(t)
        return self.timeline.support.code[j]
