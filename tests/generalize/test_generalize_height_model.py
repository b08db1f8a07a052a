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
    with pytest.raises(OutsideSupport, match=r"^speed \(0\.22 m, 0\.6 s\) has no fixed-height walk "
                       r"for nao-v5, so no learned height can be predicted there: left foot target "
                       r"is out of reach"):
        hm.rule_height("nao-v5", 0.22, 0.6)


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


def _window(monkeypatch, lo: float, hi: float):
    """A synthetic planner: C plans inside [lo, hi] [m] and is out of reach by its distance to
    the window outside it (a stretched leg above, an ankle limit below)."""
    calls = []

    def miss(robot, L, T, height, duration=10.0):
        c = float(height[0])
        calls.append(c)
        return None if lo <= c <= hi else (c - hi if c > hi else lo - c)

    monkeypatch.setattr(hm, "reach_miss", miss)
    return calls


def _old_guard(monkeypatch):
    """The whole-millimetre scan alone (the guard before the fine search)."""
    monkeypatch.setattr(hm, "fine_guard", lambda *a, **k: None)


C0 = 0.2438  #: a prediction [m] (nao-rcss3d's at 0.18 m / 0.6 s)


def test_fine_guard_finds_a_window_narrower_than_the_scan_step(monkeypatch):
    # 0.05 mm wide, between the scan's points C0 - 3 mm and C0 - 4 mm: the scan steps over it
    lo, hi = C0 - 0.00362, C0 - 0.00357
    _window(monkeypatch, lo, hi)
    with monkeypatch.context() as m:
        _old_guard(m)
        with pytest.raises(Unreachable, match=r"stays out of reach with C lowered by up to 10 mm"):
            hm.reach_guard("nao-rcss3d", 0.18, 0.6, [C0, 0, 0, 0, 0])
    h, lowered = hm.reach_guard("nao-rcss3d", 0.18, 0.6, [C0, 0, -0.007, 0, 0.004])
    # narrower than the margin: the window's middle, to the search's resolution (+- 1 um)
    assert h[0] == pytest.approx(0.5 * (lo + hi), abs=hm.GUARD_RESOLUTION)
    assert lo <= h[0] <= hi and lowered == pytest.approx(C0 - h[0], abs=1e-15)
    assert list(h[1:]) == [0, -0.007, 0, 0.004]  # only C is guarded
    again, _ = hm.reach_guard("nao-rcss3d", 0.18, 0.6, [C0, 0, -0.007, 0, 0.004])
    assert again[0] == h[0]  # deterministic: the same plans in the same order


def test_fine_guard_keeps_the_margin_where_the_window_allows(monkeypatch):
    # 0.8 mm wide, still between two scan points: C keeps GUARD_MARGIN below the window's top
    lo, hi = C0 - 0.0039, C0 - 0.0031
    _window(monkeypatch, lo, hi)
    h, _ = hm.reach_guard("nao-rcss3d", 0.18, 0.6, [C0, 0, 0, 0, 0])
    assert h[0] == pytest.approx(hi - hm.GUARD_MARGIN, abs=hm.GUARD_RESOLUTION)


def test_fine_guard_reports_none_where_two_limits_never_leave_room(monkeypatch):
    # too high beyond C0 - 4.2 mm, too low below C0 - 4.1 mm: the limits overlap, nothing plans;
    # the bisection closes on the switch and gives up instead of returning an unplannable C
    a, b = C0 - 0.0042, C0 - 0.0041

    def miss(robot, L, T, height, duration=10.0):
        return max(float(height[0]) - a, b - float(height[0]))

    monkeypatch.setattr(hm, "reach_miss", miss)
    assert hm.fine_guard("nao-rcss3d", 0.18, 0.6, [C0, 0, 0, 0, 0]) is None
    with pytest.raises(Unreachable, match=r"lowered by up to 10 mm \(searched to 1 um\)"):
        hm.reach_guard("nao-rcss3d", 0.18, 0.6, [C0, 0, 0, 0, 0])


def test_a_prediction_the_scan_guards_never_reaches_the_fine_search(monkeypatch):
    # wide window: the scan's answer, exactly as before the fine search existed
    _window(monkeypatch, C0 - 0.0062, C0 - 0.0021)
    monkeypatch.setattr(hm, "fine_guard", lambda *a, **k: pytest.fail("fine search ran"))
    h, lowered = hm.reach_guard("nao-rcss3d", 0.18, 0.6, [C0, 0, 0, 0, 0])
    assert lowered == 3 * hm.GUARD_STEP and h[0] == C0 - 3 * hm.GUARD_STEP


def test_the_real_planner_s_window_at_nao_rcss3d_0_18_m_0_6_s():
    # With the standard swing C planned only from 240.046 to 240.304 mm there (0.26 mm, narrower
    # than GUARD_MARGIN, the case the fine search was written for). Its default swing is now the
    # "fast" preset (walking.swing_choice), whose window is millimetres wide (plannable from 240.07
    # mm to beyond 244.27 mm, scanned in 0.2 mm steps): the whole-millimetre scan answers,
    # unlowered from 2 mm above the rule.
    rule = fixed_height("nao-rcss3d", 0.18, 0.6)
    h, lowered = hm.reach_guard("nao-rcss3d", 0.18, 0.6, [rule + 0.002, 0, 0, 0, 0])
    assert lowered == 0.0 and h[0] == rule + 0.002
    assert hm.plannable("nao-rcss3d", 0.18, 0.6, h)
    assert hm.plannable("nao-rcss3d", 0.18, 0.6, h - [0.002, 0, 0, 0, 0])  # the rule itself
    assert not hm.plannable("nao-rcss3d", 0.18, 0.6, h - [0.0025, 0, 0, 0, 0])  # below 240.07 mm

