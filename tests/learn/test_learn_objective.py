"""trial_cost: tier order, grading, exact sums, and never a NaN or inf."""

import math

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.learn.objective import WORST, scale_of, soft_cap, trial_cost

S = 1000.0
T = 10.0


def walk(j=900.0, d=1.0, d_cmd=1.0, fallen=False, t_fall=10.0, **extra):
    terms = {"sum_tau2": j, "joule_energy_J": j / 100, "distance_m": d, "commanded_distance_m": d_cmd,
             "fallen": fallen, "time_to_fall_s": t_fall} | extra
    return {"status": "ok", "message": "", "terms": terms}


def cost(res, r=0.0, kind="tau2"):
    return trial_cost(res, S, r, T, kind)


def test_good_walk_costs_its_energy_exactly():
    c = cost(walk(900.0))
    assert (c.cost, c.energy, c.penalty, c.outcome) == (900.0, 900.0, 0.0, "ok")
    assert cost(walk(900.0), kind="joule").cost == 9.0


def test_tiers_are_ordered_for_any_plausible_values():
    rng = np.random.default_rng(1)
    walks = [cost(walk(j)).cost for j in rng.uniform(0, 1e6, 200)]  # even absurd real costs
    shorts = [cost(walk(d=d)).cost for d in rng.uniform(0, 0.79, 200)]
    falls = [cost(walk(fallen=True, t_fall=t)).cost for t in rng.uniform(0, 10, 200)]
    fails = [cost({"status": s, "message": "x", "terms": {}}, r).cost
             for s in ("infeasible", "unreachable", "simulation_error") for r in rng.random(50)]
    assert max(walks) < min(shorts) <= max(shorts) < min(falls) <= max(falls) < min(fails)
    assert max(fails) <= WORST * S


def test_soft_cap_is_strictly_increasing_and_continuous():
    j = np.linspace(0, 50 * S, 5001)
    v = np.array([soft_cap(x, S) for x in j])
    assert np.all(np.diff(v) > 0) and v[-1] < 10 * S
    assert soft_cap(5 * S, S) == 5 * S and abs(soft_cap(5 * S + 1e-6, S) - 5 * S) < 1e-5


def test_earlier_fall_is_worse_and_distance_tolerance():
    assert cost(walk(fallen=True, t_fall=2.0)).cost > cost(walk(fallen=True, t_fall=8.0)).cost
    assert cost(walk(fallen=True, t_fall=10.0)).cost == 20 * S
    assert cost(walk(d=0.8)).outcome == "ok"  # 20 % tolerance: exactly 80 % covers
    assert cost(walk(d=0.79)).outcome == "short"
    assert cost(walk(d=0.4)).cost > cost(walk(d=0.7)).cost


def test_failures_graded_by_distance_from_start():
    f = [cost({"status": "unreachable", "terms": {}}, r).cost for r in (0.0, 0.5, 1.0)]
    assert f == [40 * S, 60 * S, 80 * S]


@pytest.mark.parametrize("res", [
    walk(j=math.nan), walk(j=math.inf), walk(j=-1.0), walk(d=math.nan), walk(fallen=True, t_fall=math.nan),
    {"status": "ok", "terms": {}}, {"status": "ok", "terms": None}, {"status": "weird"}, {},
    walk(sum_tau2="abc"), {"status": "ok", "terms": {"fallen": None}},
])
def test_never_nan_or_inf(res):
    for r in (0.0, 0.3, math.nan, math.inf):
        c = cost(res, r)
        assert math.isfinite(c.cost) and c.cost == c.energy + c.penalty
        assert 0 <= c.cost <= WORST * S


def test_scale_needs_a_standing_walk():
    assert scale_of(walk(123.0)) == 123.0
    with pytest.raises(InvalidParameter, match="fixed-height start gave status 'ok'.*fallen = True"):
        scale_of(walk(fallen=True))
    with pytest.raises(InvalidParameter, match="status 'unreachable'"):
        scale_of({"status": "unreachable", "message": "leg", "terms": {}})
    with pytest.raises(InvalidParameter, match="scale = 0 is out of range"):
        trial_cost(walk(), 0.0, 0.0, T)
