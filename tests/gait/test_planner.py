"""The planner: implied ZMP, re-solve continuity, window sensitivity, start/stop, protocol."""

import dataclasses
import time

import numpy as np
import pytest
from gait_helpers import implied_zmp

from zmpwalk.errors import Infeasible, InvalidParameter
from zmpwalk.gait import FourierHeight, GaitParams, StepSequence, Support, plan_walk

GRID = [(L, T) for L in (0.06, 0.10, 0.14, 0.18) for T in (0.4, 0.6, 0.8)]
HEIGHTS = {"fixed": (0.26, 0, 0, 0, 0), "b2=5mm": (0.26, 0, 0.005, 0, 0)}


def _plan(L, T, vec=HEIGHTS["fixed"], duration=10.0, **kw):
    gp = GaitParams(step_length=L, step_period=T, **kw)
    return plan_walk(gp, FourierHeight.from_vector(vec, T, t0=gp.first_step_time), duration)


@pytest.mark.parametrize("name", sorted(HEIGHTS))
@pytest.mark.parametrize("L,T", GRID)
def test_implied_zmp_matches_reference(L, T, name):
    # Issue 2: 1 mm RMS and 3 mm max over a 10 s walk. Measured: <= 0.02 mm RMS, <= 0.4 mm max
    # (the max is the far-end residue at re-solves for T = 0.4 s).
    err = implied_zmp(_plan(L, T, HEIGHTS[name]))
    assert np.sqrt(np.mean(err**2)) < 1e-3
    assert err.max() < 3e-3


def test_height_varies_by_about_a_centimetre():
    z = _plan(0.1, 0.4, HEIGHTS["b2=5mm"]).samples().com_pos[:, 2]
    assert 0.0099 < z.max() - z.min() < 0.0101


@pytest.mark.parametrize("L,T", [(0.10, 0.4), (0.18, 0.4), (0.14, 0.8)])
def test_resolves_are_continuous(L, T):
    # 1 um in position would already be a 1 mm ZMP spike at 5 ms; measured 0.3 um / 2 um/s.
    r = _plan(L, T, HEIGHTS["b2=5mm"]).resolves
    assert len(r.t) > 10
    assert np.abs(r.pos_jump).max() < 1e-6
    assert np.abs(r.vel_jump).max() < 1e-5


def test_paper_literal_near_boundary_leaves_jumps():
    # The paper's x_1 = feet midpoint two steps back: measured 0.28 mm jumps, 0.3 m ZMP spikes.
    gp = GaitParams(step_length=0.1, step_period=0.4)
    plan = plan_walk(gp, FourierHeight.fixed(0.26), 10.0, near_boundary="feet_midpoint")
    assert np.abs(plan.resolves.pos_jump).max() > 1e-4
    assert implied_zmp(plan).max() > 0.1


@pytest.mark.parametrize("L,T", [(0.10, 0.4), (0.18, 0.8)])
def test_longer_window_changes_executed_com_little(L, T):
    base = _plan(L, T, HEIGHTS["b2=5mm"])
    wide = _plan(L, T, HEIGHTS["b2=5mm"], window_back_steps=4, window_ahead_steps=8)
    d = np.abs(wide.samples().com_pos - base.samples().com_pos).max()
    assert d < 0.5e-3  # measured 0.3 um
    short = _plan(L, T, HEIGHTS["b2=5mm"], window_ahead_steps=1)
    assert np.abs(short.samples().com_pos - base.samples().com_pos).max() > 10 * d


