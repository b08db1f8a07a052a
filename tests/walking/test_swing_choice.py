"""Swing presets per speed (issue 11): the standard swing where its joint targets stay within the
motors' speed limits, else the first faster preset that does (or the lowest peak).

The peaks are the planned multi-body walks' (no physics): nao-v5 0.10 m / 0.6 s 0.816 with the
standard swing; 0.14 m / 0.4 s 1.135 standard, 0.996 fast (docs/grid/README.md); 0.18 m / 0.4 s
1.070 low, 1.054 lift, 0.978 glide, 0.992 toe (chosen); nao-rcss3d 0.18 m / 0.4 s 1.016 low, 0.984 lift.
"""

from dataclasses import replace

import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait import StepSequence, build_timeline
from zmpwalk.robot import get_robot
from zmpwalk.walking import robot_gait
from zmpwalk.walking.gait_setup import own_step_gait
from zmpwalk.walking.swing_choice import (
    PRESET_FIELDS,
    PRESET_ORDER,
    PRESETS,
    TOE_OFF_FIELDS,
    preset_fields,
    preset_peak,
    swing_preset,
)

V5 = get_robot("nao-v5")


def _fields(g):
    return {f: getattr(g, f) for f in PRESET_FIELDS}


def test_within_the_limits_the_standard_swing_is_the_gait_of_before():
    assert swing_preset("nao-v5", 0.10, 0.6) == "standard"
    assert preset_peak("nao-v5", 0.10, 0.6, "standard") <= 1.0
    g = robot_gait(V5, 0.10, 0.6)
    assert _fields(g) == preset_fields("nao-v5", "standard")
    assert g == robot_gait(V5, 0.10, 0.6, **preset_fields("nao-v5", "standard"))


def test_over_the_limit_the_first_preset_within_it_is_taken():
    peaks = {p: preset_peak("nao-v5", 0.14, 0.4, p) for p in PRESET_ORDER[:2]}
    assert peaks["standard"] == pytest.approx(1.135, abs=5e-3)  # the knee, measured
    assert peaks["fast"] <= 1.0
    assert swing_preset("nao-v5", 0.14, 0.4) == "fast"
    assert _fields(robot_gait(V5, 0.14, 0.4)) == preset_fields("nao-v5", "fast")


@pytest.mark.parametrize("robot,chosen,peaks", [
    ("nao-v5", "toe", {"low": 1.070, "lift": 1.054, "glide": 0.978, "toe": 0.992}),
    ("nao-rcss3d", "lift", {"low": 1.016, "lift": 0.984}),
])
def test_the_0_18_m_0_4_s_steps_take_lift_within_the_limits_else_toe(robot, chosen, peaks):
    # none of the first four keeps these within the limits (low is the closest); lift (11 mm
    # apex) is taken where it fits (nao-rcss3d); on nao-v5 it does not, and the toe-off of toe
    # is the next within them, although glide (named, not chosen: the open-loop fragile walk of
    # the module docstring) is within them as well
    for preset, peak in peaks.items():
        assert preset_peak(robot, 0.18, 0.4, preset) == pytest.approx(peak, abs=5e-3), preset
    assert all(preset_peak(robot, 0.18, 0.4, p) > 1.0 for p in PRESET_ORDER[:4])
    assert PRESET_ORDER[-2:] == ("lift", "toe")
    assert "glide" not in PRESET_ORDER and "glide" in PRESETS
    assert swing_preset(robot, 0.18, 0.4) == chosen
    assert _fields(robot_gait(get_robot(robot), 0.18, 0.4)) == {
        f: v for f, v in preset_fields(robot, chosen).items() if f in PRESET_FIELDS}


def test_every_cell_of_the_grid_keeps_its_targets_within_the_speed_limits():
    # issue 11's must-show, planned (no physics): with toe in the order no cell falls back
    for robot in ("nao-v5", "nao-rcss3d"):
        for length in (0.06, 0.10, 0.14, 0.18):
            for period in (0.4, 0.6, 0.8):
                p = swing_preset(robot, length, period)
                assert preset_peak(robot, length, period, p) <= 1.0, (robot, length, period, p)


