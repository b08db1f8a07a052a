"""Constants of the ``nao-v5`` model (real NAO H25 V5): names, limits and servo settings.

Numbers come from ``shared/nao/NAO_FACTS.md``: joint limits and speed limits from the V5 URDF
table (facts 2.1, 2.2), R/Kt^2 from facts 4.3 ("suggested" column), stall torques from facts 4.3
(joint-level table, Portescap motors of the V6 datasheet, believed identical to V4/V5's).

Modelling choices (assumptions; the facts list damping, armature and servo gains as unknown):

* Torque limit = the joint-level **stall torque** of the motor (13.09 N m for the ratio-201.3
  joints, 8.51 N m for ratio 130.85, 2.15 / 2.48 N m for the head/arm ratios 150.27 / 173.22,
  0.48 N m for the wrist). The URDF efforts (3.348 / 3.023 N m for the legs) are believed to be
  NAOqi's software limits, close to the motors' continuous torques (3.58 / 2.33 N m); with them a
  position servo saturates in single support of a bent-knee walk. The stall torque is what the
  motor can physically deliver for a short time; energy costs penalise high torques anyway. The
  URDF effort and continuous torque are kept in :data:`URDF_EFFORT` / :data:`CONTINUOUS_TORQUE`
  so callers can flag exceedances.
* Armature = assumed rotor inertia x gear ratio^2: 2.5e-7 kg m^2 for the 22 mm leg motors,
  1.0e-7 kg m^2 for the arm/head/wrist motors.
* Damping: small passive gear-train viscous friction, 0.05 N m s/rad on legs, 0.02 on arms/head,
  0.005 on the wrists.
* Servo gains: kp 600 N m/rad / kv 6 N m s/rad on legs (kp 100 let an open-loop walk fall), 20 / 0.2 on head and arms, 2 / 0.02
  on the wrists; damped close to critically against the armature. Standing on plain position
  targets the robot sags by about 0.4 mm of torso travel (ankle torque 0.8 N m / kp); the standing
  keyframe's ctrl adds the holding torque / kp so it stands still to ~0.01 mm.
* HipYawPitch: one motor drives both hinges (facts 2.1). The actuator ``HipYawPitch`` acts on
  ``LHipYawPitch``; ``RHipYawPitch`` follows through ``<equality><joint>``. The armature is put on
  the actuated hinge only.
"""

from __future__ import annotations

from zmpwalk.robot.joint_table import JointSpec
from zmpwalk.robot.sensor_names import torque_sensors

NAME = "nao-v5"
MJCF_FILE = "nao_v5.xml"
KEYFRAME = "standing"
ROOT_BODY = "torso"
ROOT_JOINT = "root"

#: Hinge joints in MJCF (= qpos) order, NAOqi body order: head, left arm, left leg, right leg, right arm.
JOINT_NAMES: tuple[str, ...] = (
    "HeadYaw", "HeadPitch",
    "LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw",
    "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll",
    "RHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll",
    "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw",
)  # fmt: skip

LEG_JOINTS: dict[str, tuple[str, ...]] = {
    side: tuple(f"{p}{j}" for j in ("HipYawPitch", "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll"))
    for side, p in (("left", "L"), ("right", "R"))
}

#: The one motor of both hip yaw-pitch hinges.
SHARED_HIP_YAW_PITCH = True
HIP_YAW_PITCH_ACTUATOR = "HipYawPitch"

#: actuator name -> the joint it drives, in MJCF actuator (= ctrl) order.
ACTUATOR_JOINTS: dict[str, str] = {
    (HIP_YAW_PITCH_ACTUATOR if j == "LHipYawPitch" else j): j
    for j in JOINT_NAMES
    if j != "RHipYawPitch"
}
ACTUATOR_NAMES: tuple[str, ...] = tuple(ACTUATOR_JOINTS)

# --- groups by gear ratio (facts 4.1, 4.3) -------------------------------------------------------
_GROUP = {  # ratio, stall torque [N m], continuous [N m], R/Kt^2, rotor inertia [kg m^2]
    "A201": (201.3, 13.09, 3.58, 0.35, 2.5e-7),
    "B130": (130.85, 8.51, 2.33, 0.82, 2.5e-7),
    "C150": (150.27, 2.15, 0.93, 3.5, 1.0e-7),
    "D173": (173.22, 2.48, 1.07, 2.7, 1.0e-7),
    "W50": (50.61, 0.48, 0.25, 36.0, 1.0e-7),
}
_GAINS = {  # kp [N m/rad], kv [N m s/rad], damping [N m s/rad]
    "leg": (600.0, 6.0, 0.05),
    "arm": (20.0, 0.2, 0.02),
    "wrist": (2.0, 0.02, 0.005),
}

