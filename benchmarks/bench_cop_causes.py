"""Why the measured CoP misses the planned ZMP: the error of 10 s walks taken apart (JSON).

For each cell (baseline fixed height, feedback off and on) the walk is simulated with
``simulate_feedback(record=True)``; every physics step of the walk is then replayed with
``mj_forward`` from the recorded state, the recorded actuator torques applied as joint forces, to
read the touch zones and the contact forces (``replay_vs_episode_rms_mm``: the replayed CoP
against the episode's own at the control samples). Reported:

* ``rms_mm``: the episode's ``zmp_rms_error_m`` (CoP of the touch zones at the first physics step
  of each 5 ms control period against the planned ZMP);
* ``estimator_rms_mm``: the touch-zone CoP against the CoP of MuJoCo's sole-floor contact forces
  (``mj_contactForce``) at the same instant: the 4-FSR estimator's own error;
* ``rms_every_step_mm`` and ``rms_period_mean_mm``: the CoP error at every physics step, and of the
  force-weighted mean CoP of each control period; ``bands``: the share of the error power per
  frequency band at the physics rate (what no 5 ms controller can act on sits above 100 Hz);
* ``ds``: share of the squared error in double support (and of the samples); ``touchdown``: share
  in the first 60 ms after each touch-down; ``edge``: single-support samples whose stance sole has
  fewer than 4 zones loaded (> 0.5 N: on an edge or a corner), their share and RMS against flat.

Usage: ``python benchmarks/bench_cop_causes.py [--cells nao-v5:0.1,0.6 nao-rcss3d:0.14,0.8]
[--out FILE]``.
"""

from __future__ import annotations

import argparse
import copy
import json
import time
from dataclasses import replace

import mujoco
import numpy as np

from zmpwalk.atomic import atomic_write_text
from zmpwalk.balance import BalanceGains
from zmpwalk.jsonsafe import json_safe
from zmpwalk.robot.sensor_names import TOUCH_SENSORS
from zmpwalk.sim.baseline_height import baseline_height
from zmpwalk.sim.episode import EpisodeSpec, _cop, prepare
from zmpwalk.sim.feedback import simulate_feedback

BANDS = [(0, 5), (5, 25), (25, 100), (100, np.inf)]
TOUCHDOWN_S = 0.06


def _rms(e: np.ndarray) -> float:
    return float(1e3 * np.sqrt(np.mean(np.sum(e * e, axis=-1)))) if len(e) else float("nan")


def replay(p, rec):
    """Touch-zone CoP, contact-force CoP, zone forces (T, 2, 4) at every physics step of the walk."""
    sm = p.sm
    m = copy.copy(sm.model)  # the recorded actuator torques applied as joint forces
    m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_ACTUATION)
    d = mujoco.MjData(m)
    p0 = rec.n_prelude_steps
    T = len(rec.qpos_phys) - p0
    touch = np.array([[sm.sensor[n][0] for n in TOUCH_SENSORS[s]] for s in ("left", "right")])
    sens = np.empty((T, m.nsensordata))
    contact = np.full((T, 2), np.nan)
    f6 = np.zeros(6)
    for k in range(T):
        d.qpos[:], d.qvel[:] = rec.qpos_phys[p0 + k], rec.qvel_phys[p0 + k]
        d.qfrc_applied[:] = 0.0
        d.qfrc_applied[sm.act_dof] = rec.tau_phys[p0 + k]
        mujoco.mj_forward(m, d)
        sens[k] = d.sensordata
        F, P = 0.0, np.zeros(2)
        for c in range(d.ncon):
            mujoco.mj_contactForce(m, d, c, f6)
            F += f6[0]
            P += f6[0] * d.contact[c].pos[:2]
        if F > 5.0:
            contact[k] = P / F
    return _cop(sm, sens), contact, sens[:, touch]


