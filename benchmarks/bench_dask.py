"""Throughput of the learning's executors on real MuJoCo episodes: Dask with 1 and 2 local
workers against the serial executor, and the results identical across all three.

A batch of ``--trials`` real trials (one scenario, heights spread over the search box, 10 s walks
by default) is evaluated by :class:`~zmpwalk.learn.executors.SerialExecutor` and by
:class:`~zmpwalk.learn.executors.DaskExecutor` on a ``distributed.LocalCluster`` of 1 and of 2
single-threaded worker processes (the same scheduler/worker processes a ``dask scheduler`` /
``dask worker`` cluster runs; each cluster is warmed up with one batch first, which imports,
compiles the models and fills the workers' fixed-height caches). Prints JSON: wall time and
episodes/s of each, ``scaling_2_vs_1`` (ideal 2 on a quiet 2-core machine), and whether every
result equals the serial one (``identical_results``). The 1-minute load average is printed beside:
other processes on the cores cut the scaling.

    python benchmarks/bench_dask.py [--robot nao-v5] [--trials 8] [--duration 10]
"""

from __future__ import annotations

import argparse
import json
import os
import time

import numpy as np

from zmpwalk.learn.bounds import space_for
from zmpwalk.learn.evaluators import MUJOCO
from zmpwalk.learn.executors import DaskExecutor, SerialExecutor
from zmpwalk.learn.grid import Scenario


def batch(robot: str, L: float, T: float, n: int, duration: float) -> list[tuple]:
    """``n`` trials with heights on a deterministic spread inside the scenario's search box."""
    scenario = Scenario(robot, L, T, duration)
    space = space_for(robot, L, T, duration)
    rng = np.random.default_rng(7)
    x = 0.5 + 0.15 * rng.standard_normal((n, 5))
    heights = [space.to_params(np.clip(v, 0.0, 1.0)) for v in x]
    return [scenario.trial(h) for h in heights]


def timed(executor, trials) -> tuple[float, list[dict]]:
    t0 = time.perf_counter()
    out = executor._evaluate(list(trials))  # the executors' own path, no result cache
    return time.perf_counter() - t0, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot", default="nao-v5")
    ap.add_argument("--step-length", type=float, default=0.10)
    ap.add_argument("--step-period", type=float, default=0.6)
    ap.add_argument("--trials", type=int, default=8)
    ap.add_argument("--duration", type=float, default=10.0)
    args = ap.parse_args()
    from distributed import Client, LocalCluster

    trials = batch(args.robot, args.step_length, args.step_period, args.trials, args.duration)
    load_start = os.getloadavg()[0]
    serial = SerialExecutor(MUJOCO)
    timed(serial, trials[:1])  # warm-up: model compile, fixed-height rule
    t_serial, ref = timed(serial, trials)
    out = {"robot": args.robot, "step_length_m": args.step_length,
           "step_period_s": args.step_period, "n_trials": len(trials),
           "episode_duration_s": args.duration,
           "serial": {"wall_s": t_serial, "episodes_per_s": len(trials) / t_serial}}
    identical = True
    for n in (1, 2):
        with LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster, Client(cluster) as client:
            ex = DaskExecutor(client, MUJOCO)
            timed(ex, trials)  # warm-up
            t, res = timed(ex, trials)
            identical &= res == ref
            out[f"dask_{n}_workers"] = {"wall_s": t, "episodes_per_s": len(trials) / t,
                                        "address": client.scheduler.address}
    out["scaling_2_vs_1"] = out["dask_1_workers"]["wall_s"] / out["dask_2_workers"]["wall_s"]
    out["identical_results"] = bool(identical)
    out.update(cpu_count=os.cpu_count(), load_average_1min_at_start=load_start,
               load_average_1min_at_end=os.getloadavg()[0])
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
