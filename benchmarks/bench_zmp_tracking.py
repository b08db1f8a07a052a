"""How well the simulated walk puts its CoP where it planned its ZMP, over the paper's grid.

For every cell (step lengths 0.06/0.10/0.14/0.18 m x periods 0.4/0.6/0.8 s, both robots) and every
*mode* (a set of :class:`zmpwalk.walking.WalkSpec` fields, plus ``feedback``: the closed-loop
balance of :func:`zmpwalk.sim.feedback.simulate_feedback`; default modes ``pendulum``: multibody
off, ``multibody``: multibody on, ``feedback``: multibody on with feedback), 10 s walks:

* the planned whole-body ZMP's max distance from the reference before and after the multi-body
  correction (:func:`zmpwalk.walking.multibody.correct_plan`, pure NumPy, at the rule height);
* at two fixed heights, ``rule`` (the reach rule, the same height for every mode) and
  ``baseline`` (:func:`zmpwalk.sim.baseline_height.baseline_height` of that mode's plan: the
  highest 2 mm step at or below the rule whose open-loop walk stays up, as ``zmpwalk walk``
  uses it with and without feedback): ``walks`` (status ok, no fall),
  ``zmp_rms_error_m`` (measured CoP vs planned ZMP reference, up to a fall),
  ``ss_cop_inside`` (fraction of single-support samples with the CoP inside the planned support
  polygon, :mod:`zmpwalk.sim.cop_support`), ``sum_tau2``, ``distance_m``;
* ``summary``: per robot, mode and height kind the cells that walk, the largest and mean
  ``zmp_rms_error_m`` and the smallest ``ss_cop_inside`` over them; and per robot and period the
  largest planned whole-body ZMP error before and after the correction.

Prints one JSON object (also written atomically with ``--out``). Usage::

    python benchmarks/bench_zmp_tracking.py [--robots nao-v5 nao-rcss3d] [--out zmp.json]
        [--mode NAME:field=value,...]... [--nthread 2] [--duration 10] [--cells 0.14,0.4 ...]

``--mode`` replaces the default modes, e.g. ``--mode open:multibody=off`` ``--mode
fb:multibody=on,feedback=on`` (values: on/off, true/false, none, numbers); ``--cells L,T ...``
measures only those cells of the grid (re-measuring the cells a change touched; the summary then
covers them only, ``benchmarks/merge_cells.py`` merges them into a full-grid file); with ``feedback=on``,
:class:`~zmpwalk.balance.BalanceGains` fields set the gains, e.g. ``--mode
old:feedback=on,swing_z=0,swing_level=0,force_diff=0.0005,force_diff_stand=none``. The recorded walks run in one rollout per robot and length over
``--nthread`` threads, the rule walk once when it is also the baseline.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import platform
import time

import numpy as np

from zmpwalk.atomic import atomic_write_json
from zmpwalk.balance import BalanceGains
from zmpwalk.errors import ZmpWalkError
from zmpwalk.jsonsafe import json_safe
from zmpwalk.robot import get_robot
from zmpwalk.sim.baseline_height import baseline_height
from zmpwalk.sim.cop_support import single_support_inside
from zmpwalk.sim.episode import prepare, simulate
from zmpwalk.walking import WalkSpec, fixed_height, plan_and_targets
from zmpwalk.walking.multibody import correct_plan

LENGTHS = (0.06, 0.10, 0.14, 0.18)
PERIODS = (0.4, 0.6, 0.8)
DEFAULT_MODES = {"pendulum": {"multibody": False}, "multibody": {"multibody": True},
                 "feedback": {"multibody": True, "feedback": True}}
#: Mode keys that are simulation options, not WalkSpec fields (plus the BalanceGains fields).
SIM_OPTIONS = ("feedback",)
GAIN_FIELDS = tuple(f.name for f in dataclasses.fields(BalanceGains) if f.name != "step")


def _value(text: str):
    t = text.strip().lower()
    if t in ("on", "true", "yes"):
        return True
    if t in ("off", "false", "no"):
        return False
    if t == "none":
        return None
    try:
        return float(t) if any(c in t for c in ".e") else int(t)
    except ValueError:
        return text.strip()


def parse_mode(text: str) -> tuple[str, dict]:
    """``NAME:field=value,...`` -> ``(NAME, {field: value})`` (fields checked against WalkSpec)."""
    name, _, rest = text.partition(":")
    fields = {f.name for f in dataclasses.fields(WalkSpec)} | set(SIM_OPTIONS) | set(GAIN_FIELDS)
    out = {}
    for item in filter(None, (s.strip() for s in rest.split(","))):
        key, _, val = item.partition("=")
        if key not in fields:
            raise SystemExit(f"--mode {text!r}: {key!r} is not a WalkSpec or BalanceGains field; expected one of "
                             f"{sorted(fields)}")
        out[key] = _value(val)
    return name.strip(), out


def _simulate(prepared, nthread: int, feedback):
    """``feedback``: False (open loop), True (the default gains) or a :class:`BalanceGains`."""
    if feedback is False:
        return simulate(prepared, nthread=nthread, record=True)
    from zmpwalk.sim.feedback import simulate_feedback

    gains = None if feedback is True else feedback
    return simulate_feedback(prepared, feedback=True, gains=gains, nthread=nthread, record=True)


def _feedback_of(over: dict):
    """A mode's feedback: False, True (default gains) or the BalanceGains its gain fields give."""
    if not over.get("feedback", False):
        return False
    gains = {k: v for k, v in over.items() if k in GAIN_FIELDS}
    return BalanceGains(**gains) if gains else True


