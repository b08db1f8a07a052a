"""Balance feedback of a walking robot from its own sensors (pure NumPy, no simulator).

:mod:`zmpwalk.balance.reference` precomputes, per control sample of a plan, the linearised
forward kinematics and IK the controller needs; :mod:`zmpwalk.balance.controller` holds the laws
(DCM feedback realised by a CoM shift in the IK, ankle admittance from the measured CoP, gyro
damping) and steps a whole batch of walks in one vectorised call.
"""

from zmpwalk.balance.controller import (
                                        BalanceController,
                                        BalanceGains,
                                        Geometry,
                                        Sensors,
                                        batch_rows,
                                        foot_geometry,
)
from zmpwalk.balance.reference import BalanceReference, balance_reference

__all__ = ["BalanceController", "BalanceGains", "BalanceReference", "Geometry", "Sensors",
           "balance_reference", "batch_rows", "foot_geometry"]
