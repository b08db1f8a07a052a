"""What the capture-point stepping (balance law 6) costs the closed loop, measured in one run.

One batch of 8 nao-v5 walks (10 s, motor-safe default gait at the rule height; 0.06-0.14 m x
0.6-0.8 s, 0.10/0.6 twice), prepared once, then in interleaved rounds (best of ``--repeats``):
the bare ``mujoco.rollout`` of the planned inputs, ``simulate_feedback`` with the default gains
(stepping on) and with ``BalanceGains(step=None)`` (stepping off), all in one thread, timed in
process CPU seconds (load-robust on a shared machine). The balance references are built inside
each ``simulate_feedback`` call, as a fresh walk does. Prints JSON with both ratios to the bare
rollout (issue 10's goal: <= 1.5 with feedback on).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import time

import mujoco
import numpy as np
from mujoco import rollout

from zmpwalk.balance import BalanceGains
from zmpwalk.sim.episode import _initial_state, prepare
from zmpwalk.sim.feedback import simulate_feedback
from zmpwalk.walking import WalkSpec

CELLS = [(0.06, 0.6), (0.06, 0.8), (0.10, 0.6), (0.10, 0.8), (0.14, 0.6), (0.14, 0.8),
         (0.10, 0.6), (0.10, 0.6)]


def _cpu(fn) -> float:
    t = time.process_time()
    fn()
    return time.process_time() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=2)
    args = ap.parse_args()
    load0 = os.getloadavg()[0]
    prep = [prepare(WalkSpec("nao-v5", L, T, None, 10.0)) for L, T in CELLS]
    sm = prep[0].sm
    init = np.repeat(_initial_state("nao-v5", sm.sim_dt)[None], len(prep), axis=0)
    u = np.stack([p.servo.u for p in prep])
    off = dataclasses.replace(BalanceGains(), step=None)
    runs = {"bare_rollout": lambda: rollout.rollout(sm.model, mujoco.MjData(sm.model), init, u),
            "feedback_stepping_on": lambda: simulate_feedback(prep, feedback=True),
            "feedback_stepping_off": lambda: simulate_feedback(prep, feedback=True, gains=off)}
    best = {k: float("inf") for k in runs}
    for _ in range(args.repeats):
        for k, fn in runs.items():
            best[k] = min(best[k], _cpu(fn))
    bare = best["bare_rollout"]
    print(json.dumps({
        "batch": len(prep), "cells": CELLS, "nthread": 1, "cpu_s": best,
        "ratio_stepping_on": best["feedback_stepping_on"] / bare,
        "ratio_stepping_off": best["feedback_stepping_off"] / bare, "goal": 1.5,
        "load_average_1min_at_start": load0, "load_average_1min_at_end": os.getloadavg()[0],
        "mujoco": mujoco.__version__}, indent=2))


if __name__ == "__main__":
    main()
