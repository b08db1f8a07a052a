"""A walk whose speed command changes at given times, its CoM height from the CPG.

Footsteps: :meth:`zmpwalk.gait.StepSequence.from_schedule` gives every step the command in force
when the step starts, so command ``k`` (at ``t_k``) takes effect at its *boundary* ``b_k``, the
first step starting at or after ``t_k``. Heights: each command's Fourier terms come from the
learned-height model (:mod:`zmpwalk.generalize`, ``heights="learned"``) or the fixed-height rule
(``"fixed"``: rule C, no oscillation). Each series is phase-locked to its own steps (time origin
``b_k``, one stride earlier when that step swings the other foot than the walk's first step), as
in :mod:`zmpwalk.transition.experiment`. The CPG is taught the first command's series before the
walk (:func:`zmpwalk.transition.cpg_source`) and commanded each later series as in the
speed-change experiment (:func:`zmpwalk.transition.command_change`): its C from ``t_k``, its
shape from ``b_k``, where the network is programmed with that series' stored pattern
(:mod:`zmpwalk.cpg.programming`); its output, faded in before the first step and out after the
last landing, is the planner's height.

Every command must get :data:`MIN_STEPS` steps before the next command (or the stop), else the
schedule is refused with a message naming the command.

Reach guard: the CPG's offset follows a change of C with a time constant of about 0.25 s
(:data:`zmpwalk.transition.sources.ONLINE_ETA_BIAS`), so after a command to longer steps (lower
C) the CoM can stay a little too high for the first new steps. Measured: nao-v5, schedule
``0:0.06,0.6; 4:0.10,0.7; 8:0.12,0.8`` at the model's heights, the right leg 0.25 mm out of reach
1.8 s after the first change. So, as for constant speeds
(:func:`zmpwalk.generalize.reach_guard`), the plan is checked with the whole-body IK and every
command's C lowered together in 1 mm steps (at most 10 mm) until it is reachable; the plan
records by how much (``lowered_m``).

Gait options (opt-in, :class:`ScheduleGait`): foot roll, the gait and gait parameters for every
step, and per command the step's own fields (:data:`zmpwalk.gait.params.STEP_GAIT_FIELDS`, carried
by :attr:`zmpwalk.gait.params.StepCommand.gait`), so that e.g. only the 0.18 m steps roll their
feet and only the 0.4 s steps shorten their double support; with fixed heights each command's C
is the rule of its own gait. ``rise="step"`` tells the CPG a higher C at the command's first
step. :func:`run_schedule` walks open loop by default or with the balance feedback.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.errors import InvalidParameter, Unreachable
from zmpwalk.gait import FourierHeight, StepSequence, WalkPlan, build_timeline, plan_walk
from zmpwalk.gait.params import STEP_GAIT_FIELDS
from zmpwalk.generalize import load_model
from zmpwalk.generalize.height_model import GUARD_DEPTH, GUARD_STEP
from zmpwalk.robot import get_robot
from zmpwalk.schedule.parse import Command
from zmpwalk.validate import check_choice, check_range
from zmpwalk.walking import WalkSpec, fixed_height, joint_targets, robot_gait
from zmpwalk.walking.gait_setup import MOTOR_SAFE_DEFAULT, own_step_gait
from zmpwalk.walking.spec import check_gait_params

#: Steps every command must get before the next one or the end of the walk [-].
MIN_STEPS = 2
HEIGHTS = ("learned", "fixed")
#: When the CPG is told a higher C (:func:`plan_schedule`'s ``rise``).
RISES = ("command", "step")


#: Pseudo-parameter of a segment's options: 1 turns the foot-roll preset
#: (:data:`zmpwalk.walking.gait_setup.FOOT_ROLL`) on for that command's steps, 0 off.
SEGMENT_FOOT_ROLL = "foot_roll"


def check_segment_params(segments) -> tuple[tuple[float, tuple[tuple[str, float], ...]], ...]:
    """``segments`` (``(t, pairs)`` items or a mapping ``{t: pairs}``; ``t`` a command's time [s],
    ``pairs`` ``(name, value)`` pairs or a mapping) sorted by time, each name in
    :data:`zmpwalk.gait.params.STEP_GAIT_FIELDS` or :data:`SEGMENT_FOOT_ROLL` (0 or 1), once."""
    items = list(segments.items()) if isinstance(segments, dict) else list(segments)
    out: dict[float, tuple] = {}
    for item in items:
        if not isinstance(item, tuple | list) or len(item) != 2:
            raise InvalidParameter(f"segment options {item!r}; expected a (time, parameters) pair")
        t, pairs = float(item[0]), item[1]
        pairs = list(pairs.items()) if isinstance(pairs, dict) else list(pairs)
        roll = [v for n, v in pairs if n == SEGMENT_FOOT_ROLL]
        rest = check_gait_params([(n, v) for n, v in pairs if n != SEGMENT_FOOT_ROLL])
        for name, _ in rest:
            if name not in STEP_GAIT_FIELDS:
                raise InvalidParameter(
                    f"segment parameter {name} at {t:g} s is shared by the whole walk; expected one "
                    f"of {', '.join((SEGMENT_FOOT_ROLL, *STEP_GAIT_FIELDS))} (or --gait-param)")
        if len(roll) > 1:
            raise InvalidParameter(f"segment parameter foot_roll at {t:g} s is given twice")
        if roll and roll[0] not in (0, 1):
            raise InvalidParameter(f"segment parameter foot_roll = {roll[0]!r} at {t:g} s; "
                                   "expected 0 or 1")
        if t in out:
            raise InvalidParameter(f"segment options at {t:g} s are given twice")
        out[t] = tuple(sorted([*rest, *[(SEGMENT_FOOT_ROLL, float(v)) for v in roll]]))
    return tuple(sorted(out.items()))


@dataclass(frozen=True)
class ScheduleGait:
    """The gait options of a scheduled walk (opt-in; the default is the robot's default gait, as
    in a constant-speed walk without options).

    Attributes:
        foot_roll: toe-off and heel-strike on / off for every step; None: the robot's default
            (:func:`zmpwalk.walking.gait_setup.foot_roll_default`).
        motor_safe: the motor-safe gait (default) or the quintic swing (False).
        gait_params: ``(name, value)`` pairs replacing GaitParams fields of every step after the
            presets (:func:`zmpwalk.walking.spec.check_gait_params`; names from
            :data:`zmpwalk.walking.gait_setup.GAIT_PARAM_NAMES`), stored sorted.
        segments: per command, by its time [s]: ``(name, value)`` pairs of the step's own fields
            (:data:`zmpwalk.gait.params.STEP_GAIT_FIELDS`: double support, toe-off, heel-strike,
            swing apex) or ``foot_roll`` (1: the foot-roll preset for that command's steps, 0:
            flat feet), applied after ``gait_params`` to that command's steps only
            (:attr:`zmpwalk.gait.params.StepCommand.gait`); :func:`check_segment_params`.
    """

    foot_roll: bool | None = None
    motor_safe: bool = MOTOR_SAFE_DEFAULT
    gait_params: tuple[tuple[str, float], ...] = ()
    segments: tuple = ()

    def __post_init__(self) -> None:
        if self.foot_roll is not None:
            object.__setattr__(self, "foot_roll", bool(self.foot_roll))
        object.__setattr__(self, "motor_safe", bool(self.motor_safe))
        object.__setattr__(self, "gait_params", check_gait_params(self.gait_params))
        object.__setattr__(self, "segments", check_segment_params(self.segments))

    @property
    def is_default(self) -> bool:
        """True when nothing is changed from the robot's default gait."""
        return self == ScheduleGait()

    def _segment(self, t: float) -> tuple[bool | None, tuple]:
        pairs = dict(self.segments).get(float(t), ())
        roll = [bool(v) for n, v in pairs if n == SEGMENT_FOOT_ROLL]
        own = dict(self.gait_params)
        own.update({n: v for n, v in pairs if n != SEGMENT_FOOT_ROLL})
        return (roll[0] if roll else self.foot_roll), tuple(sorted(own.items()))

    def gait(self, robot, step_length: float, step_period: float, t: float | None = None):
        """The :class:`~zmpwalk.gait.GaitParams` of ``robot`` (a Robot) with these options: the
        walk's shared ones, or with ``t`` those of the command at ``t`` [s] (its segment's)."""
        roll, params = (self.foot_roll, self.gait_params) if t is None else self._segment(t)
        return robot_gait(robot, step_length, step_period, roll, self.motor_safe, **dict(params))

    def has_segment(self, t: float) -> bool:
        """Whether the command at ``t`` [s] has options of its own."""
        return float(t) in dict(self.segments)

    def rule_options(self, t: float | None = None) -> dict:
        """Keyword options of :func:`zmpwalk.walking.fixed_height` for the walk's gait, or with
        ``t`` for the command at ``t`` [s] walked at constant speed with its segment's gait."""
        roll, params = (self.foot_roll, self.gait_params) if t is None else self._segment(t)
        return {"foot_roll": roll, "motor_safe": self.motor_safe, "gait_params": params}

    def as_dict(self) -> dict:
        return {"foot_roll": self.foot_roll, "motor_safe": self.motor_safe,
                "gait_params": dict(self.gait_params),
                "segments": [{"t_s": t, "params": dict(p)} for t, p in self.segments]}


