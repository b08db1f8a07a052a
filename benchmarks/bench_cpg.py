"""Time 10 s of the 4-oscillator CPG at 1 kHz (RK4, teaching a Fourier height). Prints JSON.

Goal: <= 20 ms per 10 s run, numba compile time excluded (reported separately; the kernels
are cached on disk, so "compile" is the first call of this process, load or compile).
"""

from __future__ import annotations

import json
import time

import numpy as np

from zmpwalk.cpg import FourierSignal, HopfParams, initial_state_for, integrate


def main(repeats: int = 20) -> dict:
    params = HopfParams()
    sig = FourierSignal(0.255, 0.004, -0.003, 0.006, 0.002, 0.8)
    state = initial_state_for(sig, 4, params)
    t0 = time.perf_counter()
    integrate(state, sig, 0.01, params)
    first_call = time.perf_counter() - t0
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        traj = integrate(state, sig, 10.0, params)
        times.append(time.perf_counter() - t0)
    assert np.all(np.isfinite(traj.z))
    out = {
        "benchmark": "cpg_rk4_10s_1kHz",
        "n_oscillators": state.n,
        "steps": len(traj.t) - 1,
        "median_s": float(np.median(times)),
        "min_s": float(np.min(times)),
        "goal_s": 0.020,
        "meets_goal": bool(np.median(times) <= 0.020),
        "first_call_s (numba load or compile)": first_call,
        "includes": "teaching-signal sampling, RK4, analytic z/zd/zdd each step, guards",
    }
    print(json.dumps(out, indent=2))
    return out


if __name__ == "__main__":
    main()
