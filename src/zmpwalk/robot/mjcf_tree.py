"""Read the kinematic tree of an MJCF robot file into NumPy arrays (no MuJoCo import).

The MJCF file is the robot's single source of truth: body offsets and orientations, hinge axes and
ranges, and link masses and CoMs are all read from it with :mod:`xml.etree`. Supported subset (what
our models use): ``<compiler angle="radian">``, bodies with ``pos``/``quat``, at most one hinge per
body placed at the body origin with an explicit ``axis`` and ``range``, a ``<freejoint>`` on the
root body, and per body either an ``<inertial pos mass>`` or geoms carrying ``mass`` (CoM = the
mass-weighted geom positions, as MuJoCo computes it for uniform-density primitives); inertia
tensors as in :mod:`zmpwalk.robot.mjcf_inertia`.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from zmpwalk.errors import InvalidParameter
from zmpwalk.robot.mjcf_inertia import geom_defaults, geoms_inertia, inertial_tensor


@dataclass(frozen=True)
class KinematicTree:
    """A robot's rigid-body tree, bodies in depth-first (MJCF) order; index 0 is the root.

    Attributes:
        body_names: (B,) body names.
        parent: (B,) parent index (-1 for the root).
        pos: (B, 3) body origin in the parent frame [m].
        rot: (B, 3, 3) body orientation in the parent frame (at joint angle 0).
        joint_index: (B,) index into ``joint_names`` of the body's hinge, -1 if rigidly attached.
        axis: (B, 3) unit hinge axis in the body frame (zeros where no hinge).
        mass: (B,) body mass [kg].
        com: (B, 3) body CoM in the body frame [m].
        inertia: (B, 3, 3) rotational inertia about the body CoM, body frame [kg m^2]
            (:mod:`zmpwalk.robot.mjcf_inertia`).
        joint_names: (J,) hinge names in qpos order.
        joint_range: (J, 2) lower/upper limit [rad].
        sites: site name -> (body index, position in the body frame (3,) [m]).
        root_joint: name of the root's free joint.
    """

    body_names: tuple[str, ...]
    parent: np.ndarray
    pos: np.ndarray
    rot: np.ndarray
    joint_index: np.ndarray
    axis: np.ndarray
    mass: np.ndarray
    com: np.ndarray
    inertia: np.ndarray
    joint_names: tuple[str, ...]
    joint_range: np.ndarray
    sites: dict[str, tuple[int, np.ndarray]]
    root_joint: str

    @property
    def total_mass(self) -> float:
        """Whole-robot mass [kg]."""
        return float(self.mass.sum())

    def body(self, name: str) -> int:
        """Index of body ``name``."""
        try:
            return self.body_names.index(name)
        except ValueError:
            raise InvalidParameter(f"body {name!r} is not in the model") from None

    def joint(self, name: str) -> int:
        """Index of hinge ``name`` in qpos order."""
        try:
            return self.joint_names.index(name)
        except ValueError:
            raise InvalidParameter(f"joint {name!r} is not in the model") from None

    def subtree(self, index: int) -> np.ndarray:
        """Indices of body ``index`` and all its descendants, in tree order."""
        out = [index]
        for b in range(index + 1, len(self.body_names)):
            if self.parent[b] in out:
                out.append(b)
        return np.array(out)


def _vec(el: ET.Element, key: str, n: int, default: tuple[float, ...] | None) -> np.ndarray:
    text = el.get(key)
    if text is None:
        if default is None:
            raise InvalidParameter(f"<{el.tag} name={el.get('name')!r}> needs an explicit {key!r}")
        return np.array(default, dtype=float)
    vals = np.array([float(t) for t in text.split()], dtype=float)
    if vals.shape != (n,):
        raise InvalidParameter(f"<{el.tag} name={el.get('name')!r}> {key}={text!r}: expected {n} numbers")
    return vals


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrix (3, 3) of a quaternion ``(w, x, y, z)`` (normalised first, as MuJoCo does)."""
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])  # fmt: skip


def load_tree(path: str | Path) -> KinematicTree:
    """Parse an MJCF file into a :class:`KinematicTree`."""
    root = ET.parse(path).getroot()
    comp = root.find("compiler")
    if comp is None or comp.get("angle") != "radian":
        raise InvalidParameter(f"{path}: expected <compiler angle=\"radian\">")
    world = root.find("worldbody")
    bodies = world.findall("body") if world is not None else []
    if len(bodies) != 1:
        raise InvalidParameter(f"{path}: expected exactly one top-level robot body")
    names, parent, pos, rot, jidx, axis, mass, com, inertia = [], [], [], [], [], [], [], [], []
    defaults = geom_defaults(root)
    jnames, jrange, sites = [], [], {}
    root_joint = ""

    def visit(el: ET.Element, par: int) -> None:
        nonlocal root_joint
        b = len(names)
        names.append(el.get("name"))
        parent.append(par)
        pos.append(_vec(el, "pos", 3, (0.0, 0.0, 0.0)))
        if any(el.get(k) is not None for k in ("euler", "axisangle", "xyaxes", "zaxis")):
            raise InvalidParameter(f"body {names[-1]!r}: only 'quat' orientations are supported")
        rot.append(quat_to_matrix(_vec(el, "quat", 4, (1.0, 0.0, 0.0, 0.0))))
        free = el.findall("freejoint")
        if free:
            if par != -1:
                raise InvalidParameter(f"body {names[-1]!r}: a free joint is only allowed on the root")
            root_joint = free[0].get("name", "")
        hinges = el.findall("joint")
        if len(hinges) > 1:
            raise InvalidParameter(f"body {names[-1]!r}: at most one hinge per body is supported")
        if hinges:
            j = hinges[0]
            if j.get("type", "hinge") != "hinge" or np.any(_vec(j, "pos", 3, (0.0, 0.0, 0.0))):
                raise InvalidParameter(f"joint {j.get('name')!r}: only hinges at the body origin are supported")
            a = _vec(j, "axis", 3, None)
            jidx.append(len(jnames))
            axis.append(a / np.linalg.norm(a))
            jnames.append(j.get("name"))
            jrange.append(_vec(j, "range", 2, None))
        else:
            jidx.append(-1)
            axis.append(np.zeros(3))
        inertial = el.find("inertial")
        if inertial is not None:
            mass.append(float(inertial.get("mass")))
            com.append(_vec(inertial, "pos", 3, None))
            inertia.append(inertial_tensor(inertial))
        else:
            geoms = [g for g in el.findall("geom") if g.get("mass") is not None]
            m = np.array([float(g.get("mass")) for g in geoms])
            p = np.array([_vec(g, "pos", 3, (0.0, 0.0, 0.0)) for g in geoms]).reshape(-1, 3)
            mass.append(float(m.sum()))
            com.append(m @ p / m.sum() if m.sum() > 0 else np.zeros(3))
            inertia.append(geoms_inertia(el, defaults, com[-1]))
        for s in el.findall("site"):
            sites[s.get("name")] = (b, _vec(s, "pos", 3, (0.0, 0.0, 0.0)))
        for child in el.findall("body"):
            visit(child, b)

    visit(bodies[0], -1)
    return KinematicTree(
        body_names=tuple(names),
        parent=np.array(parent),
        pos=np.array(pos),
        rot=np.array(rot),
        joint_index=np.array(jidx),
        axis=np.array(axis),
        mass=np.array(mass),
        com=np.array(com),
        inertia=np.array(inertia).reshape(-1, 3, 3),
        joint_names=tuple(jnames),
        joint_range=np.array(jrange).reshape(-1, 2),
        sites=sites,
        root_joint=root_joint,
    )
