"""Piecewise-smooth trajectories: a table of time segments blending from one point to the next.

Each segment ``j`` runs over ``[t0_j, t1_j)`` and moves from ``p0_j`` to ``p1_j`` along the quintic
smoothstep ``f(s) = 10 s^3 - 15 s^4 + 6 s^5``, ``s = (t - t0) / (t1 - t0)``, whose first and second
derivatives vanish at both ends (so position, velocity and acceleration are continuous across
segments). A constant segment has ``p0 == p1``. Used for the ZMP reference, the support phase and
the horizontal motion of the feet.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def smoothstep5(s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Quintic smoothstep and its derivatives in ``s`` (``s`` clipped to [0, 1]).

    Returns:
        ``(f, df/ds, d2f/ds2)``, each shaped like ``s``.
    """
    s = np.clip(s, 0.0, 1.0)
    s2 = s * s
    f = s2 * s * (10.0 + s * (-15.0 + 6.0 * s))
    df = 30.0 * s2 * (1.0 - s) ** 2
    ddf = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s)
    return f, df, ddf


def cruise_profile(s: np.ndarray, ramp: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Blend 0 -> 1 with a constant-speed middle: lower peak speed than :func:`smoothstep5`.

    The speed ramps up over ``[0, ramp]`` along a quintic smoothstep, stays at its peak
    ``V = 1 / (1 - ramp)`` and ramps down over ``[1 - ramp, 1]`` (0 < ramp <= 1/2; the
    smoothstep's peak speed is 1.875). Position, speed and acceleration are continuous, and speed
    and acceleration vanish at ``s = 0`` and ``s = 1``. ``ramp = 1/2`` has no cruise (peak 2).

    Returns:
        ``(P, dP/ds, d2P/ds2)``, each shaped like ``s`` (``s`` clipped to [0, 1]).
    """
    s = np.clip(np.asarray(s, float), 0.0, 1.0)
    V = 1.0 / (1.0 - ramp)
    back = s > 0.5
    w = np.where(back, 1.0 - s, s)  # distance from the nearer end
    u = np.clip(w / ramp, 0.0, 1.0)
    f, df, _ = smoothstep5(u)
    in_ramp = w < ramp
    integral = u**4 * (2.5 + u * (-3.0 + u))  # int_0^u smoothstep5
    p = np.where(in_ramp, V * ramp * integral, V * (w - 0.5 * ramp))
    v = np.where(in_ramp, V * f, V)
    a = np.where(in_ramp, V * df / ramp, 0.0)
    return np.where(back, 1.0 - p, p), v, np.where(back, -a, a)


def bump6(s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Lift profile ``b(s) = 64 s^3 (1 - s)^3``: 0 at both ends, 1 at ``s = 1/2``.

    Its first and second derivatives vanish at ``s = 0`` and ``s = 1`` (``s`` clipped to [0, 1]).

    Returns:
        ``(b, db/ds, d2b/ds2)``, each shaped like ``s``.
    """
    s = np.clip(s, 0.0, 1.0)
    u = 1.0 - s
    b = 64.0 * (s * u) ** 3
    db = 192.0 * (s * u) ** 2 * (u - s)
    ddb = 384.0 * s * u * ((u - s) ** 2 - s * u)
    return b, db, ddb


@dataclass(frozen=True)
class Segments:
    """A time-ordered table of blend segments.

    Attributes:
        t0: segment start times, increasing, ``(m,)`` [s]; ``t0[0]`` is the table's start.
        t1: segment end times ``(m,)`` [s]; ``inf`` for the last, open-ended segment.
        p0: start points ``(m, d)``.
        p1: end points ``(m, d)``.
        code: an integer label per segment ``(m,)`` (phase code, swing flag...).
    """

    t0: np.ndarray
    t1: np.ndarray
    p0: np.ndarray
    p1: np.ndarray
    code: np.ndarray

    @classmethod
    def from_rows(cls, rows: list[tuple[float, float, tuple, tuple, int]]) -> Segments:
        """Build from ``(t0, t1, p0, p1, code)`` rows."""
        t0, t1, p0, p1, code = zip(*rows, strict=True)
        return cls(
            np.asarray(t0, float),
            np.asarray(t1, float),
            np.asarray(p0, float),
            np.asarray(p1, float),
            np.asarray(code, int),
        )

    def locate(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Segment index and blend parameter ``s`` in [0, 1] for each time (before start: first)."""
        t = np.asarray(t, float)
        j = np.clip(np.searchsorted(self.t0, t, side="right") - 1, 0, len(self.t0) - 1)
        dur = self.t1[j] - self.t0[j]
        with np.errstate(invalid="ignore", divide="ignore"):
            s = np.where(np.isfinite(dur), (t - self.t0[j]) / dur, 0.0)
        return j, np.clip(s, 0.0, 1.0)

    def evaluate(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Position, velocity and acceleration at times ``t`` (any shape ``S``), each ``S + (d,)``."""
        j, s = self.locate(t)
        f, df, ddf = smoothstep5(s)
        delta = self.p1[j] - self.p0[j]
        dur = self.t1[j] - self.t0[j]
        with np.errstate(invalid="ignore", divide="ignore"):
            inv = np.where(np.isfinite(dur), 1.0 / dur, 0.0)[..., None]
        pos = self.p0[j] + delta * f[..., None]
        vel = delta * (df[..., None] * inv)
        acc = delta * (ddf[..., None] * inv * inv)
        return pos, vel, acc
