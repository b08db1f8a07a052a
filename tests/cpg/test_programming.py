"""Programming the running network with a stored pattern (zmpwalk.cpg.programming).

Tolerances and why:
* the drive's rates are closed-form quintics: their integrals and end values are exact to the
  trapezoid rule's error on 20001 samples (1e-6);
* analytic output derivatives against central differences of the executed 1 ms record: the
  differencing error of a signal whose third derivative is O(100 m/s^3) is about 2e-5 m/s on zd;
  bounds 5e-4 m/s (zd) and 0.05 m/s^2 (zdd) leave room and still catch a missing drive term
  (the turn's term alone is ~0.1 m/s on zd inside the window);
* landing: from 0.05 s after the window the output must follow the new signal within 1 mm
  (measured 0.45-0.75 mm over these three seeds; the learning rules alone leave 14-18 mm in the
  first second, asserted > 2 mm so that the test shows what programming buys); peak |zdd| below
  0.8 g (measured 2.2-6.7 m/s^2; the re-seed alone 3.7-4.0): the CoM never nears free fall.
"""

import math

import numpy as np
import pytest

from zmpwalk.cpg import (
    CpgModulator,
    FourierSignal,
    HopfParams,
    Programme,
    StoredPattern,
    integrate,
    learn,
)
from zmpwalk.cpg.modulation import PROGRAMME_SHARE, command_change
from zmpwalk.cpg.programming import programme_delta, wrap
from zmpwalk.errors import InvalidParameter

P = HopfParams()
SLOW = FourierSignal(0.255, 0.004, -0.003, 0.006, 0.002, 0.8)
DT = 0.005


def _stored(signal):
    res = learn(signal)
    assert res.converged
    n = round(res.state.t / (2 * signal.period))
    return StoredPattern(res.state.retimed(res.state.t - n * 2 * signal.period), signal,
                         2 * signal.period)


@pytest.fixture(scope="module")
def slow():
    return _stored(SLOW)


def test_drive_rates_are_a_quintic_and_the_pause_a_plateau():
    prog = Programme(1.0, 0.3, np.zeros(17))
    t = np.linspace(0.9, 1.4, 20001)
    sp, spp = prog.rates(t)
    g, dg = prog.learning_gain(t)
    assert np.trapezoid(sp, t) == pytest.approx(1.0, abs=1e-6)  # the whole move, once
    assert np.trapezoid(spp, t) == pytest.approx(0.0, abs=1e-6)
    assert np.trapezoid(dg, t) == pytest.approx(0.0, abs=1e-6)
    outside = (t <= 1.0) | (t >= 1.3)
    assert np.all(sp[outside] == 0.0) and np.all(g[outside] == 1.0) and np.all(dg[outside] == 0)
    middle = (t >= 1.045) & (t <= 1.255)  # PAUSE_RAMP = 0.15 of the 0.3 s window at each end
    assert np.all(g[middle] < 1e-12) and g.min() >= 0.0 and g.max() <= 1.0
    np.testing.assert_allclose(np.gradient(g, t)[1:-1], dg[1:-1], atol=0.05)


def test_a_window_outside_the_interval_changes_nothing_bit_for_bit(slow):
    a = integrate(slow.state, SLOW, 1.0, P)
    prog = Programme(slow.state.t + 5.0, 0.3, np.full(17, 0.1))
    b = integrate(slow.state, SLOW, 1.0, P, programme=prog)
    np.testing.assert_array_equal(a.z, b.z)
    np.testing.assert_array_equal(a.zdd, b.zdd)
    np.testing.assert_array_equal(a.state.vector, b.state.vector)


def test_a_programme_delta_of_the_wrong_size_is_refused(slow):
    with pytest.raises(InvalidParameter, match=r"programme delta has shape \(3,\); expected "
                       r"\(17,\) for 4 oscillators"):
        integrate(slow.state, SLOW, 0.1, P, programme=Programme(0.0, 0.3, np.zeros(3)))


def test_analytic_derivatives_include_the_drive(slow):
    rng = np.random.default_rng(7)
    for _ in range(3):
        # frequencies scaled together: the ratios omega_i / omega_0 stay as learned, so R_0's
        # wrap does not kink the coupling (output_derivs' documented exception)
        delta = np.concatenate([rng.uniform(-2, 2, 4), rng.uniform(-0.3, 0.3) * slow.state.omega,
                                rng.uniform(-3e-3, 3e-3, 4), rng.uniform(-1, 1, 4),
                                [rng.uniform(-0.01, 0.01)]])
        t0 = slow.state.t
        prog = Programme(t0 + 0.1, 0.3, delta)
        tr = integrate(slow.state, SLOW, 0.5, P, programme=prog)
        h = P.step
        zd_fd = (tr.z[2:] - tr.z[:-2]) / (2 * h)
        zdd_fd = (tr.zd[2:] - tr.zd[:-2]) / (2 * h)
        np.testing.assert_allclose(tr.zd[1:-1], zd_fd, atol=5e-4)
        np.testing.assert_allclose(tr.zdd[1:-1], zdd_fd, atol=0.05)
        # the bias moves by its delta plus exactly what its learning does at the faded gain:
        # d alpha_bias / dt = s' delta_b + g eta_bias F (trapezoid error ~1e-7 m here)
        g = prog.learning_gain(tr.t)[0]
        learned = P.eta_bias * np.trapezoid(g * tr.error, tr.t)
        moved = tr.state.alpha_bias - slow.state.alpha_bias
        assert moved == pytest.approx(delta[-1] + learned, abs=2e-6)
        assert abs(learned) > 1e-5  # the learning is on outside the window's middle


