"""Held-out speeds: the model's predicted heights against the fixed-height walk and against CMA-ES
run at that very speed.

At each off-grid speed inside the region, four 10 s walks are compared:

* ``predicted``: the height model's ``(C, b1, b2, a1, a2)`` (reach-guarded);
* ``rule``: the fixed-height rule (what ``zmpwalk walk --height fixed`` walks, and CMA-ES's start);
* ``fixed_at_C``: fixed height at the predicted offset C (the paper's baseline definition);
* ``cma``: CMA-ES run at that speed (:func:`zmpwalk.learn.runs.run_scenarios`, the budget
  of ``config``), its learned gait and its best fixed height over the search box.

The issue's test: ``predicted`` spends less than the fixed-height walk and at most 10 % more than
``cma`` (``ratio_cma <= 1.10``).
"""

from __future__ import annotations

from pathlib import Path

from zmpwalk.gait.height import FOURIER_TERMS as PARAM_NAMES
from zmpwalk.generalize.crossval import CV_OFFSETS, walk_jittered
from zmpwalk.generalize.height_model import HeightModel, reach_guard
from zmpwalk.learn.cmaes import CmaConfig
from zmpwalk.learn.executors import SerialExecutor
from zmpwalk.learn.grid import Scenario
from zmpwalk.learn.runs import run_scenarios
from zmpwalk.stats import mean_or_none, ratio_or_none
from zmpwalk.walking import WalkSpec

#: Off-grid speeds (step length [m], step period [s]) inside both robots' regions. The first five
#: lie inside the grid part both robots walked before the swing presets (steps <= 0.14 m, not
#: 0.14 m / 0.4 s); the last three in the part the presets opened (long steps, short periods:
#: (0.12, 0.45) and (0.15, 0.5) are outside the hull of those 15 cells, (0.16, 0.7) beyond 0.14 m),
#: each walked with a swing preset within the motors' speed limits (planned peak 0.87-0.98 x).
HELDOUT_SPEEDS = ((0.08, 0.5), (0.07, 0.65), (0.09, 0.75), (0.12, 0.7), (0.12, 0.8),
                  (0.12, 0.45), (0.15, 0.5), (0.16, 0.7))
#: Largest accepted cost of the predicted gait over CMA-ES's at the same speed [-].
CMA_TOLERANCE = 1.10


def run_cma(robot: str, speeds, out, config=None, executor=None, resume: bool = False) -> list[dict]:
    """CMA-ES at each speed, in lockstep; returns the scenario records (``results.json`` shape).

    Checkpoints go to ``out/checkpoints/<robot>_L<L>_T<T>.pkl`` (``resume`` reuses them).
    """
    scen = [Scenario(robot, L, T) for L, T in speeds]
    names = [f"checkpoints/{robot}_L{L:.3g}_T{T:.3g}.pkl" for L, T in speeds]
    runs, _ = run_scenarios(scen, config or CmaConfig(), Path(out), executor or SerialExecutor(),
                            resume, progress=False, desc=f"held-out {robot}", checkpoint_names=names)
    return [r.result() for r in runs]


