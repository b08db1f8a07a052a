"""The CoM height of any supported speed: a regression over the learned table, refusing speeds
outside its region of support.

Targets: ``(C - C_rule(L, T), b1, b2, a1, a2)`` [m], with ``C_rule`` the fixed-height rule
(:func:`zmpwalk.walking.fixed_height`, 10 s walk). The rule already holds what makes C depend on
speed (the highest height keeping the knees flexed over the planned walk); learned offsets sit a
few millimetres around it, and a C a few millimetres above the rule can fall (nao-v5 at 0.8 s,
fixed height at the learned C), so the model predicts the learned departure from the rule and adds
the rule back. A spec ending in ``-abs`` (e.g. ``linear-abs``, the paper's literal suggestion)
regresses C itself. A speed is supported when it lies in the convex hull of the learned speeds
(:class:`~zmpwalk.generalize.region.SupportRegion`) and its fixed-height rule exists.

Reach guard: a regression knows nothing of the legs' reach, and a predicted C a few millimetres
too high puts the trailing leg out of reach (measured, leave-one-out on nao-v5's table: every
failed prediction was an IK failure at a grid corner, C 3-7 mm above the learned one, none a
fall). :meth:`HeightModel.predict` therefore plans the walk (planner + whole-body IK, no
simulation, 15-50 ms) and lowers C in :data:`GUARD_STEP` steps, at most :data:`GUARD_DEPTH`, until
every sample is reachable with C and with C + :data:`GUARD_MARGIN` (so the walk does not sit on
the edge of reach: leave-one-out walks at C + 0.2 mm of guarded predictions failed the IK without
the margin); ``guard=False`` returns the raw regression.

Sub-millimetre windows: at a long or fast step the C that plan can form a window narrower than
the 1 mm scan (or than the margin): too high and the leg stretches (a hip pitch or the reach),
too low and an ankle pitch leaves its range. Measured at nao-rcss3d 0.18 m / 0.6 s, zero
amplitudes: C plans from 240.046 to 240.304 mm, 0.26 mm. When the scan finds no C, the guard
searches the same range finer (:func:`fine_guard`): at each whole-millimetre point it tells a
too-high C from a too-low one by whether lowering C by :data:`GUARD_RESOLUTION` brings the walk
closer to reach (the IK's out-of-reach distance, :func:`reach_miss`), bisects each adjacent
too-high / too-low pair to :data:`GUARD_RESOLUTION`, and finds the window's edges the same way.
It keeps the margin where the window is wide enough and takes the window's middle where it is
not. A prediction the scan guards is returned exactly as before.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.errors import Infeasible, Unreachable
from zmpwalk.generalize.models import MODEL_KINDS, SpeedModel, fit_model
from zmpwalk.generalize.region import OutsideSupport, SupportRegion
from zmpwalk.generalize.table import LearnedTable, load_shipped, package_meta
from zmpwalk.robot import get_robot
from zmpwalk.validate import check_choice
from zmpwalk.walking import fixed_height, plan_and_targets

#: Model specs compared by leave-one-out: a kind of :data:`MODEL_KINDS`, ``-abs`` = absolute C.
MODEL_SPECS = ("constant", "linear", "linear-abs", "bilinear", "quadratic", "gp")
#: The spec used when the package data name none (the leave-one-out winner, see the README).
DEFAULT_SPEC = "linear"
#: Walk length the rule and the learned tables refer to [s].
RULE_DURATION = 10.0
#: Reach guard: C is lowered in steps of GUARD_STEP [m], at most GUARD_DEPTH [m].
GUARD_STEP = 0.001
GUARD_DEPTH = 0.010
#: Reach the guarded C must keep in hand [m].
GUARD_MARGIN = 0.0005
#: Resolution [m] of the fine search when the whole-millimetre scan finds no C (1 um: 50x below
#: the narrowest window reported, 0.05 mm, and 260x below the one measured at nao-rcss3d 0.18 m /
#: 0.6 s; ten halvings of 1 mm, each one plan; lowering C by 1 um moves the IK's out-of-reach
#: distance there by 0.6-2 um, well above its noise, so the direction test is sound).
GUARD_RESOLUTION = 1e-6


def plannable(robot: str, step_length: float, step_period: float, height,
              duration: float = RULE_DURATION) -> bool:
    """Whether the constant-speed walk with Fourier terms ``height`` [m] plans and every
    sample's whole-body IK is in reach (the checks of an episode, without the simulation:
    :func:`zmpwalk.walking.in_reach`).

    Raises:
        InvalidParameter: the walk itself is malformed (e.g. too short for one step).
    """
    return reach_miss(robot, step_length, step_period, height, duration) is None


def reach_miss(robot: str, step_length: float, step_period: float, height,
               duration: float = RULE_DURATION) -> float | None:
    """None when the walk plans (:func:`plannable`), else how far out of reach it is [m]: the
    IK's :attr:`~zmpwalk.errors.Unreachable.distance` (a joint limit: its excess times its lever
    to the foot), ``inf`` when the plan is infeasible (no distance to compare)."""
    try:
        plan_and_targets(get_robot(robot), step_length, step_period, np.asarray(height, float),
                         duration)
    except Unreachable as exc:
        return exc.distance
    except Infeasible:
        return float("inf")
    return None


def _with_c(h: np.ndarray, c: float) -> np.ndarray:
    out = h.copy()
    out[0] = c
    return out


def fine_guard(robot: str, step_length: float, step_period: float, height,
               duration: float = RULE_DURATION) -> float | None:
    """The guarded C [m] in ``[C - GUARD_DEPTH, C]`` found at :data:`GUARD_RESOLUTION`, or None
    when none plans there (see the module docstring). Deterministic: a fixed sequence of plans.

    A window ``[lo, hi]`` found: ``hi - GUARD_MARGIN`` where that is still in it (the scan's
    margin), else its middle, and never above the prediction. The search assumes the C that plan between
    a too-high and a too-low point form one interval; where the out-of-reach distance does not
    fall towards a window (measured at nao-rcss3d 0.18 m / 0.6 s with the learned amplitudes:
    the limit that binds switches between the ankles and a hip pitch and never reaches zero), the
    bisection closes on that switch and reports no C.
    """
    h = np.array(height, float)
    c0, res = float(h[0]), GUARD_RESOLUTION
    bottom = c0 - GUARD_DEPTH
    miss = {}

    def at(c: float) -> float | None:
        if c not in miss:
            miss[c] = reach_miss(robot, step_length, step_period, _with_c(h, c), duration)
        return miss[c]

    def high(c: float) -> bool | None:
        """Whether lowering ``c`` helps (None: it plans just below, or no distance to compare)."""
        below = at(c - res)
        if below is None or not np.isfinite(below) or not np.isfinite(at(c)):
            return None
        return below < at(c)

    n = int(round(GUARD_DEPTH / GUARD_STEP))
    coarse = [c0 - k * GUARD_STEP for k in range(n + 1)]
    found, above, below = None, c0 + GUARD_MARGIN, bottom  # a plannable C between two failing
    for k, c in enumerate(coarse):
        if at(c) is None:
            found, above, below = c, (coarse[k - 1] if k else c0 + GUARD_MARGIN), bottom
            break
    if found is None:
        kinds = [high(c) for c in coarse]
        for k in range(n):
            if found is not None:
                break
            if at(coarse[k] - res) is None:  # a window right below a whole-millimetre point
                found, above, below = coarse[k] - res, coarse[k], coarse[k + 1]
            elif kinds[k] and kinds[k + 1] is False:  # too high above, too low below: bisect
                hi, lo = coarse[k], coarse[k + 1]
                while hi - lo > res:
                    mid = 0.5 * (hi + lo)
                    if at(mid) is None:
                        found, above, below = mid, hi, lo
                        break
                    kind = high(mid)
                    if kind is None:
                        if at(mid - res) is None:
                            found, above, below = mid - res, mid, lo
                        break
                    hi, lo = (mid, lo) if kind else (hi, mid)
    if found is None:
        return None
    top_ok, top_bad = found, above  # the window's upper edge: bisect between plans and fails
    while top_bad - top_ok > res:
        mid = 0.5 * (top_ok + top_bad)
        top_ok, top_bad = (mid, top_bad) if at(mid) is None else (top_ok, mid)
    low_ok, low_bad = found, below
    if at(below) is None:
        low_ok = below
    while low_ok - low_bad > res:
        mid = 0.5 * (low_ok + low_bad)
        low_ok, low_bad = (mid, low_bad) if at(mid) is None else (low_ok, mid)
    c = top_ok - GUARD_MARGIN if top_ok - GUARD_MARGIN >= low_ok else 0.5 * (low_ok + top_ok)
    c = min(c0, c)
    return c if at(c) is None else found


def reach_guard(robot: str, step_length: float, step_period: float, height,
                duration: float = RULE_DURATION) -> tuple[np.ndarray, float]:
    """``height`` [m] with C lowered until the walk plans (see the module docstring); returns
    ``(height, how much C was lowered [m])``: the whole-millimetre scan's C where it finds one,
    else :func:`fine_guard`'s.

    Raises:
        Unreachable: still out of reach with C lowered by :data:`GUARD_DEPTH`, at
            :data:`GUARD_RESOLUTION`.
    """
    h = np.array(height, float)
    n = int(round(GUARD_DEPTH / GUARD_STEP))
    up = np.array([GUARD_MARGIN, 0, 0, 0, 0])
    for k in range(n + 1):
        trial = h.copy()
        trial[0] -= k * GUARD_STEP
        if (plannable(robot, step_length, step_period, trial + up, duration)
                and (k == 0 or plannable(robot, step_length, step_period, trial, duration))):
            return trial, k * GUARD_STEP
    c = fine_guard(robot, step_length, step_period, h, duration)
    if c is not None:
        return _with_c(h, c), float(h[0] - c)
    raise Unreachable(
        f"the predicted height (C = {h[0]:.4f} m) at ({step_length:.3g} m, {step_period:.3g} s) "
        f"stays out of reach with C lowered by up to {GUARD_DEPTH * 1e3:g} mm (searched to "
        f"{GUARD_RESOLUTION * 1e6:g} um)", 0.0)


def rule_height(robot: str, step_length: float, step_period: float) -> float:
    """C of the fixed-height rule [m] at a speed (raises OutsideSupport when it has none)."""
    try:
        return fixed_height(robot, step_length, step_period, RULE_DURATION)
    except (Infeasible, Unreachable) as exc:
        raise OutsideSupport(
            f"speed ({step_length:.3g} m, {step_period:.3g} s) has no fixed-height walk for "
            f"{robot}, so no learned height can be predicted there: {exc}",
            (float(step_length), float(step_period))) from None


def split_spec(spec: str) -> tuple[str, bool]:
    """``(kind, relative_to_rule)`` of a model spec such as ``"gp"`` or ``"linear-abs"``."""
    check_choice("model", spec, MODEL_SPECS)
    kind = spec.removesuffix("-abs")
    check_choice("model kind", kind, MODEL_KINDS)
    return kind, not spec.endswith("-abs")


@dataclass
class HeightModel:
    """A fitted model of one robot's learned heights.

    Attributes:
        table: the learned gaits it was fitted to.
        spec: model spec (:data:`MODEL_SPECS`).
        region: its region of support.
        model: the fitted regression.
    """

    table: LearnedTable
    spec: str
    region: SupportRegion
    model: SpeedModel

    @property
    def robot(self) -> str:
        return self.table.robot

    def predict(self, step_length: float, step_period: float, *, guard: bool = True,
                duration: float = RULE_DURATION) -> np.ndarray:
        """``(C, b1, b2, a1, a2)`` [m] at a speed, reach-guarded for a ``duration`` [s] walk
        unless ``guard`` is False.

        Raises:
            OutsideSupport: the speed is outside the region, or has no fixed-height rule.
            Unreachable: the reach guard found no reachable C.
        """
        self.region.check(step_length, step_period)
        y = self.predict_unchecked(step_length, step_period)
        return reach_guard(self.robot, step_length, step_period, y, duration)[0] if guard else y

    def predict_unchecked(self, step_length: float, step_period: float) -> np.ndarray:
        """As :meth:`predict` without the region check (leave-one-out extrapolates)."""
        y = self.model.predict([[step_length, step_period]])[0].copy()
        if split_spec(self.spec)[1]:
            y[0] += rule_height(self.robot, step_length, step_period)
        return y


def fit_height_model(table: LearnedTable, spec: str = DEFAULT_SPEC) -> HeightModel:
    """Fit ``spec`` to ``table`` (rule-relative C unless the spec ends in ``-abs``)."""
    kind, relative = split_spec(spec)
    Y = table.params.copy()
    if relative:
        Y[:, 0] -= [rule_height(table.robot, L, T) for L, T in table.speeds]
    model = fit_model(kind, table.speeds, Y)
    return HeightModel(table, spec, SupportRegion.from_speeds(table.speeds, table.robot), model)


def load_model(robot: str, spec: str | None = None, folder=None) -> HeightModel:
    """The model of ``robot``'s shipped table (or ``folder``'s), with the spec its meta file
    names unless ``spec`` is given (default :data:`DEFAULT_SPEC`)."""
    table = load_shipped(robot, folder)
    spec = spec or package_meta(robot, folder).get("model") or DEFAULT_SPEC
    return fit_height_model(table, spec)
