"""Compiled MuJoCo models with the measurement sensors and every id resolved once.

The MJCF of :mod:`zmpwalk.robot` is the source of truth for the robot; this module only sets the
physics step and appends the sensors the episode measurements need (the world pose of each foot
frame, and the torso's), through ``mujoco.MjSpec``. Models are cached per (robot, physics step).

Physics step: **1 ms** (5 physics steps per 5 ms control period). Measured on a 10 s open-loop walk
(nao-rcss3d, 0.10 m, 0.4 s): sum_tau2 = 29.6e3 at 0.5 ms, 32.1e3 at 1 ms, 34.0e3 at 1.25 ms,
38.2e3 at 1.67 ms, and the robot falls at 2.5 ms; 1 ms keeps the cost within ~8 % of the 0.5 ms
value at half its price.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import mujoco
import numpy as np

from zmpwalk.robot import Robot, get_robot

#: Physics time step [s] (see the module docstring).
SIM_DT = 0.001
#: Control period [s] (the paper's dt).
CTRL_DT = 0.005


@dataclass(frozen=True, eq=False)
class SimModel:
    """A compiled model and the addresses the episode runner reads.

    Attributes:
        robot: the robot description.
        model: compiled MjModel (``opt.timestep`` = ``sim_dt``).
        sim_dt, ctrl_dt: physics step and control period [s]; ``n_substeps`` their ratio.
        key_qpos, key_ctrl: the standing keyframe.
        act_qpos, act_dof: (U,) qpos and dof address of each actuator's joint.
        kp, kv: (U,) servo gains [N m/rad], [N m s/rad].
        r_over_kt2: (U,) joint-level R/Kt^2 [W/(N m)^2] of each actuator's joint.
        speed_limit: (U,) joint speed limits [rad/s].
        sensor: name -> (address, dim) in sensordata.
        torque_slice: sensordata slice of the actuator torques (U values, ctrl order).
        leg_act: indices of the leg actuators.
    """

    robot: Robot
    model: mujoco.MjModel
    sim_dt: float
    ctrl_dt: float
    n_substeps: int
    key_qpos: np.ndarray
    key_ctrl: np.ndarray
    act_qpos: np.ndarray
    act_dof: np.ndarray
    kp: np.ndarray
    kv: np.ndarray
    r_over_kt2: np.ndarray
    speed_limit: np.ndarray
    sensor: dict[str, tuple[int, int]]
    torque_slice: slice
    leg_act: np.ndarray

    def sensor_data(self, sensordata: np.ndarray, name: str) -> np.ndarray:
        """The columns of sensor ``name`` in a (..., nsensordata) array."""
        adr, dim = self.sensor[name]
        return sensordata[..., adr:adr + dim]


def _add_pose_sensors(spec: mujoco.MjSpec, site: str, prefix: str) -> None:
    spec.add_sensor(name=f"{prefix}_pos", type=mujoco.mjtSensor.mjSENS_FRAMEPOS,
                    objtype=mujoco.mjtObj.mjOBJ_SITE, objname=site)
    spec.add_sensor(name=f"{prefix}_xaxis", type=mujoco.mjtSensor.mjSENS_FRAMEXAXIS,
                    objtype=mujoco.mjtObj.mjOBJ_SITE, objname=site)
    spec.add_sensor(name=f"{prefix}_zaxis", type=mujoco.mjtSensor.mjSENS_FRAMEZAXIS,
                    objtype=mujoco.mjtObj.mjOBJ_SITE, objname=site)


@functools.lru_cache(maxsize=8)
def load_sim_model(robot_name: str, sim_dt: float = SIM_DT, ctrl_dt: float = CTRL_DT) -> SimModel:
    """The compiled model of ``robot_name`` with measurement sensors (cached)."""
    robot = get_robot(robot_name)
    c = robot.constants
    spec = mujoco.MjSpec.from_file(str(robot.mjcf))
    _add_pose_sensors(spec, c.TORSO_SITE, "torso")
    for side in ("left", "right"):
        _add_pose_sensors(spec, c.FOOT_SITES[side], f"{side}_foot")
    model = spec.compile()
    model.opt.timestep = sim_dt
    n_sub = int(round(ctrl_dt / sim_dt))
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, c.KEYFRAME)
    jid = model.actuator_trnid[:, 0]
    joint_names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j) for j in jid]
    sensor = {}
    for i in range(model.nsensor):
        sensor[mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_SENSOR, i)] = (
            int(model.sensor_adr[i]), int(model.sensor_dim[i]))
    torque_adr = [sensor[c.TORQUE_SENSORS[a]][0] for a in c.ACTUATOR_NAMES]
    if torque_adr != list(range(torque_adr[0], torque_adr[0] + model.nu)):
        raise RuntimeError(f"{robot_name}: torque sensors are not contiguous in actuator order")
    legs = set(c.LEG_JOINTS["left"]) | set(c.LEG_JOINTS["right"])
    return SimModel(
        robot=robot,
        model=model,
        sim_dt=sim_dt,
        ctrl_dt=ctrl_dt,
        n_substeps=n_sub,
        key_qpos=model.key_qpos[key].copy(),
        key_ctrl=model.key_ctrl[key].copy(),
        act_qpos=model.jnt_qposadr[jid].copy(),
        act_dof=model.jnt_dofadr[jid].copy(),
        kp=model.actuator_gainprm[:, 0].copy(),
        kv=-model.actuator_biasprm[:, 2].copy(),
        r_over_kt2=np.array([c.JOINTS[j].r_over_kt2 for j in joint_names]),
        speed_limit=np.array([c.JOINTS[j].speed_limit for j in joint_names]),
        sensor=sensor,
        torque_slice=slice(torque_adr[0], torque_adr[0] + model.nu),
        leg_act=np.array([i for i, j in enumerate(joint_names) if j in legs]),
    )
