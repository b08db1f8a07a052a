"""CoM heights of static postures: the standing keyframe's, and a static double-support bound.

Static double-support height (:func:`static_com_height`): the highest whole-body CoM height above
the sole plane such that, in double support with the feet ``step_length`` apart (foot-frame
origins at ``x = +-step_length / 2``, under the hips in y), torso upright, head and arms in the
constants' ``UPPER_BODY_POSE`` and the CoM over the midpoint of the two foot-frame origins, **both
knees stay flexed by at least** ``knee_margin`` [rad].

This is a property of one static posture, not a walking height. The walks use the fixed-height
rule :func:`zmpwalk.walking.fixed_height` (the highest constant height at which the whole
*planned walk* keeps the knees flexed by 0.3 rad; the lateral sway and the trailing leg stretch a
leg more than this static posture does). That rule starts its downward scan 1 cm above this
static height at 0.5 rad (:data:`zmpwalk.walking.height_rule.SCAN_START_KNEE`). (Before issue 14
this function was ``walking_com_height``, with a default "walking" margin of 0.5 rad that no walk
used.)

Solved by a fixed-point iteration: place the CoM, measure the most stretched leg's hip to ankle
distance, and raise or lower the CoM by the vertical change that gives the distance of the margin
knee angle.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from zmpwalk.errors import InvalidParameter
from zmpwalk.robot.kinematics import forward_kinematics, site_pose, whole_body_com
from zmpwalk.robot.mjcf_tree import quat_to_matrix
from zmpwalk.robot.registry import SIDES, Robot
from zmpwalk.robot.whole_body import _linear, place_com
from zmpwalk.validate import check_array_finite, check_range


def keyframe(robot: Robot, name: str | None = None) -> tuple[np.ndarray, np.ndarray]:
    """``(qpos (7 + J,), ctrl (U,))`` of the MJCF keyframe ``name`` (default the standing one)."""
    name = name or robot.constants.KEYFRAME
    for key in ET.parse(robot.mjcf).getroot().iter("key"):
        if key.get("name") == name:
            return (np.array(key.get("qpos").split(), float), np.array(key.get("ctrl").split(), float))
    raise InvalidParameter(f"keyframe {name!r} is not in {robot.mjcf.name}")


def quat_to_matrix_batch(quat: np.ndarray) -> np.ndarray:
    """(N, 3, 3) rotations of (N, 4) quaternions ``(w, x, y, z)``."""
    return np.array([quat_to_matrix(qt) for qt in np.atleast_2d(quat)])


def qpos_pose(robot: Robot, qpos: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Split MuJoCo qpos rows (N, 7 + J) into ``(p_world_torso, R_world_torso, q)``."""
    qpos = np.atleast_2d(qpos)
    return qpos[:, :3], quat_to_matrix_batch(qpos[:, 3:7]), qpos[:, 7:]


def com_height_above_soles(robot: Robot, p_torso: np.ndarray, R_torso: np.ndarray, q: np.ndarray) -> np.ndarray:
    """CoM height (N,) [m] above the mean height of the two foot-frame origins."""
    poses = forward_kinematics(robot.tree, q, p_torso, R_torso)
    soles = [site_pose(robot.tree, poses, robot.legs[s].foot_site)[0][:, 2] for s in SIDES]
    return whole_body_com(robot.tree, q, p_torso, R_torso)[:, 2] - 0.5 * (soles[0] + soles[1])


def zero_pose_com_height(robot: Robot) -> float:
    """CoM height [m] above the soles with straight legs (head/arms in ``UPPER_BODY_POSE``)."""
    q = robot.upper_body_q(1)
    return float(com_height_above_soles(robot, np.zeros((1, 3)), np.eye(3)[None], q)[0])


def standing_com_height(robot: Robot) -> float:
    """Whole-body CoM height [m] above the sole plane in the standing keyframe."""
    p, R, q = qpos_pose(robot, keyframe(robot)[0])
    return float(com_height_above_soles(robot, p, R, q)[0])


def height_for_knee(robot: Robot, step_length, knee: float, com_x: float = 0.0, tol: float = 1e-9):
    """CoM heights (N,) [m] (and the placement) at which the most stretched knee equals ``knee``.

    Feet as in the module docstring; ``com_x`` shifts the CoM ahead of the feet midpoint [m].
    """
    s = np.atleast_1d(np.asarray(step_length, dtype=float))
    check_array_finite("step_length", s)
    n = len(s)
    legs = [robot.legs[side] for side in SIDES]
    t = legs[0].thigh[2] + 1j * legs[0].thigh[0]
    sh = legs[0].shank[2] + 1j * legs[0].shank[0]
    target = abs(t + np.exp(1j * knee) * sh)  # hip to ankle-pitch distance at that knee angle
    feet = [np.c_[sign * s / 2, np.full(n, leg.hip[1]), np.zeros(n)] for sign, leg in zip((1, -1), legs, strict=True)]
    J_zz = np.linalg.inv(_linear(robot).J_inv)[2, 2]
    z = np.full(n, 0.88 * zero_pose_com_height(robot))  # below any reachable answer of interest
    for _ in range(100):
        com = np.c_[np.full(n, com_x), np.zeros(n), z]
        res = place_com(robot, com, feet[0], np.eye(3), feet[1], np.eye(3), tol=1e-9)
        poses = forward_kinematics(robot.tree, res.q, res.p_world_torso, np.eye(3))
        dz = np.full(n, np.inf)
        for leg in legs:
            k = [int(np.flatnonzero(poses.index == b)[0]) for b in (leg.bodies[2], leg.bodies[4])]
            d = poses.p[:, k[0]] - poses.p[:, k[1]]  # hip - ankle pitch point
            dxy2 = d[:, 0] ** 2 + d[:, 1] ** 2
            dz = np.minimum(dz, np.sqrt(np.maximum(target**2 - dxy2, 0.0)) - d[:, 2])
        z = z + J_zz * dz
        if np.abs(dz).max() < tol:
            break
    return z, res


def static_com_height(robot: Robot, step_length, knee_margin: float):
    """Static double-support CoM height [m] above the sole plane (see the module docstring).

    Args:
        robot: the model.
        step_length: forward distance between successive footholds [m], scalar or (N,).
        knee_margin: minimum knee flexion [rad].

    Returns:
        float for a scalar ``step_length``, else (N,) array.
    """
    knee_margin = check_range("knee_margin", knee_margin, 0.0, 2.0, "rad", lo_open=True)
    scalar = np.ndim(step_length) == 0
    if scalar:
        check_range("step_length", step_length, 0.0, 0.3, "m")
    z, _ = height_for_knee(robot, step_length, knee_margin)
    return float(z[0]) if scalar else z
