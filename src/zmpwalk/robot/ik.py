"""Analytic leg inverse kinematics, vectorised over N samples (pure NumPy).

Input: the foot pose in the torso frame, ``p_torso_foot (N, 3) [m]`` (the foot-frame origin: the
point of the sole plane under the ankle-roll axis) and ``R_torso_foot (N, 3, 3)``; output the six
leg angles ``(HipYawPitch, HipRoll, HipPitch, KneePitch, AnklePitch, AnkleRoll) [rad]``.

Exact solution (6 DOF, :func:`solve_leg`):

1. ankle-roll point ``A = p - R_torso_foot sole``; hip ``H`` in the foot frame ``v = R^T (H - A)``;
   the leg plane contains the foot x axis, so ``AnkleRoll = atan2(v_y, v_z)``;
2. in the ankle-pitch frame the hip sits at ``u = (v_x, |v_yz| - d)`` (d = roll-below-pitch
   offset); with thigh ``t`` and shank ``s`` as complex numbers ``z + i x`` (a rotation about y by
   theta multiplies by ``exp(i theta)``) the law of cosines gives
   ``cos(Knee + delta) = (|u|^2 - |t|^2 - |s|^2) / (2 |t| |s|)``, delta = arg s - arg t, knee
   flexion branch (Knee + delta >= 0); then ``AnklePitch = arg(t + e^{i Knee} s) - arg(-u) - Knee``;
3. the thigh orientation ``R_thigh = R Rx(-AnkleRoll) Ry(-(Knee + AnklePitch))`` is split as
   ``Rx(alpha) Rz(sigma HipYawPitch) Rx(HipRoll - alpha) Ry(HipPitch)`` where the yaw-pitch axis is
   ``sigma Rx(alpha) e_z`` (alpha = +-45 deg on the NAO), a Z-X-Y Euler decomposition that stays
   away from its singularity over the whole HipRoll range.

Fixed yaw-pitch angle (5 DOF, :func:`solve_leg` with ``hip_yaw_pitch``): the real NAO drives both
HipYawPitch hinges with one motor. With the angle given, the foot position and the sole normal are
reached exactly and the foot yaw (about the sole normal) is left free; its residual is returned.

Errors: a hip-ankle distance outside the leg's reach raises :class:`~zmpwalk.errors.Unreachable`
with ``distance`` = how far out of reach [m] (worst sample); an angle outside the MJCF range raises
:class:`JointLimitError` naming the joint, the value and the range. Never NaN angles.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.errors import InvalidParameter, Unreachable
from zmpwalk.robot.leg_model import LegGeometry
from zmpwalk.validate import check_array_finite

#: Angles this close beyond a limit [rad] count as on the limit (round-off), and are clipped.
LIMIT_TOLERANCE = 1e-9
#: Reach excess this small [m] counts as round-off at full stretch.
REACH_TOLERANCE = 1e-12


class JointLimitError(Unreachable):
    """An IK solution outside a joint's range.

    Attributes:
        joint: joint name; ``value``: its angle [rad]; ``lower``/``upper``: its range [rad];
        ``excess``: the angle beyond the limit [rad]; ``sample``: index of the worst sample;
        ``distance``: first-order foot displacement the excess stands for, ``excess`` times the
        distance from the joint to the foot frame origin at the zero pose [m].
    """

    def __init__(self, message: str, distance: float, joint: str, value: float, lower: float, upper: float, sample: int):
        super().__init__(message, distance)
        self.joint, self.value, self.lower, self.upper, self.sample = joint, value, lower, upper, sample
        self.excess = max(lower - value, value - upper)


@dataclass(frozen=True)
class LegSolution:
    """IK result for one leg.

    Attributes:
        q: (N, 6) leg angles [rad], hip to ankle.
        foot_yaw_error: (N,) achieved minus target foot yaw about the sole normal [rad]
            (zero for the exact 6-DOF solution).
    """

    q: np.ndarray
    foot_yaw_error: np.ndarray


def as_points(name: str, a, n: int | None = None) -> np.ndarray:
    """``a`` as an (N, 3) float array (a (3,) vector is one sample); checks shape and finiteness."""
    arr = np.asarray(a, dtype=float)
    if arr.ndim == 1 and arr.shape == (3,):
        arr = arr[None]
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise InvalidParameter(f"{name} has shape {np.shape(a)}; expected (N, 3)")
    if n is not None and arr.shape[0] != n:
        raise InvalidParameter(f"{name} has {arr.shape[0]} samples; expected {n}")
    return check_array_finite(name, arr)


def as_rotations(name: str, a, n: int) -> np.ndarray:
    """``a`` as (N, 3, 3) rotation matrices (a (3, 3) matrix is checked once and broadcast)."""
    arr = np.asarray(a, dtype=float)
    single = arr.shape == (3, 3)
    if not single and arr.shape != (n, 3, 3):
        raise InvalidParameter(f"{name} has shape {np.shape(a)}; expected (3, 3) or ({n}, 3, 3)")
    check_array_finite(name, arr)
    R = arr[None] if single else arr
    c0, c1, c2 = R[:, :, 0], R[:, :, 1], R[:, :, 2]
    dots = [np.einsum("ni,ni->n", x, y) for x, y in ((c0, c0), (c1, c1), (c2, c2), (c0, c1), (c0, c2), (c1, c2))]
    err = np.max(np.abs(np.stack(dots) - np.array([1, 1, 1, 0, 0, 0])[:, None]), axis=0)
    det = np.einsum("ni,ni->n", c0, np.cross(c1, c2))
    bad = (err > 1e-6) | (det < 0)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise InvalidParameter(
            f"{name}[{i}] is not a rotation matrix (max |R^T R - I| = {err[i]:.3g}, det = {det[i]:.3g})"
        )
    return np.broadcast_to(arr, (n, 3, 3)) if single else arr


def _wrap(a: np.ndarray) -> np.ndarray:
    """Angles wrapped to [-pi, pi)."""
    return np.remainder(a + np.pi, 2.0 * np.pi) - np.pi


def _planar_knee(leg: LegGeometry, dist: np.ndarray) -> np.ndarray:
    """Knee angle (N,) [rad] giving hip to ankle-pitch distance ``dist (N,)``; raises Unreachable."""
    t = leg.thigh[2] + 1j * leg.thigh[0]
    s = leg.shank[2] + 1j * leg.shank[0]
    l1, l2 = abs(t), abs(s)
    over = dist - (l1 + l2)
    under = abs(l1 - l2) - dist
    out = np.maximum(over, under)
    if (out > REACH_TOLERANCE).any():
        i = int(np.argmax(out))
        what = "beyond the stretched leg" if over[i] > under[i] else "closer than the folded leg"
        raise Unreachable(
            f"{leg.side} foot target is out of reach by {out[i] * 1e3:.4g} mm at sample {i}: "
            f"hip to ankle distance {dist[i]:.5f} m is {what} "
            f"(reach {abs(l1 - l2):.5f} to {l1 + l2:.5f} m)",
            float(out[i]),
        )
    cos_k = np.clip((dist**2 - l1**2 - l2**2) / (2.0 * l1 * l2), -1.0, 1.0)
    return np.arccos(cos_k) - np.angle(s / t)


def _check_limits(leg: LegGeometry, q: np.ndarray) -> np.ndarray:
    lo, hi = leg.lower, leg.upper
    excess = np.maximum(lo - q, q - hi)  # (N, 6)
    if (excess > LIMIT_TOLERANCE).any():
        i, j = np.unravel_index(int(np.argmax(excess)), excess.shape)
        name = leg.joint_names[j]
        lever = _lever(leg, j)
        raise JointLimitError(
            f"{name} = {q[i, j]:.6g} rad is out of range; expected {lo[j]:.6g} <= {name} <= {hi[j]:.6g} "
            f"(sample {i}, {excess[i, j]:.3g} rad beyond the limit)",
            float(excess[i, j] * lever), name, float(q[i, j]), float(lo[j]), float(hi[j]), int(i),
        )  # fmt: skip
    return np.clip(q, lo, hi)


def _lever(leg: LegGeometry, j: int) -> float:
    """Distance from joint ``j`` to the foot frame origin at the zero pose [m]."""
    below = [leg.thigh, leg.shank, leg.ankle_offset, leg.sole]
    start = {0: 0, 1: 0, 2: 0, 3: 1, 4: 2, 5: 3}[j]
    return float(np.linalg.norm(np.sum(below[start:], axis=0)))


def _roll_branch(y: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Roll angle in [-pi/2, pi/2] with ``(y, z) = rho (sin, cos)`` and the signed ``rho``.

    A roll joint's range lies well inside +-90 deg, so of the two solutions (roll, rho) and
    (roll +- pi, -rho) the first is the one that can satisfy the limits.
    """
    rho = np.hypot(y, z)
    flip = z < 0
    return np.arctan2(np.where(flip, -y, y), np.abs(z)), np.where(flip, -rho, rho)


