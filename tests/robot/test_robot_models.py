"""The compiled MJCF models against the facts (NAO_FACTS.md and nao_v5_inertials.csv)."""

from __future__ import annotations

import csv

import mujoco
import numpy as np
import pytest
from _robot_mj import INERTIALS_CSV, ROBOTS, full_inertia, model

from zmpwalk.robot import get_robot
from zmpwalk.robot.sensor_names import ACCEL_SENSOR, GYRO_SENSOR, TOUCH_SENSORS


def _csv_rows():
    with INERTIALS_CSV.open() as fh:
        return list(csv.DictReader(fh))


@pytest.mark.parametrize(("name", "total"), [("nao-v5", 5.30535), ("nao-rcss3d", 4.6071)])
def test_total_mass_within_5_g(name, total):
    m = model(name)
    assert abs(m.body_mass.sum() - total) < 0.005
    # the NumPy tree parsed from the same file agrees with the compiler to round-off
    assert get_robot(name).total_mass == pytest.approx(m.body_mass.sum(), abs=1e-12)


def test_v5_links_equal_the_csv():
    """Every V5 link: mass, CoM and full inertia about the CoM as in the CSV (the URDF values)."""
    m = model("nao-v5")
    rows = _csv_rows()
    assert len(rows) == 25 == m.nbody - 1
    for row in rows:
        b = m.body(row["link"]).id
        assert m.body_mass[b] == pytest.approx(float(row["mass_v5_kg"]), abs=1e-12), row["link"]
        com = [float(row[k]) for k in ("com_x_m", "com_y_m", "com_z_m")]
        np.testing.assert_allclose(m.body_ipos[b], com, atol=1e-12, err_msg=row["link"])
        ixx, iyy, izz, ixy, ixz, iyz = (float(row[k]) for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz"))
        expected = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        np.testing.assert_allclose(full_inertia(m, b), expected, rtol=0, atol=1e-6 * np.abs(expected).max(),
                                   err_msg=row["link"])  # fmt: skip


def test_v5_csv_inertias_are_about_the_com_not_the_origin():
    """Facts 3.1 pitfall: the torso's about-origin Ixx (0.00506) must not be in the model."""
    m = model("nao-v5")
    assert full_inertia(m, m.body("torso").id)[0, 0] == pytest.approx(0.00308361, rel=1e-6)


#: facts 5.2 (type 0): body -> (mass [kg], centre relative to the torso centre, ours: x fwd, y left)
RCSS3D_PARTS = {
    "torso": (1.2171, (0, 0, 0)),
    "neck": (0.05, (0, 0, 0.09)),
    "head": (0.35, (0, 0, 0.155)),
    "rshoulder": (0.07, (0, -0.098, 0.075)),
    "rupperarm": (0.15, (0.02, -0.108, 0.075)),
    "relbow": (0.035, (0.09, -0.098, 0.084)),
    "rlowerarm": (0.2, (0.14, -0.098, 0.084)),
    "rhip1": (0.09, (-0.01, -0.055, -0.115)),
    "rhip2": (0.125, (-0.01, -0.055, -0.115)),
    "rthigh": (0.275, (0.0, -0.055, -0.155)),
    "rshank": (0.225, (0.005, -0.055, -0.280)),
    "rankle": (0.125, (-0.005, -0.055, -0.335)),
    "rfoot": (0.2, (0.025, -0.055, -0.375)),
}


@pytest.mark.parametrize("part", sorted(RCSS3D_PARTS))
def test_rcss3d_masses_and_centres_are_the_facts(part):
    m, d = model("nao-rcss3d"), None
    d = mujoco.MjData(m)
    d.qpos[3] = 1.0
    mujoco.mj_kinematics(m, d)
    mass, centre = RCSS3D_PARTS[part]
    for name, sign in ((part, 1), (part.replace("r", "l", 1), -1) if part[0] == "r" else (part, 1)):
        b = m.body(name).id
        assert m.body_mass[b] == pytest.approx(mass, abs=1e-12)
        expect = np.array(centre) * (1, sign, 1)
        np.testing.assert_allclose(d.xipos[b] - d.xpos[m.body("torso").id], expect, atol=1e-12)


def test_rcss3d_inertia_is_uniform_density_of_the_shapes():
    """Box: I = m (b^2 + c^2) / 12 per axis; joint spheres: 2/5 m r^2 (r = 0.01 m)."""
    m = model("nao-rcss3d")
    b = m.body("lthigh").id  # 0.07 x 0.07 x 0.14 box, 0.275 kg
    np.testing.assert_allclose(
        np.sort(m.body_inertia[b]), np.sort(0.275 / 12 * np.array([0.07**2 + 0.14**2] * 2 + [2 * 0.07**2])), rtol=1e-9
    )
    np.testing.assert_allclose(m.body_inertia[m.body("lankle").id], [0.4 * 0.125 * 0.01**2] * 3, rtol=1e-9)


@pytest.mark.parametrize("name", ROBOTS)
def test_joints_match_the_constants_table(name):
    m, c = model(name), get_robot(name).constants
    hinges = [m.joint(i).name for i in range(m.njnt) if m.jnt_type[i] == mujoco.mjtJoint.mjJNT_HINGE]
    assert tuple(hinges) == c.JOINT_NAMES
    for j, spec in c.JOINTS.items():
        jid = m.joint(j).id
        np.testing.assert_allclose(m.jnt_range[jid], (spec.lower, spec.upper), atol=1e-9, err_msg=j)
        assert m.dof_damping[m.jnt_dofadr[jid]] == pytest.approx(spec.damping)
        assert m.dof_armature[m.jnt_dofadr[jid]] == pytest.approx(spec.armature)
    assert m.opt.timestep == c.PHYSICS_TIMESTEP == 0.002
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST


@pytest.mark.parametrize("name", ROBOTS)
def test_actuators_are_position_servos_with_the_table_limits(name):
    m, c = model(name), get_robot(name).constants
    assert tuple(m.actuator(i).name for i in range(m.nu)) == c.ACTUATOR_NAMES
    for i, joint in enumerate(c.ACTUATOR_JOINTS.values()):
        spec = c.JOINTS[joint]
        assert m.joint(m.actuator_trnid[i, 0]).name == joint
        assert m.actuator_gainprm[i, 0] == pytest.approx(spec.kp)
        assert m.actuator_biasprm[i, 1] == pytest.approx(-spec.kp)
        assert m.actuator_biasprm[i, 2] == pytest.approx(-spec.kv)
        np.testing.assert_allclose(m.actuator_forcerange[i], (-spec.torque_limit, spec.torque_limit))
        assert m.actuator_forcelimited[i]


def test_torque_and_speed_limits_are_the_facts():
    v5, rc = get_robot("nao-v5").constants, get_robot("nao-rcss3d").constants
    assert v5.JOINTS["LKneePitch"].torque_limit == 8.51 and v5.JOINTS["LHipRoll"].torque_limit == 13.09
    assert v5.JOINTS["LKneePitch"].speed_limit == 6.40239 and v5.JOINTS["LHipYawPitch"].speed_limit == 4.16174
    assert v5.JOINTS["LKneePitch"].r_over_kt2 == 0.82 and v5.JOINTS["LAnkleRoll"].r_over_kt2 == 0.35
    assert all(s.torque_limit == 10.0 and s.speed_limit == 6.1395 for s in rc.JOINTS.values())
    assert rc.JOINTS["RKneePitch"].r_over_kt2 == 0.82 and rc.RSG_EFFECTORS["LHipYawPitch"] == "lle1"


def test_v5_hip_yaw_pitch_is_one_motor_driving_two_coupled_hinges():
    m = model("nao-v5")
    assert m.neq == 1 and m.eq_type[0] == mujoco.mjtEq.mjEQ_JOINT
    assert {m.joint(m.eq_obj1id[0]).name, m.joint(m.eq_obj2id[0]).name} == {"LHipYawPitch", "RHipYawPitch"}
    np.testing.assert_allclose(m.eq_data[0, :5], [0, 1, 0, 0, 0])
    driven = {m.joint(m.actuator_trnid[i, 0]).name for i in range(m.nu)}
    assert "LHipYawPitch" in driven and "RHipYawPitch" not in driven
    axes = {j: m.jnt_axis[m.joint(j).id] for j in ("LHipYawPitch", "RHipYawPitch")}
    np.testing.assert_allclose(axes["LHipYawPitch"], [0, np.sqrt(0.5), -np.sqrt(0.5)], atol=1e-12)
    np.testing.assert_allclose(axes["RHipYawPitch"], [0, np.sqrt(0.5), np.sqrt(0.5)], atol=1e-12)


def test_rcss3d_hip_yaw_pitch_joints_are_independent():
    m = model("nao-rcss3d")
    assert m.neq == 0
    driven = {m.joint(m.actuator_trnid[i, 0]).name for i in range(m.nu)}
    assert {"LHipYawPitch", "RHipYawPitch"} <= driven


def test_v5_sole_box_is_the_measured_outline():
    m = model("nao-v5")
    g = m.geom("l_sole").id
    np.testing.assert_allclose(m.geom_size[g][:2], [0.080, 0.0444], atol=1e-6)  # half 160 x 88.8 mm
    np.testing.assert_allclose(m.geom_pos[g][:2], [0.030, 0.00562], atol=1e-9)  # centre (+30, +5.62) mm
    assert m.geom_pos[g][2] - m.geom_size[g][2] == pytest.approx(-0.04519)  # bottom = sole plane
    assert m.geom_pos[m.geom("r_sole").id][1] == pytest.approx(-0.00562)


@pytest.mark.parametrize("name", ROBOTS)
def test_contacts_floor_only_and_sensors_sites_exist(name):
    m, c = model(name), get_robot(name).constants
    floor = m.geom("floor").id
    for g in range(m.ngeom):
        if g != floor:  # no robot geom can touch another robot geom (self-collision off)
            assert m.geom_conaffinity[g] == 0
    assert m.geom_contype[floor] == 0 and m.geom_conaffinity[floor] == 1
    sole = m.geom(c.SOLE_GEOMS["left"]).id
    assert m.geom_contype[sole] == 1 and m.geom_friction[sole][0] == c.FOOT_FRICTION
    names = {m.sensor(i).name for i in range(m.nsensor)}
    wanted = {GYRO_SENSOR, ACCEL_SENSOR, *c.TORQUE_SENSORS.values()}
    wanted |= {n for s in ("left", "right") for n in TOUCH_SENSORS[s]}
    assert wanted <= names
    for site in (c.TORSO_SITE, c.IMU_SITE, *c.FOOT_SITES.values(), *c.SOLE_SITES.values()):
        m.site(site)  # raises KeyError if missing
    assert m.nkey == 1 and m.key(c.KEYFRAME).id == 0


def test_rcss3d_joint_spheres_have_mass_but_no_collider():
    m = model("nao-rcss3d")
    for body in ("lshoulder", "relbow", "lhip1", "rhip2", "lankle"):
        b = m.body(body).id
        geoms = [g for g in range(m.ngeom) if m.geom_bodyid[g] == b]
        assert m.body_mass[b] > 0 and all(m.geom_contype[g] == 0 for g in geoms)


@pytest.mark.parametrize(
    ("joint", "deg"),
    [("LHipPitch", (-100, 25)), ("RKneePitch", (-1, 130)), ("LAnklePitch", (-75, 45)), ("LHipYawPitch", (-90, 1)),
     ("RHipRoll", (-45, 25)), ("LShoulderRoll", (-1, 95)), ("RElbowRoll", (-1, 90)), ("HeadPitch", (-45, 45))],
)  # fmt: skip
def test_rcss3d_ranges_are_the_rsg_ranges_in_nao_signs(joint, deg):
    """Facts 5.3: lj3 -25..100, lj4 -130..1, lj5 -45..75 flip sign (rsg axis = -y of ours)."""
    m = model("nao-rcss3d")
    np.testing.assert_allclose(np.degrees(m.jnt_range[m.joint(joint).id]), deg, atol=1e-6)


def test_unknown_robot_name():
    from zmpwalk.errors import InvalidParameter

    with pytest.raises(InvalidParameter) as info:
        get_robot("nao-v6")
    assert str(info.value) == "robot = 'nao-v6' is not a valid choice; expected one of 'nao-v5', 'nao-rcss3d'"


@pytest.mark.parametrize("name", ROBOTS)
def test_parsed_inertia_tensors_equal_mujoco(name):
    """The NumPy tree's inertia (about the body CoM, body frame) is MuJoCo's compiled one: from
    <inertial fullinertia> on the V5, from the geoms' uniform-density shapes on rcss3d."""
    r, m = get_robot(name), model(name)
    for b, body in enumerate(r.tree.body_names):
        i = m.body(body).id
        np.testing.assert_allclose(r.tree.inertia[b], full_inertia(m, i), rtol=0,
                                   atol=1e-12 * max(1.0, np.abs(r.tree.inertia[b]).max()) + 1e-15)
        np.testing.assert_allclose(r.tree.com[b], m.body_ipos[i], atol=1e-12)
