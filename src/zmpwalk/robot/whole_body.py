"""Both legs at once, and whole-body CoM placement (pure NumPy, vectorised over N samples).

:func:`solve_legs` turns a torso pose and two foot poses (world frame) into the full joint vector.
:func:`place_com` finds the torso positions that put the robot's real CoM (every link mass, via
forward kinematics) at planned points, for given foot poses, torso orientation and head/arm pose.

Shared HipYawPitch motor (nao-v5): both hinges must take one angle. ``solve_legs`` solves each leg
exactly (6 DOF), takes the **mean** of the two HipYawPitch angles (or the ``hip_yaw_pitch`` you
impose, e.g. 0 for straight walking), and re-solves both legs with that angle: each foot then
reaches its position and sole normal exactly, and what remains is a foot yaw error about the sole
normal, returned in ``foot_yaw_error`` (zero when both legs ask for the same angle, as in straight
walking with the feet parallel to the torso). nao-rcss3d has two motors: each leg is solved exactly,
except where its HipYawPitch would leave the joint range (a pitched foot under a leg leaning
sideways): there the foot yaw is freed (:func:`~zmpwalk.robot.ik.solve_leg_yaw_free`) and its
error returned in ``foot_yaw_error``.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from zmpwalk.errors import Infeasible, InvalidParameter
from zmpwalk.robot.ik import as_points, as_rotations, solve_leg_unchecked, solve_leg_yaw_free
from zmpwalk.robot.kinematics import com_sum
from zmpwalk.robot.leg_com import leg_com_sum
from zmpwalk.robot.registry import SIDES, Robot
from zmpwalk.validate import check_array_finite, check_range


@dataclass(frozen=True)
class LegsSolution:
    """Both legs' IK.

    Attributes:
        q: (N, J) all hinge angles [rad] in qpos order (head/arms from ``q_upper``).
        foot_yaw_error: (N, 2) left/right achieved minus target foot yaw [rad].
        hip_yaw_pitch: (N, 2) left/right HipYawPitch [rad] (equal columns on nao-v5).
    """

    q: np.ndarray
    foot_yaw_error: np.ndarray
    hip_yaw_pitch: np.ndarray


def _upper(robot: Robot, q_upper, n: int) -> np.ndarray:
    if q_upper is None:
        return robot.upper_body_q(n)
    q = np.asarray(q_upper, dtype=float)
    nj = len(robot.joint_names)
    if q.shape == (nj,):
        q = np.broadcast_to(q, (n, nj))
    if q.shape != (n, nj):
        raise InvalidParameter(f"q_upper has shape {np.shape(q_upper)}; expected ({nj},) or ({n}, {nj})")
    return check_array_finite("q_upper", q).copy()


def _to_torso(R: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``R^T v`` for (N, 3, 3) R and (N, 3) v."""
    return np.einsum("nji,nj->ni", R, v)


