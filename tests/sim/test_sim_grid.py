"""The 12-speed grid at the fixed-height rule on both robots (24 walks of 10 s, ~10 s on 2 cores),
with the quintic gait (``WalkSpec(motor_safe=False)`` = ``zmpwalk walk --gait quintic``: quintic
swing, knee-only height rule; the default motor-safe gait's grid is test_sim_grid_motor_safe.py).

Measured with the multi-body ZMP correction (the default; see the issue-10 note for the table),
re-measured on euler 0.625 ms (the project's physics): every walk whose plan is in reach and
whose joint targets stay under the motors' speed limits walks the full 10 s and covers the
commanded distance, except nao-rcss3d 0.06 m / 0.4 s, which covers 0.928 of it (:data:`SHORT`).
The 0.18 m steps are out of the legs' reach (nao-v5 all three periods, nao-rcss3d at 0.6 and 0.8 s); corrected, nao-v5 0.14 m / 0.8 s
at the rule's height passes the hip-pitch limit by 3.5e-5 rad (unreachable; the baseline height
search steps below it). The fastest (0.14-0.18 m at 0.4 s) need far more than the knee speed
limit, so the rate-limited servo lags and the robot falls.
"""

import pytest

from zmpwalk.sim.episode import run_episodes
from zmpwalk.walking import WalkSpec

GRID = [(L, T) for L in (0.06, 0.10, 0.14, 0.18) for T in (0.4, 0.6, 0.8)]
#: Cells under the speed limits that walk the full 10 s but fall short of the distance, and the
#: share they must cover: nao-rcss3d 0.06 m / 0.4 s measured 0.928 (1.002 of 1.08 m); issue 12
#: measured its stance foot rocking on the sole edge, a mode of the converged physics (on the
#: previous implicitfast 1.25 ms it covered 0.981). Bound 0.90: the measured 0.928 less ~2 %, the spread
#: of the other cells' open-loop slip (0.991-0.999 of the distance).
SHORT = {("nao-rcss3d", 0.06, 0.4): 0.90}


@pytest.fixture(scope="module")
def grid():
    specs = [WalkSpec(r, L, T, motor_safe=False) for r in ("nao-v5", "nao-rcss3d") for L, T in GRID]
    return run_episodes(specs, nthread=2)


def test_feasible_speed_limited_walks_do_not_fall(grid):
    walkable = [r for r in grid if r.status == "ok" and r.terms["speed_clipped_samples"] == 0]
    for r in walkable:
        t = r.terms
        assert not t["fallen"], r.spec
        share = SHORT.get((r.spec.robot, r.spec.step_length, r.spec.step_period))
        if share is not None:
            assert t["distance_m"] >= share * t["commanded_distance_m"], r.spec
            continue
        assert abs(t["distance_m"] - t["commanded_distance_m"]) < 0.05 * t["commanded_distance_m"] + 0.01, r.spec
    # Not vacuous: (0.06, 0.6), (0.06, 0.8) and (0.10, 0.8) stay under the limits on both robots.
    names = {(r.spec.robot, r.spec.step_length, r.spec.step_period) for r in walkable}
    for robot in ("nao-v5", "nao-rcss3d"):
        for L, T in ((0.06, 0.6), (0.06, 0.8), (0.10, 0.8)):
            assert (robot, L, T) in names
    assert set(SHORT) <= names


def test_slightly_speed_limited_walks_still_walk(grid):
    # Rate-limited targets lag the plan; a few hundred clipped (sample, joint) pairs out of
    # 2001 x 23 are absorbed (measured, corrected: nao-v5 0.06/0.4 2, 0.10/0.4 468, 0.14/0.6 477,
    # nao-rcss3d 0.10/0.4 354, 0.14/0.6 242, all walk; uncorrected the last two fell).
    few = [r for r in grid if r.status == "ok" and 0 < r.terms["speed_clipped_samples"] < 500]
    assert len(few) >= 4
    for r in few:
        assert not r.terms["fallen"], r.spec


def test_unreachable_speeds_are_reported_not_hidden(grid):
    for r in grid:
        if r.spec.step_length == 0.18 and (r.spec.robot == "nao-v5" or r.spec.step_period > 0.5):
            assert r.status == "infeasible"
            assert r.message.startswith("no fixed height between")
