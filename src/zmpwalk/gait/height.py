"""Vertical CoM: the pluggable height source and the 5-term Fourier generator (DESIGN 3.3).

The planner asks a :class:`HeightSource` for the CoM height over the samples of each receding
window *given what is known at the re-solve time* ``t_now``; the height executed over the current
step is what the source predicted at that step's start. A plain :class:`FourierHeight` ignores
``t_now``; a CPG source integrates its oscillators forward from their state at ``t_now``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from zmpwalk.errors import Infeasible, InvalidParameter
from zmpwalk.limits import HEIGHT_AMPLITUDE_MAX, HEIGHT_C_MAX
from zmpwalk.validate import check_finite, check_range

HeightPrediction = tuple[np.ndarray, np.ndarray, np.ndarray]
#: Names of the Fourier terms, in the order of :meth:`FourierHeight.as_vector` [m].
FOURIER_TERMS = ("C", "b1", "b2", "a1", "a2")


def check_height_terms(vec) -> tuple[float, ...]:
    """``(C, b1, b2, a1, a2)`` [m] as floats if each is finite and within its physical range:
    ``C <= HEIGHT_C_MAX`` (1 m; ``C <= 0`` is :class:`Infeasible` where the series is built) and
    ``|b1|, |b2|, |a1|, |a2| <= HEIGHT_AMPLITUDE_MAX`` (0.5 m), see :mod:`zmpwalk.limits`.

    Raises:
        InvalidParameter: a term is not finite or out of range.
    """
    terms = tuple(vec)
    if len(terms) != 5:
        raise InvalidParameter(f"height vector has {len(terms)} values; expected 5 (C, b1, b2, a1, a2)")
    C = check_finite("C", terms[0], "m")
    out = [C if C <= 0.0 else check_range("C", C, 0.0, HEIGHT_C_MAX, "m", lo_open=True)]
    for name, v in zip(("b1", "b2", "a1", "a2"), terms[1:], strict=True):
        out.append(check_range(name, v, -HEIGHT_AMPLITUDE_MAX, HEIGHT_AMPLITUDE_MAX, "m"))
    return tuple(out)


@runtime_checkable
class HeightSource(Protocol):
    """Protocol of a vertical-CoM source.

    ``predict(t_now, t)`` returns ``(z, zd, zdd)``: CoM height above the ground [m], its rate [m/s]
    and acceleration [m/s^2], each shaped like ``t`` (the pendulum solve uses ``z`` and ``zdd``;
    ``zd`` feeds the reported vertical CoM velocity). The sources: :class:`FourierHeight`,
    :class:`~zmpwalk.gait.envelope.FadedHeight`, :class:`zmpwalk.cpg.CpgHeightSource` and the
    speed-change sources of :mod:`zmpwalk.transition.sources`. ``t`` is increasing, starts at
    ``t_now`` and may run past the end of the walk. The planner calls it once per re-solve with ``t_now``
    increasing; it never asks for ``t < t_now`` (the past part of a window uses the heights already
    executed). It must be deterministic for given calls.
    """

    def predict(self, t_now: float, t: np.ndarray) -> HeightPrediction:  # pragma: no cover
        ...


@dataclass(frozen=True)
class FourierHeight:
    """``z(t) = C + b1 cos(w t') + a1 sin(w t') + b2 cos(2 w t') + a2 sin(2 w t')``.

    ``w = pi / L`` [rad/s] with ``L = period`` (one step), ``t' = t - t0``: the fundamental has the
    period of a stride and the second harmonic that of a step. Zero amplitudes give a fixed height.

    Attributes:
        C: mean height of the CoM above the ground [m] (> 0).
        b1, b2: cosine amplitudes of the stride and step harmonics [m].
        a1, a2: sine amplitudes of the stride and step harmonics [m].
        period: L, the step period [s] (> 0).
        t0: time origin of the series [s]; e.g. ``GaitParams.first_step_time`` phase-locks it to
            the first step.
    """

    C: float
    b1: float
    b2: float
    a1: float
    a2: float
    period: float
    t0: float = 0.0

    def __post_init__(self) -> None:
        for name, unit in (("C", "m"), ("b1", "m"), ("b2", "m"), ("a1", "m"), ("a2", "m"),
                           ("t0", "s")):
            object.__setattr__(self, name, check_finite(name, getattr(self, name), unit))
        object.__setattr__(
            self, "period", check_range("period", self.period, 0.0, None, "s", lo_open=True)
        )
        if self.C <= 0.0:
            raise Infeasible(f"C = {self.C:g} m is infeasible; expected a CoM height C > 0")
        check_height_terms((self.C, self.b1, self.b2, self.a1, self.a2))

    @classmethod
    def from_vector(cls, vec, period: float, t0: float = 0.0) -> FourierHeight:
        """From ``(C, b1, b2, a1, a2)`` [m]."""
        v = np.asarray(vec, float).ravel()
        if v.shape != (5,):
            raise InvalidParameter(f"height vector has {v.size} values; expected 5 (C, b1, b2, a1, a2)")
        return cls(*(float(x) for x in v), period=period, t0=t0)

    @classmethod
    def fixed(cls, height: float, period: float = 1.0) -> FourierHeight:
        """A constant height [m]."""
        return cls(height, 0.0, 0.0, 0.0, 0.0, period)

    def as_vector(self) -> np.ndarray:
        """``(C, b1, b2, a1, a2)`` [m]."""
        return np.array([self.C, self.b1, self.b2, self.a1, self.a2])

    def _trig(self, t):
        w = np.pi / self.period
        ph = w * (np.asarray(t, float) - self.t0)
        return w, np.cos(ph), np.sin(ph), np.cos(2 * ph), np.sin(2 * ph)

    def pos(self, t) -> np.ndarray:
        """Height z(t) [m]."""
        _, c1, s1, c2, s2 = self._trig(t)
        return self.C + self.b1 * c1 + self.a1 * s1 + self.b2 * c2 + self.a2 * s2

    def vel(self, t) -> np.ndarray:
        """Vertical velocity dz/dt [m/s] (analytic)."""
        w, c1, s1, c2, s2 = self._trig(t)
        return w * (self.a1 * c1 - self.b1 * s1) + 2 * w * (self.a2 * c2 - self.b2 * s2)

    def acc(self, t) -> np.ndarray:
        """Vertical acceleration d2z/dt2 [m/s^2] (analytic)."""
        w, c1, s1, c2, s2 = self._trig(t)
        return -(w * w) * (self.b1 * c1 + self.a1 * s1) - 4 * w * w * (self.b2 * c2 + self.a2 * s2)

    def predict(self, t_now: float, t: np.ndarray) -> HeightPrediction:
        """:class:`HeightSource` protocol: the series does not depend on ``t_now``."""
        w, c1, s1, c2, s2 = self._trig(t)
        z = self.C + self.b1 * c1 + self.a1 * s1 + self.b2 * c2 + self.a2 * s2
        zd = w * (self.a1 * c1 - self.b1 * s1) + 2 * w * (self.a2 * c2 - self.b2 * s2)
        zdd = -(w * w) * (self.b1 * c1 + self.a1 * s1) - 4 * w * w * (self.b2 * c2 + self.a2 * s2)
        return z, zd, zdd


def check_height(z: np.ndarray, zdd: np.ndarray, t: np.ndarray, g: float) -> None:
    """Raise :class:`Infeasible` at the first sample with ``z <= 0`` or ``g + zdd <= 0``.

    Args:
        z, zdd: height [m] and vertical acceleration [m/s^2] at the times ``t`` [s].
        g: gravity [m/s^2].
    """
    z = np.asarray(z, float)
    zdd = np.asarray(zdd, float)
    bad_z = ~(z > 0.0)  # also catches NaN
    if bad_z.any():
        i = int(np.argmax(bad_z))
        raise Infeasible(
            f"CoM height z = {z[i]:g} m at t = {t[i]:g} s is infeasible; expected z > 0"
        )
    bad_a = ~(g + zdd > 0.0)
    if bad_a.any():
        i = int(np.argmax(bad_a))
        raise Infeasible(
            f"g + zdd = {g + zdd[i]:g} m/s^2 at t = {t[i]:g} s is infeasible (the CoM would fall "
            f"faster than gravity); expected g + zdd > 0"
        )
