"""The report says which scenarios walked with the balance feedback, and why."""

from zmpwalk.report.markdown import _feedback_line, physics_line, table

PHYSICS = {"integrator": "euler", "sim_dt_s": 0.000625, "ctrl_dt_s": 0.005, "substeps": 8,
           "source": "project"}


def _scen(L, T, fb):
    return {"step_length_m": L, "step_period_s": T, "feedback": fb, "status": "failed", "message": "x"}


def test_open_loop_documents_read_as_before():
    doc = {"physics": PHYSICS, "scenarios": [_scen(0.1, 0.4, False), _scen(0.1, 0.6, False)]}
    assert physics_line(doc).endswith("; the project's), open loop (no balance feedback).")
    assert _feedback_line(doc) == ""


def test_a_feedback_scenario_is_named_with_the_reason():
    fragile = _scen(0.18, 0.4, True) | {"baseline_search": {"open_loop": {
        "walks": True, "robustness": {"n": 20, "walked": 17, "robust": False}}}}
    doc = {"physics": PHYSICS, "scenarios": [_scen(0.1, 0.4, False), _scen(0.18, 0.4, True), fragile]}
    assert physics_line(doc).endswith(
        "open loop, except the scenarios marked *feedback*, with the default balance feedback.")
    assert _feedback_line(doc) == (
        " Feedback at 0.18 m / 0.4 s (no fixed height stays up open loop), 0.18 m / 0.4 s (its "
        "open-loop start walked 17 of 20 perturbed walks): that scenario's "
        "every walk (start, baselines, trials, re-evaluation, perturbed re-walks) ran with the "
        "default balance feedback (`--feedback auto`).")


def test_all_with_the_feedback():
    doc = {"physics": PHYSICS, "scenarios": [_scen(0.1, 0.4, True), _scen(0.18, 0.4, True)]}
    assert physics_line(doc).endswith("), with the default balance feedback.")
    assert _feedback_line(doc) == ""


def test_the_table_marks_the_feedback_row():
    ok = {"step_length_m": 0.18, "step_period_s": 0.4, "feedback": True, "status": "ok",
          "params": dict.fromkeys(("C", "b1", "b2", "a1", "a2"), 0.25), "fallen_learned": False,
          "distance_learned_m": 3.2, "sum_tau2_learned": 1.0, "sum_tau2_fixed_offset": 1.0,
          "sum_tau2_best_fixed": 1.0, "best_fixed_height_m": 0.25, "reduction_vs_offset": 0.0,
          "reduction_vs_best_fixed": 0.0, "joule_learned_J": 1.0, "joule_fixed_offset_J": 1.0,
          "joule_reduction_vs_offset": 0.0}
    row = table({"scenarios": [ok, ok | {"feedback": False}]})[2:]
    assert row[0].startswith("| 0.18 | 0.4 (feedback) | 250.0 |")
    assert row[1].startswith("| 0.18 | 0.4 | 250.0 |")
