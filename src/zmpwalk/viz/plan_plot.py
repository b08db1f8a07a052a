"""Plot of a planned walk (``zmpwalk plan --plot``): ground plane and x(t), y(t), z(t)."""

from __future__ import annotations

import os
from pathlib import Path

from zmpwalk.viz.mpl import pyplot, save_png


def save_plan_plot(path: str | os.PathLike, plan) -> Path:
    """:func:`plan_figure` written as PNG to ``path`` (atomic, parents created)."""
    return save_png(plan_figure(plan), path, 100)


def plan_figure(plan):
    """Ground plane (footprints, ZMP, CoM) and x(t), y(t), z(t) with the ZMP."""
    from matplotlib.patches import Rectangle

    plt = pyplot()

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
    return fig
