"""Best-fixed-height search: budget, resolution, box, and the minimum over every fixed walk."""

import numpy as np
import pytest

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


class _FallAbove:
    """An executor whose walks fall above ``limit`` [m] (and counts the batches it was given)."""

    def __init__(self, limit: float) -> None:
        self.limit, self.batches = limit, []

    def evaluate(self, trials):
        self.batches.append([t[3][0] for t in trials])
        return [{"status": "ok", "message": "", "terms": {"fallen": t[3][0] > self.limit + 1e-12}}
                for t in trials]


def test_walking_start_is_the_rule_when_it_walks_else_the_highest_step_below():
    from zmpwalk.learn.baselines import walking_start
    from zmpwalk.walking import fixed_height
    from zmpwalk.walking.baseline_scan import BATCH, STEP

    rule = fixed_height("nao-v5", 0.10, 0.6)
    ex = _FallAbove(1.0)
    b = walking_start("nao-v5", 0.10, 0.6, 10.0, ex)
    assert b.height == rule and b.walks and len(ex.batches) == 1 and len(ex.batches[0]) == BATCH
    ex = _FallAbove(rule - 0.009)  # falls at the rule and 9 mm below it: 10 mm is the answer
    b = walking_start("nao-v5", 0.10, 0.6, 10.0, ex)
    assert b.height == pytest.approx(rule - 5 * STEP) and b.walks and len(ex.batches) == 2
    assert [h for h, w in b.probes if w][0] == b.height


def test_search_box_starts_at_the_given_start():
    from zmpwalk.learn.bounds import space_for

    sp = space_for("nao-v5", 0.10, 0.6, start=0.25, below=0.01)
    assert sp.rule_height == 0.25 and sp.x0[0] == 0.25 and sp.lower[0] == pytest.approx(0.24)
