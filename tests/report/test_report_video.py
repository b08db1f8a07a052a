"""Which scenario the comparison video shows."""

from zmpwalk.report.video import pick_scenario


def _s(L, r_off, r_best, status="ok", fallen=False):
    return {"step_length_m": L, "status": status, "fallen_learned": fallen,
            "reduction_vs_offset": r_off, "reduction_vs_best_fixed": r_best}


def test_largest_reduction_with_the_papers_baseline_first():
    scen = [_s(0.06, 0.05, 0.04), _s(0.10, None, 0.30), _s(0.14, 0.12, 0.10)]
    s, base = pick_scenario(scen)
    # 0.10 has no offset baseline (learned C out of reach at fixed height): its best-fixed 30 % wins.
    assert (s["step_length_m"], base) == (0.10, "best_fixed")
    s, base = pick_scenario(scen[::2])
    assert (s["step_length_m"], base) == (0.14, "fixed_offset")


def test_failed_or_fallen_scenarios_are_never_shown():
    assert pick_scenario([_s(0.06, 0.5, 0.5, status="failed"), _s(0.1, 0.4, 0.4, fallen=True)]) is None


def test_a_scenario_learned_with_the_feedback_is_not_shown():
    """The video renders open-loop walks; the feedback scenario's larger saving is passed over."""
    scen = [_s(0.06, 0.05, 0.04), _s(0.18, 0.30, 0.30) | {"feedback": True}]
    s, base = pick_scenario(scen)
    assert (s["step_length_m"], base) == (0.06, "fixed_offset")
