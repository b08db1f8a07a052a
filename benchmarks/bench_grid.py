"""The whole paper grid at fixed height: 4 step lengths x 3 periods x 2 robots, one 10 s walk each.

Each cell is the walk ``zmpwalk walk --json`` makes by default: the baseline fixed height
(:func:`zmpwalk.sim.baseline_height.baseline_height`: the reach rule, lowered in 2 mm steps until
the simulated walk stays up, open loop) and the walk's default options (multi-body correction,
foot roll default, balance feedback on: :func:`zmpwalk.sim.feedback.simulate_feedback`);
``--height rule`` walks at the reach rule itself, ``--feedback off`` open loop, ``--gait
quintic`` with the quintic swing and the knee-only height rule (``zmpwalk walk --gait quintic``;
default: the default motor-safe gait, cruise swing + the speed-keeping height rule).

Prints one JSON object: ``cells`` (one row per robot and speed) and ``summary`` per robot. A row has

* ``walks``: the walk was planned, did not fall and covered >= ``--min-ratio`` (0.95) of the
  commanded distance (the issue-11 criterion, as ``zmpwalk walk --json`` measures it);
* ``distance_ratio``: torso travel / commanded travel of the feet midpoint;
* ``peak_speed_ratio``, ``peak_speed_joint``: the fastest joint target over its motor's speed
  limit, before the servo's clip (:func:`zmpwalk.walking.speed.target_speed_report`);
* ``sum_tau2`` [N^2 m^2], ``zmp_rms_error_m``, ``time_to_fall_s``, ``height_m`` (the fixed height),
  ``rule_height_m`` (the reach rule's);
* ``swing_preset``: the cell's swing (:mod:`zmpwalk.walking.swing_choice`, as ``zmpwalk walk
  --json`` reports it; None for the quintic gait, foot roll, or gait parameters that set it);
* ``status``/``message``: a walk that cannot be planned names the binding limit (reach or the
  joint and its range) instead of a walk's numbers.

Usage: ``python benchmarks/bench_grid.py [--robot nao-v5] [--duration 10] [--nthread 2]
[--foot-roll auto|on|off] [--gait motor-safe|quintic] [--height fixed|rule] [--feedback on|off]
[--gait-param NAME=VALUE ...] [--cells L,T ...] [--out grid.json]``. ``--cells`` walks only those
cells (re-measuring the cells a change touched; the summary then counts them only,
``benchmarks/merge_cells.py`` merges them into a full-grid file). Deterministic: the same code
gives the same numbers.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from dataclasses import replace

from zmpwalk.atomic import atomic_write_text
from zmpwalk.errors import ZmpWalkError
from zmpwalk.robot import ROBOT_NAMES
from zmpwalk.sim.baseline_height import baseline_height
from zmpwalk.sim.episode import prepare, simulate
from zmpwalk.walking import WalkSpec, height_terms
from zmpwalk.walking.gait_setup import foot_roll_default
from zmpwalk.walking.speed import target_speed_report
from zmpwalk.walking.swing_choice import walk_preset

STEP_LENGTHS = (0.06, 0.10, 0.14, 0.18)
STEP_PERIODS = (0.4, 0.6, 0.8)


def _finite(v):
    return v if not isinstance(v, float) or math.isfinite(v) else None


def grid(robots, duration: float, nthread: int, min_ratio: float, foot_roll: bool | None = None,
         height: str = "fixed", feedback: bool = True, motor_safe: bool = True,
         gait_params: tuple = (), cells=None) -> dict:
    """``cells``: the (step length, period) pairs to walk (default: all 12 per robot)."""
    rows = []
    for robot in robots:
        prepared, pending = [], []
        for L in STEP_LENGTHS:
            for T in STEP_PERIODS:
                if cells is not None and (L, T) not in cells:
                    continue
                spec = WalkSpec(robot, L, T, duration=duration, foot_roll=foot_roll,
                                motor_safe=motor_safe, gait_params=gait_params)
                row = {"robot": robot, "step_length_m": L, "step_period_s": T}
                try:
                    roll = foot_roll if foot_roll is not None else foot_roll_default(robot, L, T)
                    row["swing_preset"] = walk_preset(robot, L, T, motor_safe, roll,
                                                      dict(gait_params))
                    row["rule_height_m"] = float(height_terms(spec)[0])
                    if height == "fixed":
                        spec = replace(spec, height=(baseline_height(spec, nthread=nthread).height,
                                                     0.0, 0.0, 0.0, 0.0))
                    p = prepare(spec)
                except ZmpWalkError as exc:
                    rows.append({**row, "status": type(exc).__name__, "message": str(exc),
                                 "walks": False})
                    continue
                sp = target_speed_report(p.sm.robot, p.targets.t, p.targets.ctrl)
                row.update(height_m=float(height_terms(spec)[0]), peak_speed_ratio=sp.peak_ratio,
                           peak_speed_joint=sp.joint)
                prepared.append(p)
                pending.append(row)
        if feedback:
            from zmpwalk.sim.feedback import simulate_feedback

            results = []
            for p in prepared:
                try:
                    results.append(simulate_feedback([p], feedback=True, nthread=nthread)[0])
                except ZmpWalkError as exc:  # e.g. the feedback's reference IK leaves a joint range
                    results.append(exc)
        else:
            results = simulate(prepared, nthread=nthread)
        for row, res in zip(pending, results, strict=True):
            if isinstance(res, ZmpWalkError):
                rows.append({**row, "status": type(res).__name__, "message": str(res), "walks": False})
                continue
            if res.status != "ok":
                rows.append({**row, "status": res.status, "message": res.message, "walks": False})
                continue
            tm = res.terms
            ratio = tm["distance_m"] / tm["commanded_distance_m"]
            rows.append({**row, "status": "ok", "walks": bool(not tm["fallen"] and ratio >= min_ratio),
                         "fallen": tm["fallen"], "distance_ratio": ratio,
                         "time_to_fall_s": tm["time_to_fall_s"], "sum_tau2": tm["sum_tau2"],
                         "zmp_rms_error_m": _finite(tm["zmp_rms_error_m"]),
                         "speed_clipped_samples": tm["speed_clipped_samples"]})
    order = {(r, L, T): i for i, (r, L, T) in enumerate(
        (r, L, T) for r in robots for L in STEP_LENGTHS for T in STEP_PERIODS)}
    rows.sort(key=lambda x: order[(x["robot"], x["step_length_m"], x["step_period_s"])])
    summary = {}
    for robot in robots:
        summary[robot] = summarise([x for x in rows if x["robot"] == robot])
    return {"gait": "motor-safe" if motor_safe else "quintic", "gait_params": dict(gait_params),
            "cells": rows, "summary": summary}


def summarise(r: list[dict]) -> dict:
    """One robot's summary of its rows: cells that walk, within the speed limits, the largest peak."""
    return {
        "walks": sum(x["walks"] for x in r), "cells": len(r),
        "within_speed_limit": sum(x.get("peak_speed_ratio", math.inf) <= 1.0 for x in r),
        "max_peak_speed_ratio": max((x["peak_speed_ratio"] for x in r if "peak_speed_ratio" in x),
                                    default=None),
    }


