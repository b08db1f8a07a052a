"""Plot of one simulated walk: planned ZMP against measured CoP, CoM and torso, height, leg torques.

Panels (time from the start of the planned walk, the prelude excluded; world frame):

1. ground plane: the planned footholds (real soles shaded, the planner's narrower support
   outline drawn), planned ZMP, measured centre of pressure, planned CoM and
   measured torso;
2. x(t) and 3. y(t): planned ZMP, measured CoP, planned CoM, planned and measured torso;
4. z(t): planned CoM height, planned and measured torso height;
5. and 6. x and y of the ZMPs minus the reference [mm]: the pendulum ZMP of the executed plan,
   the planned whole-body ZMP (legs, arms and angular momentum, :mod:`zmpwalk.robot.momentum`)
   before and after the multi-body correction, and the measured CoP;
7. and 8. actuator torques of the left and right leg [N m] (the NAO V5's shared HipYawPitch motor
   is drawn with the left leg).

The measured CoP is undefined (NaN, a gap in the line) while the feet carry less than the runner's
``COP_MIN_FORCE``. The figure only reads the episode's record, so this module never imports
MuJoCo; the PNG is written atomically (temporary file in the target folder, then ``os.replace``).
"""

from __future__ import annotations

import os
from pathlib import Path

from zmpwalk.errors import InvalidParameter
from zmpwalk.robot import get_robot
from zmpwalk.viz.mpl import pyplot, save_png
from zmpwalk.walking import height_terms

ZMP, COP, COM, TORSO, TORSO_PLAN = "black", "tab:orange", "tab:green", "tab:purple", "tab:purple"
FOOT = {"left": "tab:blue", "right": "tab:red"}


def leg_actuators(robot_name: str) -> dict[str, list[tuple[int, str]]]:
    """``side -> [(ctrl index, actuator name)]`` of the leg actuators of a robot."""
    c = get_robot(robot_name).constants
    out: dict[str, list[tuple[int, str]]] = {"left": [], "right": []}
    for i, name in enumerate(c.ACTUATOR_NAMES):
        joint = c.ACTUATOR_JOINTS[name]
        for side in out:
            if joint in c.LEG_JOINTS[side]:
                out[side].append((i, name))
    return out


def _footprints(ax, plan, robot_name: str) -> None:
    """Planned footholds: the real sole (shaded) and the planner's support outline (line)."""
    from matplotlib.patches import Rectangle

    p = plan.params
    c = get_robot(robot_name).constants
    for f in plan.footsteps:
        below = c.SOLE_INNER if f.side == "left" else c.SOLE_OUTER  # extent towards -y [m]
        ax.add_patch(Rectangle((f.x - c.SOLE_BACK, f.y - below), c.SOLE_FRONT + c.SOLE_BACK,
                               c.SOLE_INNER + c.SOLE_OUTER, fc=FOOT[f.side], alpha=0.08,
                               ec="none"))
        ax.add_patch(Rectangle((f.x + p.sole_center_x - p.sole_length / 2, f.y - p.sole_width / 2),
                               p.sole_length, p.sole_width, fill=False, ec=FOOT[f.side], lw=0.9))
    for side in ("left", "right"):
        ax.plot([], [], color=FOOT[side], lw=0.9, label=f"{side} support (planner)")
    ax.fill([], [], color="grey", alpha=0.2, label="real soles")


def _title(result) -> str:
    s, t = result.spec, result.terms
    h = ", ".join(f"{v:.4f}" for v in height_terms(s))
    fall = f"fell at {t['time_to_fall_s']:.2f} s" if t["fallen"] else "no fall"
    return (f"{s.robot}: step {s.step_length:g} m / {s.step_period:g} s, {s.duration:g} s, "
            f"height (C, b1, b2, a1, a2) = ({h}) m\n"
            f"sum_tau2 = {t['sum_tau2']:.4g} N^2 m^2, Joule energy = {t['joule_energy_J']:.3g} J, "
            f"distance = {t['distance_m']:.3f} m of {t['commanded_distance_m']:.3f} m, {fall}, "
            f"ZMP-CoP rms = {1000 * t['zmp_rms_error_m']:.1f} mm")


def _zmp_errors(result):
    """``[(axis, [(label, (N,) error [mm], line style)])]`` for x and y (see panel 5/6)."""
    from zmpwalk.walking.multibody import plan_zmp

    rec = result.record
    s = rec.plan.samples()
    n = len(rec.t)
    ref = s.zmp[:n]
    g = rec.plan.params.g
    pend = s.com_pos[:n, :2] - (s.com_pos[:n, 2] / (g + s.com_acc[:n, 2]))[:, None] * s.com_acc[:n, :2]
    corr = rec.correction
    if corr is not None:
        wb = [(f"whole-body ZMP, plan before correction (max {1e3 * corr.max_error[0]:.1f} mm)",
               corr.zmp_before[:n], {"color": "tab:gray", "ls": "--"}),
              (f"whole-body ZMP, plan after correction (max {1e3 * corr.max_error[-1]:.2f} mm)",
               corr.zmp_after[:n], {"color": "tab:blue"})]
    else:
        wb = [("whole-body ZMP of the plan (correction off)",
               plan_zmp(get_robot(result.spec.robot), rec.plan, rec.targets)[:n],
               {"color": "tab:gray", "ls": "--"})]
    rows = [("pendulum ZMP of the plan", pend, {"color": ZMP}), *wb,
            ("CoP (measured)", rec.cop, {"color": COP})]
    return [(axis, [(lab, 1e3 * (v[:, k] - ref[:, k]), st) for lab, v, st in rows])
            for k, axis in enumerate(("x", "y"))]


