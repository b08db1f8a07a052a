"""Where the time of one CMA-ES iteration goes: planning, multi-body correction (with its IK), servo
inputs, physics, measurement, process transport; and the physics floor of a full learning.

One iteration of one scenario (``--robot``, ``--step-length``, ``--step-period``; 10 s walks) is
the learning's real batch: the start phase is told, then the first CMA-ES ``ask`` gives the
iteration's candidate heights. The same batch is then

* split into its stages in this process, one thread, each timed alone: planning
  (:func:`zmpwalk.walking.walk.plan_spec`: gait, footsteps, ZMP preview), the multi-body ZMP
  correction (:func:`zmpwalk.walking.multibody.correct_plan`, which runs the whole-body IK of
  every iterate; an out-of-reach trial stops in its first IK, as in the pipeline), servo inputs
  (:func:`zmpwalk.sim.servo.servo_input` via :func:`zmpwalk.sim.episode.prepare_targets`),
  physics (one bare ``mujoco.rollout`` of the batch's own inputs, full length) and measurement
  (:func:`zmpwalk.sim.episode.simulate` minus that rollout); ``ik_one_pass_s`` is one plain IK
  of the uncorrected plans (information; inside the correction stage in the pipeline);
* evaluated whole through the learning's executors, on **fresh** trials: every timed round uses a
  new executor (the executors cache results by trial, so a second evaluate of the same trials is
  a cache hit and measures nothing); the process pool is started and warmed on a different,
  short trial first. Process transport = the 2-process wall time minus the in-process compute
  split over 2 workers (pickling, pipes, the slowest chunk's wait).

**Physics floor** of ``zmpwalk reproduce --robot R`` learning (12 scenarios x ``trials`` CMA-ES
trials): the bare-rollout seconds of every physics step it would simulate, over 2 cores. Per
trial, the sample (this iteration's trials, or ``--sample-results``: the CMA-ES trials of a
finished ``learn``/``reproduce`` run) gives the fraction that reaches the physics (the rest
stop in the IK) and, under the learning's early exit (1 s chunks), the steps a fallen trial still
simulates (to the end of the chunk it fell in); the bare cost per step is this run's rollout
CPU time (one thread), or ``--us-per-step`` (a quiet machine's figure).
Scaling one scenario's sample to the 12 is an assumption, printed with the number.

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
from zmpwalk.learn.evaluators import EARLY_EXIT_S, MUJOCO
from zmpwalk.learn.executors import ProcessExecutor, SerialExecutor
from zmpwalk.learn.grid import STEP_LENGTHS, STEP_PERIODS, Scenario
from zmpwalk.learn.scenario import ScenarioRun
from zmpwalk.robot import get_robot
from zmpwalk.sim.episode import _initial_state, prepare_targets, simulate
from zmpwalk.sim.model import load_sim_model
from zmpwalk.walking import WalkSpec, joint_targets
from zmpwalk.walking.multibody import correct_plan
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
    ap.add_argument("--sample-results", default=None,
                    help="results.json of a finished learn/reproduce run: its CMA-ES trials are the "
                         "floor's sample (default: this iteration's trials)")
    ap.add_argument("--us-per-step", type=float, default=None,
                    help="bare cost per physics step for the floor [us] (e.g. measured on a quiet "
                         "machine); default this run's rollout CPU time")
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

    t_ik, _ = _best(ik, args.repeats)

    def correct():
        out = []
        for p in plans:
            try:
                out.append(correct_plan(robot, p))
            except ZmpWalkError:  # out of reach: stops in the correction's first IK
                out.append(None)
        return out

    t_corr, corrections = _best(correct, args.repeats)
    ok = [i for i, c in enumerate(corrections) if c is not None]
    t_servo, prepared = _best(lambda: [prepare_targets(specs[i], corrections[i].plan, corrections[i].targets,
                                                       corrections[i]) for i in ok], args.repeats)
    init = np.repeat(_initial_state(args.robot)[None], len(prepared), axis=0)
    u = np.stack([p.servo.u for p in prepared])
    data = mujoco.MjData(sm.model)
    t_phys, _ = _best(lambda: rollout.rollout(sm.model, data, init, u), args.repeats)
    cpu_phys = float("inf")  # the same rollout's CPU time (one thread): less inflated by other load
    for _ in range(args.repeats):
        c0 = time.process_time()
        rollout.rollout(sm.model, data, init, u)
        cpu_phys = min(cpu_phys, time.process_time() - c0)
    t_sim, results = _best(lambda: simulate(prepared, nthread=1), args.repeats)
    t_measure = max(0.0, t_sim - t_phys)

    def fresh(make):
        def run():
            with make() as ex:
                ex.evaluate([warm])  # a different trial: starts the pool, imports, compiles
                t0 = time.perf_counter()
                ex.evaluate(trials)
                return time.perf_counter() - t0
        return min(run() for _ in range(args.repeats))

    warm = (args.robot, args.step_length, args.step_period, None, 2.0)
    t_serial = fresh(lambda: SerialExecutor(MUJOCO))
    t_proc2 = fresh(lambda: ProcessExecutor(2, MUJOCO))
    compute = t_plan + t_corr + t_servo + t_sim
    stages = {"planning": t_plan, "multibody_correction": t_corr, "servo_inputs": t_servo,
              "physics": t_phys, "measurement": t_measure}

    # physics floor of the full learning, from this sample under the learning's early exit
    n_steps = int(u.shape[1])
    us_step = t_phys / (len(prepared) * n_steps)
    us_cpu = cpu_phys / (len(prepared) * n_steps)
    us_floor = args.us_per_step * 1e-6 if args.us_per_step else us_cpu
    chunk = int(round(EARLY_EXIT_S / sm.sim_dt))

    def simulated_steps(fallen: bool, t_fall: float) -> int:
        return min(n_steps, int(np.ceil(t_fall / sm.sim_dt / chunk)) * chunk) if fallen else n_steps

    if args.sample_results:  # the CMA-ES trials of a finished learn/reproduce run
        doc = json.loads(open(args.sample_results).read())
        recs = [r for sc in doc["scenarios"] for it in sc["convergence"] for r in it["records"]]
        sim = [r for r in recs if r["status"] == "ok"]
        steps = [simulated_steps(bool(r["fallen"]), float(r["time_to_fall_s"])) for r in sim]
        frac_sim, sample = len(sim) / len(recs), f"{len(recs)} CMA-ES trials of {args.sample_results}"
    else:
        steps = [simulated_steps(r.status == "ok" and r.terms["fallen"],
                                 r.terms.get("time_to_fall_s", 0.0)) for r in results]
        frac_sim, sample = len(ok) / len(trials), f"this iteration's {len(trials)} trials"
    n_scen = len(STEP_LENGTHS) * len(STEP_PERIODS)
    all_trials = n_scen * CmaConfig().trials
    floor = all_trials * frac_sim * float(np.mean(steps)) * us_floor / 2.0
    out = {
        "robot": args.robot, "step_length_m": args.step_length, "step_period_s": args.step_period,
        "n_trials": len(trials), "n_simulated": len(ok), "sim_dt_s": sm.sim_dt,
        "physics_steps_per_episode": n_steps,
        "stages_s": stages,
        "stages_fraction": {k: v / compute for k, v in stages.items()},
        "multibody_correction_per_trial_s": t_corr / len(trials),
        "ik_one_pass_s": t_ik,
        "in_process_compute_s": compute,
        "serial_executor_s": t_serial,
        "process_executor_2_s": t_proc2,
        "process_transport_s": max(0.0, t_proc2 - compute / 2),
        "speedup_2_processes": t_serial / t_proc2,
        "trials_per_s_per_core": len(trials) / t_proc2 / 2,
        "outcomes_simulated": [r.status if r.status != "ok" else
                               ("fallen" if r.terms["fallen"] else "ok") for r in results],
        "physics_floor": {
            "what": (f"bare rollout seconds of every physics step of {n_scen} scenarios x "
                     f"{CmaConfig().trials} trials, over 2 cores; fraction simulated and early-exit "
                     "steps from the sample, scaled to every scenario"),
            "sample": sample,
            "us_per_bare_step_wall": us_step * 1e6,
            "us_per_bare_step_cpu": us_cpu * 1e6,
            "us_per_bare_step_used": us_floor * 1e6,
            "us_per_step_source": "--us-per-step" if args.us_per_step else "this run's rollout CPU time",
            "fraction_of_trials_simulated": frac_sim,
            "mean_steps_per_simulated_trial": float(np.mean(steps)),
            "trials": all_trials,
            "floor_s": floor,
            "goal_s": 180.0,
            "goal_reachable_at_this_step": floor <= 180.0,
        },
        "cpu_count": os.cpu_count(),
        "load_average_1min_at_start": load_start,
        "load_average_1min_at_end": os.getloadavg()[0],
        "mujoco": mujoco.__version__,
    }
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