# joint stem -> (group, gains, speed limit [rad/s] (URDF), URDF effort [N m], left range [rad])
_STEMS = {
    "HeadYaw": ("C150", "arm", 8.26797, 1.547, (-2.08567, 2.08567)),
    "HeadPitch": ("D173", "arm", 7.19407, 1.532, (-0.671952, 0.514872)),
    "ShoulderPitch": ("C150", "arm", 8.26797, 1.329, (-2.08567, 2.08567)),
    "ShoulderRoll": ("D173", "arm", 7.19407, 1.7835, (-0.314159, 1.32645)),
    "ElbowYaw": ("C150", "arm", 8.26797, 1.547, (-2.08567, 2.08567)),
    "ElbowRoll": ("D173", "arm", 7.19407, 1.532, (-1.54462, -0.0349066)),
    "WristYaw": ("W50", "wrist", 24.6229, 0.4075, (-1.82387, 1.82387)),
    "HipYawPitch": ("A201", "leg", 4.16174, 3.348, (-1.14529, 0.740718)),
    "HipRoll": ("A201", "leg", 4.16174, 3.348, (-0.379435, 0.79046)),
    "HipPitch": ("B130", "leg", 6.40239, 3.023, (-1.53589, 0.48398)),
    "KneePitch": ("B130", "leg", 6.40239, 3.023, (-0.0923279, 2.11255)),
    "AnklePitch": ("B130", "leg", 6.40239, 3.023, (-1.18944, 0.922581)),
    "AnkleRoll": ("A201", "leg", 4.16174, 3.348, (-0.397761, 0.768992)),
}
#: Right-side ranges that are not a mirror of the left (URDF, facts 2.1/2.2).
_RIGHT_RANGES = {
    "HipYawPitch": (-1.14529, 0.740718),
    "HipRoll": (-0.79046, 0.379435),
    "HipPitch": (-1.53589, 0.48398),
    "KneePitch": (-0.0923279, 2.11255),
    "AnklePitch": (-1.1863, 0.932006),
    "AnkleRoll": (-0.768992, 0.397761),
    "ShoulderPitch": (-2.08567, 2.08567),
    "ShoulderRoll": (-1.32645, 0.314159),
    "ElbowYaw": (-2.08567, 2.08567),
    "ElbowRoll": (0.0349066, 1.54462),
    "WristYaw": (-1.82387, 1.82387),
}


def _stem(name: str) -> tuple[str, str]:
    return (name[0], name[1:]) if name[0] in "LR" and name[1].isupper() else ("", name)


def _spec(name: str) -> JointSpec:
    side, stem = _stem(name)
    group, gains, speed, _, rng = _STEMS[stem]
    ratio, stall, _, rkt2, rotor = _GROUP[group]
    kp, kv, damping = _GAINS[gains]
    lower, upper = _RIGHT_RANGES[stem] if side == "R" else rng
    actuated = name != "RHipYawPitch"
    armature = rotor * ratio**2 if actuated else 0.0
    return JointSpec(name, lower, upper, stall, speed, rkt2, kp, kv, damping, armature, actuated)


JOINTS: dict[str, JointSpec] = {j: _spec(j) for j in JOINT_NAMES}
GEAR_RATIO: dict[str, float] = {j: _GROUP[_STEMS[_stem(j)[1]][0]][0] for j in JOINT_NAMES}
URDF_EFFORT: dict[str, float] = {j: _STEMS[_stem(j)[1]][3] for j in JOINT_NAMES}
CONTINUOUS_TORQUE: dict[str, float] = {j: _GROUP[_STEMS[_stem(j)[1]][0]][2] for j in JOINT_NAMES}

#: Fixed head/arm pose used while walking and in the standing keyframe [rad].
UPPER_BODY_POSE: dict[str, float] = {
    "HeadYaw": 0.0, "HeadPitch": 0.0,
    "LShoulderPitch": 1.4, "LShoulderRoll": 0.2, "LElbowYaw": -1.2, "LElbowRoll": -0.5, "LWristYaw": 0.0,
    "RShoulderPitch": 1.4, "RShoulderRoll": -0.2, "RElbowYaw": 1.2, "RElbowRoll": 0.5, "RWristYaw": 0.0,
}  # fmt: skip

# --- sites and sensors ----------------------------------------------------------------------------
TORSO_SITE = "torso"
IMU_SITE = "imu"
#: foot-frame origin: the point of the sole plane under the ankle-roll axis (IK target point).
FOOT_SITES = {"left": "l_foot", "right": "r_foot"}
#: centre of the sole outline, on the sole plane.
SOLE_SITES = {"left": "l_sole", "right": "r_sole"}
FOOT_BODIES = {"left": "l_ankle", "right": "r_ankle"}
SOLE_GEOMS = {"left": "l_sole", "right": "r_sole"}
FOOT_HEIGHT = 0.04519  #: ankle-roll axis above the sole [m] (docs / B-Human; the URDF uses 0.04511)
#: sole outline in the left foot frame [m]: front, back, inner, outer edge (facts 1.2, S11).
SOLE_FRONT, SOLE_BACK, SOLE_INNER, SOLE_OUTER = 0.110, 0.050, 0.03878, 0.05002

TORQUE_SENSORS: dict[str, str] = torque_sensors(ACTUATOR_NAMES)

PHYSICS_TIMESTEP = 0.002  #: [s]
FOOT_FRICTION = 0.8  #: sliding friction of the soles and the floor (B-Human uses 0.7)

