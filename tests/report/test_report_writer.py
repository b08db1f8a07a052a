"""report.md and its figures from a fake-evaluator reproduction (PNG files, table, headline)."""

import pytest

from zmpwalk.learn import CmaConfig
from zmpwalk.learn.evaluators import FAKE
from zmpwalk.learn.executors import SerialExecutor
from zmpwalk.pipeline import reproduce
from zmpwalk.report import figures


@pytest.fixture(scope="module")
def quick_doc(tmp_path_factory):
    out = tmp_path_factory.mktemp("repro")
    doc = reproduce("nao-v5", out, CmaConfig(seed=2), SerialExecutor(FAKE), quick=True, progress=False)
    return doc, out / "nao-v5"


def _is_png(path):
    return path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and path.stat().st_size > 5000


def test_report_lists_every_scenario_beside_the_paper(quick_doc):
    doc, folder = quick_doc
    text = (folder / "report.md").read_text()
    assert doc["quick"] and doc["config"]["iterations"] == 2 and len(doc["scenarios"]) == 2
    assert "| sum tau^2 vs fixed height at learned offset C |" in text and "+25.0 %" in text
    for s in doc["scenarios"]:
        assert f"| {s['step_length_m']:.2f} | {s['step_period_s']:.1f} | {1e3 * s['params']['C']:.1f} |" in text
    assert f"{100 * doc['summary']['mean_reduction_vs_offset']:+.1f} %" in text


def test_figures_exist_and_are_linked(quick_doc):
    doc, folder = quick_doc
    text = (folder / "report.md").read_text()
    names = ["heatmap_reduction.png", "convergence_all.png", "convergence_L0.10_T0.4.png",
             "height_L0.10_T0.4.png", "height_L0.14_T0.6.png", "fixed_heights_L0.10_T0.4.png"]
    for n in names:
        assert _is_png(folder / "figures" / n), n
        assert f"(figures/{n})" in text
    assert not [p for p in (folder / "figures").iterdir() if p.name.startswith(".")]


def test_figures_skip_unfinished_scenarios(tmp_path):
    s = {"robot": "nao-v5", "step_length_m": 0.1, "step_period_s": 0.4, "status": "failed",
         "convergence": []}
    assert figures.write_scenario_figures(s, tmp_path) == {}
    assert figures.plot_heatmap({"robot": "nao-v5", "scenarios": [s]}, tmp_path / "h.png") is None