def solve_leg(
    leg: LegGeometry,
    p_torso_foot,
    R_torso_foot,
    hip_yaw_pitch=None,
    check_limits: bool = True,
) -> LegSolution:
    """Leg angles putting the foot frame at the target, for N samples.

    Args:
        leg: the leg geometry (:func:`~zmpwalk.robot.leg_model.leg_geometry`).
        p_torso_foot: (N, 3) foot-frame origin in the torso frame [m].
        R_torso_foot: (N, 3, 3) or (3, 3) foot orientation in the torso frame.
        hip_yaw_pitch: None for the exact 6-DOF solution, else the imposed HipYawPitch angle
            (N,) or scalar [rad]; then position and sole normal are exact and the foot yaw
            residual is reported (models with the ankle roll below the pitch axis need None).
        check_limits: raise :class:`JointLimitError` outside the joint ranges.

    Returns:
        :class:`LegSolution`.
    """
    p = as_points("p_torso_foot", p_torso_foot)
    n = p.shape[0]
    R = as_rotations("R_torso_foot", R_torso_foot, n)
    if hip_yaw_pitch is not None:
        if leg.ankle_offset[2] != 0.0:
            raise InvalidParameter(f"{leg.side} leg: a fixed hip_yaw_pitch needs co-located ankle axes")
        hip_yaw_pitch = np.broadcast_to(np.asarray(hip_yaw_pitch, dtype=float), (n,))
        check_array_finite("hip_yaw_pitch", hip_yaw_pitch)
    return solve_leg_unchecked(leg, p, R, hip_yaw_pitch, check_limits)


