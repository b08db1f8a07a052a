"""Whole-body CoM, angular momentum and the multi-body ZMP of a joint trajectory (pure NumPy).

Every link's mass, CoM and inertia tensor (:class:`~zmpwalk.robot.mjcf_tree.KinematicTree`) with
the forward kinematics of :mod:`zmpwalk.robot.kinematics`, vectorised over N samples.

* :func:`momentum`: exact whole-body CoM ``c``, its velocity and the angular momentum ``L`` about
  ``c`` (world frame, MuJoCo's ``subtree_com``/``subtree_linvel``/``subtree_angmom`` of the root)
  for given joint and root velocities, by recursive velocity propagation over the tree::

      w_b = w_parent + (R_b a_b) qd_b,   v_b = v_parent + w_parent x (p_b - p_parent),
      L = sum_b m_b (x_b - c) x (v_b + w_b x (x_b - p_b)) + R_b I_b R_b^T w_b,

  ``x_b`` the body CoM, ``p_b`` its origin (on the hinge axis), ``a_b`` the hinge axis.
* :func:`multibody_zmp`: the ZMP of a sampled motion (DESIGN 3.6)::

      p_x = c_x - (c_z cdd_x + Ld_y / m) / (cdd_z + g),  p_y = c_y - (c_z cdd_y - Ld_x / m) / (cdd_z + g)

  with central differences over the samples (``dt`` apart), stated per term: ``cdd`` the second
  difference of the FK CoM (the pendulum solver's own discretisation, so a rigidly translating
  robot gives exactly the solver's cart-table ZMP), the orbital part of ``Ld``,
  ``sum_b m_b (x_b - c) x xdd_b``, from the second differences of the FK link CoMs, and the spin
  part ``d/dt sum_b R_b I_b R_b^T w_b`` as the first difference of the spin momentum at the
  samples, with ``w_b`` from first differences of the joint angles. All O(dt^2). Before the first
  and after the last sample the motion is taken to stand still (end samples repeated).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.robot.kinematics import _post_rotate_soa, forward_kinematics
from zmpwalk.robot.mjcf_tree import KinematicTree
from zmpwalk.validate import check_range


@dataclass(frozen=True)
class Momentum:
    """Whole-body momentum at N samples (world frame).

    Attributes:
        com: (N, 3) whole-body CoM [m]. com_vel: (N, 3) [m/s].
        angmom: (N, 3) angular momentum about the CoM [kg m^2/s].
    """

    com: np.ndarray
    com_vel: np.ndarray
    angmom: np.ndarray


def _root(n: int, v, shape, default=None) -> np.ndarray:
    if v is None:
        return np.broadcast_to(default, (n,) + shape).copy() if default is not None else np.zeros((n,) + shape)
    return np.broadcast_to(np.asarray(v, float), (n,) + shape)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a x b`` over the last axis (NumPy's ``cross`` is several times slower on (N, 3))."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def _msum(m: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``sum_b m_b x_b`` (N, 3) of (N, B, 3)."""
    return np.matmul(m, x)


def _link_state(tree: KinematicTree, q, p_root, R_root):
    poses = forward_kinematics(tree, q, p_root, R_root)
    x = poses.p + np.matmul(poses.R, tree.com[:, :, None])[..., 0]  # (N, B, 3) link CoMs
    return poses, x


def momentum(tree: KinematicTree, q, qd, p_root=None, v_root=None, R_root=None,
             w_root=None) -> Momentum:
    """Exact CoM, CoM velocity and angular momentum about the CoM (module docstring).

    Args:
        q, qd: (N, J) hinge angles [rad] and rates [rad/s], tree joint order.
        p_root, v_root: (N, 3) root origin [m] and its velocity [m/s] (default 0).
        R_root: (N, 3, 3) root orientation (default I); w_root: (N, 3) its angular velocity,
            world frame [rad/s] (default 0).
    """
    q = np.asarray(q, float)
    qd = np.asarray(qd, float)
    n = q.shape[0]
    p_root = _root(n, p_root, (3,))
    R_root = _root(n, R_root, (3, 3), np.eye(3))
    poses, x = _link_state(tree, q, p_root, R_root)
    c, cd, L, _ = _terms(tree, poses, x, qd, _root(n, v_root, (3,)), _root(n, w_root, (3,)))
    return Momentum(c, cd, L)


def _terms(tree: KinematicTree, poses, x, qd, v_root, w_root):
    """``(c, cd, L, spin)`` of link CoMs ``x`` (N, B, 3) and rates; spin = the L of the link spins."""
    v, w = _velocities(tree, poses, qd, v_root, w_root)
    m = tree.mass
    M = m.sum()
    xv = v + _cross(w, x - poses.p)  # link CoM velocities
    c = _msum(m, x) / M
    cd = _msum(m, xv) / M
    spin = _spin(tree, poses.R, w).sum(axis=1)
    return c, cd, _msum(m, _cross(x - c[:, None], xv - cd[:, None])) + spin, spin


