"""zmpwalk: energy-efficient ZMP walking with a varying CoM height for the NAO humanoid.

The pure NumPy/SciPy core (``gait``, ``robot`` kinematics, ``cpg``, ``learn``, ``generalize``) never
imports MuJoCo; only ``zmpwalk.sim`` (and rendering) does.
"""

from zmpwalk.errors import (
    Infeasible,
    InvalidParameter,
    SimulationError,
    Unreachable,
    ZmpWalkError,
)

__version__ = "0.1.0"

__all__ = [
    "Infeasible",
    "InvalidParameter",
    "SimulationError",
    "Unreachable",
    "ZmpWalkError",
    "__version__",
]
