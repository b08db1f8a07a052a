"""Convergence of the energy measure in the physics step: every grid cell at a step vs finer ones.

For each robot and each of the paper's 12 cells (4 step lengths x 3 periods; the default
motor-safe gait, multi-body correction on, 10 s walks) the walk is planned once (plan + IK) and
simulated at the step under test ``--sim-dt`` (default: the project's ``SIM_DT``, 0.625 ms) and
at ``sim_dt / f`` for each ``f`` of ``--factors`` (default 2,4; the last is the reference), with
the integrator ``--integrator`` (default: the project's, ``euler``; both defaults are
``ZMPWALK_PHYSICS``'s when it is set). The height is the one ``zmpwalk walk`` uses (``--height
baseline``: the baseline fixed height, chosen once at the default physics, the project's or
``ZMPWALK_PHYSICS``'s, and then held fixed, so that only the step changes between the columns)
or the reach rule (``--height rule``). ``--feedback on`` closes the balance loop (the default
law of ``zmpwalk walk --feedback on``, the touch zones averaged over each control period;
``--touch-average off`` reads them at the last physics step); the default is the open-loop walk.

Prints JSON (and writes it atomically to ``--out`` when given) with, per cell: the status, the
height, ``fallen``, ``sum_tau2`` and ``joule_energy_J`` at every step (coarsest first) and the
relative differences of the step under test against the reference (test / reference - 1). A
cell *walks* when it does not fall at the reference step; the summary gives the largest relative
difference over walking cells (goal <= ``--tolerance``, 0.02), the cells whose fall outcome
differs between the step under test and the reference (goal: none) and, from the three steps,
the observed order of convergence ``log2(|e(h) - e(h/2)| / |e(h/2) - e(h/4)|)`` per cell (only
with the default factors). Unplannable cells are listed with their status and no numbers.
With ``--converged-dt S`` every walk also runs at that much finer step (integrator
``--converged-integrator``) and each column gets its difference from it
(``rel_diff_*_vs_converged``): a check that the reference itself is converged (with the
``implicitfast`` integrator, the previous default, a 4x finer step can agree with the step under
test and both be far from the limit, see the module docstring of ``zmpwalk.sim.model``).
Timings and the 1-minute load average are printed beside.

Usage: ``python benchmarks/bench_convergence.py [--robots nao-v5,nao-rcss3d] [--sim-dt S]
[--factors 2,4] [--integrator implicitfast|euler] [--height baseline|rule] [--feedback on|off]
[--touch-average on|off]
[--converged-dt S [--converged-integrator I]] [--duration 10] [--nthread 1] [--out FILE]``
"""

from __future__ import annotations

import argparse
import json
import math
import os
import time
from dataclasses import replace

import mujoco

from zmpwalk.atomic import atomic_write_text
from zmpwalk.errors import ZmpWalkError
from zmpwalk.learn.grid import STEP_LENGTHS, STEP_PERIODS
from zmpwalk.sim.baseline_height import baseline_height
from zmpwalk.sim.episode import prepare_targets, simulate
from zmpwalk.sim.model import CTRL_DT, INTEGRATORS, check_sim_dt, default_physics
from zmpwalk.walking import WalkSpec, prepare_walk


def _rel(a: float, b: float) -> float:
    return a / b - 1.0


def _order(e: list[float]) -> float | None:
    """Observed order from three values at h, h/2, h/4 (None when undefined)."""
    d1, d2 = abs(e[0] - e[1]), abs(e[1] - e[2])
    if d1 == 0.0 or d2 == 0.0:
        return None
    return math.log2(d1 / d2)


def _worst_vs_converged(walking: list[dict]) -> list[float] | None:
    """Per column, the largest |difference| from the converged reference over walking cells."""
    rows = [c for c in walking if "rel_diff_sum_tau2_vs_converged" in c]
    if not rows:
        return None
    n = len(rows[0]["rel_diff_sum_tau2_vs_converged"])
    return [max(max(abs(c["rel_diff_sum_tau2_vs_converged"][k]), abs(c["rel_diff_joule_vs_converged"][k]))
                for c in rows) for k in range(n)]