def _velocities(tree: KinematicTree, poses, qd: np.ndarray, v_root, w_root: np.ndarray):
    """``(v, w)`` (N, B, 3): body-origin velocities [m/s] (None when ``v_root`` is None) and
    angular velocities [rad/s], world frame."""
    n, B = qd.shape[0], len(tree.body_names)
    w = np.empty((n, B, 3))
    v = None if v_root is None else np.empty((n, B, 3))
    w[:, 0] = w_root
    if v is not None:
        v[:, 0] = v_root
    for b in range(1, B):
        par = int(tree.parent[b])
        if v is not None:
            v[:, b] = v[:, par] + _cross(w[:, par], poses.p[:, b] - poses.p[:, par])
        w[:, b] = w[:, par]
        j = tree.joint_index[b]
        if j >= 0:
            w[:, b] += (poses.R[:, b] @ tree.axis[b]) * qd[:, j, None]
    return v, w


def _spin(tree: KinematicTree, R: np.ndarray, w: np.ndarray) -> np.ndarray:
    """(N, B, 3) spin momenta ``R_b I_b R_b^T w_b`` [kg m^2/s]."""
    local = np.matmul(np.swapaxes(R, -1, -2), w[..., None])
    return np.matmul(R, np.matmul(tree.inertia, local))[..., 0]


def _pad(a: np.ndarray) -> np.ndarray:
    return np.concatenate([a[:1], a, a[-1:]])


def _d1(a: np.ndarray, dt: float) -> np.ndarray:
    ap = _pad(a)
    return (ap[2:] - ap[:-2]) / (2.0 * dt)


def _d2(a: np.ndarray, dt: float) -> np.ndarray:
    ap = _pad(a)
    return (ap[2:] - 2.0 * ap[1:-1] + ap[:-2]) / (dt * dt)


@dataclass(frozen=True)
class MultibodyZmp:
    """ZMP of a sampled whole-body motion (:func:`multibody_zmp`).

    Attributes:
        zmp: (N, 2) whole-body ZMP [m]. com: (N, 3) FK CoM [m]. com_acc: (N, 3) [m/s^2].
        angmom: (N, 3) angular momentum about the CoM [kg m^2/s] (from difference velocities;
            None when not asked for).
        angmom_rate: (N, 3) its rate [N m].
    """

    zmp: np.ndarray
    com: np.ndarray
    com_acc: np.ndarray
    angmom: np.ndarray | None
    angmom_rate: np.ndarray


def multibody_zmp(tree: KinematicTree, q, p_root, dt: float, R_root=None, g: float = 9.81,
                  angmom: bool = True) -> MultibodyZmp:
    """Whole-body ZMP of the motion ``q (N, J)``, root ``p_root (N, 3)`` [m] sampled every ``dt`` [s].

    ``R_root`` (N, 3, 3) or (3, 3), default upright; its rate is taken from differences too.
    Flat floor at z = 0, gravity ``g`` [m/s^2] along -z. See the module docstring for the
    difference scheme. ``angmom`` False skips the angular momentum itself (the ZMP needs only
    its rate; about a third faster).
    """
    dt = check_range("dt", dt, 0.0, 1.0, "s", lo_open=True)
    q = np.asarray(q, float)
    n = q.shape[0]
    p_root = np.asarray(p_root, float)
    R_root = _root(n, R_root, (3, 3), np.eye(3))
    poses, x = _link_state(tree, q, p_root, R_root)
    m = tree.mass
    M = m.sum()
    c = _msum(m, x) / M
    cdd = _d2(c, dt)
    orbital_rate = _msum(m, _cross(x - c[:, None], _d2(x, dt)))
    # Angular velocities of the links from the difference rates (the root's from R R^T).
    Rp = _pad(R_root)
    dR = (Rp[2:] - Rp[:-2]) / (2.0 * dt)
    W = dR @ np.swapaxes(R_root, 1, 2)
    w_root = 0.5 * np.stack([W[:, 2, 1] - W[:, 1, 2], W[:, 0, 2] - W[:, 2, 0], W[:, 1, 0] - W[:, 0, 1]], 1)
    if angmom:
        _, _, L, spin = _terms(tree, poses, x, _d1(q, dt), _d1(p_root, dt), w_root)
    else:
        L, spin = None, _spin(tree, poses.R, _velocities(tree, poses, _d1(q, dt), None, w_root)[1]).sum(axis=1)
    spin_rate = _d1(spin, dt)
    Ld = orbital_rate + spin_rate
    den = cdd[:, 2] + g
    zmp = np.column_stack([
        c[:, 0] - (c[:, 2] * cdd[:, 0] + Ld[:, 1] / M) / den,
        c[:, 1] - (c[:, 2] * cdd[:, 1] - Ld[:, 0] / M) / den,
    ])
    return MultibodyZmp(zmp, c, cdd, L, Ld)


