"""Every document records the physics it ran with: ``learn``'s and ``reproduce``'s
``results.json`` and ``report.md``, and ``walk --json`` (issue: the physics on record).

The override ``ZMPWALK_PHYSICS`` (another integrator, step and substep count than the project's)
makes each check fail when a document leaves the field out or writes the project's default.
"""

import json
from types import SimpleNamespace

import pytest

from zmpwalk.cli.main import main
from zmpwalk.learn.evaluators import FAKE
from zmpwalk.physics import PHYSICS_ENV
from zmpwalk.sim.document import episode_document
from zmpwalk.sim.model import CTRL_DT, INTEGRATOR, SIM_DT
from zmpwalk.walking import WalkSpec

PROJECT = {"integrator": INTEGRATOR, "sim_dt_s": SIM_DT, "ctrl_dt_s": CTRL_DT, "substeps": 8,
           "cone": "pyramidal", "source": "project"}
OLD = {"integrator": "implicitfast", "sim_dt_s": 0.00125, "ctrl_dt_s": CTRL_DT, "substeps": 4,
       "cone": "pyramidal", "source": PHYSICS_ENV}  # the previous default, through the override
LEARN = ["learn", "--robot", "nao-v5", "--step-length", "0.10", "--step-period", "0.4",
         "--iterations", "1", "--popsize", "4", "--workers", "1", "--evaluator", FAKE]


@pytest.mark.parametrize("env, physics", [(None, PROJECT), ("implicitfast:0.00125", OLD)])
def test_learn_results_record_the_physics(env, physics, tmp_path, monkeypatch, capsys):
    if env is None:
        monkeypatch.delenv(PHYSICS_ENV, raising=False)
    else:
        monkeypatch.setenv(PHYSICS_ENV, env)
    assert main([*LEARN, "--out", str(tmp_path)]) == 0
    capsys.readouterr()
    doc = json.loads((tmp_path / "results.json").read_text())
    assert doc["physics"] == physics and next(iter(doc)) == "physics"


def test_reproduce_results_report_and_table_record_the_physics(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv(PHYSICS_ENV, "implicitfast:0.00125")
    assert main(["reproduce", "--quick", "--robot", "nao-v5", "--out", str(tmp_path),
                 "--workers", "1", "--evaluator", FAKE]) == 0
    capsys.readouterr()
    doc = json.loads((tmp_path / "nao-v5" / "results.json").read_text())
    assert doc["physics"] == OLD
    report = (tmp_path / "nao-v5" / "report.md").read_text()
    assert ("Physics: MuJoCo `implicitfast`, step 1.25 ms (4 substeps per 5 ms control period, "
            "`pyramidal` friction cone; ZMPWALK_PHYSICS), open loop (no balance feedback).") in report.splitlines()[2]


def test_walk_json_records_the_physics_it_ran_with(monkeypatch, capsys):
    walk = ["walk", "--robot", "nao-v5", "--step-length", "0.06", "--step-period", "0.4",
            "--duration", "3", "--feedback", "off", "--json"]
    monkeypatch.setenv(PHYSICS_ENV, "euler:0.00125")  # not the project's step: 4 substeps, not 8
    assert main(walk) == 0
    rep = json.loads(capsys.readouterr().out)
    assert (rep["integrator"], rep["sim_dt_s"], rep["substeps"], rep["cone"]) == ("euler", 0.00125, 4, "pyramidal")
    monkeypatch.setenv(PHYSICS_ENV, "euler:0.00125:elliptic")
    assert main(walk) == 0
    assert json.loads(capsys.readouterr().out)["cone"] == "elliptic"


def test_episode_document_of_a_walk_that_did_not_run_names_the_asked_physics(monkeypatch):
    # no step ran (sim_dt None): the document names what the walk was asked to run with
    # (walk --integrator / --sim-dt), not the default (before: the default step, no integrator)
    monkeypatch.delenv(PHYSICS_ENV, raising=False)
    result = SimpleNamespace(status="infeasible", message="out of reach", terms={}, sim_dt=None,
                             integrator=None)
    spec = WalkSpec("nao-v5", 0.06, 0.4, duration=3.0)
    rep = episode_document(spec, result, integrator="implicitfast", sim_dt=0.00125)
    assert (rep["integrator"], rep["sim_dt_s"], rep["substeps"]) == ("implicitfast", 0.00125, 4)
    rep = episode_document(spec, result)
    assert (rep["integrator"], rep["sim_dt_s"], rep["substeps"]) == (INTEGRATOR, SIM_DT, 8)