def solve_leg_unchecked(
    leg: LegGeometry, p: np.ndarray, R: np.ndarray, hip_yaw_pitch: np.ndarray | None, check_limits: bool = True
) -> LegSolution:
    """:func:`solve_leg` without input validation (arrays already (N, 3), (N, 3, 3), (N,))."""
    A = p - np.einsum("nij,j->ni", R, leg.sole)
    if hip_yaw_pitch is None:
        q, yaw_err = _solve_exact(leg, A, R), np.zeros(p.shape[0])
    else:
        q, yaw_err = _solve_fixed_yaw_pitch(leg, A, R, hip_yaw_pitch)
    if check_limits:
        q = _check_limits(leg, q)
    return LegSolution(q, yaw_err)


#: Newton iterations of :func:`solve_leg_yaw_free` (each gains orders of magnitude; 6 reach 1e-12 rad).
YAW_FREE_ITERATIONS = 6


def solve_leg_yaw_free(leg: LegGeometry, p: np.ndarray, R: np.ndarray, check_limits: bool = True) -> LegSolution:
    """Exact 6-DOF solution, but where its HipYawPitch would leave the joint range the foot yaw
    about the sole normal is freed: the target is turned about its own z axis by the angle that
    puts HipYawPitch on the limit (Newton on that angle, a 1-D root, vectorised). Position and
    sole normal stay exact; ``foot_yaw_error`` reports the turn [rad].

    A pitched foot (toe-off, heel-strike) under a leg leaning sideways needs a little hip yaw
    (``Rx(hr) Ry(phi) Rx(-hr)`` is no pure pitch); nao-rcss3d's yaw-pitch range ends 1 deg past 0,
    so this is how it walks on its toes. Arrays as in :func:`solve_leg_unchecked`.
    """
    A = p - np.einsum("nij,j->ni", R, leg.sole)
    q = _solve_exact(leg, A, R)
    lo, hi = leg.lower[0], leg.upper[0]
    goal = np.clip(q[:, 0], lo, hi)
    yaw = np.zeros(len(q))
    bad = np.flatnonzero(np.abs(q[:, 0] - goal) > LIMIT_TOLERANCE)
    if bad.size:
        Rb, Ab, gb = R[bad], A[bad], goal[bad]
        psi = np.zeros(bad.size)
        h = 1e-6
        for _ in range(YAW_FREE_ITERATIONS):
            f = _solve_exact(leg, Ab, Rb @ _rz(psi))[:, 0] - gb
            df = (_solve_exact(leg, Ab, Rb @ _rz(psi + h))[:, 0] - gb - f) / h
            psi = psi - f / np.where(np.abs(df) > 1e-9, df, 1e-9)
        q[bad] = _solve_exact(leg, Ab, Rb @ _rz(psi))
        yaw[bad] = psi
    if check_limits:
        q = _check_limits(leg, q)
    return LegSolution(q, yaw)


def _rz(psi: np.ndarray) -> np.ndarray:
    c, s = np.cos(psi), np.sin(psi)
    out = np.zeros((len(psi), 3, 3))
    out[:, 0, 0], out[:, 0, 1], out[:, 1, 0], out[:, 1, 1], out[:, 2, 2] = c, -s, s, c, 1.0
    return out


