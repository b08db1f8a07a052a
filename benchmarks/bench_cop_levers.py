"""Where the feedback walk's CoP error sits, per cell and gain set (JSON).

For each cell ``robot:L,T,H`` (step length [m], period [s], fixed height [m], e.g. the baseline
heights of ``bench_zmp_tracking.py``) and each ``--mode`` (BalanceGains fields, as in
``bench_zmp_tracking.py``), one 10 s feedback walk (multi-body on) and:

* ``rms_mm`` (``zmp_rms_error_m``), ``ss_inside`` (``single_support_inside``), ``fallen``, ``sum_tau2``;
  ``rms_fsr_mm`` / ``ss_inside_fsr``: the same with the CoP the force sensors read over each control
  period (``zmp_rms_error_fsr_m``, ``cop_in_support_ss_fsr``);
* ``ss_rms_mm``, ``walk_ds_rms_mm``, ``stand_ds_rms_mm``: the CoP error over the planned single
  supports, the walk's own double supports and the standing ones (double supports of at least
  0.3 s); ``walk_ds_share`` / ``td_share``: their share of the squared error, and that of the
  samples within +-60 ms of a planned touch-down; ``td0_rms_mm`` / ``td0_share``: the same for the
  first planned double-support sample after each touch-down alone; ``x_rms_mm`` / ``y_rms_mm``;
* ``touchdown_ms``: median of measured minus planned touch-down (the swing foot's touch zones
  first above 5 N, as the controller reads them), over the steps of the walk.
* ``plan_lag_rms_mm``: what the plan alone asks of any CoP: the RMS error of one that followed
  the planned ZMP exactly but one 5 ms sample late (over the walk's samples), and
  ``plan_max_jump_mm``, the planned ZMP's largest move within one sample (a double support's
  transfer).

Usage: ``python benchmarks/bench_cop_levers.py --cells nao-v5:0.1,0.6,0.263 [--mode NAME:f=v,...]
[--opt NAME=VALUE ...] [--out FILE]`` (no ``--mode``: the default gains; ``NAME:`` alone is the
default too, ``step=none`` switches law 6 off). The numbers of a cell equal
``bench_zmp_tracking.py``'s at the same height. ``--opt`` changes a field of the compiled models'
``MjOption`` for every walk of the run (a physics trial, e.g. ``cone=elliptic impratio=10``;
the shipped models are untouched), recorded as ``model_options``; the physics the walks ran on
(``ZMPWALK_PHYSICS``, e.g. a finer step) as ``physics``.
"""

from __future__ import annotations

import argparse
import json
import time

import mujoco
import numpy as np

from zmpwalk.atomic import atomic_write_json
from zmpwalk.balance import BalanceGains
from zmpwalk.balance.controller import true_runs
from zmpwalk.gait import Support
from zmpwalk.jsonsafe import json_safe
from zmpwalk.physics import physics_document
from zmpwalk.sim import feedback as fb
from zmpwalk.sim.cop_support import single_support_inside
from zmpwalk.sim.episode import prepare
from zmpwalk.sim.model import MJ_CONES, load_sim_model
from zmpwalk.walking import WalkSpec

TD_WINDOW = 0.06
CONE_NAMES = {v: k for k, v in MJ_CONES.items()}
TOUCH_N = 5.0


def _parse_cell(text: str):
    robot, _, rest = text.partition(":")
    L, T, H = (float(v) for v in rest.split(","))
    return robot, L, T, H


def _rms(e: np.ndarray) -> float:
    return float(1e3 * np.sqrt(np.mean(np.sum(e * e, axis=-1)))) if len(e) else float("nan")


