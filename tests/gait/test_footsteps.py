"""Footstep plan, timeline and parameter validation."""

import dataclasses

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait import GaitParams, StepCommand, StepSequence, Support, build_timeline


def test_footholds_advance_by_exactly_the_step_length():
    gp = GaitParams(step_length=0.14, step_period=0.4)
    tl = build_timeline(gp.steps_for(10.0), 10.0)
    fs = tl.footsteps
    assert [(f.side, f.x, f.y) for f in fs[:2]] == [("right", 0.0, -0.05), ("left", 0.0, 0.05)]
    walking = np.array([f.x for f in fs[2:-1]])
    np.testing.assert_allclose(np.diff(np.r_[0.0, walking]), 0.14, atol=1e-12)
    # sides alternate, left first, each on its own line
    sides = [f.side for f in fs[2:]]
    assert sides[:3] == ["left", "right", "left"]
    assert all(a != b for a, b in zip(sides, sides[1:], strict=False))
    assert all(f.y == (0.05 if f.side == "left" else -0.05) for f in fs)
    # closing step: feet together at the last walking foothold
    assert fs[-1].x == fs[-2].x and fs[-1].side != fs[-2].side


def test_timing_of_steps():
    gp = GaitParams(step_length=0.1, step_period=0.6, double_support_ratio=0.25)
    tl = build_timeline(gp.steps_for(10.0), 10.0)
    fs = tl.footsteps[2:]
    lifts = np.array([f.t_lift for f in fs])
    np.testing.assert_allclose(lifts[0], gp.first_step_time)
    np.testing.assert_allclose(np.diff(lifts), 0.6, atol=1e-12)
    np.testing.assert_allclose([f.t_land - f.t_lift for f in fs], 0.75 * 0.6, atol=1e-12)
    assert tl.support.code[tl.support.locate(lifts[0] + 0.1)[0]] == Support.RIGHT
    assert tl.support.code[tl.support.locate(lifts[0] + 0.5)[0]] == Support.DOUBLE


def test_steps_fill_the_duration_and_walk_most_of_it():
    for T in (0.4, 0.6, 0.8):
        gp = GaitParams(step_length=0.1, step_period=T)
        seq = gp.steps_for(10.0)
        tl = build_timeline(seq, 10.0)
        walking = tl.boundaries[-1] - gp.first_step_time
        assert walking / 10.0 > 0.7, (T, walking)
        with pytest.raises(InvalidParameter):  # one more step would not fit
            build_timeline(StepSequence(gp, seq.steps + (gp.command,)), 10.0)


def test_per_step_commands_and_schedule():
    gp = GaitParams()
    seq = StepSequence.from_schedule(gp, [(0.0, 0.10, 0.8), (4.0, 0.14, 0.4)], 10.0)
    periods = [s.step_period for s in seq.steps]
    assert periods[0] == 0.8 and periods[-1] == 0.4
    tl = build_timeline(seq, 10.0)
    lifts = np.array([f.t_lift for f in tl.footsteps[2:-1]])
    switch = lifts[np.array(periods) == 0.4][0]
    assert 4.0 <= switch < 4.8
    xs = np.array([f.x for f in tl.footsteps[2:-1]])
    np.testing.assert_allclose(np.diff(np.r_[0.0, xs]), [s.step_length for s in seq.steps])


def test_too_short_duration_message():
    gp = GaitParams(step_length=0.1, step_period=0.4)
    with pytest.raises(InvalidParameter, match=r"^duration = 2 s leaves no room for a step; .* needs at least 2.82 s$"):
        build_timeline(gp.steps_for(2.0), 2.0)


@pytest.mark.parametrize(
    "field,value,message",
    [
        ("step_length", 0.31, "step_length = 0.31 m is out of range; expected 0 <= step_length <= 0.3"),
        ("step_period", 0.1, "step_period = 0.1 s is out of range; expected 0.2 <= step_period <= 2"),
        ("step_period", float("nan"), "step_period = nan s is not finite"),
        ("double_support_ratio", 0.9, "double_support_ratio = 0.9 is out of range; expected 0.05 <= double_support_ratio <= 0.5"),
        ("foot_spacing", 0.0, "foot_spacing = 0 m is out of range; expected 0 < foot_spacing <= 0.5"),
        ("zmp_offset_x", 0.09, "zmp_offset_x = 0.09 m is out of range; expected -0.08 < zmp_offset_x < 0.08"),
        ("window_ahead_steps", 2.5, "window_ahead_steps = 2.5 is not an integer"),
        ("first_swing", "both", "first_swing = 'both' is not a valid choice; expected one of 'left', 'right'"),
    ],
)
def test_invalid_params_messages(field, value, message):
    with pytest.raises(InvalidParameter) as exc:
        dataclasses.replace(GaitParams(), **{field: value})
    assert str(exc.value) == message


def test_step_command_validation_and_unknown_field():
    with pytest.raises(InvalidParameter, match="step_length = -0.1 m is out of range"):
        StepCommand(-0.1, 0.4)
    with pytest.raises(TypeError):
        dataclasses.replace(GaitParams(), stride=1.0)
