"""The description of one straight walk: robot, speed, height terms, duration (no computation).

:class:`WalkSpec` is what every layer passes around to name a walk: the CLI builds it from flags,
``learn`` and ``generalize`` build batches of them, :mod:`zmpwalk.sim` simulates them. It only
validates its fields; turning it into a plan and joint targets is :func:`zmpwalk.walking.prepare_walk`
(and ``height=None``, "the robot's fixed-height rule", is resolved by
:func:`zmpwalk.walking.height_terms`). It was ``zmpwalk.sim.episode.EpisodeSpec`` before issue 14;
that name remains an alias of this class.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait.height import FOURIER_TERMS, check_height_terms
from zmpwalk.gait.params import STEP_LENGTH_RANGE, STEP_PERIOD_RANGE
from zmpwalk.limits import EPISODE_DURATION
from zmpwalk.robot.registry import ROBOT_NAMES
from zmpwalk.validate import check_choice, check_finite, check_range
from zmpwalk.walking.gait_setup import GAIT_PARAM_NAMES, MOTOR_SAFE_DEFAULT

#: Accepted walk durations [s] (the planned walk; the simulator's prelude comes on top).
DURATION_RANGE = EPISODE_DURATION


@dataclass(frozen=True)
class WalkSpec:
    """One constant-speed walk from standing to standing.

    Attributes:
        robot: a name of :data:`zmpwalk.robot.ROBOT_NAMES` (``"nao-v5"``, ``"nao-rcss3d"``).
        step_length: forward distance between successive footholds [m].
        step_period: one step [s].
        height: Fourier terms ``(C, b1, b2, a1, a2)`` [m] of the CoM height, or None for the
            robot's fixed-height rule (:func:`zmpwalk.walking.fixed_height`).
        duration: planned walk [s], in :data:`DURATION_RANGE`.
        multibody: correct the plan so that the ZMP of the whole-body motion (legs, arms, angular
            momentum) follows the reference (:mod:`zmpwalk.walking.multibody`); False: the plain
            pendulum plan of before issue 10.
        foot_roll: toe-off and heel-strike on (True) or off (False); None: the default of
            :func:`zmpwalk.walking.gait_setup.foot_roll_default`.
        motor_safe: the gait that keeps joint targets within the motors' speed limits where it
            can: the cruise swing profile (:data:`~zmpwalk.walking.gait_setup.SWING_RAMP`) and the
            fixed-height rule's speed condition; the default
            (:data:`~zmpwalk.walking.gait_setup.MOTOR_SAFE_DEFAULT`, True); False: the quintic
            swing and the knee-only rule (``zmpwalk walk --gait quintic``).
        gait_params: ``(name, value)`` pairs (or a mapping) replacing fields of the robot's
            :class:`~zmpwalk.gait.GaitParams` after the gait and foot-roll presets, names from
            :data:`~zmpwalk.walking.gait_setup.GAIT_PARAM_NAMES` (SI units: m, rad, fractions);
            opt-in studies, empty by default (stored sorted by name). Checked against the
            GaitParams ranges when the walk is planned.
    """

    robot: str
    step_length: float
    step_period: float
    height: tuple[float, float, float, float, float] | None = None
    duration: float = 10.0
    multibody: bool = True
    foot_roll: bool | None = None
    motor_safe: bool = MOTOR_SAFE_DEFAULT
    gait_params: tuple[tuple[str, float], ...] = ()

    def __post_init__(self) -> None:
        check_choice("robot", self.robot, ROBOT_NAMES)
        s = object.__setattr__
        s(self, "step_length", check_range("step_length", self.step_length, *STEP_LENGTH_RANGE, "m"))
        s(self, "step_period", check_range("step_period", self.step_period, *STEP_PERIOD_RANGE, "s"))
        s(self, "duration", check_range("duration", self.duration, *DURATION_RANGE, "s"))
        if not isinstance(self.multibody, bool | np.bool_):
            raise InvalidParameter(f"multibody = {self.multibody!r}; expected True or False")
        s(self, "multibody", bool(self.multibody))
        if self.height is not None:
            h = tuple(np.asarray(self.height, float).ravel().tolist())
            if len(h) != len(FOURIER_TERMS):
                raise InvalidParameter(
                    f"height has {len(h)} values; expected 5 (C, b1, b2, a1, a2) [m]")
            for name, v in zip(FOURIER_TERMS, h, strict=True):
                check_finite(name, v, "m")
            check_height_terms(h)  # physical ranges (C <= 1 m, amplitudes within 0.5 m)
            s(self, "height", h)
        if self.foot_roll is not None and not isinstance(self.foot_roll, bool | np.bool_):
            raise InvalidParameter(f"foot_roll = {self.foot_roll!r}; expected True, False or None")
        if self.foot_roll is not None:
            s(self, "foot_roll", bool(self.foot_roll))
        if not isinstance(self.motor_safe, bool | np.bool_):
            raise InvalidParameter(f"motor_safe = {self.motor_safe!r}; expected True or False")
        s(self, "motor_safe", bool(self.motor_safe))
        s(self, "gait_params", check_gait_params(self.gait_params))


def check_gait_params(params) -> tuple[tuple[str, float], ...]:
    """``params`` (a mapping or ``(name, value)`` pairs) as a sorted tuple of pairs, each name in
    :data:`~zmpwalk.walking.gait_setup.GAIT_PARAM_NAMES` (once) and each value finite."""
    items = list(params.items()) if isinstance(params, dict) else list(params)
    out = {}
    for item in items:
        if not isinstance(item, tuple | list) or len(item) != 2:
            raise InvalidParameter(f"gait_params item {item!r}; expected a (name, value) pair")
        name, value = item
        check_choice("gait parameter", name, GAIT_PARAM_NAMES)
        if name in out:
            raise InvalidParameter(f"gait parameter {name} is given twice")
        out[name] = check_finite(name, value)
    return tuple(sorted(out.items()))
