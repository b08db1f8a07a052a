"""The robot registry: :func:`get_robot` returns a :class:`Robot` for ``"nao-v5"`` or ``"nao-rcss3d"``.

A :class:`Robot` bundles the MJCF path, the constants module, the NumPy kinematic tree parsed from
the MJCF and the two legs' IK geometry. Pure NumPy; nothing here imports MuJoCo.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from types import ModuleType

import numpy as np

from zmpwalk.robot import nao_rcss3d_constants, nao_v5_constants
from zmpwalk.robot.leg_model import LegGeometry, leg_geometry
from zmpwalk.robot.mjcf_tree import KinematicTree, load_tree
from zmpwalk.robot.sensor_names import ZONES
from zmpwalk.validate import check_choice

ROBOT_NAMES: tuple[str, ...] = ("nao-v5", "nao-rcss3d")
_CONSTANTS = {"nao-v5": nao_v5_constants, "nao-rcss3d": nao_rcss3d_constants}
SIDES = ("left", "right")


@dataclass(frozen=True, eq=False)
class Robot:
    """One NAO model.

    Attributes:
        name: registry name.
        mjcf: path of the MJCF file.
        constants: the robot's constants module (names, :class:`JointSpec` table, sites, sensors).
        tree: the kinematic tree parsed from the MJCF.
        legs: ``{"left": LegGeometry, "right": LegGeometry}``.
    """

    name: str
    mjcf: Path
    constants: ModuleType
    tree: KinematicTree
    legs: dict[str, LegGeometry]

    @property
    def joint_names(self) -> tuple[str, ...]:
        """Hinge names in qpos order."""
        return self.tree.joint_names

    @property
    def actuator_names(self) -> tuple[str, ...]:
        """Actuator names in ctrl order."""
        return self.constants.ACTUATOR_NAMES

    @property
    def total_mass(self) -> float:
        """Whole-robot mass [kg]."""
        return self.tree.total_mass

    @property
    def shared_hip_yaw_pitch(self) -> bool:
        """True if one motor drives both HipYawPitch hinges (nao-v5)."""
        return bool(self.constants.SHARED_HIP_YAW_PITCH)

    def upper_body_q(self, n: int = 1) -> np.ndarray:
        """(n, J) joint vector with the fixed head/arm pose and zero legs [rad]."""
        q = np.zeros((n, len(self.joint_names)))
        for j, v in self.constants.UPPER_BODY_POSE.items():
            q[:, self.tree.joint(j)] = v
        return q

    def touch_points(self, side: str) -> np.ndarray:
        """(4, 3) foot-frame points [m] of the touch zones, in ``TOUCH_SENSORS[side]`` order.

        Each zone is a quadrant of the sole box; MuJoCo's box-plane contacts sit at the box
        corners, so the zone's normal force acts at the corner: the centre of pressure of a foot
        is ``sum_i f_i r_i / sum_i f_i`` with f the touch readings and r these points.
        """
        check_choice("side", side, SIDES)
        c = self.constants
        y0, y1 = (-c.SOLE_INNER, c.SOLE_OUTER) if side == "left" else (-c.SOLE_OUTER, c.SOLE_INNER)
        xs = {"f": c.SOLE_FRONT, "r": -c.SOLE_BACK}
        ys = {"l": y1, "r": y0}
        return np.array([[xs[z[0]], ys[z[1]], 0.0] for z in ZONES])

    def ctrl_from_q(self, q: np.ndarray) -> np.ndarray:
        """Actuator targets (N, U) [rad] from joint angles (N, J) (each actuator's joint)."""
        cols = [self.tree.joint(j) for j in self.constants.ACTUATOR_JOINTS.values()]
        return np.asarray(q)[..., cols]


@functools.cache
def get_robot(name: str) -> Robot:
    """The robot called ``name`` (one of :data:`ROBOT_NAMES`); cached."""
    check_choice("robot", name, ROBOT_NAMES)
    c = _CONSTANTS[name]
    path = Path(str(resources.files("zmpwalk.robot") / "models" / c.MJCF_FILE))
    tree = load_tree(path)
    legs = {s: leg_geometry(tree, s, c.LEG_JOINTS[s], c.FOOT_SITES[s]) for s in SIDES}
    return Robot(name, path, c, tree, legs)
