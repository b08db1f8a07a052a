"""``zmpwalk learn`` (one scenario) and ``zmpwalk reproduce`` (the paper's 12-scenario grid)."""

from __future__ import annotations

import argparse
from pathlib import Path

from zmpwalk.cli.common import finite_float, int_in, output_dir, scheduler_url
from zmpwalk.errors import CheckpointError, ZmpWalkError
from zmpwalk.limits import ITERATIONS, LEARN_FEEDBACK, POPSIZE, SCORE_WALKS, SEED, WORKERS, describe
from zmpwalk.robot.registry import ROBOT_NAMES as ROBOT_CHOICES

#: What ``learn`` writes under --out (checked before any work).
LEARN_FILES = ("results.json", "checkpoint.pkl")


def _common(p) -> None:
    p.add_argument("--workers", type=int_in("workers", WORKERS), default=None, metavar="N",
                   help=f"local worker processes, {describe(WORKERS)} (default: the usable CPUs; "
                   "1 = in this process)")
    p.add_argument("--scheduler", type=scheduler_url, default=None, metavar="URL",
                   help="evaluate on a Dask distributed cluster at tcp://HOST:PORT instead")
    p.add_argument("--resume", action="store_true",
                   help="continue from the checkpoints under --out (without it, start afresh); "
                   "exit 2 when there is none to continue from")
    p.add_argument("--seed", type=int_in("seed", SEED), default=1, metavar="K",
                   help=f"CMA-ES seed, {describe(SEED)} (default 1)")
    p.add_argument("--cost", choices=("tau2", "joule"), default="tau2",
                   help="energy to minimise: sum of squared torques [N^2 m^2] (the paper's) or "
                   "Joule winding losses [J] (default tau2)")
    p.add_argument("--score-walks", type=int_in("score_walks", SCORE_WALKS), default=1, metavar="K",
                   help=f"walks that score each trial, {describe(SCORE_WALKS)}: the nominal walk and "
                   "K-1 seeded perturbed ones (torso mass +-5 %%, friction 0.7-1.0, the same draws "
                   "for every trial), averaged; a fall in any walk is a fall (default 1: the "
                   "nominal walk alone)")
    p.add_argument("--feedback", choices=LEARN_FEEDBACK, default="auto",
                   help="walk the trials with the balance feedback: auto (default) where no "
                   "fixed height stays up open loop or the open-loop start does not walk all of "
                   "20 perturbed walks, on everywhere, off nowhere")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--evaluator", default=None, help=argparse.SUPPRESS)  # tests: module:function


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "learn", help="learn the energy-efficient vertical CoM motion of one walk with CMA-ES",
        description="CMA-ES over the 5 Fourier terms (C, b1, b2, a1, a2) of the vertical CoM for one "
        "step length and period; writes results.json, a checkpoint every iteration and figures.",
    )
    p.add_argument("--robot", choices=ROBOT_CHOICES, required=True)
    p.add_argument("--step-length", type=finite_float, required=True, metavar="M",
                   help="forward distance between successive footholds [m], 0..0.30")
    p.add_argument("--step-period", type=finite_float, required=True, metavar="S",
                   help="duration of one step [s], 0.2..2.0")
    p.add_argument("--out", required=True, type=output_dir(LEARN_FILES, ("figures",)),
                   metavar="DIR", help="output folder")
    p.add_argument("--iterations", type=int_in("iterations", ITERATIONS), default=30, metavar="N",
                   help=f"CMA-ES iterations, {describe(ITERATIONS)} (default 30)")
    p.add_argument("--popsize", type=int_in("popsize", POPSIZE), default=8, metavar="N",
                   help=f"candidates per iteration, {describe(POPSIZE)} (default 8)")
    _common(p)
    p.set_defaults(func=run_learn)

    r = subparsers.add_parser(
        "reproduce", help="reproduce the paper: learn all 12 walks per robot, write results and report",
        description="For each robot, the 12 scenarios (step length 0.06-0.18 m x period 0.4-0.8 s), "
        "240 trials each, both baselines, a 10 s re-evaluation; writes OUT/<robot>/results.json and "
        "report.md with figures. Checkpoints per scenario; --resume continues.",
    )
    r.add_argument("--robot", choices=(*ROBOT_CHOICES, "all"), default="all")
    r.add_argument("--out", default="out/reproduce", type=output_dir(), metavar="DIR",
                   help="output folder (default out/reproduce)")
    r.add_argument("--quick", action="store_true",
                   help="small-budget demo: 2 scenarios x 2 iterations per robot")
    r.add_argument("--heldout", action="store_true",
                   help="also run the generalisation's held-out CMA-ES runs (one 240-trial run "
                   "per held-out speed, 8 per robot; off by default: about 20 min for both "
                   "robots on 2 workers)")
    r.add_argument("--ship-tables", action="store_true",
                   help="also write the learned tables into the package data (zmpwalk/data), "
                   "where walk --height learned and transition read them")
    _common(r)
    r.set_defaults(func=run_reproduce)


