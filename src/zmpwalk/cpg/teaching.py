"""Teaching signals for the CPG: the 5-term Fourier height, schedules of them, and sampling.

A teaching signal is anything answering ``pos(t)`` (and ideally ``vel(t)``) for arrays of times,
like ``zmpwalk.gait.FourierHeight``, or a plain callable ``f(t)``: it duck-types, so the
planner's height objects can be taught directly.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from typing import Any

import numpy as np

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait.height import FourierHeight
from zmpwalk.validate import check_array_finite, check_finite, check_range

FD_STEP = 1e-5
"""Central-difference step [s] for ``dP/dt`` of a teaching signal that has no ``vel``."""


@dataclasses.dataclass(frozen=True)
class FourierSignal(FourierHeight):
    """The planner's Fourier height (DESIGN 3.3) as a teaching signal, with its harmonics.

    ``z(t) = C + b1 cos(w t') + a1 sin(w t') + b2 cos(2 w t') + a2 sin(2 w t')``, ``w = pi / L``,
    ``t' = t - t0``; order ``(C, b1, b2, a1, a2)``; ``pos``/``vel``/``acc`` are
    :class:`zmpwalk.gait.FourierHeight`'s, so a signal and a planner height never disagree.
    """

    @property
    def harmonics(self) -> np.ndarray:
        """Angular frequencies of the two terms, ``(pi/L, 2 pi/L)`` [rad/s]."""
        w = math.pi / self.period
        return np.array([w, 2.0 * w])

    @property
    def amplitude(self) -> float:
        """Half the peak-to-peak excursion about C [m] (from 2001 samples of one stride)."""
        t = self.t0 + np.linspace(0.0, 2.0 * self.period, 2001)
        z = self.pos(t)
        return 0.5 * float(z.max() - z.min())


@dataclasses.dataclass(frozen=True)
class TeachingSchedule:
    """Piecewise teaching signal: ``signals[k]`` applies from ``times[k]`` on (``times[0]`` is
    ignored: the first signal also covers all earlier times).

    With ``blend_duration = 0`` switching is abrupt, so ``pos`` of such a schedule is itself the
    "abrupt" height of the speed-change experiment. With ``blend_duration = b > 0`` the signal
    cross-fades over ``[t_k, t_k + b]`` as ``(1 - s) P_{k-1} + s P_k`` with the quintic
    ``s = 10 u^3 - 15 u^4 + 6 u^5``, ``u = (t - t_k) / b``: the teaching signal is then C2.

    Attributes:
        times: switch times [s], strictly increasing, same length as ``signals``.
        signals: teaching signals (objects with ``pos``/``vel`` or callables).
        blend_duration: cross-fade length [s] (0: abrupt).
    """

    times: tuple[float, ...]
    signals: tuple[Any, ...]
    blend_duration: float = 0.0

    def __post_init__(self) -> None:
        if len(self.times) != len(self.signals) or not self.signals:
            raise InvalidParameter(
                f"times has {len(self.times)} entries and signals {len(self.signals)}; "
                "expected the same number, at least 1")
        t = check_array_finite("times", np.asarray(self.times, dtype=float))
        if np.any(np.diff(t) <= 0):
            raise InvalidParameter(f"times = {list(self.times)} s is not strictly increasing")
        check_range("blend_duration", self.blend_duration, 0.0, None, "s")

    def then(self, t_switch: float, signal: Any) -> TeachingSchedule:
        """A new schedule that switches to ``signal`` at ``t_switch`` [s], dropping later ones."""
        t_switch = check_finite("t_switch", t_switch, "s")
        keep = [k for k, tk in enumerate(self.times) if tk < t_switch]
        times = tuple(self.times[k] for k in keep) + (t_switch,)
        signals = tuple(self.signals[k] for k in keep) + (signal,)
        return TeachingSchedule(times, signals, self.blend_duration)

    @property
    def breakpoints(self) -> tuple[float, ...]:
        """Times where the signal is not smooth: switches and ends of blends [s]."""
        b = self.blend_duration
        return tuple(sorted(set(self.times[1:]) | ({t + b for t in self.times[1:]} if b else set())))

    def signal_at(self, t: float) -> Any:
        """The signal switched to last at or before ``t`` [s]."""
        k = int(np.searchsorted(np.asarray(self.times[1:]), t, side="right"))
        return self.signals[k]

    def _eval(self, t: Any) -> tuple[np.ndarray, np.ndarray]:
        t = np.asarray(t, dtype=float)
        idx = np.searchsorted(np.asarray(self.times[1:]), t, side="right")
        p, pd = np.empty(t.shape), np.empty(t.shape)
        for k, sig in enumerate(self.signals):
            m = idx == k
            if not np.any(m):
                continue
            p[m], pd[m] = sample(sig, t[m])
            b = self.blend_duration
            if k == 0 or b == 0.0:
                continue
            u = (t[m] - self.times[k]) / b
            fade = u < 1.0
            if np.any(fade):
                uf = u[fade]
                s, sd = uf**3 * (10 - 15 * uf + 6 * uf**2), 30 * uf**2 * (1 - uf) ** 2 / b
                q, qd = sample(self.signals[k - 1], t[m][fade])
                pm, pdm = p[m], pd[m]
                pdm[fade] = (1 - s) * qd + s * pdm[fade] + sd * (pm[fade] - q)
                pm[fade] = (1 - s) * q + s * pm[fade]
                p[m], pd[m] = pm, pdm
        return p, pd

    def pos(self, t: Any) -> np.ndarray:
        """Teaching value at ``t`` [u]."""
        return self._eval(t)[0]

    def vel(self, t: Any) -> np.ndarray:
        """Teaching rate at ``t`` [u/s] (an abrupt switch's jump is not included)."""
        return self._eval(t)[1]


def sample(signal: Any, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return ``(P(t), dP/dt(t))`` for a teaching signal at an array of times [s].

    Uses ``signal.pos``/``signal.vel`` when present; a plain callable gets its derivative by a
    central difference of step :data:`FD_STEP`. Callables that only take scalars are vectorised.
    Raises :class:`InvalidParameter` if the signal returns a non-finite value.
    """
    t = np.asarray(t, dtype=float)
    pos = getattr(signal, "pos", None)
    if pos is None:
        if not callable(signal):
            raise InvalidParameter(
                f"teaching signal {signal!r} is neither callable nor has pos(t); expected one")
        pos = signal
    p = _call(pos, t)
    vel = getattr(signal, "vel", None)
    pd = _call(vel, t) if vel is not None else (_call(pos, t + FD_STEP) - _call(pos, t - FD_STEP)) / (2 * FD_STEP)
    check_array_finite("teaching signal P(t)", p)
    check_array_finite("teaching signal dP/dt(t)", pd)
    return p, pd


def _call(f: Callable[[Any], Any], t: np.ndarray) -> np.ndarray:
    try:
        out = np.asarray(f(t), dtype=float)
        if out.shape == t.shape:
            return out
    except (TypeError, ValueError):
        pass
    return np.array([float(f(float(tk))) for tk in t.ravel()]).reshape(t.shape)
