"""Time the learning pipeline on real MuJoCo episodes and extrapolate the full reproduction. Prints JSON.

Runs a **reduced budget** (by default the ``--quick`` grid: 2 scenarios x 2 CMA-ES iterations, the
fixed-height search and the final re-evaluations, i.e. 2 x 24 + 2 x 6 + ... episodes) for one
robot through the same code as ``zmpwalk reproduce``, then extrapolates to the full experiment
(12 scenarios x (240 CMA-ES trials + 12 fixed-height + 2 final episodes) = 3048 episodes) from the
measured episodes per second, plus the per-scenario set-up (fixed-height rule and reach scan)
measured separately. Goal: <= 180 s per robot on the 2-core reference machine.

    python benchmarks/bench_reproduce.py [--robot nao-v5] [--workers 2] [--iterations 2]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from dataclasses import replace
from pathlib import Path

from zmpwalk.learn import CmaConfig, make_executor
from zmpwalk.learn.bounds import space_for
from zmpwalk.learn.grid import STEP_LENGTHS, STEP_PERIODS, quick_grid
from zmpwalk.learn.runs import run_scenarios

GOAL_S = 180.0


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot", default="nao-v5")
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--iterations", type=int, default=2)
    args = ap.parse_args(argv)

    full = CmaConfig()
    config = replace(full, iterations=args.iterations)
    grid = quick_grid(args.robot)
    t0 = time.perf_counter()
    for s in grid:  # set-up cost per scenario (cached afterwards in this process)
        space_for(s.robot, s.step_length, s.step_period, s.duration)
    setup_per_scenario = (time.perf_counter() - t0) / len(grid)

    executor = make_executor(args.workers)
    try:
        executor.evaluate([grid[0].trial(None)])  # start the workers (imports, model compile)
        with tempfile.TemporaryDirectory() as out:
            t0 = time.perf_counter()
            runs, _ = run_scenarios(grid, config, Path(out), executor,
                                    progress=False)
            wall = time.perf_counter() - t0
    finally:
        executor.close()
    episodes = sum(r.episodes for r in runs)
    rate = episodes / wall
    n_full = len(STEP_LENGTHS) * len(STEP_PERIODS)
    full_episodes = n_full * (full.trials + full.fixed_budget + 2)
    projected = full_episodes / rate + n_full * setup_per_scenario
    out = {
        "benchmark": "reproduce_per_robot",
        "robot": args.robot,
        "executor": executor.describe(),
        "measured": {"scenarios": len(grid), "iterations": args.iterations, "episodes": episodes,
                     "wall_s": wall, "episodes_per_s": rate,
                     "setup_s_per_scenario (rule + reach scan)": setup_per_scenario},
        "trials_per_s": rate,
        "extrapolated_full": {"scenarios": n_full, "episodes": full_episodes,
                              "wall_s": projected, "method": "episodes / measured rate + 12 x set-up"},
        "goal_s": GOAL_S,
        "meets_goal": bool(projected <= GOAL_S),
        "episode_cpu_s (needed for the goal, per core)":
            executor.workers * (GOAL_S - n_full * setup_per_scenario) / full_episodes,
    }
    print(json.dumps(out, indent=2))
    return out


if __name__ == "__main__":
    main()
