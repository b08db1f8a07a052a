"""Fixed-height baselines: the learning start, the walk at the learned offset C, the best fixed height.

The start (:func:`walking_start`) is the baseline height: the reach rule lowered in 2 mm steps
until the walk stays up (issue 10); it is the top of the box's C range and of the search below.

The best fixed height minimises the same objective over ``C`` alone (all amplitudes 0) on
``[C_rule - below, C_rule]`` with ``fixed_budget`` episodes (12 by default) in **two parallel
rounds** instead of a sequential golden-section search, whose 12 serial episodes would idle all
but one worker:

1. a uniform grid of ``n1 = budget // 2`` heights from ``C_rule - below`` up to ``C_rule``, the
   top one being the learning start itself (8 mm apart with the defaults);
2. ``n2 = budget - n1`` heights around round 1's best, at ``+-k h / (n2 // 2 + 1)``,
   ``k = 1..n2 // 2``, with ``h`` the grid spacing (+-2, 4, 6 mm by default), clipped to the range.

Heights above the rule are not searched: by the rule's definition a fixed height more than a
couple of millimetres higher leaves the legs' reach (see :mod:`zmpwalk.learn.bounds`). The
learned offset is a fixed height too, so it takes part in the minimum: the best fixed height is
never worse than the paper's baseline or the start. Resolution 2 mm: a unimodal cost with
curvature ``k`` [cost/m^2] is then within ``k (1 mm)^2 / 2`` of its optimum.

:func:`start_robustness` walks the start again under :data:`ROBUST_WALKS` seeded model errors:
``--feedback auto`` learns a scenario open loop only where its open-loop start walks all of them
(:func:`zmpwalk.learn.runs.run_scenarios`).
"""

from __future__ import annotations

import numpy as np

from zmpwalk.learn.bounds import ParamSpace
from zmpwalk.walking.baseline_scan import BaselineHeight, scan_baseline


def walking_start(robot: str, step_length: float, step_period: float, duration: float,
                  executor, feedback: bool = False) -> BaselineHeight:
    """The learning start and top of the fixed-height search: the baseline height of the walk
    (:mod:`zmpwalk.walking.baseline_scan`: the highest 2 mm step at or below the reach rule whose
    walk stays up), each batch of heights evaluated by ``executor`` (the scenario's own
    evaluator, so learning and its baseline walk the same episodes).

    Raises:
        Infeasible: the walk has no reach rule.

    ``feedback``: the walks of the scan run with the balance feedback (the scenario's mode).
    """
    from zmpwalk.learn.grid import Scenario
    from zmpwalk.walking import fixed_height

    rule = float(fixed_height(robot, float(step_length), float(step_period), float(duration)))
    scenario = Scenario(robot, step_length, step_period, duration, feedback)

    def stays_up(heights):
        trials = [scenario.trial(fixed(h)) for h in heights]
        return [r["status"] == "ok" and not r["terms"].get("fallen", True)
                for r in executor.evaluate(trials)]

    return scan_baseline(rule, stays_up)


#: Perturbed walks of the open-loop start that ``--feedback auto`` asks to walk, all of them, before
#: it learns a scenario open loop (issue 11: a learned gait must walk 10 fresh perturbed walks; a
#: learned gait moves towards the cliff the energy lies at, so the start is asked for more).
#: Measured with seed 1 on 20: every open-loop start of both grids walked 20 of 20 (the shortest
#: 0.977 of its distance) but two: nao-v5 0.18 m / 0.4 s with ``toe`` 16 (its first 10 walked all;
#: learned open loop, its gait walked 1 of 10 re-walks) and nao-rcss3d 0.06 m / 0.4 s 17 (0.927).
ROBUST_WALKS = 20
#: Seed offset of those draws, apart from the scoring walks' (``seed + 104729``) and the
#: robustness check's (``seed + 7919 + scenario index``): the same 20 draws for every scenario.
ROBUST_SEED_OFFSET = 1299709
#: A perturbed walk counts when it stays up and covers this share of the commanded distance (the
#: whole-grid issue's criterion; :mod:`zmpwalk.pipeline.robustness` judges its re-walks with it too).
COVERED = 0.95


