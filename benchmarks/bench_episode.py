"""Episode throughput against bare MuJoCo stepping, before and after a change, measured in one run.

The same measurement runs in worker processes on two source trees, ``before`` (``--before REV``,
exported with ``git archive``; default the commit before issue 10's feedback speed-up) and
``after`` (this checkout), in interleaved rounds so a load change hits both alike; every time is
the best over ``--repeats`` rounds. The JSON has one section per tree and ``after_over_before``.
Per tree and batch size B (``--batches``, default 8 = the grid below, and 32 = the push bench's
batch: the 8 walks x 4 pushes, +-30 N sagittal / +-20 N lateral for 0.05 s at 3 s):

* ``feedback_ratio`` (issue 10's goal <= 1.5 with feedback on): the wall time of
  ``sim.feedback.simulate_feedback`` of the prepared batch (the batched stepper, one
  ``mujoco.rollout`` call per 5 ms control period with the balance controller of the whole batch
  between calls, or the planned inputs in 0.25 s chunks when off; early exit; measurement
  included; planning excluded) divided by the bare rollout of the same inputs
  (``mujoco.rollout.rollout`` of the stacked servo inputs, one call, same B, same threads), for
  ``on`` / ``off`` and nthread 1 / 2. ``on`` includes building the balance references (the
  linearised kinematics of every plan); ``on_refs_cached`` reuses them (the after tree keeps
  them per prepared episode, as a push sweep or a repeated walk does; the before tree has no such
  cache, so there it equals ``on``). ``balance_reference_s``: building them alone.
* ``feedback_ratio_cpu``: the same quotient of process CPU seconds (all threads). At nthread 1 it
  is the load-robust form of the ratio (another process's load stretches wall time, not the CPU
  time of this one); at nthread 2 it counts both threads' work, not the wall time.
* ``nthread1_cpu_split``: within the nthread 1 feedback run, the CPU seconds inside the
  ``mujoco.rollout`` calls, the CPU microseconds per call outside them (controller, sensor reads,
  state copies, stop rule, references, measurement: everything that is not physics) and
  total / inside: the load-robust profile of one control period.
* ``episodes_per_s_per_core``: B / wall time / nthread for feedback on and off.
* ``open_loop`` (B = 8 only): ``overhead_ratio`` = ``run_episodes(specs, nthread=2)`` (planning,
  IK, servo inputs, rollout, measurement) / bare rollout with zero control;
  ``overhead_ratio_same_input`` / bare rollout of the episodes' own inputs; ``split_s``: plan + IK
  (``walking.prepare_walk``, the fixed-height rule cached), servo inputs
  (``sim.episode.prepare_targets``), ``simulate`` (rollout + measurement, nthread 1) and the
  measurement alone (``simulate`` minus the bare same-input rollout, nthread 1); ``split_cpu_s``
  and ``overhead_ratio_nthread1_cpu`` the same in CPU seconds.

The 1-minute load average is printed: other processes on the cores skew the nthread 2 numbers.
Usage: ``python benchmarks/bench_episode.py [--robot nao-v5] [--duration 10] [--repeats 2]
[--batches 8,32] [--before REV] [--gait quintic|motor-safe]``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

from _before_after import best_of_rounds, run_worker

GRID = [(L, T) for L in (0.06, 0.10) for T in (0.4, 0.5, 0.6, 0.8)]  # 8 walks
#: main before issue 10's feedback speed-up (branch fbspeed)
BEFORE = "af72135"
PUSHES = [(30.0, 0.0), (-30.0, 0.0), (0.0, 20.0), (0.0, -20.0)]


def _timed(fn, *args, **kwargs) -> tuple[float, float]:
    """(wall, process CPU) seconds of one call (CPU: all threads of this worker)."""
    c0, t0 = time.process_time(), time.perf_counter()
    fn(*args, **kwargs)
    return time.perf_counter() - t0, time.process_time() - c0


def worker(args) -> dict:
    """One round of every job in this process's source tree: {job: seconds}."""
    import mujoco
    import numpy as np
    from mujoco import rollout

    from zmpwalk.sim import feedback as fb
    from zmpwalk.sim.disturbance import Push
    from zmpwalk.sim.episode import _initial_state, prepare, prepare_targets, run_episodes, simulate
    from zmpwalk.walking import WalkSpec, prepare_walk

    specs = [WalkSpec(args.robot, L, T, duration=args.duration, motor_safe=args.gait == "motor-safe")
             for L, T in GRID]
    prepared = [prepare(s) for s in specs]  # fills the fixed-height cache
    sm = prepared[0].sm
    times: dict[str, float] = {}
    datas = {n: [mujoco.MjData(sm.model) for _ in range(n)] for n in (1, 2)}

    def job(key: str, fn, *a, **kw) -> None:  # wall seconds at key, CPU seconds at key_cpu
        times[key], times[key + "_cpu"] = _timed(fn, *a, **kw)

    def bare(key: str, n: int, control) -> None:
        init = np.repeat(_initial_state(args.robot)[None], len(control), axis=0)
        job(key, rollout.rollout, sm.model, datas[n] if n > 1 else datas[1][0], init, control)

    inside = [0.0, 0]  # CPU seconds of this thread inside Rollout.rollout, calls

    def counted(self, *a, _orig=rollout.Rollout.rollout, **kw):
        c0 = time.thread_time()
        try:
            return _orig(self, *a, **kw)
        finally:
            inside[0] += time.thread_time() - c0
            inside[1] += 1

    rollout.Rollout.rollout = counted  # the stepper's calls (both trees step through this class)

    def clear_refs() -> None:
        getattr(fb, "_REFERENCES", {}).clear()  # the before tree has no cache

    from zmpwalk.balance import balance_reference

    job("balance_reference_8", lambda: [balance_reference(
        sm.robot, p.plan, p.targets.q, p.targets.p_world_torso) for p in prepared])
    for B in args.batches:
        reps = -(-B // len(prepared))
        eps = (prepared * reps)[:B]
        pushes = None
        if B > len(prepared):
            pushes = [[Push(3.0, (*PUSHES[(i // len(prepared)) % 4], 0.0), 0.05)] for i in range(B)]
        u = np.stack([p.servo.u for p in eps])
        for n in (1, 2):
            bare(f"B{B}_bare_same{n}", n, u)
            for mode in ("on", "off"):
                clear_refs()
                inside[:] = [0.0, 0]
                job(f"B{B}_feedback_{mode}{n}", fb.simulate_feedback, eps, feedback=mode == "on",
                    pushes=pushes, nthread=n)
                if n == 1:  # all work on this thread: the CPU split between physics and the rest
                    times[f"B{B}_feedback_{mode}1_in_rollout_cpu"] = inside[0]
                    times[f"B{B}_feedback_{mode}1_outside_rollout_cpu_per_call_us"] = (
                        1e6 * (times[f"B{B}_feedback_{mode}1_cpu"] - inside[0]) / max(1, inside[1]))
                    times[f"B{B}_feedback_{mode}1_rollout_calls"] = inside[1]
            job(f"B{B}_feedback_on_refs_cached{n}", fb.simulate_feedback, eps, feedback=True,
                pushes=pushes, nthread=n)  # the references of the run above
            if B == len(prepared):
                bare(f"B{B}_bare_zero{n}", n, np.zeros_like(u))
                job(f"episodes{n}", run_episodes, specs, nthread=n)
                job(f"simulate{n}", simulate, prepared, nthread=n)
    walks = []
    job("plan_ik", lambda: walks.extend(prepare_walk(s) for s in specs))
    job("servo_inputs", lambda: [prepare_targets(s, w.plan, w.targets, w.correction)
                                 for s, w in zip(specs, walks, strict=True)])
    times["physics_steps_per_episode"] = prepared[0].servo.u.shape[0]
    times["sim_dt_s"] = sm.sim_dt
    return times


def _round(src: Path, args) -> dict:
    return run_worker(__file__, src, ["--robot", args.robot, "--duration", str(args.duration),
                                      "--batches", ",".join(map(str, args.batches)), "--gait", args.gait])


def _summary(best: dict, batches) -> dict:
    out: dict = {"physics_steps_per_episode": best["physics_steps_per_episode"],
                 "sim_dt_s": best["sim_dt_s"], "balance_reference_s_8_walks": best["balance_reference_8"]}
    for B in batches:
        row: dict = {"feedback_ratio": {}, "feedback_ratio_nthread1": {}, "feedback_s": {},
                     "bare_rollout_same_input_s": {}, "episodes_per_s_per_core": {}}
        for n in (1, 2):
            bare = best[f"B{B}_bare_same{n}"]
            row["bare_rollout_same_input_s"][str(n)] = bare
            key = "feedback_ratio" if n == 2 else "feedback_ratio_nthread1"
            for mode in ("on", "off", "on_refs_cached"):
                t = best[f"B{B}_feedback_{mode}{n}"]
                row[key][mode] = t / bare
                row.setdefault("feedback_ratio_cpu", {})[f"{mode}_nthread{n}"] = (
                    best[f"B{B}_feedback_{mode}{n}_cpu"] / best[f"B{B}_bare_same{n}_cpu"])
                row["feedback_s"][f"{mode}_nthread{n}"] = t
                row["episodes_per_s_per_core"][f"{mode}_nthread{n}"] = B / t / n
        row["nthread1_cpu_split"] = {mode: {
            "in_rollout_cpu_s": best[f"B{B}_feedback_{mode}1_in_rollout_cpu"],
            "outside_rollout_cpu_us_per_call": best[f"B{B}_feedback_{mode}1_outside_rollout_cpu_per_call_us"],
            "rollout_calls": best[f"B{B}_feedback_{mode}1_rollout_calls"],
            "total_over_in_rollout": best[f"B{B}_feedback_{mode}1_cpu"]
            / best[f"B{B}_feedback_{mode}1_in_rollout_cpu"]} for mode in ("on", "off")}
        out[f"batch_{B}"] = row
    if f"B{len(GRID)}_bare_zero2" in best:
        B = len(GRID)
        out["open_loop"] = {
            "overhead_ratio": best["episodes2"] / best[f"B{B}_bare_zero2"],
            "overhead_ratio_nthread1": best["episodes1"] / best[f"B{B}_bare_zero1"],
            "overhead_ratio_same_input": best["episodes2"] / best[f"B{B}_bare_same2"],
            "run_episodes_s": {"1": best["episodes1"], "2": best["episodes2"]},
            "bare_rollout_zero_ctrl_s": {"1": best[f"B{B}_bare_zero1"], "2": best[f"B{B}_bare_zero2"]},
            "episodes_per_s_per_core": {"1": B / best["episodes1"], "2": B / best["episodes2"] / 2},
            "split_s": {
                "plan_ik": best["plan_ik"],
                "servo_inputs": best["servo_inputs"],
                "simulate_nthread1": best["simulate1"],
                "simulate_nthread2": best["simulate2"],
                "measure_nthread1": best["simulate1"] - best[f"B{B}_bare_same1"],
            },
            "split_cpu_s": {  # the same in CPU seconds (load-robust)
                "plan_ik": best["plan_ik_cpu"],
                "servo_inputs": best["servo_inputs_cpu"],
                "simulate_nthread1": best["simulate1_cpu"],
                "bare_same_input_nthread1": best[f"B{B}_bare_same1_cpu"],
                "bare_zero_ctrl_nthread1": best[f"B{B}_bare_zero1_cpu"],
                "run_episodes_nthread1": best["episodes1_cpu"],
            },
            "overhead_ratio_nthread1_cpu": best["episodes1_cpu"] / best[f"B{B}_bare_zero1_cpu"],
        }
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot", default="nao-v5")
    ap.add_argument("--duration", type=float, default=10.0, help="planned walk [s]")
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--batches", type=lambda s: [int(x) for x in s.split(",")], default=[8, 32])
    ap.add_argument("--before", default=BEFORE, help="git revision of the 'before' tree")
    ap.add_argument("--gait", choices=("quintic", "motor-safe"), default="quintic",
                    help="swing profile of the walks (quintic: the same walks in both trees; the "
                         "motor-safe default came after the before revision)")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        print(json.dumps(worker(args)))
        return
    load_start = os.getloadavg()[0]
    best = best_of_rounds(args.before, args.repeats, lambda src: _round(src, args))
    out = {
        "robot": args.robot,
        "episode_duration_s": args.duration,
        "batches": args.batches,
        "repeats": args.repeats,
        "before_rev": args.before,
        "gait": args.gait,
        "cpu_count": os.cpu_count(),
        "load_average_1min_at_start": load_start,
        "load_average_1min_at_end": os.getloadavg()[0],
        "machine": platform.processor() or platform.machine(),
        "feedback_ratio_goal": 1.5,
        **{name: _summary(b, args.batches) for name, b in best.items()},
    }
    out["after_over_before"] = {
        f"batch_{B}": {f"{mode}_nthread{n}": out["after"][f"batch_{B}"]["feedback_s"][f"{mode}_nthread{n}"]
                       / out["before"][f"batch_{B}"]["feedback_s"][f"{mode}_nthread{n}"]
                       for mode in ("on", "off") for n in (1, 2)} for B in args.batches}
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
