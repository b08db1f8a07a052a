"""Online modulation: the speed change of the paper (Figs. 10-11) and the planner height source."""

import numpy as np
import pytest

from zmpwalk.cpg import (
    CpgHeightSource,
    CpgModulator,
    FourierSignal,
    HopfParams,
    TeachingSchedule,
    learn,
)
from zmpwalk.errors import InvalidParameter

P = HopfParams()
# (0.10 m, 0.8 s)-like and (0.14 m, 0.4 s)-like heights: C about 0.25 m, terms 2-6 mm.
SLOW = FourierSignal(0.255, 0.004, -0.003, 0.006, 0.002, 0.8)
FAST = FourierSignal(0.262, -0.003, 0.005, 0.002, -0.006, 0.4)
DT = 0.005  # the planner's sample time [s]


@pytest.fixture(scope="module")
def learned():
    res = learn(SLOW)
    assert res.converged
    # The learned state is 40 strides of 0.8 s away from t = 0 only up to whole strides.
    n_strides = round(res.state.t / (2 * SLOW.period))
    return res.state.retimed(res.state.t - n_strides * 2 * SLOW.period)


def _fd2(z, dt):
    return (z[2:] - 2 * z[1:-1] + z[:-2]) / dt**2


def _switch(learned, blend):
    cpg = CpgModulator(learned, SLOW, blend_duration=blend)
    t_switch = learned.t + 4.0
    cpg.command(FAST, t_switch)
    cpg.advance_to(t_switch + 1.0)
    return cpg, t_switch


def _abrupt_peak(t_switch):
    ts = np.arange(t_switch - 0.1, t_switch + 1.0, DT)
    return np.abs(_fd2(TeachingSchedule((0.0, t_switch), (SLOW, FAST)).pos(ts), DT)).max()


def test_without_blend_the_output_is_continuous_but_its_velocity_kinks(learned):
    cpg, t_switch = _switch(learned, 0.0)
    h = np.concatenate(cpg._hist)
    h = h[h[:, 0] >= t_switch - 0.1]
    assert np.abs(np.diff(h[:, 1])).max() < 2e-4  # z continuous (|zd| < 0.2 m/s); abrupt: 16 mm
    peak_fd = np.abs(_fd2(h[::5, 1], DT)).max()  # about 22 m/s^2 from the zd jump
    assert 5.0 < peak_fd < 0.05 * _abrupt_peak(t_switch)


def test_speed_change_is_smooth_and_reconverges(learned):
    cpg, t_switch = _switch(learned, 0.2)
    hist = np.concatenate(cpg._hist)
    win = (hist[:, 0] >= t_switch - 0.1) & (hist[:, 0] <= t_switch + 1.0)
    t, z, zdd = hist[win, 0], hist[win, 1], hist[win, 3]
    after = t >= t_switch
    peak_cpg = np.abs(zdd[after]).max()
    peak_cpg_fd = np.abs(_fd2(z[::5], DT)).max()  # the same 5 ms finite difference as below
    ts = np.arange(t_switch - 0.1, t_switch + 1.0, DT)
    peak_abrupt = _abrupt_peak(t_switch)
    # Abrupt: a jump of |SLOW - FAST| ~ 1 cm in one 5 ms sample, hundreds of m/s^2. The CPG
    # stays within 1.5x the new gait's own peak |zdd| (2.2 m/s^2), far below the abrupt switch.
    assert peak_cpg < 0.02 * peak_abrupt and peak_cpg_fd < 0.02 * peak_abrupt
    assert peak_cpg < 1.5 * np.abs(FAST.acc(ts)).max()
    assert np.abs(np.diff(z)).max() < 2e-4  # no jump: < 0.2 mm per 1 ms sample
    # Re-convergence: RMS error over one 0.8 s window below 1 % of the new amplitude, twice.
    under, t_conv = 0, None
    while cpg.t < t_switch + 60.0:
        t0 = cpg.t
        cpg.advance_to(t0 + 0.8)
        h = np.concatenate(cpg._hist)
        h = h[h[:, 0] > t0]
        rms = np.sqrt(np.mean((FAST.pos(h[:, 0]) - h[:, 1]) ** 2))
        under = under + 1 if rms < 0.01 * FAST.amplitude else 0
        if under == 2:
            t_conv = cpg.t - t_switch
            break
    assert t_conv is not None and t_conv < 40.0  # measured 17.8 s with the defaults