def _rows(specs: list[WalkSpec], nthread: int, feedback=False) -> list[dict]:
    """One table row per spec; the episodes of one robot run in one batch over ``nthread``."""
    out: list[dict | None] = [None] * len(specs)
    prepared, where = [], []
    for i, spec in enumerate(specs):
        try:
            prepared.append(prepare(spec))
            where.append(i)
        except ZmpWalkError as exc:
            out[i] = {"status": type(exc).__name__, "message": str(exc), "walks": False}
    groups: dict[tuple, list[int]] = {}
    for k, p in enumerate(prepared):
        groups.setdefault((p.spec.robot, p.servo.u.shape), []).append(k)
    for ks in groups.values():
        for k, r in zip(ks, _simulate([prepared[k] for k in ks], nthread, feedback), strict=True):
            out[where[k]] = _row(r)
    return out  # type: ignore[return-value]


def _row(r) -> dict:
    if r.status != "ok":
        return {"status": r.status, "message": r.message, "walks": False}
    t, rec = r.terms, r.record
    standing = rec.t < t["time_to_fall_s"] if t["fallen"] else None
    return {
        "status": "ok", "walks": not t["fallen"], "fallen": t["fallen"],
        "time_to_fall_s": t["time_to_fall_s"], "zmp_rms_error_m": t["zmp_rms_error_m"],
        "ss_cop_inside": single_support_inside(rec.plan, rec.cop, standing),
        "sum_tau2": t["sum_tau2"], "distance_m": t["distance_m"],
        "commanded_distance_m": t["commanded_distance_m"],
        "speed_clipped_samples": t["speed_clipped_samples"],
        "multibody_zmp_max_error_m": t.get("multibody_zmp_max_error_m"),
    }


def _planned(robot: str, L: float, T: float, duration: float) -> dict:
    """Planned whole-body ZMP error before/after the correction at the rule height (no physics)."""
    try:
        rule = fixed_height(robot, L, T, duration)
        walk = plan_and_targets(get_robot(robot), L, T, (rule, 0, 0, 0, 0), duration)
        c = correct_plan(get_robot(robot), walk.plan)
    except ZmpWalkError as exc:
        return {"status": type(exc).__name__, "message": str(exc)}
    return {"status": "ok", "rule_height_m": rule, "max_error_m": list(c.max_error),
            "rms_error_m": list(c.rms_error), "iterations": c.iterations, "converged": c.converged}


