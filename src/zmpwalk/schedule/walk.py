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
shape, with the oscillators' frequencies re-seeded to the new period, from ``b_k``; its output,
faded in before the first step and out after the last landing, is the planner's height.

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
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from zmpwalk.errors import InvalidParameter, Unreachable
from zmpwalk.gait import FourierHeight, StepSequence, WalkPlan, build_timeline, plan_walk
from zmpwalk.generalize import load_model
from zmpwalk.generalize.height_model import GUARD_DEPTH, GUARD_STEP
from zmpwalk.robot import get_robot
from zmpwalk.schedule.parse import Command
from zmpwalk.validate import check_choice, check_range
from zmpwalk.walking import WalkSpec, fixed_height, joint_targets, robot_gait

#: Steps every command must get before the next one or the end of the walk [-].
MIN_STEPS = 2
HEIGHTS = ("learned", "fixed")


@dataclass(frozen=True)
class ScheduledPlan:
    """A planned scheduled walk.

    Attributes:
        robot: registry name. commands: the schedule. duration: walk length [s].
        boundaries: (K,) start of each command's first step [s]. steps: (K,) its step counts.
        heights: (K, 5) Fourier terms ``(C, b1, b2, a1, a2)`` [m] of each command.
        height_rule: ``"learned"`` or ``"fixed"``. model: the model spec used (learned only).
        plan: the planned walk. lowered_m: how much the reach guard lowered every C [m].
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


def command_heights(robot: str, commands, heights: str = "learned", model=None,
                    duration: float = 10.0) -> tuple[np.ndarray, str | None]:
    """``(K, 5)`` Fourier terms [m] of each command and the model spec (None for ``fixed``).

    Raises:
        OutsideSupport: a learned height asked for a speed outside the model's region.
    """
    check_choice("heights", heights, HEIGHTS)
    if heights == "fixed":
        return np.array([[fixed_height(robot, c.step_length, c.step_period), 0, 0, 0, 0]
                         for c in commands], float), None
    if model is None:
        model = load_model(robot)
    return np.array([model.predict(c.step_length, c.step_period, duration=duration)
                     for c in commands]), model.spec


def _boundaries(gait, seq: StepSequence, commands) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    starts = gait.first_step_time + np.concatenate([[0.0], np.cumsum([s.step_period
                                                                      for s in seq.steps])])
    n = len(seq.steps)
    first = np.array([min(int(np.searchsorted(starts, c.t - 1e-9)), n) for c in commands])
    first[0] = 0
    counts = np.diff(np.append(first, n))
    return first, np.minimum(starts[np.minimum(first, n)], starts[-1]), counts


def plan_schedule(robot: str, commands, duration: float, heights: str = "learned",
                  model=None, *, guard: bool = True) -> ScheduledPlan:
    """Plan the scheduled walk (see the module docstring).

    Raises:
        InvalidParameter: a command gets fewer than :data:`MIN_STEPS` steps, or one after the
            walk's end.
        OutsideSupport: a speed the learned heights do not support.
        Infeasible: from the planner.
        Unreachable: out of reach even with every C lowered by ``GUARD_DEPTH`` (or at all,
            with ``guard=False``: then the IK runs later, in ``prepare_plan``).
    """
    from zmpwalk.transition import command_change, cpg_source, faded  # imports mujoco

    commands = tuple(commands)
    if not commands:
        raise InvalidParameter("the schedule has no command; expected at least one")
    duration = check_range("duration", duration, 2.0, 120.0, "s")
    if commands[-1].t >= duration:
        raise InvalidParameter(
            f"the command at {commands[-1].t:g} s is not before the end of the walk at "
            f"{duration:g} s; expected every command time < duration")
    c0 = commands[0]
    gait = robot_gait(get_robot(robot), c0.step_length, c0.step_period)
    seq = StepSequence.from_schedule(gait, [c.as_row() for c in commands], duration)
    first, t_b, counts = _boundaries(gait, seq, commands)
    for k, (c, n) in enumerate(zip(commands, counts, strict=True)):
        if n < MIN_STEPS:
            nxt = (f"the command at {commands[k + 1].t:g} s" if k + 1 < len(commands)
                   else f"the walk stops (duration {duration:g} s)")
            raise InvalidParameter(
                f"the command at {c.t:g} s ({c.step_length:g} m, {c.step_period:g} s) gets {n} "
                f"step{'s' if n != 1 else ''} before {nxt}; expected at least {MIN_STEPS} "
                "(space the commands further apart or walk longer)")
    vecs, spec = command_heights(robot, commands, heights, model, duration)
    last_landing = build_timeline(seq, duration).footsteps[-1].t_land

    def planned(v: np.ndarray) -> WalkPlan:
        series = [FourierHeight.from_vector(v[0], c0.step_period, t0=gait.first_step_time)]
        for k in range(1, len(commands)):
            T = commands[k].step_period
            series.append(FourierHeight.from_vector(v[k], T, t0=t_b[k] - (first[k] % 2) * T))
        if len(commands) == 1:
            src = cpg_source(series[0], series[0], 0.0)[0]
        else:
            src = cpg_source(series[0], series[1], commands[1].t, t_boundary=t_b[1])[0]
        for k in range(2, len(commands)):
            command_change(src.cpg, series[k - 1], series[k], commands[k].t, t_b[k])
        height = faded(src, v[0][0], v[-1][0], gait.first_step_time, last_landing)
        return plan_walk(seq, height, duration)

    lowered = 0.0
    plan = planned(vecs)
    if guard:
        robot_model = get_robot(robot)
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
                         lowered)


def segment_energy(sp: ScheduledPlan, record) -> list[dict]:
    """Per command, ``sum_tau2`` [N^2 m^2] over its steps (boundary to next boundary; the last
    to the end of the walk; the first from the walk's start) and per second of that span, from
    an episode record at the physics rate, weighted ``sim_dt / ctrl_dt`` like the episode's own
    term (:func:`zmpwalk.sim.measure.energy_terms`), so the segments add up to its ``sum_tau2``."""
    ctrl_dt = float(record.t[1] - record.t[0])
    tau2 = np.sum(record.tau_phys[record.n_prelude_steps:] ** 2, axis=1) * (record.sim_dt / ctrl_dt)
    t = np.arange(len(tau2)) * record.sim_dt
    edges = np.append(np.append(0.0, sp.boundaries[1:]), np.inf)
    out = []
    for k, c in enumerate(sp.commands):
        m = (t >= edges[k] - 1e-9) & (t < edges[k + 1] - 1e-9)
        span = float(min(edges[k + 1], sp.duration) - edges[k])
        e = float(tau2[m].sum())
        out.append({"t": c.t, "step_length_m": c.step_length, "step_period_s": c.step_period,
                    "from_s": float(edges[k]), "steps": int(sp.steps[k]), "sum_tau2": e,
                    "sum_tau2_per_s": e / span if span > 0 else None})
    return out


def run_schedule(robot: str, commands, duration: float, heights: str = "learned", model=None,
                 *, record: bool = True):
    """Plan and simulate the scheduled walk; returns ``(ScheduledPlan, EpisodeResult)``.

    Raises:
        the errors of :func:`plan_schedule`, and Unreachable / Infeasible from the IK.
    """
    from zmpwalk.sim.episode import prepare_plan, simulate  # imports mujoco

    sp = plan_schedule(robot, commands, duration, heights, model)
    last = sp.commands[-1]
    spec = WalkSpec(robot, last.step_length, last.step_period, tuple(sp.heights[-1]),
                    sp.duration)
    return sp, simulate([prepare_plan(spec, sp.plan)], record=record)[0]
