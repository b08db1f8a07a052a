"""Balance feedback on the grid: ZMP tracking, pushes, model errors, energy; feedback on vs off.

Prints one JSON object (``--out`` also writes it atomically). Cells: the 12-speed grid at the
baseline fixed height (:func:`zmpwalk.sim.baseline_height.baseline_height`: the highest height at
or below the reach rule whose open-loop walk stays up), 10 s walks, both robots; a cell is
*walkable* when such a height exists. Both feedback modes walk at that height. For every walkable
cell and both feedback modes:

* ``tracking``: ``zmp_rms_error_m``, ``cop_in_support_ss`` (share of single-support samples with
  the CoP in the planned support polygon), ``sum_tau2``, ``fallen`` (goals: <= 10 mm, >= 99 %).
* ``pushes``: sagittal +-``--sagittal`` N (default 30) and lateral +-``--lateral`` N (20) for
  ``--push-duration`` s (0.05: +-1.5 N s and +-1.0 N s) at the torso's CoM, at 8 phases of one
  gait cycle (two steps) starting at the first touch-down after 3 s; falls per direction within
  :data:`AFTER_PUSH` (3 s) after the push (the walk is simulated until then).
* ``model_errors``: torso mass x0.9 and x1.1, sole friction 0.5: fallen or not.
* ``max_impulse`` (``--max-impulse``, on the cells named by ``--impulse-cells``): the largest impulse
  on the ladder 0.5, 1.0, ... ``--impulse-top`` N s (force scaled, 0.05 s) survived at all 8
  phases, per direction, with every smaller rung survived too; the ladder is climbed rung by rung
  and a direction leaves it at its first fall (``--impulse-only`` skips the tables above).

Modes (``--modes``, default ``off on``): ``off`` open loop, ``on`` the balance feedback as shipped
(with the capture-point stepping), ``ankles`` the feedback without the stepping (law 6 off).

The summary counts falls per table. Usage: ``python benchmarks/bench_pushes.py [--robots nao-v5]
[--cells 0.06,0.6 0.10,0.8] [--modes off ankles on] [--max-impulse] [--nthread 2] [--out FILE]``. Episodes of one robot
and one feedback mode run through the batched stepper in batches of 32.
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import replace

import numpy as np

from zmpwalk.atomic import atomic_write_text
from zmpwalk.balance import BalanceGains
from zmpwalk.jsonsafe import json_safe
from zmpwalk.sim.baseline_height import baseline_height
from zmpwalk.sim.disturbance import Push, model_variant
from zmpwalk.sim.episode import EpisodeSpec, prepare
from zmpwalk.sim.feedback import simulate_feedback

GRID = [(L, T) for L in (0.06, 0.10, 0.14, 0.18) for T in (0.4, 0.6, 0.8)]
DIRECTIONS = {"+x": (1.0, 0.0), "-x": (-1.0, 0.0), "+y": (0.0, 1.0), "-y": (0.0, -1.0)}
N_PHASES = 8
BATCH = 32  # episodes per stepper call (memory: ~25 MB each for 10 s)
#: A pushed walk is simulated until this long after the end of its batch's last push [s] (about 5
#: steps at 0.6 s); a fall later than that is not counted (it saves a third of the simulation).
AFTER_PUSH = 3.0


#: Feedback modes: name -> (feedback, gains).
MODES = {"off": (False, None), "on": (True, BalanceGains()), "ankles": (True, BalanceGains(step=None))}


def _run(prepared, pushes=None, models=None, mode="on", nthread=1):
    """Episodes in batches; pushed ones stop :data:`AFTER_PUSH` after their batch's last push."""
    feedback, gains = MODES[mode]
    out = []
    for i in range(0, len(prepared), BATCH):
        sl = slice(i, i + BATCH)
        until = None
        if pushes is not None:
            until = max(p.t + p.duration for ps in pushes[sl] for p in ps) + AFTER_PUSH
        out += simulate_feedback(prepared[sl], feedback=feedback, gains=gains, nthread=nthread,
                                 pushes=None if pushes is None else pushes[sl],
                                 models=None if models is None else models[sl], until_s=until)
    return out


def push_times(p) -> list[float]:
    """8 push times [s] over the first full gait cycle (two steps) after 3 s."""
    lands = [f.t_land for f in p.plan.footsteps if f.t_land >= 3.0]
    T = p.spec.step_period
    return [lands[0] + k * 2.0 * T / N_PHASES for k in range(N_PHASES)]


def _fall(r) -> bool:
    return r.status != "ok" or bool(r.terms["fallen"])


def _pushes(p, force: float, direction, duration: float):
    fx, fy = direction
    return [[Push(t, (fx * force, fy * force, 0.0), duration)] for t in push_times(p)]