def analyse(p, feedback: bool) -> dict:
    res = simulate_feedback([p], feedback=feedback, gains=BalanceGains(), record=True)[0]
    rec, sm = res.record, p.sm
    K, s = sm.n_substeps, p.plan.samples()
    cop, contact, zones = replay(p, rec)
    n = min(len(s.t), len(cop) // K)
    cop, contact, zones = cop[:n * K], contact[:n * K], zones[:n * K]
    zmp = np.repeat(s.zmp[:n], K, axis=0)
    ok = np.isfinite(cop).all(axis=1)
    err = np.where(ok[:, None], cop - zmp, 0.0)
    both = ok & np.isfinite(contact).all(axis=1)
    F = zones.sum(axis=(1, 2))
    per = (cop * F[:, None]).reshape(n, K, 2).sum(axis=1) / np.maximum(F.reshape(n, K).sum(axis=1), 1e-9)[:, None]
    okp = ok.reshape(n, K).all(axis=1)
    e5 = err[::K]  # what the episode measures
    replay_mm = _rms((cop[::K] - rec.cop[:n])[ok[::K] & np.isfinite(rec.cop[:n]).all(axis=1)])
    sup = np.asarray(s.support)[:n]
    start = np.r_[False, (sup[1:] == 0) & (sup[:-1] != 0)]
    last, since = -1e9, np.empty(n)
    for i in range(n):
        last = i if start[i] else last
        since[i] = (i - last) * sm.ctrl_dt
    ss = sup != 0
    stance = np.where(sup == 1, 0, 1)
    loaded = (zones[::K][np.arange(n), stance] > 0.5).sum(axis=1)
    flat, edge = ss & (loaded == 4), ss & (loaded < 4)
    tot = float(np.sum(e5 ** 2))
    f = np.fft.rfftfreq(len(err), sm.sim_dt)
    pw = (np.abs(np.fft.rfft(err - err.mean(axis=0), axis=0)) ** 2).sum(axis=1)
    return {
        "fallen": bool(res.terms["fallen"]), "rms_mm": 1e3 * res.terms["zmp_rms_error_m"],
        "cop_in_support_ss": res.terms["cop_in_support_ss"],
        "estimator_rms_mm": _rms((cop - contact)[both]), "replay_vs_episode_rms_mm": replay_mm,
        "rms_every_step_mm": _rms(err[ok]), "rms_period_mean_mm": _rms((per - s.zmp[:n])[okp]),
        "bands": {f"{a}-{b:g}Hz": float(pw[(f >= a) & (f < b)].sum() / pw.sum()) for a, b in BANDS},
        "ds": {"share_sq": float(np.sum(e5[~ss] ** 2) / tot), "share_samples": float(np.mean(~ss))},
        "touchdown": {"share_sq": float(np.sum(e5[since < TOUCHDOWN_S] ** 2) / tot),
                      "share_samples": float(np.mean(since < TOUCHDOWN_S))},
        "edge": {"share_ss_samples": float(edge.sum() / max(ss.sum(), 1)),
                 "rms_edge_mm": _rms(e5[edge]), "rms_flat_mm": _rms(e5[flat])},
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cells", nargs="+", default=["nao-v5:0.1,0.6", "nao-v5:0.06,0.8",
                                                   "nao-rcss3d:0.14,0.8", "nao-rcss3d:0.06,0.6"])
    ap.add_argument("--out", default=None)
    args = ap.parse_args()
    t0 = time.perf_counter()
    rows = []
    for c in args.cells:
        robot, lt = c.split(":")
        L, T = (float(v) for v in lt.split(","))
        spec = EpisodeSpec(robot, L, T)
        b = baseline_height(spec)
        p = prepare(replace(spec, height=(b.height, 0.0, 0.0, 0.0, 0.0)))
        rows.append({"robot": robot, "step_length_m": L, "step_period_s": T, "height_m": b.height,
                     "off": analyse(p, False), "on": analyse(p, True)})
    doc = {"cells": rows, "wall_s": time.perf_counter() - t0}
    text = json.dumps(json_safe(doc), indent=1, allow_nan=False)
    if args.out:
        atomic_write_text(args.out, text + "\n")
    print(text)


if __name__ == "__main__":
    main()
