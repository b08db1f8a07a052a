"""Multi-body ZMP (robot.momentum) and its correction of a planned walk (walking.multibody)."""

from __future__ import annotations

import functools

import numpy as np
import pytest

from zmpwalk.gait import FourierHeight, plan_walk
from zmpwalk.robot import get_robot
from zmpwalk.robot.momentum import multibody_zmp, multibody_zmp_fast
from zmpwalk.robot.whole_body import jacobian_inverse, place_com
from zmpwalk.walking import joint_targets, robot_gait
from zmpwalk.walking.multibody import COM_TOLERANCE, correct_plan, plan_zmp, shifted_plan

ROBOTS = ("nao-v5", "nao-rcss3d")
HEIGHT = {"nao-v5": 0.245, "nao-rcss3d": 0.27}


@functools.cache
def _plan(name: str, step_length: float = 0.10, step_period: float = 0.4, duration: float = 4.0):
    r = get_robot(name)
    return r, plan_walk(robot_gait(r, step_length, step_period), FourierHeight.fixed(HEIGHT[name], step_period),
                        duration)


@pytest.mark.parametrize("name", ROBOTS)
def test_rigid_translation_gives_the_cart_table_zmp(name):
    """No limb motion (fixed joint angles, upright torso following a planned CoM): Ld = 0 and the
    whole-body ZMP is the cart-table ZMP of the CoM, ``c - c_z cdd / g``, to round-off."""
    r, plan = _plan(name)
    s = plan.samples()
    n = len(s.t)
    offset = place_com(r, s.com_pos[:1], s.left_pos[:1], np.eye(3), s.right_pos[:1], np.eye(3),
                       hip_yaw_pitch=np.zeros(1) if r.shared_hip_yaw_pitch else None, tol=1e-11)
    torso = s.com_pos + (offset.p_world_torso[0] - offset.p_world_com[0])
    mb = multibody_zmp(r.tree, np.repeat(offset.q, n, axis=0), torso, plan.params.dt)
    assert np.abs(mb.angmom_rate).max() < 1e-9
    np.testing.assert_allclose(mb.com, s.com_pos, atol=1e-12)
    cart = mb.com[:, :2] - mb.com[:, 2:3] * mb.com_acc[:, :2] / 9.81
    np.testing.assert_allclose(mb.zmp, cart, atol=1e-9)
    # and, the height being constant, the planner's own pendulum ZMP (the reference) inside
    inner = slice(1, -1)
    np.testing.assert_allclose(mb.zmp[inner], s.zmp[inner], atol=5e-3)  # differs only by the planner's re-solve spikes (a few mm)


@pytest.mark.parametrize("name", ROBOTS)
def test_correction_converges_strictly(name):
    """The planned whole-body ZMP misses the reference by centimetres; each iteration reduces the
    max error, and the result is within the 0.5 mm tolerance, with dc = 0 at both ends."""
    r, plan = _plan(name)
    c = correct_plan(r, plan)
    assert c.max_error[0] > 0.02  # m: the pendulum alone is centimetres off at 0.10 m / 0.4 s
    assert all(b < a for a, b in zip(c.max_error, c.max_error[1:], strict=False))
    assert all(b < a for a, b in zip(c.rms_error, c.rms_error[1:], strict=False))
    assert c.converged and c.max_error[-1] < 5e-4 and 2 <= c.iterations <= 4
    dc = c.plan.samples().com_pos - plan.samples().com_pos
    assert np.abs(dc[[0, -1]]).max() == 0.0 and np.abs(dc[:, 2]).max() == 0.0
    assert 1e-3 < np.abs(dc).max() < 0.01  # a few mm of CoM shift
    # the reported ZMP is the one of the returned targets
    np.testing.assert_array_equal(c.zmp_after, plan_zmp(r, c.plan, c.targets))
    e = np.linalg.norm(c.plan.samples().zmp - c.zmp_after, axis=1)[1:-1]
    assert e.max() == pytest.approx(c.max_error[-1], rel=1e-12)
    assert 1.1 < min(c.kappa) and max(c.kappa) < 1.4  # the taller response pendulum


def test_switched_off_is_todays_plan():
    """max_iter = 0 measures only: the same plan object and the targets of joint_targets."""
    r, plan = _plan("nao-v5")
    c = correct_plan(r, plan, max_iter=0)
    assert c.plan is plan and c.iterations == 0 and len(c.max_error) == 1
    np.testing.assert_array_equal(c.targets.q, joint_targets(r, plan, COM_TOLERANCE).q)
    same = shifted_plan(plan, np.zeros((len(plan.samples().t), 2))).samples()
    for f in ("com_pos", "com_vel", "com_acc", "zmp", "left_pos", "right_pos"):
        np.testing.assert_array_equal(getattr(same, f), getattr(plan.samples(), f))


def test_correction_is_deterministic():
    r, plan = _plan("nao-rcss3d")
    a, b = correct_plan(r, plan), correct_plan(r, plan)
    np.testing.assert_array_equal(a.targets.q, b.targets.q)
    assert a.max_error == b.max_error


def test_bad_tolerance_names_value_and_range():
    from zmpwalk.errors import InvalidParameter

    r, plan = _plan("nao-v5")
    with pytest.raises(InvalidParameter, match="tol"):
        correct_plan(r, plan, tol=-1.0)


@pytest.mark.parametrize("name", ROBOTS)
def test_fast_zmp_equals_the_general_one(name):
    """The correction's structure-of-arrays ZMP (multibody_zmp_fast) is multibody_zmp to round-off,
    on a planned walk (legs moving, head and arms held: the one-column shortcut) and with the arms
    and head swinging too (every body moving)."""
    r, plan = _plan(name)
    tg = joint_targets(r, plan, COM_TOLERANCE)
    dt = plan.params.dt
    swing = tg.q.copy()
    upper = np.setdiff1d(np.arange(swing.shape[1]), np.concatenate([leg.joint_index for leg in r.legs.values()]))
    swing[:, upper] += 0.2 * np.sin(2 * np.pi * tg.t[:, None] * (1.0 + np.arange(len(upper))) / 3.0)
    for q in (tg.q, swing):
        ref = multibody_zmp(r.tree, q, tg.p_world_torso, dt, angmom=False).zmp
        fast = multibody_zmp_fast(r.tree, q, tg.p_world_torso, dt)
        assert np.abs(ref).max() > 0.1
        np.testing.assert_allclose(fast, ref, rtol=0, atol=1e-11)  # m; the terms summed in another order


@pytest.mark.parametrize("name", ROBOTS)
def test_placement_from_a_torso_guess_is_the_same_to_tolerance(name):
    """place_com started from a nearby torso guess (the correction's warm start) converges to the
    same placement within its tolerance."""
    r, plan = _plan(name)
    cold = joint_targets(r, plan, COM_TOLERANCE)
    c = correct_plan(r, plan)
    moved = c.plan.samples().com_pos - plan.samples().com_pos
    guess = cold.p_world_torso + moved[:, :2] @ jacobian_inverse(r)[:, :2].T
    warm = joint_targets(r, c.plan, COM_TOLERANCE, p_torso_guess=guess)
    again = joint_targets(r, c.plan, COM_TOLERANCE)
    assert warm.com_residual < COM_TOLERANCE and again.com_residual < COM_TOLERANCE
    np.testing.assert_allclose(warm.p_world_torso, again.p_world_torso, rtol=0, atol=1e-7)  # ~ J^-1 * 2 tol
