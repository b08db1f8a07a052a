"""Batch evaluators: a list of trials -> a list of plain result dicts, in the same order.

A **trial** is the tuple ``(robot, step_length [m], step_period [s], height, duration [s])`` with
``height`` = ``(C, b1, b2, a1, a2)`` [m] or ``None`` (the robot's fixed-height rule), optionally
followed by a model error ``(torso_mass_ratio, friction)`` or None (a perturbed scoring walk,
:mod:`zmpwalk.learn.score_walks`; the plan stays nominal) and by ``True`` for a walk with the
balance feedback (:attr:`zmpwalk.learn.grid.Scenario.feedback`); a **result**
is ``{"status": str, "message": str, "terms": dict}``, the fields of
:class:`zmpwalk.sim.episode.EpisodeResult`. Both are plain data so that they pickle small and
cheaply to worker processes and Dask workers.

Evaluators are named ``"module:function"`` so that a worker imports them itself:

* :data:`MUJOCO` (the default): builds :class:`~zmpwalk.walking.WalkSpec` objects and calls
  :func:`~zmpwalk.sim.episode.run_episodes` once per batch (one thread per worker), with early
  exit (:data:`EARLY_EXIT_S`): a trial that fell stops at the end of the second in which it fell
  (its cost depends only on the fall time, :mod:`zmpwalk.learn.objective`; its recorded energy
  and distance stop there). A trial out of reach never reaches the physics (the IK raises).
* :data:`FAKE`: a cheap, deterministic synthetic landscape with the same outcomes (falls, IK
  failures, short walks); for tests and for trying the machinery without MuJoCo.
* :data:`SLOW_FAKE`: the same with 20 ms per trial, so a test can kill a run mid-way.
"""

from __future__ import annotations

import functools
import importlib
import math
import time
from collections.abc import Callable, Sequence

from zmpwalk.errors import InvalidParameter, ZmpWalkError
from zmpwalk.walking import WalkSpec, fixed_height

Trial = tuple  # (robot, step_length, step_period, height | None, duration)
MUJOCO = "zmpwalk.learn.evaluators:mujoco_batch"
FAKE = "zmpwalk.learn.evaluators:fake_batch"
SLOW_FAKE = "zmpwalk.learn.evaluators:slow_fake_batch"
#: Walking speed [m/s] above which a :func:`fake_episode` falls open loop.
FAKE_OPEN_LOOP_SPEED = 0.4
#: Walking speeds [m/s] (open interval, none of the paper's grid) at which a :func:`fake_episode`
#: walked open loop with a model error of friction >= :data:`FAKE_FRAGILE_FRICTION` comes up short.
FAKE_FRAGILE_SPEEDS = (0.26, 0.28)
#: See :data:`FAKE_FRAGILE_SPEEDS`.
FAKE_FRAGILE_FRICTION = 0.9
#: Energy factor of a :func:`fake_episode` walked with the feedback.
FAKE_FEEDBACK_COST = 1.03
#: Chunk of the early exit of :func:`mujoco_batch` [s]: 200 control periods per rollout call.
EARLY_EXIT_S = 1.0


@functools.lru_cache(maxsize=16)
def resolve(name: str) -> Callable[[Sequence[Trial]], list[dict]]:
    """The batch function named ``"module:function"``."""
    module, sep, attr = name.partition(":")
    if not sep or not module or not attr:
        raise InvalidParameter(f"evaluator = {name!r} is not of the form 'module:function'")
    try:
        fn = getattr(importlib.import_module(module), attr)
    except (ImportError, AttributeError) as exc:
        raise InvalidParameter(f"evaluator = {name!r} cannot be imported ({exc})") from None
    if not callable(fn):
        raise InvalidParameter(f"evaluator = {name!r} is not callable")
    return fn


def run_batch(name: str, trials: Sequence[Trial]) -> list[dict]:
    """Evaluate ``trials`` with the evaluator ``name`` (the function executors ship to workers)."""
    out = resolve(name)(list(trials))
    if len(out) != len(trials):
        raise InvalidParameter(f"evaluator {name!r} returned {len(out)} results for {len(trials)} trials")
    return out


def with_feedback(trial: Trial) -> bool:
    """Whether ``trial`` is walked with the balance feedback (a true 7th element)."""
    return len(trial) > 6 and bool(trial[6])


def mujoco_batch(trials: Sequence[Trial]) -> list[dict]:
    """MuJoCo episodes for ``trials`` (:func:`~zmpwalk.sim.episode.run_episodes_by_mode`:
    one ``run_episodes`` call per mode, ``nthread=1``).

    Open-loop trials exit early (:data:`EARLY_EXIT_S`); trials with the feedback
    (:func:`run_episodes` ``feedback=True``) stop in the control period of their fall. A trial
    with a model error is walked on :func:`_perturbed_model` of it; equal plans (the K scoring
    walks of one trial) are planned and solved once.
    """
    from zmpwalk.sim.episode import run_episodes_by_mode

    specs = [
        WalkSpec(robot=t[0], step_length=t[1], step_period=t[2],
                 height=None if t[3] is None else tuple(float(v) for v in t[3]), duration=t[4])
        for t in trials
    ]
    models = None
    if any(len(t) > 5 and t[5] is not None for t in trials):
        models = [_perturbed_model(t[0], *map(float, t[5])) if len(t) > 5 and t[5] is not None
                  else None for t in trials]
    return [
        {"status": str(res.status), "message": str(res.message), "terms": _plain(res.terms)}
        for res in run_episodes_by_mode(specs, [with_feedback(t) for t in trials], nthread=1,
                                        early_exit_s=EARLY_EXIT_S, models=models)
    ]


