"""Figure of a speed change like the paper's Figs. 10 (CPG) and 11 (abrupt Fourier switch).

Top: the commanded vertical CoM ``z(t)`` of trial 0 of each method, with the command time and
the first step of the new speed marked. Bottom: its second difference (``peak_zdd``'s
definition, :mod:`zmpwalk.transition.metrics`) on a symmetric-log axis, since a switch of the
Fourier series reads hundreds of m/s^2 and the CPG below one.
"""

from __future__ import annotations

import os
from pathlib import Path

from zmpwalk.transition.experiment import TransitionResult
from zmpwalk.transition.metrics import second_difference
from zmpwalk.viz.mpl import pyplot, save_png

COLORS = {"abrupt": "tab:red", "latched": "tab:orange", "cpg": "tab:green"}


def transition_figure(result: TransitionResult, trial: int = 0):
    """The figure of ``result``'s trial ``trial``."""
    plt = pyplot()

    doc = result.doc
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(11, 7), sharex=True, constrained_layout=True)
    tp = None
    for m, plans in result.plans.items():
        tp = plans[trial]
        s = tp.plan.samples()
        z = s.com_pos[:, 2]
        o = doc["methods"][m]
        label = f"{m}: {o['falls']}/{doc['trials']} falls, peak |zdd| {o['peak_zdd']:.3g} m/s$^2$"
        ax.plot(s.t, z, color=COLORS.get(m), lw=1.2, label=label)
        bx.plot(s.t, second_difference(z, tp.plan.params.dt), color=COLORS.get(m), lw=0.9,
                label=m)
    for a in (ax, bx):
        a.axvline(tp.t_command, color="k", ls="--", lw=0.8)
        a.axvline(tp.t_boundary, color="k", ls=":", lw=0.8)
        a.grid(alpha=0.3)
    f, t = doc["from"], doc["to"]
    ax.set_title(f"{doc['robot']}: ({f['step_length_m']:g} m, {f['step_period_s']:g} s) -> "
                 f"({t['step_length_m']:g} m, {t['step_period_s']:g} s), command at "
                 f"{tp.t_command:.2f} s (dashed), first new step {tp.t_boundary:.2f} s (dotted), "
                 f"trial {trial}", fontsize=10)
    ax.set_ylabel("commanded CoM z [m]")
    ax.legend(loc="lower left", fontsize=8)
    bx.set_yscale("symlog", linthresh=1.0)
    bx.set_ylabel("second difference of z [m/s$^2$]")
    bx.set_xlabel("t [s]")
    bx.legend(loc="upper right", fontsize=8)
    return fig


def save_transition_plot(path: str | os.PathLike, result: TransitionResult, trial: int = 0) -> Path:
    """:func:`transition_figure` written as PNG to ``path`` (atomic, parents created)."""
    return save_png(transition_figure(result, trial), path, 100)
