"""How many scoring walks K make a learned gait's saving hold under model errors (issue 11)?

For each scenario and each K of ``--walks`` it learns the vertical CoM with CMA-ES (the paper's
budget by default: 8 x 30 = 240 trials, seed 1, the same for every K), each trial scored as the
mean over K walks (:mod:`zmpwalk.learn.score_walks`: the nominal walk and K - 1 perturbed ones,
seed ``seed + 104729``). Then each learned gait and the fixed height at its offset are walked
on ``--eval-walks`` fresh perturbed walks with the robustness check's seeds
(:func:`zmpwalk.pipeline.robustness.scenario_robustness`, seed ``1 + 7919 + the scenario's index
in the paper's grid``), disjoint from the scoring draws (checked and recorded).

Per (scenario, K) the JSON gives: the nominal saving (the nominal walk of the learned gait vs the
nominal walk of the fixed height at its offset, 1 - learned / offset), the perturbed savings
(mean, sample standard deviation, min, max over the walks where both stand), the falls and
short walks of both gaits, the coefficient of variation of the learned gait's sum tau^2 over the
draws, the learned parameters and the learning's wall time (with the 1-minute load average:
the machine is shared, so compare wall times only as ratios within one run). A summary per K
averages over the scenarios. The JSON is rewritten after each run, and every run checkpoints under
``--work``, so an interrupted benchmark resumes where it stopped.

Usage: ``python benchmarks/bench_score_walks.py --out docs/learning/score_walks.json
[--scenarios nao-v5:0.10:0.4,nao-v5:0.14:0.6] [--walks 1,3] [--iterations 30] [--workers 1]``
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time
from pathlib import Path

from zmpwalk.atomic import atomic_write_json
from zmpwalk.jsonsafe import json_safe
from zmpwalk.learn import CmaConfig, Scenario, make_executor
from zmpwalk.learn.grid import STEP_LENGTHS, STEP_PERIODS
from zmpwalk.learn.runs import run_scenarios
from zmpwalk.learn.score_walks import perturbations
from zmpwalk.perturbations import draw
from zmpwalk.pipeline.robustness import SEED_OFFSET, scenario_robustness

DEFAULT_SCENARIOS = "nao-v5:0.10:0.4,nao-v5:0.14:0.6,nao-rcss3d:0.10:0.6,nao-v5:0.10:0.6"


def _grid_index(L: float, T: float) -> int:
    """The scenario's index in the paper's grid (the robustness check's seed offset)."""
    return [(round(a, 6), round(b, 6)) for a in STEP_LENGTHS for b in STEP_PERIODS].index(
        (round(L, 6), round(T, 6)))


def _nominal(record: dict, key: str) -> float | None:
    """The nominal walk's sum tau^2 of the learned gait or the offset baseline."""
    if "score_walks" in record:
        return record["score_walks"][f"sum_tau2_{key}_nominal"]
    return record[f"sum_tau2_{key}"]


def measure(scenario: Scenario, k: int, args) -> dict:
    config = CmaConfig(popsize=args.popsize, iterations=args.iterations, seed=args.seed, score_walks=k)
    out = Path(args.work) / f"{scenario.key}_K{k}"
    load0 = os.getloadavg()[0]
    t0 = time.perf_counter()
    executor = make_executor(args.workers)  # a fresh result cache: K's wall time is its own
    try:
        runs, _ = run_scenarios([scenario], config, out, executor, resume=True, progress=False)
    finally:
        executor.close()
    wall = time.perf_counter() - t0
    rec = runs[0].result()
    row = {"robot": scenario.robot, "step_length_m": scenario.step_length,
           "step_period_s": scenario.step_period, "score_walks": k, "status": rec["status"],
           "message": rec["message"], "learn_wall_s": wall, "learn_wall_s_all_sessions": rec["wall_time_s"],
           "load_1min_start": load0, "episodes": rec["episodes"]}
    if rec["status"] != "ok":
        return row
    ln, on = _nominal(rec, "learned"), _nominal(rec, "fixed_offset")
    seed = args.seed + SEED_OFFSET + _grid_index(scenario.step_length, scenario.step_period)
    rob = scenario_robustness(rec, args.eval_walks, seed, nthread=1)
    red = rob["reduction_vs_offset"]
    row.update({
        "params": rec["params"], "fallen_learned_nominal": rec["fallen_learned"],
        "sum_tau2_learned_nominal": ln, "sum_tau2_offset_nominal": on,
        "nominal_saving_vs_offset": None if not (ln and on) or rec["fallen_fixed_offset"] else 1 - ln / on,
        "score_saving_vs_offset": rec["reduction_vs_offset"],
        "eval_seed": seed, "eval_walks": args.eval_walks,
        "perturbed_learned_walked": rob["learned"]["walked"],
        "perturbed_offset_walked": rob["offset"]["walked"],
        "perturbed_saving_mean": rob["mean_reduction_vs_offset"],
        "perturbed_saving_sd": statistics.stdev(red) if len(red) > 1 else None,
        "perturbed_saving_min": rob["min_reduction_vs_offset"],
        "perturbed_saving_max": rob["max_reduction_vs_offset"],
        "perturbed_saving_per_walk": red,
        "learned_sum_tau2_cv": rob["learned"]["sum_tau2_cv"],
        "learned_min_distance_ratio": rob["learned"]["min_distance_ratio"],
    })
    return row


def summarise(rows: list[dict], ks: list[int]) -> dict:
    out = {}
    for k in ks:
        ok = [r for r in rows if r["score_walks"] == k and r["status"] == "ok"]

        def mean(name, rows_=ok):
            vals = [r[name] for r in rows_ if r.get(name) is not None]
            return statistics.fmean(vals) if vals else None

        out[f"K{k}"] = {
            "scenarios": len(ok), "mean_nominal_saving": mean("nominal_saving_vs_offset"),
            "mean_perturbed_saving": mean("perturbed_saving_mean"),
            "worst_perturbed_saving_mean": min((r["perturbed_saving_mean"] for r in ok
                                                if r.get("perturbed_saving_mean") is not None), default=None),
            "learned_falls_or_short": sum(r["eval_walks"] - r["perturbed_learned_walked"] for r in ok),
            "walks": sum(r["eval_walks"] for r in ok),
            "learn_wall_s": sum(r["learn_wall_s"] for r in ok),
        }
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", default=DEFAULT_SCENARIOS, help="robot:L:T,...")
    ap.add_argument("--walks", default="1,3", help="the K values, e.g. 1,3,5")
    ap.add_argument("--iterations", type=int, default=30)
    ap.add_argument("--popsize", type=int, default=8)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--eval-walks", type=int, default=10)
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--work", default="out/bench_score_walks", help="checkpoints (resumable)")
    ap.add_argument("--out", default=None, help="also write the JSON here (after every run)")
    args = ap.parse_args()
    ks = [int(k) for k in args.walks.split(",")]
    scenarios = [Scenario(r, float(L), float(T)) for r, L, T in
                 (s.split(":") for s in args.scenarios.split(","))]
    scoring = {f"K{k}": [list(p) for p in perturbations(k, args.seed)] for k in ks}
    eval_draws = {s.key: [(p.torso_mass_ratio, p.friction) for p in draw(
        args.eval_walks, args.seed + SEED_OFFSET + _grid_index(s.step_length, s.step_period))]
        for s in scenarios}
    score_set = {tuple(p) for v in scoring.values() for p in v}
    disjoint = not any(p in score_set for v in eval_draws.values() for p in v)
    doc = {"budget": {"popsize": args.popsize, "iterations": args.iterations, "seed": args.seed},
           "statistic": "mean sum tau^2 over the K scoring walks (walk 0 nominal); a fall in any "
                        "walk is the fall penalty",
           "scoring_perturbations": scoring, "eval_perturbations": eval_draws,
           "eval_draws_disjoint_from_scoring": disjoint, "workers": args.workers,
           "cpu_count": os.cpu_count(), "rows": [], "summary": {}}
    for s in scenarios:  # every K of one scenario back to back: about one load for them
        for k in ks:
            doc["rows"].append(measure(s, k, args))
            doc["summary"] = summarise(doc["rows"], ks)
            if args.out:
                atomic_write_json(args.out, json_safe(doc))
    print(json.dumps(json_safe(doc), indent=1))


if __name__ == "__main__":
    main()
