"""The reproduction's checks of its learned gaits: perturbed re-walks and the per-joint split.

Real MuJoCo walks, kept short (4 s) so the file runs in a few seconds; the reproduction itself
uses the paper's 10 s."""

import pytest

from zmpwalk.learn import CmaConfig
from zmpwalk.learn.evaluators import FAKE
from zmpwalk.learn.executors import SerialExecutor
from zmpwalk.pipeline import reproduce
from zmpwalk.pipeline.robustness import robustness, scenario_robustness
from zmpwalk.pipeline.savings import savings
from zmpwalk.report.markdown import robustness_lines, savings_lines


def _scenario(C=0.235, b1=0.002, status="ok", L=0.10, T=0.6):
    return {"robot": "nao-v5", "step_length_m": L, "step_period_s": T, "duration_s": 4.0,
            "status": status, "params": {"C": C, "b1": b1, "b2": 0.0, "a1": 0.0, "a2": 0.0},
            "fallen_fixed_offset": False, "reduction_vs_offset": 0.05}


@pytest.fixture(scope="module")
def checked():
    doc = {"robot": "nao-v5", "scenarios": [_scenario(), _scenario(status="failed")],
           "summary": {"mean_reduction_vs_offset": 0.05}}
    return doc, robustness(doc, n=2, seed=3), savings(doc)


def test_every_finished_gait_is_rewalked_under_fresh_draws(checked):
    doc, rob, _ = checked
    assert list(rob["scenarios"]) == ["L0.10_T0.6"]  # the failed scenario has no gait to walk
    r = rob["scenarios"]["L0.10_T0.6"]
    # two different draws (seeded), each shared by the learned and the offset walk
    assert len(r["perturbations"]) == 2 and r["perturbations"][0] != r["perturbations"][1]
    for p in r["perturbations"]:
        assert 0.95 <= p["torso_mass_ratio"] <= 1.05 and 0.7 <= p["friction"] <= 1.0
    # a 4 s walk at this height stays up on nao-v5 with these small model errors
    assert r["learned"]["walked"] == 2 and r["offset"]["walked"] == 2
    assert r["learned"]["min_distance_ratio"] >= 0.95
    # the reduction is computed per pair: 1 - learned / offset under the same draw
    for red, a, b in zip(r["reduction_vs_offset"], r["learned"]["sum_tau2"], r["offset"]["sum_tau2"],
                         strict=True):
        assert red == pytest.approx(1 - a / b, rel=1e-12)
    e = r["learned"]["sum_tau2"]
    assert r["learned"]["sum_tau2_cv"] == pytest.approx(abs(e[0] - e[1]) / (e[0] + e[1]), rel=1e-9)
    assert rob["summary"]["walks"] == 2 and rob["summary"]["learned_all_walked"] == 1


def test_rewalks_are_deterministic_and_seeded():
    s = _scenario()
    a, b = scenario_robustness(s, 2, seed=5), scenario_robustness(s, 2, seed=5, nthread=2)
    assert a == b  # same seed, any thread count: identical numbers
    c = scenario_robustness(s, 2, seed=6)
    assert c["perturbations"] != a["perturbations"]


def test_a_gait_out_of_reach_counts_as_not_walked():
    r = scenario_robustness(_scenario(C=0.5), 2, seed=1)  # 0.5 m: above the legs' reach
    assert r["learned"]["walked"] == 0 and "message" in r["learned"]
    assert r["reduction_vs_offset"] == [] and r["mean_reduction_vs_offset"] is None


def test_per_joint_split_adds_up_to_each_walks_cost(checked):
    _, _, sav = checked
    rec = sav["scenarios"]["L0.10_T0.6"]
    assert rec["split_mismatch"] < 1e-12  # the split is of the measured sum_tau2 itself
    rows = {r["joint"]: r for r in sav["grid"]}
    assert {"KneePitch", "HipPitch", "AnklePitch", "HipRoll", "AnkleRoll"} <= set(rows)
    total_saved = sum(r["saved"] for r in sav["grid"])
    for r in sav["grid"]:
        assert r["saved"] == pytest.approx(r["fixed"] - r["learned"], rel=1e-12)
        assert r["share_of_saving"] == pytest.approx(r["saved"] / total_saved, rel=1e-9)
    assert sav["by_step_length"] == {"0.1": 0.05} and sav["by_period"] == {"0.6": 0.05}


def test_report_sections(checked):
    doc, rob, sav = checked
    text = "\n".join(robustness_lines(doc | {"robustness": rob}) + savings_lines(doc | {"savings": sav}))
    assert "| 0.10 | 0.6 | 2/2 | 2/2 |" in text
    assert "## Where the saving comes from" in text and "| KneePitch |" in text
    assert robustness_lines(doc) == [] and savings_lines(doc) == []


def test_fake_landscape_learning_is_not_rewalked(tmp_path):
    doc = reproduce("nao-v5", tmp_path, CmaConfig(seed=2), SerialExecutor(FAKE), quick=True,
                    progress=False, report=False, generalize=False)
    assert doc["robustness"] == {"skipped": f"learned with evaluator {FAKE}"}
