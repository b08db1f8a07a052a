"""Walk parameters: the constant gait (:class:`GaitParams`) and per-step commands.

Every field has its unit in brackets. Overrides go through :func:`dataclasses.replace`, which rejects
unknown fields and re-runs the validation.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from zmpwalk.errors import InvalidParameter
from zmpwalk.validate import check_choice, check_range

#: Accepted step lengths [m] (forward distance between successive footholds).
STEP_LENGTH_RANGE = (0.0, 0.30)
#: Accepted step periods [s] (one step; a stride is two).
STEP_PERIOD_RANGE = (0.2, 2.0)
#: The toe-off and heel-strike rolls share at most this fraction of a double support; the rest
#: is the ZMP transfer between the feet.
MAX_ROLL_FRACTION = 0.8


#: GaitParams fields one step may set for itself (:attr:`StepCommand.gait`): its double support,
#: the toe-off and heel-strike rolls in that double support, its swing's apex and profile, and the
#: ZMP's heel-to-toe travel in its single support.
STEP_GAIT_FIELDS = ("double_support_ratio", "toe_off_angle", "heel_strike_angle", "toe_off_fraction",
                    "heel_strike_fraction", "swing_height", "swing_ramp", "zmp_travel_x")


@dataclass(frozen=True)
class StepCommand:
    """One walking step.

    Attributes:
        step_length: forward advance of this step's foothold over the previous one [m].
        step_period: duration of this step, single plus double support [s].
        gait: None (the walk's own :class:`GaitParams`), or a GaitParams whose
            :data:`STEP_GAIT_FIELDS` this step uses instead: its single / double support split,
            its swing's apex and profile (``swing_ramp``), the ZMP's travel along the support
            foot in its single support (``zmp_travel_x``), the heel-strike roll of its landing and the toe-off roll at the end
            of its double support (the toe-off of the next step's lift-off happens in this step's
            double support, so this step sets it). The other fields stay the walk's.
    """

    step_length: float
    step_period: float
    gait: GaitParams | None = None

    def __post_init__(self) -> None:
        object.__setattr__(
            self, "step_length", check_range("step_length", self.step_length, *STEP_LENGTH_RANGE, "m")
        )
        object.__setattr__(
            self, "step_period", check_range("step_period", self.step_period, *STEP_PERIOD_RANGE, "s")
        )
        if self.gait is not None and not isinstance(self.gait, GaitParams):
            raise InvalidParameter(f"step gait = {self.gait!r}; expected a GaitParams or None")

    def params(self, walk: GaitParams) -> GaitParams:
        """The GaitParams this step's own fields come from (its ``gait``, else ``walk``'s)."""
        return walk if self.gait is None else self.gait


@dataclass(frozen=True)
class GaitParams:
    """Constant-speed gait, and the settings every walk shares.

    The walk (see :func:`zmpwalk.gait.plan_walk`) stands for ``start_hold_duration``, shifts the ZMP
    from between the feet to the first support foot in ``start_shift_duration``, walks, brings the
    feet together with a closing step, shifts the ZMP back between the feet in
    ``stop_shift_duration`` and stands until the end.

    Attributes:
        step_length: forward distance between successive footholds [m], 0 <= . <= 0.30.
        step_period: duration of one step [s], 0.2 <= . <= 2.0 (a stride is two steps).
        double_support_ratio: fraction of each step spent in double support [-], 0.05 <= . <= 0.5.
        foot_spacing: lateral distance between the foot-frame origins [m] (NAO V5 hip width,
            2 x 50 mm).
        swing_height: apex height of the swing foot's sole above the ground [m].
        dt: control sample period [s] (the paper's 5 ms).
        window_back_steps: the receding window starts this many steps before the current one [-].
        window_ahead_steps: the window ends this many steps after the current one [-].
        zmp_offset_x: where the ZMP reference sits ahead of the foot-frame origin (the point on
            the sole below the ankle) in single support [m].
        zmp_inward_y: in single support the ZMP reference sits this far from the foot-frame
            origin towards the other foot [m] (0: under the ankle); it narrows the lateral sway.
        sole_length: sole length, for the support polygon [m] (NAO: 0.16).
        sole_width: sole width, for the support polygon [m] (NAO: about 0.09).
        sole_center_x: sole centre ahead of the foot-frame origin [m] (NAO: +0.03; 0 keeps the
            sole centred on the ankle, the conservative choice for the default ZMP at the origin).
        start_hold_duration: standing still before the ZMP starts moving [s]; lets the CoM start
            from rest (the pendulum's preview needs about 5 time constants sqrt(z/g)).
        start_shift_duration: ZMP shift from between the feet to the first support foot [s].
        stop_shift_duration: ZMP shift from the last support foot back between the feet [s].
        stop_hold_duration: minimum standing time at the end of the walk [s].
        first_swing: which foot swings first, ``"left"`` or ``"right"``.
        g: gravity [m/s^2].
        toe_off_angle: foot pitch about the toe line at lift-off [rad], 0 <= . <= 0.6 (0: the
            rear foot lifts flat); see :mod:`zmpwalk.gait.footroll`.
        heel_strike_angle: toe-up pitch about the heel line at touch-down [rad], 0 <= . <= 0.6
            (0: the swing foot lands flat).
        toe_off_fraction: the toe-off roll takes this last fraction of the double support before
            lift-off [-], 0 < . <= 1.
        heel_strike_fraction: the heel-strike roll to flat takes this first fraction of the double
            support after touch-down [-], 0 < . <= 1; with ``toe_off_fraction`` at most
            :data:`MAX_ROLL_FRACTION` in all when both rolls are on: the ZMP moves from the rear foot to the front one
            between the two rolls (front foot flat, rear heel still down).
        zmp_travel_x: in single support the ZMP reference travels this far forward along the
            support foot [m], centred on ``zmp_offset_x`` (heel-to-toe travel; 0: it stays put).
        swing_ramp: 0 (default): the swing foot moves forward along the quintic smoothstep
            (peak speed 1.875 x the mean); 0 < . <= 0.5: along the cruise profile whose speed
            ramps up and down over this fraction of the swing (peak ``1 / (1 - ramp)`` x the
            mean), which lowers the peak joint speeds of the swing leg [-].
    """

    step_length: float = 0.10
    step_period: float = 0.4
    double_support_ratio: float = 0.2
    foot_spacing: float = 0.10
    swing_height: float = 0.02
    dt: float = 0.005
    window_back_steps: int = 2
    window_ahead_steps: int = 5
    zmp_offset_x: float = 0.0
    zmp_inward_y: float = 0.0
    sole_length: float = 0.16
    sole_width: float = 0.09
    sole_center_x: float = 0.0
    start_hold_duration: float = 0.8
    start_shift_duration: float = 0.5
    stop_shift_duration: float = 0.5
    stop_hold_duration: float = 0.3
    first_swing: str = "left"
    g: float = 9.81
    toe_off_angle: float = 0.0
    heel_strike_angle: float = 0.0
    toe_off_fraction: float = 0.3
    heel_strike_fraction: float = 0.3
    zmp_travel_x: float = 0.0
    swing_ramp: float = 0.0

    def __post_init__(self) -> None:
        s = object.__setattr__
        s(self, "step_length", check_range("step_length", self.step_length, *STEP_LENGTH_RANGE, "m"))
        s(self, "step_period", check_range("step_period", self.step_period, *STEP_PERIOD_RANGE, "s"))
        s(self, "double_support_ratio",
          check_range("double_support_ratio", self.double_support_ratio, 0.05, 0.5))
        s(self, "foot_spacing", check_range("foot_spacing", self.foot_spacing, 0.0, 0.5, "m",
                                             lo_open=True))
        s(self, "swing_height", check_range("swing_height", self.swing_height, 0.0, 0.2, "m"))
        s(self, "dt", check_range("dt", self.dt, 1e-4, 0.05, "s"))
        for name in ("window_back_steps", "window_ahead_steps"):
            v = check_range(name, getattr(self, name), 1, 50)
            if v != int(v):
                raise InvalidParameter(f"{name} = {v:g} is not an integer")
            s(self, name, int(v))
        s(self, "sole_length", check_range("sole_length", self.sole_length, 0.0, 0.5, "m",
                                            lo_open=True))
        s(self, "sole_width", check_range("sole_width", self.sole_width, 0.0, 0.3, "m",
                                           lo_open=True))
        s(self, "sole_center_x", check_range("sole_center_x", self.sole_center_x, -0.2, 0.2, "m"))
        half = 0.5 * self.sole_length
        s(self, "zmp_offset_x", check_range(
            "zmp_offset_x", self.zmp_offset_x, self.sole_center_x - half, self.sole_center_x + half,
            "m", lo_open=True, hi_open=True))
        s(self, "zmp_inward_y", check_range("zmp_inward_y", self.zmp_inward_y, 0.0,
                                             0.5 * self.sole_width, "m", hi_open=True))
        for name in ("start_hold_duration", "start_shift_duration", "stop_shift_duration",
                     "stop_hold_duration"):
            s(self, name, check_range(name, getattr(self, name), 0.0, 10.0, "s"))
        for name in ("start_shift_duration", "stop_shift_duration"):
            check_range(name, getattr(self, name), 2 * self.dt, None, "s")
        check_choice("first_swing", self.first_swing, ("left", "right"))
        s(self, "g", check_range("g", self.g, 0.0, 100.0, "m/s^2", lo_open=True))
        for name in ("toe_off_angle", "heel_strike_angle"):
            s(self, name, check_range(name, getattr(self, name), 0.0, 0.6, "rad"))
        for name in ("toe_off_fraction", "heel_strike_fraction"):
            s(self, name, check_range(name, getattr(self, name), 0.0, 1.0, lo_open=True))
        used = ((self.toe_off_fraction if self.toe_off_angle > 0 else 0.0)
                + (self.heel_strike_fraction if self.heel_strike_angle > 0 else 0.0))
        if used > MAX_ROLL_FRACTION + 1e-12:
            raise InvalidParameter(
                f"toe_off_fraction + heel_strike_fraction = {used:g} with both rolls on; expected "
                f"<= {MAX_ROLL_FRACTION:g} (the ZMP moves to the front foot between the two rolls)")
        s(self, "swing_ramp", check_range("swing_ramp", self.swing_ramp, 0.0, 0.5))
        lo_zmp = self.zmp_offset_x - 0.5 * self.zmp_travel_x
        s(self, "zmp_travel_x", check_range("zmp_travel_x", self.zmp_travel_x, 0.0,
                                             self.sole_length, "m"))
        if not (self.sole_center_x - half < lo_zmp
                and self.zmp_offset_x + 0.5 * self.zmp_travel_x < self.sole_center_x + half):
            raise InvalidParameter(
                f"zmp_travel_x = {self.zmp_travel_x:g} m around zmp_offset_x = {self.zmp_offset_x:g} m "
                f"leaves the sole ({self.sole_center_x - half:g} .. {self.sole_center_x + half:g} m)")

    @property
    def x_toe(self) -> float:
        """Toe line (front edge of the sole) ahead of the foot-frame origin [m]."""
        return self.sole_center_x + 0.5 * self.sole_length

    @property
    def x_heel(self) -> float:
        """Heel line (rear edge of the sole) ahead of the foot-frame origin [m] (negative)."""
        return self.sole_center_x - 0.5 * self.sole_length

    @property
    def foot_roll(self) -> bool:
        """True when toe-off or heel-strike is on."""
        return self.toe_off_angle > 0.0 or self.heel_strike_angle > 0.0

    @property
    def command(self) -> StepCommand:
        """This gait's step as a :class:`StepCommand`."""
        return StepCommand(self.step_length, self.step_period)

    @property
    def first_step_time(self) -> float:
        """Time at which the first swing starts [s] (end of the start hold and shift)."""
        return self.start_hold_duration + self.start_shift_duration

    def steps_for(self, duration: float) -> StepSequence:
        """As many steps of this gait as fit in ``duration`` [s] with the start and the stop."""
        T = self.step_period
        ss = (1.0 - self.double_support_ratio) * T
        overhead = self.first_step_time + ss + self.stop_shift_duration + self.stop_hold_duration
        n = int((duration - overhead) / T + 1e-9)
        return StepSequence(self, (self.command,) * max(n, 0))


@dataclass(frozen=True)
class StepSequence:
    """A walk given step by step: each step may have its own length and period.

    Attributes:
        params: the shared settings (its own ``step_length``/``step_period`` are not used).
        steps: the walking steps in order; the closing step that brings the feet together is added
            by the planner and takes the last step's period.
    """

    params: GaitParams
    steps: tuple[StepCommand, ...] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        steps = tuple(self.steps)
        for i, st in enumerate(steps):
            if not isinstance(st, StepCommand):
                raise InvalidParameter(f"steps[{i}] = {st!r} is not a StepCommand")
        object.__setattr__(self, "steps", steps)

    @classmethod
    def from_schedule(
        cls,
        params: GaitParams,
        schedule: Sequence[tuple[float, float, float]],
        duration: float,
    ) -> StepSequence:
        """Steps following a speed schedule, filling ``duration`` [s] like :meth:`GaitParams.steps_for`.

        Args:
            schedule: ``(t_from [s], step_length [m], step_period [s])`` rows in increasing
                ``t_from``, optionally with a fourth entry, the :attr:`StepCommand.gait` of the
                row's steps (None: the walk's ``params``); a step uses the row in force at the
                time it starts.
        """
        rows = sorted(((float(r[0]), float(r[1]), float(r[2]), r[3] if len(r) > 3 else None)
                       for r in schedule), key=lambda r: r[:3])
        if not rows:
            return cls(params, ())
        cmds = [StepCommand(b, c, g) for _, b, c, g in rows]
        t = params.first_step_time
        steps: list[StepCommand] = []
        tail = params.stop_shift_duration + params.stop_hold_duration
        while True:
            i = max(j for j, r in enumerate(rows) if r[0] <= t) if t >= rows[0][0] else 0
            st = cmds[i]
            ss = (1.0 - st.params(params).double_support_ratio) * st.step_period
            if t + st.step_period + ss + tail > duration + 1e-9:
                break
            steps.append(st)
            t += st.step_period
        return cls(params, tuple(steps))