@dataclass(frozen=True)
class ScheduledPlan:
    """A planned scheduled walk.

    Attributes:
        robot: registry name. commands: the schedule. duration: walk length [s].
        boundaries: (K,) start of each command's first step [s]. steps: (K,) its step counts.
        heights: (K, 5) Fourier terms ``(C, b1, b2, a1, a2)`` [m] of each command.
        height_rule: ``"learned"`` or ``"fixed"``. model: the model spec used (learned only).
        plan: the planned walk. lowered_m: how much the reach guard lowered every C [m].
        gait: the gait options of the steps (:class:`ScheduleGait`). rise: when the CPG was
            told a higher C (:data:`RISES`).
    """

    robot: str
    commands: tuple[Command, ...]
    duration: float
    boundaries: np.ndarray
    steps: np.ndarray
    heights: np.ndarray
    height_rule: str
    model: str | None
    plan: WalkPlan
    lowered_m: float = 0.0
    gait: ScheduleGait = ScheduleGait()
    rise: str = "command"


def command_heights(robot: str, commands, heights: str = "learned", model=None,
                    duration: float = 10.0, gait: ScheduleGait | None = None
                    ) -> tuple[np.ndarray, str | None]:
    """``(K, 5)`` Fourier terms [m] of each command and the model spec (None for ``fixed``).

    ``gait``: the schedule's gait options; the fixed heights are then the fixed-height rule of
    each command's speed walked at constant speed with its own gait (the walk's options and its
    segment's; default: the robot's default gait).

    Raises:
        OutsideSupport: a learned height asked for a speed outside the model's region.
        Infeasible: no fixed height keeps a command's walk in reach (``fixed``).
    """
    check_choice("heights", heights, HEIGHTS)
    if heights == "fixed":
        def opts(c):
            return {} if gait is None or gait.is_default else gait.rule_options(c.t)

        return np.array([[fixed_height(robot, c.step_length, c.step_period, **opts(c)), 0, 0, 0, 0]
                         for c in commands], float), None
    if model is None:
        model = load_model(robot)
    return np.array([model.predict(c.step_length, c.step_period, duration=duration)
                     for c in commands]), model.spec


