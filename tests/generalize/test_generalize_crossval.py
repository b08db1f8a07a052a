"""Leave-one-out logic with fake episodes: predictions, jittered energies, selection."""

import numpy as np
import pytest
from gen_helpers import fake_doc, fake_rule, truth

import zmpwalk.generalize.crossval as cv
import zmpwalk.generalize.height_model as hm
import zmpwalk.sim.episode as episode
from zmpwalk.errors import InvalidParameter
from zmpwalk.generalize import from_results
from zmpwalk.walking import WalkSpec


@pytest.fixture
def rule(monkeypatch):
    monkeypatch.setattr(hm, "rule_height", fake_rule)


def test_leave_one_out_of_linear_data_is_exact_for_linear(rule):
    t = from_results(fake_doc())
    preds = cv.loo_predictions(t, ("linear", "constant"), guard=False)
    exact = np.array([truth(L, T) for L, T in t.speeds])
    np.testing.assert_allclose(preds["linear"][0], exact, atol=1e-9)
    assert np.abs(preds["constant"][0] - exact).max() > 1e-3
    assert (preds["linear"][1] == 0).all()


class FakeResult:
    def __init__(self, spec):
        C = spec.height[0]
        self.status = "unreachable" if abs(C - 0.2801) < 1e-9 else "ok"
        self.message = "" if self.status == "ok" else "out of reach"
        # energy grows with the distance of C from 0.25 m; falls above 0.3 m
        self.terms = {"sum_tau2": 1e4 * (1 + 100 * abs(C - 0.25)), "fallen": C > 0.3}


def test_walk_jittered_means_nominal_and_falls(monkeypatch, rule):
    monkeypatch.setattr(episode, "run_episodes",
                        lambda specs, nthread=1, feedback=False: [FakeResult(s) for s in specs])
    specs = [WalkSpec("nao-v5", 0.1, 0.6, (0.26, 0, 0, 0, 0)),
             WalkSpec("nao-v5", 0.1, 0.6, (0.3, 0, 0, 0, 0)),
             WalkSpec("nao-v5", 0.1, 0.6, None),
             WalkSpec("nao-v5", 0.1, 0.6, (0.28, 0, 0, 0, 0)),
             WalkSpec("nao-v5", 0.1, 0.6, (0.2801, 0, 0, 0, 0))]
    a, b, c, d, e = cv.walk_jittered(specs, (-1e-4, 0.0, 1e-4))
    assert a["sum_tau2"] == pytest.approx(1e4 * 2.0) and a["sum_tau2_nominal"] == pytest.approx(2e4)
    assert a["falls"] == 0 and not a["fallen"] and not a["fallen_nominal"]
    assert b["falls"] == 1 and b["fallen"] and not b["fallen_nominal"]  # only C + 0.1 mm > 0.3 m
    assert b["sum_tau2"] == pytest.approx(1e4 * (1 + 100 * (0.0499 + 0.05) / 2))
    assert c["sum_tau2_nominal"] == pytest.approx(1e4 * (1 + 100 * abs(fake_rule("", 0.1, 0.6) - 0.25)))
    # a shifted walk the IK refuses is not a fall; the nominal one refused is
    assert (d["unplannable"], d["falls"], d["fallen"]) == (1, 0, False)
    assert d["sum_tau2"] == pytest.approx(1e4 * (1 + 100 * 0.02995))
    assert (e["unplannable"], e["fallen"], e["fallen_nominal"]) == (1, True, True)
    assert d["message"] == "out of reach"


def test_walk_jittered_walks_the_flagged_specs_with_the_feedback_and_keeps_the_order(monkeypatch, rule):
    calls = []

    def fake(specs, nthread=1, feedback=False):
        calls.append((feedback, [s.height[0] for s in specs]))
        return [FakeResult(s) for s in specs]

    monkeypatch.setattr(episode, "run_episodes", fake)
    specs = [WalkSpec("nao-v5", 0.1, 0.6, (0.26, 0, 0, 0, 0)),
             WalkSpec("nao-v5", 0.1, 0.6, (0.27, 0, 0, 0, 0)),
             WalkSpec("nao-v5", 0.1, 0.6, (0.28, 0, 0, 0, 0))]
    out = cv.walk_jittered(specs, (-1e-4, 0.0, 1e-4), feedback=[False, True, False])
    # one call per mode; the flagged spec's three jittered walks (and only those) with the feedback
    assert [f for f, _ in calls] == [False, True]
    assert calls[1][1] == pytest.approx([0.2699, 0.27, 0.2701])
    assert [r["sum_tau2_nominal"] for r in out] == pytest.approx([2e4, 3e4, 4e4])
    with pytest.raises(InvalidParameter, match=r"^2 feedback flags for 3 specs; expected one each$"):
        cv.walk_jittered(specs, feedback=[True, False])


def test_selection_prefers_fewer_falls_then_the_simpler_within_the_margin():
    assert cv.select({"constant": (0, 1.05), "linear": (0, 1.022), "gp": (0, 1.020)}) == "linear"
    assert cv.select({"linear": (0, 1.03), "gp": (0, 1.02)}) == "gp"
    assert cv.select({"linear": (1, 1.00), "gp": (0, 1.10)}) == "gp"
    assert cv.select({"linear": (0, None), "gp": (0, 1.1)}) == "gp"