def _to_world(R: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``R v`` for (N, 3, 3) R and (N, 3) v."""
    return np.einsum("nij,nj->ni", R, v)


def _feet_in_torso(p_t, R_t, feet):
    out = []
    for p_f, R_f in feet:
        out.append((_to_torso(R_t, p_f - p_t), np.swapaxes(R_t, 1, 2) @ R_f))
    return out


def _independent_leg_solver(robot: Robot, n: int, hip_yaw_pitch, check_limits: bool):
    """``solve(leg, p, R) -> LegSolution`` of one leg in the torso frame where the legs are
    solved independently (nao-rcss3d; nao-v5 with the shared HipYawPitch imposed), else None."""
    if robot.shared_hip_yaw_pitch:
        if hip_yaw_pitch is None:
            return None
        q0 = check_array_finite("hip_yaw_pitch", np.broadcast_to(np.asarray(hip_yaw_pitch, float), (n,)))
        return lambda leg, p, R: solve_leg_unchecked(leg, p, R, q0, check_limits)
    if hip_yaw_pitch is not None:
        raise InvalidParameter(f"{robot.name} has independent HipYawPitch joints; hip_yaw_pitch must be None")
    return lambda leg, p, R: solve_leg_yaw_free(leg, p, R, check_limits)


def _solve_torso_frame(robot: Robot, feet_t, q: np.ndarray, hip_yaw_pitch,
                       check_limits: bool = True) -> LegsSolution:
    n = q.shape[0]
    legs = [robot.legs[s] for s in SIDES]
    solve = _independent_leg_solver(robot, n, hip_yaw_pitch, check_limits)
    if solve is None:  # nao-v5, the shared HipYawPitch at the mean of both legs' exact angles
        exact = [solve_leg_unchecked(leg, p, R, None, False).q[:, 0] for leg, (p, R) in zip(legs, feet_t, strict=True)]
        q0 = 0.5 * (exact[0] + exact[1])
        sols = [solve_leg_unchecked(leg, p, R, q0, check_limits)
                for leg, (p, R) in zip(legs, feet_t, strict=True)]
    else:
        sols = [solve(leg, p, R) for leg, (p, R) in zip(legs, feet_t, strict=True)]
    for leg, sol in zip(legs, sols, strict=True):
        q[:, leg.joint_index] = sol.q
    return LegsSolution(
        q,
        np.stack([s.foot_yaw_error for s in sols], 1).reshape(n, 2),
        np.stack([s.q[:, 0] for s in sols], 1),
    )


def _inputs(p_lfoot, R_lfoot, p_rfoot, R_rfoot, n: int | None = None):
    p_l = as_points("p_world_lfoot", p_lfoot, n)
    n = p_l.shape[0]
    p_r = as_points("p_world_rfoot", p_rfoot, n)
    return n, [(p_l, as_rotations("R_world_lfoot", R_lfoot, n)), (p_r, as_rotations("R_world_rfoot", R_rfoot, n))]


def solve_legs(
    robot: Robot,
    p_world_torso,
    R_world_torso,
    p_world_lfoot,
    R_world_lfoot,
    p_world_rfoot,
    R_world_rfoot,
    q_upper=None,
    hip_yaw_pitch=None,
    check_limits: bool = True,
) -> LegsSolution:
    """Full joint vector for N torso and foot poses (see the module docstring for HipYawPitch).

    Args:
        robot: the model.
        p_world_torso: (N, 3) torso-frame origin [m]; R_world_torso: (N, 3, 3) or (3, 3).
        p_world_lfoot, p_world_rfoot: (N, 3) foot-frame origins (sole point under the ankle) [m].
        R_world_lfoot, R_world_rfoot: (N, 3, 3) or (3, 3) foot orientations.
        q_upper: (J,) or (N, J) joint vector supplying the head/arm angles; default the
            constants' ``UPPER_BODY_POSE``.
        hip_yaw_pitch: nao-v5 only: imposed shared angle (N,) or scalar [rad]; default the mean.
        check_limits: raise :class:`~zmpwalk.robot.ik.JointLimitError` outside the joint ranges
            (False: the exact solution beyond them, e.g. for finite-difference derivatives).
    """
    n, feet = _inputs(p_world_lfoot, R_world_lfoot, p_world_rfoot, R_world_rfoot)
    p_t = as_points("p_world_torso", p_world_torso, n)
    R_t = as_rotations("R_world_torso", R_world_torso, n)
    return _solve_torso_frame(robot, _feet_in_torso(p_t, R_t, feet), _upper(robot, q_upper, n), hip_yaw_pitch,
                              check_limits)


def solve_legs_moved(
    robot: Robot,
    p_world_torso,
    R_world_torso,
    p_world_lfoot,
    R_world_lfoot,
    p_world_rfoot,
    R_world_rfoot,
    moves,
    q_upper=None,
    hip_yaw_pitch=None,
    check_limits: bool = True,
) -> list[np.ndarray]:
    """Joint vectors (N, J) of :func:`solve_legs` with one foot moved, one per ``moves`` entry
    ``(foot, d)`` (foot 0 left / 1 right, ``d`` (3,) [m] world frame): each equals
    ``solve_legs(...)`` with that foot's position ``p + d`` and the other ``p + 0``, bit for bit.
    Where the legs are solved independently (nao-rcss3d; nao-v5 with ``hip_yaw_pitch`` imposed)
    the unmoved leg is solved once for all moves and the inputs are checked once (the
    finite-difference derivatives of :mod:`zmpwalk.balance.reference`); else each move is a
    full :func:`solve_legs`. Arguments as there."""
    moves = [(int(f), np.asarray(d, float)) for f, d in moves]
    n, feet = _inputs(p_world_lfoot, R_world_lfoot, p_world_rfoot, R_world_rfoot)
    p_t = as_points("p_world_torso", p_world_torso, n)
    R_t = as_rotations("R_world_torso", R_world_torso, n)
    q = _upper(robot, q_upper, n)
    solve = _independent_leg_solver(robot, n, hip_yaw_pitch, check_limits)
    if solve is None:
        out = []
        for f, d in moves:
            moved = [(p + d if g == f else p + 0.0 * d, R) for g, (p, R) in enumerate(feet)]
            out.append(_solve_torso_frame(robot, _feet_in_torso(p_t, R_t, moved), q.copy(), None,
                                          check_limits).q)
        return out
    legs = [robot.legs[s] for s in SIDES]
    # the unmoved positions as the caller's p + 0 * d (which turns -0.0 into 0.0)
    base_t = _feet_in_torso(p_t, R_t, [(p + 0.0, R) for p, R in feet])
    base = q.copy()
    for leg, (p, R) in zip(legs, base_t, strict=True):
        base[:, leg.joint_index] = solve(leg, p, R).q
    out = []
    for f, d in moves:
        qs = base.copy()
        qs[:, legs[f].joint_index] = solve(legs[f], _to_torso(R_t, feet[f][0] + d - p_t), base_t[f][1]).q
        out.append(qs)
    return out


@dataclass(frozen=True)
class ComPlacement:
    """Result of :func:`place_com`.

    Attributes:
        p_world_torso: (N, 3) torso positions [m].
        q: (N, J) hinge angles [rad], qpos order.
        p_world_com: (N, 3) achieved whole-body CoM [m].
        residual: (N,) distance achieved to target CoM [m].
        iterations: number of IK + FK evaluations after the initial guess.
        residual_history: max residual [m] after the initial guess and after each iteration.
        foot_yaw_error: (N, 2) left/right foot yaw error [rad] (shared HipYawPitch, nao-v5).
        converged: max residual below the tolerance.
    """

    p_world_torso: np.ndarray
    q: np.ndarray
    p_world_com: np.ndarray
    residual: np.ndarray
    iterations: int
    residual_history: tuple[float, ...]
    foot_yaw_error: np.ndarray
    converged: bool


@dataclass(frozen=True)
class _Linear:
    """Linear model of the torso-frame CoM around a nominal bent stance: ``c_t = c0 + sum G_f p_f``.

    ``c0`` (3,) [m] absorbs the nominal foot positions; ``G`` (2, 3, 3) are the CoM/foot-position
    Jacobians (left, right; torso frame), from 1 mm finite differences with the feet under the
    hips and the legs at 92 % of full stretch. The CoM/torso-position Jacobian is ``I - sum G``.
    """

    c0: np.ndarray
    G: np.ndarray
    J_inv: np.ndarray


@functools.cache
def _linear(robot: Robot) -> _Linear:
    nominal = []
    for s in SIDES:
        leg = robot.legs[s]
        nominal.append(leg.hip + np.array([0.0, 0.0, -0.92 * leg.max_length + leg.ankle_offset[2] + leg.sole[2]]))
    h = 1e-3
    steps = np.vstack([np.zeros(3), h * np.eye(3)])
    G = []
    for f in range(2):
        feet_t = []
        for g in range(2):
            p = np.broadcast_to(nominal[g], (4, 3)) + (steps if g == f else 0.0)
            feet_t.append((p, np.broadcast_to(np.eye(3), (4, 3, 3))))
        c = forward_com_torso(robot, _solve_torso_frame(robot, feet_t, robot.upper_body_q(4), None).q)
        G.append((c[1:] - c[0]).T / h)
        c_nom = c[0]
    G = np.array(G)
    c0 = c_nom - G[0] @ nominal[0] - G[1] @ nominal[1]
    return _Linear(c0, G, np.linalg.inv(np.eye(3) - G[0] - G[1]))


def jacobian_inverse(robot: Robot) -> np.ndarray:
    """(3, 3) inverse of the nominal CoM/torso-position Jacobian (torso frame; :class:`_Linear`):
    the torso moves by about ``J^-1 dc`` when the CoM moves by ``dc`` with the feet fixed."""
    return _linear(robot).J_inv.copy()


def forward_com_torso(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Whole-body CoM (N, 3) [m] in the torso frame."""
    return com_sum(robot.tree, q) / robot.total_mass


def place_com(
    robot: Robot,
    p_world_com,
    p_world_lfoot,
    R_world_lfoot,
    p_world_rfoot,
    R_world_rfoot,
    R_world_torso=None,
    q_upper=None,
    hip_yaw_pitch=None,
    tol: float = 1e-5,
    max_iter: int = 30,
    p_torso_guess=None,
) -> ComPlacement:
    """Torso positions putting the whole-body CoM at ``p_world_com (N, 3) [m]``.

    Quasi-Newton iteration on the torso position p (feet fixed in the world)::

        p <- p + R J^-1 R^T (c* - c(p))

    with c(p) the CoM from leg IK + forward kinematics over every link and J the CoM/torso
    Jacobian of a nominal bent stance (torso frame, constant; about 0.8 I), so the error shrinks
    by roughly |I - J^-1 J(p)| per iteration. The first guess solves a linear model of the CoM in
    the foot positions (:class:`_Linear`). The head/arm contribution is computed once; the legs' with
    :func:`~zmpwalk.robot.leg_com.leg_com_sum`.

    Args:
        robot: the model. Foot poses as in :func:`solve_legs`.
        R_world_torso: (N, 3, 3) or (3, 3) torso orientation; default upright, yaw 0.
        q_upper, hip_yaw_pitch: as in :func:`solve_legs`.
        tol: max CoM residual to stop at [m] (default 10 um, 100 times finer than the walking
            planner needs; each iteration gains about a factor 10). max_iter: iteration limit.
        p_torso_guess: (N, 3) first guess of the torso positions [m] instead of the linear
            model's (e.g. a nearby placement moved by ``R J^-1 dc``); the result is the same to ``tol``.

    Raises:
        Infeasible: no convergence within ``max_iter``; Unreachable/JointLimitError from the IK.
    """
    tol = check_range("tol", tol, 0.0, None, "m", lo_open=True)
    n, feet = _inputs(p_world_lfoot, R_world_lfoot, p_world_rfoot, R_world_rfoot)
    c_star = as_points("p_world_com", p_world_com, n)
    R_t = as_rotations("R_world_torso", np.eye(3) if R_world_torso is None else R_world_torso, n)
    q = _upper(robot, q_upper, n)
    tree = robot.tree
    leg_bodies = np.sort(np.concatenate([robot.legs[s].bodies for s in SIDES]))
    upper_bodies = np.setdiff1d(np.arange(len(tree.body_names)), leg_bodies)
    same_upper = q_upper is None or np.ndim(q_upper) == 1  # one head/arm pose for all samples
    upper_sum = com_sum(tree, q[:1] if same_upper else q, upper_bodies)
    lin = _linear(robot)
    J_inv = lin.J_inv
    # initial guess: the linear model solved for p, c* = p + R (c0 + sum_f G_f R^T (p_f - p))
    rhs = _to_torso(R_t, c_star) - lin.c0
    for (p_f, _), G in zip(feet, lin.G, strict=True):
        rhs -= _to_torso(R_t, p_f) @ G.T
    if p_torso_guess is None:
        p = _to_world(R_t, rhs @ J_inv.T)
    else:
        p = as_points("p_torso_guess", p_torso_guess, n).copy()
    history = []
    it = 0
    R_tf = [np.swapaxes(R_t, 1, 2) @ R_f for _, R_f in feet]  # constant over the iteration
    while True:
        feet_t = [(_to_torso(R_t, p_f - p), R) for (p_f, _), R in zip(feet, R_tf, strict=True)]
        sol = _solve_torso_frame(robot, feet_t, q, hip_yaw_pitch)
        legs_sum = sum(leg_com_sum(tree, leg, sol.q[:, leg.joint_index]) for leg in robot.legs.values())
        c_t = (upper_sum + legs_sum) / robot.total_mass
        c = p + np.einsum("nij,nj->ni", R_t, c_t)
        err = c_star - c
        res = np.linalg.norm(err, axis=1)
        history.append(float(res.max()))
        if history[-1] < tol or it >= max_iter:
            break
        p = p + _to_world(R_t, _to_torso(R_t, err) @ J_inv.T)
        it += 1
    if history[-1] >= tol:
        i = int(np.argmax(res))
        raise Infeasible(
            f"CoM placement did not converge: residual {res[i]:.3g} m at sample {i} after {it} iterations "
            f"(tol {tol:g} m)"
        )
    return ComPlacement(p, sol.q, c, res, it, tuple(history), sol.foot_yaw_error, True)