def _own_gait(options: ScheduleGait, robot_model, walk, c) -> tuple:
    """``(gait,)`` for the steps of command ``c`` when they have their own (its segment's options,
    or its speed's swing preset differing from the walk's: :func:`own_step_gait`), else ``()``."""
    if options.has_segment(c.t):
        return (options.gait(robot_model, c.step_length, c.step_period, c.t),)
    roll, params = options._segment(c.t)
    own = own_step_gait(robot_model, walk, c.step_length, c.step_period, roll, options.motor_safe,
                        **dict(params))
    return () if own is None else (own,)


def _boundaries(gait, seq: StepSequence, commands) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    starts = gait.first_step_time + np.concatenate([[0.0], np.cumsum([s.step_period
                                                                      for s in seq.steps])])
    n = len(seq.steps)
    first = np.array([min(int(np.searchsorted(starts, c.t - 1e-9)), n) for c in commands])
    first[0] = 0
    counts = np.diff(np.append(first, n))
    return first, np.minimum(starts[np.minimum(first, n)], starts[-1]), counts


def plan_schedule(robot: str, commands, duration: float, heights: str = "learned",
                  model=None, *, guard: bool = True,
                  gait: ScheduleGait | None = None, rise: str = "command") -> ScheduledPlan:
    """Plan the scheduled walk (see the module docstring); ``gait``: the gait options of its steps
    (default :class:`ScheduleGait()`, the robot's default gait).

    ``rise`` (:data:`RISES`): when the CPG is told a command's C. ``"command"`` (the default): at
    the command's time, as in the speed-change experiment. ``"step"``: a *higher* C than the
    previous command's only at the command's first step (its boundary), together with its shape;
    a lower one still at the command's time. After long steps the CoM must stay low until the
    rear leg of the last long step has lifted: measured, nao-v5 from 0.18 m / 0.6 s (toe-off)
    to 0.10 m / 0.8 s commanded at 12 s with its first step at 12.3 s, the CPG's C rose from
    12.0 s and RHipPitch asked 0.580 rad against its 0.484 rad limit at 12.38 s (trailing leg at
    lift-off), and no guard depth reached.

    Raises:
        InvalidParameter: a command gets fewer than :data:`MIN_STEPS` steps, or one after the
            walk's end.
        OutsideSupport: a speed the learned heights do not support.
        Infeasible: from the planner.
        Unreachable: out of reach even with every C lowered by ``GUARD_DEPTH`` (or at all,
            with ``guard=False``: then the IK runs later, in ``prepare_plan``).
    """
    from zmpwalk.transition import command_change, cpg_source, faded  # imports mujoco
    from zmpwalk.transition.sources import stored_pattern

    commands = tuple(commands)
    if not commands:
        raise InvalidParameter("the schedule has no command; expected at least one")
    check_choice("rise", rise, RISES)
    duration = check_range("duration", duration, 2.0, 120.0, "s")
    if commands[-1].t >= duration:
        raise InvalidParameter(
            f"the command at {commands[-1].t:g} s is not before the end of the walk at "
            f"{duration:g} s; expected every command time < duration")
    c0 = commands[0]
    options = ScheduleGait() if gait is None else gait
    unknown = sorted(set(dict(options.segments)) - {c.t for c in commands})
    if unknown:
        raise InvalidParameter(
            f"segment options at {unknown[0]:g} s name no command; expected a command time of "
            f"the schedule ({', '.join(f'{c.t:g}' for c in commands)} s)")
    robot_model = get_robot(robot)
    gait = options.gait(robot_model, c0.step_length, c0.step_period)
    rows = [c.as_row() + _own_gait(options, robot_model, gait, c) for c in commands]
    seq = StepSequence.from_schedule(gait, rows, duration)
    first, t_b, counts = _boundaries(gait, seq, commands)
    for k, (c, n) in enumerate(zip(commands, counts, strict=True)):
        if n < MIN_STEPS:
            nxt = (f"the command at {commands[k + 1].t:g} s" if k + 1 < len(commands)
                   else f"the walk stops (duration {duration:g} s)")
            raise InvalidParameter(
                f"the command at {c.t:g} s ({c.step_length:g} m, {c.step_period:g} s) gets {n} "
                f"step{'s' if n != 1 else ''} before {nxt}; expected at least {MIN_STEPS} "
                "(space the commands further apart or walk longer)")
    vecs, spec = command_heights(robot, commands, heights, model, duration, options)
    last_landing = build_timeline(seq, duration).footsteps[-1].t_land

    def planned(v: np.ndarray) -> WalkPlan:
        series = [FourierHeight.from_vector(v[0], c0.step_period, t0=gait.first_step_time)]
        for k in range(1, len(commands)):
            T = commands[k].step_period
            series.append(FourierHeight.from_vector(v[k], T, t0=t_b[k] - (first[k] % 2) * T))
        def t_command(k: int) -> float:  # when the CPG is told command k's C
            late = rise == "step" and v[k][0] > v[k - 1][0]
            return float(t_b[k]) if late else commands[k].t

        if len(commands) == 1:
            src = cpg_source(series[0], series[0], 0.0)[0]
        else:
            src = cpg_source(series[0], series[1], t_command(1), t_boundary=t_b[1])[0]
        for k in range(2, len(commands)):
            command_change(src.cpg, series[k - 1], series[k], t_command(k), t_b[k],
                           programme=stored_pattern(series[k]))
        height = faded(src, v[0][0], v[-1][0], gait.first_step_time, last_landing)
        return plan_walk(seq, height, duration)

    lowered = 0.0
    plan = planned(vecs)
    if guard:
        for k in range(int(round(GUARD_DEPTH / GUARD_STEP)) + 1):
            v = vecs.copy()
            v[:, 0] -= k * GUARD_STEP
            plan = planned(v) if k else plan
            try:
                joint_targets(robot_model, plan)
            except Unreachable:
                if k * GUARD_STEP >= GUARD_DEPTH - 1e-12:
                    raise
                continue
            vecs, lowered = v, k * GUARD_STEP
            break
    return ScheduledPlan(robot, commands, float(duration), t_b, counts, vecs, heights, spec, plan,
                         lowered, options, rise)


