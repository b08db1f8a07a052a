"""Validation helpers shared by every parameter object, giving one message format.

Messages look like ``step_period = nan s is not finite`` or
``step_period = 3 s is out of range; expected 0.2 <= step_period <= 2``.
"""

from __future__ import annotations

import math

import numpy as np

from zmpwalk.errors import InvalidParameter


def _fmt(value: float) -> str:
    return f"{value:g}"


def _unit(unit: str) -> str:
    return f" {unit}" if unit else ""


def check_finite(name: str, value: float, unit: str = "") -> float:
    """Return ``value`` as float, or raise :class:`InvalidParameter` if it is not a finite number."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InvalidParameter(f"{name} = {value!r} is not a number") from None
    if not math.isfinite(v):
        raise InvalidParameter(f"{name} = {_fmt(v)}{_unit(unit)} is not finite")
    return v


def check_range(
    name: str,
    value: float,
    lo: float | None = None,
    hi: float | None = None,
    unit: str = "",
    *,
    lo_open: bool = False,
    hi_open: bool = False,
) -> float:
    """Check that ``value`` is finite and inside ``[lo, hi]`` (open ends on request)."""
    v = check_finite(name, value, unit)
    bad = (
        (lo is not None and (v <= lo if lo_open else v < lo))
        or (hi is not None and (v >= hi if hi_open else v > hi))
    )
    if bad:
        parts = []
        if lo is not None:
            parts.append(f"{_fmt(lo)} {'<' if lo_open else '<='} ")
        parts.append(name)
        if hi is not None:
            parts.append(f" {'<' if hi_open else '<='} {_fmt(hi)}")
        raise InvalidParameter(
            f"{name} = {_fmt(v)}{_unit(unit)} is out of range; expected {''.join(parts)}"
        )
    return v


def check_choice(name: str, value: str, choices: tuple[str, ...] | list[str]) -> str:
    """Check that ``value`` is one of ``choices``."""
    if value not in choices:
        raise InvalidParameter(
            f"{name} = {value!r} is not a valid choice; expected one of {', '.join(map(repr, choices))}"
        )
    return value


def check_array_finite(name: str, arr: np.ndarray) -> np.ndarray:
    """Raise :class:`InvalidParameter` if ``arr`` holds a NaN or infinity (names the first index)."""
    a = np.asarray(arr, dtype=float)
    bad = ~np.isfinite(a)
    if bad.any():
        idx = tuple(int(i) for i in np.argwhere(bad)[0])
        raise InvalidParameter(f"{name}[{', '.join(map(str, idx))}] = {a[idx]} is not finite")
    return a
