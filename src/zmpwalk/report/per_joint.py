"""Where the learned heights save: the paper's cost ``sum tau^2`` split per joint (pure NumPy).

``sum_tau2`` (:mod:`zmpwalk.sim.measure`) sums the squared actuator torques over the walk's
physics steps, weighted ``sim_dt / ctrl_dt``; the split keeps that weighting per actuator, so the
joints add up to the walk's ``sum_tau2`` exactly. :func:`per_joint_comparison` sets a learned walk
beside its fixed-height walk (the baseline at the learned offset C, or the best fixed height) and
groups the left and right joints of a leg (``"KneePitch"`` = LKneePitch + RKneePitch);
:func:`comparison_table` writes it as Markdown rows for the reproduction report.
"""

from __future__ import annotations

import numpy as np

from zmpwalk.errors import InvalidParameter


def per_joint_tau2(tau_phys: np.ndarray, names, sim_dt: float, ctrl_dt: float,
                   start: int = 0) -> dict[str, float]:
    """``sum tau^2`` [N^2 m^2] of every actuator from torques ``tau_phys (T, U)`` at every physics
    step, from physics step ``start`` (the walk's first; the prelude excluded)."""
    tau = np.asarray(tau_phys, float)[start:]
    names = list(names)
    if tau.ndim != 2 or tau.shape[1] != len(names):
        raise InvalidParameter(f"tau_phys has shape {np.shape(tau_phys)}; expected (T, {len(names)})")
    per = (tau * tau).sum(axis=0) * (sim_dt / ctrl_dt)
    return {n: float(v) for n, v in zip(names, per, strict=True)}


def _group(name: str) -> str:
    """Joint name without its side: ``LKneePitch`` -> ``KneePitch`` (head/arms too)."""
    return name[1:] if name[:1] in ("L", "R") and name[1:2].isupper() else name


def per_joint_comparison(learned: dict[str, float], fixed: dict[str, float]) -> list[dict]:
    """Rows ``{"joint", "learned", "fixed", "saved", "share_of_saving", "reduction"}`` per joint
    group, largest saving first: ``saved = fixed - learned`` [N^2 m^2], ``reduction = saved /
    fixed``, ``share_of_saving`` = its part of the total saving (None when the total is 0)."""
    if set(learned) != set(fixed):
        raise InvalidParameter("learned and fixed walks name different joints")
    groups: dict[str, list[float]] = {}
    for n in learned:
        g = groups.setdefault(_group(n), [0.0, 0.0])
        g[0] += learned[n]
        g[1] += fixed[n]
    total = sum(f - c for c, f in groups.values())
    rows = [{"joint": g, "learned": c, "fixed": f, "saved": f - c,
             "share_of_saving": (f - c) / total if total else None,
             "reduction": (f - c) / f if f > 0 else None} for g, (c, f) in groups.items()]
    return sorted(rows, key=lambda r: -r["saved"])


def comparison_table(rows: list[dict], top: int | None = None) -> list[str]:
    """Markdown lines of :func:`per_joint_comparison` rows (``top`` largest savings)."""
    out = ["| joint (L + R) | sum tau^2 learned | fixed | saved | share of the saving | reduction |",
           "|---|---|---|---|---|---|"]
    for r in rows[:top]:
        share = "n/a" if r["share_of_saving"] is None else f"{100 * r['share_of_saving']:.1f} %"
        red = "n/a" if r["reduction"] is None else f"{100 * r['reduction']:+.1f} %"
        out.append(f"| {r['joint']} | {r['learned']:.4g} | {r['fixed']:.4g} | {r['saved']:.4g} | "
                   f"{share} | {red} |")
    return out
