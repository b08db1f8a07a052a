"""The fixed walking height of the baseline walk (the rule every fixed-height number uses).

Rule: **the highest constant CoM height at which the planned walk keeps both knees flexed by at
least** :data:`FIXED_HEIGHT_KNEE_MARGIN` **at every control sample**. The ``motor_safe`` gait
(the default, :data:`~zmpwalk.walking.gait_setup.MOTOR_SAFE_DEFAULT`; ``motor_safe=False`` is
the quintic gait with the knee rule alone) adds **and no joint target
faster than its motor** (:data:`SPEED_LIMIT_FRACTION` of the speed limit; a lower walk bends the
knees more, where a given change of leg length needs less knee motion). Where no height in the
search keeps the speeds, the rule takes the probed height (every :data:`SCAN_STEP` of the search) with
the knee margin and the lowest peak speed, the closest the walk comes to its motors (nao-v5 at
0.14 m / 0.4 s: 1.30 x at 234 mm instead of the knee rule's 2.19 x at 253 mm); the speed excess shows in
:func:`zmpwalk.walking.speed.target_speed_report`.
Higher is cheaper (straighter
legs carry the weight with less knee torque) until the legs approach full extension, where the IK
is singular, small CoM errors need large joint motions, and the swing/trailing leg runs out of
reach. Unlike a static rule, this one sees the whole planned walk: the lateral sway and the
trailing leg at the end of double support are what stretch a leg most.

Found by bisection on the height (each probe = plan + whole-body IK of a 10 s walk, ~20 ms);
results are cached per (robot, step length, step period, duration).

**The walk's own chain.** The probes plan the pendulum walk; the episode walks the multi-body
corrected plan (:attr:`~zmpwalk.walking.WalkSpec.multibody`, on by default), whose joint targets
differ slightly. With ``multibody`` the height found is checked once on the corrected chain; if
that leaves a joint range (nao-rcss3d at 0.18 m / 0.6 s: LAnklePitch 1.57e-5 rad beyond its limit
at the pendulum rule, in a window of reach 0.05 mm wide between the ankle and the hip limits),
the rule takes the highest height within the bisection's tolerance (:data:`HEIGHT_TOLERANCE`
above and below, every :data:`FINE_STEP`) that passes the rule on the pendulum plan *and* keeps
the corrected chain in reach, and raises :class:`~zmpwalk.errors.Infeasible` naming both when
there is none. Where the corrected chain is in reach at the rule (every walk that could be walked
before), the rule is unchanged.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from zmpwalk.errors import Infeasible, Unreachable
from zmpwalk.robot import Robot, get_robot, static_com_height
from zmpwalk.walking.chain import plan_and_targets
from zmpwalk.walking.gait_setup import MOTOR_SAFE_DEFAULT, foot_roll_default
from zmpwalk.walking.speed import target_speed_report

#: Minimum knee flexion over the walk of the fixed-height rule [rad] (~17 deg).
FIXED_HEIGHT_KNEE_MARGIN = 0.3
#: Largest joint-target speed over its limit the rule accepts [-].
SPEED_LIMIT_FRACTION = 1.0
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
#: Step of the corrected chain's search around the pendulum rule [m] (HEIGHT_TOLERANCE / 10).
FINE_STEP = 2e-5


def min_knee_flexion(robot: Robot, q: np.ndarray) -> float:
    """Smallest knee angle of either leg over the samples of ``q (N, J)`` [rad]."""
    idx = [robot.tree.joint(robot.constants.LEG_JOINTS[s][3]) for s in ("left", "right")]
    return float(np.min(q[:, idx]))


def _probe(robot: Robot, step_length: float, step_period: float, height: float,
           duration: float, foot_roll: bool, motor_safe: bool, gait_params=()) -> tuple[float, float]:
    """(smallest knee flexion [rad], peak joint-target speed over its limit [-]) of the walk at
    ``height``; (-1, inf) when it cannot be planned."""
    try:
        walk = plan_and_targets(robot, step_length, step_period, (height, 0.0, 0.0, 0.0, 0.0),
                                duration, foot_roll=foot_roll, motor_safe=motor_safe,
                                gait_params=gait_params)
    except (Unreachable, Infeasible):
        return -1.0, float("inf")
    tg = walk.targets
    return min_knee_flexion(robot, tg.q), target_speed_report(robot, tg.t, tg.ctrl).peak_ratio


def _search(ok, top: float, what: str) -> float:
    """Highest height below ``top`` where ``ok(h)``: scan down in SCAN_STEP steps (the
    conditions are not monotone over the whole range: too low a crouch violates the ankle
    limits), then bisect the bracket found. Raises Infeasible with ``what`` when none is."""
    hi, lo = top, top - SCAN_STEP
    while not ok(lo):
        hi, lo = lo, lo - SCAN_STEP
        if lo < top - SCAN_DEPTH:
            raise Infeasible(f"no fixed height between {top - SCAN_DEPTH:.3f} and {top:.3f} m {what}")
    while hi - lo > HEIGHT_TOLERANCE:
        mid = 0.5 * (lo + hi)
        if ok(mid):
            lo = mid
        else:
            hi = mid
    return lo


@functools.lru_cache(maxsize=256)
def _fixed_height(name: str, step_length: float, step_period: float, duration: float,
                  margin: float, speed: float, foot_roll: bool, motor_safe: bool,
                  gait_params: tuple = (), multibody: bool = True) -> float:
    robot = get_robot(name)
    top = float(static_com_height(robot, step_length, SCAN_START_KNEE)) + SCAN_START_ABOVE
    cache: dict[float, tuple[float, float]] = {}

    def probe(h):
        if h not in cache:
            cache[h] = _probe(robot, step_length, step_period, h, duration, foot_roll, motor_safe,
                              gait_params)
        return cache[h]

    knee_what = (f"keeps the walk in reach, within the joint limits and the knees flexed by {margin:g} rad "
                 f"at step length {step_length:g} m, period {step_period:g} s")

    def knee_ok(c):
        return probe(c)[0] >= margin

    def within_speed(c):
        return knee_ok(c) and probe(c)[1] <= speed

    h, passes = None, knee_ok  # passes: the test the height taken met (for the chain's search)
    if math.isfinite(speed):
        try:
            h, passes = _search(within_speed, top, knee_what), within_speed
        except Infeasible:
            # No height keeps the motors' speeds; the search probed every SCAN_STEP of the range.
            # Take the one closest to the limits among those with the knee margin.
            kept = [(v[1], -c) for c, v in cache.items() if v[0] >= margin]
            if kept:
                h = -min(kept)[1]
    if h is None:
        h = _search(passes, top, knee_what)
    if not multibody:
        return h
    return _on_walk_chain(robot, step_length, step_period, duration, foot_roll, motor_safe,
                          gait_params, h, passes)


def _corrected_error(robot: Robot, step_length: float, step_period: float, duration: float,
                     foot_roll: bool, motor_safe: bool, gait_params, h: float) -> str | None:
    """None when the multi-body corrected walk at ``h`` plans and stays in reach, else why not."""
    try:
        plan_and_targets(robot, step_length, step_period, (h, 0.0, 0.0, 0.0, 0.0), duration,
                         multibody=True, foot_roll=foot_roll, motor_safe=motor_safe,
                         gait_params=gait_params)
    except (Unreachable, Infeasible) as exc:
        return str(exc)
    return None


def _on_walk_chain(robot, step_length, step_period, duration, foot_roll, motor_safe, gait_params,
                   h: float, passes) -> float:
    """``h`` when the corrected chain is in reach there, else the highest height within
    +-HEIGHT_TOLERANCE (every FINE_STEP) passing both (module docstring)."""
    args = (robot, step_length, step_period, duration, foot_roll, motor_safe, gait_params)
    why = _corrected_error(*args, h)
    if why is None:
        return h
    n = int(round(HEIGHT_TOLERANCE / FINE_STEP))
    for k in range(n, -n - 1, -1):
        c = h + k * FINE_STEP
        if k and passes(c) and _corrected_error(*args, c) is None:
            return c
    raise Infeasible(
        f"no fixed height within {HEIGHT_TOLERANCE * 1e3:g} mm of the rule's {h:.5f} m keeps the "
        f"multi-body corrected walk in reach at step length {step_length:g} m, period "
        f"{step_period:g} s (at {h:.5f} m: {why})")


def fixed_height(robot: Robot | str, step_length: float, step_period: float,
                 duration: float = 10.0, knee_margin: float = FIXED_HEIGHT_KNEE_MARGIN,
                 speed_limit_fraction: float | None = None,
                 foot_roll: bool | None = None, motor_safe: bool = MOTOR_SAFE_DEFAULT,
                 gait_params=(), multibody: bool = True) -> float:
    """The fixed walking CoM height [m] of the rule in the module docstring (within 0.2 mm).

    ``speed_limit_fraction``: None takes :data:`SPEED_LIMIT_FRACTION` with ``motor_safe`` and
    ``inf`` (the motors' speeds ignored: the knee margin alone, the quintic gait's rule) without;
    ``foot_roll`` and ``motor_safe`` (cruise swing) as in
    :func:`~zmpwalk.walking.gait_setup.robot_gait`; ``gait_params`` as in
    :func:`~zmpwalk.walking.chain.plan_speed`; ``multibody``: the walk's chain is the multi-body
    corrected one (the :class:`~zmpwalk.walking.WalkSpec` default; see the module docstring).
    """
    name = robot if isinstance(robot, str) else robot.name
    if speed_limit_fraction is None:
        speed_limit_fraction = SPEED_LIMIT_FRACTION if motor_safe else math.inf
    if foot_roll is None:
        foot_roll = foot_roll_default(name, step_length, step_period)
    return _fixed_height(name, float(step_length), float(step_period), float(duration),
                         float(knee_margin), float(speed_limit_fraction), bool(foot_roll),
                         bool(motor_safe), tuple(gait_params), bool(multibody))
