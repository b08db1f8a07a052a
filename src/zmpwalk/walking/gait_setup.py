"""Gait parameters that fit a robot: foot spacing from the hip width, the sole outline, ZMP point."""

from __future__ import annotations

from dataclasses import replace

from zmpwalk.gait import GaitParams
from zmpwalk.robot import Robot

#: Swing apex [m] and double-support fraction: the joint speed limits (knee 6.1-6.4 rad/s) bind
#: in the swing; at 0.06 m / 0.4 s the knee target peaks at 1.30x (rcss3d) / 1.41x (V5) the
#: limit with 20 mm and 20 %, and at 0.95x / 1.04x with 15 mm and 10 %.
SWING_HEIGHT = 0.015
DOUBLE_SUPPORT_RATIO = 0.1
#: ZMP reference ahead of the ankle in single support [m].
ZMP_OFFSET_X = 0.015
#: ZMP reference offset towards the other foot in single support [m] (narrows the lateral sway).
ZMP_INWARD_Y = 0.01


def robot_gait(robot: Robot, step_length: float, step_period: float, **overrides) -> GaitParams:
    """A :class:`GaitParams` for ``robot`` walking ``step_length`` [m] per ``step_period`` [s].

    * ``foot_spacing`` = the lateral distance of the two hip points (NAO V5: 0.100 m,
      rcss3d: 0.110 m), so the legs stay vertical in the frontal plane when standing;
    * sole outline from the robot constants (front/back/inner/outer edges of the sole around the
      foot-frame origin); the planner's polygon is symmetric sideways, so its width is twice the
      smaller of the inner and outer edge (conservative);
    * ``zmp_offset_x`` = :data:`ZMP_OFFSET_X` (15 mm ahead of the ankle, half way to the sole
      centre): the sole centre has the largest stability margin, but every millimetre the ZMP
      sits ahead of the ankle adds to the trailing leg's reach at lift-off (hip extension limit:
      27.7 deg on the V5, 25 deg on rcss3d), which bounds the feasible step length;
    * ``swing_height`` = :data:`SWING_HEIGHT`, ``double_support_ratio`` =
      :data:`DOUBLE_SUPPORT_RATIO`: a low swing and a long single support keep the swing knee
      under its speed limit;
    * ``zmp_inward_y`` = :data:`ZMP_INWARD_Y`: narrows the lateral sway (at 0.8 s per step the
      CoM would otherwise swing within 3 mm of the foot line and the ankle-roll limit binds).

    ``overrides`` replace any field (``dataclasses.replace`` semantics, validated).
    """
    c = robot.constants
    spacing = float(robot.legs["left"].hip[1] - robot.legs["right"].hip[1])
    length = c.SOLE_FRONT + c.SOLE_BACK
    centre = 0.5 * (c.SOLE_FRONT - c.SOLE_BACK)
    gait = GaitParams(
        step_length=step_length,
        step_period=step_period,
        foot_spacing=spacing,
        sole_length=length,
        sole_width=2.0 * min(c.SOLE_INNER, c.SOLE_OUTER),
        sole_center_x=centre,
        zmp_offset_x=ZMP_OFFSET_X,
        zmp_inward_y=ZMP_INWARD_Y,
        swing_height=SWING_HEIGHT,
        double_support_ratio=DOUBLE_SUPPORT_RATIO,
    )
    return replace(gait, **overrides) if overrides else gait