def run(robots, modes: dict, duration: float, nthread: int, only=None) -> dict:
    """``only``: the (step length, period) cells to measure (default: the whole grid)."""
    cells, jobs = [], []  # jobs: (cell, mode, kind, height)
    for robot in robots:
        for L in LENGTHS:
            for T in PERIODS:
                if only is not None and (L, T) not in only:
                    continue
                cell = {"robot": robot, "step_length_m": L, "step_period_s": T,
                        "planned": _planned(robot, L, T, duration), "modes": {}}
                cells.append(cell)
                for name, over in modes.items():
                    spec = WalkSpec(robot, L, T, duration=duration,
                                    **{k: v for k, v in over.items()
                                       if k not in SIM_OPTIONS and k not in GAIN_FIELDS})
                    try:
                        rule = fixed_height(robot, L, T, duration)
                    except ZmpWalkError as exc:
                        cell["modes"][name] = {"status": type(exc).__name__, "message": str(exc)}
                        continue
                    b = baseline_height(spec, nthread=nthread)
                    cell["modes"][name] = {"rule": {"height_m": rule},
                                           "baseline": {"height_m": b.height, "search": b.as_dict()}}
                    fb = _feedback_of(over)
                    for kind, h in (("rule", rule), ("baseline", b.height)):
                        jobs.append((cell, name, kind, (dataclasses.replace(spec, height=(h, 0.0, 0.0, 0.0, 0.0)), fb)))
    unique = list(dict.fromkeys(j[3] for j in jobs))  # the rule is often the baseline: once
    rows = {}
    for fb in dict.fromkeys(u[1] for u in unique):
        todo = [u for u in unique if u[1] == fb]
        rows.update(zip(todo, _rows([u[0] for u in todo], nthread, fb), strict=True))
    for cell, name, kind, key in jobs:
        cell["modes"][name][kind].update(rows[key])
    return {"cells": cells, "summary": summarise(cells, robots, modes)}


def summarise(cells, robots, modes) -> dict:
    out: dict = {"tracking": {}, "planned_max_error_mm": {}}
    for robot in robots:
        mine = [c for c in cells if c["robot"] == robot]
        for name in modes:
            for kind in ("rule", "baseline"):
                rows = [c["modes"][name][kind] for c in mine if kind in c["modes"].get(name, {})]
                walk = [r for r in rows if r.get("walks")]
                z = [r["zmp_rms_error_m"] for r in walk]
                ins = [r["ss_cop_inside"] for r in walk]
                out["tracking"][f"{robot}/{name}/{kind}"] = {
                    "cells_walking": len(walk), "cells": len(rows),
                    "zmp_rms_error_max_m": max(z) if z else None,
                    "zmp_rms_error_mean_m": float(np.mean(z)) if z else None,
                    "ss_cop_inside_min": min(ins) if ins else None,
                    "cells_zmp_rms_le_10mm": sum(v <= 0.010 for v in z),
                    "cells_ss_inside_ge_99pct": sum(v >= 0.99 for v in ins),
                }
        for T in PERIODS:
            p = [c["planned"] for c in mine if c["step_period_s"] == T and c["planned"]["status"] == "ok"]
            if p:
                out["planned_max_error_mm"][f"{robot}/{T:g}"] = {
                    "before": 1e3 * max(x["max_error_m"][0] for x in p),
                    "after": 1e3 * max(x["max_error_m"][-1] for x in p), "cells": len(p)}
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--robots", nargs="+", default=["nao-v5", "nao-rcss3d"])
    ap.add_argument("--mode", action="append", type=parse_mode, default=None)
    ap.add_argument("--duration", type=float, default=10.0)
    ap.add_argument("--nthread", type=int, default=2)
    ap.add_argument("--cells", nargs="+", default=None, metavar="L,T",
                    help="only these grid cells, e.g. 0.14,0.4 0.18,0.6 (default: all 12)")
    ap.add_argument("--out", default=None)
    args = ap.parse_args()
    modes = dict(args.mode) if args.mode else DEFAULT_MODES
    only = None
    if args.cells:
        only = set()
        for c in args.cells:
            try:
                L, T = (float(v) for v in c.split(","))
            except ValueError:
                ap.error(f"--cells {c!r}: expected L,T (metres, seconds)")
            match = [(a, b) for a in LENGTHS for b in PERIODS if abs(a - L) < 1e-9 and abs(b - T) < 1e-9]
            if not match:
                ap.error(f"--cells {c!r}: not a grid cell; expected L in {LENGTHS}, T in {PERIODS}")
            only.add(match[0])
    t0 = time.perf_counter()
    res = run(args.robots, modes, args.duration, args.nthread, only)
    res = {"benchmark": "zmp_tracking", "modes": modes, "duration_s": args.duration,
           "cells_measured": None if only is None else sorted(only),
           "wall_s": time.perf_counter() - t0, "load_avg_1min": os.getloadavg()[0],
           "machine": platform.machine(), **res}
    if args.out:
        atomic_write_json(args.out, res)
    print(json.dumps(json_safe(res), allow_nan=False))


if __name__ == "__main__":
    main()
