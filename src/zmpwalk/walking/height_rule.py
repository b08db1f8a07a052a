"""The fixed walking height of the baseline walk (the rule every fixed-height number uses).

Rule: **the highest constant CoM height at which the planned walk keeps both knees flexed by at
least** :data:`FIXED_HEIGHT_KNEE_MARGIN` **at every control sample**. Higher is cheaper (straighter
legs carry the weight with less knee torque) until the legs approach full extension, where the IK
is singular, small CoM errors need large joint motions, and the swing/trailing leg runs out of
reach. Unlike a static rule, this one sees the whole planned walk: the lateral sway and the
trailing leg at the end of double support are what stretch a leg most.

Found by bisection on the height (each probe = plan + whole-body IK of a 10 s walk, ~20 ms);
results are cached per (robot, step length, step period, duration).
"""

from __future__ import annotations

import functools

import numpy as np

from zmpwalk.errors import Infeasible, Unreachable
from zmpwalk.robot import Robot, get_robot, static_com_height
from zmpwalk.walking.chain import plan_and_targets

#: Minimum knee flexion over the walk of the fixed-height rule [rad] (~17 deg).
FIXED_HEIGHT_KNEE_MARGIN = 0.3
#: Bisection stops when the bracket is this narrow [m].
HEIGHT_TOLERANCE = 2e-4
#: The scan starts SCAN_START_ABOVE [m] above the static double-support height with the knees at
#: SCAN_START_KNEE [rad] (:func:`zmpwalk.robot.static_com_height`), above any height the walk keeps in
#: reach at the rule's 0.3 rad.
SCAN_START_KNEE = 0.5
SCAN_START_ABOVE = 0.01
#: Downward scan step and depth of the search [m].
SCAN_STEP = 0.0025
SCAN_DEPTH = 0.08


def min_knee_flexion(robot: Robot, q: np.ndarray) -> float:
    """Smallest knee angle of either leg over the samples of ``q (N, J)`` [rad]."""
    idx = [robot.tree.joint(robot.constants.LEG_JOINTS[s][3]) for s in ("left", "right")]
    return float(np.min(q[:, idx]))


def _knee_margin_at(robot: Robot, step_length: float, step_period: float, height: float,
                    duration: float) -> float:
    try:
        walk = plan_and_targets(robot, step_length, step_period, (height, 0.0, 0.0, 0.0, 0.0),
                                duration)
    except (Unreachable, Infeasible):
        return -1.0
    return min_knee_flexion(robot, walk.targets.q)


@functools.lru_cache(maxsize=256)
def _fixed_height(name: str, step_length: float, step_period: float, duration: float,
                  margin: float) -> float:
    robot = get_robot(name)
    hi = float(static_com_height(robot, step_length, SCAN_START_KNEE)) + SCAN_START_ABOVE
    top = hi
    lo = hi - SCAN_STEP
    # Scan down in SCAN_STEP steps (too low a crouch violates the ankle limits, so the margin is
    # not monotone over the whole range), then bisect the bracket found.
    while _knee_margin_at(robot, step_length, step_period, lo, duration) < margin:
        hi, lo = lo, lo - SCAN_STEP
        if lo < top - SCAN_DEPTH:
            raise Infeasible(
                f"no fixed height between {top - SCAN_DEPTH:.3f} and {top:.3f} m keeps the walk in reach, "
                f"within the joint limits and the knees flexed by {margin:g} rad at step length {step_length:g} m, period {step_period:g} s"
            )
    while hi - lo > HEIGHT_TOLERANCE:
        mid = 0.5 * (lo + hi)
        if _knee_margin_at(robot, step_length, step_period, mid, duration) >= margin:
            lo = mid
        else:
            hi = mid
    return lo


def fixed_height(robot: Robot | str, step_length: float, step_period: float,
                 duration: float = 10.0, knee_margin: float = FIXED_HEIGHT_KNEE_MARGIN) -> float:
    """The fixed walking CoM height [m] of the rule in the module docstring (within 0.2 mm)."""
    name = robot if isinstance(robot, str) else robot.name
    return _fixed_height(name, float(step_length), float(step_period), float(duration),
                         float(knee_margin))
