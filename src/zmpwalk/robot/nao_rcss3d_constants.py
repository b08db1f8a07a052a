"""Constants of the ``nao-rcss3d`` model (RoboCup 3D simulation league NAO, type 0, facts 5).

The rsg frame (x right, y forward, z up) is converted to ours (x forward, y left, z up):
``(x, y, z)_ours = (y, -x, z)_rsg``. Joints use the canonical NAO names and NAO sign conventions
(positive KneePitch = flexion, negative HipPitch = thigh forward); where the rsg axis points the
other way the range is negated and :attr:`JointSpec.rsg_sign` is -1 (rsg angle = sign * NAO angle).

* Torque limit 10 N m and speed limit 6.1395 rad/s on every joint (facts 5.1, type 0).
* R/Kt^2: the value of the real NAO joint each joint stands for (facts 4.3), so energies are
  comparable across the two models.
* Servo gains (assumption; rcssserver3d drives ODE velocity motors, the agent closes the position
  loop): kp 600 N m/rad, kv 6 N m s/rad on legs (kp 100 and 300 let an open-loop walk fall: tracking errors of 0.05-0.1 rad), 20 / 0.2 on head and arms.
* Armature: the reflected rotor inertia of the real NAO joint each joint stands for (rotor inertia
  x gear ratio^2, as on ``nao-v5``: 0.0101 kg m^2 at the ratio-201.3 joints, 0.0043 at ratio
  130.85, 0.0023 / 0.0030 at the head and arms), consistent with the NAO motors' R/Kt^2 used for
  the energy. ODE has no rotor inertia; the 0.002 kg m^2 regulariser used before made the swing
  ankle a 0.0026 kg m^2 joint under a 6 N m s/rad servo damping, whose implicit-step error made
  the energy depend on the physics step (0.06 m / 0.6 s: +29 % at 1 ms against 0.25 ms; measured
  in issue 12). Damping 0.01 N m s/rad (ODE: none; the rsg drag of 0.01 on bodies is not modelled).
* The hip yaw-pitch joints are independent, with one actuator each (facts 5.3).
"""

from __future__ import annotations

import math

from zmpwalk.robot.joint_table import JointSpec
from zmpwalk.robot.sensor_names import torque_sensors

NAME = "nao-rcss3d"
MJCF_FILE = "nao_rcss3d.xml"
KEYFRAME = "standing"
ROOT_BODY = "torso"
ROOT_JOINT = "root"

JOINT_NAMES: tuple[str, ...] = (
    "HeadYaw", "HeadPitch",
    "LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll",
    "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll",
    "RHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll",
    "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll",
)  # fmt: skip

LEG_JOINTS: dict[str, tuple[str, ...]] = {
    side: tuple(f"{p}{j}" for j in ("HipYawPitch", "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll"))
    for side, p in (("left", "L"), ("right", "R"))
}
SHARED_HIP_YAW_PITCH = False
ACTUATOR_JOINTS: dict[str, str] = {j: j for j in JOINT_NAMES}
ACTUATOR_NAMES: tuple[str, ...] = tuple(ACTUATOR_JOINTS)

TORQUE_LIMIT = 10.0  #: [N m], every hinge (hingejoint.rsg setMaxMotorForce)
SPEED_LIMIT = 6.1395  #: [rad/s], pi * 351.77 / 180 (type 0)
_D = math.pi / 180.0

