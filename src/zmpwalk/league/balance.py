"""Balance feedback from what the league server perceives: torso attitude and gyro (pure NumPy).

The planned walk keeps the torso upright, so the torso's measured tilt and tilt rate are the
walk's balance error. The law is a proportional-derivative *attitude damping* on the ankles of
the legs that carry weight, the ankle strategy of the NAO walks of the 3D league:

    d_ankle_pitch = k_att * pitch + k_rate * gyro_y      (per supporting leg)
    d_ankle_roll  = k_att * roll  + k_rate * gyro_x

pitch/roll [rad] the torso's tilt from the quaternion (forward lean > 0, lean to the right >
0 about x), gyro [rad/s] in the torso frame. A positive ankle-pitch correction presses the toes
down and pushes the body back, a positive ankle-roll correction presses the outer (right) edge.
Each correction is clipped to ``limit`` [rad]. The weight share of each leg comes from the
plan's support phase (the sole forces are perceived only to 1 N, too coarse to switch on), so
the swing leg is never corrected. ``BalanceGains(0, 0)`` turns the feedback off.

The issue-10 feedback controller (branch ``feedback``) had not landed on main when this was
written; this module is the documented stand-in the agent uses until it does.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.validate import check_range


@dataclass(frozen=True)
class BalanceGains:
    """Attitude damping gains.

    Attributes:
        k_att: [rad of ankle per rad of tilt]. k_rate: [rad per rad/s]. limit: largest
        correction per joint [rad].
    """

    k_att: float = 0.0
    k_rate: float = 0.0
    limit: float = 0.15

    def __post_init__(self) -> None:
        check_range("k_att", self.k_att, -5.0, 5.0, "rad/rad")
        check_range("k_rate", self.k_rate, -1.0, 1.0, "rad s/rad")
        check_range("limit", self.limit, 0.0, 0.5, "rad")

    @property
    def enabled(self) -> bool:
        return bool(self.k_att or self.k_rate)


def tilt(quat: np.ndarray) -> tuple[float, float]:
    """(pitch, roll) [rad] of the torso's z axis from vertical, from a w,x,y,z quaternion."""
    w, x, y, z = (float(v) for v in quat)
    n = np.sqrt(w * w + x * x + y * y + z * z) or 1.0
    w, x, y, z = w / n, x / n, y / n, z / n
    # torso z axis in world: third column of R
    zx = 2 * (x * z + w * y)
    zy = 2 * (y * z - w * x)
    zz = 1 - 2 * (x * x + y * y)
    # express the tilt in the torso's heading frame (yaw removed)
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    c, s = np.cos(yaw), np.sin(yaw)
    fx, fy = c * zx + s * zy, -s * zx + c * zy
    return float(np.arctan2(fx, zz)), float(np.arctan2(-fy, zz))


def up_z(quat: np.ndarray) -> float:
    """World z of the torso's up vector (the fall rule's quantity)."""
    w, x, y, z = (float(v) for v in quat)
    n = w * w + x * x + y * y + z * z or 1.0
    return float(1 - 2 * (x * x + y * y) / n)


def corrections(gains: BalanceGains, quat: np.ndarray, gyro: np.ndarray,
                weight_left: float) -> tuple[np.ndarray, np.ndarray]:
    """Ankle (pitch, roll) corrections [rad] of the (left, right) legs, each (2,)."""
    if not gains.enabled:
        return np.zeros(2), np.zeros(2)
    pitch, roll = tilt(quat)
    share = np.array([weight_left, 1.0 - weight_left])
    dp = np.clip(gains.k_att * pitch + gains.k_rate * float(gyro[1]), -gains.limit, gains.limit)
    dr = np.clip(gains.k_att * roll + gains.k_rate * float(gyro[0]), -gains.limit, gains.limit)
    return dp * share, dr * share