def test_wrap_and_delta_name_the_shortest_turn(slow):
    np.testing.assert_allclose(wrap([3 * math.pi / 2, -3 * math.pi / 2, math.pi, 0.1]),
                               [-math.pi / 2, math.pi / 2, math.pi, 0.1])
    end = slow.at(slow.state.t + 0.3, P)
    d = programme_delta(slow.state, slow.state, end)  # already on the pattern
    np.testing.assert_array_equal(d[4:], 0.0)  # nothing to move but the phases,
    assert np.abs(d[:4]).max() < 0.05  # which only differ by the omega ripple (0.02 measured)


def _change(slow, programmed, seed):
    rng = np.random.default_rng(seed)
    t_b = slow.state.t + 3.2  # whole strides of SLOW
    fast = FourierSignal(0.24 + rng.uniform(-0.01, 0.01), *rng.uniform(-0.006, 0.006, 4), 0.4,
                         t0=t_b)
    cpg = CpgModulator(slow.state, SLOW, P, blend_duration=0.2)
    command_change(cpg, SLOW, fast, t_b - 0.45, t_b,
                   programme=_stored(fast) if programmed else None)
    cpg.advance_to(t_b + 3.0)
    h = np.concatenate(cpg._hist)
    return h, fast, t_b


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_programming_lands_on_the_new_signal_smoothly(slow, seed):
    h, fast, t_b = _change(slow, True, seed)
    end = t_b + PROGRAMME_SHARE * fast.period
    after = h[:, 0] >= end + 0.05
    err = np.abs(h[after, 1] - fast.pos(h[after, 0]))
    assert err.max() < 1e-3
    near = h[:, 0] >= t_b - 0.5
    hn = h[near]
    # no jump: every 1 ms increment of z is the trapezoid of its analytic velocity (a jump of
    # the state would not be; measured <= 1e-7 m, the RK4 and trapezoid error)
    inc = np.diff(hn[:, 1]) - 0.5 * np.diff(hn[:, 0]) * (hn[1:, 2] + hn[:-1, 2])
    assert np.abs(inc).max() < 2e-6
    assert np.abs(h[near, 3]).max() < 0.8 * 9.81
    h0, _, _ = _change(slow, False, seed)
    late = (h0[:, 0] >= end + 0.05) & (h0[:, 0] <= end + 1.0)
    assert np.abs(h0[late, 1] - fast.pos(h0[late, 0])).max() > 2e-3  # re-learning is slower


def test_predict_through_a_window_matches_execution_in_chunks(slow):
    fast = FourierSignal(0.245, 0.003, 0.004, -0.002, -0.005, 0.4, t0=slow.state.t + 3.2)
    cpg = CpgModulator(slow.state, SLOW, P, blend_duration=0.2)
    command_change(cpg, SLOW, fast, fast.t0 - 0.45, fast.t0, programme=_stored(fast))
    cpg.advance_to(fast.t0 - 0.6)
    t_now = cpg.t
    t = t_now + np.arange(0.0, 1.5, DT)
    z_pred = cpg.predict(t_now, t)[0]
    for k in range(7):
        cpg.advance_to(t_now + 0.2 * (k + 1))  # executed in chunks, as the planner does
    np.testing.assert_allclose(cpg.predict(cpg.t, t)[0], z_pred, atol=1e-9)


def test_programme_commands_are_validated_and_replaced(slow):
    fast = FourierSignal(0.245, 0.003, 0.004, -0.002, -0.005, 0.4)
    pat = _stored(fast)
    cpg = CpgModulator(slow.state, SLOW, P)
    t0 = cpg.t
    with pytest.raises(InvalidParameter, match=r"retune = 2 with a programme; expected None"):
        cpg.command(fast, t0 + 1.0, retune=2.0, programme=pat, programme_duration=0.3)
    with pytest.raises(InvalidParameter, match=r"programme_duration = 0 s is out of range"):
        cpg.command(fast, t0 + 1.0, programme=pat)
    cpg.command(fast, t0 + 2.0, programme=pat, programme_duration=0.3)
    assert [(a, d) for a, d, _ in cpg.programmes] == [(t0 + 2.0, 0.3)]
    cpg.command(SLOW, t0 + 1.0)  # replaces the later command and its programme
    assert cpg.programmes == ()
