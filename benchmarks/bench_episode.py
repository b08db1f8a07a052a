"""Episode throughput against bare MuJoCo stepping, measured in one run on the same model.

Prints JSON with

* ``overhead_ratio`` (goal <= 1.3): the wall time of ``run_episodes(specs, nthread=2)`` for a batch
  of 8 episodes (planning, IK, servo inputs, rollout and measurement) divided by the bare
  reference, ``mujoco.rollout.rollout`` of the same model from the same keyframe state with zero
  control, the same batch size, the same number of physics steps and the same 2 threads.
  ``overhead_ratio_same_input`` divides instead by the bare rollout of the episodes' own servo
  inputs (same contacts, so the pure cost of everything that is not physics), and
  ``python_loop_mj_step_s`` is a plain Python loop of ``mujoco.mj_step`` over the same total
  number of steps (one thread, zero control) for comparison: it is *not* the bare reference.
* ``episodes_per_s``: for nthread 1 and 2, 8 episodes / wall time of ``run_episodes``.
* ``split_s``: the time of ``prepare`` (plan + whole-body IK + servo inputs, the fixed-height rule
  cached) against ``simulate`` (rollout + measurement), and the measurement alone (``simulate``
  minus the bare same-input rollout, one thread). ``first_prepare_s`` is the first, uncached batch: it includes
  the fixed-height rule's bisection (plan + IK per probe).

* ``feedback_ratio`` (goal <= 1.5 with feedback on): ``sim.feedback.simulate_feedback`` of the
  same prepared batch (the batched stepper, one ``mujoco.rollout`` call per 5 ms control period
  with the balance controller of the whole batch between calls, or the planned inputs in 0.25 s
  chunks when off; early exit; balance references and measurement included; planning excluded)
  divided by the bare rollout of the same inputs, for ``on`` and ``off``, nthread 2 and 1.

Every time is the best of ``--repeats`` interleaved rounds (after one warm-up); the 1-minute load
average is printed because other processes on the 2 cores skew the nthread=2 numbers. Usage:
``python benchmarks/bench_episode.py [--robot nao-v5] [--duration 10] [--repeats 2]``
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time

import mujoco
import numpy as np
from mujoco import rollout

from zmpwalk.sim.episode import prepare, run_episodes, simulate
from zmpwalk.sim.feedback import simulate_feedback
from zmpwalk.sim.model import load_sim_model
from zmpwalk.walking import WalkSpec

GRID = [(L, T) for L in (0.06, 0.10) for T in (0.4, 0.5, 0.6, 0.8)]  # 8 walks


def _best(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def _keyframe_state(sm) -> np.ndarray:
    d = mujoco.MjData(sm.model)
    d.qpos[:], d.ctrl[:] = sm.key_qpos, sm.key_ctrl
    mujoco.mj_forward(sm.model, d)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    s = np.empty(mujoco.mj_stateSize(sm.model, spec))
    mujoco.mj_getState(sm.model, d, s, spec)
    return s


def _python_loop(sm, state: np.ndarray, n_batch: int, n_steps: int) -> float:
    m, d = sm.model, mujoco.MjData(sm.model)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    t0 = time.perf_counter()
    for _ in range(n_batch):
        mujoco.mj_setState(m, d, state, spec)
        d.ctrl[:] = 0.0
        for _ in range(n_steps):
            mujoco.mj_step(m, d)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot", default="nao-v5")
    ap.add_argument("--duration", type=float, default=10.0, help="planned walk [s]")
    ap.add_argument("--repeats", type=int, default=2)
    args = ap.parse_args()
    specs = [WalkSpec(args.robot, L, T, duration=args.duration) for L, T in GRID]
    sm = load_sim_model(args.robot)
    load_start = os.getloadavg()[0]  # other processes on the 2 cores skew the nthread=2 numbers

    t0 = time.perf_counter()
    prepared = [prepare(s) for s in specs]  # fills the fixed-height cache
    first_prepare = time.perf_counter() - t0
    n_batch, n_steps = len(prepared), prepared[0].servo.u.shape[0]
    init = np.repeat(_keyframe_state(sm)[None], n_batch, axis=0)
    u = np.stack([p.servo.u for p in prepared])
    zero = np.zeros_like(u)
    datas = {n: [mujoco.MjData(sm.model) for _ in range(n)] for n in (1, 2)}

    def bare(nthread: int, control: np.ndarray):
        d = datas[nthread] if nthread > 1 else datas[1][0]
        return lambda: rollout.rollout(sm.model, d, init, control)

    jobs = {"prepare": lambda: [prepare(s) for s in specs]}
    for n in (1, 2):
        jobs[f"episodes{n}"] = lambda n=n: run_episodes(specs, nthread=n)
        jobs[f"bare_zero{n}"] = bare(n, zero)
        jobs[f"bare_same{n}"] = bare(n, u)
        jobs[f"simulate{n}"] = lambda n=n: simulate(prepared, nthread=n)
        jobs[f"feedback_on{n}"] = lambda n=n: simulate_feedback(prepared, feedback=True, nthread=n)
        jobs[f"feedback_off{n}"] = lambda n=n: simulate_feedback(prepared, feedback=False, nthread=n)
    run_episodes(specs, nthread=2)  # warm-up (thread pool, caches)
    best = dict.fromkeys(jobs, float("inf"))
    for _ in range(args.repeats):  # interleaved rounds: a load change hits every job alike
        for key, fn in jobs.items():
            best[key] = min(best[key], _best(fn, 1))
    episodes = {n: best[f"episodes{n}"] for n in (1, 2)}
    bare_zero = {n: best[f"bare_zero{n}"] for n in (1, 2)}
    bare_same = {n: best[f"bare_same{n}"] for n in (1, 2)}
    simulate_s = {n: best[f"simulate{n}"] for n in (1, 2)}
    prepare_s = best["prepare"]
    loop_s = _python_loop(sm, init[0], n_batch, n_steps)
    results = run_episodes(specs, nthread=2)

    total_steps = n_batch * n_steps
    out = {
        "robot": args.robot,
        "n_episodes": n_batch,
        "episode_duration_s": args.duration,
        "physics_steps_per_episode": n_steps,
        "total_physics_steps": total_steps,
        "sim_dt_s": sm.sim_dt,
        "cpu_count": os.cpu_count(),
        "load_average_1min_at_start": load_start,
        "load_average_1min_at_end": os.getloadavg()[0],
        "machine": platform.processor() or platform.machine(),
        "mujoco": mujoco.__version__,
        "overhead_ratio": episodes[2] / bare_zero[2],
        "overhead_ratio_goal": 1.3,
        "overhead_ratio_same_input": episodes[2] / bare_same[2],
        "overhead_ratio_nthread1": episodes[1] / bare_zero[1],
        "feedback_ratio": {mode: best[f"feedback_{mode}2"] / bare_same[2] for mode in ("on", "off")},
        "feedback_ratio_goal": 1.5,
        "feedback_ratio_nthread1": {mode: best[f"feedback_{mode}1"] / bare_same[1]
                                    for mode in ("on", "off")},
        "feedback_s": {f"{mode}_nthread{n}": best[f"feedback_{mode}{n}"] for mode in ("on", "off")
                       for n in (1, 2)},
        "run_episodes_s": {str(n): v for n, v in episodes.items()},
        "bare_rollout_zero_ctrl_s": {str(n): v for n, v in bare_zero.items()},
        "bare_rollout_same_input_s": {str(n): v for n, v in bare_same.items()},
        "python_loop_mj_step_s": loop_s,
        "us_per_step": {
            "bare_rollout_zero_ctrl_nthread1": 1e6 * bare_zero[1] / total_steps,
            "python_loop_mj_step": 1e6 * loop_s / total_steps,
        },
        "episodes_per_s": {str(n): n_batch / v for n, v in episodes.items()},
        "episodes_per_s_per_core": n_batch / episodes[2] / 2,
        "split_s": {
            "prepare_plan_ik_servo": prepare_s,
            "simulate_nthread1": simulate_s[1],
            "simulate_nthread2": simulate_s[2],
            "measure_nthread1": simulate_s[1] - bare_same[1],
        },
        "first_prepare_s": first_prepare,
        "episodes_fallen": sum(bool(r.terms.get("fallen")) for r in results),
        "episodes_ok": sum(r.status == "ok" for r in results),
    }
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
