"""Learning with the balance feedback: ``CmaConfig.feedback`` = auto / on / off.

The fake evaluator's 0.18 m / 0.4 s (0.45 m/s) falls open loop at every height and walks with the
feedback, which costs it :data:`FAKE_FEEDBACK_COST` more everywhere (the module's docstring), so
each mode's outcome is known exactly; its 0.12 m / 0.45 s walks open loop but not under every
model error, which ``auto`` checks on the start before it learns a scenario open loop.
"""

from __future__ import annotations

import pytest
from learn_helpers import FAKE

from zmpwalk.errors import InvalidParameter
from zmpwalk.learn import CmaConfig, Scenario, run_scenarios
from zmpwalk.learn.baselines import ROBUST_SEED_OFFSET, ROBUST_WALKS
from zmpwalk.learn.evaluators import FAKE_FEEDBACK_COST, FAKE_FRAGILE_FRICTION, mujoco_batch
from zmpwalk.learn.executors import SerialExecutor, _key
from zmpwalk.learn.score_walks import expand, perturbations
from zmpwalk.perturbations import draw

FAST = Scenario("nao-v5", 0.18, 0.4)  # falls open loop in the fake
SLOW = Scenario("nao-v5", 0.10, 0.6)  # walks open loop
FRAGILE = Scenario("nao-v5", 0.12, 0.45)  # walks open loop, comes up short at high friction


def _learn(scenarios, mode, tmp_path, walks=1):
    cfg = CmaConfig(popsize=4, iterations=3, seed=5, feedback=mode, score_walks=walks)
    runs, _ = run_scenarios(scenarios, cfg, tmp_path / mode, SerialExecutor(FAKE), progress=False)
    return [r.result() for r in runs]


def test_auto_learns_with_the_feedback_where_no_height_stays_up_open_loop(tmp_path):
    fast, slow = _learn([FAST, SLOW], "auto", tmp_path)
    assert fast["status"] == "ok" and fast["feedback"] is True and not fast["fallen_learned"]
    # the open-loop scan is kept beside the one the scenario started from
    assert fast["baseline_search"]["walks"] is True
    assert fast["baseline_search"]["open_loop"]["walks"] is False
    assert len(fast["baseline_search"]["open_loop"]["probes"]) == 21  # 40 mm in 2 mm steps
    assert slow["status"] == "ok" and slow["feedback"] is False
    assert "open_loop" not in slow["baseline_search"]
    # the open-loop start walked every one of its 20 perturbed walks: learned open loop
    rob = slow["baseline_search"]["robustness"]
    assert rob == {"n": ROBUST_WALKS, "seed": 5 + ROBUST_SEED_OFFSET, "walked": 20,
                   "min_distance_ratio": 1.0, "robust": True}
    assert "robustness" not in fast["baseline_search"]["open_loop"]  # nothing stayed up to re-walk


def test_auto_learns_with_the_feedback_where_the_open_loop_start_is_not_robust(tmp_path):
    """The fake's 0.12 m / 0.45 s stays up open loop at its start, but comes up short (0.9 of the
    distance) in every perturbed walk of friction >= 0.9: seed 5's 20 draws have 9 of them, so
    11 of the 20 walk, and the scenario is learned with the feedback."""
    frictions = [p.friction for p in draw(ROBUST_WALKS, 5 + ROBUST_SEED_OFFSET)]
    assert ROBUST_WALKS == 20 and sum(f >= FAKE_FRAGILE_FRICTION for f in frictions) == 9
    (fragile,) = _learn([FRAGILE], "auto", tmp_path)
    assert fragile["status"] == "ok" and fragile["feedback"] is True
    ol = fragile["baseline_search"]["open_loop"]
    assert ol["walks"] is True
    assert ol["robustness"] == {"n": 20, "seed": 5 + ROBUST_SEED_OFFSET, "walked": 11,
                                "min_distance_ratio": pytest.approx(0.9, abs=1e-12), "robust": False}
    # off keeps it open loop, with no robustness walks at all
    (off,) = _learn([FRAGILE], "off", tmp_path)
    assert off["feedback"] is False and "robustness" not in off["baseline_search"]


def test_off_leaves_a_scenario_without_an_open_loop_start_failed(tmp_path):
    (fast,) = _learn([FAST], "off", tmp_path)
    assert fast["status"] == "failed" and fast["feedback"] is False
    assert fast["message"].startswith("no fixed-height walk gave a cost scale")


def test_on_walks_every_trial_with_the_feedback(tmp_path):
    """Every cost of the fake scales by the same factor with the feedback, and the penalties are
    in units of the start's cost, so CMA-ES takes the same path: the same gait, every energy
    FAKE_FEEDBACK_COST times the open-loop one (1e-9: the cost ratios' round-off)."""
    (off,) = _learn([SLOW], "off", tmp_path)
    (on,) = _learn([SLOW], "on", tmp_path)
    assert on["feedback"] is True and off["feedback"] is False
    assert on["params"] == pytest.approx(off["params"], abs=1e-12)
    for k in ("sum_tau2_learned", "sum_tau2_fixed_offset", "sum_tau2_best_fixed", "sum_tau2_rule"):
        assert on[k] / off[k] == pytest.approx(FAKE_FEEDBACK_COST, rel=1e-9), k
    assert on["reduction_vs_offset"] == pytest.approx(off["reduction_vs_offset"], abs=1e-9)


def test_scoring_walks_keep_the_feedback_flag_and_the_cache_tells_the_modes_apart():
    open_loop, closed = SLOW.trial((0.25, 0, 0, 0, 0)), Scenario(
        "nao-v5", 0.10, 0.6, feedback=True).trial((0.25, 0, 0, 0, 0))
    assert len(open_loop) == 5 and closed[5:] == (None, True)
    perts = perturbations(3, 1)
    walks = expand(closed, perts)
    assert [w[5] for w in walks] == [None, *perts] and all(w[6] is True for w in walks)
    assert [len(w) for w in expand(open_loop, perts)] == [5, 6, 6]
    assert _key(open_loop) != _key(closed)
    assert _key(open_loop + (None,)) == _key(open_loop)  # an empty model-error slot is nominal


def test_the_config_names_a_bad_mode():
    with pytest.raises(InvalidParameter, match=r"^feedback = 'maybe'"):
        CmaConfig(feedback="maybe")
    assert "feedback" not in CmaConfig().as_dict()  # auto: documents of earlier versions
    assert CmaConfig(feedback="on").as_dict()["feedback"] == "on"


def test_the_mujoco_evaluator_walks_the_flagged_trials_with_the_feedback():
    """One batch of both modes: results in trial order, the flagged one through the balance
    controller (its terms say so), the open-loop one as before."""
    ol = ("nao-v5", 0.06, 0.4, None, 3.0)
    fb = ol + (None, True)
    a, b = mujoco_batch([ol, fb])
    assert a["status"] == b["status"] == "ok"
    assert "feedback" not in a["terms"] and b["terms"]["feedback"] is True
    assert a["terms"]["sum_tau2"] != b["terms"]["sum_tau2"]
    assert not a["terms"]["fallen"] and not b["terms"]["fallen"]