def _rotate(a: np.ndarray, c: np.ndarray, s: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Rodrigues: ``x (N, 3)`` rotated about the unit axis ``a (3,)`` by the angle of ``(c, s) (N,)``
    (``x`` itself at a zero angle everywhere, e.g. nao-v5's HipYawPitch held at 0 in straight walking)."""
    if not s.any() and (c == 1.0).all():
        return x
    cross = np.stack([a[1] * x[:, 2] - a[2] * x[:, 1], a[2] * x[:, 0] - a[0] * x[:, 2],
                      a[0] * x[:, 1] - a[1] * x[:, 0]], axis=1)  # fmt: skip
    return x * c[:, None] + cross * s[:, None] + ((x @ a) * (1.0 - c))[:, None] * a


def _solve_exact(leg: LegGeometry, A: np.ndarray, R: np.ndarray) -> np.ndarray:
    v = np.einsum("nji,nj->ni", R, leg.hip - A)  # hip relative to the ankle-roll point, foot frame
    ar, rho = _roll_branch(v[:, 1], v[:, 2])
    u = (rho + leg.ankle_offset[2]) + 1j * v[:, 0]  # hip - ankle pitch point, ankle frame (z + i x)
    k = _planar_knee(leg, np.abs(u))
    t = leg.thigh[2] + 1j * leg.thigh[0]
    s = leg.shank[2] + 1j * leg.shank[0]
    ap = _wrap(np.angle(t + np.exp(1j * k) * s) - np.angle(-u) - k)
    # thigh axes R_thigh = R Rx(-ar) Ry(-(k + ap)), column by column
    c1, s1 = np.cos(ar)[:, None], -np.sin(ar)[:, None]
    c2, s2 = np.cos(k + ap)[:, None], -np.sin(k + ap)[:, None]
    R0, R1, R2 = R[:, :, 0], R[:, :, 1], R[:, :, 2]
    m1 = R1 * c1 + R2 * s1  # column y after Rx
    m2 = R2 * c1 - R1 * s1  # column z after Rx
    t0 = R0 * c2 - m2 * s2  # thigh x axis
    t2 = R0 * s2 + m2 * c2  # thigh z axis
    a = leg.yaw_axis
    sigma = np.sign(a[2])
    alpha = np.arctan2(-sigma * a[1], sigma * a[2])
    Q = np.array([[1.0, 0.0, 0.0], [0.0, np.cos(alpha), np.sin(alpha)], [0.0, -np.sin(alpha), np.cos(alpha)]])
    m_y = m1 @ Q.T  # column y of M = Rx(-alpha) R_thigh = Rz(sigma q0) Rx(hr - alpha) Ry(hp)
    b = np.arctan2(m_y[:, 2], np.hypot(m_y[:, 0], m_y[:, 1]))
    q0 = sigma * np.arctan2(-m_y[:, 0], m_y[:, 1])
    hp = np.arctan2(-(t0 @ Q[2]), t2 @ Q[2])
    return np.stack([q0, _wrap(b + alpha), hp, k, ap, ar], axis=1)


def _solve_fixed_yaw_pitch(leg: LegGeometry, A: np.ndarray, R: np.ndarray, q0: np.ndarray):
    a = leg.yaw_axis
    c0, s0 = np.cos(q0), np.sin(q0)
    v = _rotate(a, c0, -s0, A - leg.hip)  # R_pel^T (A - H): ankle relative to the hip, pelvis frame
    hr, rho = _roll_branch(v[:, 1], -v[:, 2])
    w_c = -rho + 1j * v[:, 0]  # ankle - hip in the hip-roll frame (z + i x)
    k = _planar_knee(leg, np.abs(w_c))
    t = leg.thigh[2] + 1j * leg.thigh[0]
    s = leg.shank[2] + 1j * leg.shank[0]
    hp = _wrap(np.angle(w_c) - np.angle(t + np.exp(1j * k) * s))
    zp = _rotate(a, c0, -s0, R[:, :, 2])  # target sole normal in the pelvis frame
    ch, sh = np.cos(hr), np.sin(hr)
    w = np.stack([zp[:, 0], ch * zp[:, 1] + sh * zp[:, 2], ch * zp[:, 2] - sh * zp[:, 1]], axis=1)  # Rx(-hr)
    ar = np.arctan2(-w[:, 1], np.hypot(w[:, 0], w[:, 2]))
    phi = np.arctan2(w[:, 0], w[:, 2])
    ap = _wrap(phi - hp - k)
    # achieved foot x axis R_pel Rx(hr) Ry(phi) Rx(ar) e_x = R_pel Rx(hr) (cos phi, 0, -sin phi)
    cp, sp = np.cos(phi), np.sin(phi)
    x_foot = _rotate(a, c0, s0, np.stack([cp, sp * sh, -sp * ch], axis=1))
    e0 = np.einsum("ni,ni->n", R[:, :, 0], x_foot)  # in the target foot frame: (cos, sin) of the yaw error
    e1 = np.einsum("ni,ni->n", R[:, :, 1], x_foot)
    return np.stack([q0, hr, hp, k, ap, ar], axis=1), np.arctan2(e1, e0)
