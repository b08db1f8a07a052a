"""The normalised search space of the vertical CoM parameters ``(C, b1, b2, a1, a2)``.

CMA-ES works in ``u`` in ``[0, 1]^5``, one linear map per coordinate:

    C  = C_rule - below + u_0 (below + above)          (default C_rule - 4 cm .. C_rule + 5 mm)
    p  = amplitude_max (2 u_k - 1),  k = 1..4          (default |b1|, |b2|, |a1|, |a2| <= 15 mm)

so the same step in ``u`` is a comparable fraction of every parameter's range and pycma's one
``sigma0`` suits all five. ``C_rule`` is the robot's fixed walking height for the walk
(:func:`zmpwalk.walking.fixed_height`: the highest constant height at which the whole planned
walk keeps both knees flexed by at least 0.3 rad); the start ``x0`` is that fixed-height walk
``(C_rule, 0, 0, 0, 0)``, i.e. ``u0 = (below / (below + above), 1/2, 1/2, 1/2, 1/2)``.

Why these bounds:

* **C above the rule by at most 5 mm.** At the rule the most stretched leg is 0.3 rad from
  straight, about 2.3 mm of hip-ankle extension on the NAO (0.2006 of 0.2029 m): a fixed height
  more than ~2.3 mm higher is out of reach somewhere in the walk. A moving CoM can still ride
  higher on average if it dips at those instants, so C may go 5 mm up; the unreachable-IK
  penalty marks the rest of that slab.
* **C below the rule down to the lowest fixed height in reach, at most 4 cm.** Lower crouches run
  into the ankle limits (and cost more knee torque); how much room there is depends on the walk:
  about 5 cm at 0.06 m steps, 3 cm at 0.10 m, a few mm at 0.14 m / 0.8 s on the V5.
  :func:`space_for` scans down from the rule in :data:`REACH_STEP` steps with the planner and the
  whole-body IK (about 20 ms a probe) and stops at the first fixed height out of reach.
* **Amplitudes at most 15 mm.** The steady series never asks for free fall anywhere in the box on
  the paper's grid: each harmonic pair is one sinusoid of amplitude ``sqrt(b^2 + a^2) <= sqrt(2) A``,
  so ``max |zdd| <= w^2 sqrt(2) A + 4 w^2 sqrt(2) A = 5 sqrt(2) w^2 A`` with ``w = pi / L``, which
  stays below ``g`` for ``A < g L^2 / (5 sqrt(2) pi^2)`` = 22.5 mm at the fastest period L = 0.4 s
  (the bound is reached when both peaks coincide). 15 mm keeps a 1.5x margin for the fade-in and
  fade-out of the oscillation at the ends of a walk. Four 15 mm terms can still swing the CoM by
  up to +-4.2 cm, more than a NAO's legs allow; the IK penalty bounds that from inside.

Pure NumPy (:func:`space_for` calls the pure-NumPy walking rule).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait.height import FOURIER_TERMS
from zmpwalk.robot import get_robot
from zmpwalk.validate import check_array_finite, check_range
from zmpwalk.walking import fixed_height, in_reach

PARAM_NAMES = FOURIER_TERMS  #: order of the parameter vector (the Fourier terms of the height)
C_BELOW = 0.04  #: largest reach of C below the fixed-height rule [m]
REACH_STEP = 0.002  #: step of the downward reach scan of :func:`space_for` [m]
C_ABOVE = 0.005  #: default reach of C above the fixed-height rule [m]
AMPLITUDE_MAX = 0.015  #: default bound of |b1|, |b2|, |a1|, |a2| [m]


@dataclass(frozen=True)
class ParamSpace:
    """Box of the height parameters and its map to the unit cube.

    Attributes:
        rule_height: ``C_rule``, the fixed-height walk's CoM height [m] (> 0).
        below: how far C may go under ``rule_height`` [m] (> 0, < rule_height).
        above: how far C may go over ``rule_height`` [m] (>= 0).
        amplitude_max: bound of each harmonic amplitude [m] (>= 0).
    """

    rule_height: float
    below: float = C_BELOW
    above: float = C_ABOVE
    amplitude_max: float = AMPLITUDE_MAX

    def __post_init__(self) -> None:
        check_range("rule_height", self.rule_height, 0.0, 1.0, "m", lo_open=True)
        check_range("below", self.below, 0.0, self.rule_height, "m", lo_open=True, hi_open=True)
        check_range("above", self.above, 0.0, 0.1, "m")
        check_range("amplitude_max", self.amplitude_max, 0.0, 0.1, "m")

    @property
    def lower(self) -> np.ndarray:
        """(5,) lower corner of the box in parameter units [m]."""
        a = self.amplitude_max
        return np.array([self.rule_height - self.below, -a, -a, -a, -a])

    @property
    def upper(self) -> np.ndarray:
        """(5,) upper corner of the box [m]."""
        a = self.amplitude_max
        return np.array([self.rule_height + self.above, a, a, a, a])

    @property
    def x0(self) -> np.ndarray:
        """(5,) the fixed-height start ``(C_rule, 0, 0, 0, 0)`` [m]."""
        return np.array([self.rule_height, 0.0, 0.0, 0.0, 0.0])

    @property
    def u0(self) -> np.ndarray:
        """(5,) the start in normalised coordinates."""
        return self.to_unit(self.x0)

    def to_params(self, u) -> np.ndarray:
        """Parameters ``(..., 5)`` [m] of normalised points ``u`` ``(..., 5)`` (no clipping)."""
        u = self._shape("u", u)
        return self.lower + u * (self.upper - self.lower)

    def to_unit(self, x) -> np.ndarray:
        """Normalised coordinates of parameters ``x`` ``(..., 5)`` [m]."""
        x = self._shape("x", x)
        span = self.upper - self.lower
        return (x - self.lower) / np.where(span > 0, span, 1.0)

    def contains(self, x, tol: float = 1e-12) -> bool:
        """Whether every row of ``x`` ``(..., 5)`` [m] lies in the box (``tol`` [m] slack)."""
        x = self._shape("x", x)
        return bool(np.all((x >= self.lower - tol) & (x <= self.upper + tol)))

    def unit_distance(self, u) -> np.ndarray:
        """Euclidean distance of ``u`` ``(..., 5)`` from ``u0`` over ``sqrt(5)``: 0 at the start, <= 1 in the cube."""
        u = self._shape("u", u)
        return np.linalg.norm(u - self.u0, axis=-1) / np.sqrt(5.0)

    def as_dict(self) -> dict:
        return {
            "rule_height_m": self.rule_height, "below_m": self.below, "above_m": self.above,
            "amplitude_max_m": self.amplitude_max,
            "lower": self.lower.tolist(), "upper": self.upper.tolist(),
        }

    @staticmethod
    def _shape(name: str, v) -> np.ndarray:
        a = check_array_finite(name, np.asarray(v, dtype=float))
        if a.shape[-1:] != (5,):
            raise InvalidParameter(f"{name} has shape {a.shape}; expected (..., 5) (C, b1, b2, a1, a2)")
        return a


def fixed_height_in_reach(robot: str, step_length: float, step_period: float, height: float,
                          duration: float = 10.0) -> bool:
    """Whether the walk at the fixed ``height`` [m] plans and solves the whole-body IK
    (:func:`zmpwalk.walking.in_reach`)."""
    return in_reach(get_robot(robot), step_length, step_period, (height, 0.0, 0.0, 0.0, 0.0),
                    duration)


def space_for(robot: str, step_length: float, step_period: float, duration: float = 10.0,
              start: float | None = None, **overrides) -> ParamSpace:
    """The box around ``robot``'s fixed-height rule for the walk (lengths [m], times [s]).

    ``start`` [m]: the box's ``rule_height`` (the learning start) instead of the reach rule, e.g.
    the baseline height that walks (:func:`zmpwalk.learn.baselines.walking_start`).

    ``below`` (unless overridden) is how far under the rule fixed heights stay in reach, scanned
    in :data:`REACH_STEP` steps up to :data:`C_BELOW` (at least one step).

    Raises:
        Infeasible: the walk has no fixed-height rule (no fixed height keeps it in reach).
    """
    rule = float(fixed_height(robot, float(step_length), float(step_period), float(duration))
                 if start is None else start)
    if "below" not in overrides:
        below = REACH_STEP
        for k in range(2, int(round(C_BELOW / REACH_STEP)) + 1):
            if not fixed_height_in_reach(robot, step_length, step_period, rule - k * REACH_STEP, duration):
                break
            below = k * REACH_STEP
        overrides["below"] = below
    return ParamSpace(rule_height=rule, **overrides)
