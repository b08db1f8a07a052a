"""Forward kinematics and whole-body CoM of a :class:`KinematicTree`, vectorised over N poses.

Pure NumPy. A pose is the root (torso) position ``p_world_torso (N, 3) [m]``, its orientation
``R_world_torso (N, 3, 3)`` and the hinge angles ``q (N, J) [rad]`` in the tree's joint order.
Body ``b`` sits at ``p_b = p_parent + R_parent pos_b`` with ``R_b = R_parent rot_b Rot(axis_b, q_b)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.robot.mjcf_tree import KinematicTree


def skew(a: np.ndarray) -> np.ndarray:
    """Cross-product matrix (3, 3) of a vector (3,)."""
    x, y, z = a
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def axis_rotation(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rotations (N, 3, 3) by ``angle (N,) [rad]`` about the unit ``axis (3,)`` (Rodrigues)."""
    angle = np.asarray(angle, dtype=float)
    k = skew(np.asarray(axis, dtype=float))
    s = np.sin(angle).reshape(-1, 1)
    c = np.cos(angle).reshape(-1, 1)
    R = np.eye(3).reshape(1, 9) + s * k.reshape(1, 9) + (1.0 - c) * (k @ k).reshape(1, 9)
    return R.reshape(angle.shape + (3, 3))


def _principal(axis: np.ndarray) -> tuple[int, float] | None:
    """``(k, sign)`` if ``axis`` is ``sign * e_k``, else None."""
    k = int(np.argmax(np.abs(axis)))
    if abs(abs(axis[k]) - 1.0) < 1e-15 and np.count_nonzero(axis) == 1:
        return k, float(np.sign(axis[k]))
    return None


