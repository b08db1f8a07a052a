"""Report section and package-data writing of the generalisation step, with fake walks."""

import json

from gen_helpers import fake_doc, fake_rule

import zmpwalk.generalize.height_model as hm
import zmpwalk.generalize.report as rp
from zmpwalk.generalize.crossval import LooResult
from zmpwalk.generalize.heldout import summarize


def _summary(falls=0):
    return {"falls": falls, "mean_ratio_learned": 1.024, "median_ratio_learned": 1.023,
            "max_ratio_learned": 1.056, "mean_ratio_rule": 0.92, "cheaper_than_rule": 7,
            "rule_walked": 7, "guarded": 1, "unplannable_walks": 0, "param_rms_mm": 1.77,
            "C_rms_mm": 2.5}


def _row(L, T, pred=2.0e4, rule=2.2e4, cma=1.98e4, fixed_fell=False):
    return {"step_length_m": L, "step_period_s": T, "model": "linear",
            "predicted": [0.2644, 0, -0.004, 0, 0], "guard_lowered_mm": 0.0,
            "sum_tau2_predicted": pred, "fallen_predicted": False, "sum_tau2_rule": rule,
            "fallen_rule": False, "sum_tau2_fixed_at_C": None if fixed_fell else 2.1e4,
            "fallen_fixed_at_C": fixed_fell, "sum_tau2_cma": cma, "fallen_cma": False,
            "sum_tau2_cma_best_fixed": 2.1e4, "ratio_rule": pred / rule,
            "ratio_fixed_at_C": None if fixed_fell else pred / 2.1e4, "ratio_cma": pred / cma,
            "mean_ratio_rule": pred / rule, "mean_ratio_cma": pred / cma,
            "cheaper_than_fixed": pred < rule, "within_cma_tolerance": pred / cma <= 1.1}


def test_tables():
    loo = LooResult("nao-v5", tuple({"spec": s} for s in ("linear", "gp") for _ in range(8)),
                    {"linear": _summary(), "gp": _summary()}, "linear")
    lines = rp.loo_table(loo)
    assert "Kept: **linear**." in lines[0] and "over the 8 learned speeds of nao-v5" in lines[0]
    assert lines[4] == ("| linear (kept) | 0/8 | 1 | +2.3 % / +2.4 % / +5.6 % | -8.0 % | 7/7 | "
                        "1.77 | 2.50 |")
    rows = [_row(0.08, 0.5), _row(0.12, 0.8, fixed_fell=True)]
    h = rp.heldout_table("nao-v5", rows, {"popsize": 8, "iterations": 30, "seed": 1})
    assert "Predicted cheaper than every fixed height that walked: 2/2; within 10 % of CMA-ES: 2/2" in h[0]
    assert h[4].startswith("| 0.08 | 0.50 | 264.4 | 2e+04 | 2.2e+04 | 2.1e+04 | 1.98e+04 | 2.1e+04 | "
                           "-9.1 % | -4.8 % | +1.0 % |")
    assert "| fell |" in h[5]
    assert summarize(rows)["cheaper_than_fixed"] == 2


def test_generalize_robot_writes_tables_and_section(tmp_path, monkeypatch):
    monkeypatch.setattr(hm, "rule_height", fake_rule)
    loo = LooResult("nao-v5", (), {"linear": _summary(), "gp": _summary(1)}, "linear")
    monkeypatch.setattr(rp, "loo_energy", lambda table, nthread=2: loo)
    seen = {}

    def fake_cma(robot, speeds, out, config, executor, resume):
        seen["speeds"], seen["out"], seen["resume"] = list(speeds), out, resume
        return [{"step_length_m": L, "step_period_s": T} for L, T in speeds]

    monkeypatch.setattr(rp, "run_cma", fake_cma)
    monkeypatch.setattr(rp, "compare", lambda model, cma, nthread=2: [
        _row(r["step_length_m"], r["step_period_s"]) for r in cma])
    data = tmp_path / "data"
    doc, lines = rp.generalize_robot(fake_doc(), tmp_path / "out", data_dir=data,
                                     speeds=((0.08, 0.5), (0.14, 0.4)), results_path="r.json")
    assert seen["speeds"] == [(0.08, 0.5)] and seen["out"] == tmp_path / "out" / "heldout"
    assert seen["resume"] is False
    assert doc["heldout"]["skipped_outside_region"] == [(0.14, 0.4)]
    for folder in (tmp_path / "out", data):
        meta = json.loads((folder / "learned_nao-v5.meta.json").read_text())
        assert meta["model"] == "linear" and meta["loo"]["best"] == "linear"
        assert set(json.loads((folder / "learned_nao-v5.json").read_text())) == {"table"}
    assert json.loads((tmp_path / "out" / "generalize.json").read_text())["robot"] == "nao-v5"
    assert lines[0] == "## Generalisation to any speed (issue 7)"
    assert any(line.startswith("| linear (kept) |") for line in lines)


def test_quick_runs_skip_the_step(tmp_path):
    doc = fake_doc()
    doc["scenarios"] = [s for s in doc["scenarios"] if (s["step_length_m"], s["step_period_s"])
                        in ((0.10, 0.4), (0.14, 0.6))]
    gdoc, lines = rp.generalize_robot(doc, tmp_path)
    assert gdoc["skipped"] == "2 walkable learned speeds; the generalisation step needs at least 4"
    assert lines[2] == "Skipped: 2 walkable learned speeds; the generalisation step needs at least 4."
    assert list(tmp_path.iterdir()) == []


def test_heldout_off_runs_no_cma_and_says_so(tmp_path, monkeypatch):
    monkeypatch.setattr(hm, "rule_height", fake_rule)
    loo = LooResult("nao-v5", (), {"linear": _summary(), "gp": _summary(1)}, "linear")
    monkeypatch.setattr(rp, "loo_energy", lambda table, nthread=2: loo)

    def no_cma(*args, **kwargs):
        raise AssertionError("held-out CMA-ES must not run with heldout=False")

    monkeypatch.setattr(rp, "run_cma", no_cma)
    monkeypatch.setattr(rp, "compare", no_cma)
    doc, lines = rp.generalize_robot(fake_doc(), tmp_path / "out", speeds=((0.08, 0.5),),
                                     heldout=False)
    assert doc["heldout"] == {"skipped": "not run: 1 CMA-ES runs of 240 trials at the held-out "
                              "speeds (zmpwalk reproduce --heldout runs them)",
                              "speeds": [[0.08, 0.5]]}
    assert "Held-out CMA-ES not run: 1 CMA-ES runs of 240 trials" in "\n".join(lines)
    assert any(line.startswith("| linear (kept) |") for line in lines)  # the LOO still runs
