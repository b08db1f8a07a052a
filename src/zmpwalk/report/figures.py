"""Figures of a reproduction, from the ``results.json`` records (matplotlib, Agg, PNG, atomic).

* :func:`plot_convergence`: cost per iteration (every candidate, iteration best and median, best
  so far) against the fixed-height walks, like the paper's Figs. 4, 6 and 8;
* :func:`plot_height`: learned z(t) against the fixed height at its offset C over two strides,
  like Figs. 5, 7 and 9;
* :func:`plot_fixed_heights`: the cost of every fixed-height walk against C (the landscape the
  baselines sample), with the learned walk;
* :func:`plot_heatmap`: the reduction over the 4 x 3 grid, against the offset and the best fixed
  height.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from zmpwalk.gait import FourierHeight
from zmpwalk.learn.grid import STEP_LENGTHS, STEP_PERIODS
from zmpwalk.learn.objective import SHORT_FLOOR
from zmpwalk.viz.mpl import pyplot, save_png


def _plt():
    return pyplot()


def _save(fig, path) -> Path:
    return save_png(fig, path, 110)


def stem(s: dict) -> str:
    return f"L{s['step_length_m']:.2f}_T{s['step_period_s']:.1f}"


def _title(s: dict) -> str:
    return f"{s['robot']}: step {s['step_length_m']:.2f} m, period {s['step_period_s']:.1f} s"


def plot_convergence(s: dict, path, ax=None) -> Path | None:
    """Objective per iteration; penalised candidates (>= the short-walk floor) drawn as x on top."""
    log = s.get("convergence") or []
    if not log:
        return None
    plt = _plt()
    fig = None
    if ax is None:
        fig, ax = plt.subplots(figsize=(7, 4.2), constrained_layout=True)
    scale = s.get("scale") or 1.0
    it = np.array([e["iteration"] for e in log])
    costs = np.array([e["costs"] for e in log])
    real = costs < SHORT_FLOOR * scale
    top = np.nanmax(np.where(real, costs, np.nan)) if real.any() else scale * 2
    xs = np.repeat(it, costs.shape[1]).reshape(costs.shape)
    ax.scatter(xs[real], costs[real], s=8, c="0.6", label="candidates")
    if (~real).any():
        ax.scatter(xs[~real], np.full((~real).sum(), top * 1.02), s=14, marker="x", c="tab:red",
                   label="penalised (fall, short, IK, ...)")
    ax.plot(it, [e["best"] if e["best"] < SHORT_FLOOR * scale else np.nan for e in log], "b.-",
            lw=1, label="iteration best")
    ax.plot(it, [e["median"] if e["median"] < SHORT_FLOOR * scale else np.nan for e in log],
            color="tab:cyan", lw=1, label="iteration median")
    ax.plot(it, [e["best_so_far"] for e in log], "k-", lw=2, label="best so far")
    started = s.get("scale_source") == "fixed-height start"
    ax.axhline(scale, color="tab:orange", ls="--", lw=1,
               label="fixed-height rule (the start)" if started
               else "cost scale S (the start fell: cheapest fixed walk of round 1)")
    if s.get("sum_tau2_fixed_offset") and s.get("cost") == "tau2":
        ax.axhline(s["sum_tau2_fixed_offset"], color="tab:green", ls=":", lw=1.5,
                   label="fixed height at learned C")
    ax.set_xlabel("iteration")
    ax.set_ylabel("sum of squared torques [N^2 m^2]" if s.get("cost") == "tau2" else "Joule energy [J]")
    ax.set_title(f"CMA-ES convergence, {_title(s)}", fontsize=9)
    ax.grid(alpha=0.3)
    if fig is not None:
        ax.legend(fontsize=7, loc="upper right")
        return _save(fig, path)
    return None


def plot_height(s: dict, path, strides: float = 2.0) -> Path | None:
    """Learned z(t) and the fixed heights (offset C, rule, best fixed) over ``strides`` strides."""
    if "params" not in s:
        return None
    plt = _plt()
    p = s["params"]
    T = s["step_period_s"]
    h = FourierHeight(p["C"], p["b1"], p["b2"], p["a1"], p["a2"], period=T)
    t = np.linspace(0.0, 2 * strides * T, 400)
    fig, ax = plt.subplots(figsize=(7, 3.8), constrained_layout=True)
    ax.plot(t, 1e3 * h.pos(t), "b-", lw=2, label="learned z(t)")
    ax.axhline(1e3 * p["C"], color="tab:green", ls="--", label=f"fixed at offset C = {1e3 * p['C']:.1f} mm")
    ax.axhline(1e3 * s["rule_height_m"], color="tab:orange", ls=":", label="fixed-height rule (start)")
    if s.get("best_fixed_height_m") is not None:
        ax.axhline(1e3 * s["best_fixed_height_m"], color="tab:purple", ls="-.", lw=1,
                   label="best fixed height")
    for k in range(int(2 * strides) + 1):
        ax.axvline(k * T, color="0.85", lw=0.8, zorder=0)
    ax.set_xlabel("time from the first step [s] (grey: step boundaries)")
    ax.set_ylabel("CoM height [mm]")
    ax.set_title(f"vertical CoM, {_title(s)}", fontsize=9)
    ax.legend(fontsize=7, loc="best")
    ax.grid(alpha=0.3)
    return _save(fig, path)


def plot_heatmap(doc: dict, path) -> Path | None:
    """Two panels: reduction of sum_tau2 vs the offset and vs the best fixed height [%]."""
    sc = [s for s in doc["scenarios"] if s.get("status") == "ok"]
    if not sc:
        return None
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    for ax, key, title in zip(axes, ("reduction_vs_offset", "reduction_vs_best_fixed"),
                              ("vs fixed height at learned C (paper: 25 % mean)",
                               "vs best fixed height"), strict=True):
        grid = np.full((len(STEP_LENGTHS), len(STEP_PERIODS)), np.nan)
        for s in sc:
            i = int(np.argmin(np.abs(np.array(STEP_LENGTHS) - s["step_length_m"])))
            j = int(np.argmin(np.abs(np.array(STEP_PERIODS) - s["step_period_s"])))
            if s.get(key) is not None:
                grid[i, j] = 100 * s[key]
        lim = max(5.0, np.nanmax(np.abs(grid))) if np.isfinite(grid).any() else 5.0
        im = ax.imshow(grid, cmap="RdYlGn", vmin=-lim, vmax=lim, origin="lower", aspect="auto")
        for i in range(grid.shape[0]):
            for j in range(grid.shape[1]):
                txt = "n/a" if not np.isfinite(grid[i, j]) else f"{grid[i, j]:.1f} %"
                ax.text(j, i, txt, ha="center", va="center", fontsize=9)
        ax.set_xticks(range(len(STEP_PERIODS)), [f"{T:.1f}" for T in STEP_PERIODS])
        ax.set_yticks(range(len(STEP_LENGTHS)), [f"{L:.2f}" for L in STEP_LENGTHS])
        ax.set_xlabel("step period [s]")
        ax.set_ylabel("step length [m]")
        ax.set_title(f"{doc['robot']}: reduction {title}", fontsize=9)
        fig.colorbar(im, ax=ax, label="reduction of sum tau^2 [%]")
    return _save(fig, path)


def plot_convergence_grid(doc: dict, path) -> Path | None:
    """All scenarios' convergence in one figure (rows: step length, columns: period)."""
    sc = [s for s in doc["scenarios"] if s.get("convergence")]
    if not sc:
        return None
    plt = _plt()
    lengths = sorted({s["step_length_m"] for s in sc})
    periods = sorted({s["step_period_s"] for s in sc})
    fig, axes = plt.subplots(len(lengths), len(periods), squeeze=False,
                             figsize=(4 * len(periods), 2.8 * len(lengths)), constrained_layout=True)
    for ax in axes.flat:
        ax.set_visible(False)
    for s in sc:
        ax = axes[lengths.index(s["step_length_m"]), periods.index(s["step_period_s"])]
        ax.set_visible(True)
        plot_convergence(s, None, ax=ax)
        ax.set_title(f"L {s['step_length_m']:.2f} m, T {s['step_period_s']:.1f} s", fontsize=8)
        ax.set_ylabel("")
        ax.set_xlabel("")
    return _save(fig, path)


