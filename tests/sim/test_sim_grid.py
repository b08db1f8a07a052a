"""The 12-speed grid at fixed height on both robots (24 walks of 10 s, ~10 s on 2 cores).

Measured (see the issue note for the table): every walk whose plan is in reach and whose joint
targets stay under the motors' speed limits walks the full 10 s and covers the commanded
distance; 15 of 24 walk. The 0.18 m steps are out of the legs' reach (nao-v5 all three periods,
nao-rcss3d at 0.6 and 0.8 s), and the fast ones (0.10-0.18 m at 0.4 s, 0.14 m at 0.6 s) need
more than the knee speed limit, so the rate-limited servo lags and the robot falls.
"""

import pytest

from zmpwalk.sim.episode import run_episodes
from zmpwalk.walking import WalkSpec

GRID = [(L, T) for L in (0.06, 0.10, 0.14, 0.18) for T in (0.4, 0.6, 0.8)]


@pytest.fixture(scope="module")
def grid():
    specs = [WalkSpec(r, L, T) for r in ("nao-v5", "nao-rcss3d") for L, T in GRID]
    return run_episodes(specs, nthread=2)


def test_feasible_speed_limited_walks_do_not_fall(grid):
    walkable = [r for r in grid if r.status == "ok" and r.terms["speed_clipped_samples"] == 0]
    for r in walkable:
        t = r.terms
        assert not t["fallen"], r.spec
        assert abs(t["distance_m"] - t["commanded_distance_m"]) < 0.05 * t["commanded_distance_m"] + 0.01, r.spec
    # Not vacuous: (0.06, 0.6), (0.06, 0.8) and (0.10, 0.8) stay under the limits on both robots.
    names = {(r.spec.robot, r.spec.step_length, r.spec.step_period) for r in walkable}
    for robot in ("nao-v5", "nao-rcss3d"):
        for L, T in ((0.06, 0.6), (0.06, 0.8), (0.10, 0.8)):
            assert (robot, L, T) in names


def test_slightly_speed_limited_walks_still_walk(grid):
    # Rate-limited targets lag the plan; a few hundred clipped (sample, joint) pairs out of
    # 2001 x 23 are absorbed (measured: nao-v5 at 0.06/0.4 104, 0.10/0.6 6, 0.14/0.8 49, all walk).
    few = [r for r in grid if r.status == "ok" and 0 < r.terms["speed_clipped_samples"] < 200]
    assert len(few) >= 3
    for r in few:
        assert not r.terms["fallen"], r.spec


def test_unreachable_speeds_are_reported_not_hidden(grid):
    for r in grid:
        if r.spec.step_length == 0.18 and (r.spec.robot == "nao-v5" or r.spec.step_period > 0.5):
            assert r.status == "infeasible"
            assert r.message.startswith("no fixed height between")
