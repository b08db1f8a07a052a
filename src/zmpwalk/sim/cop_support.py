"""Where the measured CoP sits relative to the planned support polygon (pure NumPy).

:func:`single_support_inside` is the fraction of the planned single-support samples at which the
measured centre of pressure lies inside (or on) the planner's support polygon of that sample
(:func:`zmpwalk.gait.support_polygon`: the support foot's sole outline as the planner draws it).
Samples after a fall are left out; a single-support sample with no CoP (NaN: the feet carry less
than the runner's minimum force) counts as outside, since the planned foot is not carrying the robot.
"""

from __future__ import annotations

import numpy as np

from zmpwalk.gait import Support, WalkPlan


def single_support_margins(plan: WalkPlan, cop: np.ndarray, standing: np.ndarray | None = None) -> np.ndarray:
    """Signed distance [m] (> 0 inside) of the CoP ``(n, 2)`` to the planned polygon at every
    single-support sample of the first ``n`` (where ``standing``, default all); NaN for no CoP.

    In single support the planner's polygon is the support foot's sole rectangle
    (:func:`zmpwalk.gait.sole_corners`, axis-aligned), so the margin is the smallest of the four
    edge distances, computed for all samples at once (equal to :func:`polygon_margin` of
    :func:`support_polygon`, tested)."""
    s = plan.samples()
    cop = np.asarray(cop, float)
    n = len(cop)
    keep = (s.support[:n] != Support.DOUBLE) & (np.ones(n, bool) if standing is None else standing[:n])
    g = plan.params
    foot = np.where((s.support[:n] == Support.LEFT)[:, None], s.left_pos[:n, :2], s.right_pos[:n, :2])
    d = cop - foot - np.array([g.sole_center_x, 0.0])
    half = np.array([0.5 * g.sole_length, 0.5 * g.sole_width])
    margin = np.min(half - np.abs(d), axis=1)
    return margin[keep]


def single_support_inside(plan: WalkPlan, cop: np.ndarray, standing: np.ndarray | None = None) -> float:
    """Fraction of the single-support samples with the CoP inside the planned polygon (NaN: none)."""
    m = single_support_margins(plan, cop, standing)
    if len(m) == 0:
        return float("nan")
    return float(np.mean(np.nan_to_num(m, nan=-1.0) >= 0.0))
