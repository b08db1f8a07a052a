"""Scheduled walks with gait options, per-command gaits, the late C rise and the closed loop."""

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.schedule import (
    ScheduleGait,
    parse_schedule,
    plan_schedule,
    run_schedule,
    segment_motion,
)
from zmpwalk.walking import fixed_height

SCHED = parse_schedule("0:0.06,0.6; 2:0.10,0.6; 4:0.14,0.6")
ROLL = {"foot_roll": 1, "toe_off_angle": 0.25, "toe_off_fraction": 0.6, "heel_strike_fraction": 0.2}


@pytest.mark.parametrize("segments,message", [
    ({2.0: {"zmp_offset_x": 0.01}}, r"^segment parameter zmp_offset_x at 2 s is shared by the whole walk; "
                                    r"expected one of foot_roll, double_support_ratio, toe_off_angle"),
    ({2.0: {"foot_roll": 2}}, r"^segment parameter foot_roll = 2 at 2 s; expected 0 or 1$"),
    ({2.0: {"swing_height": float("nan")}}, r"swing_height"),
    ({2.0: (("toe_off_angle", 0.1), ("toe_off_angle", 0.2))}, r"^gait parameter toe_off_angle is given twice$"),
])
def test_bad_segment_options_are_named(segments, message):
    with pytest.raises(InvalidParameter, match=message):
        ScheduleGait(segments=segments)


def test_segment_options_must_name_a_command():
    with pytest.raises(InvalidParameter, match=r"^segment options at 3 s name no command; expected a "
                       r"command time of the schedule \(0, 2, 4 s\)$"):
        plan_schedule("nao-v5", SCHED, 7.0, "fixed", gait=ScheduleGait(segments={3.0: ROLL}))


def test_default_options_plan_the_default_walk_bit_for_bit():
    a = plan_schedule("nao-v5", SCHED, 7.0, "fixed")
    b = plan_schedule("nao-v5", SCHED, 7.0, "fixed", gait=ScheduleGait(), rise="command")
    np.testing.assert_array_equal(a.heights, b.heights)
    np.testing.assert_array_equal(a.plan.samples().com_pos, b.plan.samples().com_pos)
    assert a.gait.is_default and a.rise == "command"


def test_a_segments_gait_sets_its_steps_and_its_fixed_height():
    """The command at 4 s rolls its feet; its fixed height is the constant-speed rule of its own gait;
    the others keep theirs (the fixed-height rule of the default gait). Planned only (no reach guard:
    this short walk's 21 mm drop of C into the rolling steps is not a walk the test needs)."""
    g = ScheduleGait(segments={4.0: ROLL})
    sp = plan_schedule("nao-v5", SCHED, 7.0, "fixed", gait=g, guard=False)
    assert sp.heights[2, 0] == fixed_height("nao-v5", 0.14, 0.6, **g.rule_options(4.0))
    assert g.rule_options(4.0)["foot_roll"] is True
    assert g.rule_options(4.0)["gait_params"] == (("heel_strike_fraction", 0.2), ("toe_off_angle", 0.25),
                                                  ("toe_off_fraction", 0.6))
    for k, c in enumerate(SCHED[:2]):
        assert sp.heights[k, 0] == fixed_height("nao-v5", c.step_length, c.step_period)
    s = sp.plan.samples()
    pitch = np.abs(s.left_pitch) + np.abs(s.right_pitch)
    # no roll before the 4 s command's first step (its predecessor's double support is flat)
    assert np.all(pitch[s.t < sp.boundaries[2]] == 0.0) and pitch.max() > 0.2


def test_a_late_rise_holds_the_lower_height_until_the_first_new_step():
    """0.14 m -> 0.06 m raises C; with rise="step" the planned CoM height stays the lower command's
    until its boundary (tol 0.1 mm: the CPG's settled ripple), with "command" it climbs from the command."""
    sched = parse_schedule("0:0.14,0.6; 2.1:0.06,0.6")
    a = plan_schedule("nao-v5", sched, 6.0, "fixed", guard=False)
    b = plan_schedule("nao-v5", sched, 6.0, "fixed", guard=False, rise="step")
    assert a.heights[1, 0] > a.heights[0, 0] + 0.02
    za, zb = a.plan.samples().com_pos[:, 2], b.plan.samples().com_pos[:, 2]
    t = a.plan.samples().t
    before = t < 2.1
    np.testing.assert_array_equal(za[before], zb[before])
    gap = (t > 2.1) & (t < a.boundaries[1])
    assert a.boundaries[1] - 2.1 > 0.1 and gap.any()
    assert np.max(np.abs(zb[gap] - a.heights[0, 0])) < 1e-4
    assert np.max(za[gap] - a.heights[0, 0]) > 2e-3
    with pytest.raises(InvalidParameter, match=r"rise"):
        plan_schedule("nao-v5", sched, 6.0, "fixed", rise="later")


def test_closed_loop_schedule_and_its_segments():
    """A short schedule with the feedback walks; the segments' peak target speed is the walk's and
    their travels add up to the walk's (tol 5 mm: the record's control samples against the last
    physics step)."""
    sp, res = run_schedule("nao-v5", parse_schedule("0:0.06,0.6; 2:0.10,0.6"), 6.0, "fixed",
                           feedback=True)
    t = res.terms
    assert res.status == "ok" and t["feedback"] is True and t["capture_step"] is True
    assert not t["fallen"] and t["capture_steps"] >= 0
    seg = segment_motion(sp, res.record)
    assert max(s["peak_target_speed_ratio"] for s in seg) == t["peak_target_speed_ratio"]
    assert sum(s["distance_m"] for s in seg) == pytest.approx(t["distance_m"], abs=5e-3)
    assert sum(s["commanded_distance_m"] for s in seg) == pytest.approx(t["commanded_distance_m"], abs=1e-9)