def test_predict_matches_execution_and_leaves_the_state_alone(learned):
    cpg = CpgModulator(learned, SLOW)
    cpg.advance_to(learned.t + 2.0)  # so that two steps back is executed history
    before = cpg.state
    t_now = cpg.t
    t = t_now + np.arange(-1.6, 3.2, DT)  # two steps back, several ahead
    z, _, zdd = cpg.predict(t_now, t)
    assert cpg.state is before
    for k in range(8):  # execute step by step (0.4 s), as the walking loop will
        cpg.advance_to(t_now + 0.4 * (k + 1))
    z2, _, zdd2 = cpg.predict(cpg.t, t)  # everything is now executed history
    np.testing.assert_allclose(z2, z, atol=1e-9)  # same RK4 steps, only chunked differently
    np.testing.assert_allclose(zdd2, zdd, atol=1e-6)
    # zdd is the analytic CPG acceleration, consistent with the z samples (5 ms FD, O(dt^2)).
    np.testing.assert_allclose(_fd2(z, DT), zdd[1:-1], atol=0.02)


def test_predict_uses_the_planned_command_and_validates_times(learned):
    cpg = CpgModulator(learned, SLOW, blend_duration=0.0)
    t_now = cpg.t
    t = t_now + np.arange(0.0, 3.0, DT)
    z_slow = cpg.predict(t_now, t)[0]
    cpg.command(FAST, t_now + 1.0)
    z_cmd = cpg.predict(t_now, t)[0]
    np.testing.assert_array_equal(z_cmd[t < t_now + 1.0], z_slow[t < t_now + 1.0])
    assert np.abs(z_cmd - z_slow).max() > 1e-3  # the new gait shows within the window
    z0, zd0, zdd0 = cpg.predict(t_now, np.array([t_now - 1.0]))  # before the start: hold, zdd = 0
    assert z0[0] == pytest.approx(cpg.output()[0]) and zd0[0] == zdd0[0] == 0.0
    cpg.advance_to(t_now + 0.5)
    with pytest.raises(InvalidParameter, match=r"^t_now = .* s is before the CPG state time"):
        cpg.predict(t_now, t)
    with pytest.raises(InvalidParameter, match=r"^t_switch = .* s is in the past"):
        cpg.command(SLOW, t_now)


def test_height_source_adapter_fits_the_planner_protocol(learned):
    from zmpwalk.gait import FourierHeight, HeightSource

    teacher = FourierHeight(*SLOW.__dict__.values())  # the planner's own height as teacher
    src = CpgHeightSource(CpgModulator(learned, teacher))
    assert isinstance(src, HeightSource)
    ref = CpgModulator(learned, teacher)
    t_now = learned.t + 0.8
    t = t_now + np.arange(0.0, 2.0, DT)
    z, zd, zdd = src.predict(t_now, t)
    assert src.cpg.t == pytest.approx(t_now)  # advanced to the re-solve time
    ref.advance_to(t_now)
    np.testing.assert_allclose(z, ref.predict(t_now, t)[0], atol=1e-12)
    np.testing.assert_allclose(zd, np.gradient(z, t), atol=2e-3)  # rate consistent with z
    assert z.shape == zd.shape == zdd.shape == t.shape


# --- frequency re-seed on a command (an addition to DESIGN 3.4, see zmpwalk.cpg.modulation) ---

