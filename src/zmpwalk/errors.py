"""The package exception tree.

Every error raised on purpose by zmpwalk derives from :class:`ZmpWalkError`. Messages name the
bad value and what was expected, e.g. ``step_period = -0.4 s is out of range; expected 0.2 <= step_period <= 2.0``.
The CLI turns any :class:`ZmpWalkError` into a one-line message and exit code 2.
"""

from __future__ import annotations


class ZmpWalkError(Exception):
    """Base class of all zmpwalk errors."""


class InvalidParameter(ZmpWalkError, ValueError):
    """A parameter is non-finite, out of range, of the wrong shape or an unknown choice."""


class Infeasible(ZmpWalkError, ValueError):
    """A physically infeasible request, e.g. a CoM height ``z <= 0`` or ``g + zdd <= 0``."""


class Unreachable(ZmpWalkError, ValueError):
    """An inverse-kinematics target out of the leg's reach.

    Attributes:
        distance: by how much the target is out of reach [m] (> 0).
    """

    def __init__(self, message: str, distance: float) -> None:
        super().__init__(message)
        self.distance = float(distance)


class SimulationError(ZmpWalkError, RuntimeError):
    """The physics simulation failed (divergence, warnings turned errors, non-finite state)."""


class OutputPathError(InvalidParameter):
    """An output path that cannot be written: a folder, a special file, read-only, no such parent.

    Raised before any work starts (:mod:`zmpwalk.outpaths`) and by the atomic writer.
    """


class CheckpointError(InvalidParameter):
    """A checkpoint file that is unreadable, foreign, corrupt or written for another run."""


class RenderError(ZmpWalkError, RuntimeError):
    """The rendering back-end is unusable (an unknown ``MUJOCO_GL`` value, no GL context)."""