def _walk_static(tree: KinematicTree, q: np.ndarray, p_root: np.ndarray):
    """Yield ``(b, p (3, N), R (3, 3, N) or (3, 3, 1))`` for every body, root upright: the
    arithmetic of :func:`~zmpwalk.robot.kinematics.forward_kinematics`, but an orientation that is
    the same at every sample (a joint held still under a still parent: head and arms) is computed
    once, as one column."""
    eye = np.eye(3)
    R0 = eye.reshape(3, 3, 1).copy()
    done = {0: (np.ascontiguousarray(p_root.T), R0)}
    yield 0, done[0][0], R0
    for b in range(1, len(tree.body_names)):
        par = int(tree.parent[b])
        p, Rp = done[par]
        off = tree.pos[b]
        for k in np.flatnonzero(off):
            p = p + Rp[:, k] * off[k]
        plain = np.array_equal(tree.rot[b], eye)
        R = Rp if plain else np.einsum("ikn,kj->ijn", Rp, tree.rot[b])
        j = tree.joint_index[b]
        if j >= 0:
            angle = q[:, j]
            if R.shape[2] == 1 and (angle == angle[0]).all():
                angle = angle[:1]
            elif R.shape[2] == 1:
                R = np.broadcast_to(R, (3, 3, len(angle)))
            R = _post_rotate_soa(R, tree.axis[b], angle, par == 0 and plain)
        done[b] = (p, R)
        yield b, p, R


def multibody_zmp_fast(tree: KinematicTree, q, p_root, dt: float, g: float = 9.81) -> np.ndarray:
    """(N, 2) whole-body ZMP [m] of :func:`multibody_zmp` for an upright root (``R_root`` I at every
    sample), without the angular momentum: the same terms and difference scheme, evaluated in the
    structure-of-arrays layout of :func:`~zmpwalk.robot.kinematics.forward_kinematics` (every
    vector or matrix entry a contiguous (N,) array) instead of (N, B, 3, 3) products, several times
    faster; equal to :func:`multibody_zmp` to round-off (tested). The multi-body correction's path.
    """
    dt = check_range("dt", dt, 0.0, 1.0, "s", lo_open=True)
    q = np.asarray(q, float)
    p_root = np.asarray(p_root, float)
    qd = _d1(q, dt)
    m = tree.mass
    M = m.sum()
    B = len(tree.body_names)
    n = q.shape[0]
    X = np.empty((B, 3, n))  # link CoMs
    S = np.zeros((3, n))  # sum of the link spin momenta R_b I_b R_b^T w_b
    W = np.empty((B, 3, n))  # link angular velocities (root: 0, upright and still)
    for b, p, R in _walk_static(tree, q, p_root):
        c = tree.com[b]
        x = p.copy()
        for k in np.flatnonzero(c):
            x += R[:, k] * c[k]
        X[b] = x
        R = np.broadcast_to(R, (3, 3, n))
        if b == 0:
            W[0] = 0.0
            w = W[0]
        else:
            w = W[int(tree.parent[b])]
            j = tree.joint_index[b]
            if j >= 0:
                a = tree.axis[b]
                w = w + sum(R[:, k] * a[k] for k in np.flatnonzero(a)) * qd[:, j]
            W[b] = w
        if b == 0 or not w.any():
            continue
        loc = [R[0, i] * w[0] + R[1, i] * w[1] + R[2, i] * w[2] for i in range(3)]  # R^T w
        inertia = tree.inertia[b]
        h = [inertia[i, 0] * loc[0] + inertia[i, 1] * loc[1] + inertia[i, 2] * loc[2] for i in range(3)]
        for i in range(3):
            S[i] += R[i, 0] * h[0] + R[i, 1] * h[1] + R[i, 2] * h[2]
    c = np.tensordot(m, X, axes=1) / M  # (3, N)
    Xp = np.concatenate([X[:, :, :1], X, X[:, :, -1:]], axis=2)
    A = (Xp[:, :, 2:] - 2.0 * X + Xp[:, :, :-2]) / (dt * dt)  # link CoM accelerations
    r = X - c
    orb = np.stack([np.tensordot(m, r[:, 1] * A[:, 2] - r[:, 2] * A[:, 1], axes=1),
                    np.tensordot(m, r[:, 2] * A[:, 0] - r[:, 0] * A[:, 2], axes=1),
                    np.tensordot(m, r[:, 0] * A[:, 1] - r[:, 1] * A[:, 0], axes=1)])
    Ld = orb + _d1(S.T, dt).T
    cdd = _d2(c.T, dt).T
    den = cdd[2] + g
    return np.column_stack([c[0] - (c[2] * cdd[0] + Ld[1] / M) / den,
                            c[1] - (c[2] * cdd[1] - Ld[0] / M) / den])
