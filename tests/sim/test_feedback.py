"""Closed-loop episodes: feedback holds a push the open-loop walk falls from, tracks the ZMP
closer, and gives identical numbers on any thread count."""

import numpy as np
import pytest

from zmpwalk.balance import BalanceGains
from zmpwalk.errors import InvalidParameter
from zmpwalk.sim import feedback
from zmpwalk.sim.disturbance import Push
from zmpwalk.sim.episode import prepare
from zmpwalk.sim.feedback import quat_to_matrix, reference_of, simulate_feedback
from zmpwalk.walking import WalkSpec
from zmpwalk.walking.swing_choice import preset_fields

#: nao-v5 0.10 m / 0.6 s for 5 s at the 10 s walk's reach-rule height (0.2625 m).
SPEC = WalkSpec("nao-v5", 0.10, 0.6, height=(0.2625, 0.0, 0.0, 0.0, 0.0), duration=5.0)


@pytest.fixture(scope="module")
def walk():
    return prepare(SPEC)


def _push_time(p) -> float:
    """Phase 5/8 of the first gait cycle after 2 s: the open-loop walk's weak phase for a
    lateral push (measured: it falls at this phase only, of 8)."""
    first = [f.t_land for f in p.plan.footsteps if f.t_land >= 2.0][0]
    return first + 5 * 2 * p.spec.step_period / 8


def test_feedback_holds_a_push_that_topples_the_open_loop_walk(walk):
    push = [[Push(_push_time(walk), (0.0, -20.0, 0.0), 0.05)]]  # 1 N s sideways
    off = simulate_feedback([walk], feedback=False, pushes=push)[0]
    on = simulate_feedback([walk], feedback=True, pushes=push)[0]
    assert off.terms["fallen"] and not on.terms["fallen"]
    assert off.terms["time_to_fall_s"] < SPEC.duration  # measured up to the fall (early exit)
    assert on.terms["pushes"] == [push[0][0].as_dict()] and on.terms["feedback"] is True


def test_feedback_tracks_the_zmp_closer_and_numbers_do_not_depend_on_threads(walk):
    off = simulate_feedback([walk], feedback=False)[0]
    on1 = simulate_feedback([walk, walk], feedback=True, nthread=1)
    on2 = simulate_feedback([walk, walk], feedback=True, nthread=2)
    assert on1[0].terms == on1[1].terms == on2[0].terms == on2[1].terms  # bitwise equal
    # measured 17.6 -> 5.7 mm RMS and 0.972 -> 1.000 of single support inside the sole (euler
    # 0.625 ms with the touch averaging; the comment said 21.4 -> 13.8 mm, 0.933 -> 0.984 before)
    assert on1[0].terms["zmp_rms_error_m"] < 0.8 * off.terms["zmp_rms_error_m"]
    assert on1[0].terms["cop_in_support_ss"] > off.terms["cop_in_support_ss"]
    assert not on1[0].terms["fallen"]


