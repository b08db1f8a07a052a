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

import numpy as np

from zmpwalk.generalize.table_format import HeightTable, load_table, parse_table
from zmpwalk.walking import fixed_height

__all__ = ["DEFAULT_B2", "HeightTable", "default_height", "load_table", "parse_table",
           "speed_height"]

#: Default step-harmonic cosine term [m] (see the module docstring).
DEFAULT_B2 = -0.003


def default_height(robot: str, step_length: float, step_period: float) -> np.ndarray:
    """``(C, 0, DEFAULT_B2, 0, 0)`` [m] with C of the fixed-height rule (raises Infeasible when
    no fixed height keeps that speed in reach)."""
    C = fixed_height(robot, step_length, step_period)
    return np.array([C, 0.0, DEFAULT_B2, 0.0, 0.0])


def speed_height(robot: str, step_length: float, step_period: float,
                 table: HeightTable) -> tuple[np.ndarray, str]:
    """Fourier terms [m] of one speed and where they came from (``"table"`` or ``"default"``)."""
    key = (round(float(step_length), 6), round(float(step_period), 6))
    if key in table:
        return np.array(table[key]), "table"
    return default_height(robot, step_length, step_period), "default"
