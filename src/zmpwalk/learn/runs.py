"""Runs of scenarios and their ``results.json`` document: open (or resume), drive, summarise.

:func:`run_scenarios` opens one :class:`~zmpwalk.learn.scenario.ScenarioRun` per scenario (with
its search box, or a failed run when the walk has no fixed-height start), resumes each from its
checkpoint when asked, and drives them in lockstep; :func:`document` is the ``results.json`` of a
set of runs. Every scenario uses the same seed, so one scenario learned alone gives exactly its
record in the whole grid with the same seed and budget.

The experiment on top (learning one scenario with its figures, the paper's grid with baselines,
report, video and generalisation) is :mod:`zmpwalk.pipeline`; before issue 14 it was this module,
``zmpwalk.learn.reproduce``.
"""

from __future__ import annotations

import time
from dataclasses import replace
from pathlib import Path

from zmpwalk.errors import ZmpWalkError
from zmpwalk.learn.baselines import start_robustness, walking_start
from zmpwalk.learn.bounds import space_for
from zmpwalk.learn.cmaes import CmaConfig
from zmpwalk.learn.driver import Progress, drive, open_run
from zmpwalk.learn.grid import PAPER_MEAN_REDUCTION, Scenario
from zmpwalk.learn.objective import (
    DISTANCE_TOLERANCE,
    FAIL_FLOOR,
    FALL_FLOOR,
    SHORT_FLOOR,
    SOFT_KNEE,
)
from zmpwalk.learn.scenario import ScenarioRun
from zmpwalk.physics import physics_document
from zmpwalk.stats import mean_or_none

PENALTIES = {
    "unit": "S = energy term of the fixed-height start (rule height, zero amplitudes)",
    "walk": f"J, softly capped above {SOFT_KNEE:g} S below {2 * SOFT_KNEE:g} S",
    "short": f"{SHORT_FLOOR:g} S (1 + shortfall), covered if distance >= "
             f"{1 - DISTANCE_TOLERANCE:g} x commanded",
    "fallen": f"{FALL_FLOOR:g} S (1 + (T - t_fall) / T)",
    "no_walk": f"{FAIL_FLOOR:g} S (1 + r), r = normalised distance from the start (infeasible, "
               "unreachable, simulation error, malformed)",
}


def summary(scenarios: list[dict]) -> dict:
    """Means over the finished scenarios, beside the paper's headline."""
    ok = [s for s in scenarios if s.get("status") == "ok"]
    return {
        "scenarios_ok": len(ok), "scenarios": len(scenarios),
        "mean_reduction_vs_offset": mean_or_none(s.get("reduction_vs_offset") for s in ok),
        "mean_reduction_vs_best_fixed": mean_or_none(s.get("reduction_vs_best_fixed") for s in ok),
        "mean_reduction_vs_rule": mean_or_none(s.get("reduction_vs_rule") for s in ok),
        "mean_joule_reduction_vs_offset": mean_or_none(s.get("joule_reduction_vs_offset") for s in ok),
        "mean_joule_reduction_vs_best_fixed": mean_or_none(s.get("joule_reduction_vs_best_fixed") for s in ok),
        "learned_fallen": sum(bool(s.get("fallen_learned")) for s in ok),
        "paper_mean_reduction_vs_offset": PAPER_MEAN_REDUCTION,
    }


def document(robot: str, config: CmaConfig, runs, session_wall_s: float, executor) -> dict:
    """The ``results.json`` document of ``runs``; its ``physics`` is the MuJoCo integrator, step
    and substeps every trial ran with (:func:`zmpwalk.physics.physics_document`: the project's, or
    ``ZMPWALK_PHYSICS``'s; Dask workers started elsewhere must share the variable). A scenario
    walks open loop unless its record's ``feedback`` is true (:attr:`CmaConfig.feedback`): then
    every walk of it ran with the default balance feedback, its touch averaging included."""
    scenarios = [r.result() for r in runs]
    return {
        "physics": physics_document(),
        "robot": robot,
        "config": config.as_dict(),
        "bounds": {r.scenario.key: r.space.as_dict() for r in runs},
        "penalties": PENALTIES,
        "executor": executor.describe(),
        "wall_time_s": float(sum(r.wall_time_s for r in runs)),
        "session_wall_time_s": float(session_wall_s),
        "summary": summary(scenarios),
        "scenarios": scenarios,
    }


def _start(s: Scenario, config: CmaConfig, executor):
    """``(scenario, start, extra)``: the scenario in its feedback mode (:attr:`CmaConfig.feedback`),
    its fixed-height start and what its ``baseline_search`` record gets besides the start's scan.

    With ``"auto"`` a scenario is learned open loop only where its open-loop scan finds a height
    that stays up *and* that height walks all :data:`~zmpwalk.learn.baselines.ROBUST_WALKS`
    perturbed walks of :func:`~zmpwalk.learn.baselines.start_robustness` (``extra["robustness"]``);
    otherwise it is scanned again with the feedback and, when a height stays up there, learned with
    it (``extra["open_loop"]``: the open-loop scan). Where the feedback finds no height either,
    the open-loop start stays."""
    mode = getattr(config, "feedback", "auto")  # checkpoints of earlier versions: auto
    s = replace(s, feedback=(mode == "on"))
    start = walking_start(s.robot, s.step_length, s.step_period, s.duration, executor, s.feedback)
    if mode != "auto":
        return s, start, {}
    extra = {}
    if start.walks:
        extra["robustness"] = start_robustness(s, start.height, config.seed, executor)
        if extra["robustness"]["robust"]:
            return s, start, extra
    fb = replace(s, feedback=True)
    closed = walking_start(s.robot, s.step_length, s.step_period, s.duration, executor, True)
    if not closed.walks:
        return s, start, extra
    return fb, closed, {"open_loop": start.as_dict() | extra}


def run_scenarios(scenarios: list[Scenario], config: CmaConfig, out: Path, executor,
                  resume: bool = False, progress: bool | None = None, desc: str = "",
                  checkpoint_names=None) -> tuple[list, float]:
    """Open (or resume) and drive the runs of ``scenarios``; returns ``(runs, session wall [s])``.

    ``checkpoint_names`` are relative to ``out`` (default ``checkpoints/<scenario key>.pkl``).
    """
    t0 = time.perf_counter()
    names = checkpoint_names or [f"checkpoints/{s.key}.pkl" for s in scenarios]
    paths = [out / n for n in names]
    runs = []
    from zmpwalk import progress as bars

    # The baseline scans walk up to 20 fixed heights per scenario before CMA-ES starts.
    with bars.bar(len(scenarios), desc=f"{desc}: baseline heights".lstrip(": "), unit="scenario",
                  flag=progress) as scan_bar:
        for s, p in zip(scenarios, paths, strict=True):
            try:
                s, start, extra = _start(s, config, executor)
                space = space_for(s.robot, s.step_length, s.step_period, s.duration,
                                  start=start.height)
            except ZmpWalkError as exc:  # no fixed-height walk to start from: report, go on
                runs.append(ScenarioRun.failed(s, config, f"no start: {exc}"))
                scan_bar.update(1)
                continue
            run = open_run(ScenarioRun(s, config, space), p, resume)
            run.baseline_search = start.as_dict() | extra
            runs.append(run)
            scan_bar.update(1)
    paths = [None if not r.space_ok else p for r, p in zip(runs, paths, strict=True)]
    bar = Progress(runs, progress, desc)
    try:
        drive(runs, executor, paths, bar)
    finally:
        bar.close()
    return runs, time.perf_counter() - t0
