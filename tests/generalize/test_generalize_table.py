"""Learned tables: what enters from results.json, package-data round trip, transition compatibility."""

import json

import numpy as np
import pytest
from gen_helpers import WALKABLE, fake_doc

from zmpwalk.errors import InvalidParameter
from zmpwalk.generalize.table import from_results, load_shipped, package_meta, write_table
from zmpwalk.transition import load_table


def test_walkable_scenarios_enter_and_the_rest_say_why():
    t = from_results(fake_doc(), "r.json")
    assert sorted(map(tuple, t.speeds.tolist())) == sorted(WALKABLE)
    why = {(e["step_length_m"], e["step_period_s"]): e["reason"] for e in t.excluded}
    assert why[(0.14, 0.4)] == "the learned gait fell in its 10 s re-evaluation"
    assert why[(0.18, 0.6)] == "failed: no start: out of reach"
    assert t.source["budget"] == ("CMA-ES population 8 x 30 iterations (240 trials) per speed, "
                                  "seed 1, sigma0 0.2, cost tau2")
    assert t.source["results"] == "r.json" and len(t.costs) == len(t) == 8
    assert len(t.without(3)) == 7


def test_no_walkable_scenario_is_an_error():
    doc = fake_doc()
    for s in doc["scenarios"]:
        s["status"] = "failed"
    with pytest.raises(InvalidParameter, match="have no walkable learned gait"):
        from_results(doc)


def test_round_trip_and_transition_reads_the_table(tmp_path):
    t = from_results(fake_doc(), "r.json")
    t_path, m_path = write_table(t, tmp_path, "linear", {"loo": {"best": "linear"}})
    back = load_shipped("nao-v5", tmp_path)
    order = np.lexsort((t.speeds[:, 1], t.speeds[:, 0]))
    np.testing.assert_array_equal(back.speeds, t.speeds[order])
    np.testing.assert_array_equal(back.params, t.params[order])
    assert back.costs[0]["sum_tau2_learned"] == t.costs[order[0]]["sum_tau2_learned"]
    meta = package_meta("nao-v5", tmp_path)
    assert meta["model"] == "linear" and meta["loo"] == {"best": "linear"}
    assert meta["source"]["budget"].startswith("CMA-ES population 8 x 30")
    table, origin = load_table(t_path, "nao-v5")  # issue 6's reader takes the file as it is
    assert origin == str(t_path) and len(table) == 8
    assert set(json.loads(t_path.read_text())) == {"table"}


def test_missing_table_message(tmp_path):
    with pytest.raises(InvalidParameter, match=r"no learned table learned_nao-v5.json for nao-v5"):
        load_shipped("nao-v5", tmp_path)


@pytest.mark.parametrize("robot", ["nao-v5", "nao-rcss3d"])
def test_shipped_tables_are_real_full_budget_runs(robot):
    t = load_shipped(robot)
    meta = package_meta(robot)
    assert len(t) >= 8 and meta["robot"] == robot
    assert meta["source"]["config"]["iterations"] == 30 and not meta["source"]["quick"]
    assert meta["model"] in ("constant", "linear", "linear-abs", "bilinear", "quadratic", "gp")
    assert all(c["sum_tau2_learned"] > 0 for c in t.costs)
    table, origin = load_table(None, robot)
    assert origin == f"zmpwalk/data/learned_{robot}.json" and len(table) == len(t)
