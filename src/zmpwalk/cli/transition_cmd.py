"""``zmpwalk transition``: the speed-change experiment (abrupt, latched, CPG; paper Figs. 10-11)."""

from __future__ import annotations

import argparse
import json
import math

from zmpwalk.cli.common import finite_float, input_file, int_in, output_file
from zmpwalk.limits import EPISODE_DURATION, SEED, THREADS, TRIALS, describe
from zmpwalk.robot.registry import ROBOT_NAMES


def speed(text: str) -> tuple[float, float]:
    """argparse type: ``L,T`` = step length [m], step period [s], each in its accepted range."""
    from zmpwalk.gait.params import STEP_LENGTH_RANGE, STEP_PERIOD_RANGE

    parts = [p.strip() for p in text.split(",")]
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(
            f"{text!r} has {len(parts)} comma-separated values; expected L,T "
            "(step length [m], step period [s])")
    L, T = (finite_float(p) for p in parts)
    for name, v, (lo, hi), unit in (("step length", L, STEP_LENGTH_RANGE, "m"),
                                    ("step period", T, STEP_PERIOD_RANGE, "s")):
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(
                f"{name} {v:g} {unit} in {text!r} is out of range; expected {lo:g}..{hi:g} {unit}")
    return L, T


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "transition", help="change speed mid-walk three ways (abrupt, latched, CPG) over N trials",
        description="Walk at one speed, command another at --at seconds and compare three ways of "
        "changing the CoM height: abrupt (switch the Fourier series at the command), latched (at "
        "the next step) and cpg (the programmed CPG's output). Each trial has seeded perturbations "
        "(switch-time jitter +-0.1 s, torso mass +-5 %%, sole-floor friction 0.7-1.0).",
    )
    p.add_argument("--robot", choices=ROBOT_NAMES, required=True, help="robot model")
    p.add_argument("--from", dest="before", type=speed, required=True, metavar="L,T",
                   help="first speed: step length [m] 0..0.3, step period [s] 0.2..2")
    p.add_argument("--to", dest="after", type=speed, required=True, metavar="L,T",
                   help="second speed: step length [m] 0..0.3, step period [s] 0.2..2")
    p.add_argument("--at", type=finite_float, required=True, metavar="S",
                   help="command time from the start of the walk [s], 0..duration; it must "
                   "leave a step of each speed around it (a bad value's message gives the window)")
    p.add_argument("--trials", type=int_in("trials", TRIALS), default=10, metavar="N",
                   help=f"perturbed trials per method, {describe(TRIALS)} (default 10)")
    p.add_argument("--duration", type=finite_float, default=10.0, metavar="S",
                   help=f"length of the walk [s], {describe(EPISODE_DURATION)} (default 10)")
    p.add_argument("--seed", type=int_in("seed", SEED), default=0, metavar="K",
                   help=f"perturbation seed, {describe(SEED)} (default 0)")
    p.add_argument("--table", default=None, type=input_file, metavar="PATH",
                   help='learned heights, JSON {"L,T": [C, b1, b2, a1, a2]} [m] (default: '
                   "zmpwalk/data/learned_<robot>.json if shipped, else the fixed-height C with "
                   "b2 = -3 mm)")
    p.add_argument("--threads", type=int_in("threads", THREADS), default=2, metavar="N",
                   help=f"simulation threads, {describe(THREADS)} (results do not depend on it; "
                   "default 2)")
    p.add_argument("--feedback", choices=("on", "off"), default="off",
                   help="balance feedback from the robot's sensors in every trial (default off: "
                   "open loop, as the paper)")
    p.add_argument("--cpg-floor", choices=("on", "off"), default="on",
                   help="keep the CPG's height at or above the lowest point of either speed's "
                   "Fourier height (default on; off: the raw CPG output; abrupt/latched unchanged)")
    p.add_argument("--cpg-program", choices=("on", "off"), default="on",
                   help="program the CPG with the new speed's learned pattern over the first "
                   "new step (default on; off: only re-seed its frequencies and let it re-learn "
                   "the shape online; abrupt/latched unchanged)")
    p.add_argument("--json", action="store_true", help="print the full result as JSON")
    p.add_argument("--plot", default=None, type=output_file, metavar="PATH",
                   help="PNG figure to write (trial 0)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def _fmt(v, spec: str, width: int) -> str:
    bad = v is None or (isinstance(v, float) and not math.isfinite(v))
    return f"{'-':>{width}}" if bad else format(v, f"{width}{spec}")


def run(args: argparse.Namespace) -> int:
    from zmpwalk.transition import TransitionSpec, load_table, run_transition

    table, _ = load_table(args.table, args.robot)
    spec = TransitionSpec(args.robot, args.before, args.after, args.at, trials=args.trials,
                          duration=args.duration, seed=args.seed, table=table,
                          feedback=args.feedback == "on", cpg_floor=args.cpg_floor == "on",
                          cpg_program=args.cpg_program == "on")
    result = run_transition(spec, nthread=args.threads, progress=None if not args.quiet else False)
    if args.plot:
        from zmpwalk.transition.figure import save_transition_plot

        save_transition_plot(args.plot, result)
    doc = result.doc
    if args.json:
        print(json.dumps(doc, indent=2, allow_nan=False))
        return 0
    print(f"{doc['robot']}: {args.before} -> {args.after} at {args.at:g} s, {doc['trials']} "
          f"trials, heights {doc['from']['height_source']}/{doc['to']['height_source']}, "
          f"{doc['wall_s']:.1f} s")
    print(f"{'method':8} {'falls':>5} {'unreach':>7} {'peak_zdd':>9} {'sum_tau2':>9} {'walked':>9} "
          f"{'t_fall':>6}")
    for m, s in doc["methods"].items():
        print(f"{m:8} {s['falls']:>5} {s['unreachable']:>7} {_fmt(s['peak_zdd'], '.3g', 9)} "
              f"{_fmt(s['mean_sum_tau2'], '.4g', 9)} {_fmt(s['mean_sum_tau2_walked'], '.4g', 9)} "
              f"{_fmt(s['mean_time_to_fall_s'], '.2f', 6)}")
    return 0