def _simulate(prepared, feedback: bool, nthread: int, touch_average: bool = False):
    if feedback:
        from zmpwalk.sim.feedback import simulate_feedback

        return simulate_feedback(prepared, feedback=True, nthread=nthread,
                                 touch_average=touch_average)
    return simulate(prepared, nthread=nthread)


def robot_cells(robot: str, dts: list[float], integrator: str, height: str, feedback: bool,
                duration: float, nthread: int, wall: dict,
                converged: tuple[float, str] | None = None,
                touch_average: bool = False) -> list[dict]:
    rows, walks = [], []
    for L in STEP_LENGTHS:
        for T in STEP_PERIODS:
            spec = WalkSpec(robot, L, T, duration=duration)
            row = {"robot": robot, "step_length_m": L, "step_period_s": T}
            t0 = time.perf_counter()
            try:
                if height == "baseline":
                    spec = replace(spec, height=(baseline_height(spec, nthread=nthread).height,
                                                 0.0, 0.0, 0.0, 0.0))
                walk = prepare_walk(spec)
            except ZmpWalkError as exc:
                rows.append({**row, "status": type(exc).__name__, "message": str(exc)})
                continue
            finally:
                wall["plan"] += time.perf_counter() - t0
            row["height_m"] = float(walk.height[0])
            rows.append(row)
            walks.append((row, spec, walk))
    results = {}
    for dt in dts:
        t0 = time.perf_counter()
        prepared = [prepare_targets(spec, w.plan, w.targets, w.correction, dt, integrator)
                    for _, spec, w in walks]
        results[dt] = _simulate(prepared, feedback, nthread, touch_average) if prepared else []
        wall[f"{dt:.9g}"] = wall.get(f"{dt:.9g}", 0.0) + time.perf_counter() - t0
    conv = None
    if converged is not None:
        t0 = time.perf_counter()
        prepared = [prepare_targets(spec, w.plan, w.targets, w.correction, *converged)
                    for _, spec, w in walks]
        conv = _simulate(prepared, feedback, nthread, touch_average) if prepared else []
        wall["converged"] = wall.get("converged", 0.0) + time.perf_counter() - t0
    for i, (row, _, _) in enumerate(walks):
        rs = [results[dt][i] for dt in dts]
        row["status"] = rs[0].status
        if any(r.status != "ok" for r in rs):
            row["message"] = next(r.message for r in rs if r.status != "ok")
            continue
        t = [r.terms for r in rs]
        s = [x["sum_tau2"] for x in t]
        j = [x["joule_energy_J"] for x in t]
        row.update({
            "walks": not t[-1]["fallen"],
            "fallen": [x["fallen"] for x in t],
            "same_fall_outcome": t[0]["fallen"] == t[-1]["fallen"],
            "sum_tau2": s,
            "joule_energy_J": j,
            "rel_diff_sum_tau2": _rel(s[0], s[-1]),
            "rel_diff_joule": _rel(j[0], j[-1]),
            "distance_m": [x["distance_m"] for x in t],
            "zmp_rms_error_m": [x["zmp_rms_error_m"] for x in t],
        })
        if conv is not None and conv[i].status == "ok":
            c = conv[i].terms
            row.update({
                "converged_fallen": c["fallen"],
                "converged_sum_tau2": c["sum_tau2"],
                "converged_joule_energy_J": c["joule_energy_J"],
                "rel_diff_sum_tau2_vs_converged": [_rel(x, c["sum_tau2"]) for x in s],
                "rel_diff_joule_vs_converged": [_rel(x, c["joule_energy_J"]) for x in j],
            })
        if len(dts) == 3 and math.isclose(dts[1], dts[0] / 2) and math.isclose(dts[2], dts[0] / 4):
            row["order_sum_tau2"] = _order(s)
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", default="nao-v5,nao-rcss3d")
    d_integrator, d_dt = default_physics()  # the project's, or ZMPWALK_PHYSICS when set
    ap.add_argument("--sim-dt", type=float, default=d_dt, help="step under test [s]")
    ap.add_argument("--factors", default="2,4",
                    help="finer steps sim_dt / f, comma separated; the last is the reference")
    ap.add_argument("--integrator", choices=INTEGRATORS, default=d_integrator)
    ap.add_argument("--height", choices=("baseline", "rule"), default="baseline")
    ap.add_argument("--feedback", choices=("on", "off"), default="off")
    ap.add_argument("--touch-average", choices=("on", "off"), default="on",
                    help="with --feedback on: the controller reads the touch zones averaged over "
                    "the control period (on, the feedback's default) or at the last physics "
                    "step (off)")
    ap.add_argument("--duration", type=float, default=10.0, help="planned walk [s]")
    ap.add_argument("--nthread", type=int, default=1)
    ap.add_argument("--tolerance", type=float, default=0.02)
    ap.add_argument("--converged-dt", type=float, default=None,
                    help="also run every walk at this (much finer) step with "
                    "--converged-integrator and report each column's difference from it")
    ap.add_argument("--converged-integrator", choices=INTEGRATORS, default=d_integrator)
    ap.add_argument("--out", default=None, help="also write the JSON here (atomically)")
    args = ap.parse_args()
    dt = check_sim_dt(args.sim_dt)
    factors = [int(f) for f in args.factors.split(",")]
    dts = [dt] + [check_sim_dt(dt / f) for f in factors]
    converged = (None if args.converged_dt is None
                 else (check_sim_dt(args.converged_dt), args.converged_integrator))
    load_start = os.getloadavg()[0]
    wall = {"plan": 0.0}
    cells = []
    for robot in args.robots.split(","):
        cells += robot_cells(robot, dts, args.integrator, args.height, args.feedback == "on",
                             args.duration, args.nthread, wall, converged,
                             args.touch_average == "on")
    walking = [c for c in cells if c.get("walks")]
    worst = max((max(abs(c["rel_diff_sum_tau2"]), abs(c["rel_diff_joule"])) for c in walking),
                default=None)
    within = sum(max(abs(c["rel_diff_sum_tau2"]), abs(c["rel_diff_joule"])) <= args.tolerance
                 for c in walking)
    mismatch = [f"{c['robot']} {c['step_length_m']:g}/{c['step_period_s']:g}"
                for c in cells if c.get("same_fall_outcome") is False]
    out = {
        "sim_dt_s": dt, "finer_sim_dt_s": dts[1:], "reference_sim_dt_s": dts[-1],
        "integrator": args.integrator, "ctrl_dt_s": CTRL_DT, "height": args.height,
        "feedback": args.feedback == "on",
        "touch_average": args.feedback == "on" and args.touch_average == "on",
        "gait": "motor-safe",
        "episode_duration_s": args.duration, "tolerance": args.tolerance,
        "n_cells": len(cells), "n_walking": len(walking), "n_within_tolerance": int(within),
        "max_abs_rel_diff_walking": worst,
        "fall_outcome_mismatches": mismatch,
        "converged": worst is not None and worst <= args.tolerance and not mismatch,
        "converged_reference": (None if converged is None else
                                {"sim_dt_s": converged[0], "integrator": converged[1]}),
        "max_abs_rel_diff_vs_converged_walking": _worst_vs_converged(walking),
        "cells": cells,
        "wall_s": wall, "nthread": args.nthread, "cpu_count": os.cpu_count(),
        "load_average_1min_at_start": load_start, "load_average_1min_at_end": os.getloadavg()[0],
        "mujoco": mujoco.__version__,
    }
    text = json.dumps(out, indent=2, allow_nan=False)
    if args.out:
        atomic_write_text(args.out, text + "\n")
    print(text)


if __name__ == "__main__":
    main()
