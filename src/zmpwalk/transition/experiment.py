"""The speed-change experiment (paper Sect. 5, Figs. 10-11): three methods, N perturbed trials.

A trial walks ``duration`` seconds at the first speed and is commanded the second at
``t_command = at + jitter``. The **footsteps change the same way in every method**:
:meth:`StepSequence.from_schedule` gives each step the command in force when the step starts, so
the first step of the new speed is the first step starting at or after ``t_command``; its start
``t_boundary`` (a lift-off) is *the step boundary*. Only the height differs:

* ``abrupt``: the Fourier height switches from the first speed's to the second's at
  ``t_command``, mid-step (the paper's Fig. 11);
* ``latched``: it switches at ``t_boundary``;
* ``cpg``: the CPG taught the first speed before the walk has its teaching signal switched at
  ``t_command``; its output is the height (Fig. 10), see :mod:`zmpwalk.transition.sources`.

The second speed's series is phase-locked to its own steps: time origin ``t_boundary`` (one stride
earlier when the boundary step swings the other foot than the walk's first step), so each series
meets its steps at the same phase as in a constant-speed walk. Heights come from
:mod:`zmpwalk.transition.heights`; perturbations from :mod:`zmpwalk.transition.perturb`; the
three methods of a trial share its perturbation. All 3 N episodes run in one ``mujoco.rollout``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from zmpwalk.cpg.modulation import PROGRAMME_SHARE
from zmpwalk.errors import InvalidParameter, Unreachable, ZmpWalkError
from zmpwalk.gait import FourierHeight, StepSequence, WalkPlan, build_timeline, plan_walk
from zmpwalk.gait.params import StepCommand
from zmpwalk.limits import EPISODE_DURATION, SEED, THREADS, TRIALS
from zmpwalk.robot import ROBOT_NAMES, get_robot
from zmpwalk.sim.episode import prepare_plan, simulate
from zmpwalk.sim.model import load_sim_model
from zmpwalk.stats import mean_or_none
from zmpwalk.transition import perturb
from zmpwalk.transition.heights import HeightTable, speed_height
from zmpwalk.transition.metrics import switch_metrics
from zmpwalk.transition.sources import (
    CPG_BLEND_DURATION,
    CPG_FLOOR_WIDTH,
    ONLINE_ETA_BIAS,
    FloorGuard,
    SwitchedFourier,
    cpg_source,
    faded,
    fourier_floor,
    learned_cpg,
)
from zmpwalk.validate import check_choice, check_int, check_range
from zmpwalk.walking import WalkSpec, robot_gait
from zmpwalk.walking.gait_setup import own_step_gait

METHODS = ("abrupt", "latched", "cpg")
#: Steps of the new speed the change must leave before the walk stops [-].
MIN_NEW_STEPS = 2


#: Episodes per simulation thread in one rollout call (progress granularity; results do not depend on it).
CHUNK_PER_THREAD = 4


@dataclass(frozen=True)
class TransitionSpec:
    """One experiment.

    Attributes:
        robot: ``"nao-v5"`` or ``"nao-rcss3d"``.
        before, after: ``(step_length [m], step_period [s])`` of the two speeds.
        at: nominal command time [s] from the start of the walk.
        trials: number of perturbed trials [-], >= 1.
        duration: walk length [s].
        seed: seed of the perturbations.
        table: learned heights ``{(L, T): (C, b1, b2, a1, a2)}`` [m]; missing speeds get the default.
        feedback: simulate with the balance feedback (:func:`zmpwalk.sim.feedback.simulate_feedback`,
            the robot's own sensors) instead of open loop; the same for every method.
        cpg_floor: keep the CPG's height at or above the lowest point of either speed's Fourier
            height (:class:`zmpwalk.transition.sources.FloorGuard`); changes only the ``cpg``
            method's numbers (False: the CPG's raw output, as before).
        cpg_program: program the CPG with the new speed's stored pattern at the first new step
            (:mod:`zmpwalk.cpg.programming`; False: the frequency re-seed alone, the learning
            rules re-learn the shape); changes only the ``cpg`` method's numbers.
    """

    robot: str
    before: tuple[float, float]
    after: tuple[float, float]
    at: float
    trials: int = 10
    duration: float = 10.0
    seed: int = 0
    table: HeightTable = field(default_factory=dict)
    feedback: bool = False
    cpg_floor: bool = True
    cpg_program: bool = True

    def __post_init__(self) -> None:
        check_choice("robot", self.robot, ROBOT_NAMES)
        for name in ("before", "after"):
            v = tuple(getattr(self, name))
            if len(v) != 2:
                raise InvalidParameter(
                    f"{name} has {len(v)} values; expected (step length [m], step period [s])")
            c = StepCommand(*v)
            object.__setattr__(self, name, (c.step_length, c.step_period))
        check_range("duration", self.duration, *EPISODE_DURATION, "s")
        check_range("at", self.at, 0.0, self.duration, "s")
        object.__setattr__(self, "trials", check_int("trials", self.trials, *TRIALS))
        object.__setattr__(self, "seed", check_int("seed", self.seed, *SEED))


def change_range(spec: TransitionSpec) -> tuple[float, float]:
    """Command times ``(lo, hi]`` [s] that leave a step of the first speed before the change and
    :data:`MIN_NEW_STEPS` of the second after it (the switch jitter not included)."""
    g = robot_gait(get_robot(spec.robot), *spec.before)
    g2 = robot_gait(get_robot(spec.robot), *spec.after)  # the new speed's own swing preset
    (_, T1), (_, T2) = spec.before, spec.after
    ss2 = (1.0 - g2.double_support_ratio) * T2
    latest = spec.duration - g.stop_shift_duration - g.stop_hold_duration - ss2 - MIN_NEW_STEPS * T2
    lo = g.first_step_time
    n = int(np.floor((latest - lo) / T1 + 1e-9))
    if n < 1:
        raise InvalidParameter(
            f"duration = {spec.duration:g} s is too short for a change from {spec.before} to "
            f"{spec.after}; expected room for a step of each speed")
    return lo, lo + n * T1


def check_change_time(spec: TransitionSpec) -> None:
    """Raise InvalidParameter when ``at`` +- the jitter leaves the walk (see :func:`change_range`)."""
    lo, hi = change_range(spec)
    j = perturb.SWITCH_JITTER
    if not (lo + j < spec.at <= hi - j):
        raise InvalidParameter(
            f"at = {spec.at:g} s is outside the walk; expected {lo + j:g} < at <= {hi - j:g} s "
            f"(a step of each speed around the change, {MIN_NEW_STEPS} after it, switch jitter "
            f"+-{j:g} s)")


@dataclass(frozen=True)
class TrialPlan:
    """A planned trial: ``plan`` of ``method`` with the change at ``t_command`` and the first new
    step at ``t_boundary`` [s]."""

    method: str
    trial: int
    perturbation: perturb.Perturbation
    t_command: float
    t_boundary: float
    plan: WalkPlan
    heights: tuple[FourierHeight, FourierHeight]


def _heights(spec: TransitionSpec) -> tuple[tuple[np.ndarray, str], tuple[np.ndarray, str]]:
    return (speed_height(spec.robot, *spec.before, spec.table),
            speed_height(spec.robot, *spec.after, spec.table))


def plan_trial(spec: TransitionSpec, method: str, trial: int = 0,
               p: perturb.Perturbation = perturb.NOMINAL) -> TrialPlan:
    """Plan one trial of ``method`` (raises the planner's Infeasible / InvalidParameter)."""
    check_choice("method", method, METHODS)
    (v1, _), (v2, _) = _heights(spec)
    (L1, T1), (L2, T2) = spec.before, spec.after
    robot = get_robot(spec.robot)
    gait = robot_gait(robot, L1, T1)
    own = own_step_gait(robot, gait, L2, T2)  # the new speed's swing preset, if not the first's
    t_cmd = spec.at + p.switch_jitter
    seq = StepSequence.from_schedule(gait, [(0.0, L1, T1), (t_cmd, L2, T2, own)], spec.duration)
    starts = gait.first_step_time + np.concatenate([[0.0], np.cumsum([s.step_period
                                                                      for s in seq.steps])])
    k_b = int(np.searchsorted(starts, t_cmd - 1e-9))
    new = StepCommand(L2, T2, own)
    if not 1 <= k_b <= len(seq.steps) - MIN_NEW_STEPS or seq.steps[k_b] != new:
        check_change_time(spec)
        raise InvalidParameter(
            f"the change at {t_cmd:g} s leaves fewer than {MIN_NEW_STEPS} steps of the new speed")
    t_b = float(starts[k_b])
    last_landing = build_timeline(seq, spec.duration).footsteps[-1].t_land
    f1 = FourierHeight.from_vector(v1, T1, t0=gait.first_step_time)
    f2 = FourierHeight.from_vector(v2, T2, t0=t_b - (k_b % 2) * T2)
    if method == "cpg":
        src = cpg_source(f1, f2, t_cmd, t_boundary=t_b, programmed=spec.cpg_program)[0]
        if spec.cpg_floor:
            src = FloorGuard(src, fourier_floor(f1, f2))
    else:
        src = SwitchedFourier(f1, f2, t_cmd if method == "abrupt" else t_b)
    height = faded(src, v1[0], v2[0], gait.first_step_time, last_landing)
    plan = plan_walk(seq, height, spec.duration)
    return TrialPlan(method, trial, p, t_cmd, t_b, plan, (f1, f2))


@dataclass(frozen=True)
class TransitionResult:
    """``doc``: the JSON document (see :func:`run_transition`); ``plans``: every trial's plan."""

    doc: dict
    plans: dict[str, list[TrialPlan]]


def _summary(outcomes: list[dict]) -> dict:
    walked = [o for o in outcomes if o["status"] == "ok" and not o["fallen"]]
    fell = [o for o in outcomes if o["fallen"]]
    unreachable = sum(o["status"] == "unreachable" for o in outcomes)
    return {
        "falls": len(fell),
        "unreachable": unreachable,
        "failures": len(outcomes) - len(walked),
        "sim_errors": sum(o["status"] not in ("ok", "unreachable") for o in outcomes),
        "peak_zdd": max(o["peak_zdd"] for o in outcomes),
        "peak_zdd_mean": mean_or_none(o["peak_zdd"] for o in outcomes),
        "peak_zdd_analytic": max(o["peak_zdd_analytic"] for o in outcomes),
        "max_dz_step_m": max(o["max_dz_step"] for o in outcomes),
        "max_dzd_step_m_s": max(o["max_dzd_step"] for o in outcomes),
        "mean_sum_tau2": mean_or_none(o["sum_tau2"] for o in outcomes),
        "mean_sum_tau2_walked": mean_or_none(o["sum_tau2"] for o in walked),
        "mean_joule_energy_J": mean_or_none(o["joule_energy_J"] for o in outcomes),
        "mean_time_to_fall_s": mean_or_none(o["time_to_fall_s"] for o in fell),
        "outcomes": outcomes,
    }


def _simulate(spec: TransitionSpec, prepared, nthread: int, models):
    if not prepared:
        return []
    if spec.feedback:
        from zmpwalk.sim.feedback import simulate_feedback

        return simulate_feedback(prepared, feedback=True, models=models, nthread=nthread)
    return simulate(prepared, nthread=nthread, models=models)


def run_transition(spec: TransitionSpec, *, nthread: int = 2,
                   methods: tuple[str, ...] = METHODS,
                   progress: bool | None = None) -> TransitionResult:
    """Plan, simulate and measure every trial of every method.

    Returns the document ``{"trials": N, "methods": {m: {"falls", "peak_zdd", ...}}, ...}``:
    per method the falls, the trials whose joint targets leave the reach or a joint range
    (``unreachable``: measured failures of those trials, not simulated), ``failures`` (every
    trial that did not walk: falls, unreachable, simulation errors), the largest ``peak_zdd`` over the trials (and its mean, see
    :mod:`zmpwalk.transition.metrics`), mean ``sum_tau2`` over all trials and over those that
    did not fall, mean Joule energy, mean time to fall over the trials that fell (None if none),
    and each trial's outcome.

    Raises:
        InvalidParameter: ``at`` outside the walk.
        ZmpWalkError: a trial's plan cannot be built (the message names method and trial); a
            trial whose IK leaves the reach or a joint range is a failed trial, not an error.

    ``progress`` draws a bar on stderr over planning and simulating the episodes (None: when
    stderr is a terminal, see :mod:`zmpwalk.progress`). The episodes are simulated in chunks of
    :data:`CHUNK_PER_THREAD` per thread (each episode is independent: chunking changes no number).
    """
    from zmpwalk import progress as progress_mod

    t0 = time.perf_counter()
    nthread = check_int("threads", nthread, *THREADS)
    check_change_time(spec)
    for m in methods:
        check_choice("method", m, METHODS)
    (v1, src1), (v2, src2) = _heights(spec)
    draws = perturb.draw(spec.trials, spec.seed)
    sm = load_sim_model(spec.robot)
    espec = WalkSpec(spec.robot, *spec.after, duration=spec.duration)
    plans: dict[str, list[TrialPlan]] = {m: [] for m in methods}
    prepared, models, keys, unreachable = [], [], [], {}
    n = len(methods) * len(draws)
    with progress_mod.bar(2 * n, desc="transition: plan", unit="episode", flag=progress) as bar:
        for m in methods:
            for k, p in enumerate(draws):
                try:
                    tp = plan_trial(spec, m, k, p)
                except ZmpWalkError as exc:
                    exc.args = (f"{m} trial {k}: {exc}", *exc.args[1:])
                    raise
                plans[m].append(tp)
                bar.update(1)
                try:
                    prepared.append(prepare_plan(espec, tp.plan))
                except Unreachable as exc:  # the trial's targets leave the reach or a joint range
                    unreachable[(m, k)] = f"{m} trial {k}: {exc}"
                    bar.update(1)  # nothing to simulate
                    continue
                models.append(perturb.perturbed_model(sm, p))
                keys.append((m, k))
        bar.set_description("transition: simulate")
        sims = []
        chunk = CHUNK_PER_THREAD * nthread
        for i in range(0, len(prepared), chunk):
            sims += _simulate(spec, prepared[i:i + chunk], nthread, models[i:i + chunk])
            bar.update(len(prepared[i:i + chunk]))
    results = dict(zip(keys, sims, strict=True))
    outcomes: dict[str, list[dict]] = {m: [] for m in methods}
    for m in methods:
        for k in range(len(draws)):
            tp = plans[m][k]
            res = results.get((m, k))
            terms = res.terms if res is not None else {}
            outcomes[m].append({
                "trial": k,
                "status": res.status if res is not None else "unreachable",
                "message": res.message if res is not None else unreachable[(m, k)],
                "switch_time_s": tp.t_command, "step_boundary_s": tp.t_boundary,
                **tp.perturbation.as_dict(),
                "fallen": bool(terms.get("fallen", False)),
                "time_to_fall_s": terms.get("time_to_fall_s") if terms.get("fallen") else None,
                "sum_tau2": terms.get("sum_tau2"),
                "joule_energy_J": terms.get("joule_energy_J"),
                "distance_m": terms.get("distance_m"),
                **switch_metrics(tp.plan, tp.t_command, tp.t_boundary),
            })
    learn = learned_cpg(plans[methods[0]][0].heights[0]) if "cpg" in methods else None
    doc = {
        "robot": spec.robot,
        "from": {"step_length_m": spec.before[0], "step_period_s": spec.before[1],
                 "height": v1.tolist(), "height_source": src1},
        "to": {"step_length_m": spec.after[0], "step_period_s": spec.after[1],
               "height": v2.tolist(), "height_source": src2},
        "at_s": spec.at, "duration_s": spec.duration, "seed": spec.seed,
        "feedback": spec.feedback,
        "trials": spec.trials,
        "perturbations": {"switch_jitter_s": perturb.SWITCH_JITTER,
                          "torso_mass_spread": perturb.MASS_SPREAD,
                          "friction_range": list(perturb.FRICTION_RANGE), "pushes": None},
        "cpg": None if learn is None else {
            "learn_converged": learn.converged, "learn_duration_s": learn.duration,
            "learn_final_error_m": learn.final_error, "online_eta_bias": ONLINE_ETA_BIAS,
            "blend_duration_s": CPG_BLEND_DURATION,
            "floor_m": (fourier_floor(*plans["cpg"][0].heights) if spec.cpg_floor else None),
            "floor_width_m": CPG_FLOOR_WIDTH if spec.cpg_floor else None,
            "programmed": spec.cpg_program,
            "programme_share": PROGRAMME_SHARE if spec.cpg_program else None},
        "methods": {m: _summary(outcomes[m]) for m in methods},
        "wall_s": time.perf_counter() - t0,
    }
    return TransitionResult(doc, plans)
