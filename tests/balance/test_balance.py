"""Balance references and laws (pure NumPy): exact on the plan, Jacobians, signs, validation."""

from dataclasses import replace

import numpy as np
import pytest

from zmpwalk.balance import (
    BalanceController,
    BalanceGains,
    Sensors,
    balance_reference,
    foot_geometry,
)
from zmpwalk.balance.reference import _com_and_feet, _jacobians
from zmpwalk.errors import InvalidParameter
from zmpwalk.robot.kinematics import forward_kinematics


@pytest.fixture(scope="module")
def walk(planned_walk):
    robot, w = planned_walk
    return robot, w, balance_reference(robot, w.plan, w.targets.q, w.targets.p_world_torso)


def _geometry(robot):
    return foot_geometry(robot)


def test_jacobians_match_finite_differences(walk):
    robot, w, ref = walk
    q = w.targets.q[::100]
    com, feet, J_com, J_foot = _jacobians(robot, q, ref.leg_hinges)
    h = 1e-6
    for j in ref.leg_hinges:
        qp, qm = q.copy(), q.copy()
        qp[:, j] += h
        qm[:, j] -= h
        (cp, fp), (cm, fm) = _com_and_feet(robot, qp), _com_and_feet(robot, qm)
        assert np.abs(J_com[:, :, j] - (cp - cm) / (2 * h)).max() < 1e-8  # measured 2e-11
        assert np.abs(J_foot[:, :, :, j] - (fp - fm) / (2 * h)).max() < 1e-8


def _jacobians_per_sample_layout(robot, q, legs):
    """The Jacobians on the (N, body, ...) layout with einsum, matmul and np.cross (the form
    before the (body, component, N) one of reference._jacobians)."""
    tree = robot.tree
    poses = forward_kinematics(tree, q)
    n, J = q.shape
    nb = len(tree.body_names)
    p = np.zeros((n, nb, 3))
    R = np.zeros((n, nb, 3, 3))
    p[:, poses.index], R[:, poses.index] = poses.p, poses.R
    x = p + np.einsum("nbij,bj->nbi", R, tree.com)
    sub_m = tree.mass.astype(float).copy()
    sub_mx = tree.mass[None, :, None] * x
    for b in range(nb - 1, 0, -1):
        sub_m[tree.parent[b]] += sub_m[b]
        sub_mx[:, tree.parent[b]] += sub_mx[:, b]
    M = robot.total_mass
    feet, J_foot, J_com = [], np.zeros((n, 2, 3, J)), np.zeros((n, 3, J))
    body_of = {int(tree.joint_index[b]): b for b in range(nb) if tree.joint_index[b] >= 0}
    for f, side in enumerate(("left", "right")):
        fb, off = tree.sites[robot.constants.FOOT_SITES[side]]
        pf = p[:, fb] + R[:, fb] @ off
        feet.append(pf)
        chain, b = set(), fb
        while b > 0:
            chain.add(b)
            b = int(tree.parent[b])
        for j in legs:
            b = body_of[int(j)]
            if b in chain:
                J_foot[:, f, :, j] = np.cross(R[:, b] @ tree.axis[b], pf - p[:, b])
    for j in legs:
        b = body_of[int(j)]
        a = R[:, b] @ tree.axis[b]
        J_com[:, :, j] = sub_m[b] / M * np.cross(a, sub_mx[:, b] / sub_m[b] - p[:, b])
    return sub_mx[:, 0] / M, np.stack(feet, axis=1), J_com, J_foot


def test_jacobians_equal_the_per_sample_layout_bit_for_bit(walk):
    robot, w, ref = walk
    got = _jacobians(robot, w.targets.q, ref.leg_hinges)
    want = _jacobians_per_sample_layout(robot, w.targets.q, ref.leg_hinges)
    for a, b in zip(got, want, strict=True):
        assert a.flags.c_contiguous and np.array_equal(a, b) and np.array_equal(np.signbit(a), np.signbit(b))


def test_on_the_plan_the_estimate_is_the_planned_com(walk):
    robot, w, ref = walk
    ctl = BalanceController([ref], _geometry(robot), BalanceGains(step=None), 0.005)
    i = 40  # standing, both feet loaded equally
    touch = np.full((1, 2, 4), 6.5)
    s = Sensors(R=np.eye(3)[None], gyro=np.zeros((1, 3)), q=ref.q[i][None], touch=touch)
    ctl.step(i, np.array([0]), s)
    out = ctl.step(i, np.array([0]), s)
    # the IK placed the whole-body CoM on the plan: the estimate does not move (velocity 0);
    # the even load split differs from the planned ZMP's split by < 5 % of the 52 N, so two
    # periods of force-difference action move the legs by < 2 * 0.005 s * K_f * 2.6 N = 1.3e-5 m
    assert np.abs(ctl.vel[0]).max() < 1e-9
    assert np.abs(ctl.dz).max() < 1.3e-5
    assert np.abs(out).max() < 0.01


