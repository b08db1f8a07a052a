"""CmaSearch and ScenarioRun on the fake landscape: determinism, isolation, convergence, log, phases."""

import math

import numpy as np
import pytest
from learn_helpers import SCENARIO, SMALL, comparable, new_run

from zmpwalk.errors import InvalidParameter
from zmpwalk.learn import CmaConfig, CmaSearch, ParamSpace
from zmpwalk.learn.driver import drive
from zmpwalk.learn.evaluators import FAKE
from zmpwalk.learn.executors import SerialExecutor

SPACE = ParamSpace(0.26)


def sphere_run(seed, disturb=False):
    s = CmaSearch(SPACE, CmaConfig(iterations=6, seed=seed))
    while not s.done:
        x = s.ask()
        if disturb:  # whatever else uses NumPy's global random state must not matter
            np.random.seed(123)  # noqa: NPY002
            np.random.rand(7)  # noqa: NPY002
        s.tell([float(np.sum((SPACE.to_unit(p) - 0.3) ** 2)) for p in x])
    return s


def test_same_seed_identical_other_seed_different():
    a, b, c = sphere_run(5), sphere_run(5, disturb=True), sphere_run(6)
    assert a.log == b.log
    assert a.log[0]["candidates"] != c.log[0]["candidates"]


def test_candidates_in_box_and_log_fields():
    s = sphere_run(2)
    assert len(s.log) == 6 and s.iteration == 6 and s.done
    for e in s.log:
        assert np.array(e["candidates"]).shape == (8, 5) and SPACE.contains(e["candidates"])
        assert e["best"] == min(e["costs"]) and e["median"] == float(np.median(e["costs"]))
        assert e["sigma"] > 0
    bsf = [e["best_so_far"] for e in s.log]
    assert bsf == sorted(bsf, reverse=True)
    with pytest.raises(InvalidParameter, match="has run its 6 iterations"):
        s.ask()


def test_ask_is_idempotent_and_tell_rejects_nan():
    s = CmaSearch(SPACE, CmaConfig(seed=1))
    x = s.ask()
    np.testing.assert_array_equal(x, s.ask())
    with pytest.raises(InvalidParameter, match="one finite cost each"):
        s.tell([math.nan] * 8)
    with pytest.raises(InvalidParameter, match="one finite cost each"):
        s.tell([1.0] * 7)


def test_bad_seed_rejected():
    with pytest.raises(InvalidParameter, match="seed = -1 is out of range"):
        CmaConfig(seed=-1)
    with pytest.raises(InvalidParameter, match="seed = 1.5 is not an integer"):
        CmaConfig(seed=1.5)


def test_pickled_search_continues_exactly():
    """pickling must not detach the sampler from the state that is saved (pycma's np.random.randn pitfall)."""
    import pickle

    f = lambda x: [float(np.sum((SPACE.to_unit(p) - 0.3) ** 2)) for p in x]  # noqa: E731
    a = CmaSearch(SPACE, CmaConfig(iterations=6, seed=3))
    for _ in range(2):
        a.tell(f(a.ask()))
    b = pickle.loads(pickle.dumps(a))
    for s in (a, b):
        while not s.done:
            s.tell(f(s.ask()))
    assert a.log == b.log


def test_scenario_run_learns_on_the_fake_landscape():
    run = new_run(CmaConfig(iterations=20, seed=3))
    drive([run], SerialExecutor(FAKE))
    r = run.result()
    assert r["status"] == "ok" and r["trials"] == 160 and r["episodes"] == run.total_episodes == 174
    assert r["reduction_vs_rule"] > 0.3  # the fake's optimum is ~35 % below the start ...
    assert r["reduction_vs_offset"] > 0.1  # ... and ~12 % below the fixed walk at its C
    assert not r["fallen_learned"] and r["reevaluation_matches_learning"]
    assert r["sum_tau2_best_fixed"] <= min(r["sum_tau2_fixed_offset"], r["sum_tau2_rule"])
    assert len(r["fixed_height_search"]) == 12 + 1  # the budget, then the offset baseline
    start = r["convergence"][0]["best_so_far"]
    assert r["convergence"][-1]["best_so_far"] < start


def test_lockstep_equals_one_at_a_time():
    other = type(SCENARIO)("nao-rcss3d", 0.14, 0.6)
    a1, a2 = new_run(), new_run(SMALL, other)
    drive([a1, a2], SerialExecutor(FAKE))
    b1, b2 = new_run(), new_run(SMALL, other)
    drive([b1], SerialExecutor(FAKE))
    drive([b2], SerialExecutor(FAKE))
    assert comparable(a1.result()) == comparable(b1.result())
    assert comparable(a2.result()) == comparable(b2.result())


def test_scenario_without_a_cost_scale_fails_cleanly():
    run = new_run()

    class Broken(SerialExecutor):
        def evaluate(self, trials):
            return [{"status": "simulation_error", "message": "boom", "terms": {}} for _ in trials]

    drive([run], Broken(FAKE))
    r = run.result()
    assert r["status"] == "failed" and "no fixed-height walk gave a cost scale" in r["message"]
