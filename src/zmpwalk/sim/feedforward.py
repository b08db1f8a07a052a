"""Servo deflection feed-forward: the joint torques of the planned motion (MuJoCo inverse dynamics).

A position servo ``tau = kp (u - q) + kv (qd* - qd)`` needs a position error ``tau / kp`` to
produce the torque the motion needs: at kp = 600 N m/rad a stance knee carrying 5-10 N m lags
its target by 8-17 mrad, and the CoM, hence the ZMP, follows that error instead of the plan (at
the fast 0.4 s steps it is half of the CoP's miss: four times stiffer leg servos took nao-v5
0.10 m / 0.4 s from 19.5 to 9.9 mm RMS). Adding ``tau* / kp`` to the servo input, ``tau*`` the
torque of the planned motion, removes that lag without changing the servo's stiffness.

``tau*`` per control sample: the planned whole-body state (torso position, upright, the IK's
hinge angles; velocities and accelerations by central differences) through ``mj_inverse``
without contacts gives the generalised forces ``f``; the ground supplies the floating base's
six, through the wrenches ``w_f`` (force and moment at each sole site) of the planned stance
feet: ``J_b^T w = f_b`` (``J_b`` the feet's Jacobians' base columns), in double support the
weighted minimum-norm solution with the load shares ``s_f`` of the planned ZMP's position
between the feet (``w = S J_b (J_b^T S J_b)^-1 f_b``, ``S = diag(s_f)``); then
``tau* = f_j - J_j^T w`` on the hinges. Everything is the plan's: no sensor is read.
"""

from __future__ import annotations

import copy

import mujoco
import numpy as np

from zmpwalk.gait import Support
from zmpwalk.sim.episode_cache import remember

_CACHE: dict[int, np.ndarray] = {}


def _load_split(zmp: np.ndarray, left: np.ndarray, right: np.ndarray, support: np.ndarray) -> np.ndarray:
    """(N,) left foot's share of the load: 1 / 0 in single support, the ZMP's position on the
    segment between the feet in double support (as law 5's desired split)."""
    seg = left[:, :2] - right[:, :2]
    a = np.einsum("nk,nk->n", zmp - right[:, :2], seg) / np.maximum(np.einsum("nk,nk->n", seg, seg), 1e-12)
    a = np.clip(a, 0.0, 1.0)
    a = np.where(support == Support.LEFT, 1.0, a)
    return np.where(support == Support.RIGHT, 0.0, a)


def planned_state(targets) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(N, nv) positions, velocities and accelerations of the planned motion: the free joint's
    translation (the torso's planned position) and rotation vector (0: upright), then the
    hinges; the derivatives by central differences (one-sided at the ends)."""
    N, J = targets.q.shape
    dt = float(targets.t[1] - targets.t[0])
    pos = np.zeros((N, 6 + J))
    pos[:, :3] = targets.p_world_torso
    pos[:, 6:] = targets.q
    vel = np.gradient(pos, dt, axis=0)
    return pos, vel, np.gradient(vel, dt, axis=0)


def inverse_dynamics(sm, plan, targets) -> tuple[np.ndarray, np.ndarray]:
    """``(tau (N, nv), wrench (N, 2, 6))`` of the planned motion (module docstring): the
    generalised forces without the ground's (zero on the free joint) and each sole site's ground
    wrench (force, moment about the site; world frame) [N, N m], left foot first."""
    m = copy.copy(sm.model)
    m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    d = mujoco.MjData(m)
    s = plan.samples()
    pos, vel, acc = planned_state(targets)
    N, nv = len(pos), m.nv
    share = _load_split(s.zmp[:N], s.left_pos[:N], s.right_pos[:N], np.asarray(s.support)[:N])
    c = sm.robot.constants
    sites = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, c.SOLE_SITES[f]) for f in ("left", "right")]
    qpos = np.empty((N, m.nq))
    qpos[:, :3], qpos[:, 3:7], qpos[:, 7:] = pos[:, :3], (1.0, 0.0, 0.0, 0.0), pos[:, 6:]
    J = np.zeros((N, 2, 6, nv))  # per sample and foot: translational, rotational Jacobian
    f = np.empty((N, nv))
    for k in range(N):  # MuJoCo calls only; the algebra is batched below
        d.qpos[:], d.qvel[:], d.qacc[:] = qpos[k], vel[k], acc[k]
        mujoco.mj_inverse(m, d)
        f[k] = d.qfrc_inverse
        for i, site in enumerate(sites):
            if share[k] != float(i):  # a foot without load (share 0) keeps zero rows: w_f = 0
                mujoco.mj_jacSite(m, d, J[k, i, :3], J[k, i, 3:], site)
    Jw = J.reshape(N, 12, nv)  # rows: the feet's 12 wrench components
    Jb = Jw[:, :, :6]  # their base columns
    S = np.repeat(np.stack([share, 1.0 - share], axis=1), 6, axis=1)  # (N, 12)
    A = np.matmul(np.swapaxes(Jb, 1, 2) * S[:, None, :], Jb)  # J_b^T S J_b
    x = np.linalg.solve(A, f[:, :6, None])[..., 0]
    w = S * np.matmul(Jb, x[..., None])[..., 0]  # J_b^T w = f_b, the weighted minimum norm
    tau = f - np.matmul(np.swapaxes(Jw, 1, 2), w[..., None])[..., 0]
    wrench = w.reshape(N, 2, 6)
    return tau, wrench


def planned_torques(sm, plan, targets) -> np.ndarray:
    """(N, U) actuator torques [N m] of the planned motion at the control samples (module
    docstring), in ctrl order."""
    return inverse_dynamics(sm, plan, targets)[0][:, sm.act_dof]


def planned_torques_of(p) -> np.ndarray:
    """:func:`planned_torques` of a prepared episode, computed once per episode object."""
    out = _CACHE.get(id(p))
    if out is None:
        out = remember(_CACHE, p, planned_torques(p.sm, p.plan, p.targets))
    return out
