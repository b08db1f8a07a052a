"""The experiment: one scenario (``zmpwalk learn``) or the paper's grid per robot (``reproduce``).

This is the top of the package: it runs ``learn`` (CMA-ES, baselines, re-evaluation), writes the
figures, video and report (``report``) and the generalisation step (``generalize``), and nothing
below imports it. Layout written under ``out``:

* :func:`learn_scenario`: ``out/results.json`` (one scenario), ``out/checkpoint.pkl``,
  ``out/figures/*.png``.
* :func:`reproduce`: per robot ``out/<robot>/results.json`` (with the perturbed re-walks of
  :mod:`zmpwalk.pipeline.robustness` and the per-joint savings of :mod:`zmpwalk.pipeline.savings`), ``out/<robot>/report.md``,
  ``out/<robot>/figures/*.png`` and one checkpoint per scenario in ``out/<robot>/checkpoints/``;
  with ``resume`` every scenario continues from its own checkpoint (a finished one is reused).

Every scenario uses the same seed, so ``zmpwalk learn --seed K`` on one scenario gives exactly the
record of that scenario in ``reproduce`` with the same seed and budget. (Before issue 14 these
were ``zmpwalk.learn.learn`` and ``zmpwalk.learn.reproduce``.)
"""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path

from zmpwalk.atomic import atomic_write_json
from zmpwalk.generalize.report import generalize_robot, package_data_dir
from zmpwalk.learn.cmaes import CmaConfig
from zmpwalk.learn.evaluators import MUJOCO
from zmpwalk.learn.executors import SerialExecutor
from zmpwalk.learn.grid import Scenario, paper_grid, quick_grid
from zmpwalk.learn.runs import document, run_scenarios
from zmpwalk.pipeline.robustness import N_WALKS, robustness
from zmpwalk.pipeline.savings import savings
from zmpwalk.report.figures import write_scenario_figures
from zmpwalk.report.markdown import write_report

QUICK_CONFIG = {"iterations": 2, "fixed_budget": 6}  #: budget overrides of ``reproduce --quick``
QUICK_ROBUSTNESS_WALKS = 3  #: perturbed re-walks per learned gait with ``--quick`` (10 without)


def learn_scenario(scenario: Scenario, config: CmaConfig, out, executor=None,
                   resume: bool = False, progress: bool | None = None,
                   figures: bool = True) -> dict:
    """Learn one scenario; writes ``out/results.json`` (+ figures); returns the document."""
    out = Path(out)
    executor = executor or SerialExecutor()
    runs, wall = run_scenarios([scenario], config, out, executor, resume, progress,
                               desc=scenario.key, checkpoint_names=["checkpoint.pkl"])
    doc = document(scenario.robot, config, runs, wall, executor)
    atomic_write_json(out / "results.json", doc)
    if figures:
        write_scenario_figures(doc["scenarios"][0], out / "figures")
    return doc


def reproduce(robot: str, out, config: CmaConfig | None = None, executor=None,
              resume: bool = False, quick: bool = False, progress: bool | None = None,
              report: bool = True, video: bool = True, generalize: bool = True,
              ship_tables: bool = False, heldout: bool = False) -> dict:
    """The paper's experiment for ``robot``: 12 scenarios (2 with ``quick``), results and report.

    ``heldout``: also run the generalisation's held-out CMA-ES (one 240-trial run per held-out
    speed, :data:`zmpwalk.generalize.heldout.HELDOUT_SPEEDS`: 8 per robot, 20 min for both robots
    on 2 workers, measured); off by default, the report says so."""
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
        from zmpwalk.report.video import pick_scenario, write_comparison_video  # imports mujoco

        pick = pick_scenario(doc["scenarios"])
        if pick is not None:
            scen, base = pick
            write_comparison_video(scen, base, out / "comparison.mp4")
            doc["video"] = {"file": "comparison.mp4", "step_length_m": scen["step_length_m"],
                            "step_period_s": scen["step_period_s"], "baseline": base}
    # issue 11: every learned gait on fresh perturbed walks; where the saving comes from. Both
    # re-walk the learned gaits in MuJoCo, which means nothing for a synthetic test landscape.
    evaluator = getattr(executor, "evaluator", MUJOCO)
    if evaluator == MUJOCO:
        doc["robustness"] = robustness(doc, n=QUICK_ROBUSTNESS_WALKS if quick else N_WALKS,
                                       seed=config.seed, nthread=min(4, os.cpu_count() or 1))
        doc["savings"] = savings(doc)
    else:
        doc["robustness"] = doc["savings"] = {"skipped": f"learned with evaluator {evaluator}"}
    atomic_write_json(out / "results.json", doc)
    extra: list[str] = []
    if generalize:  # issue 7: learned table, leave-one-out model choice, held-out speeds
        _, extra = generalize_robot(doc, out, config=config, executor=executor,
                                    data_dir=package_data_dir() if ship_tables else None,
                                    results_path=str(out / "results.json"), resume=resume,
                                    heldout=heldout)
    if report:
        write_report(doc, out, extra_lines=extra)
    return doc
