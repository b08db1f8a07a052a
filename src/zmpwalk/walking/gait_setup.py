"""Gait parameters that fit a robot: foot spacing from the hip width, the sole outline, ZMP point."""

from __future__ import annotations

from dataclasses import replace

from zmpwalk.gait import GaitParams
from zmpwalk.gait.params import STEP_GAIT_FIELDS
from zmpwalk.robot import Robot
from zmpwalk.walking.swing_choice import preset_fields, walk_preset

#: Swing apex [m] and double-support fraction: the joint speed limits (knee 6.1-6.4 rad/s) bind
#: in the swing; at 0.06 m / 0.4 s the knee target peaks at 1.30x (rcss3d) / 1.41x (V5) the
#: limit with 20 mm and 20 %, and at 0.95x / 1.04x with 15 mm and 10 %.
SWING_HEIGHT = 0.015
DOUBLE_SUPPORT_RATIO = 0.1
#: ZMP reference ahead of the ankle in single support [m].
ZMP_OFFSET_X = 0.015
#: ZMP reference offset towards the other foot in single support [m] (narrows the lateral sway).
ZMP_INWARD_Y = 0.01
#: Swing profile ramp per robot of the ``motor_safe`` gait (GaitParams.swing_ramp; the quintic
#: gait, ``motor_safe=False``, keeps 0, the quintic smoothstep). Chosen with the speed-keeping
#: fixed-height rule on the 1 ms implicitfast physics (before issue 12's steps), 10 s walks of
#: the 12 grid cells (benchmarks/bench_grid.py, walks = no fall and >= 95 % of the distance /
#: targets within the speed limits) measured
#: nao-v5: ramp 0 -> 8/5, 0.2 -> 8/8, 0.3 -> 6/6; nao-rcss3d: 0 -> 6/6, 0.1 -> 0/9, 0.2 -> 6/8,
#: 0.3 -> 8/8, 0.4 -> 6/6. The open-loop walks are that sensitive to the swing's accelerations
#: (peak 1.875 / ramp / (1 - ramp) times mean speed / swing time: 11.7 at 0.2, 20.8 at 0.1).
SWING_RAMP = {"nao-v5": 0.2, "nao-rcss3d": 0.3}
#: The default gait: True = the motor-safe gait (cruise swing :data:`SWING_RAMP` + the fixed-height
#: rule's speed condition), False = the quintic swing and the knee-only rule. Chosen on the previous
#: default physics, implicitfast at 1.25 ms (benchmarks/bench_grid.py, baseline fixed height, open
#: loop, 10 s, 24 cells; not re-chosen with euler 0.625 ms, where it walks 16/24: nao-rcss3d
#: 0.06 m / 0.4 s stays up but covers 0.923 of the distance, issue 12): the motor-safe gait walks
#: 17/24 (no fall, >= 95 % of the distance; every cell the quintic walks, 15/24, plus nao-v5
#: 0.14 m / 0.4 s and nao-rcss3d 0.10 m / 0.4 s), 16/24 with every joint target within its
#: motor's speed limit (quintic: 11/24), peak over the planned cells 2.01 x vs 2.14 x.
#: Every function with a ``motor_safe`` argument and :class:`~zmpwalk.walking.WalkSpec` default to it.
MOTOR_SAFE_DEFAULT = True
#: GaitParams fields a walk may set explicitly (``WalkSpec.gait_params``, ``zmpwalk walk
#: --gait-param NAME=VALUE``; opt-in studies of the swing timing, double support and foot roll:
#: they replace the robot's values after the gait and foot-roll presets).
GAIT_PARAM_NAMES = ("swing_height", "double_support_ratio", "swing_ramp", "zmp_offset_x",
                    "toe_off_angle", "heel_strike_angle", "toe_off_fraction", "heel_strike_fraction",
                    "zmp_travel_x")
#: The gait fields that foot roll (``foot_roll=True``) sets: toe-off and heel-strike angles [rad],
#: the fractions of the double support the rolls take, and a double support long enough for them.
#: The rolls happen in double support, so their pitch rate is about 1.875 angle / (fraction x
#: ratio x period): 0.15 rad over 0.35 x 0.2 x 0.6 s asks 6.7 rad/s of the ankle on top of the
#: leg's own motion, which is why foot roll is off at 0.4 s per step (see foot_roll_default).
FOOT_ROLL = {"toe_off_angle": 0.15, "heel_strike_angle": 0.15, "toe_off_fraction": 0.35,
             "heel_strike_fraction": 0.35, "double_support_ratio": 0.2}


def foot_roll_default(robot: Robot | str, step_length: float, step_period: float) -> bool:
    """Whether a walk uses toe-off and heel-strike when not told (``foot_roll=None``).

    Off everywhere: on the 24 grid cells (``benchmarks/bench_grid.py``) foot roll walked no cell
    that flat feet do not, the 0.18 m steps stay out of reach with it (the front leg at touch-down
    and the ankle dorsiflexion limit bind), and at 0.4 s per step the rolls push the knee and
    ankle targets to 3-4 x their speed limits (issue 11 note).
    """
    return False


def robot_gait(robot: Robot, step_length: float, step_period: float, foot_roll: bool | None = None,
               motor_safe: bool = MOTOR_SAFE_DEFAULT, **overrides) -> GaitParams:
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

    * ``swing_ramp`` = :data:`SWING_RAMP` of the robot with ``motor_safe`` (the default,
      :data:`MOTOR_SAFE_DEFAULT`), or 0 (the quintic swing) without: the swing foot cruises at a lower peak
      speed than the quintic smoothstep's (1.25 / 1.43 x its mean instead of 1.875 x), which
      lowers the swing leg's peak joint speeds;
    * with ``motor_safe`` and flat feet, the swing preset of
      :func:`~zmpwalk.walking.swing_choice.swing_preset` (the standard swing above, or where it
      exceeds a motor's speed limit the ``"fast"`` / ``"low"`` swing of
      :mod:`zmpwalk.walking.swing_choice`), unless ``overrides`` set all of its fields;
    * ``foot_roll``: True sets the :data:`FOOT_ROLL` fields (toe-off, heel-strike and their
      double support), False keeps flat feet, None asks :func:`foot_roll_default`.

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
        swing_ramp=SWING_RAMP.get(robot.name, 0.0) if motor_safe else 0.0,
    )
    if foot_roll is None:
        foot_roll = foot_roll_default(robot, step_length, step_period)
    preset = walk_preset(robot.name, step_length, step_period, motor_safe, foot_roll, overrides)
    swing = preset_fields(robot.name, preset) if preset not in (None, "standard") else {}
    fields = {**swing, **(FOOT_ROLL if foot_roll else {}), **overrides}
    return replace(gait, **fields) if fields else gait


def own_step_gait(robot: Robot, walk: GaitParams, step_length: float, step_period: float,
                  foot_roll: bool | None = None, motor_safe: bool = MOTOR_SAFE_DEFAULT,
                  **overrides) -> GaitParams | None:
    """The gait a step of ``step_length`` [m] / ``step_period`` [s] carries in a walk of several
    speeds whose shared gait is ``walk`` (:attr:`zmpwalk.gait.params.StepCommand.gait`): its own
    :func:`robot_gait` when one of its :data:`~zmpwalk.gait.params.STEP_GAIT_FIELDS` differs from
    ``walk``'s (its speed has another swing preset), else None (the walk's)."""
    own = robot_gait(robot, step_length, step_period, foot_roll, motor_safe, **overrides)
    same = all(getattr(own, f) == getattr(walk, f) for f in STEP_GAIT_FIELDS)
    return None if same else own
