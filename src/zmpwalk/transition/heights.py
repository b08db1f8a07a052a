"""The CoM height of each speed before and after a change: a learned table, or a default.

A learned table maps ``"L,T"`` (step length [m], step period [s]) to the Fourier terms
``[C, b1, b2, a1, a2]`` [m] (DESIGN 3.3 order). It is read from ``--table PATH`` or, when that is
not given, from the package file ``zmpwalk/data/learned_<robot>.json`` if it exists (the same
mapping, optionally wrapped as ``{"table": {...}}``).

Default for a speed missing from the table (:func:`default_height`): the offset ``C`` of the
fixed-height rule (:func:`zmpwalk.walking.fixed_height`) for that speed and robot, plus
``b2 = DEFAULT_B2 = -3 mm`` (all other terms 0). With the walk's time origin at the start of a step
(lift-off), ``b2 < 0`` puts the CoM lowest around double support, where the trailing leg is most
stretched, and highest around mid single support, as in the inverted-pendulum vault. Measured on
10 s walks at the fixed-height C (gait of commit 7b80eea: 10 % double support, 15 mm swing):
``b2 = +3 mm`` puts nao-v5's trailing leg out of reach at every speed tried; ``-3 mm`` walks every
speed either robot walks at fixed height, lowers nao-v5's sum of squared torques by 1-15 % at
(0.06|0.10 m, 0.6|0.8 s) and (0.10 m, 0.4 s), and makes nao-rcss3d walk (0.10 m, 0.4 s), where it
falls at fixed height. The two speeds of a change then differ in offset (C falls as the step
grows) and in shape (the period of the oscillation).
"""

from __future__ import annotations

import json
import math
from importlib import resources
from pathlib import Path

import numpy as np

from zmpwalk.errors import InvalidParameter

#: Default step-harmonic cosine term [m] (see the module docstring).
DEFAULT_B2 = -0.003

HeightTable = dict[tuple[float, float], tuple[float, float, float, float, float]]


def _key(text: str) -> tuple[float, float]:
    parts = str(text).split(",")
    try:
        L, T = (float(p) for p in parts)
    except ValueError:
        raise InvalidParameter(
            f"table key {text!r} is not 'L,T'; expected step length [m] and period [s]") from None
    if not (math.isfinite(L) and math.isfinite(T)):
        raise InvalidParameter(f"table key {text!r} is not finite")
    return round(L, 6), round(T, 6)


def parse_table(doc: object, origin: str = "table") -> HeightTable:
    """A table from its JSON document (``{"L,T": [C, b1, b2, a1, a2], ...}``).

    Raises:
        InvalidParameter: not a mapping, a bad key, or a value that is not 5 finite numbers.
    """
    if isinstance(doc, dict) and set(doc) == {"table"}:
        doc = doc["table"]
    if not isinstance(doc, dict):
        raise InvalidParameter(f"{origin} is a {type(doc).__name__}; expected a JSON object "
                               '{"L,T": [C, b1, b2, a1, a2]}')
    table: HeightTable = {}
    for k, v in doc.items():
        try:
            vec = np.asarray(v, dtype=float).ravel()
        except (TypeError, ValueError):
            vec = np.array([])
        if vec.shape != (5,) or not np.isfinite(vec).all():
            raise InvalidParameter(
                f"{origin}[{k!r}] = {v!r}; expected 5 finite numbers [C, b1, b2, a1, a2] [m]")
        table[_key(k)] = tuple(float(x) for x in vec)  # type: ignore[assignment]
    return table


def load_table(path: str | Path | None, robot: str) -> tuple[HeightTable, str | None]:
    """The learned table of ``path``, else the packaged ``learned_<robot>.json``, else empty.

    Returns ``(table, where it came from or None)``.

    Raises:
        InvalidParameter: ``path`` is unreadable or not valid JSON of the documented shape.
    """
    if path is not None:
        try:
            doc = json.loads(Path(path).read_text())
        except (OSError, ValueError) as exc:
            raise InvalidParameter(f"--table {path}: {exc}") from None
        return parse_table(doc, str(path)), str(path)
    res = resources.files("zmpwalk").joinpath("data", f"learned_{robot}.json")
    if res.is_file():
        return parse_table(json.loads(res.read_text()), f"learned_{robot}.json"), \
            f"zmpwalk/data/learned_{robot}.json"
    return {}, None


def default_height(robot: str, step_length: float, step_period: float) -> np.ndarray:
    """``(C, 0, DEFAULT_B2, 0, 0)`` [m] with C of the fixed-height rule (raises Infeasible when
    no fixed height keeps that speed in reach)."""
    from zmpwalk.walking import fixed_height

    C = fixed_height(robot, step_length, step_period)
    return np.array([C, 0.0, DEFAULT_B2, 0.0, 0.0])


def speed_height(robot: str, step_length: float, step_period: float,
                 table: HeightTable) -> tuple[np.ndarray, str]:
    """Fourier terms [m] of one speed and where they came from (``"table"`` or ``"default"``)."""
    key = (round(float(step_length), 6), round(float(step_period), 6))
    if key in table:
        return np.array(table[key]), "table"
    return default_height(robot, step_length, step_period), "default"