def covered_walk(status: str, terms: dict) -> tuple[bool, float | None]:
    """``(walked, distance ratio)`` of one walk's result: ``walked`` when its ``status`` is ok, it
    did not fall and it covered :data:`COVERED` of the commanded distance; the ratio is None when
    the walk failed or nothing was commanded."""
    d_cmd = float(terms.get("commanded_distance_m") or 0.0)
    ratio = float(terms["distance_m"]) / d_cmd if status == "ok" and d_cmd > 0 else None
    return (ratio is not None and not terms.get("fallen", True) and ratio >= COVERED), ratio


def start_robustness(scenario, height: float, seed: int, executor) -> dict:
    """The ``scenario``'s fixed-height walk at ``height`` [m] under :data:`ROBUST_WALKS` seeded model
    errors (:func:`zmpwalk.perturbations.draw`: torso mass and inertia x U(0.95, 1.05),
    sole-floor friction U(0.7, 1.0); seed ``seed + ROBUST_SEED_OFFSET``), walked by ``executor``
    in the scenario's feedback mode.

    Returns ``{"n", "seed", "walked", "min_distance_ratio", "robust"}``: ``walked`` counts the walks
    that stay up and cover :data:`COVERED` of the commanded distance (:func:`covered_walk`); ``robust`` is
    ``walked == n``.
    """
    from zmpwalk.learn.score_walks import expand
    from zmpwalk.perturbations import draw

    s = int(seed) + ROBUST_SEED_OFFSET
    perts = [(p.torso_mass_ratio, float(p.friction)) for p in draw(ROBUST_WALKS, s)]
    trials = expand(scenario.trial(fixed(height)), perts)[1:]
    walked, ratios = 0, []
    for r in executor.evaluate(trials):
        ok, ratio = covered_walk(r.get("status"), r.get("terms") or {})
        walked += ok
        if ratio is not None:
            ratios.append(ratio)
    return {"n": ROBUST_WALKS, "seed": s, "walked": walked,
            "min_distance_ratio": min(ratios) if ratios else None, "robust": walked == ROBUST_WALKS}


def fixed(height: float) -> np.ndarray:
    """``(C, 0, 0, 0, 0)`` [m]."""
    return np.array([float(height), 0.0, 0.0, 0.0, 0.0])


def search_range(space: ParamSpace) -> tuple[float, float]:
    """``(lowest, highest)`` fixed height searched [m]: from the box's bottom up to the rule."""
    return float(space.lower[0]), float(space.rule_height)


def first_round(space: ParamSpace, budget: int) -> list[float]:
    """Heights [m] of round 1 (``budget // 2`` points; the last one is the rule height)."""
    lo, hi = search_range(space)
    return [float(c) for c in np.linspace(lo, hi, max(2, budget // 2))]


def second_round(space: ParamSpace, budget: int, best: float) -> list[float]:
    """Heights [m] of round 2 around ``best`` (clipped to the range, repeats dropped)."""
    n1 = max(2, budget // 2)
    n2 = budget - n1
    lo, hi = search_range(space)
    h = (hi - lo) / (n1 - 1)
    m = n2 // 2
    offsets = [s * k * h / (m + 1) for k in range(1, m + 1) for s in (-1.0, 1.0)]
    if n2 % 2:
        offsets.append(-(m + 1) * h / (m + 2))  # an odd extra point, on the lower side
    out: list[float] = []
    for o in offsets:
        c = float(min(max(best + o, lo), hi))
        if all(abs(c - x) > 1e-12 for x in out) and abs(c - best) > 1e-12:
            out.append(c)
    return out


def best_fixed(evaluated: list[tuple[float, float, dict]]) -> tuple[float, float, dict]:
    """``(C, cost, record)`` with the lowest cost (ties: the lowest C) among fixed-height walks."""
    return min(evaluated, key=lambda e: (e[1], e[0]))