def _robust_limits(series) -> tuple[float, float]:
    """y limits holding every planned series and the 1-99 % range of the measured one [mm]."""
    import numpy as np

    planned = np.concatenate([np.abs(y[1:-1]) for y in series[:-1]])
    cop = series[-1][np.isfinite(series[-1])]
    hi = max(float(planned.max()), float(np.percentile(np.abs(cop), 99)) if len(cop) else 0.0, 1.0)
    return -1.1 * hi, 1.1 * hi


def plot_walk(result):
    """The figure of an episode run with ``record=True`` (an :class:`EpisodeResult`)."""
    plt = pyplot()

    rec = result.record
    if result.status != "ok" or rec is None:
        raise InvalidParameter(
            f"cannot plot an episode with status {result.status!r} and "
            f"{'no' if rec is None else 'a'} record; expected status 'ok' run with record=True")
    s = rec.plan.samples()
    n = len(rec.t)
    t, zmp, com = rec.t, s.zmp[:n], s.com_pos[:n]
    torso_plan = rec.targets.p_world_torso[:n]
    fig = plt.figure(figsize=(13, 22), constrained_layout=True)
    grid = fig.add_gridspec(8, 1, height_ratios=[1.4, 1, 1, 0.9, 0.9, 0.9, 1, 1])
    fig.suptitle(_title(result), fontsize=10)

    ax = fig.add_subplot(grid[0])
    _footprints(ax, rec.plan, result.spec.robot)
    ax.plot(zmp[:, 0], zmp[:, 1], color=ZMP, lw=1.0, label="ZMP (plan)")
    ax.plot(rec.cop[:, 0], rec.cop[:, 1], ".", color=COP, ms=2, label="CoP (measured)")
    ax.plot(com[:, 0], com[:, 1], color=COM, lw=1.5, label="CoM (plan)")
    ax.plot(rec.torso_pos[:, 0], rec.torso_pos[:, 1], color=TORSO, lw=1.0, label="torso (measured)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set(xlabel="x [m]", ylabel="y [m]", title="ground plane")
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8)
    ax.grid(alpha=0.3)

    axes = []
    for row, (col, label) in enumerate(((0, "x"), (1, "y")), start=1):
        a = fig.add_subplot(grid[row], sharex=axes[0] if axes else None)
        a.plot(t, zmp[:, col], color=ZMP, lw=0.9, label="ZMP (plan)")
        a.plot(t, rec.cop[:, col], color=COP, lw=0.9, label="CoP (measured)")
        a.plot(t, com[:, col], color=COM, lw=1.5, label="CoM (plan)")
        a.plot(t, torso_plan[:, col], "--", color=TORSO_PLAN, lw=0.9, label="torso (plan)")
        a.plot(t, rec.torso_pos[:, col], color=TORSO, lw=0.9, label="torso (measured)")
        a.set_ylabel(f"{label} [m]")
        axes.append(a)

    a = fig.add_subplot(grid[3], sharex=axes[0])
    a.plot(t, com[:, 2], color=COM, lw=1.5, label="CoM height (plan)")
    a.set_ylabel("CoM z [m]")
    b = a.twinx()  # the torso origin sits ~5 cm above the CoM: its own axis shows the motion
    b.plot(t, torso_plan[:, 2], "--", color=TORSO_PLAN, lw=0.9, label="torso height (plan)")
    b.plot(t, rec.torso_pos[:, 2], color=TORSO, lw=0.9, label="torso height (measured)")
    b.set_ylabel("torso z [m]")
    handles = a.get_legend_handles_labels()[0] + b.get_legend_handles_labels()[0]
    a.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.07, 1.0), fontsize=7)
    axes.append(a)

    for row, series in enumerate(_zmp_errors(result), start=4):
        a = fig.add_subplot(grid[row], sharex=axes[0])
        for label, y, style in series[1]:
            a.plot(t, y, lw=0.9, label=label, **style)
        a.set_ylabel(f"{series[0]} - reference [mm]")
        a.set_ylim(*_robust_limits([y for _, y, _ in series[1]]))
        axes.append(a)

    c = get_robot(result.spec.robot).constants
    for row, (side, acts) in enumerate(leg_actuators(result.spec.robot).items(), start=6):
        a = fig.add_subplot(grid[row], sharex=axes[0])
        cmap = plt.get_cmap("tab10")
        for k, (i, name) in enumerate(acts):
            limit = c.JOINTS[c.ACTUATOR_JOINTS[name]].torque_limit
            a.plot(t, rec.tau[:, i], color=cmap(k), lw=0.8, label=f"{name} (limit {limit:g})")
        a.set_ylabel(f"{side} leg torque [N m]")
        axes.append(a)
    for a in axes:
        a.grid(alpha=0.3)
        if a.get_legend() is None:
            a.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=7)
        if result.terms["fallen"]:
            a.axvline(result.terms["time_to_fall_s"], color="red", lw=0.8, ls=":")
    axes[-1].set_xlabel("t [s] from the start of the walk")
    return fig


def save_walk_plot(path: str | os.PathLike, result) -> Path:
    """Write :func:`plot_walk` of ``result`` as PNG to ``path`` (atomic, parents created)."""
    return save_png(plot_walk(result), path, 90)
