"""Where the time of one CMA-ES iteration goes: planning, IK, servo inputs, physics, measurement,
process transport.

One iteration of one scenario (``--robot``, ``--step-length``, ``--step-period``; 10 s walks) is
the learning's real batch: the start phase is told, then the first CMA-ES ``ask`` gives
``popsize`` (8) candidate heights. The same batch is then

* split into its stages in this process, one thread, each timed alone: planning
  (:func:`zmpwalk.walking.walk.plan_spec`: gait, footsteps, ZMP preview), IK
  (:func:`zmpwalk.walking.joint_targets`), servo inputs (:func:`zmpwalk.sim.servo.servo_input`
  via :func:`zmpwalk.sim.episode.prepare_targets`), physics (one bare ``mujoco.rollout`` of the
  batch's own inputs) and measurement (:func:`zmpwalk.sim.episode.simulate` minus that rollout);
* evaluated whole through the learning's executors: serial (in-process) and
  ``ProcessExecutor(2)``; process transport = the 2-process wall time minus the in-process
  compute split over 2 workers (pickling, pipes, the slowest chunk's wait).

Prints JSON; every time is the best of ``--repeats`` rounds; the 1-minute load average is
printed beside (other processes on the 2 cores inflate all of them alike).
"""

from __future__ import annotations

import argparse
import json
import os
import time

import mujoco
import numpy as np
from mujoco import rollout

from zmpwalk.errors import ZmpWalkError
from zmpwalk.learn.cmaes import CmaConfig
from zmpwalk.learn.evaluators import MUJOCO
from zmpwalk.learn.executors import ProcessExecutor, SerialExecutor
from zmpwalk.learn.grid import Scenario
from zmpwalk.learn.scenario import ScenarioRun
from zmpwalk.robot import get_robot
from zmpwalk.sim.episode import _initial_state, prepare_targets, simulate
from zmpwalk.sim.model import load_sim_model
from zmpwalk.walking import WalkSpec, joint_targets
from zmpwalk.walking.walk import plan_spec


def _best(fn, repeats: int):
    best, out = float("inf"), None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def one_iteration(robot: str, L: float, T: float) -> list[tuple]:
    """The trials of the first CMA-ES iteration of a scenario (the start phase told first)."""
    run = ScenarioRun(Scenario(robot, L, T), CmaConfig())
    with SerialExecutor(MUJOCO) as ex:
        while True:
            trials = run.ask()
            if run.phase == "cma":
                return trials
            run.tell(ex.evaluate(trials))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot", default="nao-v5")
    ap.add_argument("--step-length", type=float, default=0.10)
    ap.add_argument("--step-period", type=float, default=0.6)
    ap.add_argument("--repeats", type=int, default=2)
    args = ap.parse_args()
    load_start = os.getloadavg()[0]
    trials = one_iteration(args.robot, args.step_length, args.step_period)
    specs = [WalkSpec(r, sl, sp, None if h is None else tuple(h), d) for r, sl, sp, h, d in trials]
    robot = get_robot(args.robot)
    sm = load_sim_model(args.robot)

    t_plan, plans = _best(lambda: [plan_spec(s) for s in specs], args.repeats)

    def ik():
        out = []
        for p in plans:
            try:
                out.append(joint_targets(robot, p))
            except ZmpWalkError:  # out of reach: the pipeline stops such a trial here too
                out.append(None)
        return out

    t_ik, targets = _best(ik, args.repeats)
    ok = [i for i, q in enumerate(targets) if q is not None]
    t_servo, prepared = _best(lambda: [prepare_targets(specs[i], plans[i], targets[i]) for i in ok],
                              args.repeats)
    init = np.repeat(_initial_state(args.robot)[None], len(prepared), axis=0)
    u = np.stack([p.servo.u for p in prepared])
    data = mujoco.MjData(sm.model)
    t_phys, _ = _best(lambda: rollout.rollout(sm.model, data, init, u), args.repeats)
    t_sim, results = _best(lambda: simulate(prepared, nthread=1), args.repeats)
    t_measure = max(0.0, t_sim - t_phys)

    with SerialExecutor(MUJOCO) as ex:
        t_serial, _ = _best(lambda: ex.evaluate(trials), args.repeats)
    with ProcessExecutor(2, MUJOCO) as ex:
        ex.evaluate(trials)  # start the pool, import and compile in the workers
        t_proc2, _ = _best(lambda: ex.evaluate(trials), args.repeats)
    compute = t_plan + t_ik + t_servo + t_sim
    stages = {"planning": t_plan, "ik": t_ik, "servo_inputs": t_servo, "physics": t_phys,
              "measurement": t_measure}
    out = {
        "robot": args.robot, "step_length_m": args.step_length, "step_period_s": args.step_period,
        "n_trials": len(trials), "n_simulated": len(ok), "sim_dt_s": sm.sim_dt,
        "physics_steps_per_episode": int(u.shape[1]),
        "stages_s": stages,
        "stages_fraction": {k: v / compute for k, v in stages.items()},
        "in_process_compute_s": compute,
        "serial_executor_s": t_serial,
        "process_executor_2_s": t_proc2,
        "process_transport_s": max(0.0, t_proc2 - compute / 2),
        "speedup_2_processes": t_serial / t_proc2,
        "episodes_per_s_per_core": len(trials) / t_proc2 / 2,
        "outcomes_simulated": [r.status if r.status != "ok" else
                               ("fallen" if r.terms["fallen"] else "ok") for r in results],
        "cpu_count": os.cpu_count(),
        "load_average_1min_at_start": load_start,
        "load_average_1min_at_end": os.getloadavg()[0],
        "mujoco": mujoco.__version__,
    }
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