def robot_tables(robot: str, cells, args) -> dict:
    specs = []
    for L, T in cells:
        b = baseline_height(EpisodeSpec(robot, L, T), nthread=args.nthread)
        specs.append(replace(EpisodeSpec(robot, L, T), height=(b.height, 0.0, 0.0, 0.0, 0.0)))
    prepared = [prepare(s) for s in specs]
    out: dict = {"cells": [], "walkable": []}
    modes = ["off", *[m for m in args.modes if m != "off"]]  # walkable: the open-loop walk stays up
    base = {m: _run(prepared, mode=m, nthread=args.nthread) for m in (modes if not args.impulse_only else ["off"])}
    walk_idx = [i for i, r in enumerate(base["off"]) if not _fall(r)]
    for i, p in enumerate(prepared):
        row = {"step_length_m": p.spec.step_length, "step_period_s": p.spec.step_period,
               "height_m": p.spec.height[0], "walkable": i in walk_idx}
        for m, res in base.items():
            t = res[i].terms
            row[m] = {k: t.get(k) for k in (
                "fallen", "time_to_fall_s", "zmp_rms_error_m", "cop_in_support_ss", "sum_tau2",
                "distance_m", "capture_steps")}
        out["cells"].append(row)
    walk = [prepared[i] for i in walk_idx]
    out["walkable"] = [[p.spec.step_length, p.spec.step_period] for p in walk]
    if args.impulse_only:
        out["max_impulse"] = max_impulse(walk, args)
        return out
    # pushes: cells x directions x phases, one call per feedback mode
    forces = {"+x": args.sagittal, "-x": args.sagittal, "+y": args.lateral, "-y": args.lateral}
    eps, pushes, keys = [], [], []
    for p in walk:
        for d, v in DIRECTIONS.items():
            for k, ps in enumerate(_pushes(p, forces[d], v, args.push_duration)):
                eps.append(p)
                pushes.append(ps)
                keys.append((p.spec.step_length, p.spec.step_period, d, k))
    mass = []
    for p in walk:
        for label, kw in (("mass_0.9", {"mass_scale": 0.9}), ("mass_1.1", {"mass_scale": 1.1}),
                          ("friction_0.5", {"friction": 0.5})):
            mass.append((p, label, model_variant(p.sm, **kw)))
    out["pushes"], out["model_errors"] = {}, {}
    for mode in args.modes:
        res = _run(eps, pushes, mode=mode, nthread=args.nthread)
        table: dict = {}
        for (L, T, d, k), r in zip(keys, res, strict=True):
            cell = table.setdefault(f"{L:g}/{T:g}", {dd: [] for dd in DIRECTIONS})
            cell[d].append(k if _fall(r) else None)
        out["pushes"][mode] = {c: {d: [k for k in v if k is not None] for d, v in row.items()}
                               for c, row in table.items()}
        res = _run([m[0] for m in mass], models=[m[2] for m in mass], mode=mode, nthread=args.nthread)
        me: dict = {}
        for (p, label, _), r in zip(mass, res, strict=True):
            me.setdefault(f"{p.spec.step_length:g}/{p.spec.step_period:g}", {})[label] = _fall(r)
        out["model_errors"][mode] = me
    if args.max_impulse:
        out["max_impulse"] = max_impulse(walk, args)
    return out


def max_impulse(walk, args) -> dict:
    """Largest ladder impulse survived at every phase (and every smaller rung), per cell, direction
    and mode; each (cell, direction) climbs the ladder until its first fall."""
    chosen = [p for p in walk if f"{p.spec.step_length:g},{p.spec.step_period:g}" in args.impulse_cells]
    ladder = np.arange(0.5, args.impulse_top + 1e-9, 0.5)
    out: dict = {}
    for mode in args.modes:
        best = {(c, d): 0.0 for c in range(len(chosen)) for d in DIRECTIONS}
        alive = list(best)
        for J in ladder:
            eps, pushes, keys = [], [], []
            for c, d in alive:
                for ps in _pushes(chosen[c], J / args.push_duration, DIRECTIONS[d], args.push_duration):
                    eps.append(chosen[c])
                    pushes.append(ps)
                    keys.append((c, d))
            res = _run(eps, pushes, mode=mode, nthread=args.nthread)
            fell = {k: False for k in alive}
            for k, r in zip(keys, res, strict=True):
                fell[k] = fell[k] or _fall(r)
            for k in alive:
                if not fell[k]:
                    best[k] = float(J)
            alive = [k for k in alive if not fell[k]]
            if not alive:
                break
        out[mode] = {f"{p.spec.step_length:g}/{p.spec.step_period:g}": {d: best[(c, d)] for d in DIRECTIONS}
                     for c, p in enumerate(chosen)}
    return out