def compare(model: HeightModel, cma: list[dict], *, nthread: int = 2, duration: float = 10.0,
            offsets=CV_OFFSETS) -> list[dict]:
    """One row per CMA-ES record (its speed): the walks of the module docstring.

    ``sum_tau2_<walk>`` and ``fallen_<walk>`` are the single walk as commanded (``cma``: the
    cost CMA-ES reached, from its record); ``mean_sum_tau2_<walk>`` the mean over C + ``offsets``
    (CMA-ES's learned gait walked again the same way), see :data:`CV_OFFSETS`.
    """

    robot = model.robot
    names = ("predicted", "rule", "fixed_at_C", "cma")
    rows, eps = [], []
    for rec in cma:
        L, T = float(rec["step_length_m"]), float(rec["step_period_s"])
        raw = model.predict(L, T, guard=False)
        pred, lowered = reach_guard(robot, L, T, raw, duration)
        ok = rec.get("status") == "ok"
        learned = tuple(rec["params"][n] for n in PARAM_NAMES) if ok else None
        rows.append({"step_length_m": L, "step_period_s": T, "model": model.spec,
                     "predicted": pred.tolist(), "guard_lowered_mm": lowered * 1e3,
                     "cma_status": rec.get("status"), "cma_message": rec.get("message", ""),
                     "cma_params": list(learned) if ok else None,
                     "cma_trials": rec.get("trials")})
        eps += [WalkSpec(robot, L, T, tuple(pred), duration),
                WalkSpec(robot, L, T, None, duration),
                WalkSpec(robot, L, T, (float(pred[0]), 0.0, 0.0, 0.0, 0.0), duration),
                WalkSpec(robot, L, T, learned if ok else tuple(pred), duration)]
    res = walk_jittered(eps, offsets, nthread=nthread,
                        feedback=[bool(rec.get("feedback")) for rec in cma for _ in range(4)])
    for k, (row, rec) in enumerate(zip(rows, cma, strict=True)):
        for name, r in zip(names, res[4 * k:4 * k + 4], strict=True):
            row[f"sum_tau2_{name}"] = r["sum_tau2_nominal"]
            row[f"fallen_{name}"] = bool(r["fallen_nominal"])
            row[f"mean_sum_tau2_{name}"] = r["sum_tau2"]
            row[f"falls_{name}"] = r["falls"]
        ok = row["cma_status"] == "ok"
        row["sum_tau2_cma"] = rec.get("sum_tau2_learned") if ok else None
        row["fallen_cma"] = bool(rec.get("fallen_learned")) if ok else True
        if not ok:
            row["mean_sum_tau2_cma"] = None
        row["sum_tau2_cma_best_fixed"] = rec.get("sum_tau2_best_fixed")
        walked = not row["fallen_predicted"]
        for base in ("rule", "fixed_at_C", "cma"):
            row[f"ratio_{base}"] = (ratio_or_none(row["sum_tau2_predicted"], row[f"sum_tau2_{base}"])
                                    if walked and not row[f"fallen_{base}"] else None)
            row[f"mean_ratio_{base}"] = ratio_or_none(row["mean_sum_tau2_predicted"],
                                               row[f"mean_sum_tau2_{base}"])
        row["ratio_cma_best_fixed"] = (ratio_or_none(row["sum_tau2_predicted"],
                                              row["sum_tau2_cma_best_fixed"]) if walked else None)
        fixed = [row[f"sum_tau2_{n}"] for n in ("rule", "fixed_at_C")
                 if not row[f"fallen_{n}"] and row[f"sum_tau2_{n}"] is not None]
        row["cheaper_than_fixed"] = bool(walked and fixed
                                         and all(row["sum_tau2_predicted"] < f for f in fixed))
        row["within_cma_tolerance"] = (row["ratio_cma"] is not None
                                       and row["ratio_cma"] <= CMA_TOLERANCE)
        rows[k] = row
    return rows


def summarize(rows: list[dict]) -> dict:
    """Counts of the issue's two tests and the mean ratios."""
    def mean(key):
        return mean_or_none(r[key] for r in rows)

    return {"speeds": len(rows),
            "predicted_fell": sum(r["fallen_predicted"] for r in rows),
            "cheaper_than_fixed": sum(bool(r["cheaper_than_fixed"]) for r in rows),
            "within_cma_tolerance": sum(bool(r["within_cma_tolerance"]) for r in rows),
            "mean_ratio_rule": mean("ratio_rule"), "mean_ratio_fixed_at_C": mean("ratio_fixed_at_C"),
            "mean_ratio_cma": mean("ratio_cma"),
            "mean_ratio_cma_5walks": mean("mean_ratio_cma"),
            "mean_ratio_rule_5walks": mean("mean_ratio_rule"), "cma_tolerance": CMA_TOLERANCE}
