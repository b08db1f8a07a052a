"""balance.reference: the references' finite-difference IK solves the planned foot poses and may
step past a joint range (issue 11, Part B).

Two ways ``balance_reference`` used to raise or mislead, measured before the fix:
* it solved the derivative IK with flat feet, so with toe-off / heel-strike the leg Jacobian
  ``dq_dfoot = (q(flat, +1 mm) - q(pitched)) / 1 mm`` reached 209 rad/m on pitched samples of
  nao-v5 0.10 m / 0.6 s (flat samples: 18.5 rad/m), and at nao-v5 0.18 m / 0.6 s with a 0.25 rad
  toe-off the flat-foot solve left the ankle range (``--feedback on`` exited);
* the +1 mm solves checked the joint ranges, so a plan 0.1 mrad inside a range raised
  (nao-rcss3d 0.14 m / 0.4 s at 0.2381 m, the motor-safe gait: LAnklePitch -1.30912 rad vs -1.309
  at sample 1726; measured on main 6c99cee before the fix).
"""

import numpy as np
import pytest

from zmpwalk.balance.reference import balance_reference
from zmpwalk.robot import get_robot
from zmpwalk.robot.ik import JointLimitError
from zmpwalk.robot.whole_body import solve_legs
from zmpwalk.walking import WalkSpec, prepare_walk


def test_pitched_feet_give_the_same_size_of_jacobian_as_flat_feet():
    spec = WalkSpec("nao-v5", 0.10, 0.6, height=(0.25, 0, 0, 0, 0), duration=4.0, foot_roll=True,
                    multibody=False)
    p = prepare_walk(spec)
    ref = balance_reference(get_robot("nao-v5"), p.plan, p.targets.q, p.targets.p_world_torso,
                            com_shift=False)
    s = p.plan.samples()
    pitched = (np.abs(s.left_pitch) > 1e-6) | (np.abs(s.right_pitch) > 1e-6)
    size = np.abs(ref.dq_dfoot).max(axis=(1, 2))
    assert pitched.sum() > 100  # toe-off and heel-strike samples exist
    # measured 18.66 vs 18.50 rad/m (flat-foot solves: 209 vs 18.5)
    assert size[pitched].max() < 1.5 * size[~pitched].max()


def test_solve_legs_can_return_angles_past_a_range():
    robot = get_robot("nao-rcss3d")
    torso = np.array([[0.0, 0.0, 0.20]])  # a deep crouch, feet ahead: legs past their ranges
    feet = dict(p_world_lfoot=[[0.08, 0.055, 0.0]], R_world_lfoot=np.eye(3),
                p_world_rfoot=[[0.08, -0.055, 0.0]], R_world_rfoot=np.eye(3))
    with pytest.raises(JointLimitError):
        solve_legs(robot, torso, np.eye(3), **feet)
    q = solve_legs(robot, torso, np.eye(3), **feet, check_limits=False).q
    assert np.all(np.isfinite(q))
    beyond = [np.any((q[:, leg.joint_index] < leg.lower - 1e-9) | (q[:, leg.joint_index] > leg.upper + 1e-9))
              for leg in robot.legs.values()]
    assert any(beyond)  # the exact solution, not clipped into the ranges


def test_a_plan_at_the_ankle_limit_gets_its_references():
    spec = WalkSpec("nao-rcss3d", 0.14, 0.4, height=(0.2380809124025296, 0, 0, 0, 0), motor_safe=True)
    p = prepare_walk(spec)
    ref = balance_reference(get_robot("nao-rcss3d"), p.plan, p.targets.q, p.targets.p_world_torso,
                            com_shift=False)
    assert np.all(np.isfinite(ref.dq_dfoot))
