"""Scoring each trial over K walks (nominal + K-1 perturbed): the draws, the merge, the run.

All but the last test use the fake evaluator (its model errors scale the energy and move the
fall height, :func:`zmpwalk.learn.evaluators.fake_episode`), so they are fast; the last one walks
MuJoCo for 3 s to pin that a perturbed trial is the perturbed model's walk and that a nominal
trial's result does not depend on the perturbed walks in its batch.
"""

import math

import pytest
from learn_helpers import SCENARIO, comparable, new_run

from zmpwalk.errors import InvalidParameter
from zmpwalk.learn import CmaConfig
from zmpwalk.learn.driver import drive, open_run
from zmpwalk.learn.evaluators import FAKE, fake_batch
from zmpwalk.learn.executors import ProcessExecutor, SerialExecutor
from zmpwalk.learn.score_walks import SEED_OFFSET, aggregate, check_walks, perturbations
from zmpwalk.perturbations import FRICTION_RANGE, MASS_SPREAD, draw

K3 = CmaConfig(popsize=8, iterations=4, seed=3, score_walks=3)


def test_draws_are_common_prefix_stable_and_in_range():
    assert perturbations(1, 3) == []
    p3, p5 = perturbations(3, 3), perturbations(5, 3)
    assert len(p3) == 2 and p5[:2] == p3  # K = 3's walks are the first of K = 5's
    assert perturbations(3, 3) == p3 and perturbations(3, 4) != p3
    for m, f in p5:
        assert abs(m - 1.0) <= MASS_SPREAD and FRICTION_RANGE[0] <= f <= FRICTION_RANGE[1]
    # the robustness check draws with seed + 7919 + grid index (0..11): other streams
    rob = {(p.torso_mass_ratio, p.friction) for i in range(12) for p in draw(10, 3 + 7919 + i)}
    assert not rob & set(perturbations(16, 3)) and SEED_OFFSET > 7919 + 11


@pytest.mark.parametrize("k, message", [
    (0, "score_walks = 0 is out of range; expected 1 <= score_walks <= 16"),
    (17, "score_walks = 17 is out of range; expected 1 <= score_walks <= 16"),
    (2.5, "score_walks = 2.5 is not an integer"),
    (-1, "score_walks = -1 is out of range; expected 1 <= score_walks <= 16"),
])
def test_bad_k_names_value_and_range(k, message):
    for make in (check_walks, lambda v: CmaConfig(score_walks=v)):
        with pytest.raises(InvalidParameter) as exc:
            make(k)
        assert str(exc.value) == message


def _walk(e, fallen=False, t_fall=10.0, d=1.0, status="ok"):
    return {"status": status, "message": "m" if status != "ok" else "",
            "terms": {"sum_tau2": e, "joule_energy_J": e / 10, "fallen": fallen,
                      "time_to_fall_s": t_fall, "distance_m": d, "commanded_distance_m": 1.0}}


def test_aggregate_is_the_mean_and_any_fall_is_a_fall():
    one = _walk(5.0)
    assert aggregate([one]) is one  # K = 1: the single walk, untouched
    a = aggregate([_walk(3.0), _walk(6.0, d=0.9), _walk(9.0)])
    assert a["terms"]["sum_tau2"] == 6.0 and math.isclose(a["terms"]["joule_energy_J"], 0.6)
    assert a["terms"]["distance_m"] == 0.9  # the shortest walk decides "short"
    assert a["terms"]["sum_tau2_walks"] == [3.0, 6.0, 9.0] and a["terms"]["score_walks"] == 3
    f = aggregate([_walk(3.0), _walk(1.0, True, 4.0), _walk(2.0, True, 2.5)])
    assert f["terms"]["fallen"] and f["terms"]["time_to_fall_s"] == 2.5  # the earliest fall
    assert "walk 2 of 3 fell" in f["message"]
    u = aggregate([_walk(3.0), _walk(3.0, status="simulation_error")])
    assert u["status"] == "simulation_error" and "scoring walk 1 of 2" in u["message"]


def test_k1_asks_exactly_the_single_walk_trials_and_documents_no_new_key():
    run = new_run()
    assert all(len(t) == 5 for t in run.ask())
    assert "score_walks" not in CmaConfig().as_dict() and CmaConfig(score_walks=2).as_dict()["score_walks"] == 2


