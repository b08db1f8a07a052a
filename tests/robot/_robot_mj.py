"""MuJoCo helpers shared by the robot tests (tests may import mujoco; the library does not)."""

from __future__ import annotations

import functools
from pathlib import Path

import mujoco
import numpy as np

from zmpwalk.robot import get_robot

REPO_ROOT = Path(__file__).resolve().parents[2]
INERTIALS_CSV = REPO_ROOT / ".." / "shared" / "nao" / "nao_v5_inertials.csv"
ROBOTS = ("nao-v5", "nao-rcss3d")


@functools.cache
def model(name: str) -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_path(str(get_robot(name).mjcf))


def set_pose(m: mujoco.MjModel, d: mujoco.MjData, p: np.ndarray, quat: np.ndarray, q: np.ndarray) -> None:
    """Write the root pose and the hinge angles (qpos order) into ``d`` and run mj_kinematics."""
    d.qpos[:3], d.qpos[3:7], d.qpos[7:] = p, quat, q
    mujoco.mj_kinematics(m, d)
    mujoco.mj_comPos(m, d)


def full_inertia(m: mujoco.MjModel, body: int) -> np.ndarray:
    """The body's 3x3 inertia about its CoM in the body frame, from MuJoCo's principal form."""
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, m.body_iquat[body])
    R = R.reshape(3, 3)
    return R @ np.diag(m.body_inertia[body]) @ R.T