def segment_energy(sp: ScheduledPlan, record) -> list[dict]:
    """Per command, ``sum_tau2`` [N^2 m^2] over its steps (boundary to next boundary; the last
    to the end of the walk; the first from the walk's start) and per second of that span, from
    an episode record at the physics rate, weighted ``sim_dt / ctrl_dt`` like the episode's own
    term (:func:`zmpwalk.sim.measure.energy_terms`), so the segments add up to its ``sum_tau2``."""
    ctrl_dt = float(record.t[1] - record.t[0])
    tau2 = np.sum(record.tau_phys[record.n_prelude_steps:] ** 2, axis=1) * (record.sim_dt / ctrl_dt)
    t = np.arange(len(tau2)) * record.sim_dt
    edges = _segment_edges(sp)
    out = []
    for k, c in enumerate(sp.commands):
        m = (t >= edges[k] - 1e-9) & (t < edges[k + 1] - 1e-9)
        span = float(min(edges[k + 1], sp.duration) - edges[k])
        e = float(tau2[m].sum())
        out.append({"t": c.t, "step_length_m": c.step_length, "step_period_s": c.step_period,
                    "from_s": float(edges[k]), "steps": int(sp.steps[k]), "sum_tau2": e,
                    "sum_tau2_per_s": e / span if span > 0 else None})
    return out