def test_k3_asks_k_walks_per_trial_with_the_same_draws_every_generation():
    run = new_run(K3)
    first = run.ask()
    n = len(first) // 3
    assert len(first) == 3 * n and all(len(t) == 5 for t in first[::3])
    perts = perturbations(3, K3.seed)
    assert [t[5] for t in first[1::3]] == [perts[0]] * n and [t[5] for t in first[2::3]] == [perts[1]] * n
    run.tell(fake_batch(first))
    second = run.ask()
    assert {t[5] for t in second if len(t) > 5} == set(perts)  # common random numbers
    with pytest.raises(InvalidParameter, match="of 3 walk"):
        run.tell(fake_batch(second)[:-1])


def test_k3_learns_records_and_is_deterministic_for_any_worker_count():
    ref = new_run(K3)
    drive([ref], SerialExecutor(FAKE))
    r = ref.result()
    assert r["status"] == "ok" and r["episodes"] == 3 * (K3.fixed_budget + K3.trials + 2)
    assert r["reevaluation"]["score_walks"] == 3 and len(r["reevaluation"]["sum_tau2_walks"]) == 3
    assert r["score_walks"]["walks"] == 3 and len(r["score_walks"]["perturbations"]) == 2
    assert math.isclose(r["sum_tau2_learned"], sum(r["reevaluation"]["sum_tau2_walks"]) / 3)
    single = new_run()
    drive([single], SerialExecutor(FAKE))
    assert r["params"] != single.result()["params"]  # the perturbed walks change what is learned
    with ProcessExecutor(2, FAKE) as ex:
        par = new_run(K3)
        drive([par], ex)
    assert comparable(par.result()) == comparable(r)


def test_k3_resume_is_exact(tmp_path):
    ref = new_run(K3)
    drive([ref], SerialExecutor(FAKE))
    ck = tmp_path / "ck.pkl"
    part = new_run(K3)
    drive([part], SerialExecutor(FAKE), [ck], stop_after_rounds=3)
    resumed = open_run(new_run(K3), ck, resume=True)
    assert resumed.search.iteration == 2
    drive([resumed], SerialExecutor(FAKE), [ck])
    assert comparable(resumed.result()) == comparable(ref.result())
    with pytest.raises(InvalidParameter, match="was written for"):  # K is part of the setup
        open_run(new_run(CmaConfig(popsize=8, iterations=4, seed=3)), ck, resume=True)


def test_mujoco_perturbed_trial_is_the_perturbed_models_walk():
    from zmpwalk.learn.evaluators import mujoco_batch
    from zmpwalk.perturbations import Perturbation
    from zmpwalk.sim.episode import prepare, simulate
    from zmpwalk.sim.model import load_sim_model
    from zmpwalk.sim.perturb import perturbed_model
    from zmpwalk.walking import WalkSpec

    nominal = (SCENARIO.robot, SCENARIO.step_length, SCENARIO.step_period, None, 3.0)
    pert = (0.96, 0.75)
    alone = mujoco_batch([nominal])[0]
    mixed = mujoco_batch([nominal, nominal + (pert,)])
    assert mixed[0] == alone  # a nominal walk is the same whatever else is in its batch
    spec = WalkSpec(SCENARIO.robot, SCENARIO.step_length, SCENARIO.step_period, duration=3.0)
    m = perturbed_model(load_sim_model(SCENARIO.robot), Perturbation(torso_mass_ratio=0.96, friction=0.75))
    direct = simulate([prepare(spec)], models=[m], early_exit_s=1.0)[0]
    assert mixed[1]["terms"]["sum_tau2"] == pytest.approx(float(direct.terms["sum_tau2"]), rel=0, abs=0)
    assert mixed[1]["terms"]["sum_tau2"] != alone["terms"]["sum_tau2"]


def test_cli_learn_score_walks_writes_k_into_config_and_record(tmp_path, capsys):
    import json

    from zmpwalk.cli.main import main

    out = tmp_path / "l"
    assert main(["learn", "--robot", "nao-v5", "--step-length", "0.10", "--step-period", "0.4",
                 "--out", str(out), "--iterations", "2", "--workers", "1", "--quiet",
                 "--score-walks", "2", "--evaluator", FAKE]) == 0
    capsys.readouterr()
    doc = json.loads((out / "results.json").read_text())
    s = doc["scenarios"][0]
    assert doc["config"]["score_walks"] == 2 and s["score_walks"]["walks"] == 2
    assert s["episodes"] == 2 * (12 + 16 + 2)