# name -> (rsg perceptor/effector, rsg sign, range in NAO sign [deg], R/Kt^2 of the NAO joint, gains)
_TABLE = {
    "HeadYaw": ("hj1/he1", 1, (-120, 120), 3.5, "arm"),
    "HeadPitch": ("hj2/he2", -1, (-45, 45), 2.7, "arm"),
    "LShoulderPitch": ("laj1/lae1", -1, (-120, 120), 3.5, "arm"),
    "LShoulderRoll": ("laj2/lae2", 1, (-1, 95), 2.7, "arm"),
    "LElbowYaw": ("laj3/lae3", 1, (-120, 120), 3.5, "arm"),
    "LElbowRoll": ("laj4/lae4", 1, (-90, 1), 2.7, "arm"),
    "RShoulderPitch": ("raj1/rae1", -1, (-120, 120), 3.5, "arm"),
    "RShoulderRoll": ("raj2/rae2", 1, (-95, 1), 2.7, "arm"),
    "RElbowYaw": ("raj3/rae3", 1, (-120, 120), 3.5, "arm"),
    "RElbowRoll": ("raj4/rae4", 1, (-1, 90), 2.7, "arm"),
    "LHipYawPitch": ("llj1/lle1", 1, (-90, 1), 0.35, "leg"),
    "LHipRoll": ("llj2/lle2", 1, (-25, 45), 0.35, "leg"),
    "LHipPitch": ("llj3/lle3", -1, (-100, 25), 0.82, "leg"),
    "LKneePitch": ("llj4/lle4", -1, (-1, 130), 0.82, "leg"),
    "LAnklePitch": ("llj5/lle5", -1, (-75, 45), 0.82, "leg"),
    "LAnkleRoll": ("llj6/lle6", 1, (-45, 25), 0.35, "leg"),
    "RHipYawPitch": ("rlj1/rle1", 1, (-90, 1), 0.35, "leg"),
    "RHipRoll": ("rlj2/rle2", 1, (-45, 25), 0.35, "leg"),
    "RHipPitch": ("rlj3/rle3", -1, (-100, 25), 0.82, "leg"),
    "RKneePitch": ("rlj4/rle4", -1, (-1, 130), 0.82, "leg"),
    "RAnklePitch": ("rlj5/rle5", -1, (-75, 45), 0.82, "leg"),
    "RAnkleRoll": ("rlj6/rle6", 1, (-25, 45), 0.35, "leg"),
}
_GAINS = {"leg": (600.0, 6.0), "arm": (20.0, 0.2)}  # kp [N m/rad], kv [N m s/rad]
DAMPING = 0.01  #: [N m s/rad]


def _armature(name: str) -> float:
    """Reflected rotor inertia [kg m^2] of the real NAO joint ``name`` stands for (nao-v5's
    table; RHipYawPitch, passive on the real robot, takes LHipYawPitch's motor)."""
    from zmpwalk.robot import nao_v5_constants as v5

    return v5.JOINTS["LHipYawPitch" if name == "RHipYawPitch" else name].armature


def _spec(name: str) -> JointSpec:
    rsg, sign, (lo, hi), rkt2, gains = _TABLE[name]
    kp, kv = _GAINS[gains]
    return JointSpec(
        name, lo * _D, hi * _D, TORQUE_LIMIT, SPEED_LIMIT, rkt2, kp, kv, DAMPING, _armature(name),
        True, rsg, sign,
    )  # fmt: skip


JOINTS: dict[str, JointSpec] = {j: _spec(j) for j in JOINT_NAMES}
#: NAO joint name -> rsg effector name (e.g. ``"LKneePitch" -> "lle4"``).
RSG_EFFECTORS: dict[str, str] = {j: _TABLE[j][0].split("/")[1] for j in JOINT_NAMES}
#: NAO joint name -> rsg hinge perceptor name (e.g. ``"LKneePitch" -> "llj4"``).
RSG_PERCEPTORS: dict[str, str] = {j: _TABLE[j][0].split("/")[0] for j in JOINT_NAMES}

UPPER_BODY_POSE: dict[str, float] = {
    "HeadYaw": 0.0, "HeadPitch": 0.0,
    "LShoulderPitch": 1.4, "LShoulderRoll": 0.2, "LElbowYaw": -1.2, "LElbowRoll": -0.5,
    "RShoulderPitch": 1.4, "RShoulderRoll": -0.2, "RElbowYaw": 1.2, "RElbowRoll": 0.5,
}  # fmt: skip

TORSO_SITE = "torso"
IMU_SITE = "imu"
FOOT_SITES = {"left": "l_foot", "right": "r_foot"}
SOLE_SITES = {"left": "l_sole", "right": "r_sole"}
FOOT_BODIES = {"left": "lfoot", "right": "rfoot"}
SOLE_GEOMS = {"left": "lfoot", "right": "rfoot"}
FOOT_HEIGHT = 0.045  #: ankle-roll axis above the sole [m] (facts 5.3)
#: foot box in the foot frame [m]: front, back, inner, outer edge (0.16 x 0.08 box, 0.03 ahead).
SOLE_FRONT, SOLE_BACK, SOLE_INNER, SOLE_OUTER = 0.110, 0.050, 0.040, 0.040

TORQUE_SENSORS: dict[str, str] = torque_sensors(ACTUATOR_NAMES)

PHYSICS_TIMESTEP = 0.002  #: [s]
FOOT_FRICTION = 1.0  #: sliding friction (rcssserver3d: ODE default mu = infinity, facts 5.1)
