"""Per-joint sum tau^2: adds up to the walk's cost, groups the legs, ranks the savings."""

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.report.per_joint import comparison_table, per_joint_comparison, per_joint_tau2
from zmpwalk.sim.measure import energy_terms

NAMES = ["LKneePitch", "RKneePitch", "LHipPitch", "RHipPitch", "HeadYaw"]


def test_split_adds_up_to_sum_tau2():
    rng = np.random.default_rng(0)
    tau = rng.normal(size=(500, 5))
    per = per_joint_tau2(tau, NAMES, 0.001, 0.005, start=100)
    total = energy_terms(tau[100:], np.zeros_like(tau[100:]), np.zeros(5), 0.001, 0.005, 1.0, 1.0)
    assert sum(per.values()) == pytest.approx(total.sum_tau2, rel=1e-12)
    assert per["HeadYaw"] == pytest.approx((tau[100:, 4] ** 2).sum() / 5, rel=1e-12)
    with pytest.raises(InvalidParameter, match="expected \\(T, 5\\)"):
        per_joint_tau2(tau[:, :3], NAMES, 0.001, 0.005)


def test_comparison_groups_sides_and_ranks_savings():
    learned = {"LKneePitch": 10.0, "RKneePitch": 12.0, "LHipPitch": 5.0, "RHipPitch": 5.0, "HeadYaw": 1.0}
    fixed = {"LKneePitch": 20.0, "RKneePitch": 22.0, "LHipPitch": 6.0, "RHipPitch": 6.0, "HeadYaw": 1.0}
    rows = per_joint_comparison(learned, fixed)
    assert [r["joint"] for r in rows] == ["KneePitch", "HipPitch", "HeadYaw"]
    knee = rows[0]
    assert knee["saved"] == 20.0 and knee["share_of_saving"] == pytest.approx(20 / 22)
    assert knee["reduction"] == pytest.approx(20 / 42)
    lines = comparison_table(rows)
    assert lines[2].startswith("| KneePitch | 22 | 42 | 20 | 90.9 % | +47.6 % |")
