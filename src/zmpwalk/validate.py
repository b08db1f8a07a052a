"""Validation helpers shared by every parameter object, giving one message format.

Messages look like ``step_period = nan s is not finite`` or
``step_period = 3 s is out of range; expected 0.2 <= step_period <= 2``.
"""

from __future__ import annotations

import math

import numpy as np

from zmpwalk.errors import InvalidParameter
from zmpwalk.limits import VIDEO_HEIGHT, VIDEO_WIDTH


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


def check_int(name: str, value, lo: int | None = None, hi: int | None = None, unit: str = "") -> int:
    """Return ``value`` as int, or raise :class:`InvalidParameter` if it is not an integer in
    ``[lo, hi]`` (bools are refused; the message prints the bounds as integers)."""
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        try:
            value = int(str(value).strip()) if isinstance(value, str) else value
        except ValueError:
            raise InvalidParameter(f"{name} = {value!r} is not an integer") from None
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise InvalidParameter(f"{name} = {value!r} is not an integer")
    if isinstance(value, float | np.floating) and (not math.isfinite(value) or value != int(value)):
        raise InvalidParameter(f"{name} = {value!r} is not an integer")
    v = int(value)
    if (lo is not None and v < lo) or (hi is not None and v > hi):
        expected = "".join((f"{lo} <= " if lo is not None else "", name,
                            f" <= {hi}" if hi is not None else ""))
        raise InvalidParameter(f"{name} = {v}{_unit(unit)} is out of range; expected {expected}")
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


def check_video_size(size) -> tuple[int, int]:
    """``(width, height)`` [px] as ints, or :class:`InvalidParameter` naming the valid sizes
    (multiples of 8 within :data:`~zmpwalk.limits.VIDEO_WIDTH` x :data:`~zmpwalk.limits.VIDEO_HEIGHT`)."""
    try:
        width, height = size
        width, height = check_int("width", width), check_int("height", height)
    except (TypeError, ValueError):
        raise InvalidParameter(f"video size = {size!r} is not (width, height) in pixels") from None
    (w0, w1), (h0, h1) = VIDEO_WIDTH, VIDEO_HEIGHT
    if not (w0 <= width <= w1 and h0 <= height <= h1) or width % 8 or height % 8:
        raise InvalidParameter(f"video size = {width}x{height} px is invalid; expected multiples "
                               f"of 8 within {w0}..{w1} x {h0}..{h1} (the offscreen buffer)")
    return width, height
