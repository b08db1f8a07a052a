"""``zmpwalk plan``: plan a walk and write its samples as CSV (and optionally a plot).

The CSV is :func:`zmpwalk.gait.plan_csv.write_csv`, the plot
:func:`zmpwalk.viz.plan_plot.save_plan_plot`.
"""

from __future__ import annotations

import argparse

from zmpwalk.cli.common import finite_float, float_list, output_file
from zmpwalk.limits import HEIGHT_AMPLITUDE_MAX, HEIGHT_C_MAX

#: Longest planned walk [s] (the planner's MAX_DURATION, here without importing NumPy).
MAX_DURATION = 3600.0


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "plan", help="plan a ZMP walk and write its 5 ms samples as CSV",
        description="Plan a straight ZMP walk from standing to standing and write one CSV row per "
        "control sample.",
    )
    p.add_argument("--step-length", type=finite_float, required=True, metavar="M",
                   help="forward distance between successive footholds [m], 0..0.30")
    p.add_argument("--step-period", type=finite_float, required=True, metavar="S",
                   help="duration of one step [s], 0.2..2.0")
    p.add_argument("--duration", type=finite_float, default=10.0, metavar="S",
                   help=f"length of the walk [s], 0..{MAX_DURATION:g} (default 10)")
    p.add_argument("--height", type=float_list(5), default=None, metavar="C,b1,b2,a1,a2",
                   help=f"Fourier CoM height coefficients [m], t counted from the first step: "
                   f"0 < C <= {HEIGHT_C_MAX:g}, each amplitude within +-{HEIGHT_AMPLITUDE_MAX:g}; "
                   "write --height=... when C is negative (default: fixed 0.26 m)")
    p.add_argument("--out", required=True, type=output_file, metavar="PATH",
                   help="CSV file to write")
    p.add_argument("--plot", default=None, type=output_file, metavar="PATH",
                   help="PNG plot to write (written together with the CSV: both or neither)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from zmpwalk import progress
    from zmpwalk.atomic import atomic_group
    from zmpwalk.gait import DEFAULT_COM_HEIGHT, FourierHeight, GaitParams, plan_walk
    from zmpwalk.gait.plan_csv import write_csv

    gait = GaitParams(step_length=args.step_length, step_period=args.step_period)
    vec = args.height if args.height is not None else (DEFAULT_COM_HEIGHT, 0, 0, 0, 0)
    height = FourierHeight.from_vector(vec, gait.step_period, t0=gait.first_step_time)
    # Stages, for long plans (a 600 s plan takes seconds, its 17 MB CSV as long again).
    with progress.bar(2 + bool(args.plot), desc="plan", unit="stage") as bar:
        plan = plan_walk(gait, height, args.duration)
        bar.update(1)
        bar.set_description("plan: write CSV")
        with atomic_group() as group:  # a failed plot leaves no CSV behind
            write_csv(plan, group.path(args.out, ".csv"))
            bar.update(1)
            if args.plot:
                from zmpwalk.viz.plan_plot import save_plan_plot

                bar.set_description("plan: plot")
                save_plan_plot(group.path(args.plot, ".png"), plan)
                bar.update(1)
    n = plan.timeline.n_walking_steps
    print(f"planned {n} steps, {len(plan.samples().t)} samples -> {args.out}")
    return 0
