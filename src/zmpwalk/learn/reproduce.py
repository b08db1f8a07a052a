"""Orchestration: one scenario (``zmpwalk learn``) or the paper's grid per robot (``reproduce``).

Layout written under ``out``:

* ``learn``: ``out/results.json`` (one scenario), ``out/checkpoint.pkl``, ``out/figures/*.png``.
* ``reproduce``: per robot ``out/<robot>/results.json``, ``out/<robot>/report.md``,
  ``out/<robot>/figures/*.png`` and one checkpoint per scenario in ``out/<robot>/checkpoints/``;
  with ``resume`` every scenario continues from its own checkpoint (a finished one is reused).

Every scenario uses the same seed, so ``zmpwalk learn --seed K`` on one scenario gives exactly the
record of that scenario in ``reproduce`` with the same seed and budget.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from zmpwalk.errors import ZmpWalkError
from zmpwalk.learn.bounds import space_for
from zmpwalk.learn.checkpoint import atomic_write_json
from zmpwalk.learn.cmaes import CmaConfig
from zmpwalk.learn.driver import Progress, drive, open_run
from zmpwalk.learn.executors import SerialExecutor
from zmpwalk.learn.grid import PAPER_MEAN_REDUCTION, Scenario, paper_grid, quick_grid
from zmpwalk.learn.objective import (
    DISTANCE_TOLERANCE,
    FAIL_FLOOR,
    FALL_FLOOR,
    SHORT_FLOOR,
    SOFT_KNEE,
)

QUICK_CONFIG = {"iterations": 2, "fixed_budget": 6}  #: budget overrides of ``reproduce --quick``

PENALTIES = {
    "unit": "S = energy term of the fixed-height start (rule height, zero amplitudes)",
    "walk": f"J, softly capped above {SOFT_KNEE:g} S below {2 * SOFT_KNEE:g} S",
    "short": f"{SHORT_FLOOR:g} S (1 + shortfall), covered if distance >= "
             f"{1 - DISTANCE_TOLERANCE:g} x commanded",
    "fallen": f"{FALL_FLOOR:g} S (1 + (T - t_fall) / T)",
    "no_walk": f"{FAIL_FLOOR:g} S (1 + r), r = normalised distance from the start (infeasible, "
               "unreachable, simulation error, malformed)",
}


def _mean(values) -> float | None:
    v = [float(x) for x in values if x is not None]
    return float(np.mean(v)) if v else None


def summary(scenarios: list[dict]) -> dict:
    """Means over the finished scenarios, beside the paper's headline."""
    ok = [s for s in scenarios if s.get("status") == "ok"]
    return {
        "scenarios_ok": len(ok), "scenarios": len(scenarios),
        "mean_reduction_vs_offset": _mean(s.get("reduction_vs_offset") for s in ok),
        "mean_reduction_vs_best_fixed": _mean(s.get("reduction_vs_best_fixed") for s in ok),
        "mean_reduction_vs_rule": _mean(s.get("reduction_vs_rule") for s in ok),
        "mean_joule_reduction_vs_offset": _mean(s.get("joule_reduction_vs_offset") for s in ok),
        "mean_joule_reduction_vs_best_fixed": _mean(s.get("joule_reduction_vs_best_fixed") for s in ok),
        "learned_fallen": sum(bool(s.get("fallen_learned")) for s in ok),
        "paper_mean_reduction_vs_offset": PAPER_MEAN_REDUCTION,
    }


def document(robot: str, config: CmaConfig, runs, session_wall_s: float, executor) -> dict:
    """The ``results.json`` document of ``runs``."""
    scenarios = [r.result() for r in runs]
    return {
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


def run_scenarios(scenarios: list[Scenario], config: CmaConfig, out: Path, executor,
                  resume: bool = False, progress: bool | None = None, desc: str = "",
                  checkpoint_names=None) -> tuple[list, float]:
    """Open (or resume) and drive the runs of ``scenarios``; returns ``(runs, session wall [s])``."""
    from zmpwalk.learn.scenario import ScenarioRun

    t0 = time.perf_counter()
    names = checkpoint_names or [f"checkpoints/{s.key}.pkl" for s in scenarios]
    paths = [out / n for n in names]
    runs = []
    for s, p in zip(scenarios, paths, strict=True):
        try:
            space = space_for(s.robot, s.step_length, s.step_period, s.duration)
        except ZmpWalkError as exc:  # no fixed-height walk to start from: report, go on
            runs.append(ScenarioRun.failed(s, config, f"no start: {exc}"))
            continue
        runs.append(open_run(ScenarioRun(s, config, space), p, resume))
    paths = [None if not r.space_ok else p for r, p in zip(runs, paths, strict=True)]
    bar = Progress(runs, progress, desc)
    try:
        drive(runs, executor, paths, bar)
    finally:
        bar.close()
    return runs, time.perf_counter() - t0


def learn(scenario: Scenario, config: CmaConfig, out, executor=None, resume: bool = False,
          progress: bool | None = None, figures: bool = True) -> dict:
    """Learn one scenario; writes ``out/results.json`` (+ figures); returns the document."""
    out = Path(out)
    executor = executor or SerialExecutor()
    runs, wall = run_scenarios([scenario], config, out, executor, resume, progress,
                               desc=scenario.key, checkpoint_names=["checkpoint.pkl"])
    doc = document(scenario.robot, config, runs, wall, executor)
    atomic_write_json(out / "results.json", doc)
    if figures:
        from zmpwalk.report.figures import write_scenario_figures

        write_scenario_figures(doc["scenarios"][0], out / "figures")
    return doc


def reproduce(robot: str, out, config: CmaConfig | None = None, executor=None,
              resume: bool = False, quick: bool = False, progress: bool | None = None,
              report: bool = True, video: bool = True, generalize: bool = True,
              ship_tables: bool = False) -> dict:
    """The paper's experiment for ``robot``: 12 scenarios (2 with ``quick``), results and report."""
    from dataclasses import replace

    out = Path(out) / robot
    config = config or CmaConfig()
    if quick:
        config = replace(config, **QUICK_CONFIG)
    executor = executor or SerialExecutor()
    grid = quick_grid(robot) if quick else paper_grid(robot)
    runs, wall = run_scenarios(grid, config, out, executor, resume, progress, desc=robot)
    doc = document(robot, config, runs, wall, executor)
    doc["quick"] = bool(quick)
    if report and video and not quick:  # rendering two 10 s walks takes ~1 min on llvmpipe
        from zmpwalk.report.video import pick_scenario, write_comparison_video

        pick = pick_scenario(doc["scenarios"])
        if pick is not None:
            scen, base = pick
            write_comparison_video(scen, base, out / "comparison.mp4")
            doc["video"] = {"file": "comparison.mp4", "step_length_m": scen["step_length_m"],
                            "step_period_s": scen["step_period_s"], "baseline": base}
    atomic_write_json(out / "results.json", doc)
    extra: list[str] = []
    if generalize:  # issue 7: learned table, leave-one-out model choice, held-out speeds
        from zmpwalk.generalize.report import generalize_robot, package_data_dir

        _, extra = generalize_robot(doc, out, config=config, executor=executor,
                                    data_dir=package_data_dir() if ship_tables else None,
                                    results_path=str(out / "results.json"), resume=resume)
    if report:
        from zmpwalk.report.markdown import write_report

        write_report(doc, out, extra_lines=extra)
    return doc