def post_rotate(R: np.ndarray, axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """``R @ Rot(axis, angle)`` for (N, 3, 3) ``R`` and (N,) ``angle`` [rad].

    Principal axes mix two columns of R (cheap); other axes use Rodrigues and a matrix product.
    """
    pa = _principal(axis)
    if pa is None:
        return R @ axis_rotation(axis, angle)
    k, sign = pa
    i, j = (k + 1) % 3, (k + 2) % 3
    c = np.cos(angle)[:, None]
    s = sign * np.sin(angle)[:, None]
    out = np.empty(np.broadcast_shapes(R.shape, (len(c), 3, 3)))
    ci, cj = R[..., :, i], R[..., :, j]
    out[..., :, k] = R[..., :, k]
    out[..., :, i] = ci * c + cj * s
    out[..., :, j] = cj * c - ci * s
    return out


def rot_x(angle: np.ndarray) -> np.ndarray:
    """Rotations (N, 3, 3) about x by ``angle (N,) [rad]``."""
    return axis_rotation(np.array([1.0, 0.0, 0.0]), angle)


def rot_y(angle: np.ndarray) -> np.ndarray:
    """Rotations (N, 3, 3) about y by ``angle (N,) [rad]``."""
    return axis_rotation(np.array([0.0, 1.0, 0.0]), angle)


def rot_z(angle: np.ndarray) -> np.ndarray:
    """Rotations (N, 3, 3) about z (yaw) by ``angle (N,) [rad]``."""
    return axis_rotation(np.array([0.0, 0.0, 1.0]), angle)


def rotation_angle(R_a: np.ndarray, R_b: np.ndarray) -> np.ndarray:
    """Angle (N,) [rad] of the relative rotation ``R_a^T R_b`` (robust near 0)."""
    E = np.swapaxes(R_a, -1, -2) @ R_b
    v = np.stack([E[..., 2, 1] - E[..., 1, 2], E[..., 0, 2] - E[..., 2, 0], E[..., 1, 0] - E[..., 0, 1]], -1)
    tr = E[..., 0, 0] + E[..., 1, 1] + E[..., 2, 2]
    return np.arctan2(0.5 * np.linalg.norm(v, axis=-1), 0.5 * (tr - 1.0))


@dataclass(frozen=True)
class BodyPoses:
    """Poses of a set of bodies for N samples.

    Attributes:
        index: (K,) body indices into the tree.
        p: (N, K, 3) body origins [m] in the frame of the root pose given.
        R: (N, K, 3, 3) body orientations in that frame.
    """

    index: np.ndarray
    p: np.ndarray
    R: np.ndarray


def _walk(tree: KinematicTree, q: np.ndarray, idx: np.ndarray, p_root, R_root):
    """Yield ``(b, p (3, N), R (3, 3, N))`` for the bodies ``idx``.

    Structure-of-arrays layout: every vector/matrix entry is a contiguous (N,) array, so the work
    is elementwise NumPy on long vectors instead of many tiny 3x3 products.
    """
    n = q.shape[0]
    p0 = np.zeros((3, n)) if p_root is None else np.ascontiguousarray(np.broadcast_to(p_root, (n, 3)).T)
    if R_root is None:
        R0 = np.zeros((3, 3, n))
        R0[0, 0] = R0[1, 1] = R0[2, 2] = 1.0
    else:
        R0 = np.ascontiguousarray(np.broadcast_to(R_root, (n, 3, 3)).transpose(1, 2, 0))
    done = {0: (p0, R0)}
    eye = np.eye(3)
    for b in idx:
        b = int(b)
        if b != 0:
            par = int(tree.parent[b])
            pp, Rp = done[par]
            off = tree.pos[b]
            p = pp
            for k in np.flatnonzero(off):
                p = p + Rp[:, k] * off[k]
            plain = np.array_equal(tree.rot[b], eye)
            R = Rp if plain else np.einsum("ikn,kj->ijn", Rp, tree.rot[b])
            j = tree.joint_index[b]
            if j >= 0:
                R = _post_rotate_soa(R, tree.axis[b], q[:, j], par == 0 and plain and R_root is None)
            done[b] = (p, R)
        yield b, done[b][0], done[b][1]


def _post_rotate_soa(R: np.ndarray, axis: np.ndarray, angle: np.ndarray, identity: bool = False) -> np.ndarray:
    """``R Rot(axis, angle)`` in the (3, 3, N) layout (``identity``: R is known to be I)."""
    pa = _principal(axis)
    c, s = np.cos(angle), np.sin(angle)
    if pa is None:  # Rodrigues, entry by entry: A = I + s K + (1 - c) K^2
        K = skew(axis)
        K2 = K @ K
        A = np.empty((3, 3, len(angle)))
        for i in range(3):
            for j in range(3):
                A[i, j] = (i == j) + s * K[i, j] + (1.0 - c) * K2[i, j]
        if identity:
            return A
        return np.stack([sum(R[:, k] * A[k, j] for k in range(3)) for j in range(3)], axis=1)
    k, sign = pa
    i, j = (k + 1) % 3, (k + 2) % 3
    s = sign * s
    out = np.empty_like(R)
    out[:, k] = R[:, k]
    out[:, i] = R[:, i] * c + R[:, j] * s
    out[:, j] = R[:, j] * c - R[:, i] * s
    return out


def forward_kinematics(
    tree: KinematicTree,
    q: np.ndarray,
    p_root: np.ndarray | None = None,
    R_root: np.ndarray | None = None,
    bodies: np.ndarray | None = None,
) -> BodyPoses:
    """Body poses for N samples.

    Args:
        tree: the kinematic tree.
        q: (N, J) hinge angles [rad]; only the joints of ``bodies`` are read.
        p_root: (N, 3) root position [m]; default the origin (root frame results).
        R_root: (N, 3, 3) root orientation; default identity.
        bodies: body indices to compute, in tree order, closed under parents down to the root
            (default all bodies). The root (index 0) may be omitted.

    Returns:
        :class:`BodyPoses` in the frame ``p_root``/``R_root`` are expressed in.
    """
    q = np.asarray(q, dtype=float)
    idx = np.arange(len(tree.body_names)) if bodies is None else np.asarray(bodies)
    P = np.empty((len(idx), 3, q.shape[0]))
    Rs = np.empty((len(idx), 3, 3, q.shape[0]))
    for out, (_, p, R) in enumerate(_walk(tree, q, idx, p_root, R_root)):
        P[out], Rs[out] = p, R
    return BodyPoses(idx, P.transpose(2, 0, 1), Rs.transpose(3, 0, 1, 2))


def com_sum(
    tree: KinematicTree,
    q: np.ndarray,
    bodies: np.ndarray | None = None,
    p_root: np.ndarray | None = None,
    R_root: np.ndarray | None = None,
) -> np.ndarray:
    """Mass-weighted sum ``sum_b m_b (p_b + R_b c_b)`` (N, 3) [kg m] over ``bodies`` (default all)."""
    q = np.asarray(q, dtype=float)
    idx = np.arange(len(tree.body_names)) if bodies is None else np.asarray(bodies)
    acc = np.zeros((3, q.shape[0]))
    for b, p, R in _walk(tree, q, idx, p_root, R_root):
        m, c = tree.mass[b], tree.com[b]
        acc += m * p
        for k in np.flatnonzero(c):
            acc += (m * c[k]) * R[:, k]
    return acc.T


def whole_body_com(
    tree: KinematicTree, q: np.ndarray, p_root: np.ndarray | None = None, R_root: np.ndarray | None = None
) -> np.ndarray:
    """Whole-robot CoM (N, 3) [m] in the frame of the root pose (world if a world pose is given)."""
    return com_sum(tree, q, None, p_root, R_root) / tree.total_mass


def site_pose(tree: KinematicTree, poses: BodyPoses, site: str) -> tuple[np.ndarray, np.ndarray]:
    """Position (N, 3) [m] and orientation (N, 3, 3) of ``site`` (sites carry their body's axes)."""
    b, offset = tree.sites[site]
    k = int(np.flatnonzero(poses.index == b)[0])
    R = poses.R[:, k]
    return poses.p[:, k] + R @ offset, R
