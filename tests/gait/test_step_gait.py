"""Per-step gait (StepCommand.gait): each step's double support, rolls and swing apex."""

import dataclasses

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait import (
    FourierHeight,
    GaitParams,
    StepCommand,
    StepSequence,
    build_timeline,
    plan_walk,
)
from zmpwalk.gait.params import STEP_GAIT_FIELDS

BASE = GaitParams(step_length=0.06, step_period=0.6, double_support_ratio=0.1, swing_height=0.015,
                  zmp_offset_x=0.015, sole_center_x=0.02)
ROLL = dataclasses.replace(BASE, double_support_ratio=0.2, toe_off_angle=0.25, heel_strike_angle=0.15,
                           toe_off_fraction=0.6, heel_strike_fraction=0.2, swing_height=0.01)
ROWS = [(0.0, 0.06, 0.6), (3.0, 0.12, 0.6), (6.0, 0.08, 0.8)]


def _plan(rows, duration=10.0):
    seq = StepSequence.from_schedule(BASE, rows, duration)
    return seq, plan_walk(seq, FourierHeight(0.26, 0.0, 0.0, 0.0, 0.0, 0.6), duration)


def test_no_step_gait_is_the_walk_gait_bit_for_bit():
    """A 4th row entry of None, or the walk's own GaitParams, plans the very same walk."""
    _, a = _plan(ROWS)
    _, b = _plan([(*r, None) for r in ROWS])
    _, c = _plan([(*r, BASE) for r in ROWS])
    sa, sb, sc = a.samples(), b.samples(), c.samples()
    assert a.timeline.swing_heights is None and b.timeline.swing_heights is None
    for name in ("com_pos", "zmp", "left_pos", "right_pos", "left_pitch", "support"):
        np.testing.assert_array_equal(getattr(sa, name), getattr(sb, name))
        np.testing.assert_array_equal(getattr(sa, name), getattr(sc, name))


def test_a_segment_gait_changes_only_its_steps():
    seq, plan = _plan([ROWS[0], (*ROWS[1], ROLL), ROWS[2]])
    tl = plan.timeline
    own = [st.gait is ROLL for st in seq.steps]
    assert any(own) and not all(own)
    # single support of each step = (1 - its own double support ratio) x its period
    starts = tl.boundaries[1:1 + len(seq.steps)]
    sup = tl.support
    for st, t0, mine in zip(seq.steps, starts, own, strict=True):
        j = int(np.searchsorted(sup.t0, t0 + 1e-9)) - 1
        ratio = (ROLL if mine else BASE).double_support_ratio
        assert sup.t1[j] - sup.t0[j] == pytest.approx((1 - ratio) * st.step_period, abs=1e-12)
    # feet pitch (toe-off / heel-strike) only while the rolling steps are on the ground or swinging:
    # from the double support before the first rolling step's lift-off (its predecessor is flat, so
    # no toe-off there) to the first flat step's lift-off (the toe-off of the last rolling step's
    # double support) plus that swing
    s = plan.samples()
    pitch = np.abs(s.left_pitch) + np.abs(s.right_pitch)
    first, last = own.index(True), len(own) - 1 - own[::-1].index(True)
    t_lo, t_hi = starts[first], starts[last + 1] + seq.steps[last + 1].step_period
    assert pitch.max() == pytest.approx(0.25, abs=1e-9)
    assert np.all(pitch[(s.t < t_lo) | (s.t > t_hi)] == 0.0)
    # swing apex per swing row: the rolling steps' 10 mm, the others 15 mm
    heights = np.concatenate([tl.swing_heights[side][tl.feet[side].code == 1] for side in ("left", "right")])
    assert set(np.round(heights, 6)) == {0.01, 0.015}
    assert np.all(np.concatenate([tl.swing_heights[side][tl.feet[side].code == 0]
                                  for side in ("left", "right")]) == 0.0)
    z = np.maximum(s.left_pos[:, 2], s.right_pos[:, 2])
    rolling = (s.t > starts[first] + 0.1) & (s.t < starts[last] + 0.5)
    # pitched feet lift their origin by the roll, so compare apexes in the flat segments only
    flat = s.t < starts[first] - 0.05
    assert z[flat].max() == pytest.approx(0.015, abs=1e-4) and z[rolling].max() < 0.04


def test_step_gait_must_be_gait_params():
    with pytest.raises(InvalidParameter, match=r"^step gait = 0\.2; expected a GaitParams or None$"):
        StepCommand(0.1, 0.6, 0.2)
    assert StepCommand(0.1, 0.6).params(BASE) is BASE and StepCommand(0.1, 0.6, ROLL).params(BASE) is ROLL
    assert set(STEP_GAIT_FIELDS) <= {f.name for f in dataclasses.fields(GaitParams)}


