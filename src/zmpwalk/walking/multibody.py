"""Multi-body ZMP correction of a planned walk (Kajita et al. 2003 two-stage scheme; DESIGN 3.6).

The pendulum plan puts the whole-body CoM where the ZMP reference asks, but the legs' swing and
the arms carry angular momentum about the CoM that the pendulum ignores, so the ZMP of the planned
whole-body motion ``p_mb`` (:func:`zmpwalk.robot.momentum.multibody_zmp` of the IK joint
trajectories) misses the reference ``p_ref`` by 5-37 mm RMS (max 12-78 mm) on the paper's grid.
Second stage, iterated::

    e_k = p_ref - p_mb(c_k);   solve the pendulum for dc with reference e_k;   c_{k+1} = c_k + dc

The pendulum solve (:func:`zmpwalk.gait.solve_com`, the planner's own discretisation) runs over
the whole walk at once with ``dc = 0`` pinned at both ends, where the robot stands; the vertical
CoM is unchanged. Each iteration redoes the whole-body IK (:func:`joint_targets`, CoM placed to
:data:`COM_TOLERANCE`). Errors are taken over the interior samples (the two end samples are the
solve's pinned boundary, where the differences see the motion before and after the plan).

**Response height.** Moving the CoM by ``dc`` with the feet fixed moves the torso by about
``J^-1 dc`` (:func:`~zmpwalk.robot.place_com`'s CoM/torso Jacobian, ``J^-1`` about 1.25 I on both
NAOs): the upper body swings further than the CoM and the legs less, which adds angular momentum
about the CoM, so the whole-body ZMP answers ``dc`` like a pendulum about 25 % taller. A plain
pendulum solve therefore corrects only about 2/3 of the error per iteration (measured: 29 -> 11 ->
3.5 -> 1.0 mm at nao-v5 0.10 m / 0.6 s). The solve here uses the height ``kappa z`` per axis:
``kappa`` starts at the Jacobian's diagonal and, after the first iteration, is the least-squares fit
of the measured response ``p_mb(c + dc) - p_mb(c) = dc - kappa z ddc / (g + zdd)`` (a secant
step). Measured on the paper's grid: the first iteration shrinks the max error 5-17x, the next
ones 12-27x (nao-v5 0.10 m / 0.6 s: 29.0 -> 3.6 -> 0.14 mm), 2-3 iterations to 0.5 mm.

The iteration stops when ``max |e_k|`` is below ``tol`` (default :data:`ZMP_TOLERANCE`) or after
``max_iter`` corrections, or when an iteration fails to reduce the error (``converged`` False).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from zmpwalk.gait import WalkPlan, solve_com
from zmpwalk.robot import Robot
from zmpwalk.robot.momentum import multibody_zmp_fast
from zmpwalk.robot.whole_body import jacobian_inverse
from zmpwalk.validate import check_range
from zmpwalk.walking.targets import JointTargets, joint_targets

#: Default stopping tolerance of the correction: max |p_ref - p_mb| over the walk [m].
ZMP_TOLERANCE = 5e-4
#: CoM placement tolerance of the IK inside the correction [m]: the ZMP takes the placed CoM's
#: second difference, so a residual r shows as up to ~4 r z / (g dt^2) of ZMP (1e-5 m: 4 mm).
COM_TOLERANCE = 1e-8
#: Default iteration limit.
MAX_ITERATIONS = 6


@dataclass(frozen=True)
class MultibodyCorrection:
    """Result of :func:`correct_plan`.

    Attributes:
        plan: the corrected plan (CoM horizontal trajectory shifted; all else as planned).
        targets: its joint targets.
        zmp_before: (N, 2) whole-body ZMP of the uncorrected plan [m].
        zmp_after: (N, 2) whole-body ZMP of the corrected plan [m].
        max_error: max |p_ref - p_mb| [m] before and after each iteration.
        rms_error: the RMS of |p_ref - p_mb| [m], likewise.
        iterations: corrections applied. converged: ``max_error[-1] < tol``.
        kappa: (2,) response-height factors of the last solve (x, y).
    """

    plan: WalkPlan
    targets: JointTargets
    zmp_before: np.ndarray
    zmp_after: np.ndarray
    max_error: tuple[float, ...]
    rms_error: tuple[float, ...]
    iterations: int
    converged: bool
    kappa: tuple[float, float]


def plan_zmp(robot: Robot, plan: WalkPlan, targets) -> np.ndarray:
    """(N, 2) whole-body ZMP [m] of ``plan`` executed by ``targets`` (torso upright;
    :func:`~zmpwalk.robot.momentum.multibody_zmp` without the angular momentum)."""
    return multibody_zmp_fast(robot.tree, targets.q, targets.p_world_torso, plan.params.dt, g=plan.params.g)


def shifted_plan(plan: WalkPlan, dc: np.ndarray) -> WalkPlan:
    """``plan`` with the horizontal CoM moved by ``dc (N, 2)`` [m] (zero at both ends); velocity
    and acceleration get ``dc``'s central differences (the planner's scheme, still beyond the ends)."""
    s = plan.samples()
    dt = plan.params.dt
    d = np.vstack([np.zeros((1, 2)), dc, np.zeros((1, 2))])
    pos, vel, acc = s.com_pos.copy(), s.com_vel.copy(), s.com_acc.copy()
    pos[:, :2] += dc
    vel[:, :2] += (d[2:] - d[:-2]) / (2.0 * dt)
    acc[:, :2] += (d[2:] - 2.0 * d[1:-1] + d[:-2]) / (dt * dt)
    return WalkPlan(plan.steps, plan.timeline, replace(s, com_pos=pos, com_vel=vel, com_acc=acc),
                    plan.resolves)


def _errors(p_ref: np.ndarray, p_mb: np.ndarray) -> tuple[np.ndarray, float, float]:
    e = p_ref - p_mb
    n = np.linalg.norm(e[1:-1], axis=1)
    return e, float(n.max()), float(np.sqrt(np.mean(n * n)))


def _second_difference(dc: np.ndarray, dt: float) -> np.ndarray:
    d = np.vstack([np.zeros((1, 2)), dc, np.zeros((1, 2))])
    return (d[2:] - 2.0 * d[1:-1] + d[:-2]) / (dt * dt)


def _fit_kappa(step: np.ndarray, response: np.ndarray, zeta: np.ndarray, dt: float,
               kappa: np.ndarray) -> np.ndarray:
    """Least-squares ``kappa`` (2,) of ``response - step = -kappa zeta ddstep`` (interior samples);
    the old value where the step is too small to fit."""
    a = -(zeta[:, None] * _second_difference(step, dt))[1:-1]
    y = (response - step)[1:-1]
    aa = (a * a).sum(axis=0)
    fit = (a * y).sum(axis=0) / np.where(aa > 0, aa, 1.0)
    return np.where((aa > 0) & (fit > 0.5) & (fit < 3.0), fit, kappa)


def correct_plan(robot: Robot, plan: WalkPlan, *, tol: float = ZMP_TOLERANCE,
                 max_iter: int = MAX_ITERATIONS, targets=None) -> MultibodyCorrection:
    """Iterate the second stage (module docstring) on ``plan`` for ``robot``.

    Args:
        targets: the joint targets of ``plan`` if already computed with
            ``com_tol = COM_TOLERANCE`` (saves one IK).
        tol: max |p_ref - p_mb| to stop at [m]; max_iter: correction limit (0: measure only).

    Raises:
        Unreachable, Infeasible: from the whole-body IK of a corrected plan.
    """
    tol = check_range("tol", tol, 0.0, 0.1, "m", lo_open=True)
    max_iter = int(check_range("max_iter", max_iter, 0, 50, ""))
    s = plan.samples()
    p_ref = s.zmp
    z, zdd = s.com_pos[:, 2], s.com_acc[:, 2]
    dt, g = plan.params.dt, plan.params.g
    zeta = z / (g + zdd)
    J_inv = jacobian_inverse(robot)
    kappa = np.diag(J_inv)[:2].copy()
    tg = joint_targets(robot, plan, COM_TOLERANCE) if targets is None else targets
    p_mb = plan_zmp(robot, plan, tg)
    before = p_mb
    e, mx, rms = _errors(p_ref, p_mb)
    max_hist, rms_hist = [mx], [rms]
    dc = np.zeros((len(s.t), 2))
    it = 0
    while mx >= tol and it < max_iter:
        step = np.column_stack([solve_com(e[:, [k]], kappa[k] * z, zdd, dt, np.zeros(1), np.zeros(1), g).x[:, 0]
                                for k in range(2)])
        cand = shifted_plan(plan, dc + step)
        # the placement starts from the last one moved by the torso's linear response J^-1 step
        guess = tg.p_world_torso + step @ J_inv[:, :2].T
        tg_new = joint_targets(robot, cand, COM_TOLERANCE, p_torso_guess=guess)
        p_new = plan_zmp(robot, cand, tg_new)
        e_new, mx_new, rms_new = _errors(p_ref, p_new)
        if not mx_new < mx:
            break
        if it == 0:
            kappa = _fit_kappa(step, p_new - p_mb, zeta, dt, kappa)
        it += 1
        max_hist.append(mx_new)
        rms_hist.append(rms_new)
        dc, tg, p_mb, e, mx = dc + step, tg_new, p_new, e_new, mx_new
    out_plan = shifted_plan(plan, dc) if it else plan
    return MultibodyCorrection(out_plan, tg, before, p_mb, tuple(max_hist), tuple(rms_hist), it,
                               mx < tol, (float(kappa[0]), float(kappa[1])))
