"""Figure of a league walk from the agent's perceptions: torso path, travel, height and tilt."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from zmpwalk.league.balance import tilt


def save_league_plot(path: str | Path, lw, title: str = "") -> Path:
    """Write a PNG of the perceived torso trajectory of ``lw`` (a :class:`LeagueWalk`) beside the
    plan (CoM and feet midpoint, placed at the torso's start and heading)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from zmpwalk.atomic import atomic_path

    rec, walk = lw.record, lw.walk
    s = walk.plan.samples()
    w, x, y, z = rec.quat[0]
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    R = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
    rel = (rec.pos[:, :2] - rec.pos[0, :2]) @ R  # torso in the walk's own frame
    com = s.com_pos[:, :2] - s.com_pos[0, :2]
    feet = 0.5 * (s.left_pos + s.right_pos)[:, :2]
    feet -= feet[0]
    pitch_roll = np.degrees(np.array([tilt(q) for q in rec.quat]))
    fig, ax = plt.subplots(2, 2, figsize=(10, 6.4))
    a = ax[0, 0]
    a.plot(com[:, 0], com[:, 1], "C1--", lw=1, label="planned CoM")
    a.plot(rel[:, 0], rel[:, 1], "C0", lw=1.2, label="torso (perceived)")
    a.set(xlabel="forward [m]", ylabel="left [m]", title="ground track")
    a.legend(fontsize=8)
    a = ax[0, 1]
    a.plot(s.t, feet[:, 0], "C2--", lw=1, label="planned feet midpoint")
    a.plot(rec.t, rel[:, 0], "C0", lw=1.2, label="torso forward")
    a.set(xlabel="t [s]", ylabel="[m]", title="forward travel")
    a.legend(fontsize=8)
    a = ax[1, 0]
    a.plot(rec.t, rec.pos[:, 2], "C0", lw=1.2, label="torso height (perceived)")
    a.set(xlabel="t [s]", ylabel="[m]", title="torso height")
    a.legend(fontsize=8)
    a = ax[1, 1]
    a.plot(rec.t, pitch_roll[:, 0], "C3", lw=1, label="pitch (forward +)")
    a.plot(rec.t, pitch_roll[:, 1], "C4", lw=1, label="roll (right +)")
    a.set(xlabel="t [s]", ylabel="[deg]", title="torso tilt")
    a.legend(fontsize=8)
    t = lw.terms
    fig.suptitle(title or (f"league server walk: fallen={t['fallen']}, distance "
                           f"{t['distance_m']:.2f} / {t['commanded_distance_m']:.2f} m, "
                           f"sum_tau2 {t['sum_tau2']:.4g}"), fontsize=10)
    fig.tight_layout()
    with atomic_path(path, ".png") as tmp:
        fig.savefig(tmp, dpi=60, format="png")
    plt.close(fig)
    return Path(path)
