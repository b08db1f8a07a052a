"""``zmpwalk learn`` / ``zmpwalk reproduce``: smoke runs on the fake evaluator, exact one-line errors."""

import json

import pytest

from zmpwalk.cli.main import main
from zmpwalk.learn.evaluators import FAKE

LEARN = ["learn", "--robot", "nao-v5", "--step-length", "0.10", "--step-period", "0.4"]


def test_learn_writes_results_and_figures(tmp_path, capsys):
    out = tmp_path / "l"
    rc = main([*LEARN, "--out", str(out), "--iterations", "3", "--popsize", "6", "--seed", "7",
               "--workers", "1", "--evaluator", FAKE])
    assert rc == 0
    line = capsys.readouterr().out
    assert line.startswith("nao-v5_L0.10_T0.4: C=0.") and "walked 10 s; 18 trials" in line
    doc = json.loads((out / "results.json").read_text())
    s = doc["scenarios"][0]
    for key in ("step_length_m", "step_period_s", "params", "sum_tau2_learned", "sum_tau2_fixed_offset",
                "sum_tau2_best_fixed", "reduction_vs_offset", "reduction_vs_best_fixed",
                "joule_learned_J", "joule_fixed_offset_J", "fallen_learned", "trials", "wall_time_s",
                "convergence"):
        assert key in s, key
    assert s["trials"] == 18 and doc["config"]["seed"] == 7 and len(s["convergence"]) == 3
    assert sorted(p.name for p in (out / "figures").iterdir()) == [
        "convergence_L0.10_T0.4.png", "fixed_heights_L0.10_T0.4.png", "height_L0.10_T0.4.png"]
    assert (out / "checkpoint.pkl").exists()


def test_learn_resume_of_a_finished_run_changes_nothing(tmp_path, capsys):
    args = [*LEARN, "--out", str(tmp_path), "--iterations", "2", "--workers", "1", "--evaluator", FAKE]
    assert main(args) == 0
    first = json.loads((tmp_path / "results.json").read_text())["scenarios"][0]
    assert main([*args, "--resume"]) == 0
    again = json.loads((tmp_path / "results.json").read_text())["scenarios"][0]
    assert again == first  # the checkpoint is reused, wall time included
    capsys.readouterr()


def test_reproduce_quick_both_robots(tmp_path, capsys):
    rc = main(["reproduce", "--quick", "--out", str(tmp_path), "--workers", "2", "--evaluator", FAKE])
    assert rc == 0
    lines = capsys.readouterr().out.splitlines()
    assert [ln.split(":")[0] for ln in lines] == ["nao-v5", "nao-rcss3d"]
    for robot in ("nao-v5", "nao-rcss3d"):
        doc = json.loads((tmp_path / robot / "results.json").read_text())
        assert len(doc["scenarios"]) == 2 and doc["executor"] == "local processes x2"
        assert (tmp_path / robot / "report.md").exists()
        assert len(list((tmp_path / robot / "checkpoints").glob("*.pkl"))) == 2


@pytest.mark.parametrize("argv, message", [
    ([*LEARN, "--out", "x", "--iterations", "0"], "argument --iterations: iterations = 0 is out of range; expected 1 <= iterations <= 10000"),
    ([*LEARN, "--out", "x", "--workers", "two"], "argument --workers: 'two' is not an integer"),
    (["learn", "--robot", "nao-v6", "--step-length", "0.1", "--step-period", "0.4", "--out", "x"],
     "argument --robot: invalid choice: 'nao-v6' (choose from 'nao-v5', 'nao-rcss3d')"),
    ([*LEARN[:4], "0.5", *LEARN[5:], "--out", "x", "--evaluator", FAKE],
     "step_length = 0.5 m is out of range; expected 0 < step_length <= 0.3"),
    ([*LEARN, "--out", "x", "--seed", "-2", "--evaluator", FAKE], "argument --seed: seed = -2 is out of range; expected 0 <= seed <= 2147483647"),
    ([*LEARN, "--out", "x", "--cost", "watts"], "argument --cost: invalid choice: 'watts' (choose from 'tau2', 'joule')"),
    (["reproduce", "--robot", "nao"], "argument --robot: invalid choice: 'nao' (choose from 'nao-v5', 'nao-rcss3d', 'all')"),
    ([*LEARN, "--out", "x", "--evaluator", "nope"], "evaluator = 'nope' is not of the form 'module:function'"),
    ([*LEARN, "--out", "x", "--score-walks", "0"],
     "argument --score-walks: score_walks = 0 is out of range; expected 1 <= score_walks <= 16"),
    (["reproduce", "--score-walks", "17"],
     "argument --score-walks: score_walks = 17 is out of range; expected 1 <= score_walks <= 16"),
    ([*LEARN, "--out", "x", "--score-walks", "2.5"], "argument --score-walks: '2.5' is not an integer"),
    (["reproduce", "--feedback", "maybe"],
     "argument --feedback: invalid choice: 'maybe' (choose from 'auto', 'on', 'off')"),
])
def test_errors_are_one_line_exit_2(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err == f"zmpwalk: error: {message}\n"


def test_resume_with_another_setup_is_refused(tmp_path, capsys):
    base = [*LEARN, "--out", str(tmp_path), "--workers", "1", "--evaluator", FAKE]
    assert main([*base, "--iterations", "1"]) == 0
    assert main([*base, "--iterations", "2", "--resume"]) == 2
    assert "was written for" in capsys.readouterr().err


def test_summary_terms_of_a_fallen_baseline_print_as_n_a():
    # learn's summary line formatted sum_tau2_fixed_offset = None (the offset baseline fell) with
    # :.4g and exited 3 after a full run (measured on nao-v5 0.10/0.6 at the 1.25 ms physics)
    from zmpwalk.cli.learn_cmd import _g, _pct

    assert _g(None) == "n/a" and _g(15369.99) == "1.537e+04" and _pct(None) == "n/a"
