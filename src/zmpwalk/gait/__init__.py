"""Walking pattern generator: footsteps, ZMP reference, Fourier height, pendulum solve, swing feet.

Pure NumPy/SciPy (never imports MuJoCo). Entry point: :func:`plan_walk`.

Example::

    from zmpwalk.gait import FourierHeight, GaitParams, plan_walk
    gait = GaitParams(step_length=0.10, step_period=0.4)
    plan = plan_walk(gait, FourierHeight.fixed(0.26), duration=10.0)
    s = plan.samples()   # s.t, s.com_pos, s.zmp, s.left_pos, ... at 5 ms
"""

from zmpwalk.gait.footsteps import Footstep, Support, Timeline, build_timeline
from zmpwalk.gait.height import FourierHeight, HeightSource, check_height
from zmpwalk.gait.params import GaitParams, StepCommand, StepSequence
from zmpwalk.gait.pendulum import PendulumSolution, solve_com
from zmpwalk.gait.planner import plan_walk
from zmpwalk.gait.walkplan import ResolveLog, WalkPlan, WalkSamples
from zmpwalk.gait.zmp import polygon_margin, support_polygon

#: Default fixed CoM height above the ground [m] when no height is given (NAO; the robot package
#: will later supply a per-robot rule).
DEFAULT_COM_HEIGHT = 0.26

__all__ = [
    "DEFAULT_COM_HEIGHT",
    "Footstep",
    "FourierHeight",
    "GaitParams",
    "HeightSource",
    "PendulumSolution",
    "ResolveLog",
    "StepCommand",
    "StepSequence",
    "Support",
    "Timeline",
    "WalkPlan",
    "WalkSamples",
    "build_timeline",
    "check_height",
    "plan_walk",
    "polygon_margin",
    "solve_com",
    "support_polygon",
]
