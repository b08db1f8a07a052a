"""The paper's learning scenarios (Sect. 4): 4 step lengths x 3 step periods = 12 walks."""

from __future__ import annotations

from dataclasses import dataclass

from zmpwalk.robot import ROBOT_NAMES
from zmpwalk.validate import check_choice, check_range

STEP_LENGTHS = (0.06, 0.10, 0.14, 0.18)  #: [m]
STEP_PERIODS = (0.4, 0.6, 0.8)  #: [s]
PAPER_FIGURES = ((0.10, 0.4), (0.10, 0.8), (0.14, 0.4))  #: (L, T) of paper Figs. 4/5, 6/7, 8/9
PAPER_MEAN_REDUCTION = 0.25  #: mean sum_tau2 reduction vs fixed height at the offset C (Sect. 5)
QUICK = ((0.10, 0.4), (0.14, 0.6))  #: the two scenarios of ``reproduce --quick``


@dataclass(frozen=True)
class Scenario:
    """One learning problem.

    Attributes:
        robot: a registry name ("nao-v5" or "nao-rcss3d").
        step_length: forward distance between successive footholds [m] (0 < L <= 0.3).
        step_period: duration of one step [s] (0.2 <= T <= 2).
        duration: length of each trial [s] (the paper: 10).
        feedback: walk every trial with the balance feedback (:mod:`zmpwalk.balance`) instead of
            open loop (:attr:`zmpwalk.learn.cmaes.CmaConfig.feedback` says which scenarios do).
    """

    robot: str
    step_length: float
    step_period: float
    duration: float = 10.0
    feedback: bool = False

    def __post_init__(self) -> None:
        check_choice("robot", self.robot, ROBOT_NAMES)
        object.__setattr__(self, "step_length",
                           check_range("step_length", self.step_length, 0.0, 0.3, "m", lo_open=True))
        object.__setattr__(self, "step_period",
                           check_range("step_period", self.step_period, 0.2, 2.0, "s"))
        object.__setattr__(self, "duration",
                           check_range("duration", self.duration, 1.0, 60.0, "s"))
        object.__setattr__(self, "feedback", bool(self.feedback))

    @property
    def key(self) -> str:
        """File-name stem, e.g. ``nao-v5_L0.10_T0.4`` (``T0.65`` off the grid: never rounded)."""
        L, T = self.step_length, self.step_period
        L = f"{L:.2f}" if round(L, 2) == L else f"{L:g}"
        T = f"{T:.1f}" if round(T, 1) == T else f"{T:g}"
        return f"{self.robot}_L{L}_T{T}"

    def trial(self, height) -> tuple:
        """The evaluator trial for ``height`` ``(C, b1, b2, a1, a2)`` [m] (or None); with the
        feedback its 6th element is the model error slot (None: nominal) and its 7th True."""
        h = None if height is None else tuple(float(v) for v in height)
        trial = (self.robot, self.step_length, self.step_period, h, self.duration)
        return trial + (None, True) if self.feedback else trial


def paper_grid(robot: str, duration: float = 10.0) -> list[Scenario]:
    """The 12 scenarios in the paper's order (step length outer, period inner)."""
    return [Scenario(robot, L, T, duration) for L in STEP_LENGTHS for T in STEP_PERIODS]


def quick_grid(robot: str, duration: float = 10.0) -> list[Scenario]:
    """The two scenarios of the quick demo."""
    return [Scenario(robot, L, T, duration) for L, T in QUICK]