def test_from_schedule_stops_with_the_last_rows_double_support():
    """The stop condition uses each step's own single support: a 0.05 double support at 0.4 s leaves
    room for as many or more steps than the walk's 0.1 (never fewer)."""
    short = dataclasses.replace(BASE, double_support_ratio=0.05)
    n_base = len(StepSequence.from_schedule(BASE, [(0.0, 0.1, 0.4)], 6.0).steps)
    n_own = len(StepSequence.from_schedule(BASE, [(0.0, 0.1, 0.4, short)], 6.0).steps)
    assert n_own >= n_base
    tl = build_timeline(StepSequence.from_schedule(BASE, [(0.0, 0.1, 0.4, short)], 6.0), 6.0)
    assert tl.zmp.t1[np.isfinite(tl.zmp.t1)].max() <= 6.0 - BASE.stop_hold_duration + 1e-9


CRUISE = dataclasses.replace(BASE, swing_ramp=0.3)
TRAVEL = dataclasses.replace(BASE, zmp_travel_x=0.04)


def test_cruise_walk_gait_on_every_step_is_the_walk_gait_bit_for_bit():
    """Per-segment ramps equal to the walk's scalar ramp give the very same foot motion."""
    seq = StepSequence.from_schedule(CRUISE, ROWS, 10.0)
    a = plan_walk(seq, FourierHeight(0.26, 0.0, 0.0, 0.0, 0.0, 0.6), 10.0)
    seq_b = StepSequence.from_schedule(CRUISE, [(*r, CRUISE) for r in ROWS], 10.0)
    b = plan_walk(seq_b, FourierHeight(0.26, 0.0, 0.0, 0.0, 0.0, 0.6), 10.0)
    assert a.timeline.swing_ramps is None and b.timeline.swing_ramps is not None
    for name in ("left_pos", "right_pos", "zmp", "com_pos"):
        np.testing.assert_array_equal(getattr(a.samples(), name), getattr(b.samples(), name))


def _peak_over_mean(plan, side, f):
    """Peak horizontal speed of the swing landing on footstep ``f`` over its mean speed."""
    t = np.linspace(f.t_lift, f.t_land, 4001)
    v = np.linalg.norm(plan.foot_motion(side, t).vel[:, :2], axis=1)
    p = plan.foot_motion(side, np.array([f.t_lift, f.t_land])).pos
    return v.max() / (np.linalg.norm(p[1, :2] - p[0, :2]) / (f.t_land - f.t_lift))


def test_a_step_swings_along_its_own_profile():
    """Quintic swings peak at 1.875 x their mean speed, the cruise ramp 0.3 at 1 / 0.7 x
    (analytic; 4001 samples per swing resolve the peak to 1e-5)."""
    seq = StepSequence.from_schedule(BASE, [ROWS[0], (*ROWS[1], CRUISE), ROWS[2]], 10.0)
    plan = plan_walk(seq, FourierHeight(0.26, 0.0, 0.0, 0.0, 0.0, 0.6), 10.0)
    walking = plan.footsteps[2:-1]
    own = [st.gait is CRUISE for st in seq.steps]
    assert len(walking) == len(own) and any(own) and not all(own)
    for f, cruise in zip(walking, own, strict=True):
        assert _peak_over_mean(plan, f.side, f) == pytest.approx(1 / 0.7 if cruise else 1.875,
                                                                 rel=1e-4)


def test_a_step_moves_the_zmp_by_its_own_travel_and_the_reference_stays_continuous():
    seq = StepSequence.from_schedule(BASE, [ROWS[0], (*ROWS[1], TRAVEL), ROWS[2]], 10.0)
    tl = build_timeline(seq, 10.0)
    z = tl.zmp
    single = np.flatnonzero(z.code != 0)
    # each single support ZMP segment travels by its step's zmp_travel_x (the closing step: the last's)
    gaits = [st.params(BASE) for st in seq.steps] + [seq.steps[-1].params(BASE)]
    assert len(single) == len(gaits)
    for k, g in zip(single, gaits, strict=True):
        assert z.p1[k][0] - z.p0[k][0] == pytest.approx(g.zmp_travel_x, abs=1e-12)
        assert z.p1[k][1] == pytest.approx(z.p0[k][1], abs=1e-12)
    assert any(g.zmp_travel_x > 0 for g in gaits) and any(g.zmp_travel_x == 0 for g in gaits)
    # piecewise linear and continuous: each segment starts where the previous one ended
    np.testing.assert_allclose(z.p0[1:], z.p1[:-1], atol=1e-12)
