"""Merge re-measured grid cells into a full-grid benchmark file and recompute its summary.

A change that touches a few cells of the grid (for example the swing presets of
:mod:`zmpwalk.walking.swing_choice`) is re-measured with ``--cells`` on those cells only; this
replaces (or adds) those cells' rows in the file measured before, keeps every other row as it
was, and recomputes the summary with the benchmark's own function. Kinds:

* ``grid``: ``benchmarks/bench_grid.py`` (rows keyed by robot, step length, period);
* ``zmp_tracking``: ``benchmarks/bench_zmp_tracking.py`` (the same keys; the modes must match);
* ``pushes``: ``benchmarks/bench_pushes.py`` (per robot: the cell rows, the walkable list, the push
  and model-error tables of each mode; modes, directions and forces must match).

The merged file keeps the first file's indentation and records what came from where under ``merged_cells`` (the cells replaced, the
re-measured file's ``wall_s``); the top-level ``wall_s`` stays the first file's.

Usage: ``python benchmarks/merge_cells.py {grid,zmp_tracking,pushes} OLD.json NEW.json --out
MERGED.json [--note TEXT]``. Prints the merged summary.
"""

from __future__ import annotations

import argparse
import copy
import importlib.util
import json
import sys
from pathlib import Path

from zmpwalk.atomic import atomic_write_text
from zmpwalk.jsonsafe import json_safe

HERE = Path(__file__).resolve().parent
LENGTHS = (0.06, 0.10, 0.14, 0.18)
PERIODS = (0.4, 0.6, 0.8)


def _bench(name: str):
    spec = importlib.util.spec_from_file_location(name, HERE / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod


def _order(robot_order, key) -> tuple:
    robot, L, T = key
    return (robot_order.index(robot), min(range(4), key=lambda i: abs(LENGTHS[i] - L)),
            min(range(3), key=lambda i: abs(PERIODS[i] - T)))


def _key(row: dict, robot: str | None = None) -> tuple:
    return (robot or row["robot"], round(row["step_length_m"], 6), round(row["step_period_s"], 6))


def merge_rows(old_rows: list[dict], new_rows: list[dict], robot_order) -> tuple[list[dict], list]:
    """Old rows with the new ones replacing (or added to) those of the same cell, in grid order."""
    rows = {_key(r): r for r in old_rows}
    replaced = []
    for r in new_rows:
        rows[_key(r)] = r
        replaced.append(list(_key(r)))
    return [rows[k] for k in sorted(rows, key=lambda k: _order(robot_order, k))], replaced


def merge_grid(old: dict, new: dict) -> tuple[dict, list]:
    if old.get("gait") != new.get("gait") or old.get("gait_params", {}) != new.get("gait_params", {}):
        raise SystemExit("grid files of different gaits or gait parameters; expected the same")
    robots = list(dict.fromkeys([*old["summary"], *new["summary"]]))
    out = copy.deepcopy(old)
    out["cells"], replaced = merge_rows(old["cells"], new["cells"], robots)
    summarise = _bench("bench_grid").summarise
    out["summary"] = {r: summarise([x for x in out["cells"] if x["robot"] == r]) for r in robots}
    return out, replaced


def merge_zmp_tracking(old: dict, new: dict) -> tuple[dict, list]:
    if old["modes"] != new["modes"] or old.get("duration_s") != new.get("duration_s"):
        raise SystemExit("zmp_tracking files of different modes or durations; expected the same")
    robots = list(dict.fromkeys([c["robot"] for c in old["cells"]] + [c["robot"] for c in new["cells"]]))
    out = copy.deepcopy(old)
    out.pop("cells_measured", None)
    out["cells"], replaced = merge_rows(old["cells"], new["cells"], robots)
    out["summary"] = _bench("bench_zmp_tracking").summarise(out["cells"], robots, old["modes"])
    return out, replaced


def merge_pushes(old: dict, new: dict) -> tuple[dict, list]:
    for k in ("modes", "directions", "push_duration_s", "sagittal_N", "lateral_N", "gains"):
        if old.get(k) != new.get(k):
            raise SystemExit(f"pushes files with different {k!r} ({old.get(k)!r} vs {new.get(k)!r}); "
                             "expected the same")
    out = copy.deepcopy(old)
    replaced = []
    for robot, t in new["robots"].items():
        o = out["robots"].setdefault(robot, {"cells": [], "walkable": [], "pushes": {}, "model_errors": {}})
        names = {f"{r['step_length_m']:g}/{r['step_period_s']:g}" for r in t["cells"]}
        o["cells"], rep = merge_rows([{**r, "robot": robot} for r in o["cells"]],
                                     [{**r, "robot": robot} for r in t["cells"]], [robot])
        for r in o["cells"]:
            r.pop("robot")
        replaced += rep
        o["walkable"] = [[r["step_length_m"], r["step_period_s"]] for r in o["cells"] if r["walkable"]]
        for table in ("pushes", "model_errors"):
            for mode in old["modes"]:
                kept = {c: v for c, v in o[table].get(mode, {}).items() if c not in names}
                kept.update(t[table][mode])
                o[table][mode] = {f"{L:g}/{T:g}": kept[f"{L:g}/{T:g}"] for L, T in o["walkable"]}
    pushes = _bench("bench_pushes")
    for d in [d for d in pushes.DIRECTIONS if d not in old["directions"]]:
        del pushes.DIRECTIONS[d]
    out["summary"] = pushes.summary(out["robots"], old["modes"])
    return out, replaced


MERGERS = {"grid": merge_grid, "zmp_tracking": merge_zmp_tracking, "pushes": merge_pushes}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("kind", choices=sorted(MERGERS))
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--out", required=True)
    ap.add_argument("--note", default=None, help="what the re-measured cells changed (kept in the file)")
    a = ap.parse_args()
    text = Path(a.old).read_text()
    old, new = json.loads(text), json.loads(Path(a.new).read_text())
    lines = text.splitlines()
    indent = len(lines[1]) - len(lines[1].lstrip(" ")) if len(lines) > 1 else 1  # the old file's
    out, replaced = MERGERS[a.kind](old, new)
    out["merged_cells"] = [*old.get("merged_cells", []),
                           {"cells": replaced, "from": Path(a.new).name, "wall_s": new.get("wall_s"),
                            "note": a.note}]
    atomic_write_text(a.out, json.dumps(json_safe(out), indent=indent or None, allow_nan=False) + "\n")
    print(json.dumps(json_safe(out["summary"]), indent=1, allow_nan=False))


if __name__ == "__main__":
    main()