def _parse_opt(text: str) -> tuple[str, object]:
    """``NAME=VALUE`` -> ``(name, the MjOption value)``."""
    name, _, value = text.partition("=")
    current = getattr(mujoco.MjOption(), name, None)
    if current is None or not value:
        raise argparse.ArgumentTypeError(f"--opt {text!r}: expected NAME=VALUE with NAME a field of "
                                         "mujoco.MjOption (e.g. cone=elliptic, impratio=10)")
    if name == "cone":
        if value not in MJ_CONES:
            raise argparse.ArgumentTypeError(f"--opt cone={value}: expected {' or '.join(MJ_CONES)}")
        return name, MJ_CONES[value]
    try:
        number = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--opt {text!r}: {value!r} is not a number") from None
    if isinstance(current, int) and not number.is_integer():
        raise argparse.ArgumentTypeError(f"--opt {text!r}: {name} takes a whole number")
    return name, type(current)(number)


def walk(p, gains: BalanceGains) -> dict:
    """One recorded feedback walk of prepared ``p`` with ``gains``, taken apart."""
    seen: list[np.ndarray] = []
    reader_call = fb.SensorReader.__call__

    def spy(self, state, sens):  # the touch zones as the controller reads them, per period
        out = reader_call(self, state, sens)
        seen.append(out.touch[0].sum(axis=1).copy())
        return out

    fb.SensorReader.__call__ = spy
    try:
        r = fb.simulate_feedback([p], feedback=True, gains=gains, record=True)[0]
    finally:
        fb.SensorReader.__call__ = reader_call
    if r.status != "ok":
        return {"status": r.status, "message": r.message}
    t, rec = r.terms, r.record
    s = p.plan.samples()
    n = len(rec.cop)
    keep = rec.t < t["time_to_fall_s"] if t["fallen"] else np.ones(n, bool)
    err = rec.cop - s.zmp[:n]
    sq = np.nan_to_num(np.sum(err * err, axis=1))
    sup = s.support[:n]
    ds = sup == Support.DOUBLE
    stand = np.zeros(n, bool)
    for a, b in true_runs(ds):
        if (b - a) * (s.t[1] - s.t[0]) >= 0.3 - 1e-9:
            stand[a:b] = True
    walk_ds = ds & ~stand
    # planned touch-downs: single support -> double support, the foot that swung lands
    td = [(k, 0 if sup[k - 1] == Support.RIGHT else 1) for k in range(1, n)
          if sup[k] == Support.DOUBLE and sup[k - 1] != Support.DOUBLE]
    near = np.zeros(n, bool)
    dt = s.t[1] - s.t[0]
    w = int(round(TD_WINDOW / dt))
    forces = np.array(seen)  # (periods of the walk, 2): left, right
    lags = []
    for k, foot in td:
        near[max(0, k - w):k + w + 1] = True
        start = k
        while start > 0 and sup[start - 1] != Support.DOUBLE:
            start -= 1  # the swing's first sample
        # first period after mid-swing at which the swinging foot's zones carry > TOUCH_N
        lo = (start + k) // 2
        hit = np.flatnonzero(forces[lo:min(len(forces), k + w + 1), foot] > TOUCH_N)
        if hit.size:
            lags.append((lo + hit[0] - k) * dt)
    tot = float(np.sum(sq[keep]))

    def part(mask):
        m = mask & keep
        return _rms(np.nan_to_num(err[m])), float(np.sum(sq[m]) / tot) if tot else float("nan")

    first = np.zeros(n, bool)  # the first planned double-support sample after each touch-down
    first[[k for k, _ in td]] = True
    td0_rms, td0_share = part(first)
    ss_rms, _ = part(~ds)
    wds_rms, wds_share = part(walk_ds)
    sds_rms, _ = part(stand)
    _, td_share = part(near)
    e = np.nan_to_num(err[keep])
    moves = np.diff(s.zmp[:n, :2], axis=0)  # the planned ZMP's move per sample
    return {"status": "ok", "fallen": t["fallen"], "rms_mm": 1e3 * t["zmp_rms_error_m"],
            "ss_inside": single_support_inside(rec.plan, rec.cop, keep if t["fallen"] else None),
            "rms_fsr_mm": 1e3 * t["zmp_rms_error_fsr_m"], "ss_inside_fsr": t["cop_in_support_ss_fsr"],
            "sum_tau2": t["sum_tau2"], "distance_m": t["distance_m"],
            "commanded_distance_m": t["commanded_distance_m"], "capture_steps": t.get("capture_steps"),
            "ss_rms_mm": ss_rms, "walk_ds_rms_mm": wds_rms, "td0_rms_mm": td0_rms, "td0_share": td0_share,
            "stand_ds_rms_mm": sds_rms, "walk_ds_share": wds_share, "td_share": td_share,
            "walk_ds_samples": float(np.mean(walk_ds)),
            "x_rms_mm": float(1e3 * np.sqrt(np.mean(e[:, 0] ** 2))),
            "y_rms_mm": float(1e3 * np.sqrt(np.mean(e[:, 1] ** 2))),
            "touchdown_ms": float(1e3 * np.median(lags)) if lags else None,
            "touchdown_ms_range": [float(1e3 * min(lags)), float(1e3 * max(lags))] if lags else None,
            "plan_lag_rms_mm": _rms(moves), "plan_max_jump_mm": float(1e3 * np.max(np.linalg.norm(moves, axis=1)))}