def _segment_edges(sp: ScheduledPlan) -> np.ndarray:
    """Span edges [s] of the commands: the walk's start, each later command's boundary, inf."""
    return np.append(np.append(0.0, sp.boundaries[1:]), np.inf)


def segment_motion(sp: ScheduledPlan, record, robot=None) -> list[dict]:
    """Per command (the spans of :func:`segment_energy`): the torso's forward travel
    ``distance_m`` and the planned feet midpoint's ``commanded_distance_m`` [m] over the span
    (a fallen walk's record ends at the fall, so its last span is cut there), and the planned
    joint targets' peak speed over the motor's limit ``peak_target_speed_ratio`` [-] with its
    ``peak_target_speed_joint`` (:func:`zmpwalk.walking.speed.target_speed_report` on the span's
    control intervals; the first span includes the start, the last the stop)."""
    from zmpwalk.walking.speed import target_speed_report

    robot = get_robot(sp.robot) if robot is None else robot
    edges = _segment_edges(sp)
    s = record.plan.samples()
    mid = 0.5 * (s.left_pos[:, 0] + s.right_pos[:, 0])
    tg = record.targets
    t, x = record.t, record.torso_pos[:, 0]
    out = []
    for k in range(len(sp.commands)):
        lo, hi = edges[k] - 1e-9, edges[k + 1] + 1e-9  # both ends: the spans' travels add up
        i, j, n = (np.flatnonzero((times >= lo) & (times <= hi)) for times in (tg.t, t, s.t))
        rep = target_speed_report(robot, tg.t[i], tg.ctrl[i])
        out.append({
            "distance_m": float(x[j[-1]] - x[j[0]]) if len(j) > 1 else 0.0,
            "commanded_distance_m": float(mid[n[-1]] - mid[n[0]]) if len(n) > 1 else 0.0,
            "peak_target_speed_ratio": rep.peak_ratio, "peak_target_speed_joint": rep.joint,
        })
    return out