def summary(tables: dict, modes) -> dict:
    s: dict = {}
    for mode in modes:
        cells = [c for t in tables.values() for c in t["cells"] if c["walkable"]]
        push_falls = sum(len(v) for t in tables.values() for row in t["pushes"][mode].values()
                         for v in row.values())
        n_push = sum(len(t["walkable"]) for t in tables.values()) * len(DIRECTIONS) * N_PHASES
        s[mode] = {
            "walkable_cells": len(cells),
            "cells_fallen_undisturbed": sum(bool(c[mode]["fallen"]) for c in cells),
            "cells_zmp_rms_le_10mm": sum((c[mode]["zmp_rms_error_m"] or 1.0) <= 0.010 for c in cells),
            "cells_cop_in_support_ge_99pct": sum((c[mode]["cop_in_support_ss"] or 0.0) >= 0.99
                                                 for c in cells),
            "zmp_rms_error_mm_mean": float(np.mean([c[mode]["zmp_rms_error_m"] for c in cells]) * 1e3),
            "push_falls": push_falls, "push_episodes": n_push,
            "model_error_falls": sum(v for t in tables.values()
                                     for row in t["model_errors"][mode].values() for v in row.values()),
        }
    return s


def gains_of(text: str) -> BalanceGains:
    """``FIELD=V,...`` -> BalanceGains (numbers; ``none`` for None)."""
    kw = {}
    for item in filter(None, (t.strip() for t in text.split(","))):
        k, _, v = item.partition("=")
        kw[k.strip()] = None if v.strip().lower() == "none" else float(v)
    try:
        return BalanceGains(**kw)
    except TypeError as exc:
        raise SystemExit(f"--gains {text!r}: {exc}") from None


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", nargs="+", default=["nao-v5", "nao-rcss3d"])
    ap.add_argument("--cells", nargs="+", default=None, metavar="L,T", help="default: the 12-speed grid")
    ap.add_argument("--sagittal", type=float, default=30.0, help="sagittal push force [N]")
    ap.add_argument("--lateral", type=float, default=20.0, help="lateral push force [N]")
    ap.add_argument("--push-duration", type=float, default=0.05, help="[s]")
    ap.add_argument("--modes", nargs="+", default=["off", "on"], choices=sorted(MODES))
    ap.add_argument("--max-impulse", action="store_true", help="also the impulse ladder")
    ap.add_argument("--impulse-only", action="store_true", help="only the impulse ladder")
    ap.add_argument("--impulse-cells", nargs="+", default=["0.1,0.6", "0.06,0.8"])
    ap.add_argument("--impulse-top", type=float, default=4.0, help="top of the ladder [N s]")
    ap.add_argument("--gains", default=None, metavar="FIELD=V,...",
                    help="BalanceGains fields of the on/ankles modes, e.g. ankle_pitch=2 (default: as shipped)")
    ap.add_argument("--directions", default=",".join(DIRECTIONS), metavar="D,...",
                    help="push directions, comma-separated, e.g. --directions=+y,-y (default all four)")
    ap.add_argument("--nthread", type=int, default=1)
    ap.add_argument("--out", default=None)
    args = ap.parse_args()
    if args.gains:
        gains = gains_of(args.gains)
        MODES["on"] = (True, gains)
        MODES["ankles"] = (True, replace(gains, step=None))
    chosen = [d.strip() for d in args.directions.split(",") if d.strip()]
    if not chosen or any(d not in DIRECTIONS for d in chosen):
        raise SystemExit(f"--directions {args.directions!r}: expected some of {', '.join(DIRECTIONS)}")
    for d in [d for d in DIRECTIONS if d not in chosen]:
        del DIRECTIONS[d]
    cells = GRID if args.cells is None else [tuple(float(v) for v in c.split(",")) for c in args.cells]
    t0 = time.perf_counter()
    tables = {}
    for r in args.robots:
        ok = []
        for L, T in cells:
            try:
                prepare(EpisodeSpec(r, L, T))
                ok.append((L, T))
            except Exception:  # noqa: BLE001 - out of reach / infeasible: not a grid cell that walks
                continue
        tables[r] = robot_tables(r, ok, args)
    doc = {"summary": {} if args.impulse_only else summary(tables, args.modes), "robots": tables, "wall_s": time.perf_counter() - t0,
           "gains": args.gains, "directions": list(DIRECTIONS),
           "modes": args.modes, "push_duration_s": args.push_duration, "sagittal_N": args.sagittal, "lateral_N": args.lateral}
    text = json.dumps(json_safe(doc), indent=1, allow_nan=False)
    if args.out:
        atomic_write_text(args.out, text + "\n")
    print(text)


if __name__ == "__main__":
    main()
