"""Cost of the multi-body ZMP correction on one CMA-ES iteration's trials. Prints JSON.

The trials are those of the first CMA-ES iteration of a scenario (``--robot``, ``--step-length``,
``--step-period``; the start phase told first, as in ``benchmarks/bench_iteration.py``). Each is
planned (:func:`zmpwalk.walking.walk.plan_spec`) and corrected
(:func:`zmpwalk.walking.multibody.correct_plan`; an out-of-reach trial stops in its first IK, as
in the pipeline). Times: wall and CPU (``time.process_time``, less inflated by other load) of the
corrections of all trials, best of ``--repeats``; per trial = over every trial, reachable or not.
Also the iterations and the final max |p_ref - p_mb| of every corrected trial, so two commits can
be compared on the same trials (only public API is used: runs on older code too).
"""

from __future__ import annotations

import argparse
import json
import os
import time

from zmpwalk.errors import ZmpWalkError
from zmpwalk.robot import get_robot
from zmpwalk.walking import WalkSpec
from zmpwalk.walking.multibody import correct_plan
from zmpwalk.walking.walk import plan_spec


def main() -> None:
    from bench_iteration import one_iteration

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot", default="nao-v5")
    ap.add_argument("--step-length", type=float, default=0.10)
    ap.add_argument("--step-period", type=float, default=0.6)
    ap.add_argument("--repeats", type=int, default=4)
    args = ap.parse_args()
    load_start = os.getloadavg()[0]
    trials = one_iteration(args.robot, args.step_length, args.step_period)
    robot = get_robot(args.robot)
    plans = [plan_spec(WalkSpec(r, sl, sp, None if h is None else tuple(h), d)) for r, sl, sp, h, d in trials]

    def run():
        out = []
        for p in plans:
            try:
                out.append(correct_plan(robot, p))
            except ZmpWalkError:
                out.append(None)
        return out

    run()  # caches (the robot's linear model) outside the timing
    wall = cpu = float("inf")
    for _ in range(args.repeats):
        w0, c0 = time.perf_counter(), time.process_time()
        res = run()
        wall, cpu = min(wall, time.perf_counter() - w0), min(cpu, time.process_time() - c0)
    ok = [c for c in res if c is not None]
    print(json.dumps({
        "robot": args.robot, "step_length_m": args.step_length, "step_period_s": args.step_period,
        "n_trials": len(trials), "n_corrected": len(ok),
        "wall_s": wall, "cpu_s": cpu, "wall_per_trial_s": wall / len(trials), "cpu_per_trial_s": cpu / len(trials),
        "iterations": [c.iterations for c in ok],
        "max_error_before_m": [c.max_error[0] for c in ok],
        "max_error_after_m": [c.max_error[-1] for c in ok],
        "load_average_1min_at_start": load_start, "load_average_1min_at_end": os.getloadavg()[0],
    }, indent=2))


if __name__ == "__main__":
    main()
