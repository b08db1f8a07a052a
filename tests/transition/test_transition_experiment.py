"""The experiment in MuJoCo: document shape, the CPG's peak below the switches', determinism.

Short walks (6 s, 2 trials, change at 2.5 s) keep it to a few seconds.
"""

import json

import pytest

from zmpwalk.transition import METHODS, TransitionSpec, run_transition

SPEC = TransitionSpec("nao-v5", (0.06, 0.8), (0.10, 0.6), at=2.5, trials=2, duration=6.0, seed=3)


@pytest.fixture(scope="module")
def result():
    return run_transition(SPEC)


def test_document(result):
    doc = result.doc
    assert doc["trials"] == 2 and set(doc["methods"]) == set(METHODS)
    json.dumps(doc, allow_nan=False)
    for m, s in doc["methods"].items():
        assert 0 <= s["falls"] <= 2 and s["sim_errors"] == 0, m
        assert len(s["outcomes"]) == 2
        for o in s["outcomes"]:
            assert o["status"] == "ok" and o["sum_tau2"] > 0
            assert abs(o["switch_time_s"] - 2.5) <= 0.1
            assert o["step_boundary_s"] >= o["switch_time_s"]
            assert (o["time_to_fall_s"] is None) == (not o["fallen"])
    # trials differ; the methods of one trial share its perturbation
    a, c = doc["methods"]["abrupt"]["outcomes"], doc["methods"]["cpg"]["outcomes"]
    assert a[0]["friction"] != a[1]["friction"]
    assert [o["switch_time_s"] for o in a] == [o["switch_time_s"] for o in c]
    assert doc["cpg"]["learn_converged"]


def test_cpg_peak_below_the_switches(result):
    m = result.doc["methods"]
    # measured: ~0.6 m/s^2 against ~290 (latched) and ~400 (abrupt); a factor 100 leaves room
    assert m["cpg"]["peak_zdd"] < 2.0
    for other in ("abrupt", "latched"):
        assert m["cpg"]["peak_zdd"] * 100 < m[other]["peak_zdd"], other
        assert m["cpg"]["max_dz_step_m"] * 10 < m[other]["max_dz_step_m"], other


def test_deterministic_for_a_seed(result):
    again = run_transition(SPEC, nthread=1)
    a, b = dict(result.doc), dict(again.doc)
    a.pop("wall_s")
    b.pop("wall_s")
    assert a == b


def test_a_trial_out_of_the_joint_range_is_a_failed_trial_not_an_error(monkeypatch):
    """The paper's change on nao-v5 once exited 2 ("cpg trial 0: RHipPitch = 0.558278 rad is out
    of range"); such a trial is now measured as a failure of that trial only."""
    from zmpwalk.robot.ik import JointLimitError
    from zmpwalk.transition import experiment

    real = experiment.prepare_plan
    calls = []

    def failing(espec, plan):
        calls.append(plan)
        if len(calls) == 6:  # the cpg method's second trial (2 trials x abrupt, latched, cpg)
            raise JointLimitError("RHipPitch = 0.558278 rad is out of range", 0.01, "RHipPitch",
                                  0.558278, -1.53589, 0.48398, 0)
        return real(espec, plan)

    monkeypatch.setattr(experiment, "prepare_plan", failing)
    doc = run_transition(SPEC, methods=METHODS).doc
    cpg = doc["methods"]["cpg"]
    assert cpg["unreachable"] == 1 and cpg["failures"] >= 1 and cpg["sim_errors"] == 0
    bad = cpg["outcomes"][1]
    assert bad["status"] == "unreachable" and not bad["fallen"] and bad["sum_tau2"] is None
    assert bad["message"].startswith("cpg trial 1: RHipPitch = 0.558278 rad is out of range")
    assert cpg["outcomes"][0]["status"] == "ok"
    json.dumps(doc, allow_nan=False)


def test_feedback_runs_every_trial_through_the_balance_controller(monkeypatch):
    import dataclasses

    from zmpwalk.sim import feedback as fb

    real, seen = fb.simulate_feedback, []

    def spy(prepared, **kw):
        seen.append((len(prepared), kw.get("feedback"), len(kw.get("models") or ())))
        return real(prepared, **kw)

    monkeypatch.setattr(fb, "simulate_feedback", spy)
    spec = dataclasses.replace(SPEC, trials=1, feedback=True)
    doc = run_transition(spec, methods=("cpg",)).doc
    assert seen == [(1, True, 1)] and doc["feedback"] is True
    out = doc["methods"]["cpg"]["outcomes"][0]
    assert out["status"] == "ok" and out["sum_tau2"] > 0