@functools.lru_cache(maxsize=64)
def _perturbed_model(robot: str, torso_mass_ratio: float, friction: float):
    """The robot's model with one model error (cached: one run reuses its K - 1 draws)."""
    from zmpwalk.perturbations import Perturbation
    from zmpwalk.sim.model import load_sim_model
    from zmpwalk.sim.perturb import perturbed_model

    return perturbed_model(load_sim_model(robot),
                           Perturbation(torso_mass_ratio=torso_mass_ratio, friction=friction))


def _plain(terms) -> dict:
    out = {}
    for k, v in dict(terms or {}).items():
        if isinstance(v, bool) or v is None:
            out[k] = v
        else:
            try:
                out[k] = float(v)
            except (TypeError, ValueError):
                out[k] = str(v)
    return out


def _rule(robot: str, step_length: float, step_period: float, duration: float) -> float:
    return float(fixed_height(robot, step_length, step_period, duration))


def fake_episode(trial: Trial) -> dict:
    """A synthetic episode: a smooth bowl with a fall region, an IK limit and a short-walk region.

    With the rule height ``R`` (:func:`zmpwalk.walking.fixed_height`, the learning start): the energy is lowest at ``C = R - 12 mm``, ``b2 = -4 mm``,
    ``a1 = 3 mm`` (about 30 % below the start), the robot falls when ``C < R - 35 mm`` (earlier the
    lower), the IK fails when the peak height exceeds ``R + 12 mm``, and the walk comes up short
    when ``|b1| > 12 mm``. Open loop, a walk faster than :data:`FAKE_OPEN_LOOP_SPEED` (the grid's
    0.18 m / 0.4 s) falls at 3 s at every height; with the feedback (a true 7th element) it
    walks, and every walk with the feedback costs :data:`FAKE_FEEDBACK_COST` more. Open loop at the
    speeds of :data:`FAKE_FRAGILE_SPEEDS` (0.12 m / 0.45 s) a walk with a model error of high
    friction comes up short (0.9 of the distance): the nominal walk walks, the perturbed ones do
    not all (``--feedback auto``'s robustness test of the start).
    """
    robot, step_length, step_period, height, duration = trial[:5]
    lo, hi = FAKE_FRAGILE_SPEEDS
    try:
        rule = _rule(robot, float(step_length), float(step_period), float(duration))
    except ZmpWalkError as exc:
        return {"status": "infeasible", "message": f"fake: {exc}", "terms": {}}
    C, b1, b2, a1, a2 = (rule, 0.0, 0.0, 0.0, 0.0) if height is None else map(float, height)
    d_cmd = float(step_length) * duration / float(step_period) * 0.8
    if C + abs(b1) + abs(b2) + abs(a1) + abs(a2) > rule + 0.012:
        return {"status": "unreachable", "message": "fake: leg out of reach", "terms": {}}
    scale = 100.0 * (1.0 + 4.0 * step_length) / step_period
    e = scale * (1.0 + 2.0e3 * (C - rule + 0.012) ** 2 + 4.0e3 * ((b2 + 0.004) ** 2 + (a1 - 0.003) ** 2
                                                               + b1**2 + a2**2) - 0.29)
    terms = {
        "sum_tau2": e, "joule_energy_J": 0.05 * e + 2.0 * abs(a2) * scale, "mech_work_J": 0.01 * e,
        "distance_m": d_cmd, "commanded_distance_m": d_cmd, "fallen": False,
        "time_to_fall_s": duration, "zmp_rms_error_m": 0.005, "tracking_rms_rad": 0.01,
    }
    fragile = False
    if len(trial) > 5 and trial[5] is not None:  # a model error: a heavier torso costs, and
        mass, friction = map(float, trial[5])  # low friction makes low walks fall earlier
        fragile = friction >= FAKE_FRAGILE_FRICTION
        for k in ("sum_tau2", "joule_energy_J", "mech_work_J"):
            terms[k] *= 1.0 + 4.0 * (mass - 1.0) + 0.1 * (1.0 - friction) * 1e3 * (rule - C)
        rule += 0.02 * (1.0 - friction)
    feedback = with_feedback(trial)
    if feedback:
        for k in ("sum_tau2", "joule_energy_J", "mech_work_J"):
            terms[k] *= FAKE_FEEDBACK_COST
    terms["cot"] = terms["joule_energy_J"] / (5.0 * 9.81 * d_cmd) if d_cmd > 0 else math.inf
    if not feedback and float(step_length) / float(step_period) > FAKE_OPEN_LOOP_SPEED:
        terms.update(fallen=True, time_to_fall_s=3.0, sum_tau2=terms["sum_tau2"] * 0.3)
    elif C < rule - 0.035:
        t_fall = max(0.0, duration * (1.0 - (rule - 0.035 - C) / 0.005))
        terms.update(fallen=True, time_to_fall_s=t_fall, sum_tau2=e * t_fall / duration)
    elif abs(b1) > 0.012:
        terms["distance_m"] = d_cmd * 0.5
    elif fragile and not feedback and lo < float(step_length) / float(step_period) < hi:
        terms["distance_m"] = d_cmd * 0.9
    return {"status": "ok", "message": "", "terms": terms}


def fake_batch(trials: Sequence[Trial]) -> list[dict]:
    """:func:`fake_episode` for each trial."""
    return [fake_episode(t) for t in trials]


def slow_fake_batch(trials: Sequence[Trial]) -> list[dict]:
    """:func:`fake_batch` taking 20 ms per trial."""
    time.sleep(0.02 * len(trials))
    return fake_batch(trials)
