"""What the closed loop costs against the bare rollout, with and without the capture-point
stepping (balance law 6), before and after a change, measured in one run.

One batch of 8 nao-v5 walks (10 s, motor-safe default gait at the rule height; 0.06-0.14 m x
0.6-0.8 s, 0.10/0.6 twice), prepared once per worker. Per worker process and round, all in one
thread and timed in process CPU seconds (load-robust on a shared machine): the bare
``mujoco.rollout`` of the planned inputs (one call), then ``simulate_feedback`` with the default
gains (stepping on) and with ``BalanceGains(step=None)`` (stepping off), each twice: ``fresh``
with the balance references built inside the call (the per-episode cache emptied first, as a
fresh walk does) and ``cached`` reusing them (a push sweep or a repeated walk). The same rounds
run on two source trees, ``before`` (``--before REV``, exported with ``git archive``; default
main before this benchmark's speed-up) and ``after`` (this checkout), interleaved so a load
change hits both alike; every time is the best over ``--repeats`` rounds. Prints JSON with the
ratios to the bare rollout per tree (issue 10's goal: <= 1.5 with feedback on) and the 1-minute
load average at the start and end.

Usage: ``python benchmarks/bench_stepping_cost.py [--repeats 3] [--before REV]``.
"""

from __future__ import annotations

import argparse
import json
import os
import time

from _before_after import best_of_rounds, run_worker

CELLS = [(0.06, 0.6), (0.06, 0.8), (0.10, 0.6), (0.10, 0.8), (0.14, 0.6), (0.14, 0.8),
         (0.10, 0.6), (0.10, 0.6)]
#: main before the stepping cost was cut (branch stepcost)
BEFORE = "c21645b"
RUNS = ("bare_rollout", "stepping_on_fresh", "stepping_on_cached", "stepping_off_fresh",
        "stepping_off_cached")


def _cpu(fn) -> float:
    t = time.process_time()
    fn()
    return time.process_time() - t


def worker() -> dict:
    """One round in this process's source tree: {run: CPU seconds}."""
    import dataclasses

    import mujoco
    import numpy as np
    from mujoco import rollout

    from zmpwalk.balance import BalanceGains
    from zmpwalk.sim import feedback as fb
    from zmpwalk.sim.episode import _initial_state, prepare
    from zmpwalk.walking import WalkSpec

    prep = [prepare(WalkSpec("nao-v5", L, T, None, 10.0)) for L, T in CELLS]
    sm = prep[0].sm
    init = np.repeat(_initial_state("nao-v5", sm.sim_dt)[None], len(prep), axis=0)
    u = np.stack([p.servo.u for p in prep])
    gains = {"on": BalanceGains(), "off": dataclasses.replace(BalanceGains(), step=None)}
    out = {"bare_rollout": _cpu(lambda: rollout.rollout(sm.model, mujoco.MjData(sm.model), init, u))}
    for mode, g in gains.items():
        fb._REFERENCES.clear()
        out[f"stepping_{mode}_fresh"] = _cpu(lambda g=g: fb.simulate_feedback(prep, feedback=True, gains=g))
        out[f"stepping_{mode}_cached"] = _cpu(lambda g=g: fb.simulate_feedback(prep, feedback=True, gains=g))
    return out


def _summary(best: dict) -> dict:
    bare = best["bare_rollout"]
    return {"cpu_s": best, **{f"ratio_{k}": best[k] / bare for k in RUNS[1:]}}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--before", default=BEFORE, help="git revision of the 'before' tree")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        print(json.dumps(worker()))
        return
    load0 = os.getloadavg()[0]
    best = best_of_rounds(args.before, args.repeats,
                          lambda src: run_worker(__file__, src, [], {"OMP_NUM_THREADS": "1"}))
    out = {"batch": len(CELLS), "cells": CELLS, "nthread": 1, "repeats": args.repeats,
           "before_rev": args.before, "goal": 1.5, "cpu_count": os.cpu_count(),
           "load_average_1min_at_start": load0,
           **{name: _summary(b) for name, b in best.items()},
           "load_average_1min_at_end": os.getloadavg()[0]}
    import mujoco

    out["mujoco"] = mujoco.__version__
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