def _reseeded(learned, retune):
    from zmpwalk.cpg.modulation import period_ratio

    t_sw = learned.t + 3.2  # two strides of SLOW: its phase there is that of FAST from t_sw
    fast = FourierSignal(*list(FAST.__dict__.values())[:6], t0=t_sw)
    cpg = CpgModulator(learned, SLOW, blend_duration=0.2)
    k = period_ratio(SLOW, fast) if retune else None
    cpg.command(fast, t_sw, retune=k, retune_duration=0.2)
    return cpg, t_sw, fast


@pytest.mark.parametrize("retune", [False, True])
def test_reseed_puts_the_oscillators_on_the_new_period(learned, retune):
    # 0.8 s -> 0.4 s steps. DESIGN 3.4's frequency adaptation alone leaves oscillator 0 at the
    # old stride harmonic pi/0.8 (measured 50-59 % below the new pi/0.4 over 4 s = 10 new steps);
    # re-seeded, oscillators 0 and 1 sit within 7 % of pi/0.4 and 2 pi/0.4 from the end of the
    # 0.2 s ramp on (measured <= 6.9 % while the shape re-learns): 10 % bound.
    cpg, t_sw, fast = _reseeded(learned, retune)
    cpg.advance_to(t_sw - 0.1)
    om = []
    for j in range(2, 41):
        cpg.advance_to(t_sw + 0.1 * j)
        om.append(cpg.state.omega[:2] / fast.harmonics - 1.0)
    err = np.abs(np.array(om))
    if retune:
        assert err.max() < 0.10
    else:
        assert err[:, 0].min() > 0.4


def test_reseed_ramp_keeps_the_output_smooth_and_predict_exact(learned):
    from zmpwalk.cpg.modulation import _ramp

    f = np.array([fk for _, fk in _ramp(1.0, 2.0, 0.2, 1e-3)])
    assert f.size == 200 and np.prod(f) == pytest.approx(2.0, rel=1e-12) and np.all(f >= 1.0)
    assert _ramp(1.0, 2.0, 0.0, 1e-3) == ((1.0, 2.0),)
    cpg, t_sw, fast = _reseeded(learned, True)
    cpg.advance_to(t_sw - 0.1)
    t_now = cpg.t
    t = t_now + np.arange(0.0, 1.2, DT)
    z_pred = cpg.predict(t_now, t)[0]  # integrated across the ramp in one copy
    for k in range(6):
        cpg.advance_to(t_now + 0.2 * (k + 1))  # executed in chunks, as the planner does
    np.testing.assert_allclose(cpg.predict(cpg.t, t)[0], z_pred, atol=1e-9)
    h = np.concatenate(cpg._hist)
    h = h[h[:, 0] >= t_sw - 0.1]
    assert np.abs(np.diff(h[:, 1])).max() < 2e-4  # no jump: < 0.2 mm per 1 ms sample
    # the re-seeded shape re-learns: peak |zdd| 4.5 m/s^2 measured, 2.1x FAST's own 2.15;
    # an unspread re-seed steps the velocity instead (tested through the experiment's metrics)
    assert np.abs(h[:, 3]).max() < 3.0 * np.abs(fast.acc(t)).max()


def test_reseed_is_replaced_by_a_later_command_and_validated(learned):
    cpg = CpgModulator(learned, SLOW)
    t0 = cpg.t
    cpg.command(FAST, t0 + 2.0, retune=2.0)
    assert cpg.retunes == ((t0 + 2.0, 2.0),)
    cpg.command(SLOW, t0 + 1.0)  # replaces the later command and its re-seed
    assert cpg.retunes == ()
    with pytest.raises(InvalidParameter, match=r"^retune = 0 is out of range"):
        cpg.command(FAST, t0 + 1.0, retune=0.0)
    low = CpgModulator(learned, SLOW, HopfParams(max_omega=50.0))  # learned omega up to 15.4
    with pytest.raises(InvalidParameter, match=r"^retune = 4 puts omega at .* rad/s; expected <="):
        low.command(FAST, t0 + 1.0, retune=4.0)
    with pytest.raises(InvalidParameter, match=r"^retune_duration = -1 s is out of range"):
        cpg.command(FAST, t0 + 1.0, retune=2.0, retune_duration=-1.0)
