"""Where the learned heights save energy: per joint, and over step length and period.

For every finished scenario of a ``reproduce`` document, the learned walk and the fixed-height walk
at the learned offset C are walked again on the nominal model (as learned: open loop or with the
feedback) with their torque traces kept, and
the paper's cost ``sum tau^2`` is split per joint (:mod:`zmpwalk.report.per_joint`). The split of
each walk adds up to that walk's ``sum_tau2`` (checked: the record carries the relative mismatch,
which is round-off). The grid-wide table sums the joints over all scenarios, so it says which
joints carry the saving of the whole experiment; the step-length and period tables give the mean
reduction against the offset per row and per column of the grid, the two trends the paper's
single 25 % number folds together.
"""

from __future__ import annotations

from zmpwalk.errors import ZmpWalkError
from zmpwalk.pipeline.robustness import gait_specs, scenario_key, simulate_as_learned
from zmpwalk.report.per_joint import per_joint_comparison, per_joint_tau2
from zmpwalk.stats import mean_or_none
from zmpwalk.walking import WalkSpec


def _walk_per_joint(spec: WalkSpec, scenario: dict) -> tuple[dict[str, float], float] | None:
    from zmpwalk.sim.episode import prepare  # imports mujoco

    try:
        prep = prepare(spec)
    except ZmpWalkError:
        return None
    (res,) = simulate_as_learned(scenario, [prep], record=True)
    if res.status != "ok" or res.record is None:
        return None
    sm, rec = prep.sm, res.record
    names = [sm.model.actuator(i).name for i in range(sm.model.nu)]
    per = per_joint_tau2(rec.tau_phys, names, sm.sim_dt, sm.ctrl_dt, start=rec.n_prelude_steps)
    total = float(res.terms["sum_tau2"])
    return per, (abs(sum(per.values()) - total) / total if total else 0.0)


def savings(doc: dict) -> dict:
    """``{"scenarios": {key: {...}}, "grid": rows, "by_step_length": {...}, "by_period": {...}}``."""
    recs, sums_l, sums_f = {}, {}, {}
    for s in doc["scenarios"]:
        if s.get("status") != "ok" or not s.get("params") or s.get("fallen_fixed_offset"):
            continue
        specs = gait_specs(s)
        learned, fixed = _walk_per_joint(specs["learned"], s), _walk_per_joint(specs["offset"], s)
        if learned is None or fixed is None:
            continue
        recs[scenario_key(s)] = {"rows": per_joint_comparison(learned[0], fixed[0]),
                     "split_mismatch": max(learned[1], fixed[1])}
        for n in learned[0]:
            sums_l[n] = sums_l.get(n, 0.0) + learned[0][n]
            sums_f[n] = sums_f.get(n, 0.0) + fixed[0][n]
    ok = [s for s in doc["scenarios"] if s.get("status") == "ok"]

    def trend(field: str) -> dict[str, float | None]:
        vals = sorted({s[field] for s in ok})
        return {f"{v:g}": mean_or_none(s.get("reduction_vs_offset") for s in ok if s[field] == v)
                for v in vals}

    return {"scenarios": recs,
            "grid": per_joint_comparison(sums_l, sums_f) if sums_l else [],
            "by_step_length": trend("step_length_m"), "by_period": trend("step_period_s")}