def run_schedule(robot: str, commands, duration: float, heights: str = "learned", model=None,
                 *, record: bool = True, gait: ScheduleGait | None = None,
                 feedback: bool = False, capture_step: bool = True, rise: str = "command",
                 pushes=(), mass_scale: float = 1.0, friction: float | None = None):
    """Plan and simulate the scheduled walk; returns ``(ScheduledPlan, EpisodeResult)``.

    ``gait`` and ``rise`` as in :func:`plan_schedule`. ``feedback``: walk closed loop with the balance
    feedback (:func:`zmpwalk.sim.feedback.simulate_feedback`, its capture-point stepping on with
    ``capture_step``); the default walks open loop (:func:`zmpwalk.sim.episode.simulate`). The
    balance references follow the scheduled plan sample by sample (footholds, ZMP, CoM and its
    height), so nothing in the controller assumes one speed. ``pushes``
    (:class:`~zmpwalk.sim.disturbance.Push`, times from the walk's start), ``mass_scale`` and
    ``friction`` disturb the simulated robot as in ``zmpwalk walk`` (the plan keeps the nominal
    robot); a disturbed open-loop walk runs on the same stepper without the controller.

    Raises:
        the errors of :func:`plan_schedule`, and Unreachable / Infeasible from the IK.
    """
    from zmpwalk.sim.episode import prepare_plan, simulate  # imports mujoco

    if capture_step and not feedback:
        capture_step = False
    sp = plan_schedule(robot, commands, duration, heights, model, gait=gait, rise=rise)
    last = sp.commands[-1]
    g = sp.gait
    spec = WalkSpec(robot, last.step_length, last.step_period, tuple(sp.heights[-1]),
                    sp.duration, foot_roll=g.foot_roll, motor_safe=g.motor_safe,
                    gait_params=g.gait_params)
    pushes = tuple(pushes)
    variant = mass_scale != 1.0 or friction is not None
    if variant:
        from zmpwalk.sim.disturbance import check_variant

        check_variant(mass_scale, friction)
    for q in pushes:
        if not 0.0 <= q.t < sp.duration:
            raise InvalidParameter(f"push time = {q.t:g} s is out of range; expected 0 <= T < "
                                   f"{sp.duration:g} s (the walk's duration)")
    prepared = prepare_plan(spec, sp.plan)
    if not (feedback or pushes or variant):
        return sp, simulate([prepared], record=record)[0]
    from zmpwalk.balance import BalanceGains
    from zmpwalk.sim.disturbance import model_variant
    from zmpwalk.sim.feedback import simulate_feedback

    gains = BalanceGains() if capture_step else BalanceGains(step=None)
    models = [model_variant(prepared.sm, mass_scale, friction)] if variant else None
    result = simulate_feedback([prepared], feedback=feedback, gains=gains, pushes=[pushes],
                               models=models, record=record, touch_average=True)[0]
    if result.status == "ok":
        if feedback:  # what the feedback used, as walk --json reports it
            result.terms["capture_step"] = bool(capture_step)
            result.terms["touch_average"] = True
        result.terms.update(mass_scale=float(mass_scale), friction=friction)
    return sp, result
