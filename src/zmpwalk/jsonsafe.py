"""Strict JSON from zmpwalk's values: the one cleaning every JSON writer and ``--json`` printer uses.

JSON has no NaN or infinity, and ``json`` does not know NumPy types. :func:`json_safe` turns NumPy
arrays and scalars into Python lists and numbers, mapping keys into strings, tuples into lists,
and non-finite floats into None (``null``), e.g. ``cot`` when a robot made no forward progress.
"""

from __future__ import annotations

import math


def json_safe(value):
    """``value`` made strict-JSON-ready (see the module docstring); other objects pass unchanged."""
    if isinstance(value, dict):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [json_safe(v) for v in value]
    if hasattr(value, "tolist") and not isinstance(value, str):  # NumPy array or scalar
        value = value.tolist()
        if isinstance(value, list):
            return [json_safe(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value
