"""The 12-speed grid on both robots with the default motor-safe gait (24 walks of 10 s, open loop).

``WalkSpec(motor_safe=True)`` (the default) = ``zmpwalk walk --gait motor-safe``: cruise swing
profile and the speed-keeping fixed-height rule, with the multi-body ZMP correction (the default),
and each speed's swing preset (:mod:`zmpwalk.walking.swing_choice`: the standard swing, or at
0.14 m / 0.4 s and the 0.18 m steps a faster one). Measured (euler 0.625 ms, the project's
physics): every cell is planned; every walk whose joint targets stay within the motors' speed
limits walks the full 10 s without clipping, 22 of 24 (all but 0.18 m at 0.4 s: nao-v5 1.07 x,
nao-rcss3d 1.02 x the limit), and covers >= 95 % of the commanded distance (0.981-1.000) except
nao-rcss3d 0.06 m / 0.4 s, which covers 0.923 (:data:`SHORT`). Before the presets 16 of 24 were
within the limits and the 0.18 m steps of nao-v5 and nao-rcss3d 0.18 m / 0.8 s could not be planned.
"""

import pytest

from zmpwalk.sim.episode import run_episodes
from zmpwalk.walking import WalkSpec

GRID = [(L, T) for L in (0.06, 0.10, 0.14, 0.18) for T in (0.4, 0.6, 0.8)]
#: Cells within the speed limits that walk the full 10 s but cover less than 95 %, and the share
#: they must cover: nao-rcss3d 0.06 m / 0.4 s measured 0.923 (0.997 of 1.08 m). Issue 12 measured
#: its stance foot rocking on the sole edge, a mode of the converged physics (the previous default,
#: implicitfast at 1.25 ms, damped it and the walk covered 0.988). Bound 0.90: the measured 0.923
#: less ~2 %, the spread of the other cells' open-loop slip (0.983-1.000 of the distance).
SHORT = {("nao-rcss3d", 0.06, 0.4): 0.90}


@pytest.fixture(scope="module")
def grid():
    specs = [WalkSpec(r, L, T, motor_safe=True) for r in ("nao-v5", "nao-rcss3d") for L, T in GRID]
    return run_episodes(specs, nthread=2)


def test_walks_within_the_speed_limits_walk(grid):
    within = [r for r in grid if r.status == "ok" and r.terms["peak_target_speed_ratio"] <= 1.0]
    for r in within:
        t = r.terms
        assert t["speed_clipped_samples"] == 0, r.spec  # the servo clips nothing
        assert not t["fallen"], r.spec
        share = SHORT.get((r.spec.robot, r.spec.step_length, r.spec.step_period), 0.95)
        assert t["distance_m"] >= share * t["commanded_distance_m"], r.spec
    # Not vacuous: 22 of the 24 cells (all but 0.18 m at 0.4 s)
    names = {(r.spec.robot, r.spec.step_length, r.spec.step_period) for r in within}
    expected = {(robot, L, T) for robot in ("nao-v5", "nao-rcss3d") for L, T in GRID
                if (L, T) != (0.18, 0.4)}
    assert names == expected and set(SHORT) <= names


def test_too_fast_cells_are_measured_above_the_limit(grid):
    fast = [r for r in grid if r.status == "ok" and r.terms["peak_target_speed_ratio"] > 1.0]
    assert {(r.spec.step_length, r.spec.step_period) for r in fast} == {(0.18, 0.4)}
    for r in fast:
        assert r.terms["speed_clipped_samples"] > 0, r.spec


def test_every_cell_is_planned(grid):
    # the 0.18 m steps were out of reach with the standard swing (nao-v5 all three periods,
    # nao-rcss3d at 0.8 s); the presets' 5 % double support and ZMP travel bring them in
    assert [r.spec for r in grid if r.status != "ok"] == []
