"""What the balance controller needs from a planned walk, precomputed per control sample (NumPy).

For every control sample ``i`` of the plan (N of them), with the planned hinge angles ``q_i``:

* ``com_t[i]`` (3,) and ``foot_t[i]`` (2, 3): the whole-body CoM and the two foot-frame origins in
  the **torso frame** (forward kinematics of every link), and their Jacobians ``J_com[i]`` (3, J)
  and ``J_foot[i]`` (2, 3, J) with respect to the leg hinge angles, from the same forward
  kinematics: for hinge j at ``o_j`` with axis ``a_j``, ``dc/dq_j = (m_j / M) a_j x (c_j - o_j)``
  (``m_j``, ``c_j`` the mass and CoM of the links it moves) and ``dp_f/dq_j = a_j x (p_f - o_j)``
  for the hinges of foot f's leg.
  The estimator linearises around the plan: ``c_t(q) = com_t + J_com (q - q_i)``; with the
  600 N m/rad leg servos the joints stay within ~2 mrad of the plan (tracking_rms_rad), where the
  linearisation error is ~1e-6 m.
* ``dq_dcom[i]`` (J, 2): the hinge motion that moves the whole-body CoM by a unit horizontal
  vector with both feet fixed and the torso upright (the legs' IK at the torso shifted by 1 mm in
  x and y, divided by the CoM shift it produced). The controller's CoM shift is realised as
  ``dq = dq_dcom @ dc``: a linearised IK correction.
* ``dq_dfoot[i]`` (J, 2): the hinge motion that raises the left / right foot by a unit height
  relative to the torso (the leg's IK at the foot raised by 1 mm): a leg-length change, used by
  the foot-force difference control.
* the plan's CoM (position, velocity), ZMP, feet and support phase, and the pendulum frequency
  ``omega = sqrt(g / (z_com - z_sole))`` [1/s].
* with ``heading=True``, the heading law's data (law 10 of :mod:`zmpwalk.balance.controller`):
  ``J_yaw[i]`` (2, J), the rate of each foot's yaw about the torso's z axis per hinge (the z
  components of the hinge axes of its leg, torso frame), ``dq_dyaw[i]`` (J,), the hinge motion
  that turns the left foot by +1/2 and the right by -1/2 rad about the torso's z axis (a unit
  relative yaw, left minus right: on nao-rcss3d the legs' IK at the feet turned by +-0.5 mrad; on
  nao-v5, whose one HipYawPitch motor turns both feet, the legs' IK at that motor's angle moved by
  1 mrad, the feet keeping position and sole normal, divided by the relative yaw it gives, at least
  :data:`MIN_TURN`). The planned torso does not turn, so a foot's planned yaw relative to it is
  its planned world yaw, and the law compares the measured world yaw with it directly.
* with ``stepping=True``, the capture-point step law's data (:mod:`zmpwalk.balance.stepping`):
  ``dq_dxy[i]`` (J, 2, 2), the hinge motion that moves foot f by a unit horizontal vector (x, y)
  relative to the upright torso (the leg's IK at the foot moved by 1 mm, the other foot fixed),
  plus the support timing and DCM weights of :func:`~zmpwalk.balance.stepping.step_reference`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.balance.stepping import StepReference, step_reference
from zmpwalk.gait import WalkPlan
from zmpwalk.robot import Robot, rot_z
from zmpwalk.robot.kinematics import axis_rotation, com_sum, forward_kinematics, site_pose
from zmpwalk.robot.whole_body import solve_legs, solve_legs_moved

GRAVITY = 9.81
#: Finite-difference step of the torso shift and foot lift [m] (and of the feet's turn [rad]).
H_P = 1e-3
#: The smallest relative foot yaw per unit of nao-v5's shared HipYawPitch the heading law divides
#: by [rad/rad], a guard: measured 1.414-1.431 over a flat-footed 0.18 m / 0.6 s walk and
#: 1.414-1.611 with a 0.25 rad toe-off (where turning the feet with the motor free asked 10-28 rad
#: of it per rad of turn).
MIN_TURN = 0.5


@dataclass(frozen=True, eq=False)
class BalanceReference:
    """Per-sample references of one planned walk (N samples, J hinges, see the module docstring).

    Attributes:
        q: (N, J) planned hinge angles [rad]. com_t: (N, 3) [m]. foot_t: (N, 2, 3) [m] (left, right).
        J_com: (N, 3, J) [m/rad]. J_foot: (N, 2, 3, J) [m/rad]. dq_dcom: (N, J, 2) [rad/m].
        dq_dfoot: (N, J, 2) [rad/m] (left, right foot height). dq_dcom is None when the
        references were built without the CoM shift (``com_shift=False``).
        com: (N, 3) planned CoM [m]; com_vel: (N, 3) [m/s]; zmp: (N, 2) [m]; feet: (N, 2, 3) [m].
        support: (N,) support codes (0 double, 1 left, 2 right). omega: (N,) [1/s].
        leg_hinges: (L,) hinge indices of the leg joints (the only ones the Jacobians cover).
        step: the step law's data (``stepping=True``), else None.
        J_yaw: (N, 2, J) [1] foot yaw rate per hinge; dq_dyaw: (N, J) [rad/rad] (``heading=True``,
            else None).
    """

    q: np.ndarray
    com_t: np.ndarray
    foot_t: np.ndarray
    J_com: np.ndarray
    J_foot: np.ndarray
    dq_dcom: np.ndarray | None
    dq_dfoot: np.ndarray
    com: np.ndarray
    com_vel: np.ndarray
    zmp: np.ndarray
    feet: np.ndarray
    support: np.ndarray
    omega: np.ndarray
    leg_hinges: np.ndarray
    step: StepReference | None = None
    J_yaw: np.ndarray | None = None
    dq_dyaw: np.ndarray | None = None


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a x b`` of (3, N) component rows (the products and differences of ``np.cross``)."""
    return np.stack([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def _times(R: np.ndarray, R_aos: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``R v`` (3, N) of a rotation, (3, 3, N) ``R`` and the same (N, 3, 3) ``R_aos``, and a
    (3,) vector: for a vector along an axis the scaled column of R (``+ 0.0`` as the product's
    zero terms give: exact in any summation order), else ``R_aos @ v`` itself."""
    nz = np.flatnonzero(v)
    if len(nz) == 1:
        return R[:, nz[0]] * v[nz[0]] + 0.0
    return (R_aos @ v).T


def _jacobians(robot: Robot, q: np.ndarray, legs: np.ndarray):
    """Torso-frame CoM (N, 3), feet (N, 2, 3) and their hinge Jacobians (N, 3, J), (N, 2, 3, J).

    Computed on the forward kinematics' (body, component, sample) layout, every entry a
    contiguous (N,) row (the link CoMs ``p + R c`` by one einsum on the (N, body, 3, 3) layout),
    the hinge axes ``R a`` as columns of R (the NAO's hinges but HipYawPitch lie along a body
    axis), the cross products as ``np.cross`` forms them: the same numbers as the (N, ...) form
    with matmul and np.cross (tests/balance/test_balance.py)."""
    tree = robot.tree
    poses = forward_kinematics(tree, q)
    n, J = q.shape
    nb = len(tree.body_names)
    assert np.array_equal(poses.index, np.arange(nb))
    P = poses.p.transpose(1, 2, 0)  # (nb, 3, N) views of the kinematics' own arrays
    R = poses.R.transpose(1, 2, 3, 0)  # (nb, 3, 3, N)
    mass = tree.mass
    # link CoMs: the einsum on the (N, nb, 3, 3) layout (its summation order is the platform's)
    R_aos = np.ascontiguousarray(poses.R)
    x = poses.p + np.einsum("nbij,bj->nbi", R_aos, tree.com)
    x = x.transpose(1, 2, 0)  # (nb, 3, N)
    sub_m = mass.astype(float).copy()
    sub_mx = mass[:, None, None] * x
    for b in range(nb - 1, 0, -1):  # bodies come after their parents
        par = int(tree.parent[b])
        sub_m[par] += sub_m[b]
        sub_mx[par] += sub_mx[b]
    M = robot.total_mass
    com = sub_mx[0] / M
    body_of = {int(tree.joint_index[b]): b for b in range(nb) if tree.joint_index[b] >= 0}
    axes = {int(j): _times(R[b], R_aos[:, b], tree.axis[b]) for j in legs for b in [body_of[int(j)]]}
    feet, J_foot = [], np.zeros((2, 3, J, n))
    J_com = np.zeros((3, J, n))
    for f, side in enumerate(("left", "right")):
        fb, off = tree.sites[robot.constants.FOOT_SITES[side]]
        pf = P[fb] + _times(R[fb], R_aos[:, fb], off)
        feet.append(pf)
        for j, b in _foot_hinges(robot, side, legs, body_of):
            J_foot[f, :, j] = _cross(axes[j], pf - P[b])
    for j in legs:
        b = body_of[int(j)]
        J_com[:, j] = sub_m[b] / M * _cross(axes[int(j)], sub_mx[b] / sub_m[b] - P[b])
    return (np.ascontiguousarray(com.T), np.ascontiguousarray(np.stack(feet).transpose(2, 0, 1)),
            np.ascontiguousarray(J_com.transpose(2, 0, 1)), np.ascontiguousarray(J_foot.transpose(3, 0, 1, 2)))


def _foot_hinges(robot: Robot, side: str, legs: np.ndarray, body_of: dict[int, int]) -> list[tuple[int, int]]:
    """``(hinge, body)`` of the hinges among ``legs`` that move the ``side`` foot (its chain to
    the root); ``body_of`` maps a hinge index to the body it turns."""
    tree = robot.tree
    chain, b = set(), tree.sites[robot.constants.FOOT_SITES[side]][0]
    while b > 0:
        chain.add(b)
        b = int(tree.parent[b])
    return [(int(j), body_of[int(j)]) for j in legs if body_of[int(j)] in chain]


def _yaw_jacobian(robot: Robot, q: np.ndarray, legs: np.ndarray) -> np.ndarray:
    """(N, 2, J): each foot's yaw rate about the torso's z axis per hinge, the z component of the
    (torso-frame) axis of every hinge of its leg, 0 for the other hinges."""
    tree = robot.tree
    poses = forward_kinematics(tree, q)
    n, J = q.shape
    body_of = {int(tree.joint_index[b]): b for b in range(len(tree.body_names)) if tree.joint_index[b] >= 0}
    out = np.zeros((n, 2, J))
    for f, side in enumerate(("left", "right")):
        for j, b in _foot_hinges(robot, side, legs, body_of):
            out[:, f, j] = poses.R[:, b, 2] @ tree.axis[b]
    return out


def _com_and_feet(robot: Robot, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Torso-frame CoM (N, 3) and foot-frame origins (N, 2, 3) of hinge angles q (N, J)."""
    poses = forward_kinematics(robot.tree, q)
    feet = np.stack([site_pose(robot.tree, poses, robot.constants.FOOT_SITES[s])[0]
                     for s in ("left", "right")], axis=1)
    return com_sum(robot.tree, q) / robot.total_mass, feet


def _com(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Torso-frame CoM (N, 3) of hinge angles q (N, J) (the CoM of :func:`_com_and_feet`)."""
    return com_sum(robot.tree, q) / robot.total_mass


def balance_reference(robot: Robot, plan: WalkPlan, q: np.ndarray,
                      p_world_torso: np.ndarray, com_shift: bool = True,
                      stepping: bool = False, heading: bool = True) -> BalanceReference:
    """References of ``plan`` whose IK gave hinge angles ``q (N, J)`` at torso positions (N, 3).

    ``com_shift=False`` skips ``dq_dcom`` (two IK solves and CoM sums, about 40 % of the work),
    which only the CoM-shift law and the stepping's re-planned CoM use. ``stepping`` adds the
    capture-point step law's data (4 more one-leg IKs of the walk: each foot moved along x and
    y; like the 2 foot lifts, only the moved leg is re-solved, :func:`solve_legs_moved`, the
    unmoved leg's solve shared); with ``com_shift=False`` it then
    supplies ``dq_dcom`` from those: moving the torso by ``d`` with the feet fixed moves both
    feet by ``-d`` relative to it, and the CoM by ``d + J_com dq`` (agrees with the IK's
    ``dq_dcom`` to 2 %, see the tests). ``heading`` adds the heading law's data (one more IK of
    both legs and one forward kinematics of the walk).
    """
    s = plan.samples()
    q = np.asarray(q, float)
    n, J = q.shape
    c = robot.constants
    legs = np.array(sorted(robot.tree.joint(j) for side in ("left", "right")
                           for j in c.LEG_JOINTS[side]))
    com_t, foot_t, J_com, J_foot = _jacobians(robot, q, legs)
    # the planned foot poses the IK solved (yaw and the toe-off / heel-strike pitch)
    y_axis = np.array([0.0, 1.0, 0.0])
    R_l = rot_z(s.left_yaw) @ axis_rotation(y_axis, np.asarray(s.left_pitch, float))
    R_r = rot_z(s.right_yaw) @ axis_rotation(y_axis, np.asarray(s.right_pitch, float))
    hyp = np.zeros(n) if robot.shared_hip_yaw_pitch else None
    base = p_world_torso + com_t  # world CoM (torso upright)
    dq_dcom = None
    if com_shift:
        dq = np.zeros((n, J, 2))
        dc = np.zeros((n, 2, 2))
        for k in range(2):
            shift = np.zeros(3)
            shift[k] = H_P
            qs = solve_legs(robot, p_world_torso + shift, np.eye(3), s.left_pos, R_l, s.right_pos,
                            R_r, q_upper=q, hip_yaw_pitch=hyp, check_limits=False).q
            dq[:, :, k] = (qs - q) / H_P
            dc[:, :, k] = ((p_world_torso + shift + _com(robot, qs) - base)[:, :2]) / H_P
        dq_dcom = dq @ np.linalg.inv(dc)
    # each foot lifted (dq_dfoot) and, for the stepping, moved along x and y (dq_dxy) by H_P,
    # the other foot fixed: one leg IK per move (solve_legs_moved)
    keys = [(f, k) for f in range(2) for k in ((2, 0, 1) if stepping else (2,))]  # (foot, axis)
    solved = dict(zip(keys, solve_legs_moved(
        robot, p_world_torso, np.eye(3), s.left_pos, R_l, s.right_pos, R_r,
        [(f, H_P * np.eye(3)[k]) for f, k in keys], q_upper=q, hip_yaw_pitch=hyp,
        check_limits=False), strict=True))
    dq_dfoot = np.stack([(solved[f, 2] - q) / H_P for f in (0, 1)], axis=2)
    z = s.com_pos[:, 2] - 0.5 * (s.left_pos[:, 2] + s.right_pos[:, 2])
    omega = np.sqrt(GRAVITY / z)
    feet = np.stack([s.left_pos, s.right_pos], axis=1)
    step = None
    if stepping:
        dq_dxy = np.zeros((n, J, 2, 2))
        for f in range(2):
            for k in range(2):
                dq_dxy[:, :, f, k] = (solved[f, k] - q) / H_P
        step = step_reference(s.support, s.zmp, feet, omega, float(s.t[1] - s.t[0]), dq_dxy)
        if dq_dcom is None:  # from the feet's derivatives: the torso moved by d = both feet by -d
            dq_torso = -(dq_dxy[:, :, 0] + dq_dxy[:, :, 1])  # (N, J, 2)
            dc_torso = np.eye(2) + J_com[:, :2] @ dq_torso  # CoM per torso shift (N, 2, 2)
            dq_dcom = dq_torso @ np.linalg.inv(dc_torso)
    J_yaw = dq_dyaw = None
    if heading:  # law 10: the feet turned apart about the torso's z axis
        J_yaw = _yaw_jacobian(robot, q, legs)
        if robot.shared_hip_yaw_pitch:  # one motor turns both feet: its angle moved by H_P
            hyp_j = robot.tree.joint(c.LEG_JOINTS["left"][0])
            qh = solve_legs(robot, p_world_torso, np.eye(3), s.left_pos, R_l, s.right_pos, R_r, q_upper=q,
                            hip_yaw_pitch=q[:, hyp_j] + H_P, check_limits=False).q
            dq_h = (qh - q) / H_P
            turn = np.einsum("nj,nj->n", J_yaw[:, 0] - J_yaw[:, 1], dq_h)  # relative yaw per unit
            dq_dyaw = dq_h / np.copysign(np.maximum(np.abs(turn), MIN_TURN), turn)[:, None]
        else:  # each leg turns its own foot by +-H_P / 2
            half = 0.5 * H_P * np.ones(n)
            qy = solve_legs(robot, p_world_torso, np.eye(3), s.left_pos, rot_z(half) @ R_l, s.right_pos,
                            rot_z(-half) @ R_r, q_upper=q, check_limits=False).q
            dq_dyaw = (qy - q) / H_P
    return BalanceReference(
        q=q, com_t=com_t, foot_t=foot_t, J_com=J_com, J_foot=J_foot, dq_dcom=dq_dcom, dq_dfoot=dq_dfoot,
        com=s.com_pos, com_vel=s.com_vel, zmp=s.zmp,
        feet=feet, support=np.asarray(s.support), omega=omega, leg_hinges=legs, step=step,
        J_yaw=J_yaw, dq_dyaw=dq_dyaw,
    )
