"""benchmarks/merge_cells.py: re-measured cells replace their rows, the others stay, summaries follow."""

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

BENCH = Path(__file__).resolve().parents[1] / "benchmarks"


def _load(name):
    spec = importlib.util.spec_from_file_location(name, BENCH / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod


def _grid_row(robot, L, T, walks, peak):
    return {"robot": robot, "step_length_m": L, "step_period_s": T, "walks": walks,
            "peak_speed_ratio": peak, "status": "ok"}


def test_grid_merge_replaces_adds_and_resummarises(tmp_path):
    old = {"gait": "motor-safe", "gait_params": {}, "wall_s": 5.0,
           "cells": [_grid_row("nao-v5", 0.06, 0.4, True, 0.9), _grid_row("nao-v5", 0.14, 0.4, True, 1.14),
                     {"robot": "nao-v5", "step_length_m": 0.18, "step_period_s": 0.4, "walks": False,
                      "status": "Infeasible", "message": "out of reach"}],
           "summary": {"nao-v5": {}}}
    new = {"gait": "motor-safe", "gait_params": {}, "wall_s": 2.0,
           "cells": [_grid_row("nao-v5", 0.18, 0.4, True, 1.07), _grid_row("nao-v5", 0.14, 0.4, True, 1.0)],
           "summary": {"nao-v5": {}}}
    (tmp_path / "old.json").write_text(json.dumps(old))
    (tmp_path / "new.json").write_text(json.dumps(new))
    out = tmp_path / "m.json"
    subprocess.run([sys.executable, str(BENCH / "merge_cells.py"), "grid", str(tmp_path / "old.json"),
                    str(tmp_path / "new.json"), "--out", str(out)], check=True, capture_output=True)
    m = json.loads(out.read_text())
    assert [(c["step_length_m"], c["step_period_s"]) for c in m["cells"]] == [(0.06, 0.4), (0.14, 0.4), (0.18, 0.4)]
    assert m["cells"][0] == old["cells"][0]  # untouched row kept as it was
    assert m["cells"][1]["peak_speed_ratio"] == 1.0 and m["cells"][2]["walks"] is True
    assert m["summary"]["nao-v5"] == {"walks": 3, "cells": 3, "within_speed_limit": 2,
                                      "max_peak_speed_ratio": 1.07}
    assert m["wall_s"] == 5.0 and m["merged_cells"][0]["wall_s"] == 2.0
    assert m["merged_cells"][0]["cells"] == [["nao-v5", 0.18, 0.4], ["nao-v5", 0.14, 0.4]]


def _push_cell(L, T, walkable, rms):
    mode = {"fallen": False, "time_to_fall_s": 10.0, "zmp_rms_error_m": rms, "cop_in_support_ss": 1.0,
            "sum_tau2": 1.0, "distance_m": 1.0, "capture_steps": 0}
    return {"step_length_m": L, "step_period_s": T, "height_m": 0.25, "walkable": walkable,
            "off": dict(mode), "on": dict(mode)}


def _pushes_doc(cells, falls):
    walk = [c for c in cells if c["walkable"]]
    name = [f"{c['step_length_m']:g}/{c['step_period_s']:g}" for c in walk]
    return {"modes": ["off", "on"], "directions": ["+x", "-x", "+y", "-y"], "push_duration_s": 0.05,
            "sagittal_N": 30.0, "lateral_N": 20.0, "gains": None, "wall_s": 1.0,
            "robots": {"nao-v5": {
                "cells": cells, "walkable": [[c["step_length_m"], c["step_period_s"]] for c in walk],
                "pushes": {m: {n: {"+x": list(falls.get((m, n), [])), "-x": [], "+y": [], "-y": []}
                               for n in name} for m in ("off", "on")},
                "model_errors": {m: {n: {"mass_0.9": False, "mass_1.1": False, "friction_0.5": False}
                                     for n in name} for m in ("off", "on")}}}}


def test_pushes_merge_drops_old_tables_of_replaced_cells():
    merge = _load("merge_cells")
    old = _pushes_doc([_push_cell(0.06, 0.4, True, 0.012), _push_cell(0.14, 0.4, True, 0.030),
                       _push_cell(0.18, 0.6, False, 0.1)], {("off", "0.14/0.4"): [1, 2], ("on", "0.06/0.4"): [3]})
    new = _pushes_doc([_push_cell(0.14, 0.4, True, 0.009), _push_cell(0.18, 0.6, True, 0.008)],
                      {("off", "0.18/0.6"): [5]})
    m, replaced = merge.merge_pushes(old, new)
    t = m["robots"]["nao-v5"]
    assert t["walkable"] == [[0.06, 0.4], [0.14, 0.4], [0.18, 0.6]]
    assert t["pushes"]["off"]["0.14/0.4"]["+x"] == []  # the re-measured cell's new table
    assert t["pushes"]["on"]["0.06/0.4"]["+x"] == [3]  # an untouched cell's old one
    s = m["summary"]
    assert s["off"]["push_falls"] == 1 and s["on"]["push_falls"] == 1
    assert s["on"]["walkable_cells"] == 3 and s["on"]["push_episodes"] == 3 * 4 * 8
    assert s["on"]["cells_zmp_rms_le_10mm"] == 2
    assert replaced == [["nao-v5", 0.14, 0.4], ["nao-v5", 0.18, 0.6]]
