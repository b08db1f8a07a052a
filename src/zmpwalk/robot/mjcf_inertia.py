"""Link inertia tensors from MJCF, as MuJoCo compiles them (pure NumPy, no MuJoCo import).

A body's rotational inertia about its CoM, in the body frame, comes from either

* ``<inertial pos mass fullinertia|diaginertia [quat]>`` (``fullinertia`` = ``ixx iyy izz ixy ixz
  iyz``, tensor convention; ``quat`` rotates a ``diaginertia`` into the body frame), or
* the body's geoms carrying ``mass`` (``inertiafromgeom``): each geom a uniform-density primitive
  (box, sphere, capsule, cylinder, ellipsoid) at its ``pos``, combined about the body CoM with the
  parallel-axis theorem. Geom ``type``/``size`` may come from ``<default class>``es (the models'
  massive joint spheres do).

The supported subset is what our models use: geoms with an orientation or ``fromto`` carry no
mass (MuJoCo would rotate their inertia; we refuse rather than guess).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from zmpwalk.errors import InvalidParameter

#: MuJoCo's default geom type.
DEFAULT_GEOM_TYPE = "sphere"
_ORIENTATION = ("quat", "euler", "axisangle", "xyaxes", "zaxis", "fromto")


def _floats(text: str) -> np.ndarray:
    return np.array([float(t) for t in text.split()], dtype=float)


def geom_defaults(root: ET.Element) -> dict[str, dict[str, str]]:
    """``class name -> geom attributes`` of every ``<default class>`` (inherited from its parents;
    the top-level ``<default>`` is class ``"main"``)."""
    out: dict[str, dict[str, str]] = {}

    def visit(el: ET.Element, inherited: dict[str, str]) -> None:
        attrs = dict(inherited)
        g = el.find("geom")
        if g is not None:
            attrs.update(g.attrib)
        out[el.get("class", "main")] = attrs
        for child in el.findall("default"):
            visit(child, attrs)

    top = root.find("default")
    if top is not None:
        visit(top, {})
    return out


def primitive_inertia(kind: str, size: np.ndarray, mass: float) -> np.ndarray:
    """Principal moments (3,) [kg m^2] of a uniform-density primitive of ``mass`` [kg] about its
    centre, in its own frame (MuJoCo's ``size`` conventions: half-sizes, radius, half-length)."""
    s = np.asarray(size, dtype=float)
    if kind == "box":
        a, b, c = (2.0 * s[:3]) ** 2
        return mass / 12.0 * np.array([b + c, a + c, a + b])
    if kind == "sphere":
        return np.full(3, 0.4 * mass * s[0] ** 2)
    if kind == "ellipsoid":
        a, b, c = s[:3] ** 2
        return mass / 5.0 * np.array([b + c, a + c, a + b])
    if kind in ("capsule", "cylinder"):
        r, h = s[0], 2.0 * s[1]
        if kind == "cylinder":
            return mass * np.array([(3 * r * r + h * h) / 12.0, (3 * r * r + h * h) / 12.0, r * r / 2.0])
        v_cyl, v_sph = np.pi * r * r * h, 4.0 / 3.0 * np.pi * r ** 3
        mc, ms = mass * v_cyl / (v_cyl + v_sph), mass * v_sph / (v_cyl + v_sph)
        ixx = mc * (3 * r * r + h * h) / 12.0 + ms * (0.4 * r * r + h * h / 4.0 + 3.0 * h * r / 8.0)
        return np.array([ixx, ixx, mc * r * r / 2.0 + ms * 0.4 * r * r])
    raise InvalidParameter(f"geom type {kind!r} carries mass; supported: box, sphere, ellipsoid, "
                           "capsule, cylinder")


def _quat_matrix(q: np.ndarray) -> np.ndarray:
    from zmpwalk.robot.mjcf_tree import quat_to_matrix

    return quat_to_matrix(q)


def inertial_tensor(el: ET.Element) -> np.ndarray:
    """(3, 3) inertia about the CoM in the body frame of an ``<inertial>`` element."""
    full, diag = el.get("fullinertia"), el.get("diaginertia")
    if full is not None:
        xx, yy, zz, xy, xz, yz = _floats(full)
        I = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    elif diag is not None:
        I = np.diag(_floats(diag))
    else:
        raise InvalidParameter("<inertial> needs fullinertia or diaginertia")
    if el.get("quat") is not None:
        R = _quat_matrix(_floats(el.get("quat")))
        I = R @ I @ R.T
    return I


def geoms_inertia(body: ET.Element, defaults: dict[str, dict[str, str]], com: np.ndarray) -> np.ndarray:
    """(3, 3) inertia about ``com`` (body frame) of the body's mass-carrying geoms."""
    I = np.zeros((3, 3))
    for g in body.findall("geom"):
        attrs = {**defaults.get("main", {}), **defaults.get(g.get("class", "main"), {}), **g.attrib}
        if attrs.get("mass") is None:
            continue
        bad = [k for k in _ORIENTATION if k in attrs]
        if bad:
            raise InvalidParameter(f"geom {g.get('name')!r} of body {body.get('name')!r}: a massive geom "
                                   f"with {bad[0]!r} is not supported (give the body an <inertial>)")
        m = float(attrs["mass"])
        d = _floats(attrs.get("pos", "0 0 0")) - com
        I += np.diag(primitive_inertia(attrs.get("type", DEFAULT_GEOM_TYPE), _floats(attrs["size"]), m))
        I += m * (np.dot(d, d) * np.eye(3) - np.outer(d, d))
    return I
