"""The exported league model follows rcsssmj's naming rules and is our model unchanged."""

import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pytest

from zmpwalk.league.export import LICENSE_TEXT, export_xml, write_model
from zmpwalk.robot import get_robot


@pytest.fixture(scope="module")
def exported():
    text = export_xml()
    return text, mujoco.MjSpec.from_string(text).compile()


def test_naming_rules(exported):
    text, m = exported
    c = get_robot("nao-rcss3d").constants
    root = ET.fromstring(text.split("\n", 1)[1])
    torso = root.find("worldbody").find("body")
    assert torso.get("name") == "torso" and torso.find("freejoint").get("name") == "root"
    assert m.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_MATERIAL, "team") >= 0
    for site in ("torso", "camera"):
        assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, site) >= 0
    for j in c.JOINT_NAMES:
        for suffix in ("_tau", "_pos", "_vel"):
            assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, j + suffix) >= 0, j + suffix
        jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j)
        assert tuple(m.jnt_actfrcrange[jid]) == (-c.JOINTS[j].torque_limit, c.JOINTS[j].torque_limit)
    assert m.nu == 3 * len(c.JOINT_NAMES)
    kinds = [m.sensor_type[i] for i in range(m.nsensor)]
    S = mujoco.mjtSensor
    for kind, n in ((S.mjSENS_FRAMEQUAT, 1), (S.mjSENS_FRAMEPOS, 1), (S.mjSENS_GYRO, 1),
                    (S.mjSENS_ACCELEROMETER, 1), (S.mjSENS_JOINTPOS, 22), (S.mjSENS_JOINTVEL, 22),
                    (S.mjSENS_TOUCH, 8)):
        assert kinds.count(kind) == n, kind
    # the server pairs jointpos and jointvel sensors by order: same joints, same order
    pos = [m.sensor_objid[i] for i in range(m.nsensor) if m.sensor_type[i] == S.mjSENS_JOINTPOS]
    vel = [m.sensor_objid[i] for i in range(m.nsensor) if m.sensor_type[i] == S.mjSENS_JOINTVEL]
    assert pos == vel
    assert "MIT" in text and "zmpwalk" in text


def test_same_bodies_masses_and_joints_as_our_model(exported):
    _, m = exported
    ours = mujoco.MjModel.from_xml_path(str(get_robot("nao-rcss3d").mjcf))
    assert m.nbody == ours.nbody and m.njnt == ours.njnt
    assert np.allclose(m.body_mass, ours.body_mass) and np.allclose(m.jnt_range, ours.jnt_range)
    assert np.allclose(m.dof_armature, ours.dof_armature)
    assert np.allclose(m.dof_damping, ours.dof_damping)
    assert m.ngeom == ours.ngeom - 1  # our floor is not exported
    # zero joint angles: soles at z = 0 when the torso stands at its body height (the server
    # spawns and beams the robot there with every joint at 0)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    lowest = min(d.geom_xpos[g][2] - m.geom_size[g][2] for g in range(m.ngeom)
                 if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX)
    assert abs(lowest) < 1e-9


def test_write_model_is_idempotent(tmp_path):
    folder = write_model(tmp_path)
    xml, lic = folder / "robot.xml", folder / "LICENSE"
    assert lic.read_text() == LICENSE_TEXT
    before = (xml.stat().st_mtime_ns, lic.stat().st_mtime_ns)
    assert write_model(tmp_path) == folder
    assert (xml.stat().st_mtime_ns, lic.stat().st_mtime_ns) == before
    assert export_xml() == xml.read_text()  # deterministic
