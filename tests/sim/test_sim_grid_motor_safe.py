"""The 12-speed grid on both robots with the default motor-safe gait (24 walks of 10 s, open loop).

``WalkSpec(motor_safe=True)`` (the default) = ``zmpwalk walk --gait motor-safe``: cruise swing
profile and the speed-keeping fixed-height rule, with the multi-body ZMP correction (the default),
and each speed's swing preset (:mod:`zmpwalk.walking.swing_choice`: the standard swing, or at
0.14 m / 0.4 s and the 0.18 m steps a faster one). Measured (euler 0.625 ms, the project's
physics): every cell is planned and every walk's joint targets stay within the motors' speed
limits (24 of 24 since nao-v5 0.18 m / 0.4 s takes the ``toe`` preset, 0.992 x, where ``low``
asked 1.07 x; 23 since the ``lift`` preset of nao-rcss3d 0.18 m / 0.4 s, which asked 1.02 x
before: :mod:`zmpwalk.walking.swing_choice`); every walk but nao-rcss3d 0.18 m / 0.4 s
(:data:`FALLS_OPEN_LOOP`) walks the full 10 s open loop without clipping and covers >= 95 % of the
commanded distance (0.974-1.000) except nao-rcss3d 0.06 m / 0.4 s, which covers 0.923
(:data:`SHORT`). Before the presets 16 of 24 were within the limits and the 0.18 m steps of nao-v5
and nao-rcss3d 0.18 m / 0.8 s could not be planned.
"""

import pytest

from zmpwalk.sim.episode import prepare, run_episodes
from zmpwalk.sim.feedback import simulate_feedback
from zmpwalk.walking import WalkSpec

GRID = [(L, T) for L in (0.06, 0.10, 0.14, 0.18) for T in (0.4, 0.6, 0.8)]
#: Cells within the speed limits that walk the full 10 s but cover less than 95 %, and the share
#: they must cover: nao-rcss3d 0.06 m / 0.4 s measured 0.923 (0.997 of 1.08 m). Issue 12 measured
#: its stance foot rocking on the sole edge, a mode of the converged physics (the previous default,
#: implicitfast at 1.25 ms, damped it and the walk covered 0.988). Bound 0.90: the measured 0.923
#: less ~2 %, the spread of the other cells' open-loop slip (0.983-1.000 of the distance).
SHORT = {("nao-rcss3d", 0.06, 0.4): 0.90}
#: Cells that fall open loop within the speed limits and walk with the balance feedback (the
#: default walk): nao-rcss3d 0.18 m / 0.4 s with ``lift`` falls at 3.4 s open loop (its feet slip
#: and the swing toe stubs in the first steps; with ``low`` it fell at 3.2 s) and covers 0.981 with
#: the feedback (:func:`test_the_open_loop_faller_walks_with_the_feedback`).
FALLS_OPEN_LOOP = {("nao-rcss3d", 0.18, 0.4)}


@pytest.fixture(scope="module")
def grid():
    specs = [WalkSpec(r, L, T, motor_safe=True) for r in ("nao-v5", "nao-rcss3d") for L, T in GRID]
    return run_episodes(specs, nthread=2)


def _cell(r):
    return (r.spec.robot, r.spec.step_length, r.spec.step_period)


def test_walks_within_the_speed_limits_walk(grid):
    within = [r for r in grid if r.status == "ok" and r.terms["peak_target_speed_ratio"] <= 1.0]
    for r in within:
        t = r.terms
        assert t["speed_clipped_samples"] == 0, r.spec  # the servo clips nothing
        if _cell(r) in FALLS_OPEN_LOOP:
            assert t["fallen"], r.spec  # still measured falling: a walk here moves it to the rest
            continue
        assert not t["fallen"], r.spec
        share = SHORT.get(_cell(r), 0.95)
        assert t["distance_m"] >= share * t["commanded_distance_m"], r.spec
    # Not vacuous: all 24 cells are within the limits
    names = {_cell(r) for r in within}
    expected = {(robot, L, T) for robot in ("nao-v5", "nao-rcss3d") for L, T in GRID}
    assert names == expected and set(SHORT) <= names and FALLS_OPEN_LOOP <= names


def test_the_open_loop_faller_walks_with_the_feedback():
    # the default walk (feedback on) of the cell that falls open loop: measured 0.981 of the
    # distance at the rule's 240.3 mm, peak 0.984 x the limits
    for robot, L, T in FALLS_OPEN_LOOP:
        r = simulate_feedback([prepare(WalkSpec(robot, L, T, motor_safe=True))], feedback=True)[0]
        assert r.status == "ok" and not r.terms["fallen"], (robot, L, T)
        assert r.terms["distance_m"] >= 0.95 * r.terms["commanded_distance_m"], (robot, L, T)
        assert r.terms["peak_target_speed_ratio"] <= 1.0


def test_every_cell_is_planned(grid):
    # the 0.18 m steps were out of reach with the standard swing (nao-v5 all three periods,
    # nao-rcss3d at 0.8 s); the presets' 5 % double support and ZMP travel bring them in
    assert [r.spec for r in grid if r.status != "ok"] == []
