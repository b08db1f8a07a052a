"""Per-joint actuator facts shared by the robot constants modules.

Each robot's constants module holds one :class:`JointSpec` per joint; the MJCF file repeats the
numbers the simulator needs (``range``, ``forcerange``, ``kp``, ``kv``, ``damping``,
``armature``) and a test checks that the two agree.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class JointSpec:
    """Facts and servo settings of one hinge joint (NAO sign conventions, x fwd / y left / z up).

    Attributes:
        name: canonical NAO joint name, e.g. ``"LKneePitch"``.
        lower: lower joint limit [rad].
        upper: upper joint limit [rad].
        torque_limit: actuator force range, symmetric [N m] (MJCF ``forcerange``).
        speed_limit: maximum joint speed [rad/s]; MuJoCo cannot enforce it on a position actuator,
            the episode runner rate-limits the targets.
        r_over_kt2: joint-level winding constant R/Kt^2 [W/(N m)^2]; Joule power is
            ``r_over_kt2 * tau**2`` (NAO_FACTS 4.3).
        kp: position-servo stiffness [N m/rad].
        kv: position-servo damping [N m s/rad].
        damping: passive joint damping [N m s/rad] (assumption, facts list it as unknown).
        armature: reflected rotor inertia [kg m^2] (assumption, facts list it as unknown).
        actuated: whether an actuator drives this joint directly (False for the V5 RHipYawPitch,
            which follows LHipYawPitch through an equality constraint).
        rsg_name: RoboCup 3D perceptor/effector names ``"llj4/lle4"`` (rcss3d model only).
        rsg_sign: rsg angle = ``rsg_sign`` * NAO angle (rcss3d model only; 0 when not applicable).
    """

    name: str
    lower: float
    upper: float
    torque_limit: float
    speed_limit: float
    r_over_kt2: float
    kp: float
    kv: float
    damping: float
    armature: float
    actuated: bool = True
    rsg_name: str = ""
    rsg_sign: int = 0


def mirror_range(lower: float, upper: float) -> tuple[float, float]:
    """Range of the mirrored (other side) roll/yaw joint: ``(-upper, -lower)`` [rad]."""
    return -upper, -lower
