"""Best-fixed-height search: budget, resolution, box, and the minimum over every fixed walk."""

import numpy as np

from zmpwalk.learn.baselines import best_fixed, first_round, second_round
from zmpwalk.learn.bounds import ParamSpace


def test_rounds_use_the_budget_inside_the_box():
    sp = ParamSpace(0.26)
    r1 = first_round(sp, 12)
    np.testing.assert_allclose(r1, [0.22, 0.228, 0.236, 0.244, 0.252, 0.26])  # up to the rule
    r2 = second_round(sp, 12, 0.236)
    np.testing.assert_allclose(sorted(r2), [0.230, 0.232, 0.234, 0.238, 0.240, 0.242])
    assert len(r1) + len(r2) == 12
    edge = second_round(sp, 12, 0.26)  # at the rule: clipped, repeats dropped
    assert max(edge) <= 0.26 and len(edge) == 3 and len(set(edge)) == 3


def test_odd_budget():
    sp = ParamSpace(0.26)
    assert len(first_round(sp, 7)) + len(second_round(sp, 7, 0.24)) == 7


def test_best_fixed_takes_the_lowest_cost_then_lowest_c():
    ev = [(0.25, 3.0, {}), (0.24, 1.0, {"a": 1}), (0.23, 1.0, {"a": 2}), (0.26, 2.0, {})]
    assert best_fixed(ev) == (0.23, 1.0, {"a": 2})