def test_single_support_is_the_closed_form_lip():
    # Constant height, constant ZMP in single support: the executed CoM between the boundary
    # values at lift-off and touch-down must be the cosh/sinh solution up to the O(dt^2) error
    # of the discretisation (test_pendulum: 0.3 um for 0.4 s at 5 ms; 2 um allowed here).
    z0 = 0.26
    plan = _plan(0.14, 0.6, (z0, 0, 0, 0, 0))
    s = plan.samples()
    f = plan.footsteps[6]
    i0, i1 = round(f.t_lift / 0.005), round(f.t_land / 0.005)
    t = s.t[i0:i1 + 1] - s.t[i0]
    Tss = t[-1]
    w = np.sqrt(9.81 / z0)
    for ax in (0, 1):
        x, p = s.com_pos[i0:i1 + 1, ax], s.zmp[i0, ax]
        assert np.ptp(s.zmp[i0:i1 + 1, ax]) == 0.0
        lip = p + ((x[0] - p) * np.sinh(w * (Tss - t)) + (x[-1] - p) * np.sinh(w * t)) / np.sinh(w * Tss)
        assert np.abs(x - lip).max() < 2e-6


def test_starts_from_rest_and_stops_cleanly():
    plan = _plan(0.18, 0.4)
    s = plan.samples()
    assert np.abs(s.com_vel[0, :2]).max() < 1e-3  # measured 0.28 mm/s (preview residue)
    np.testing.assert_allclose(s.com_pos[0, :2], [0, 0])
    last = plan.footsteps[-1].x
    np.testing.assert_allclose(s.com_pos[-1, :2], [last, 0.0], atol=1e-4)
    assert np.abs(s.com_vel[-1, :2]).max() < 1e-3
    assert s.support[0] == s.support[-1] == Support.DOUBLE
    np.testing.assert_array_equal(s.left_pos[-1], [last, 0.05, 0.0])


def test_time_queries_agree_with_samples():
    plan = _plan(0.1, 0.6, HEIGHTS["b2=5mm"])
    s = plan.samples()
    idx = np.arange(0, len(s.t), 37)
    np.testing.assert_allclose(plan.com_pos(s.t[idx]), s.com_pos[idx], atol=1e-15)
    np.testing.assert_allclose(plan.com_vel(s.t[idx]), s.com_vel[idx], atol=1e-15)
    np.testing.assert_allclose(plan.com_acc(s.t[idx]), s.com_acc[idx], atol=1e-12)
    np.testing.assert_allclose(plan.zmp(s.t[idx]), s.zmp[idx], atol=1e-15)
    np.testing.assert_allclose(plan.foot_pos("right", s.t[idx]), s.right_pos[idx], atol=1e-15)
    np.testing.assert_array_equal(plan.support(s.t[idx]), s.support[idx])
    assert plan.com_pos(np.zeros((2, 3))).shape == (2, 3, 3)
    np.testing.assert_array_equal(plan.foot_yaw("left", s.t), 0.0)
    # the swinging foot is off the ground only while the other one supports alone
    lifted = s.left_pos[:, 2] > 0
    assert np.all(s.support[lifted] == Support.RIGHT)
    # horizontal CoM velocity is the derivative of the position (central differences, 5 ms)
    v_fd = np.gradient(s.com_pos[:, 0], s.t)
    np.testing.assert_allclose(s.com_vel[1:-1, 0], v_fd[1:-1], atol=1e-12)
    with pytest.raises(InvalidParameter, match="side = 'up' is not a valid choice"):
        plan.foot_pos("up", 0.0)


def test_deterministic():
    a, b = _plan(0.14, 0.4, HEIGHTS["b2=5mm"]), _plan(0.14, 0.4, HEIGHTS["b2=5mm"])
    np.testing.assert_array_equal(a.samples().com_pos, b.samples().com_pos)


def test_infeasible_heights_name_value_and_time():
    gp = GaitParams(step_length=0.1, step_period=0.4)
    with pytest.raises(Infeasible, match=r"^CoM height z = -0\.0[0-9]+ m at t = [0-9.]+ s is infeasible; expected z > 0$"):
        plan_walk(gp, FourierHeight(0.02, 0.05, 0, 0, 0, 0.4), 10.0)
    # b2 = 0.11 m at L = 0.4 s: zdd amplitude 4 w^2 b2 = 27 m/s^2 > g
    with pytest.raises(Infeasible, match=r"^g \+ zdd = -[0-9.]+ m/s\^2 at t = [0-9.]+ s is infeasible"):
        plan_walk(gp, FourierHeight(0.3, 0, 0.11, 0, 0, 0.4), 10.0)
    with pytest.raises(InvalidParameter, match=r"^duration = inf s is not finite$"):
        plan_walk(gp, FourierHeight.fixed(0.26), float("inf"))