def test_quaternions_become_rotations():
    q = np.array([[np.cos(0.3), 0.0, np.sin(0.3), 0.0]])  # 0.6 rad about y
    R = quat_to_matrix(q)[0]
    assert np.allclose(R, [[np.cos(0.6), 0, np.sin(0.6)], [0, 1, 0], [-np.sin(0.6), 0, np.cos(0.6)]])
    # the batch form equals the textbook entries bit for bit and is C-ordered (the controller's
    # einsums round by memory layout)
    rng = np.random.default_rng(0)
    q = rng.normal(size=(7, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    ref = np.stack([np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
                    np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
                    np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1)], -2)
    R = quat_to_matrix(q)
    assert np.array_equal(R, ref) and R.flags.c_contiguous


def test_references_are_built_once_per_episode_and_leave_with_it():
    import gc

    p = prepare(WalkSpec("nao-v5", 0.06, 0.6, duration=4.0))
    lean = reference_of(p)
    assert reference_of(p) is lean and lean.dq_dcom is None
    full = reference_of(p, com_shift=True)  # the CoM-shift law needs dq_dcom: rebuilt once
    assert full.dq_dcom is not None and reference_of(p) is full
    key = id(p)
    del p
    gc.collect()
    assert key not in feedback._REFERENCES


def test_mismatched_inputs_are_named(walk):
    with pytest.raises(InvalidParameter, match=r"^2 push lists and 1 models for 1 episodes; expected one each$"):
        simulate_feedback([walk], pushes=[(), ()])


def test_capture_stepping_holds_a_lateral_push_the_ankles_cannot():
    """nao-rcss3d 0.10 m / 0.8 s, 5 s walk at a fixed 274.8 mm (the quintic gait's baseline height;
    the motor-safe gait's is 275.1 mm): 1.4 N s to the right 0.2 s into the left single support
    (towards the swinging foot). Measured (euler 0.625 ms, as before): the ankle laws alone fall (since the swing-foot laws 7/8
    they held 1.0 N s here and fell at 1.2; with the heading law 10 they hold 1.2 and fall at 1.4 to
    2.0); with the capture-point stepping the right foot lands further out (up to the reach limit)
    and the walk stays up (1.2 to 2.0 N s)."""
    p = prepare(WalkSpec("nao-rcss3d", 0.10, 0.8, height=(0.2748, 0.0, 0.0, 0.0, 0.0), duration=5.0))
    t = [f.t_land for f in p.plan.footsteps if f.t_land >= 2.0][0] + 0.2
    push = [[Push(t, (0.0, -28.0, 0.0), 0.05)]]
    ankles = simulate_feedback([p], gains=BalanceGains(step=None), pushes=push, until_s=t + 2.0)[0]
    stepping = simulate_feedback([p], pushes=push, until_s=t + 2.0)[0]
    assert ankles.terms["fallen"] and "capture_steps" not in ankles.terms
    assert not stepping.terms["fallen"] and stepping.terms["capture_steps"] >= 1
    assert 0.03 < stepping.terms["max_step_offset_m"] <= np.hypot(0.05, 0.05) + 1e-9  # in the reach box


def test_a_stepping_episode_and_an_idle_one_share_a_batch_on_any_thread_count():
    """Law 6 runs in full only for the episodes it acts on (zmpwalk.balance.capture): in a batch
    of a pushed walk (the capture step of the test above) and an unpushed one, each episode's
    terms equal those of running it alone, on 1 and 2 threads, bit for bit."""
    p = prepare(WalkSpec("nao-rcss3d", 0.10, 0.8, height=(0.2748, 0.0, 0.0, 0.0, 0.0), duration=5.0))
    t = [f.t_land for f in p.plan.footsteps if f.t_land >= 2.0][0] + 0.2
    push = (Push(t, (0.0, -20.0, 0.0), 0.05),)
    until = t + 1.0
    alone = [simulate_feedback([p], pushes=[ps], until_s=until)[0] for ps in (push, ())]
    assert alone[0].terms["capture_steps"] >= 1 and alone[1].terms["capture_steps"] == 0
    for nthread in (1, 2):
        both = simulate_feedback([p, p], pushes=[push, ()], until_s=until, nthread=nthread)
        assert [r.terms for r in both] == [r.terms for r in alone]


def test_touch_average_is_the_default_and_deterministic():
    from zmpwalk.sim.episode import prepare
    from zmpwalk.sim.feedback import simulate_feedback
    from zmpwalk.walking import WalkSpec

    p = prepare(WalkSpec("nao-rcss3d", 0.06, 0.4, duration=3.0))
    default, = simulate_feedback([p])
    avg, = simulate_feedback([p], touch_average=True)
    last1, = simulate_feedback([p], touch_average=False)
    last2, = simulate_feedback([p], touch_average=False)
    assert default.terms == avg.terms and last1.terms == last2.terms
    assert last1.status == "ok" and not last1.terms["fallen"]
    assert avg.terms["sum_tau2"] != last1.terms["sum_tau2"]  # the controller saw other readings


def test_heading_law_keeps_the_fast_walk_on_its_planned_line():
    """nao-v5 0.18 m / 0.4 s with the flat-footed ``low`` swing (this cell's default before it took
    ``toe``), 10 s at a fixed 230.7 mm (its baseline height then): each stance foot turns
    on the floor by about +-0.5 deg (balance law 10's docstring), and without law 10 the walk's
    heading drifts to -3.0 deg and the torso ends 66 mm right of the planned CoM, the CoP error
    38.1 mm RMS; with it (the default) the heading ends at -0.04 deg, the torso 8.5 mm off, the CoP
    error 15.4 mm. Bounds: half the drift's measured gap either way."""
    low = tuple(sorted(preset_fields("nao-v5", "low").items()))
    p = prepare(WalkSpec("nao-v5", 0.18, 0.4, duration=10.0, height=(0.2307, 0.0, 0.0, 0.0, 0.0),
                         multibody=True, gait_params=low))
    s = p.plan.samples()
    out = {}
    for heading in (1.0, 0.0):
        r = simulate_feedback([p], gains=BalanceGains(heading=heading), record=True)[0]
        assert not r.terms["fallen"]
        n = len(r.record.t)
        w, z = r.record.qpos_phys[-1, 3], r.record.qpos_phys[-1, 6]  # free joint quaternion
        out[heading] = (r.record.torso_pos[-1, 1] - s.com_pos[n - 1, 1], np.degrees(2 * np.arctan2(z, w)),
                        r.terms["zmp_rms_error_m"])
    (dy_on, yaw_on, rms_on), (dy_off, yaw_off, rms_off) = out[1.0], out[0.0]
    assert abs(yaw_on) < 0.5 and yaw_off < -1.5
    assert abs(dy_on) < 0.02 and dy_off < -0.04
    assert rms_on < 0.025 and rms_off > 0.03
