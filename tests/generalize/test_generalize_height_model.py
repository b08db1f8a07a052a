"""Height model: rule-relative offset, region refusal, reach guard on the real planner."""

import numpy as np
import pytest
from gen_helpers import fake_doc, fake_rule, truth

import zmpwalk.generalize.height_model as hm
from zmpwalk.errors import Unreachable
from zmpwalk.generalize import OutsideSupport, fit_height_model, from_results
from zmpwalk.walking import fixed_height


@pytest.fixture
def rule(monkeypatch):
    monkeypatch.setattr(hm, "rule_height", fake_rule)


def test_linear_offsets_from_the_rule_are_exact_off_the_grid(rule):
    m = fit_height_model(from_results(fake_doc()), "linear")
    for L, T in [(0.08, 0.5), (0.12, 0.7)]:
        np.testing.assert_allclose(m.predict(L, T, guard=False), truth(L, T), atol=1e-9)


def test_absolute_spec_regresses_C_itself(rule):
    # the fake rule is linear, so the absolute-C linear model agrees too (tol 1e-9 m)
    m = fit_height_model(from_results(fake_doc()), "linear-abs")
    np.testing.assert_allclose(m.predict_unchecked(0.08, 0.5), truth(0.08, 0.5), atol=1e-9)
    assert m.spec == "linear-abs"


def test_outside_the_region_is_refused_with_the_region(rule):
    m = fit_height_model(from_results(fake_doc()), "gp")
    with pytest.raises(OutsideSupport, match=r"^speed \(0\.14 m, 0\.4 s\) is outside the region "
                       r"the nao-v5 learned heights support; expected a speed inside the convex "
                       r"hull of the learned speeds \(0\.06 m, 0\.4 s\)"):
        m.predict(0.14, 0.4)


def test_speed_without_a_fixed_height_walk_is_refused():
    with pytest.raises(OutsideSupport, match=r"^speed \(0\.18 m, 0\.6 s\) has no fixed-height walk "
                       r"for nao-v5, so no learned height can be predicted there: no fixed height"):
        hm.rule_height("nao-v5", 0.18, 0.6)


def test_reach_guard_lowers_a_too_high_C_until_the_walk_plans():
    # nao-v5 at (0.06 m, 0.8 s): 8 mm above the rule is out of reach (leave-one-out's failure)
    C = fixed_height("nao-v5", 0.06, 0.8)
    high = np.array([C + 0.008, 0.0, -0.003, 0.0, 0.0])
    assert not hm.plannable("nao-v5", 0.06, 0.8, high)
    fixed, lowered = hm.reach_guard("nao-v5", 0.06, 0.8, high)
    assert 0 < lowered <= hm.GUARD_DEPTH and fixed[0] == pytest.approx(high[0] - lowered, abs=1e-12)
    assert hm.plannable("nao-v5", 0.06, 0.8, fixed)
    ok, none = hm.reach_guard("nao-v5", 0.06, 0.8, [C, 0, -0.003, 0, 0])
    assert none == 0.0


def test_reach_guard_gives_up_with_a_message():
    with pytest.raises(Unreachable, match=r"stays out of reach with C lowered by up to 10 mm"):
        hm.reach_guard("nao-v5", 0.06, 0.8, [0.40, 0, 0, 0, 0])
