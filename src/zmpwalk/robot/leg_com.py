"""Fast mass-weighted CoM sum of one leg from its six angles (pure NumPy, vectorised over N).

The general tree walk (:func:`~zmpwalk.robot.kinematics.com_sum`) costs a few (N, 3, 3) products
per body; the CoM placement evaluates the legs' CoM several times per call, so here the leg's
structure (:mod:`zmpwalk.robot.leg_model`) is used: after the yaw-pitch and hip-roll rotations the
thigh, tibia and ankle only pitch in one plane, so their contributions are 2-D rotations::

    S = m_leg H + R_pel (m_pel c_pel + Rx(hr) S_F),
    S_F = m_hip c_hip + m_th Ry(p1) c_th + m_ti (K + Ry(p2) c_ti) + m_an (P + Ry(p3) c_an)
          + m_ft (D + Ry(p3) Rx(ar) c_ft),
    p1 = hp, p2 = hp + k, p3 = hp + k + ap, K = Ry(p1) t, P = K + Ry(p2) s, D = P + Ry(p3) d

(F = the hip-roll frame). Tested equal to the tree walk to round-off.
"""

from __future__ import annotations

import numpy as np

from zmpwalk.robot.leg_model import LegGeometry
from zmpwalk.robot.mjcf_tree import KinematicTree


def _ry(c, s, v):
    """Ry(angle) v for component tuples; v = (x, y, z) of scalars or (N,) arrays."""
    return v[0] * c + v[2] * s, v[1], -v[0] * s + v[2] * c


def leg_com_sum(tree: KinematicTree, leg: LegGeometry, q_leg: np.ndarray) -> np.ndarray:
    """``sum_b m_b (p_b + R_b c_b)`` (N, 3) [kg m] over the leg's six bodies, in the torso frame."""
    m = tree.mass[leg.bodies]
    c = tree.com[leg.bodies]
    q0, hr, hp, k, ap, ar = q_leg.T
    p1, p2 = hp, hp + k
    p3 = p2 + ap
    c1, s1, c2, s2, c3, s3 = np.cos(p1), np.sin(p1), np.cos(p2), np.sin(p2), np.cos(p3), np.sin(p3)
    K = _ry(c1, s1, leg.thigh)
    Ps = _ry(c2, s2, leg.shank)
    P = (K[0] + Ps[0], K[1] + Ps[1], K[2] + Ps[2])
    Dd = _ry(c3, s3, leg.ankle_offset)
    D = (P[0] + Dd[0], P[1] + Dd[1], P[2] + Dd[2])
    ca, sa = np.cos(ar), np.sin(ar)
    cf = c[5]
    foot_local = (cf[0], cf[1] * ca - cf[2] * sa, cf[1] * sa + cf[2] * ca)  # Rx(ar) c_ft
    th, ti, an, ft = _ry(c1, s1, c[2]), _ry(c2, s2, c[3]), _ry(c3, s3, c[4]), _ry(c3, s3, foot_local)
    S = [
        m[1] * c[1][i] + m[2] * th[i] + m[3] * (K[i] + ti[i]) + m[4] * (P[i] + an[i]) + m[5] * (D[i] + ft[i])
        for i in range(3)
    ]
    ch, sh = np.cos(hr), np.sin(hr)
    n = len(q0)
    X = np.empty((n, 3))  # m_pel c_pel + Rx(hr) S_F, in the pelvis frame
    X[:, 0] = m[0] * c[0][0] + S[0]
    X[:, 1] = m[0] * c[0][1] + S[1] * ch - S[2] * sh
    X[:, 2] = m[0] * c[0][2] + S[1] * sh + S[2] * ch
    a = leg.yaw_axis
    cq, sq = np.cos(q0), np.sin(q0)
    if not sq.any() and (cq == 1.0).all():  # HipYawPitch at 0 everywhere (nao-v5, straight walking)
        return X + m.sum() * leg.hip
    cross = np.stack([a[1] * X[:, 2] - a[2] * X[:, 1], a[2] * X[:, 0] - a[0] * X[:, 2],
                      a[0] * X[:, 1] - a[1] * X[:, 0]], axis=1)  # fmt: skip
    rotated = X * cq[:, None] + cross * sq[:, None] + ((X @ a) * (1.0 - cq))[:, None] * a
    return rotated + m.sum() * leg.hip
