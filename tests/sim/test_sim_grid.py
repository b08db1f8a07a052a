"""The 12-speed grid at fixed height on both robots (24 walks of 10 s, ~7 s on 2 cores).

Measured (see the issue note for the table): every walk whose plan is in reach and whose joint
targets stay under the motors' speed limits walks the full 10 s and covers the commanded
distance; the 0.18 m steps (both robots) and 0.14 m / 0.8 s (nao-v5) are out of the legs' reach,
and the 0.4 s-period walks need 1.3-1.8x the knee speed limit.
"""

import pytest

from zmpwalk.sim.episode import EpisodeSpec, run_episodes

GRID = [(L, T) for L in (0.06, 0.10, 0.14, 0.18) for T in (0.4, 0.6, 0.8)]


@pytest.fixture(scope="module")
def grid():
    specs = [EpisodeSpec(r, L, T) for r in ("nao-v5", "nao-rcss3d") for L, T in GRID]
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
    # At 0.10 m / 0.6 s the knee targets exceed the limit for ~1 % of the samples (rate-limited);
    # the servo lag that causes is small enough to keep walking on both robots.
    for r in grid:
        if (r.spec.step_length, r.spec.step_period) == (0.10, 0.6):
            assert r.status == "ok" and 0 < r.terms["speed_clipped_samples"] < 0.02 * 2100 * 23
            assert not r.terms["fallen"]


def test_unreachable_speeds_are_reported_not_hidden(grid):
    for r in grid:
        if r.spec.step_length == 0.18:
            assert r.status == "infeasible"
            assert r.message.startswith("no fixed height between")
