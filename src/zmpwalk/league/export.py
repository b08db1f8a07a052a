"""Our ``nao-rcss3d`` MJCF rewritten to the robot-model rules of the league server (pure Python).

rcsssmj loads ``resources/robots/<robot>/robot.xml`` with ``MjSpec.from_file``, attaches the body
``torso`` to its soccer world (its own ``<option>``: 5 ms Euler steps, 4 per 20 ms cycle) and binds,
by name (read in rcsssmj 0.2.1's ``sim/simulation.py`` and ``games/soccer/sim/soccer_sim.py``):

* the root body ``torso`` with the free joint ``root`` (spawned and beamed at the body's own ``pos``
  height with every hinge at 0: our legs are straight at 0, soles on the floor at z = 0.385 m);
* the material ``team`` (recoloured per team), the sites ``torso`` and ``camera``;
* per commanded joint ``<name>_tau`` (motor), ``<name>_pos`` (position) and ``<name>_vel``
  (velocity); each cycle the server sets their controls and gains, so the joint sees
  ``kp (q* - q) + kd (dq* - dq) + tau``, clamped by the joint's ``actuatorfrcrange``;
* sensors, perceived by type: ``framequat``/``framepos`` (torso orientation and position, 3 digits),
  ``gyro`` [deg/s] and ``accelerometer`` (2 digits), ``jointpos``/``jointvel`` (paired in order,
  named by the ``jointpos`` sensor, deg and deg/s, 2 digits) and ``touch``, which the server sends
  as ``int(force)`` [N]: declaring our sole zones makes foot forces perceivable to 1 N.

The export keeps our bodies, geoms, masses, joints, ranges, damping and armature unchanged; it
drops what belongs to our own simulator (floor, light, option, keyframe, position servos,
torque sensors) and names actuators and joint sensors by our NAO joint names, so the signs are
our model's. The model is zmpwalk's own work, written from the published robot facts (MIT, as
the package); nothing in it comes from the server's shipped models.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from zmpwalk.robot import get_robot
from zmpwalk.robot.sensor_names import ACCEL_SENSOR, GYRO_SENSOR, TOUCH_SENSORS

#: The league robot name (folder under the server's ``resources/robots``).
LEAGUE_ROBOT = "nao-rcss3d"
#: Our robot model it is exported from.
SOURCE_ROBOT = "nao-rcss3d"
TORSO_QUAT_SENSOR = "torso_quat"
TORSO_POS_SENSOR = "torso_pos"
#: Camera site: between the eyes, 5 cm ahead of the head centre (facts 5: head sphere r 6.5 cm).
CAMERA_POS = "0.05 0 0.04"
LICENSE_TEXT = """\
nao-rcss3d robot model for rcsssmj, exported by zmpwalk from its own MJCF
(src/zmpwalk/robot/models/nao_rcss3d.xml), written from published facts of the
RoboCup 3D simulation league NAO. Part of zmpwalk, MIT License:

Permission is hereby granted, free of charge, to any person obtaining a copy of this
software and associated documentation files (the "Software"), to deal in the Software
without restriction, including without limitation the rights to use, copy, modify, merge,
publish, distribute, sublicense, and/or sell copies of the Software, and to permit persons
to whom the Software is furnished to do so, subject to the following conditions: The above
copyright notice and this permission notice shall be included in all copies or substantial
portions of the Software. THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND.
"""


def _hinges(root: ET.Element) -> list[ET.Element]:
    return [j for j in root.find("worldbody").iter("joint") if j.get("type", "hinge") == "hinge"]


def export_xml(robot_name: str = SOURCE_ROBOT) -> str:
    """The league ``robot.xml`` text of our model ``robot_name`` (deterministic)."""
    robot = get_robot(robot_name)
    c = robot.constants
    tree = ET.parse(robot.mjcf)
    root = tree.getroot()
    root.set("model", LEAGUE_ROBOT)
    for tag in ("option", "visual", "keyframe", "actuator", "sensor"):
        for el in root.findall(tag):
            root.remove(el)
    asset = root.find("asset")
    for el in list(asset):
        asset.remove(el)  # the floor's checker texture and material
    ET.SubElement(asset, "material", name="team", rgba="0.4 0.4 0.4 1")
    world = root.find("worldbody")
    for el in list(world):
        if el.tag != "body":
            world.remove(el)  # floor and light: the server's world has its own
    torso = world.find("body")
    if torso is None or torso.get("name") != c.ROOT_BODY or torso.find("freejoint") is None:
        raise RuntimeError(f"{robot_name}: the first body must be {c.ROOT_BODY!r} with a free joint")
    torso.find("freejoint").set("name", "root")
    torso.find("geom").set("material", "team")
    head = next(b for b in torso.iter("body") if b.get("name") == "head")
    ET.SubElement(head, "site", name="camera", pos=CAMERA_POS, size="0.005")
    names = [j.get("name") for j in _hinges(root)]
    if sorted(names) != sorted(c.JOINT_NAMES):
        raise RuntimeError(f"{robot_name}: hinges {names} differ from the constants' joints")
    for j in _hinges(root):
        lim = c.JOINTS[j.get("name")].torque_limit
        j.set("actuatorfrcrange", f"{-lim:g} {lim:g}")
    act = ET.SubElement(root, "actuator")
    for name in c.JOINT_NAMES:
        ET.SubElement(act, "motor", name=f"{name}_tau", joint=name)
        ET.SubElement(act, "position", name=f"{name}_pos", joint=name, kp="0")
        ET.SubElement(act, "velocity", name=f"{name}_vel", joint=name, kv="0")
    sen = ET.SubElement(root, "sensor")
    ET.SubElement(sen, "framequat", name=TORSO_QUAT_SENSOR, objtype="site", objname=c.TORSO_SITE)
    ET.SubElement(sen, "framepos", name=TORSO_POS_SENSOR, objtype="site", objname=c.TORSO_SITE)
    ET.SubElement(sen, "gyro", name=GYRO_SENSOR, site=c.IMU_SITE)
    ET.SubElement(sen, "accelerometer", name=ACCEL_SENSOR, site=c.IMU_SITE)
    for name in c.JOINT_NAMES:
        ET.SubElement(sen, "jointpos", name=name, joint=name)
    for name in c.JOINT_NAMES:
        ET.SubElement(sen, "jointvel", name=f"dq_{name}", joint=name)
    for side in ("left", "right"):
        for s in TOUCH_SENSORS[side]:
            ET.SubElement(sen, "touch", name=s, site=s)
    ET.indent(tree, "  ")
    note = (f"<!-- {LEAGUE_ROBOT} for rcsssmj: exported by zmpwalk.league.export from zmpwalk's "
            f"own {robot.mjcf.name} (MIT, see LICENSE). Do not edit; re-run "
            "`zmpwalk league setup`. -->\n")
    return note + ET.tostring(root, encoding="unicode") + "\n"


def write_model(robots_dir: str | Path, robot_name: str = SOURCE_ROBOT) -> Path:
    """Write ``<robots_dir>/nao-rcss3d/{robot.xml,LICENSE}``; returns the folder. Files that
    already hold the same text are left untouched (idempotent)."""
    from zmpwalk.atomic import atomic_write_text

    folder = Path(robots_dir) / LEAGUE_ROBOT
    folder.mkdir(parents=True, exist_ok=True)
    for name, text in (("robot.xml", export_xml(robot_name)), ("LICENSE", LICENSE_TEXT)):
        path = folder / name
        if not (path.is_file() and path.read_text() == text):
            atomic_write_text(path, text)
    return folder
