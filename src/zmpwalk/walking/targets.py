"""Joint targets of a planned walk: whole-body CoM placement and leg IK at every control sample.

For every control sample the planner gives the whole-body CoM and both foot poses; the robot
package finds the torso position that puts the model's real CoM there (torso upright, head and arms
in the fixed pose) and the leg angles that put the feet on their targets (full foot pose: position,
yaw and the toe-off / heel-strike pitch). Straight walking keeps the feet parallel to the torso in
yaw, so the shared HipYawPitch motor of the NAO V5 is held at 0; a pitched foot changes only the
sole normal, which the fixed-yaw-pitch IK reaches exactly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.gait import FourierHeight, WalkPlan
from zmpwalk.gait.envelope import FadedHeight
from zmpwalk.robot import Robot, place_com, rot_z
from zmpwalk.robot.kinematics import axis_rotation

#: Fade-in of the height oscillation before the first step, and fade-out after the last [s].
HEIGHT_FADE_DURATION = 0.5


@dataclass(frozen=True)
class JointTargets:
    """Joint-space targets at the control samples.

    Attributes:
        t: (N,) sample times [s] (the plan's).
        q: (N, J) all hinge angles [rad] in qpos order.
        ctrl: (N, U) actuator targets [rad] in ctrl order.
        p_world_torso: (N, 3) torso positions [m].
        com_residual: largest whole-body CoM placement error over the samples [m].
    """

    t: np.ndarray
    q: np.ndarray
    ctrl: np.ndarray
    p_world_torso: np.ndarray
    com_residual: float


def walk_height(vec, step_period: float, first_step_time: float, last_step_time: float):
    """The height source of a walk: the Fourier series ``vec = (C, b1, b2, a1, a2)`` [m], its time
    origin at the first step, faded in over the :data:`HEIGHT_FADE_DURATION` before the first
    step and out over the same time after the last, so the CoM is still when standing.
    """
    base = FourierHeight.from_vector(vec, step_period, t0=first_step_time)
    if not np.any(base.as_vector()[1:]):
        return base
    f = HEIGHT_FADE_DURATION
    return FadedHeight(base, first_step_time - f, first_step_time, last_step_time,
                       last_step_time + f)


def foot_rotations(yaw: np.ndarray, pitch: np.ndarray) -> np.ndarray:
    """Foot orientations ``Rz(yaw) Ry(pitch)`` (N, 3, 3) from yaw and pitch (N,) [rad]."""
    return rot_z(np.asarray(yaw, float)) @ axis_rotation(np.array([0.0, 1.0, 0.0]), np.asarray(pitch, float))


def joint_targets(robot: Robot, plan: WalkPlan, com_tol: float = 1e-5,
                  p_torso_guess=None) -> JointTargets:
    """Targets for ``robot`` following ``plan`` (vectorised over all samples).

    ``com_tol`` [m]: CoM placement tolerance (:func:`~zmpwalk.robot.place_com`); the multi-body
    ZMP correction asks for 1e-8 m, since its ZMP differentiates the placed CoM twice.
    ``p_torso_guess`` (N, 3) [m]: first guess of the torso positions for the placement (the
    correction passes its previous iterate's, moved); the targets are the same to ``com_tol``.

    Raises:
        Unreachable: a foot target out of the leg's reach (``.distance`` says by how much) or a
            joint limit violated.
        Infeasible: the CoM placement did not converge.
    """
    s = plan.samples()
    n = len(s.t)
    R_l = foot_rotations(s.left_yaw, s.left_pitch)
    R_r = foot_rotations(s.right_yaw, s.right_pitch)
    hyp = np.zeros(n) if robot.shared_hip_yaw_pitch else None
    pl = place_com(robot, s.com_pos, s.left_pos, R_l, s.right_pos, R_r, hip_yaw_pitch=hyp, tol=com_tol,
                   p_torso_guess=p_torso_guess)
    return JointTargets(
        t=s.t,
        q=pl.q,
        ctrl=robot.ctrl_from_q(pl.q),
        p_world_torso=pl.p_world_torso,
        com_residual=float(np.max(pl.residual)),
    )
