"""Cost of one trial: the episode's energy term plus finite, tiered penalties (never NaN or inf).

Every number is in units of the scenario's **scale** ``S``: the same energy term (``sum_tau2`` or
``joule_energy_J``) of the fixed-height walk at the rule height, the start of the search. Tiers
(``T`` the episode duration, ``d`` the distance walked, ``d_cmd`` the commanded distance):

==========================  ==============================================  ============
outcome                     cost                                            range
==========================  ==============================================  ============
walked, covered distance    ``soft(J)``: J if J <= 5 S, else                [0, 10 S)
                            ``5 S + 5 S tanh((J - 5 S) / 5 S)``
walked, short of distance   ``10 S (1 + shortfall)``,                       [10 S, 20 S]
                            ``shortfall = 1 - d / (0.8 d_cmd)`` in [0, 1]
fell                        ``20 S (1 + (T - t_fall) / T)``                 [20 S, 40 S]
no walk: infeasible,        ``40 S (1 + r)``, ``r`` the normalised          [40 S, 80 S]
unreachable, sim failure    distance of the candidate from the start
==========================  ==============================================  ============

Reasons: a real walk with the fixed-height start costs S; one costing more than 5 S is already
terrible, so the soft cap only reorders nothing (it is strictly increasing) while keeping every
real walk below every penalty. A walk is *covered* when ``d >= (1 - DISTANCE_TOLERANCE) d_cmd``
(20 % slack: foot slip and the closing step shorten a 10 s walk by a few cm, a shuffle in place by
far more). An earlier fall is worse; any fall is worse than any walk that stays up. Failures that
produce no walk are graded by how far the candidate strayed from the known-good start, so CMA-ES
is pulled back toward it rather than seeing a plateau. Anything malformed (a missing or non-finite
term, an unknown status) falls into the highest tier, and a final guard returns ``80 S`` for
anything non-finite: pycma silently replaces NaN by the median, so NaN must never leave here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from zmpwalk.errors import InvalidParameter
from zmpwalk.validate import check_choice, check_range

COSTS = ("tau2", "joule")  #: which energy term is optimised
COST_TERM = {"tau2": "sum_tau2", "joule": "joule_energy_J"}
DISTANCE_TOLERANCE = 0.2  #: a walk covers the command when d >= (1 - 0.2) d_cmd
SOFT_KNEE = 5.0  #: real costs above SOFT_KNEE * S are compressed below 2 * SOFT_KNEE * S
SHORT_FLOOR = 10.0  #: tier floors, in units of S
FALL_FLOOR = 20.0
FAIL_FLOOR = 40.0
WORST = 2 * FAIL_FLOOR  #: the largest cost ever returned, in units of S


@dataclass(frozen=True)
class TrialCost:
    """The cost of one trial and its parts: ``cost == energy + penalty`` exactly.

    Attributes:
        cost: what CMA-ES minimises (finite, >= 0) [units of the energy term].
        energy: the soft-capped energy term of a walk that covered its distance, else 0.
        penalty: the tier's penalty, 0 for a good walk.
        outcome: "ok", "short", "fallen", "infeasible", "unreachable", "simulation_error" or
            "malformed".
    """

    cost: float
    energy: float
    penalty: float
    outcome: str


def _finite(terms: dict, name: str) -> float | None:
    v = terms.get(name)
    try:
        v = float(v)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def soft_cap(j: float, scale: float) -> float:
    """Strictly increasing map of a real cost ``j`` >= 0 into ``[0, 2 SOFT_KNEE scale)``."""
    knee = SOFT_KNEE * scale
    return j if j <= knee else knee + knee * math.tanh((j - knee) / knee)


def trial_cost(
    result: dict, scale: float, unit_distance: float, duration: float, cost: str = "tau2"
) -> TrialCost:
    """The cost of one episode result (see the module docstring for the tiers).

    Args:
        result: ``{"status", "message", "terms"}`` of one episode.
        scale: S, the fixed-height start's energy term (> 0, finite).
        unit_distance: the candidate's normalised distance from the start, in [0, 1].
        duration: the episode length T [s] (> 0).
        cost: "tau2" or "joule".
    """
    check_range("scale", scale, 0.0, None, lo_open=True)
    check_range("duration", duration, 0.0, None, "s", lo_open=True)
    check_choice("cost", cost, COSTS)
    r = min(max(float(unit_distance), 0.0), 1.0) if math.isfinite(unit_distance) else 1.0
    status = result.get("status")
    terms = result.get("terms") or {}
    out = _classify(status, terms, scale, r, duration, COST_TERM[cost])
    if not all(math.isfinite(v) for v in (out.cost, out.energy, out.penalty)):
        return TrialCost(WORST * scale, 0.0, WORST * scale, "malformed")
    return out


def _classify(status, terms: dict, s: float, r: float, duration: float, term: str) -> TrialCost:
    def fail(outcome: str) -> TrialCost:
        p = FAIL_FLOOR * s * (1.0 + r)
        return TrialCost(p, 0.0, p, outcome)

    if status in ("infeasible", "unreachable", "simulation_error"):
        return fail(status)
    if status != "ok":
        return fail("malformed")
    fallen = terms.get("fallen")
    if fallen is None:
        return fail("malformed")
    if bool(fallen):
        t_fall = _finite(terms, "time_to_fall_s")
        t_fall = 0.0 if t_fall is None else min(max(t_fall, 0.0), duration)
        p = FALL_FLOOR * s * (1.0 + (duration - t_fall) / duration)
        return TrialCost(p, 0.0, p, "fallen")
    j = _finite(terms, term)
    d = _finite(terms, "distance_m")
    d_cmd = _finite(terms, "commanded_distance_m")
    if j is None or j < 0 or d is None or d_cmd is None:
        return fail("malformed")
    need = (1.0 - DISTANCE_TOLERANCE) * d_cmd
    if need > 0 and d < need:
        shortfall = min(max(1.0 - d / need, 0.0), 1.0)
        p = SHORT_FLOOR * s * (1.0 + shortfall)
        return TrialCost(p, 0.0, p, "short")
    e = soft_cap(j, s)
    return TrialCost(e, e, 0.0, "ok")


def scale_of(result: dict, cost: str = "tau2") -> float:
    """S from the fixed-height start's result: its energy term, when it walked without falling.

    Raises:
        InvalidParameter: the start did not give a usable, positive energy term (the penalties
            would have no scale; the fixed-height walk must be stable before learning).
    """
    check_choice("cost", cost, COSTS)
    terms = result.get("terms") or {}
    j = _finite(terms, COST_TERM[cost])
    if result.get("status") != "ok" or j is None or j <= 0 or terms.get("fallen", True):
        raise InvalidParameter(
            f"the fixed-height start gave status {result.get('status')!r} "
            f"({result.get('message', '')}), fallen = {terms.get('fallen')!r} and "
            f"{COST_TERM[cost]} = {terms.get(COST_TERM[cost])!r}; expected a walk that stays up "
            "with a positive, finite energy term"
        )
    return j
