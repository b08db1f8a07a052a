"""Speed changes hold the frequency adaptation over their transients (zmpwalk.cpg.modulation,
"Held frequencies"): a step of C between the command and the first new step no longer moves the
frequencies the re-seed scales. Pure NumPy (zmpwalk.cpg only)."""

import dataclasses
import math

import numpy as np
import pytest

from zmpwalk.cpg import CpgModulator, FourierSignal, HopfParams, command_change, integrate, learn
from zmpwalk.errors import InvalidParameter

SLOW = FourierSignal(0.255, 0.004, -0.003, 0.006, 0.002, 0.8)
# The new speed's series, phase-locked to its first step at T_B, with C 30 mm lower (the paper's
# change on nao-rcss3d drops C by 31 mm: 275.1 -> 244.1 mm).
T_CMD, T_B, BLEND = 4.02, 4.8, 0.2
FAST = FourierSignal(0.225, -0.003, 0.005, 0.002, -0.006, 0.4, t0=T_B)
ONLINE = dataclasses.replace(HopfParams(), eta_bias=4.0)  # transition.sources.ONLINE_ETA_BIAS


@pytest.fixture(scope="module")
def learned():
    res = learn(SLOW)
    assert res.converged
    n_strides = round(res.state.t / (2 * SLOW.period))
    return res.state.retimed(res.state.t - n_strides * 2 * SLOW.period)  # t = 0, same phase


def _omegas(cpg):
    out = []
    for t in (T_CMD, T_B, T_B + BLEND):
        cpg.advance_to(t)
        out.append(np.array(cpg.state.omega))
    return out


def test_a_c_step_before_the_boundary_does_not_move_the_reseeded_frequencies(learned):
    cpg = CpgModulator(learned, SLOW, ONLINE, blend_duration=BLEND)
    command_change(cpg, SLOW, FAST, T_CMD, T_B)
    w_cmd, w_b, w_ramp = _omegas(cpg)
    # Held: untouched bit for bit until the boundary; then only the re-seed ramp moves them, so
    # after it they are the pre-command frequencies x 2 up to the ramp factors' rounding.
    assert np.array_equal(w_b, w_cmd)
    np.testing.assert_allclose(w_ramp, 2.0 * w_cmd, rtol=1e-12, atol=0.0)
    assert cpg.holds == ((T_CMD, T_B), (T_B, T_B + BLEND))
    # The tolerance can fail: the same two-part command with the adaptation on (the previous
    # command_change) moves oscillator 0 by 0.44 rad/s before the boundary and leaves it 16 %
    # below its re-seed target (measured -0.4407 rad/s, -16.2 %).
    old = CpgModulator(learned, SLOW, ONLINE, blend_duration=BLEND)
    old.command(dataclasses.replace(SLOW, C=FAST.C), t_switch=T_CMD)
    old.command(FAST, t_switch=T_B, retune=2.0, retune_duration=BLEND)
    o_cmd, o_b, o_ramp = _omegas(old)
    assert np.array_equal(o_cmd, w_cmd)  # same network up to the command
    assert np.max(np.abs(o_b - o_cmd)) > 0.3
    assert np.max(np.abs(o_ramp / (2.0 * o_cmd) - 1.0)) > 0.1
    # After the hold the frequencies adapt again (to the new periodic signal).
    cpg.advance_to(T_B + BLEND + 1.0)
    assert not np.array_equal(np.array(cpg.state.omega), w_ramp)


def test_held_speed_change_is_deterministic_and_predict_matches_execution(learned):
    ts = np.arange(3.0, 7.0, 0.005)

    def run():
        cpg = CpgModulator(learned, SLOW, ONLINE, blend_duration=BLEND)
        command_change(cpg, SLOW, FAST, T_CMD, T_B)
        cpg.advance_to(3.0)
        preview = cpg.predict(3.0, ts)  # the planner's window, from before the command
        cpg.advance_to(7.0)
        return preview, cpg.predict(7.0, ts), cpg.state.vector

    (p1, e1, v1), (p2, e2, v2) = run(), run()
    for a, b in zip((*p1, *e1, v1), (*p2, *e2, v2), strict=True):
        assert np.array_equal(a, b)  # same inputs, identical numbers
    # The preview integrates the same holds as the execution (the recorded output).
    np.testing.assert_allclose(p1[0], e1[0], rtol=0.0, atol=1e-12)


def test_hold_is_cut_by_a_later_command_and_validated(learned):
    cpg = CpgModulator(learned, SLOW, ONLINE, blend_duration=BLEND)
    cpg.command(SLOW, t_switch=1.0, hold_frequency=math.inf)
    cpg.command(SLOW, t_switch=2.0, hold_frequency=0.5)
    assert cpg.holds == ((1.0, 2.0), (2.0, 2.5))
    cpg.command(SLOW, t_switch=2.0)  # replaces the command at 2 s, and its hold
    assert cpg.holds == ((1.0, 2.0),)
    with pytest.raises(InvalidParameter, match=r"^hold_frequency = -1 s is out of range"):
        cpg.command(SLOW, t_switch=3.0, hold_frequency=-1.0)


def test_integrate_without_frequency_adaptation_keeps_omega_and_learns_the_rest(learned):
    shifted = dataclasses.replace(SLOW, C=SLOW.C - 0.03)
    held = integrate(learned, shifted, 1.0, ONLINE, adapt_frequency=False).state
    free = integrate(learned, shifted, 1.0, ONLINE).state
    assert np.array_equal(held.omega, learned.omega)
    assert np.max(np.abs(free.omega - learned.omega)) > 0.1  # the C step drives them when free
    assert abs(held.alpha_bias - learned.alpha_bias) > 0.02  # the offset still learns the step
