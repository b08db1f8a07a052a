"""Score each trial over K walks: the nominal walk and K - 1 seeded, slightly perturbed ones.

One nominal walk per trial lets CMA-ES tune the height motion to that walk's contact sequence:
under fresh model errors a learned gait saved 2.1 % against the fixed height at its offset where
the nominal walk said 5.2 % (nao-v5, :mod:`zmpwalk.pipeline.robustness`). With ``K > 1`` every
trial (the fixed-height start, the fixed-height search, every CMA-ES candidate, the final
re-evaluation and the offset baseline) is walked K times:

* walk 0 is the nominal walk, exactly the trial of ``K = 1`` (so ``K = 1`` is the single-walk
  learning of earlier versions, number for number);
* walks 1 .. K-1 use the model errors of :func:`zmpwalk.perturbations.draw` (torso mass and
  inertia x U(0.95, 1.05), sole-floor friction U(0.7, 1.0); the plan and the IK stay nominal),
  drawn with seed ``config.seed + SEED_OFFSET``. **Common random numbers**: the same K - 1 draws
  for every trial of the run, of every scenario, so that CMA-ES ranks candidates, and
  :meth:`~zmpwalk.learn.cmaes.CmaSearch.best` picks the best of all generations, under the same
  conditions (a per-generation draw would make the best-of-run a pick of the luckiest
  generation). ``draw`` is prefix-stable, so K = 3's walks are the first three of K = 5's.

The K results are merged into one (:func:`aggregate`) that the unchanged tiers of
:mod:`zmpwalk.learn.objective` score. **Statistic: the mean** of the energy terms over the K
walks; any walk that falls makes the trial a fall (the earliest fall's time, so the existing fall
penalty); any walk short of the distance makes it short (the shortest distance); a walk that
cannot be planned is the same for all K (the plan is nominal).
"""

from __future__ import annotations

import math

from zmpwalk.limits import SCORE_WALKS
from zmpwalk.perturbations import draw
from zmpwalk.validate import check_int

#: Seed offset of the scoring draws: apart from the robustness check's seeds (``seed + 7919 +
#: scenario index``) and the speed-change trials' (``seed``).
SEED_OFFSET = 104729
#: Terms averaged over the K walks.
MEAN_TERMS = ("sum_tau2", "joule_energy_J", "mech_work_J", "cot")


def check_walks(k) -> int:
    """K as an int in :data:`zmpwalk.limits.SCORE_WALKS`.

    Raises:
        InvalidParameter: naming the value and the range.
    """
    return check_int("score_walks", k, *SCORE_WALKS)


def perturbations(k: int, seed: int) -> list[tuple[float, float]]:
    """The K - 1 model errors ``(torso_mass_ratio, friction)`` of walks 1 .. K-1."""
    k = check_walks(k)
    return [(p.torso_mass_ratio, float(p.friction)) for p in draw(k - 1, int(seed) + SEED_OFFSET)]


def expand(trial: tuple, perts: list[tuple[float, float]]) -> list[tuple]:
    """The K evaluator trials of one trial: itself, then one per perturbation (its 6th element;
    a feedback trial's 7th stays)."""
    return [trial] + [tuple(trial)[:5] + (p,) + tuple(trial)[6:] for p in perts]


def _num(terms: dict, name: str) -> float | None:
    try:
        v = float(terms.get(name))
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def aggregate(results: list[dict]) -> dict:
    """One result (``{"status", "message", "terms"}``) of a trial's K walk results (see above).

    ``K = 1`` returns the single result unchanged. Otherwise the terms also carry
    ``score_walks`` (K) and ``sum_tau2_walks`` (each walk's ``sum_tau2``, None where it has
    none; walk 0 is the nominal one).
    """
    if len(results) == 1:
        return results[0]
    k = len(results)
    per = [_num(r.get("terms") or {}, "sum_tau2") if r.get("status") == "ok" else None
           for r in results]
    extra = {"score_walks": k, "sum_tau2_walks": per}
    bad = [(i, r) for i, r in enumerate(results) if r.get("status") != "ok"]
    if bad:
        i, r = bad[0]
        return {"status": r.get("status"), "message": f"scoring walk {i} of {k}: {r.get('message', '')}",
                "terms": dict(r.get("terms") or {}) | extra}
    terms = [dict(r.get("terms") or {}) for r in results]
    fell = [i for i, t in enumerate(terms) if t.get("fallen") is None or bool(t.get("fallen"))]
    if fell:
        i = min(fell, key=lambda j: (_num(terms[j], "time_to_fall_s") or 0.0, j))
        return {"status": "ok", "message": f"scoring walk {i} of {k} fell",
                "terms": terms[i] | extra}
    out = dict(terms[0])
    for name in MEAN_TERMS:
        vals = [_num(t, name) for t in terms]
        if name in out:
            out[name] = None if any(v is None for v in vals) else math.fsum(vals) / k
    dists = [_num(t, "distance_m") for t in terms]
    out["distance_m"] = None if any(d is None for d in dists) else min(dists)
    return {"status": "ok", "message": "", "terms": out | extra}
