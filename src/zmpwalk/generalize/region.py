"""The region of speeds a generalisation model supports: the convex hull of the learned speeds.

A model fitted to the walkable grid speeds interpolates inside their convex hull and extrapolates
outside it; outside is where the measured gaits run out (the 0.18 m steps are out of reach, the
fastest ones exceed the knee's speed limit and fall), so the model refuses it. The hull is taken
in grid units (:func:`zmpwalk.generalize.models.grid_units`), with a tolerance of
:data:`HULL_TOLERANCE` so the learned speeds themselves are inside. Fewer than three speeds, or
speeds on one line, support only those speeds.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait.hull import convex_hull_indices, polygon_margin
from zmpwalk.generalize.models import grid_units

#: Distance outside the hull still counted inside [grid units] (1e-6 of 4 cm / 0.2 s).
HULL_TOLERANCE = 1e-6


class OutsideSupport(InvalidParameter):
    """A speed outside the region a model supports (the message names the speed and region).

    Attributes:
        speed: ``(step length [m], step period [s])`` asked for.
    """

    def __init__(self, message: str, speed: tuple[float, float]) -> None:
        super().__init__(message)
        self.speed = speed


def _fmt_speed(L: float, T: float) -> str:
    return f"({L:.3g} m, {T:.3g} s)"


@dataclass(frozen=True)
class SupportRegion:
    """Convex hull of learned speeds.

    Attributes:
        speeds: (N, 2) learned speeds [m, s].
        vertices: (V, 2) hull corners [m, s], counter-clockwise.
        robot: the robot the speeds were learned on (for messages).
    """

    speeds: np.ndarray
    vertices: np.ndarray
    robot: str = ""

    @classmethod
    def from_speeds(cls, speeds, robot: str = "") -> SupportRegion:
        """The hull of ``speeds (N, 2)`` [m, s] (raises InvalidParameter when there are none)."""
        S = np.atleast_2d(np.asarray(speeds, float))
        if S.size == 0:
            raise InvalidParameter(f"no learned speeds{' for ' + robot if robot else ''}; "
                                   "expected at least one")
        U = grid_units(S)
        idx = convex_hull_indices(U, 1e-12) if len(np.unique(U, axis=0)) >= 3 else np.arange(len(S))
        return cls(S, S[idx], robot)

    def describe(self) -> str:
        """The region in words: the hull corners, step length and period ranges."""
        corners = ", ".join(_fmt_speed(*v) for v in self.vertices)
        L, T = self.speeds[:, 0], self.speeds[:, 1]
        return (f"the convex hull of the learned speeds {corners} (step length {L.min():.3g}.."
                f"{L.max():.3g} m, period {T.min():.3g}..{T.max():.3g} s)")

    def distance(self, step_length: float, step_period: float) -> float:
        """Signed distance outside the hull [grid units] (<= 0 inside; for a degenerate hull,
        the distance to the nearest learned speed)."""
        u = grid_units([[step_length, step_period]])[0]
        V = grid_units(self.vertices)
        if len(V) < 3:
            return float(np.min(np.linalg.norm(V - u, axis=1)))
        return -polygon_margin(V, u)

    def contains(self, step_length: float, step_period: float) -> bool:
        """Whether the speed is inside the hull (within :data:`HULL_TOLERANCE`)."""
        return self.distance(step_length, step_period) <= HULL_TOLERANCE

    def check(self, step_length: float, step_period: float) -> None:
        """Raise :class:`OutsideSupport` naming the speed and the region when it is outside."""
        if not self.contains(step_length, step_period):
            who = f"the {self.robot} " if self.robot else "the "
            raise OutsideSupport(
                f"speed {_fmt_speed(step_length, step_period)} is outside the region {who}"
                f"learned heights support; expected a speed inside {self.describe()}",
                (float(step_length), float(step_period)))