def test_ankle_admittance_signs(walk):
    robot, w, ref = walk
    geo = _geometry(robot)
    ctl = BalanceController([ref], geo, BalanceGains(step=None), 0.005)
    i = np.flatnonzero(ref.support == 1)[5]  # left single support
    touch = np.zeros((1, 2, 4))
    touch[0, 0, 2:] = 25.0  # all load on the left heel: the CoP is behind the desired one
    s = Sensors(R=np.eye(3)[None], gyro=np.zeros((1, 3)), q=ref.q[i][None], touch=touch)
    out = ctl.step(i, np.array([0]), s)
    pitch, roll = geo.ankle[0]
    assert out[0, pitch] > 0  # toes pressed: the CoP moves forward
    touch[0, 0] = [25.0, 0.0, 25.0, 0.0]  # all on the left edge of the left sole
    ctl2 = BalanceController([ref], geo, BalanceGains(step=None), 0.005)
    out = ctl2.step(i, np.array([0]), Sensors(R=np.eye(3)[None], gyro=np.zeros((1, 3)),
                                                q=ref.q[i][None], touch=touch))
    assert out[0, roll] > 0  # the left edge lifted: the CoP moves right, towards the target


def test_force_difference_raises_the_overloaded_foot(walk):
    robot, w, ref = walk
    ctl = BalanceController([ref], _geometry(robot), BalanceGains(force_diff=0.001, step=None), 0.005)
    i = 40  # standing: the desired split is near even
    touch = np.zeros((1, 2, 4))
    touch[0, 0] = 10.0  # left 40 N, right 12 N
    touch[0, 1] = 3.0
    ctl.step(i, np.array([0]), Sensors(np.eye(3)[None], np.zeros((1, 3)), ref.q[i][None], touch))
    assert ctl.dz[0] > 0


def test_gains_are_validated():
    with pytest.raises(InvalidParameter, match=r"^k_dcm = 1 is out of range; expected 1 < k_dcm <= 20$"):
        BalanceGains(k_dcm=1.0)
    with pytest.raises(InvalidParameter, match=r"^ankle_pitch = -1 is out of range"):
        BalanceGains(ankle_pitch=-1.0)


def _random_sensors(rng, ref, i, b):
    q = ref.q[i] + rng.normal(0.0, 2e-3, (b, ref.q.shape[1]))
    touch = rng.uniform(0.0, 15.0, (b, 2, 4))
    touch[0, 1] = 0.0  # an unloaded foot (its CoP is undefined)
    ang = rng.normal(0.0, 0.05, (b, 3))
    R = np.stack([np.linalg.qr(np.eye(3) + np.cross(np.eye(3), a))[0] for a in ang])
    R *= np.sign(np.einsum("bii->bi", R))[:, None, :]  # near the identity, proper columns
    return Sensors(R=R, gyro=rng.normal(0.0, 0.2, (b, 3)), q=q, touch=touch)


@pytest.mark.parametrize("gains", [BalanceGains(), BalanceGains(step=None),
                                   BalanceGains(max_shift=0.02, gyro_pitch=0.01, gyro_roll=0.01),
                                   BalanceGains(swing_z=10.0, swing_level=1.0)])
