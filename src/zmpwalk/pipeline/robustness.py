"""Does a learned gait still walk, and still save energy, on walks it was not learned on?

CMA-ES scores every trial on one deterministic walk, so a learned height motion could exploit one
contact sequence of the nominal model. :func:`robustness` walks each learned gait of a
``reproduce`` document again ``n`` times under fresh seeded perturbations of the simulated model
(the speed-change experiment's own draw, :func:`zmpwalk.transition.perturb.draw`: torso mass and
inertia +-5 %, sole-floor friction 0.7-1.0; the switch jitter has no meaning at constant speed and
is unused), and the fixed-height walk at the learned offset under the *same* draws, so each pair
is compared under one perturbation. The plan and the IK stay the nominal robot's (a model error
the open-loop walk has to live with); a scenario learned with the balance feedback is walked with
it.

Per scenario it records how many of the ``n`` walks stay up and cover at least
:data:`~zmpwalk.learn.baselines.COVERED` of the commanded distance (the whole-grid issue's criterion), the smallest
distance ratio, and the sum-tau^2 reduction of learned against offset per draw (where both walk)
with its mean and range, and the coefficient of variation of each gait's ``sum_tau2`` over the draws
(how far one walk's score, which is what CMA-ES sees, can sit from the gait's mean). The draws depend only on ``seed`` and the scenario's place in the grid,
so the check is deterministic and does not depend on the order or the thread count.
"""

from __future__ import annotations

import numpy as np

from zmpwalk.errors import ZmpWalkError
from zmpwalk.learn.baselines import COVERED, covered_walk
from zmpwalk.stats import mean_or_none
from zmpwalk.walking import WalkSpec

#: Perturbed walks per learned gait (issue 11: "10 fresh perturbed walks").
N_WALKS = 10
#: Seed offset of the draws, apart from the CMA-ES seed's own stream.
SEED_OFFSET = 7919


def _walked(res) -> tuple[bool, float | None, float | None]:
    """(walked, distance ratio, sum_tau2) of one episode result (:func:`covered_walk`)."""
    if res.status != "ok":
        return False, None, None
    ok, ratio = covered_walk(res.status, res.terms)
    return ok, ratio, float(res.terms["sum_tau2"])


def gait_specs(scenario: dict) -> dict[str, WalkSpec]:
    """The learned walk of a finished scenario record and the fixed height at its offset C."""
    params = tuple(float(v) for v in scenario["params"].values())
    base = {"robot": scenario["robot"], "step_length": scenario["step_length_m"],
            "step_period": scenario["step_period_s"], "duration": scenario["duration_s"]}
    return {"learned": WalkSpec(height=params, **base),
            "offset": WalkSpec(height=(params[0],) + (0.0,) * (len(params) - 1), **base)}


def scenario_key(scenario: dict) -> str:
    """``L0.10_T0.6``: a scenario record's key in the robustness and savings documents."""
    return f"L{scenario['step_length_m']:.2f}_T{scenario['step_period_s']:.1f}"


def simulate_as_learned(scenario: dict, prepared, **kw):
    """Simulate ``prepared`` episodes as the scenario was learned: open loop, or with the default
    balance feedback where its record says ``feedback`` (keywords: ``models``, ``nthread``,
    ``record``)."""
    if scenario.get("feedback"):
        from zmpwalk.sim.feedback import simulate_feedback  # imports mujoco

        return simulate_feedback(prepared, feedback=True, **kw)
    from zmpwalk.sim.episode import simulate  # imports mujoco

    return simulate(prepared, **kw)


def scenario_robustness(scenario: dict, n: int, seed: int, nthread: int = 1) -> dict:
    """The perturbed re-walks of one finished scenario record (``results.json`` form), walked as
    it was learned (:func:`simulate_as_learned`)."""
    from zmpwalk.sim.episode import prepare  # imports mujoco
    from zmpwalk.sim.model import load_sim_model
    from zmpwalk.transition.perturb import draw, perturbed_model

    specs = gait_specs(scenario)
    draws = draw(n, seed)
    sm = load_sim_model(scenario["robot"])
    models = [perturbed_model(sm, p) for p in draws]
    out: dict = {"n": n, "seed": seed, "perturbations": [p.as_dict() for p in draws]}
    per: dict[str, list] = {}
    for tag, spec in specs.items():
        try:
            prep = prepare(spec)
        except ZmpWalkError as exc:
            out[tag] = {"walked": 0, "message": str(exc)}
            per[tag] = [(False, None, None)] * n
            continue
        per[tag] = [_walked(r) for r in simulate_as_learned(scenario, [prep] * n, nthread=nthread,
                                                             models=models)]
        ratios = [r for _, r, _ in per[tag] if r is not None]
        walked = [e for ok, _, e in per[tag] if ok]
        out[tag] = {"walked": sum(ok for ok, _, _ in per[tag]),
                    "min_distance_ratio": min(ratios) if ratios else None,
                    "sum_tau2": [e for _, _, e in per[tag]],
                    # spread of one gait's energy over the draws: what a single-walk score misses
                    "sum_tau2_cv": float(np.std(walked) / np.mean(walked)) if len(walked) > 1 else None}
    red = [1.0 - a[2] / b[2] for a, b in zip(per["learned"], per["offset"], strict=True)
           if a[0] and b[0] and b[2]]
    out["reduction_vs_offset"] = red
    out["mean_reduction_vs_offset"] = mean_or_none(red)
    out["min_reduction_vs_offset"] = min(red) if red else None
    out["max_reduction_vs_offset"] = max(red) if red else None
    return out


def robustness(doc: dict, n: int = N_WALKS, seed: int = 1, nthread: int = 1) -> dict:
    """Perturbed re-walks of every finished scenario of a ``reproduce`` document.

    Returns ``{"n", "covered", "scenarios": {key: record}, "summary"}``; each scenario's draws
    use seed ``seed + SEED_OFFSET + its index in the grid``.
    """
    recs = {}
    for i, s in enumerate(doc["scenarios"]):
        if s.get("status") != "ok" or not s.get("params"):
            continue
        recs[scenario_key(s)] = scenario_robustness(s, n, seed + SEED_OFFSET + i, nthread)
    all_learned = [r["learned"]["walked"] for r in recs.values()]
    return {
        "n": n, "covered": COVERED,
        "perturbation": "torso mass and inertia x U(0.95, 1.05), sole-floor friction U(0.7, 1.0)",
        "scenarios": recs,
        "summary": {
            "scenarios": len(recs),
            "learned_all_walked": sum(k == n for k in all_learned),
            "learned_walks": int(sum(all_learned)), "walks": n * len(recs),
            "offset_walks": int(sum(r["offset"]["walked"] for r in recs.values())),
            "mean_reduction_vs_offset": mean_or_none(
                r["mean_reduction_vs_offset"] for r in recs.values()),
        },
    }
