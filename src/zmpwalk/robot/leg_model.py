"""The geometry of one leg, read from the kinematic tree, in the form the analytic IK needs.

Both NAO models share one leg structure (NAO sign conventions): at the hip point, HipYawPitch about
a tilted axis in the y-z plane, then HipRoll (x) and HipPitch (y) at the same point; the knee and
the ankle pitch (y) at offsets in the thigh's x-z plane; the ankle roll (x), possibly a little
below the ankle pitch (rcss3d: 5 mm); the foot frame origin (IK target point) on the sole plane
straight below the ankle roll axis. :func:`leg_geometry` checks that the MJCF has this structure.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.errors import InvalidParameter
from zmpwalk.robot.mjcf_tree import KinematicTree

_X, _Y = np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])


@dataclass(frozen=True)
class LegGeometry:
    """One leg, all vectors in the parent body frame at zero angles.

    Attributes:
        side: ``"left"`` or ``"right"``.
        joint_names: the 6 hinges, hip to ankle.
        joint_index: (6,) their indices in the tree's joint order.
        bodies: (6,) the bodies they move (pelvis, hip, thigh, tibia, ankle, foot).
        hip: (3,) hip point in the torso frame [m].
        yaw_axis: (3,) unit HipYawPitch axis in the torso frame.
        thigh: (3,) knee in the thigh frame ``(x, 0, z)`` [m].
        shank: (3,) ankle-pitch axis point in the tibia frame ``(x, 0, z)`` [m].
        ankle_offset: (3,) ankle-roll point in the ankle-pitch frame ``(0, 0, -d)`` [m].
        sole: (3,) foot-frame origin in the foot body frame ``(0, 0, -h)`` [m].
        lower: (6,) lower joint limits [rad].
        upper: (6,) upper joint limits [rad].
        foot_site: name of the foot-frame site.
    """

    side: str
    joint_names: tuple[str, ...]
    joint_index: np.ndarray
    bodies: np.ndarray
    hip: np.ndarray
    yaw_axis: np.ndarray
    thigh: np.ndarray
    shank: np.ndarray
    ankle_offset: np.ndarray
    sole: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    foot_site: str

    @property
    def max_length(self) -> float:
        """Largest hip to ankle-pitch distance, legs fully stretched [m]."""
        return float(np.linalg.norm(self.thigh) + np.linalg.norm(self.shank))


def leg_geometry(tree: KinematicTree, side: str, joint_names: tuple[str, ...], foot_site: str) -> LegGeometry:
    """Extract and check the leg of ``side`` from ``tree``."""

    def bad(what: str) -> InvalidParameter:
        return InvalidParameter(f"{side} leg: {what}; the analytic leg IK does not support this model")

    jidx = np.array([tree.joint(j) for j in joint_names])
    bodies = np.array([int(np.flatnonzero(tree.joint_index == j)[0]) for j in jidx])
    if tree.parent[bodies[0]] != 0 or any(tree.parent[bodies[i + 1]] != bodies[i] for i in range(5)):
        raise bad("the six leg bodies are not a chain hanging from the torso")
    if any(not np.allclose(tree.rot[b], np.eye(3)) for b in bodies):
        raise bad("a leg body is rotated at the zero pose")
    if np.any(tree.pos[bodies[1]]) or np.any(tree.pos[bodies[2]]):
        raise bad("HipYawPitch, HipRoll and HipPitch are not at one point")
    expect = (_X, _Y, _Y, _Y, _X)
    if any(not np.allclose(tree.axis[b], e) for b, e in zip(bodies[1:], expect, strict=True)):
        raise bad("the roll/pitch axes are not x, y, y, y, x")
    yaw = tree.axis[bodies[0]]
    if abs(yaw[0]) > 1e-12 or abs(yaw[2]) < 1e-9:
        raise bad("the HipYawPitch axis is not in the y-z plane")
    thigh, shank, ankle = tree.pos[bodies[3]], tree.pos[bodies[4]], tree.pos[bodies[5]]
    b_site, sole = tree.sites[foot_site]
    if abs(thigh[1]) > 1e-12 or abs(shank[1]) > 1e-12 or np.any(ankle[:2]) or b_site != bodies[5] or np.any(sole[:2]):
        raise bad("the knee, ankle or foot frame is off the leg plane")
    return LegGeometry(
        side=side,
        joint_names=tuple(joint_names),
        joint_index=jidx,
        bodies=bodies,
        hip=tree.pos[bodies[0]].copy(),
        yaw_axis=yaw.copy(),
        thigh=thigh.copy(),
        shank=shank.copy(),
        ankle_offset=ankle.copy(),
        sole=sole.copy(),
        lower=tree.joint_range[jidx, 0].copy(),
        upper=tree.joint_range[jidx, 1].copy(),
        foot_site=foot_site,
    )
