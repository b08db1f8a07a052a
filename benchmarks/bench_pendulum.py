"""Solve time of the Kagami tridiagonal CoM solve against the window length n.

Prints JSON: per n the median time of :func:`zmpwalk.gait.solve_com` (gain, diagonals, boundary
terms, LAPACK call, result assembly) and of a bare LAPACK ``dgtsv`` call on the same prebuilt
system (both horizontal axes as two right-hand sides), the fitted log-log slope of each (expect
about 1: O(n)), and their ratio. ``solve_com`` *is* dgtsv plus O(n) NumPy set-up, so the ratio
measures the wrapper's overhead (goal <= 2), not a different algorithm. Also times one
``plan_walk`` of a 10 s walk.

Usage: ``python benchmarks/bench_pendulum.py [--repeats N]``
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np
from scipy.linalg import lapack

from zmpwalk.gait import FourierHeight, GaitParams, plan_walk, solve_com
from zmpwalk.gait.pendulum import pendulum_gain

G, DT = 9.81, 0.005


def _median_time(fn, repeats: int) -> float:
    fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


def _system(n: int, rng: np.random.Generator):
    t = np.arange(n) * DT
    z = 0.26 + 0.005 * np.cos(2 * np.pi * t / 0.4)
    zdd = -0.005 * (2 * np.pi / 0.4) ** 2 * np.cos(2 * np.pi * t / 0.4)
    p = np.cumsum(rng.normal(0, 1e-3, (n, 2)), axis=0)
    return p, z, zdd


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=200)
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    ns = np.unique(np.round(np.logspace(np.log10(200), np.log10(20_000), 9)).astype(int))
    rows = []
    for n in ns:
        p, z, zdd = _system(int(n), rng)
        k = pendulum_gain(z, zdd, DT, G)[1:-1]
        d, off = 1 + 2 * k, -k
        b = np.asfortranarray(p[1:-1])
        b[0] += k[0] * p[0]
        b[-1] += k[-1] * p[-1]

        def bare(d=d, off=off, b=b):
            lapack.dgtsv(off[1:], d, off[:-1], b)

        def ours(p=p, z=z, zdd=zdd):
            solve_com(p, z, zdd, DT, p[0], p[-1], G)

        reps = max(20, args.repeats * 2000 // int(n))
        rows.append({"n": int(n), "solve_com_s": _median_time(ours, reps),
                     "dgtsv_s": _median_time(bare, reps)})
    ln = np.log([r["n"] for r in rows])
    slope = {key: float(np.polyfit(ln, np.log([r[key] for r in rows]), 1)[0])
             for key in ("solve_com_s", "dgtsv_s")}
    for r in rows:
        r["ratio"] = r["solve_com_s"] / r["dgtsv_s"]
    gp = GaitParams(step_length=0.10, step_period=0.4)
    h = FourierHeight(0.26, 0.0, 0.005, 0.0, 0.0, 0.4)
    walk = _median_time(lambda: plan_walk(gp, h, 10.0), 50)
    print(json.dumps({
        "rows": rows,
        "loglog_slope_solve_com": slope["solve_com_s"],
        "loglog_slope_dgtsv": slope["dgtsv_s"],
        "ratio_max": max(r["ratio"] for r in rows),
        "ratio_at_n_20000": rows[-1]["ratio"],
        "ratio_meaning": "solve_com wraps dgtsv: the ratio is its NumPy set-up overhead",
        "plan_walk_10s_0.4s_steps_s": walk,
    }, indent=2))


if __name__ == "__main__":
    main()
