"""Where the measured CoP sits relative to the planned support polygon (pure NumPy).

:func:`single_support_inside` is the fraction of the planned single-support samples at which the
measured centre of pressure lies inside (or on) the planner's support polygon of that sample
(:func:`zmpwalk.gait.support_polygon`: the support foot's sole outline as the planner draws it).
Samples after a fall are left out; a single-support sample with no CoP (NaN: the feet carry less
than the runner's minimum force) counts as outside, since the planned foot is not carrying the robot.
"""

from __future__ import annotations

import numpy as np

from zmpwalk.gait import Support, WalkPlan, polygon_margin, support_polygon


def single_support_margins(plan: WalkPlan, cop: np.ndarray, standing: np.ndarray | None = None) -> np.ndarray:
    """Signed distance [m] (> 0 inside) of the CoP ``(n, 2)`` to the planned polygon at every
    single-support sample of the first ``n`` (where ``standing``, default all); NaN for no CoP."""
    s = plan.samples()
    n = len(cop)
    keep = (s.support[:n] != Support.DOUBLE) & (np.ones(n, bool) if standing is None else standing[:n])
    out = []
    for i in np.flatnonzero(keep):
        if not np.all(np.isfinite(cop[i])):
            out.append(np.nan)
            continue
        poly = support_polygon(plan.params, int(s.support[i]), s.left_pos[i, :2], s.right_pos[i, :2])
        out.append(polygon_margin(poly, cop[i]))
    return np.array(out)


def single_support_inside(plan: WalkPlan, cop: np.ndarray, standing: np.ndarray | None = None) -> float:
    """Fraction of the single-support samples with the CoP inside the planned polygon (NaN: none)."""
    m = single_support_margins(plan, cop, standing)
    if len(m) == 0:
        return float("nan")
    return float(np.mean(np.nan_to_num(m, nan=-1.0) >= 0.0))
