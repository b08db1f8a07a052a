"""Summary statistics over measurements that may be missing (None: a walk that failed, a ratio
without a baseline). One definition for every summary of zmpwalk (learning, generalisation,
speed changes)."""

from __future__ import annotations

import numpy as np


def _present(values) -> list[float]:
    return [float(x) for x in values if x is not None]


def mean_or_none(values) -> float | None:
    """Mean of the values that are not None; None when there are none."""
    v = _present(values)
    return float(np.mean(v)) if v else None


def median_or_none(values) -> float | None:
    """Median of the values that are not None; None when there are none."""
    v = _present(values)
    return float(np.median(v)) if v else None


def ratio_or_none(a, b) -> float | None:
    """``a / b``, or None when either is missing or ``b`` is not positive."""
    return None if a is None or b is None or not b > 0 else float(a) / float(b)
