"""Learning energy-efficient vertical CoM motions with CMA-ES (paper Sect. 4-5).

Pieces, each usable alone:

* :mod:`~zmpwalk.learn.bounds`: :class:`ParamSpace`, the normalised box of ``(C, b1, b2, a1, a2)``;
* :mod:`~zmpwalk.learn.objective`: :func:`trial_cost`, energy plus finite tiered penalties;
* :mod:`~zmpwalk.learn.cmaes`: :class:`CmaConfig`, :class:`CmaSearch` (pycma ask/tell);
* :mod:`~zmpwalk.learn.executors`: serial, local-process and Dask executors;
* :mod:`~zmpwalk.learn.scenario`: :class:`ScenarioRun`, one scenario's experiment (start, CMA-ES,
  baselines, re-evaluation) as batches; :mod:`~zmpwalk.learn.driver` steps runs in lockstep with
  atomic checkpoints;
* :mod:`~zmpwalk.learn.runs`: :func:`run_scenarios` opens and drives runs, :func:`document` is
  their ``results.json``.

The experiment built from these (one scenario with figures, the paper's grid with report, video
and generalisation) is :mod:`zmpwalk.pipeline`, above this package.

>>> from zmpwalk.learn import CmaConfig, Scenario, make_executor
>>> from zmpwalk.pipeline import learn_scenario
>>> # learn_scenario(Scenario("nao-v5", 0.10, 0.4), CmaConfig(seed=1), "out/learn", make_executor(2))
"""

from zmpwalk.learn.bounds import PARAM_NAMES, ParamSpace, space_for
from zmpwalk.learn.cmaes import CmaConfig, CmaSearch
from zmpwalk.learn.executors import DaskExecutor, ProcessExecutor, SerialExecutor, make_executor
from zmpwalk.learn.grid import Scenario, paper_grid, quick_grid
from zmpwalk.learn.objective import TrialCost, trial_cost
from zmpwalk.learn.runs import document, run_scenarios
from zmpwalk.learn.scenario import ScenarioRun

__all__ = [
    "PARAM_NAMES",
    "CmaConfig",
    "CmaSearch",
    "DaskExecutor",
    "ParamSpace",
    "ProcessExecutor",
    "Scenario",
    "ScenarioRun",
    "SerialExecutor",
    "TrialCost",
    "document",
    "make_executor",
    "paper_grid",
    "quick_grid",
    "run_scenarios",
    "space_for",
    "trial_cost",
]