def _gait_params(ap, items) -> tuple:
    out = []
    for item in items:
        name, sep, value = item.partition("=")
        try:
            out.append((name, float(value)))
        except ValueError:
            ap.error(f"--gait-param {item!r}: expected NAME=VALUE with a number")
        if not sep:
            ap.error(f"--gait-param {item!r}: expected NAME=VALUE")
    return tuple(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot", choices=ROBOT_NAMES, action="append")
    ap.add_argument("--duration", type=float, default=10.0)
    ap.add_argument("--nthread", type=int, default=2)
    ap.add_argument("--min-ratio", type=float, default=0.95)
    ap.add_argument("--foot-roll", choices=("auto", "on", "off"), default="auto",
                    help="toe-off and heel-strike (auto: the robot's default)")
    ap.add_argument("--gait", choices=("motor-safe", "quintic"), default="motor-safe",
                    help="motor-safe (default): cruise swing + speed-keeping height rule; "
                    "quintic: the quintic swing + the knee-only rule")
    ap.add_argument("--height", choices=("fixed", "rule"), default="fixed",
                    help="fixed: the baseline height (walk --json's default); rule: the reach rule")
    ap.add_argument("--feedback", choices=("on", "off"), default="on",
                    help="balance feedback (on: as zmpwalk walk by default; off: open loop)")
    ap.add_argument("--gait-param", action="append", default=[], metavar="NAME=VALUE",
                    help="replace a gait field in every cell, as zmpwalk walk --gait-param (repeatable)")
    ap.add_argument("--cells", nargs="+", default=None, metavar="L,T",
                    help="only these cells, e.g. 0.14,0.4 0.18,0.6 (default: all 12 per robot)")
    ap.add_argument("--out", help="also write the JSON here (atomically)")
    a = ap.parse_args()
    cells = None
    for c in a.cells or ():
        try:
            L, T = (float(v) for v in c.split(","))
        except ValueError:
            ap.error(f"--cells {c!r}: expected L,T (metres, seconds)")
        match = [(x, y) for x in STEP_LENGTHS for y in STEP_PERIODS
                 if abs(x - L) < 1e-9 and abs(y - T) < 1e-9]
        if not match:
            ap.error(f"--cells {c!r}: not a grid cell; expected L in {STEP_LENGTHS}, T in {STEP_PERIODS}")
        cells = (cells or set()) | {match[0]}
    t0 = time.perf_counter()
    out = grid(a.robot or list(ROBOT_NAMES), a.duration, a.nthread, a.min_ratio,
               {"auto": None, "on": True, "off": False}[a.foot_roll], a.height, a.feedback == "on",
               a.gait == "motor-safe", _gait_params(ap, a.gait_param), cells)
    out["wall_s"] = time.perf_counter() - t0
    text = json.dumps(out, indent=1)
    if a.out:
        atomic_write_text(a.out, text + "\n")
    print(text)


if __name__ == "__main__":
    main()