class RecordingSource:
    """A height source whose prediction depends on t_now, recording every call."""

    def __init__(self):
        self.calls = []

    def predict(self, t_now, t):
        self.calls.append((t_now, t[0], t[-1]))
        z = 0.26 + 0.001 * t_now + 0.002 * np.sin(5 * (t - t_now))
        zd = 0.01 * np.cos(5 * (t - t_now))
        zdd = -0.05 * np.sin(5 * (t - t_now))
        return z, zd, zdd


def test_height_source_protocol():
    src = RecordingSource()
    plan = plan_walk(GaitParams(step_length=0.1, step_period=0.4), src, 10.0)
    t_now = np.array([c[0] for c in src.calls])
    assert np.all(np.diff(t_now) > 0)
    assert all(c[1] == c[0] for c in src.calls)  # never asked about the past
    np.testing.assert_allclose(t_now[1:], plan.resolves.t)
    # the executed height over each interval is what the source predicted at its start
    s = plan.samples()
    for a, b in zip(t_now[:-1], t_now[1:], strict=True):
        m = (s.t >= a - 1e-9) & (s.t < b - 1e-9)
        np.testing.assert_allclose(s.com_pos[m, 2], 0.26 + 0.001 * a + 0.002 * np.sin(5 * (s.t[m] - a)))
    # This source revises its forecast at every re-solve (its height jumps): the CoM must follow a
    # new future, and the re-solve log reports it (a consistent forecast gives < 1 um, see above).
    assert np.abs(plan.resolves.pos_jump).max() > 1e-6


def test_speed_change_sequence_is_continuous():
    gp = GaitParams()
    seq = StepSequence.from_schedule(gp, [(0.0, 0.10, 0.8), (4.0, 0.14, 0.4)], 10.0)
    plan = plan_walk(seq, FourierHeight.fixed(0.26), 10.0)
    err = implied_zmp(plan)
    assert np.sqrt(np.mean(err**2)) < 1e-3 and err.max() < 3e-3
    assert np.abs(plan.resolves.pos_jump).max() < 1e-6


def test_plan_walk_is_fast():
    # A later issue plans ~3000 walks in minutes: aim well under 10 ms (measured ~3 ms on a quiet
    # 2-core machine, 20-28 ms at load 10). The bound only catches an order-of-magnitude
    # regression (e.g. a Python loop over samples, ~1 s); timings proper live in benchmarks/.
    gp = GaitParams(step_length=0.1, step_period=0.4)
    h = FourierHeight(0.26, 0, 0.005, 0, 0, 0.4)
    plan_walk(gp, h, 10.0)
    times = []
    for _ in range(15):
        t0 = time.perf_counter()
        plan_walk(gp, h, 10.0)
        times.append(time.perf_counter() - t0)
    assert np.median(times) < 0.1, np.median(times)


def test_replace_keeps_validation():
    with pytest.raises(InvalidParameter):
        dataclasses.replace(GaitParams(), dt=0.0)


class TwoArraySource:
    """A source answering only (z, zdd): not the HeightSource protocol (one shape since issue 14)."""

    def __init__(self, h):
        self.h = h

    def predict(self, t_now, t):
        return self.h.pos(t), self.h.acc(t)


def test_a_source_must_answer_z_zd_zdd():
    gp = GaitParams(step_length=0.1, step_period=0.4)
    h = FourierHeight(0.26, 0, 0.005, 0, 0, 0.4)
    with pytest.raises(InvalidParameter, match=r"returned 2 arrays; expected \(z, zd, zdd\)"):
        plan_walk(gp, TwoArraySource(h), 10.0)