def test_sub_batches_give_the_whole_batch_numbers(walk, gains):
    """Every episode's state is its own row: stepping disjoint parts of the batch (as after a
    fall, or one part per thread) gives the whole-batch numbers bit for bit."""
    robot, w, _ = walk
    ref = balance_reference(robot, w.plan, w.targets.q, w.targets.p_world_torso, stepping=True)
    geo = _geometry(robot)
    whole = BalanceController([ref] * 5, geo, gains, 0.005)
    parts = BalanceController([ref] * 5, geo, gains, 0.005)
    rng = np.random.default_rng(3)
    for i in range(200, 230):
        s = _random_sensors(rng, ref, i, 5)
        a = whole.step(i, np.arange(5), s)
        lo = parts.step(i, np.array([0, 1]), Sensors(s.R[:2], s.gyro[:2], s.q[:2], s.touch[:2]))
        hi = parts.step(i, np.array([2, 4]), Sensors(s.R[[2, 4]], s.gyro[[2, 4]], s.q[[2, 4]],
                                                     s.touch[[2, 4]]))
        mid = parts.step(i, np.array([3]), Sensors(s.R[3:4], s.gyro[3:4], s.q[3:4], s.touch[3:4]))
        assert np.array_equal(a[:2], lo) and np.array_equal(a[[2, 4]], hi)
        assert np.array_equal(a[3:4], mid)
    for k in ("vel", "ankle", "dz", "shift", "c_prev", "lift"):
        assert np.array_equal(getattr(whole, k), getattr(parts, k))
    if gains.step is not None:
        for k in ("off", "dcom", "adjusted", "max_offset"):
            assert np.array_equal(getattr(whole.stepper, k), getattr(parts.stepper, k))


def test_references_without_the_com_shift_equal_the_full_ones(walk):
    robot, w, ref = walk
    lean = balance_reference(robot, w.plan, w.targets.q, w.targets.p_world_torso, com_shift=False)
    assert lean.dq_dcom is None and ref.dq_dcom is not None
    for k in ("q", "com_t", "foot_t", "J_com", "J_foot", "dq_dfoot", "com", "zmp", "omega"):
        assert np.array_equal(getattr(lean, k), getattr(ref, k))
    with pytest.raises(InvalidParameter, match=r"^max_shift > 0 or a re-planning step law needs "
                       r"references built with com_shift=True$"):
        BalanceController([lean], _geometry(robot), BalanceGains(max_shift=0.01, step=None), 0.005)
    BalanceController([lean], _geometry(robot), BalanceGains(step=None), 0.005)  # max_shift 0: fine


def test_stepping_references_supply_the_com_shift_ik(walk):
    """Without the CoM-shift IK the stepping's references derive dq_dcom from the feet's
    derivatives. Through the analytic Jacobians both it and the IK's own move the CoM by the unit
    shift with both feet fixed, to first order: measured 1.2e-3 and 7e-4 (per unit) at most on
    both robots; the two differ only in the redundant directions."""
    robot, w, ref = walk
    lean = balance_reference(robot, w.plan, w.targets.q, w.targets.p_world_torso, com_shift=False,
                             stepping=True)
    for dq in (ref.dq_dcom, lean.dq_dcom):
        left = np.einsum("nkj,njc->nkc", ref.J_foot[:, 0], dq)[:, :2]  # torso-frame foot motion
        right = np.einsum("nkj,njc->nkc", ref.J_foot[:, 1], dq)[:, :2]
        torso = -left  # the left foot stays where it is in the world
        com = torso + np.einsum("nkj,njc->nkc", ref.J_com, dq)[:, :2]
        assert np.abs(com - np.eye(2)).max() < 3e-3
        assert np.abs(torso + right).max() < 3e-3  # the right foot stays too


