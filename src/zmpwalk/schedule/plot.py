"""Plot of a scheduled walk: :func:`zmpwalk.viz.walk_plot.plot_walk`'s panels with the schedule's
commands (dotted) and the first step of each new speed (dashed) marked on every time axis, and a
title naming the schedule, its heights and the energy terms."""

from __future__ import annotations

import os
from pathlib import Path

from zmpwalk.schedule.parse import format_schedule
from zmpwalk.viz.mpl import save_png
from zmpwalk.viz.walk_plot import plot_walk


def _title(sp, result) -> str:
    t = result.terms
    fall = f"fell at {t['time_to_fall_s']:.2f} s" if t["fallen"] else "no fall"
    model = f" ({sp.model})" if sp.model else ""
    lowered = f", C lowered {sp.lowered_m * 1e3:.0f} mm by the reach guard" if sp.lowered_m else ""
    rows = "; ".join(f"{c.t:g} s: {c.step_length:g} m/{c.step_period:g} s, C {1e3 * h[0]:.1f} mm"
                     for c, h in zip(sp.commands, sp.heights, strict=True))
    return (f"{sp.robot}: schedule {format_schedule(sp.commands)} for {sp.duration:g} s through "
            f"the CPG, {sp.height_rule} heights{model}{lowered}\n{rows}\n"
            f"sum_tau2 = {t['sum_tau2']:.4g} N^2 m^2, Joule energy = {t['joule_energy_J']:.3g} J, "
            f"distance = {t['distance_m']:.3f} m of {t['commanded_distance_m']:.3f} m, {fall}, "
            f"ZMP-CoP rms = {1000 * t['zmp_rms_error_m']:.1f} mm")


def save_schedule_plot(path: str | os.PathLike, sp, result) -> Path:
    """Write the plot of scheduled walk ``sp`` simulated as ``result`` (record kept) to ``path``
    as PNG (atomic, parents created); returns the path."""
    fig = plot_walk(result)
    fig.suptitle(_title(sp, result), fontsize=9)
    for ax in fig.axes[1:]:
        for k, c in enumerate(sp.commands[1:], start=1):
            ax.axvline(c.t, color="grey", lw=0.8, ls=":")
            ax.axvline(sp.boundaries[k], color="grey", lw=0.8, ls="--")
    return save_png(fig, path, 90)
