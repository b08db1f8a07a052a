"""Programmable CPG: a network of adaptive Hopf oscillators (Righetti & Ijspeert 2006) that
learns a periodic teaching signal (the 5-term Fourier CoM height) and changes it smoothly online.

Quick use::

    from zmpwalk.cpg import FourierSignal, learn, CpgModulator
    a = FourierSignal(0.25, 0.004, -0.003, 0.006, 0.002, period=0.8)
    res = learn(a)                       # res.state is the programmed CPG
    cpg = CpgModulator(res.state, a)
    cpg.command(FourierSignal(0.26, -0.003, 0.005, 0.002, -0.006, period=0.4), t_switch=4.0)
    z, zd, zdd = cpg.predict(cpg.t, cpg.t + np.arange(0, 3, 0.005))   # the planner's window
    cpg.advance_to(cpg.t + 0.4)                                     # execute one step
"""

from zmpwalk.cpg.learning import LearnResult, learn
from zmpwalk.cpg.modulation import CpgHeightSource, CpgModulator, command_change
from zmpwalk.cpg.network import (
    CpgDiverged,
    CpgState,
    Programme,
    Trajectory,
    initial_state,
    initial_state_for,
    integrate,
    phase,
)
from zmpwalk.cpg.params import HopfParams
from zmpwalk.cpg.programming import StoredPattern
from zmpwalk.cpg.teaching import FourierSignal, TeachingSchedule, sample

__all__ = [
    "CpgDiverged",
    "CpgHeightSource",
    "CpgModulator",
    "CpgState",
    "FourierSignal",
    "HopfParams",
    "LearnResult",
    "Programme",
    "StoredPattern",
    "TeachingSchedule",
    "Trajectory",
    "command_change",
    "initial_state",
    "initial_state_for",
    "integrate",
    "learn",
    "phase",
    "sample",
]
