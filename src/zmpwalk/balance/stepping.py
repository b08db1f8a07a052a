"""Capture-point footstep adjustment (the step strategy), pure NumPy.

Where the ankle (CoP) strategy cannot hold the measured divergent component of motion (DCM, the
instantaneous capture point), the swing foot lands elsewhere: it is moved, while it swings, towards
where the DCM will be at its landing (Pratt et al. 2006; Englsberger et al. 2015; Khadiv et al.
2016), and the remaining ZMP / DCM / CoM reference is re-planned around the moved footholds.

**Foot offsets.** Each foot ``f`` carries a horizontal offset ``o_f`` [m] (world frame) from its
planned position. It changes only while the foot swings (planned single support on the other foot,
the swinging foot unloaded, more than ``freeze`` s before the planned landing); on the ground it is
held. It is realised in the joints by the linearised leg IK ``dq = dq_dxy[f] @ o_f`` (the hinge
motion that moves foot ``f`` by a unit horizontal vector relative to the torso, see
:mod:`zmpwalk.balance.reference`).

**Re-planned reference** (linear in the offsets, so exact for the pendulum). With ``s_f(t)`` the
planned share of the ZMP reference on foot ``f`` (1 in its single support, 0 in the other's, the
ZMP's position on the segment between the feet in double support), moving the footholds by
``o_f`` moves the ZMP reference by ``dp = sum_f s_f o_f``. The DCM of a ZMP reference is
``xi(t) = omega int_t^inf exp(-omega (s - t)) p(s) ds``, so with the offsets held from now on the
DCM reference moves by ``dxi = sum_f A_f(t) o_f`` with the precomputed weights
``A_f(t) = omega int_t^inf exp(-omega (s - t)) s_f(s) ds`` (backward recursion over the samples,
``A_f(end) = s_f(end)``: standing still at the end). The CoM reference follows its pendulum,
``dc' = omega (dxi - dc)`` (continuous from the current state: the CoM never jumps), and is
realised by the controller's CoM shift in the IK ``dq_dcom @ dc``.

**Step law.** During the swing of foot ``f`` (``tau`` s to its planned landing), ``e`` the DCM
error against the reference re-planned without the swing foot's own offset, and ``[-c_lo, c_hi]``
the range the stance sole lets the CoP move from the ZMP reference (sole minus ``margin``, per
axis): the part of ``e`` beyond that range grows as ``exp(omega t)`` (the CoP saturated), the rest
decays with the DCM feedback (``exp(-(k - 1) omega t)``), so at the landing

    e_land = clip(e, -c_lo, c_hi) exp(-(k - 1) omega tau) + (e - clip(e, -c_lo, c_hi)) exp(omega tau)

and the foot is sent to ``o* = deadband(e_land, d) / A_land`` (``A_land`` = the swing foot's DCM
weight at its landing, so that the re-planned DCM reference at the landing takes up ``e_land``
beyond the deadband ``d`` that the new stance foot's own ankle holds). ``o*`` is clipped to the
reach box (``max_forward``, ``max_back``, ``max_out``, ``max_in``: inwards is towards the other
foot, kept small so the feet never cross), the offset moves to ``o*`` at most ``max_speed`` m/s,
and a move that would take a joint closer than ``joint_margin`` to its range end is not made.
Without a push ``e`` stays inside the ankle's range and ``o* = 0``: the planned footholds.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.validate import check_range


@dataclass(frozen=True)
class StepGains:
    """Parameters of the step law (module docstring).

    Attributes:
        deadband_x, deadband_y: ``d`` per axis [m]. max_forward, max_back: sagittal reach of an
        offset [m]. max_out, max_in: lateral reach away from / towards the other foot [m].
        max_speed: offset rate limit [m/s]. freeze: no change in the last ``freeze`` s of a swing.
        replan: re-plan the ZMP / DCM / CoM reference around the offsets (else only the feet move).
        joint_margin: distance kept from every joint's range end [rad].
    """

    deadband_x: float = 0.02
    deadband_y: float = 0.01
    max_forward: float = 0.05
    max_back: float = 0.04
    max_out: float = 0.05
    max_in: float = 0.01
    max_speed: float = 0.5
    freeze: float = 0.1
    replan: bool = True
    joint_margin: float = 0.02

    def __post_init__(self) -> None:
        for name in ("deadband_x", "deadband_y", "max_forward", "max_back", "max_out", "max_in",
                     "freeze", "joint_margin"):
            check_range(name, getattr(self, name), 0.0, 0.2, "rad" if name == "joint_margin" else "m")
        check_range("max_speed", self.max_speed, 0.0, 5.0, "m/s", lo_open=True)


@dataclass(frozen=True, eq=False)
class StepReference:
    """What the step law needs per control sample of a plan (N samples, J hinges).

    Attributes:
        swing: (N,) index of the swinging foot (0 left, 1 right; -1 in double support).
        tau: (N,) time to the planned landing of the swinging foot [s] (0 in double support).
        share: (N, 2) planned share ``s_f`` of the ZMP reference on each foot.
        A: (N, 2) DCM weights ``A_f`` of the foot offsets.
        A_land: (N,) the swing foot's weight at its landing (1 in double support).
        dq_dxy: (N, J, 2, 2) hinge motion per unit horizontal move of foot f (axis 2) along x / y
            (axis 3) relative to the torso [rad/m].
    """

    swing: np.ndarray
    tau: np.ndarray
    share: np.ndarray
    A: np.ndarray
    A_land: np.ndarray
    dq_dxy: np.ndarray


def step_reference(support: np.ndarray, zmp: np.ndarray, feet: np.ndarray, omega: np.ndarray,
                   dt: float, dq_dxy: np.ndarray) -> StepReference:
    """Per-sample step data from the plan's support codes (N,), ZMP (N, 2), feet (N, 2, 3) and
    pendulum frequency (N,) [1/s] at sample spacing ``dt`` [s]."""
    support = np.asarray(support)
    n = len(support)
    swing = np.where(support == 1, 1, np.where(support == 2, 0, -1))
    seg = feet[:, 0, :2] - feet[:, 1, :2]
    left = np.clip(np.einsum("nk,nk->n", zmp - feet[:, 1, :2], seg)
                   / np.maximum(np.einsum("nk,nk->n", seg, seg), 1e-12), 0.0, 1.0)
    left = np.where(support == 1, 1.0, np.where(support == 2, 0.0, left))
    share = np.stack([left, 1.0 - left], axis=1)
    # the recursion in Python floats (the same IEEE operations as on NumPy rows, without their
    # per-call overhead)
    decay = np.exp(-omega * dt).tolist()
    sh = share.tolist()
    rows = [sh[-1]] * n
    a0, a1 = sh[-1]
    for i in range(n - 2, -1, -1):
        d, (s0, s1) = decay[i], sh[i]
        c = 1.0 - d
        a0, a1 = d * a0 + c * s0, d * a1 + c * s1
        rows[i] = [a0, a1]
    A = np.array(rows, dtype=float).reshape(n, 2)
    # end: the first sample of the next support phase (n in the last one)
    starts = np.flatnonzero(support[1:] != support[:-1]) + 1
    end = np.append(starts, n)[np.searchsorted(starts, np.arange(n), side="right")]
    swinging = swing >= 0
    tau = np.where(swinging, (end - np.arange(n)) * dt, 0.0)
    A_land = np.where(swinging, A[np.minimum(end, n - 1), np.maximum(swing, 0)], 1.0)
    return StepReference(swing=swing, tau=tau, share=share, A=A, A_land=A_land, dq_dxy=dq_dxy)


def deadband(x: np.ndarray, d) -> np.ndarray:
    """``sign(x) max(|x| - d, 0)`` elementwise."""
    return np.sign(x) * np.maximum(np.abs(x) - d, 0.0)


def landing_error(e: np.ndarray, c_lo: np.ndarray, c_hi: np.ndarray, omega: np.ndarray,
                  tau: np.ndarray, k_dcm: float) -> np.ndarray:
    """Predicted DCM error at the landing (module docstring), all (b, 2) but omega, tau (b,)."""
    held = np.clip(e, -c_lo, c_hi)
    om_tau = (omega * tau)[:, None]
    return held * np.exp(-(k_dcm - 1.0) * om_tau) + (e - held) * np.exp(om_tau)


def target_offset(e_land: np.ndarray, A_land: np.ndarray, swing: np.ndarray,
                  g: StepGains) -> np.ndarray:
    """Offset ``o*`` (b, 2) of the swinging foot ``swing`` (b,) (0 left, 1 right), in reach."""
    want = deadband(e_land, np.array([g.deadband_x, g.deadband_y])) / np.maximum(A_land, 0.3)[:, None]
    out_sign = np.where(swing == 0, 1.0, -1.0)  # away from the other foot: +y for the left foot
    y_lo = np.where(out_sign > 0, -g.max_in, -g.max_out)
    y_hi = np.where(out_sign > 0, g.max_out, g.max_in)
    return np.stack([np.clip(want[:, 0], -g.max_back, g.max_forward),
                     np.clip(want[:, 1], y_lo, y_hi)], axis=1)


def rate_limit(current: np.ndarray, target: np.ndarray, max_step: float) -> np.ndarray:
    """``current`` moved towards ``target`` by at most ``max_step`` (Euclidean, rows)."""
    d = target - current
    n = np.linalg.norm(d, axis=-1, keepdims=True)
    return current + d * np.minimum(1.0, max_step / np.maximum(n, 1e-12))
