"""A Fourier height faded in at the start of a walk and out at its end.

The learned height oscillates for as long as the robot walks; standing before the first step and
after the last, the CoM should be still. :class:`FadedHeight` multiplies the oscillating part of a
:class:`~zmpwalk.gait.height.FourierHeight` by a quintic-smoothstep envelope ``e(t)``:

    z(t) = C + e(t) (f(t) - C)
    zd   = e' (f - C) + e f'
    zdd  = e'' (f - C) + 2 e' f' + e f''

``e`` rises from 0 to 1 over ``[on_start, on_end]`` and falls back over ``[off_start, off_end]``;
its first and second derivatives vanish at each end, so z, zd and zdd are continuous and the robot
starts from rest at height C.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait.height import FourierHeight, HeightPrediction
from zmpwalk.gait.segments import smoothstep5


@dataclass(frozen=True)
class FadedHeight:
    """A :class:`FourierHeight` whose oscillation fades in and out (a :class:`HeightSource`).

    Attributes:
        base: the steady walking height.
        on_start, on_end: the envelope rises over this interval [s].
        off_start, off_end: it falls over this interval [s] (``inf`` for never).
    """

    base: FourierHeight
    on_start: float
    on_end: float
    off_start: float = float("inf")
    off_end: float = float("inf")

    def __post_init__(self) -> None:
        times = (self.on_start, self.on_end, self.off_start, self.off_end)
        if not all(a <= b for a, b in zip(times, times[1:], strict=False)) or self.on_end <= self.on_start:
            raise InvalidParameter(
                f"fade times {times} s are not increasing; expected on_start < on_end <= "
                "off_start <= off_end"
            )

    def envelope(self, t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(e, e', e'')`` at times t [-], [1/s], [1/s^2]."""
        t = np.asarray(t, float)
        w_on = self.on_end - self.on_start
        e, de, dde = smoothstep5((t - self.on_start) / w_on)
        de, dde = de / w_on, dde / w_on**2
        if np.isfinite(self.off_start):
            w_off = max(self.off_end - self.off_start, 1e-9)
            f, df, ddf = smoothstep5((t - self.off_start) / w_off)
            g, dg, ddg = 1.0 - f, -df / w_off, -ddf / w_off**2
            e, de, dde = e * g, de * g + e * dg, dde * g + 2 * de * dg + e * ddg
        return e, de, dde

    def predict(self, t_now: float, t: np.ndarray) -> HeightPrediction:
        """:class:`HeightSource` protocol (does not depend on ``t_now``)."""
        e, de, dde = self.envelope(t)
        f, fd, fdd = self.base.predict(t_now, t)
        osc = f - self.base.C
        return self.base.C + e * osc, de * osc + e * fd, dde * osc + 2 * de * fd + e * fdd

    def pos(self, t) -> np.ndarray:
        return self.predict(0.0, np.asarray(t, float))[0]

    def vel(self, t) -> np.ndarray:
        return self.predict(0.0, np.asarray(t, float))[1]

    def acc(self, t) -> np.ndarray:
        return self.predict(0.0, np.asarray(t, float))[2]
