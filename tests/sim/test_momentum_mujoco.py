"""NumPy whole-body CoM and angular momentum (robot.momentum) against MuJoCo on a planned walk.

The motion is the IK of a planned walk (4 s, 0.10 m / 0.4 s: the fastest swing of the grid), joint
and torso rates from central differences; MuJoCo gets the same qpos/qvel and ``mj_subtreeVel``.
"""

from __future__ import annotations

import functools

import mujoco
import numpy as np
import pytest

from zmpwalk.gait import FourierHeight, plan_walk
from zmpwalk.robot import get_robot
from zmpwalk.robot.momentum import momentum, multibody_zmp
from zmpwalk.walking import joint_targets, robot_gait

ROBOTS = ("nao-v5", "nao-rcss3d")
HEIGHT = {"nao-v5": 0.245, "nao-rcss3d": 0.27}  # a little under each robot's rule at 0.10 / 0.4


@functools.cache
def _motion(name: str):
    r = get_robot(name)
    plan = plan_walk(robot_gait(r, 0.10, 0.4), FourierHeight.fixed(HEIGHT[name], 0.4), 4.0)
    tg = joint_targets(r, plan, 1e-8)
    return r, plan, tg


def _mujoco(name: str, q, qd, p, v):
    r = get_robot(name)
    m = mujoco.MjModel.from_xml_path(str(r.mjcf))
    d = mujoco.MjData(m)
    root = m.body("torso").id
    out = []
    for i in range(len(q)):
        d.qpos[:3], d.qpos[3:7], d.qpos[7:] = p[i], (1, 0, 0, 0), q[i]
        d.qvel[:3], d.qvel[3:6], d.qvel[6:] = v[i], 0.0, qd[i]
        mujoco.mj_forward(m, d)
        mujoco.mj_subtreeVel(m, d)
        out.append(np.concatenate([d.subtree_com[root], d.subtree_linvel[root], d.subtree_angmom[root]]))
    out = np.array(out)
    return out[:, :3], out[:, 3:6], out[:, 6:]


@pytest.mark.parametrize("name", ROBOTS)
def test_com_and_angular_momentum_equal_mujoco(name):
    """Same velocities in, the same momentum out: to round-off (1e-12 m, 1e-10 of the peak L)."""
    r, plan, tg = _motion(name)
    dt = plan.params.dt
    idx = np.arange(1, len(tg.q) - 1, 7)
    qd = (tg.q[2:] - tg.q[:-2])[idx - 1] / (2 * dt)
    v = (tg.p_world_torso[2:] - tg.p_world_torso[:-2])[idx - 1] / (2 * dt)
    mine = momentum(r.tree, tg.q[idx], qd, tg.p_world_torso[idx], v)
    c, cd, L = _mujoco(name, tg.q[idx], qd, tg.p_world_torso[idx], v)
    np.testing.assert_allclose(mine.com, c, atol=1e-12)
    np.testing.assert_allclose(mine.com_vel, cd, atol=1e-12)
    assert np.abs(L).max() > 0.03  # the swing carries real momentum (about 0.1 kg m^2/s)
    np.testing.assert_allclose(mine.angmom, L, atol=1e-10 * np.abs(L).max())


@pytest.mark.parametrize("name", ROBOTS)
def test_angular_momentum_rate_equals_mujoco_difference(name):
    """multibody_zmp's L equals MuJoCo's at every sample (same difference velocities), and its Ld
    (orbital part from link CoM second differences) the central difference of MuJoCo's L within
    2.5 % of its peak (two O(dt^2) schemes of one derivative; measured 1.7 %, 0.033 N m of 2.0 N m,
    0.7 mm of ZMP, largest at touchdown where the swing foot's acceleration jumps)."""
    r, plan, tg = _motion(name)
    dt = plan.params.dt
    mb = multibody_zmp(r.tree, tg.q, tg.p_world_torso, dt)
    qp = np.vstack([tg.q[:1], tg.q, tg.q[-1:]])
    pp = np.vstack([tg.p_world_torso[:1], tg.p_world_torso, tg.p_world_torso[-1:]])
    c, _, L = _mujoco(name, tg.q, (qp[2:] - qp[:-2]) / (2 * dt), tg.p_world_torso, (pp[2:] - pp[:-2]) / (2 * dt))
    np.testing.assert_allclose(mb.com, c, atol=1e-12)
    np.testing.assert_allclose(mb.angmom, L, atol=1e-10 * np.abs(L).max())
    Ld = (L[2:] - L[:-2]) / (2 * dt)
    peak = np.abs(Ld).max()
    assert peak > 0.3  # N m: a ZMP shift of centimetres
    assert np.abs(mb.angmom_rate[1:-1] - Ld).max() < 0.025 * peak