def _rot_x(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _rot_y(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def test_swing_height_law_raises_a_swing_foot_that_is_low(walk):
    """Law 7: on the plan (upright torso, planned angles) the measured height of the swing foot
    is the planned one, so nothing moves; with the torso rolled left side up by 0.01 rad the right
    (swinging) foot sits ~1 mm lower than planned (0.01 rad times the 0.1 m between the feet) and
    the law raises it, through the right leg only."""
    robot, w, ref = walk
    geo = _geometry(robot)
    i = np.flatnonzero(ref.support == 1)[20]  # left single support: the right foot swings
    touch = np.zeros((1, 2, 4))
    touch[0, 0] = 11.0
    gains = BalanceGains(step=None, swing_z=10.0, force_diff=0.0, swing_clear=0.0)  # law 7 alone
    ctl = BalanceController([ref], geo, gains, 0.005)
    ctl.step(i, np.array([0]), Sensors(np.eye(3)[None], np.zeros((1, 3)), ref.q[i][None], touch))
    assert np.abs(ctl.lift).max() < 1e-9  # measured ~1e-17 (the IK's torso-frame feet)
    ctl = BalanceController([ref], geo, gains, 0.005)
    out = ctl.step(i, np.array([0]), Sensors(_rot_x(0.01)[None], np.zeros((1, 3)), ref.q[i][None],
                                             touch))
    spacing = ref.feet[i, 0, 1] - ref.feet[i, 1, 1]
    expected = 0.005 * 10.0 * np.sin(0.01) * spacing  # one period of K_h * error
    assert ctl.lift[0, 0] == 0.0
    assert ctl.lift[0, 1] == pytest.approx(expected, rel=0.05)  # cos/height terms: < 1 %
    plain = BalanceController([ref], geo, replace(gains, swing_z=0.0), 0.005).step(
        i, np.array([0]), Sensors(_rot_x(0.01)[None], np.zeros((1, 3)), ref.q[i][None], touch))
    left = [robot.tree.joint(j) for j in robot.constants.LEG_JOINTS["left"]]
    right = [robot.tree.joint(j) for j in robot.constants.LEG_JOINTS["right"]]
    assert np.array_equal(out[0, left], plain[0, left])  # the law moves the swing leg only
    assert np.allclose(out[0, right] - plain[0, right], ref.dq_dfoot[i, right, 1] * expected, rtol=0.05)


def test_swing_height_lift_is_limited_and_leaks_after_the_swing(walk):
    robot, w, ref = walk
    i = np.flatnonzero(ref.support == 1)[20]
    touch = np.zeros((1, 2, 4))
    touch[0, 0] = 11.0
    ctl = BalanceController([ref], _geometry(robot), BalanceGains(step=None, swing_z=1e3, max_lift=0.002), 0.005)
    for _ in range(20):
        ctl.step(i, np.array([0]), Sensors(_rot_x(0.05)[None], np.zeros((1, 3)), ref.q[i][None], touch))
    assert ctl.lift[0, 1] == pytest.approx(0.002)  # clipped at max_lift
    j = 40  # standing: no foot swings, the lift leaks with T_h = 0.05 s
    touch[0, 1] = 11.0
    ctl.step(j, np.array([0]), Sensors(np.eye(3)[None], np.zeros((1, 3)), ref.q[j][None], touch))
    assert ctl.lift[0, 1] == pytest.approx(0.002 * (1.0 - 0.005 / 0.05))


def test_unloaded_sole_is_levelled_against_the_torso_tilt(walk):
    """Law 8: the unloaded foot's ankle offsets converge (T_swing = 0.05 s) to minus the torso's
    pitch and roll; the loaded foot's do not take the tilt."""
    robot, w, ref = walk
    geo = _geometry(robot)
    i = np.flatnonzero(ref.support == 1)[20]
    touch = np.zeros((1, 2, 4))
    touch[0, 0] = 11.0  # the left foot loaded, centred CoP
    ctl = BalanceController([ref], geo, BalanceGains(step=None, swing_level=1.0, swing_z=0.0), 0.005)
    R = (_rot_y(0.008) @ _rot_x(-0.005))[None]  # within max_level (0.01 rad)
    for _ in range(200):  # 1 s = 20 time constants
        out = ctl.step(i, np.array([0]), Sensors(R, np.zeros((1, 3)), ref.q[i][None], touch))
    pitch, roll = geo.ankle[1]
    assert ctl.ankle[0, 1, 0] == pytest.approx(-0.008, abs=1e-4)  # small-angle read of R: 2e-5
    assert ctl.ankle[0, 1, 1] == pytest.approx(0.005, abs=1e-4)
    assert out[0, pitch] == pytest.approx(ctl.ankle[0, 1, 0]) and out[0, roll] == pytest.approx(ctl.ankle[0, 1, 1])
    off = BalanceController([ref], geo, BalanceGains(step=None, swing_level=0.0), 0.005)
    for _ in range(200):
        off.step(i, np.array([0]), Sensors(R, np.zeros((1, 3)), ref.q[i][None], touch))
    assert np.abs(off.ankle[0, 1]).max() < 1e-12  # without the law the unloaded foot stays at 0
    big = BalanceController([ref], geo, BalanceGains(step=None, swing_level=1.0, swing_z=0.0), 0.005)
    for _ in range(200):  # a push-sized tilt: levelled only up to max_level
        big.step(i, np.array([0]), Sensors(_rot_x(0.1)[None], np.zeros((1, 3)), ref.q[i][None], touch))
    assert big.ankle[0, 1, 1] == pytest.approx(-0.01, abs=1e-6)


def test_new_gains_are_validated():
    with pytest.raises(InvalidParameter, match=r"^swing_z = -1 is out of range"):
        BalanceGains(swing_z=-1.0)
    with pytest.raises(InvalidParameter, match=r"^lift_leak = 0 s is out of range; expected 0 < lift_leak"):
        BalanceGains(lift_leak=0.0)
    with pytest.raises(InvalidParameter, match=r"^force_diff_stand = -1 is out of range"):
        BalanceGains(force_diff_stand=-1.0)


def test_standing_runs_are_the_long_double_supports():
    from zmpwalk.balance.controller import _standing

    sup = np.array([[0, 0, 0, 0, 1, 1, 0, 0, 2, 0, 0, 0]]).T  # runs of 4, 2 and 3 double-support samples
    assert _standing(sup, 3).ravel().tolist() == [True] * 4 + [False] * 5 + [True] * 3
    assert not _standing(sup, 5).any()


def test_force_difference_uses_the_standing_gain_only_while_standing(walk):
    """With ``force_diff_stand`` the force law integrates with that gain in the long double
    supports before and after the walk, and with ``force_diff`` in the walk's own."""
    robot, w, ref = walk
    geo = _geometry(robot)
    touch = np.zeros((1, 2, 4))
    touch[0, 0], touch[0, 1] = 10.0, 3.0  # the left foot overloaded
    walking_ds = np.flatnonzero((ref.support[1:] == 0) & (ref.support[:-1] != 0))[1] + 1
    for i, gain in ((40, 1e-4), (walking_ds, 1e-3)):
        got = []
        for g in (BalanceGains(force_diff=1e-3, force_diff_stand=1e-4, step=None),
                  BalanceGains(force_diff=gain, step=None)):
            ctl = BalanceController([ref], geo, g, 0.005)
            ctl.step(i, np.array([0]), Sensors(np.eye(3)[None], np.zeros((1, 3)), ref.q[i][None], touch))
            got.append(ctl.dz[0])
        assert got[0] == got[1] and got[0] != 0.0


def test_ankle_pitch_ds_sets_the_pitch_rate_only_with_both_feet_loaded(walk):
    """``ankle_pitch_ds`` is law 3's pitch gain where both soles carry load; in single support
    the pitch keeps ``ankle_pitch`` (one period of the integrator from rest: the offset is
    dt A_p err, linear in the gain)."""
    robot, w, ref = walk
    geo = _geometry(robot)

    def first_offsets(i, touch, **kw):
        kw.setdefault("ankle_pitch_calm", None)  # no schedule: the gains as named
        ctl = BalanceController([ref], geo, BalanceGains(step=None, **kw), 0.005)
        ctl.step(i, np.array([0]), Sensors(np.eye(3)[None], np.zeros((1, 3)), ref.q[i][None], touch))
        return ctl.ankle[0, :, 0]

    ss = np.flatnonzero(ref.support == 1)[5]
    heel = np.zeros((1, 2, 4))
    heel[0, 0, 2:] = 25.0  # single support, the CoP on the left heel
    both = np.zeros((1, 2, 4))
    both[0, :, 2:] = 12.5  # both soles loaded on their heels
    ds = 40
    for i, touch in ((ss, heel), (ds, both)):  # None: ankle_pitch everywhere, as before the field
        one = first_offsets(i, touch, ankle_pitch=1.0, ankle_pitch_ds=None)
        assert np.any(one != 0.0)
        assert np.array_equal(first_offsets(i, touch, ankle_pitch=1.0, ankle_pitch_ds=1.0), one)
        if i == ss:  # single support: ankle_pitch sets it, ankle_pitch_ds does not
            three = first_offsets(i, touch, ankle_pitch=3.0, ankle_pitch_ds=1.0)
            assert three[0] == pytest.approx(3.0 * one[0], rel=1e-12)
        else:  # both loaded: ankle_pitch_ds sets it
            assert np.array_equal(first_offsets(i, touch, ankle_pitch=3.0, ankle_pitch_ds=1.0), one)
            assert np.array_equal(first_offsets(i, touch, ankle_pitch=1.0, ankle_pitch_ds=0.0), np.zeros(2))
    with pytest.raises(InvalidParameter, match=r"^ankle_pitch_ds = -1 is out of range"):
        BalanceGains(ankle_pitch_ds=-1.0)


def test_ankle_pitch_calm_schedules_the_single_support_pitch_gain_on_the_held_dcm_error(walk):
    """``ankle_pitch_calm`` is law 3's pitch gain while the held DCM error is at most
    ``calm_error``, ``ankle_pitch`` from twice that, linear in between (one period of the
    integrator from rest: the offset is dt A err, so the half-way gain gives the mean offset);
    the held error decays with ``calm_hold`` and never drops below the current error."""
    robot, w, ref = walk
    geo = _geometry(robot)
    ss = np.flatnonzero(ref.support == 1)[5]
    heel = np.zeros((1, 2, 4))
    heel[0, 0, 2:] = 25.0  # single support, the CoP on the left heel
    sens = Sensors(np.eye(3)[None], np.zeros((1, 3)), ref.q[ss][None], heel)

    def first(**kw):
        kw.setdefault("ankle_pitch_calm", None)  # the plain law unless given
        ctl = BalanceController([ref], geo, BalanceGains(step=None, ankle_pitch=1.0, **kw), 0.005)
        ctl.step(ss, np.array([0]), sens)
        return ctl

    plain = first().ankle[0, 0, 0]
    calm = first(ankle_pitch_calm=5.0, calm_error=1.0)  # any error is calm
    assert calm.ankle[0, 0, 0] == pytest.approx(5.0 * plain, rel=1e-12) and plain != 0.0
    assert first(ankle_pitch_calm=5.0, calm_error=1e-9).ankle[0, 0, 0] == pytest.approx(plain, rel=1e-12)
    held = calm.e_hold[0]
    assert held > 0.0
    half = first(ankle_pitch_calm=5.0, calm_error=held / 1.5)  # 2 - 1.5: half-way
    assert half.ankle[0, 0, 0] == pytest.approx(3.0 * plain, rel=1e-9)
    # the roll and the other foot are not scheduled
    assert np.array_equal(calm.ankle[0, :, 1], first().ankle[0, :, 1])
    # hold: the next period's held error is max(|e|, held exp(-dt / T))
    calm.step(ss + 1, np.array([0]), sens)
    assert calm.e_hold[0] >= held * np.exp(-0.005 / 0.5) - 1e-15
    with pytest.raises(InvalidParameter, match=r"^ankle_pitch_calm = -1 is out of range"):
        BalanceGains(ankle_pitch_calm=-1.0)
    with pytest.raises(InvalidParameter, match=r"^calm_error = 0 m is out of range"):
        BalanceGains(calm_error=0.0)


def test_swing_clearance_ramp_and_its_leg_offset(walk):
    """Law 7's clearance: 0 in double support, rising linearly from the first swing sample and
    falling to the last (``clear_ramp`` samples each), 1 in between; with law 7's integrator at
    rest the swinging leg is raised by exactly ``swing_clear`` mid-swing (target and
    feed-forward together: the integrator sees no error from it)."""
    from zmpwalk.balance.controller import _swing_ramp

    sup = np.array([[0, 1, 1, 1, 1, 1, 1, 0, 0, 2, 2, 0]]).T
    r = _swing_ramp(sup, 2.0).ravel()
    assert r.tolist() == [0, 0.5, 1, 1, 1, 1, 0.5, 0, 0, 0.5, 0.5, 0]
    robot, w, ref = walk
    geo = _geometry(robot)
    ss = np.flatnonzero(ref.support == 1)
    mid = ss[len(ss) // 4]
    assert ref.support[mid - 10:mid + 10].tolist() == [1] * 20  # inside one swing
    ctl = BalanceController([ref], geo, BalanceGains(step=None, swing_clear=0.001), 0.005)
    base = BalanceController([ref], geo, BalanceGains(step=None, swing_clear=0.0), 0.005)
    f_t = ref.foot_t[mid][None]
    r_c = ctl._sample(mid, slice(0, 1))
    r_b = base._sample(mid, slice(0, 1))
    R = np.eye(3)[None]
    # measured height = the planned one: the plain law is at rest, the clearance raises the right
    # (swinging) leg by 1 mm, the integrator moving by dt K_h 1 mm
    lb = base._swing_lift(slice(0, 1), np.array([0]), r_b, R, f_t)
    lc = ctl._swing_lift(slice(0, 1), np.array([0]), r_c, R, f_t)
    rel = R[0, 2] @ (f_t[0, 0] - f_t[0, 1])
    planned = ref.feet[mid, 0, 2] - ref.feet[mid, 1, 2]
    expect_b = 0.005 * 10.0 * (rel - planned)  # the plain law's one step (planned vs linearised)
    assert lb[0, 1] == pytest.approx(expect_b, abs=1e-15) and lb[0, 0] == 0.0
    assert lc[0, 1] - lb[0, 1] == pytest.approx(0.001 + 0.005 * 10.0 * 0.001, rel=1e-9)
    assert lc[0, 0] == 0.0
    with pytest.raises(InvalidParameter, match=r"^swing_clear = -1 is out of range"):
        BalanceGains(swing_clear=-1.0)
