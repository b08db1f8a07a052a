"""Convergence of the energy measure in the physics step: every grid cell at the default step vs 4x finer.

For each robot and each of the paper's 12 cells (4 step lengths x 3 periods, at the reach rule's
fixed height, ``WalkSpec`` defaults: multi-body correction on, 10 s walks) the episode runs at
the project's physics step ``SIM_DT`` and at ``SIM_DT / 4``.
Prints JSON with, per cell: the status, ``fallen`` at both steps, ``sum_tau2`` and
``joule_energy_J`` at both steps and their relative differences (default / finer - 1). A cell
*walks* when it does not fall at the finer step; the summary gives the largest relative
difference over walking cells (goal <= ``--tolerance``, 0.02) and the cells whose fall outcome
differs between the two steps (goal: none). Unplannable cells (out of reach) are listed with
their status and no numbers. Timings and the 1-minute load average are printed beside.

Usage: ``python benchmarks/bench_convergence.py [--robots nao-v5,nao-rcss3d] [--factor 4]
[--duration 10] [--nthread 2]``
"""

from __future__ import annotations

import argparse
import json
import os
import time

import mujoco

from zmpwalk.learn.grid import STEP_LENGTHS, STEP_PERIODS
from zmpwalk.sim.episode import run_episodes
from zmpwalk.sim.model import CTRL_DT, SIM_DT, check_sim_dt
from zmpwalk.walking import WalkSpec


def _rel(a: float, b: float) -> float:
    return a / b - 1.0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", default="nao-v5,nao-rcss3d")
    ap.add_argument("--sim-dt", type=float, default=SIM_DT, help="step under test [s]")
    ap.add_argument("--factor", type=int, default=4, help="the reference step is sim_dt / factor")
    ap.add_argument("--duration", type=float, default=10.0, help="planned walk [s]")
    ap.add_argument("--nthread", type=int, default=2)
    ap.add_argument("--tolerance", type=float, default=0.02)
    args = ap.parse_args()
    dt = check_sim_dt(args.sim_dt)
    fine = check_sim_dt(dt / args.factor)
    load_start = os.getloadavg()[0]
    cells, wall = [], {"default": 0.0, "fine": 0.0}
    for robot in args.robots.split(","):
        specs = [WalkSpec(robot, L, T, duration=args.duration)
                 for L in STEP_LENGTHS for T in STEP_PERIODS]
        t0 = time.perf_counter()
        coarse = run_episodes(specs, nthread=args.nthread, sim_dt=dt)
        t1 = time.perf_counter()
        ref = run_episodes(specs, nthread=args.nthread, sim_dt=fine)
        wall["default"] += t1 - t0
        wall["fine"] += time.perf_counter() - t1
        for spec, a, b in zip(specs, coarse, ref, strict=True):
            row = {"robot": robot, "step_length_m": spec.step_length,
                   "step_period_s": spec.step_period, "status": a.status}
            if a.status == "ok" and b.status == "ok":
                ta, tb = a.terms, b.terms
                row.update({
                    "walks": not tb["fallen"],
                    "fallen": [ta["fallen"], tb["fallen"]],
                    "same_fall_outcome": ta["fallen"] == tb["fallen"],
                    "sum_tau2": [ta["sum_tau2"], tb["sum_tau2"]],
                    "joule_energy_J": [ta["joule_energy_J"], tb["joule_energy_J"]],
                    "rel_diff_sum_tau2": _rel(ta["sum_tau2"], tb["sum_tau2"]),
                    "rel_diff_joule": _rel(ta["joule_energy_J"], tb["joule_energy_J"]),
                    "distance_m": [ta["distance_m"], tb["distance_m"]],
                })
            else:
                row["message"] = a.message or b.message
            cells.append(row)
    walking = [c for c in cells if c.get("walks")]
    worst = max((max(abs(c["rel_diff_sum_tau2"]), abs(c["rel_diff_joule"])) for c in walking),
                default=float("nan"))
    mismatch = [f"{c['robot']} {c['step_length_m']:g}/{c['step_period_s']:g}"
                for c in cells if c.get("same_fall_outcome") is False]
    out = {
        "sim_dt_s": dt, "reference_sim_dt_s": fine, "ctrl_dt_s": CTRL_DT,
        "episode_duration_s": args.duration, "tolerance": args.tolerance,
        "n_cells": len(cells), "n_walking": len(walking),
        "max_abs_rel_diff_walking": worst,
        "fall_outcome_mismatches": mismatch,
        "converged": bool(walking) and worst <= args.tolerance and not mismatch,
        "cells": cells,
        "wall_s": wall, "nthread": args.nthread, "cpu_count": os.cpu_count(),
        "load_average_1min_at_start": load_start, "load_average_1min_at_end": os.getloadavg()[0],
        "mujoco": mujoco.__version__,
    }
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
