"""``zmpwalk plan``: plan a walk and write its samples as CSV (and optionally a plot)."""

from __future__ import annotations

import argparse

from zmpwalk.atomic import atomic_path
from zmpwalk.cli.common import finite_float, float_list

#: CSV columns, in order (s, m, m/s, m/s^2, world frame; support is a Support code).
COLUMNS = (
    "t", "zmp_x", "zmp_y", "com_x", "com_y", "com_z", "com_vx", "com_vy", "com_vz",
    "com_ax", "com_ay", "com_az", "left_x", "left_y", "left_z", "right_x", "right_y", "right_z",
    "support",
)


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
                   help="length of the walk [s] (default 10)")
    p.add_argument("--height", type=float_list(5), default=None, metavar="C,b1,b2,a1,a2",
                   help="Fourier CoM height coefficients [m], t counted from the first step; write "
                   "--height=... when C is negative (default: fixed 0.26 m)")
    p.add_argument("--out", required=True, metavar="PATH", help="CSV file to write")
    p.add_argument("--plot", default=None, metavar="PATH", help="PNG plot to write")
    p.set_defaults(func=run)


def write_csv(plan, path: str) -> None:
    """Write the plan's samples to ``path`` atomically (temp file in the same folder, then rename)."""
    import numpy as np

    s = plan.samples()
    data = np.column_stack([
        s.t, s.zmp, s.com_pos, s.com_vel, s.com_acc, s.left_pos, s.right_pos, s.support,
    ])
    with atomic_path(path, ".csv") as tmp:
        np.savetxt(tmp, data, delimiter=",", header=",".join(COLUMNS), comments="", fmt="%.9g")


def run(args: argparse.Namespace) -> int:
    from zmpwalk.gait import DEFAULT_COM_HEIGHT, FourierHeight, GaitParams, plan_walk

    gait = GaitParams(step_length=args.step_length, step_period=args.step_period)
    vec = args.height if args.height is not None else (DEFAULT_COM_HEIGHT, 0, 0, 0, 0)
    height = FourierHeight.from_vector(vec, gait.step_period, t0=gait.first_step_time)
    plan = plan_walk(gait, height, args.duration)
    write_csv(plan, args.out)
    if args.plot:
        with atomic_path(args.plot, ".png") as tmp:
            plot_plan(plan, tmp)
    n = plan.timeline.n_walking_steps
    print(f"planned {n} steps, {len(plan.samples().t)} samples -> {args.out}")
    return 0


def plot_plan(plan, path: str) -> None:
    """Ground plane (footprints, ZMP, CoM) and x(t), y(t), z(t) with the ZMP, saved as PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    p = plan.params
    s = plan.samples()
    fig = plt.figure(figsize=(12, 10), constrained_layout=True)
    grid = fig.add_gridspec(4, 1, height_ratios=[1.3, 1, 1, 1])
    ax = fig.add_subplot(grid[0])
    for f in plan.footsteps:
        color = "tab:blue" if f.side == "left" else "tab:red"
        ax.add_patch(Rectangle(
            (f.x + p.sole_center_x - p.sole_length / 2, f.y - p.sole_width / 2),
            p.sole_length, p.sole_width, fill=False, ec=color, lw=1.0))
    ax.plot(s.zmp[:, 0], s.zmp[:, 1], "k-", lw=1.0, label="ZMP reference")
    ax.plot(s.com_pos[:, 0], s.com_pos[:, 1], "g-", lw=1.5, label="CoM")
    ax.plot([], [], color="tab:blue", label="left soles")
    ax.plot([], [], color="tab:red", label="right soles")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"ground plane: step {p.step_length:g} m, {p.step_period:g} s, "
                 f"{plan.timeline.n_walking_steps} steps")
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8)
    ax.grid(alpha=0.3)
    for i, (label, col) in enumerate((("x", 0), ("y", 1), ("z", 2))):
        a = fig.add_subplot(grid[i + 1])
        a.plot(s.t, s.com_pos[:, col], "g-", label=f"CoM {label}")
        if col < 2:
            a.plot(s.t, s.zmp[:, col], "k-", lw=0.8, label=f"ZMP {label}")
        else:
            b = a.twinx()
            b.plot(s.t, s.left_pos[:, 2], color="tab:blue", lw=0.6, label="left foot z")
            b.plot(s.t, s.right_pos[:, 2], color="tab:red", lw=0.6, label="right foot z")
            b.set_ylabel("foot z [m]")
            b.legend(loc="upper right", fontsize=7)
        a.set_ylabel(f"CoM {label} [m]")
        a.grid(alpha=0.3)
        a.legend(loc="upper left", fontsize=7)
    a.set_xlabel("t [s]")
    fig.savefig(path, dpi=100, format="png")
    plt.close(fig)