def plot_fixed_heights(s: dict, path) -> Path | None:
    """sum_tau2 of every fixed-height walk against C, with the learned walk at its offset C."""
    fx = [f for f in s.get("fixed_height_search") or [] if f.get("sum_tau2") is not None]
    if "params" not in s or not fx:
        return None
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 3.8), constrained_layout=True)
    walked = sorted((f["C"], f["sum_tau2"]) for f in fx if f.get("outcome") == "ok")
    if walked:
        ax.plot([1e3 * c for c, _ in walked], [j for _, j in walked], "o-", color="tab:purple",
                label="fixed height, walked")
    bad = [(f["C"], f["sum_tau2"], f.get("outcome")) for f in fx if f.get("outcome") != "ok"]
    if bad:
        ax.scatter([1e3 * c for c, _, _ in bad], [j for _, j, _ in bad], marker="x", c="tab:red",
                   label="fixed height, fell or short (partial cost)")
    ax.scatter([1e3 * s["params"]["C"]], [s["sum_tau2_learned"]], marker="*", s=150, c="b",
               zorder=5, label="learned (at its offset C)")
    ax.axvline(1e3 * s["rule_height_m"], color="tab:orange", ls=":", label="fixed-height rule")
    ax.set_xlabel("CoM height C [mm]")
    ax.set_ylabel("sum of squared torques [N^2 m^2]")
    ax.set_title(f"fixed-height cost landscape, {_title(s)}", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    return _save(fig, path)


def write_scenario_figures(s: dict, folder) -> dict[str, Path]:
    """Convergence and height figures of one scenario in ``folder``; returns ``{kind: path}``."""
    folder = Path(folder)
    out = {}
    for kind, fn in (("convergence", plot_convergence), ("height", plot_height),
                     ("fixed_heights", plot_fixed_heights)):
        p = fn(s, folder / f"{kind}_{stem(s)}.png")
        if p is not None:
            out[kind] = p
    return out