def document(modes: dict, opts: list[tuple[str, object]], wall_s: float, rows: list, summary: dict) -> dict:
    """The run's JSON document: its modes, the physics its walks ran on (``ZMPWALK_PHYSICS`` or
    the project's) and the ``--opt`` changes (cones by name), then the rows and the summary."""
    return {"benchmark": "cop_levers", "modes": modes, "physics": physics_document(),
            "model_options": {k: CONE_NAMES.get(v, v) if k == "cone" else v for k, v in opts},
            "wall_s": wall_s, "rows": rows, "summary": summary}


def main() -> None:
    import bench_zmp_tracking as bz

    bz.GAIN_FIELDS = (*bz.GAIN_FIELDS, "step")  # step=none: no capture-point stepping (law 6)
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cells", nargs="+", required=True, type=_parse_cell)
    ap.add_argument("--mode", action="append", type=bz.parse_mode, default=None)
    ap.add_argument("--opt", nargs="+", type=_parse_opt, default=[])
    ap.add_argument("--out", default=None)
    args = ap.parse_args()
    for robot in dict.fromkeys(c[0] for c in args.cells):  # the cached model every walk uses
        for name, value in args.opt:
            setattr(load_sim_model(robot).model.opt, name, value)
    modes = dict(args.mode) if args.mode else {"default": {}}
    t0 = time.perf_counter()
    rows = []
    for robot, L, T, H in args.cells:
        p = prepare(WalkSpec(robot, L, T, duration=10.0, height=(H, 0.0, 0.0, 0.0, 0.0), multibody=True))
        for name, over in modes.items():
            gains = BalanceGains(**{k: v for k, v in over.items() if k in bz.GAIN_FIELDS})
            rows.append({"robot": robot, "cell": f"{L:g}/{T:g}", "height_m": H, "mode": name,
                         **walk(p, gains)})
            print(json.dumps(json_safe(rows[-1])), flush=True)
    summary = {}
    for name in modes:
        mine = [r for r in rows if r["mode"] == name and r.get("status") == "ok"]
        ok = [r for r in mine if not r["fallen"]]
        summary[name] = {"walks": len(ok), "of": len(mine),
                         "rms_mean_mm": float(np.mean([r["rms_mm"] for r in ok])) if ok else None,
                         "le_10mm": sum(r["rms_mm"] <= 10.0 for r in ok),
                         "ss_inside_ge_99": sum(r["ss_inside"] >= 0.99 for r in ok),
                         "ss_inside_min": min((r["ss_inside"] for r in ok), default=None),
                         "fsr_le_10mm": sum(r["rms_fsr_mm"] <= 10.0 for r in ok),
                         "fsr_ss_inside_ge_99": sum(r["ss_inside_fsr"] >= 0.99 for r in ok)}
    res = document(modes, args.opt, time.perf_counter() - t0, rows, summary)
    if args.out:
        atomic_write_json(args.out, res)
    print(json.dumps(json_safe({"summary": summary})))


if __name__ == "__main__":
    main()
