"""Leave-one-out cross-validation of the height models, on parameters and on the walk's energy.

For every model spec and every learned speed ``i``: fit the spec without row ``i``, predict the
Fourier terms at speed ``i`` and walk them 10 s in MuJoCo. The score of a spec is the energy of
those walks (``sum_tau2``, the learning cost) against the learned gait's own and against the
fixed-height rule at that speed, and how many of them fell. A corner of the grid left out is an
extrapolation (it is outside the hull of the others); it is scored like the rest, so the table is
a pessimistic view of interpolation inside the region.

Each walk is repeated at C + :data:`CV_OFFSETS` (five walks 0.1 mm apart) and its energy is their
mean, for the prediction, the learned gait and the rule alike: a single walk's energy jumps by up
to 18 % between parameter vectors 0.1 mm apart (contact events flip), which would decide the
comparison between two models whose predictions differ by hundredths of a millimetre. A row
counts as a fall when any of its five walks fell, or its nominal walk could not be planned; a
shifted walk the IK refuses (a joint limit within 0.2 mm) is counted apart (``unplannable``).

Parameter error is reported in millimetres (RMS over the five terms, and of C alone), of the
prediction as walked (after the reach guard of :mod:`zmpwalk.generalize.height_model`, which
each row says how far it lowered C: NaN when no lowering helped).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from zmpwalk.errors import InvalidParameter, Unreachable
from zmpwalk.generalize import height_model
from zmpwalk.generalize.height_model import MODEL_SPECS, fit_height_model, reach_guard
from zmpwalk.generalize.table import LearnedTable
from zmpwalk.stats import mean_or_none, median_or_none, ratio_or_none
from zmpwalk.walking import WalkSpec

#: A simpler spec (earlier in MODEL_SPECS) is kept unless a later one's median energy ratio to the
#: learned gaits is lower by more than this [-] (leave-one-out differences below 0.5 % are
#: within what one re-learning would change).
SELECT_MARGIN = 0.005


def loo_predictions(table: LearnedTable, specs=MODEL_SPECS, *, guard: bool = True,
                    duration: float = 10.0) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """``spec -> ((N, 5) predictions [m], (N,) C lowered by the reach guard [m])`` at each
    learned speed, fitted without it (region not checked: corners are extrapolated)."""
    out = {}
    for spec in specs:
        rows, lowered = [], []
        for i, (L, T) in enumerate(table.speeds):
            y = fit_height_model(table.without(i), spec).predict_unchecked(L, T)
            dz = 0.0
            if guard:
                try:
                    y, dz = reach_guard(table.robot, L, T, y, duration)
                except Unreachable:
                    dz = float("nan")  # walked as predicted: the episode reports the failure
            rows.append(y)
            lowered.append(dz)
        out[spec] = (np.array(rows), np.array(lowered))
    return out


#: C offsets [m] every walk is repeated at; its energy is the mean over them. Measured on
#: nao-rcss3d at (0.06 m, 0.4 s): two predictions 0.01 mm apart walked 21413 and 18174 N^2 m^2,
#: and C +-0.1/0.2 mm moves one walk between those two levels (a contact event flips), so a single
#: walk's energy is not a smooth function of the parameters; five walks 0.1 mm apart average it.
CV_OFFSETS = (-2e-4, -1e-4, 0.0, 1e-4, 2e-4)


def walk_jittered(specs, offsets=CV_OFFSETS, *, nthread: int = 2, feedback=None) -> list[dict]:
    """Walk every episode spec at C + each offset [m] (a None height = the fixed-height rule,
    made explicit); per spec: ``sum_tau2`` (mean over the walks that ran and stayed up, None if
    none), ``sum_tau2_nominal`` and ``fallen_nominal`` (the walk at offset 0, when it is one of
    them; a walk that cannot be planned counts as fallen), ``falls`` (walks that ran and fell),
    ``unplannable`` (offsets the planner or IK refused, e.g. a joint limit 0.2 mm away),
    ``walks``, ``fallen`` (a fall, or the nominal walk unplannable) and the first refusal's
    ``message``. ``feedback``: per spec, walk it with the balance feedback (default: none; a
    speed learned with the feedback, :attr:`LearnedTable.feedback`)."""
    from zmpwalk.sim.episode import run_episodes_by_mode  # imports mujoco

    specs = list(specs)
    flags = [False] * len(specs) if feedback is None else [bool(f) for f in feedback]
    if len(flags) != len(specs):
        raise InvalidParameter(f"{len(flags)} feedback flags for {len(specs)} specs; expected one each")
    expanded = []
    for sp in specs:
        base = (np.array(sp.height, float) if sp.height is not None else
                np.array([height_model.rule_height(sp.robot, sp.step_length, sp.step_period), 0, 0, 0, 0]))
        for dc in offsets:
            v = base.copy()
            v[0] += dc
            expanded.append(replace(sp, height=tuple(v)))
    m = len(offsets)
    res = run_episodes_by_mode(expanded, [f for f in flags for _ in range(m)], nthread=nthread)
    out = []
    for k in range(len(specs)):
        group = res[k * m:(k + 1) * m]
        ran = [r.status == "ok" for r in group]
        fell = [r.status == "ok" and bool(r.terms.get("fallen")) for r in group]
        bad = [not a or b for a, b in zip(ran, fell, strict=True)]
        up = [r.terms["sum_tau2"] for r, b in zip(group, bad, strict=True) if not b]
        i0 = list(offsets).index(0.0) if 0.0 in offsets else None
        rec = {"sum_tau2": float(np.mean(up)) if up else None,
               "sum_tau2_nominal": group[i0].terms.get("sum_tau2") if i0 is not None else None,
               "fallen_nominal": bad[i0] if i0 is not None else None,
               "falls": int(sum(fell)), "unplannable": int(m - sum(ran)), "walks": m,
               "fallen": any(fell) or (i0 is not None and bad[i0])}
        msgs = [r.message for r in group if r.status != "ok"]
        if msgs:
            rec["message"] = msgs[0][:200]
        out.append(rec)
    return out


@dataclass(frozen=True)
class LooResult:
    """Leave-one-out of one robot.

    Attributes:
        robot: registry name.
        rows: per spec and speed: ``spec, step_length_m, step_period_s, params`` (predicted),
            ``param_err_mm``, ``sum_tau2`` ..., ``learned_sum_tau2``, ``rule_sum_tau2``,
            ``ratio_learned``, ``ratio_rule``.
        summary: per spec: ``falls``, ``mean_ratio_learned``, ``median_ratio_learned``,
            ``max_ratio_learned``,
            ``mean_ratio_rule``, ``param_rms_mm``, ``C_rms_mm``.
        best: see :func:`select`.
    """

    robot: str
    rows: tuple[dict, ...]
    summary: dict
    best: str

    def as_dict(self) -> dict:
        return {"robot": self.robot, "best": self.best, "summary": self.summary,
                "rows": list(self.rows)}


def loo_energy(table: LearnedTable, specs=MODEL_SPECS, *, nthread: int = 2,
               duration: float = 10.0, guard: bool = True, offsets=CV_OFFSETS) -> LooResult:
    """Walk every spec's leave-one-out prediction at every learned speed (see the module doc),
    each at C + ``offsets`` (:data:`CV_OFFSETS`; ``(0.0,)`` for single walks).

    The learned gait and the fixed-height rule are walked the same way at each speed in the
    same batch, so every ratio compares like with like.
    """

    both = loo_predictions(table, specs, guard=guard, duration=duration)
    preds = {k: v[0] for k, v in both.items()}
    speeds = [(float(L), float(T)) for L, T in table.speeds]
    eps = [WalkSpec(table.robot, L, T, None, duration) for L, T in speeds]
    eps += [WalkSpec(table.robot, L, T, tuple(p), duration)
            for (L, T), p in zip(speeds, table.params, strict=True)]
    for spec in specs:
        eps += [WalkSpec(table.robot, L, T, tuple(p), duration)
                for (L, T), p in zip(speeds, preds[spec], strict=True)]
    res = walk_jittered(eps, offsets, nthread=nthread, feedback=table.feedback * (2 + len(specs)))
    n = len(speeds)
    rule, learned = res[:n], res[n:2 * n]
    rows, summary = [], {}
    for k, spec in enumerate(specs):
        walks = res[(2 + k) * n:(3 + k) * n]
        err = (preds[spec] - table.params) * 1e3
        spec_rows = []
        for i, w in enumerate(walks):
            ok = not w["fallen"]
            spec_rows.append({
                "spec": spec, "step_length_m": speeds[i][0], "step_period_s": speeds[i][1],
                "params": preds[spec][i].tolist(),
                "param_err_mm": float(np.sqrt(np.mean(err[i] ** 2))), "C_err_mm": float(err[i, 0]),
                "guard_lowered_mm": float(both[spec][1][i] * 1e3),
                **{k: v for k, v in w.items() if k not in ("walks", "fallen_nominal")},
                "learned_unplannable": learned[i]["unplannable"],
                "learned_sum_tau2": learned[i]["sum_tau2"],
                "learned_sum_tau2_nominal": learned[i]["sum_tau2_nominal"],
                "learned_fallen": learned[i]["fallen"],
                "rule_sum_tau2": rule[i]["sum_tau2"], "rule_fallen": rule[i]["fallen"],
                "ratio_learned": ratio_or_none(w["sum_tau2"], learned[i]["sum_tau2"]) if ok else None,
                "ratio_rule": (ratio_or_none(w["sum_tau2"], rule[i]["sum_tau2"])
                               if ok and not rule[i]["fallen"] else None),
            })
        rl = [r["ratio_learned"] for r in spec_rows]
        summary[spec] = {
            "falls": sum(bool(r["fallen"]) for r in spec_rows),
            "mean_ratio_learned": mean_or_none(rl),
            "median_ratio_learned": median_or_none(rl),
            "max_ratio_learned": max((x for x in rl if x is not None), default=None),
            "mean_ratio_rule": mean_or_none(r["ratio_rule"] for r in spec_rows),
            "cheaper_than_rule": sum(r["ratio_rule"] is not None and r["ratio_rule"] < 1
                                     for r in spec_rows),
            "rule_walked": sum(not r["rule_fallen"] for r in spec_rows),
            "guarded": int(np.sum(both[spec][1] != 0.0)),
            "unplannable_walks": sum(r["unplannable"] for r in spec_rows),
            "param_rms_mm": float(np.sqrt(np.mean(err ** 2))),
            "C_rms_mm": float(np.sqrt(np.mean(err[:, 0] ** 2))),
        }
        rows += spec_rows
    best = select({s: (summary[s]["falls"], summary[s]["median_ratio_learned"]) for s in specs})
    return LooResult(table.robot, tuple(rows), summary, best)


def select(scores: dict[str, tuple[int, float | None]]) -> str:
    """The spec to keep from ``spec -> (falls, median ratio to the learned gaits)``, in order
    of simplicity: among those with the fewest falls, the first whose ratio is within
    :data:`SELECT_MARGIN` of the lowest. (The median, not the mean: one walk whose contacts flip
    moves a mean of 8-16 walks by a percent.)"""
    fewest = min(f for f, _ in scores.values())
    cands = {s: (np.inf if m is None else m) for s, (f, m) in scores.items() if f == fewest}
    low = min(cands.values())
    return next(s for s, m in cands.items() if m <= low + SELECT_MARGIN)


def pooled_best(results: list[LooResult]) -> str:
    """:func:`select` over the walks of all robots together (one spec for every robot)."""
    scores = {}
    for spec in results[0].summary:
        rows = [r for res in results for r in res.rows if r["spec"] == spec]
        scores[spec] = (sum(bool(r["fallen"]) for r in rows),
                        median_or_none(r["ratio_learned"] for r in rows))
    return select(scores)