def _executor(args):
    from zmpwalk.learn.evaluators import MUJOCO
    from zmpwalk.learn.executors import make_executor

    return make_executor(args.workers, args.scheduler, args.evaluator or MUJOCO)


def _progress(args) -> bool:
    from zmpwalk import progress

    return not args.quiet and progress.enabled()


def _nothing_to_resume(what: str, where: str) -> CheckpointError:
    return CheckpointError(f"--resume: nothing to resume: no checkpoint {what} {where!r}; expected "
                           "the --out of an earlier run (drop --resume to start afresh)")


def _check_start(scenario) -> None:
    """A walk with no fixed-height rule has no start for CMA-ES: bad input, before any work."""
    from zmpwalk.walking import fixed_height

    try:
        fixed_height(scenario.robot, scenario.step_length, scenario.step_period, scenario.duration)
    except ZmpWalkError as exc:
        raise ZmpWalkError(f"cannot learn {scenario.robot} at {scenario.step_length:g} m / "
                           f"{scenario.step_period:g} s: no fixed-height start: {exc}") from None


def run_learn(args: argparse.Namespace) -> int:
    from zmpwalk.learn import CmaConfig, Scenario
    from zmpwalk.pipeline import learn_scenario

    scenario = Scenario(args.robot, args.step_length, args.step_period)
    config = CmaConfig(popsize=args.popsize, iterations=args.iterations, seed=args.seed, cost=args.cost,
                       score_walks=args.score_walks, feedback=args.feedback)
    checkpoint = Path(args.out) / "checkpoint.pkl"
    if args.resume and not checkpoint.exists():
        raise _nothing_to_resume("at", str(checkpoint))
    _check_start(scenario)
    executor = _executor(args)
    try:
        doc = learn_scenario(scenario, config, args.out, executor, resume=args.resume, progress=_progress(args))
    finally:
        executor.close()
    s = doc["scenarios"][0]
    if s["status"] != "ok":
        print(f"{scenario.key}: {s['status']}: {s['message']}")
        return 1
    p = s["params"]
    print(f"{scenario.key}: C={p['C']:.4f} b1={p['b1']:+.4f} b2={p['b2']:+.4f} a1={p['a1']:+.4f} "
          f"a2={p['a2']:+.4f} m; sum_tau2 {_g(s['sum_tau2_learned'])} vs {_g(s['sum_tau2_fixed_offset'])} "
          f"at offset ({_pct(s['reduction_vs_offset'])}), {_pct(s['reduction_vs_best_fixed'])} vs best "
          f"fixed; {'FELL' if s['fallen_learned'] else 'walked 10 s'}; {s['trials']} trials in "
          f"{doc['session_wall_time_s']:.1f} s -> {args.out}/results.json")
    return 0


def _g(v) -> str:
    """A term of the summary line; None (a baseline that fell has no energy to compare) -> n/a."""
    return "n/a" if v is None else f"{v:.4g}"


def _pct(v) -> str:
    return "n/a" if v is None else f"{100 * v:+.1f} %"


def run_reproduce(args: argparse.Namespace) -> int:
    from zmpwalk.learn import CmaConfig
    from zmpwalk.pipeline import reproduce

    robots = ROBOT_CHOICES if args.robot == "all" else (args.robot,)
    config = CmaConfig(seed=args.seed, cost=args.cost, score_walks=args.score_walks,
                       feedback=args.feedback)
    if args.resume and not any(any((Path(args.out) / r / "checkpoints").glob("*.pkl"))
                               for r in robots):
        raise _nothing_to_resume("under", str(Path(args.out) / "<robot>" / "checkpoints"))
    executor = _executor(args)
    failed = 0
    try:
        for robot in robots:
            doc = reproduce(robot, args.out, config, executor, resume=args.resume, quick=args.quick,
                            progress=_progress(args), ship_tables=args.ship_tables,
                            heldout=args.heldout)
            sm = doc["summary"]
            # A scenario out of the model's reach is a measurement; a learned gait that falls on
            # its re-walk is a failure of the experiment.
            failed += sm["learned_fallen"]
            print(f"{robot}: {sm['scenarios_ok']}/{sm['scenarios']} scenarios, mean reduction "
                  f"{_pct(sm['mean_reduction_vs_offset'])} vs offset (paper +25.0 %), "
                  f"{_pct(sm['mean_reduction_vs_best_fixed'])} vs best fixed, Joule "
                  f"{_pct(sm['mean_joule_reduction_vs_offset'])}; {sm['learned_fallen']} learned fell; "
                  f"{doc['session_wall_time_s']:.1f} s -> {args.out}/{robot}/report.md")
    finally:
        executor.close()
    return 1 if failed else 0
