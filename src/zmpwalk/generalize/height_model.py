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
simulation, ~50 ms) and lowers C in :data:`GUARD_STEP` steps, at most :data:`GUARD_DEPTH`, until
every sample is reachable with C and with C + :data:`GUARD_MARGIN` (so the walk does not sit on
the edge of reach: leave-one-out walks at C + 0.2 mm of guarded predictions failed the IK without
the margin); ``guard=False`` returns the raw regression.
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
from zmpwalk.walking import fixed_height, in_reach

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


def plannable(robot: str, step_length: float, step_period: float, height,
              duration: float = RULE_DURATION) -> bool:
    """Whether the constant-speed walk with Fourier terms ``height`` [m] plans and every
    sample's whole-body IK is in reach (the checks of an episode, without the simulation:
    :func:`zmpwalk.walking.in_reach`).

    Raises:
        InvalidParameter: the walk itself is malformed (e.g. too short for one step).
    """
    return in_reach(get_robot(robot), step_length, step_period, height, duration)


def reach_guard(robot: str, step_length: float, step_period: float, height,
                duration: float = RULE_DURATION) -> tuple[np.ndarray, float]:
    """``height`` [m] with C lowered until the walk plans (see the module docstring); returns
    ``(height, how much C was lowered [m])``.

    Raises:
        Unreachable: still out of reach with C lowered by :data:`GUARD_DEPTH`.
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
    raise Unreachable(
        f"the predicted height (C = {h[0]:.4f} m) at ({step_length:.3g} m, {step_period:.3g} s) "
        f"stays out of reach with C lowered by up to {GUARD_DEPTH * 1e3:g} mm", 0.0)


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