def test_explicit_fields_and_other_gaits_bypass_the_choice():
    std = preset_fields("nao-v5", "standard")
    assert _fields(robot_gait(V5, 0.14, 0.4, **std)) == std  # all fields given: no choice
    quintic = robot_gait(V5, 0.14, 0.4, motor_safe=False)
    assert quintic.double_support_ratio == std["double_support_ratio"] and quintic.swing_ramp == 0.0
    rolled = robot_gait(V5, 0.14, 0.4, foot_roll=True)
    assert rolled.zmp_travel_x == 0.0 and rolled.swing_ramp == std["swing_ramp"]


def test_unknown_preset_is_rejected_by_name():
    with pytest.raises(InvalidParameter, match=r"^swing preset = 'slow'; expected one of "
                                               r"standard, fast, short, low, lift, toe, glide$"):
        preset_fields("nao-v5", "slow")


def test_a_multi_speed_walk_carries_each_speed_s_swing():
    walk = robot_gait(V5, 0.10, 0.6)
    assert own_step_gait(V5, walk, 0.10, 0.8) is None  # the same preset: the walk's gait
    fast = own_step_gait(V5, walk, 0.14, 0.4)
    assert _fields(fast) == preset_fields("nao-v5", "fast")
    seq = StepSequence.from_schedule(walk, [(0.0, 0.10, 0.6), (4.0, 0.14, 0.4, fast)], 10.0)
    tl = build_timeline(seq, 10.0)
    sup = tl.support
    double = [(a, b) for a, b, c in zip(sup.t0, sup.t1, sup.code, strict=True)
              if c == 0 and 1.3 < a < 9.0 and b - a < 0.2]
    # each step's double support is its own ratio of its own period (0.1 x 0.6, 0.05 x 0.4)
    widths = sorted({round(b - a, 9) for a, b in double})
    assert widths == [pytest.approx(0.02), pytest.approx(0.06)]
    assert replace(walk, step_length=0.14, step_period=0.4) != fast


def test_the_toe_preset_adds_a_toe_off_and_keeps_the_knee_within_its_limit():
    # toe-off 0.05 rad over the last 80 % of the 20 ms double support, no heel-strike: the trailing
    # heel rises before lift-off, so the stance knee stretches less there (low: 1.070 x, that knee)
    toe = preset_fields("nao-v5", "toe")
    assert set(toe) == set(PRESET_FIELDS) | set(TOE_OFF_FIELDS)
    assert (toe["toe_off_angle"], toe["toe_off_fraction"]) == (0.05, 0.8)
    assert all(f not in preset_fields("nao-v5", p) for p in PRESET_ORDER[:-1] for f in TOE_OFF_FIELDS)
    g = robot_gait(V5, 0.18, 0.4, **toe)
    assert g.foot_roll and g.heel_strike_angle == 0.0 and g.toe_off_angle == 0.05
    assert preset_peak("nao-v5", 0.18, 0.4, "toe") == pytest.approx(0.992, abs=3e-3)
    # the same swing without the toe-off is over the limit: the toe-off is what keeps it
    flat = tuple(sorted({**toe, "toe_off_angle": 0.0}.items()))
    from zmpwalk.walking.chain import plan_and_targets
    from zmpwalk.walking.height_rule import fixed_height
    from zmpwalk.walking.speed import target_speed_report
    C = fixed_height(V5, 0.18, 0.4, 10.0, foot_roll=False, gait_params=flat)
    w = plan_and_targets(V5, 0.18, 0.4, (C, 0.0, 0.0, 0.0, 0.0), 10.0, multibody=True,
                         foot_roll=False, gait_params=flat)
    assert target_speed_report(V5, w.targets.t, w.targets.ctrl).peak_ratio > 1.02
