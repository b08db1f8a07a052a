"""Footstep plan and walk timeline for straight forward walking.

World frame: x forward, y to the left, z up, origin on the ground midway between the feet at the
start. Foot positions are those of the foot-frame origin (the point on the sole below the ankle).

Timeline of a walk (``d`` = double_support_ratio, ``T_i`` = period of step ``i``):

====================  ==========================================================  ==============
interval              what happens                                                support code
====================  ==========================================================  ==============
start                 stand ``start_hold_duration``, then shift the ZMP from      DOUBLE
                      between the feet to the first support foot
step i (i = 1..N)     single support ``(1 - d) T_i`` (the other foot swings to    LEFT / RIGHT,
                      ``x_prev + step_length_i``), then double support ``d T_i``  then DOUBLE
                      (ZMP moves to the foot just landed)
closing step          single support ``(1 - d) T_N``: the rear foot swings to     LEFT / RIGHT
                      beside the front one (feet together)
stop                  shift the ZMP back between the feet, then stand             DOUBLE
                      until the end of the walk
====================  ==========================================================  ==============

Footholds: the two standing ones at x = 0, then ``x_i = x_{i-1} + step_length_i`` for the walking
steps, then the closing foothold at ``x_N`` (beside the last one).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait.footroll import REAR_FRONT_TOLERANCE, FootRolls
from zmpwalk.gait.params import GaitParams, StepSequence
from zmpwalk.gait.segments import Segments

SIDES = ("left", "right")


class Support(IntEnum):
    """Support phase codes returned by ``WalkPlan.support(t)``."""

    DOUBLE = 0  #: both feet on the ground (standing, ZMP shifts, double support)
    LEFT = 1  #: single support on the left foot (the right foot swings)
    RIGHT = 2  #: single support on the right foot (the left foot swings)


@dataclass(frozen=True)
class Footstep:
    """One foothold.

    Attributes:
        side: ``"left"`` or ``"right"``.
        x: foothold position, forward [m].
        y: foothold position, lateral [m].
        t_lift: when the foot leaves its previous foothold [s] (0 for the standing footholds).
        t_land: when the foot lands here [s] (0 for the standing footholds).
    """

    side: str
    x: float
    y: float
    t_lift: float
    t_land: float


@dataclass(frozen=True)
class Timeline:
    """Footholds and the piecewise-smooth reference trajectories of a walk.

    Attributes:
        footsteps: standing footholds (right, left), walking footholds, closing foothold.
        boundaries: start times of the planning intervals [s] ``(M,)``: start, each walking step,
            the closing step and the stop; the receding window counts these as steps.
        duration: end of the walk [s].
        zmp: ZMP reference segments ``(d = 2)`` [m].
        support: support-phase segments (``code`` is a :class:`Support`).
        feet: per side, horizontal foot segments ``(d = 2)`` [m]; ``code`` 1 marks a swing.
        tail_period: step period used to extend the window past the end of the walk [s].
        rolls: per side, the toe-off / heel-strike table aligned with ``feet`` (all zero for
            flat feet).
        params: the walk's shared settings (swing height, sole outline, foot roll).
        swing_heights: None when every step uses ``params``' swing height; else per side the
            swing apex [m] of each ``feet`` row (0 on the ground), from the steps' own gait
            (:attr:`~zmpwalk.gait.params.StepCommand.gait`).
        swing_ramps: None or, like ``swing_heights``, each ``feet`` row's swing profile ramp
            (:attr:`~zmpwalk.gait.params.GaitParams.swing_ramp`; 0 on the ground).
    """

    footsteps: tuple[Footstep, ...]
    boundaries: np.ndarray
    duration: float
    zmp: Segments
    support: Segments
    feet: dict[str, Segments]
    tail_period: float
    rolls: dict[str, FootRolls]
    params: GaitParams
    swing_heights: dict[str, np.ndarray] | None = None
    swing_ramps: dict[str, np.ndarray] | None = None

    @property
    def n_walking_steps(self) -> int:
        """Number of walking steps (the closing step excluded)."""
        return len(self.footsteps) - 3


def build_timeline(seq: StepSequence, duration: float) -> Timeline:
    """Lay out footholds and phase times for ``seq`` within ``duration`` [s].

    Raises:
        InvalidParameter: no walking step, or the steps do not fit in ``duration``.
    """
    p = seq.params
    if not seq.steps:
        raise InvalidParameter(
            f"duration = {duration:g} s leaves no room for a step; a walk of one "
            f"{p.step_period:g} s step needs at least {_min_duration(seq):g} s"
        )
    half = 0.5 * p.foot_spacing
    off = np.array([p.zmp_offset_x, 0.0])
    inward = {"left": np.array([0.0, -p.zmp_inward_y]), "right": np.array([0.0, p.zmp_inward_y])}
    lateral = {"left": half, "right": -half}
    pos = {"left": np.array([0.0, half]), "right": np.array([0.0, -half])}
    code_of = {"left": int(Support.LEFT), "right": int(Support.RIGHT)}
    dbl = int(Support.DOUBLE)

    def mid():
        return 0.5 * (pos["left"] + pos["right"]) + off

    def travel(q):  # half the heel-to-toe travel of the single support whose gait is q
        return np.array([0.5 * q.zmp_travel_x, 0.0])

    def heel_zmp(side, q):  # where the ZMP enters a support foot (behind its point when it travels)
        return pos[side] + off + inward[side] - travel(q)

    def toe_zmp(side, q):  # where it leaves it (q: the gait of the single support on it)
        return pos[side] + off + inward[side] + travel(q)

    # the gait of each single support: the walking steps', then the closing step's (the last's)
    ss_gait = [st.params(p) for st in seq.steps] + [seq.steps[-1].params(p)]

    swing = p.first_swing
    support = "right" if swing == "left" else "left"
    t_hold, t_first = p.start_hold_duration, p.first_step_time
    zmp = [(0.0, t_hold, mid(), mid(), dbl),
           (t_hold, t_first, mid(), heel_zmp(support, ss_gait[0]), dbl)]
    sup = [(0.0, t_first, 0, 0, dbl)]
    feet: dict[str, list] = {s: [] for s in SIDES}
    rolls: dict[str, list] = {s: [] for s in SIDES}  # (lift, land, lift_time, land_time) per row
    apex: dict[str, list] = {s: [] for s in SIDES}  # swing apex per row (0 on the ground)
    ramps: dict[str, list] = {s: [] for s in SIDES}  # swing profile ramp per row (0 on the ground)
    heel_in: dict[str, tuple[float, float]] = {s: (0.0, 0.0) for s in SIDES}  # pending heel roll
    last = {s: 0.0 for s in SIDES}
    footsteps = [Footstep("right", 0.0, -half, 0.0, 0.0), Footstep("left", 0.0, half, 0.0, 0.0)]
    boundaries = [0.0]
    other = {"left": "right", "right": "left"}

    def swing_to(target, t0, t1, ds_before, ds_after, before, q):
        # before: the gait of the double support before the lift-off (its toe-off); q: this step's
        tol = REAR_FRONT_TOLERANCE
        rear = pos[swing][0] < pos[other[swing]][0] - tol and ds_before > 0.0
        front = target[0] > pos[other[swing]][0] + tol and ds_after > 0.0
        toe = before.toe_off_angle if rear else 0.0
        heel = q.heel_strike_angle if front else 0.0
        land_angle, land_time = heel_in[swing]
        feet[swing].append((last[swing], t0, pos[swing], pos[swing], 0))
        rolls[swing].append((toe, land_angle, before.toe_off_fraction * ds_before if toe else 0.0,
                             land_time))
        apex[swing].append(0.0)
        ramps[swing].append(0.0)
        feet[swing].append((t0, t1, pos[swing], target, 1))
        rolls[swing].append((toe, -heel, 0.0, 0.0))
        apex[swing].append(q.swing_height)
        ramps[swing].append(q.swing_ramp)
        heel_in[swing] = (-heel, q.heel_strike_fraction * ds_after if heel else 0.0)
        last[swing] = t1
        footsteps.append(Footstep(swing, float(target[0]), float(target[1]), t0, t1))
        pos[swing] = target

    # The ZMP moves to the front foot once it is flat and before the rear heel rises.
    t, x_front, ds_prev, q_prev = t_first, 0.0, 0.0, p
    for i, st in enumerate(seq.steps):
        q, q_next = ss_gait[i], ss_gait[i + 1]
        boundaries.append(t)
        T = st.step_period
        t_ss = t + (1.0 - q.double_support_ratio) * T
        ds = q.double_support_ratio * T
        x_front += st.step_length
        target = np.array([x_front, lateral[swing]])
        ahead = target[0] > pos[support][0] + REAR_FRONT_TOLERANCE
        heel_time = q.heel_strike_fraction * ds if ahead and q.heel_strike_angle > 0 else 0.0
        toe_time = q.toe_off_fraction * ds if ahead and q.toe_off_angle > 0 else 0.0
        zmp.append((t, t_ss, heel_zmp(support, q), toe_zmp(support, q), code_of[support]))
        start = toe_zmp(support, q)
        sup += [(t, t_ss, 0, 0, code_of[support]), (t_ss, t + T, 0, 0, dbl)]
        swing_to(target, t, t_ss, ds_prev, ds, q_prev, q)
        enter = heel_zmp(swing, q_next)  # the next single support's entry point
        zmp.append((t_ss, t_ss + heel_time, start, start, dbl))
        zmp.append((t_ss + heel_time, t + T - toe_time, start, enter, dbl))
        zmp.append((t + T - toe_time, t + T, enter, enter, dbl))
        swing, support = support, swing
        t += T
        ds_prev, q_prev = ds, q
    # Closing step: the rear foot comes beside the front one (the last step's period and gait).
    boundaries.append(t)
    T_last = seq.steps[-1].step_period
    t_ss = t + (1.0 - q_prev.double_support_ratio) * T_last
    zmp.append((t, t_ss, heel_zmp(support, q_prev), toe_zmp(support, q_prev), code_of[support]))
    sup.append((t, t_ss, 0, 0, code_of[support]))
    swing_to(np.array([x_front, lateral[swing]]), t, t_ss, ds_prev, 0.0, q_prev, q_prev)
    # Stop: ZMP back between the feet, then stand.
    boundaries.append(t_ss)
    t_stop = t_ss + p.stop_shift_duration
    zmp.append((t_ss, t_stop, toe_zmp(support, q_prev), mid(), dbl))
    zmp.append((t_stop, np.inf, mid(), mid(), dbl))
    sup.append((t_ss, np.inf, 0, 0, dbl))
    for s in SIDES:
        feet[s].append((last[s], np.inf, pos[s], pos[s], 0))
        rolls[s].append((0.0, heel_in[s][0], 0.0, heel_in[s][1]))
        apex[s].append(0.0)
        ramps[s].append(0.0)
    need = t_stop + p.stop_hold_duration
    if need > duration + 1e-9:
        raise InvalidParameter(
            f"duration = {duration:g} s is too short for {len(seq.steps)} steps; "
            f"expected duration >= {need:g} s"
        )
    zmp = [r for r in zmp if r[1] > r[0]]
    own = any(st.gait is not None for st in seq.steps)

    def per_row(values):  # a per-swing value on each kept feet row (None: the walk's own)
        return None if not own else {
            s: np.array([v for r, v in zip(feet[s], values[s], strict=True) if r[1] > r[0]], float)
            for s in SIDES}

    return Timeline(
        footsteps=tuple(footsteps),
        boundaries=np.asarray(boundaries),
        duration=float(duration),
        zmp=Segments.from_rows(zmp),
        support=Segments.from_rows([(a, b, (0.0,), (0.0,), c) for a, b, _, _, c in sup]),
        feet={s: Segments.from_rows([r for r in feet[s] if r[1] > r[0]]) for s in SIDES},
        tail_period=T_last,
        rolls={s: _rolls([rl for r, rl in zip(feet[s], rolls[s], strict=True) if r[1] > r[0]])
               for s in SIDES},
        params=p,
        swing_heights=per_row(apex),
        swing_ramps=per_row(ramps),
    )


def _rolls(rows: list[tuple[float, float, float, float]]) -> FootRolls:
    a = np.asarray(rows, float).reshape(-1, 4)
    return FootRolls(a[:, 0], a[:, 1], a[:, 2], a[:, 3])


def _min_duration(seq: StepSequence) -> float:
    p = seq.params
    T = p.step_period
    return (p.first_step_time + T + (1 - p.double_support_ratio) * T + p.stop_shift_duration
            + p.stop_hold_duration)
