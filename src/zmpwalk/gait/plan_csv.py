"""A planned walk as CSV: one row per control sample (``zmpwalk plan --out``)."""

from __future__ import annotations

import numpy as np

from zmpwalk.atomic import atomic_path

#: CSV columns, in order (s, m, m/s, m/s^2, world frame; support is a Support code).
COLUMNS = (
    "t", "zmp_x", "zmp_y", "com_x", "com_y", "com_z", "com_vx", "com_vy", "com_vz",
    "com_ax", "com_ay", "com_az", "left_x", "left_y", "left_z", "right_x", "right_y", "right_z",
    "support",
)


def write_csv(plan, path: str) -> None:
    """Write the plan's samples to ``path`` atomically (temp file in the same folder, then rename)."""
    s = plan.samples()
    data = np.column_stack([
        s.t, s.zmp, s.com_pos, s.com_vel, s.com_acc, s.left_pos, s.right_pos, s.support,
    ])
    with atomic_path(path, ".csv") as tmp:
        np.savetxt(tmp, data, delimiter=",", header=",".join(COLUMNS), comments="", fmt="%.9g")
