"""Both models stand still for 10 s from their keyframe; the sensors read what they should."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest
from _robot_mj import ROBOTS, model

from zmpwalk.robot import get_robot
from zmpwalk.robot.sensor_names import ACCEL_SENSOR, GYRO_SENSOR, TOUCH_SENSORS


def _contact_cop(m, d, geom):
    """Centre of pressure (world) of the contacts of ``geom`` from MuJoCo's contact forces."""
    f = np.zeros(6)
    total, moment = 0.0, np.zeros(3)
    for k in range(d.ncon):
        if geom in (d.contact[k].geom1, d.contact[k].geom2):
            mujoco.mj_contactForce(m, d, k, f)
            total += f[0]
            moment += f[0] * d.contact[k].pos
    return moment / total


@pytest.mark.parametrize("name", ROBOTS)
def test_stands_10_s_from_keyframe(name):
    robot, m = get_robot(name), model(name)
    c = robot.constants
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, m.key(c.KEYFRAME).id)
    mujoco.mj_forward(m, d)
    p0 = d.qpos[:3].copy()
    drift = 0.0
    for _ in range(round(10.0 / m.opt.timestep)):
        mujoco.mj_step(m, d)
        drift = max(drift, np.linalg.norm(d.qpos[:3] - p0))
    assert drift < 0.005  # [m], issue: < 5 mm (measured ~1e-5 m with the keyframe's holding ctrl)
    assert np.linalg.norm(d.qvel) < 1e-3
    # sensors: joint torques = actuator forces; IMU still; accelerometer reads +g
    torques = np.array([d.sensor(c.TORQUE_SENSORS[a]).data[0] for a in c.ACTUATOR_NAMES])
    np.testing.assert_allclose(torques, d.actuator_force, atol=1e-12)
    assert np.abs(d.sensor(GYRO_SENSOR).data).max() < 1e-3
    np.testing.assert_allclose(d.sensor(ACCEL_SENSOR).data, [0, 0, 9.81], atol=1e-2)
    # touch zones carry the whole weight, and give each foot's centre of pressure
    weight = robot.total_mass * 9.81
    total = 0.0
    for side in ("left", "right"):
        f = np.array([d.sensor(n).data[0] for n in TOUCH_SENSORS[side]])
        total += f.sum()
        assert np.all(f > 0.1 * weight / 8)
        foot = d.site(c.FOOT_SITES[side])
        cop = foot.xpos + foot.xmat.reshape(3, 3) @ (f @ robot.touch_points(side) / f.sum())
        np.testing.assert_allclose(cop, _contact_cop(m, d, m.geom(c.SOLE_GEOMS[side]).id), atol=1e-3)
    assert total == pytest.approx(weight, rel=1e-3)


def test_v5_coupled_hip_yaw_pitch_stays_together():
    m = model("nao-v5")
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    d.ctrl[m.actuator("HipYawPitch").id] = -0.3
    for _ in range(500):
        mujoco.mj_step(m, d)
    left, right = d.joint("LHipYawPitch").qpos[0], d.joint("RHipYawPitch").qpos[0]
    assert left < -0.2 and abs(left - right) < 2e-3
