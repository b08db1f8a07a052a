"""Sensor and zone names shared by every NAO model (both MJCF files use the same names)."""

from __future__ import annotations

GYRO_SENSOR = "imu_gyro"
ACCEL_SENSOR = "imu_accel"
IMU_QUAT_SENSOR = "imu_quat"
#: touch zones per foot (front-left, front-right, rear-left, rear-right quadrant of the sole).
ZONES = ("fl", "fr", "rl", "rr")
TOUCH_SENSORS: dict[str, tuple[str, ...]] = {
    side: tuple(f"{s}_touch_{z}" for z in ZONES) for side, s in (("left", "l"), ("right", "r"))
}
TOUCH_SITES = TOUCH_SENSORS


def torque_sensors(actuator_names: tuple[str, ...]) -> dict[str, str]:
    """actuator name -> the name of its ``actuatorfrc`` sensor."""
    return {a: f"{a}_torque" for a in actuator_names}
