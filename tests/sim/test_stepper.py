"""Batched stepping: chunked rollouts equal one rollout, any thread count, early exit, pushes."""

import mujoco
import numpy as np
import pytest
from mujoco import rollout

from zmpwalk.errors import InvalidParameter
from zmpwalk.sim.episode import EpisodeSpec, _initial_state, prepare
from zmpwalk.sim.model import load_sim_model
from zmpwalk.sim.stepper import CONTROL_SPEC, fall_stop, open_loop, pack_controls, run_batch


@pytest.fixture(scope="module")
def batch():
    """Three 4 s open-loop walks of nao-v5 (inputs of 4.5 s with the prelude), the quintic gait's:
    the bounds below were measured on them; with the default motor-safe gait's walks the
    per-period warm-start restart ends 1.6e-15 m apart in qpos with euler 0.625 ms (3.8e-4 m with
    implicitfast 1.25 ms; measured; chunk_periods=10**6 stays bit-identical to one rollout there
    too)."""
    ps = [prepare(EpisodeSpec("nao-v5", L, T, duration=4.0, motor_safe=False))
          for L, T in ((0.06, 0.6), (0.10, 0.8), (0.06, 0.8))]
    sm = ps[0].sm
    u = np.stack([p.servo.u for p in ps])
    init = np.repeat(_initial_state("nao-v5")[None], len(ps), axis=0)
    return sm, pack_controls(sm.model, u), init


def test_chunked_stepping_equals_one_rollout(batch):
    sm, c, init = batch
    K = sm.n_substeps
    ref, ref_sens = rollout.rollout(sm.model, mujoco.MjData(sm.model), init, c, control_spec=CONTROL_SPEC)
    whole = run_batch(sm.model, init, open_loop(c, K), c.shape[1] // K, K, chunk_periods=10**6)
    assert np.array_equal(whole.state, ref) and np.array_equal(whole.sensordata, ref_sens)
    per = run_batch(sm.model, init, open_loop(c, K), c.shape[1] // K, K, chunk_periods=1)
    # a new call restarts the constraint solver's warm start from zero (as mujoco.rollout does);
    # the solver converges to its tolerance either way: measured 1.7e-7 in qpos, 2.8e-4 in qvel
    # (euler 0.625 ms; 2.7e-9 / 9.8e-7 with implicitfast 1.25 ms)
    nq, nv = sm.model.nq, sm.model.nv
    assert np.abs(per.state[..., 1:1 + nq] - ref[..., 1:1 + nq]).max() < 1e-6
    assert np.abs(per.state[..., 1 + nq:1 + nq + nv] - ref[..., 1 + nq:1 + nq + nv]).max() < 1e-3
    assert (per.n_steps == c.shape[1]).all() and not per.stopped.any()


def test_results_do_not_depend_on_the_thread_count(batch):
    sm, c, init = batch
    K = sm.n_substeps
    a, b = (run_batch(sm.model, init, open_loop(c, K), 100, K, nthread=n, chunk_periods=3) for n in (1, 2))
    assert np.array_equal(a.state, b.state) and np.array_equal(a.sensordata, b.sensordata)


def test_early_exit_leaves_the_batch(batch):
    sm, c, init = batch
    K = sm.n_substeps
    seen = []

    def controller(obs, n):
        seen.append(obs.active.copy())
        return open_loop(c, K)(obs, n)

    def stop(state, sens):  # the second episode "falls" after its 20th period
        return np.array([len(seen) >= 20 and i == 1 for i in seen[-1]])

    tr = run_batch(sm.model, init, controller, 50, K, stop=stop)
    assert list(seen[20]) == [0, 2] and tr.n_steps.tolist() == [50 * K, 20 * K, 50 * K]
    assert tr.stopped.tolist() == [False, True, False]
    assert np.isnan(tr.state[1, 20 * K:]).all() and np.isfinite(tr.state[1, :20 * K]).all()
    # the others are untouched by the exit
    full = run_batch(sm.model, init, open_loop(c, K), 50, K)
    assert np.array_equal(tr.state[[0, 2]], full.state[[0, 2]])


def test_fall_stop_reads_the_torso_sensors():
    sm = load_sim_model("nao-v5")
    stop = fall_stop(sm.sensor)
    sens = np.zeros((2, 3, sm.model.nsensordata))
    za, pz = sm.sensor["torso_zaxis"][0] + 2, sm.sensor["torso_pos"][0] + 2
    sens[..., za], sens[..., pz] = 1.0, 0.3
    sens[1, 2, za] = 0.5  # tipped over at the last step
    assert stop(None, sens).tolist() == [False, True]


def test_a_push_in_the_controls_moves_the_torso(batch):
    sm, c, init = batch
    K = sm.n_substeps
    torso = mujoco.mj_name2id(sm.model, mujoco.mjtObj.mjOBJ_BODY, sm.robot.constants.ROOT_BODY)
    xfrc = np.zeros((c.shape[1], sm.model.nbody, 6))
    n = round(0.05 / sm.sim_dt)  # 20 N sideways for 0.05 s (1 N s) at any physics step
    xfrc[:n, torso, 1] = 20.0
    pushed = c.copy()
    pushed[0] = pack_controls(sm.model, c[0, :, :sm.model.nu], xfrc)
    a = run_batch(sm.model, init[:1], open_loop(c[:1], K), 20, K)
    b = run_batch(sm.model, init[:1], open_loop(pushed[:1], K), 20, K)
    i = sm.sensor["torso_pos"][0] + 1
    dy = b.sensordata[0, -1, i] - a.sensordata[0, -1, i]
    # ~1 N s on 5.3 kg: ~0.19 m/s for 0.1 s, the feet hold part of it back (measured 3.1 mm with
    # euler 0.625 ms, 3.2 mm with implicitfast 1.25 ms)
    assert dy > 1e-3


def test_bad_controller_shape_is_named(batch):
    sm, c, init = batch
    with pytest.raises(InvalidParameter, match=rf"^controller returned shape \(3, 4, 5\); expected \(3, {sm.n_substeps}, "):
        run_batch(sm.model, init, lambda obs, n: np.zeros((3, 4, 5)), 2, sm.n_substeps)
    with pytest.raises(InvalidParameter, match=r"^2 models for 3 episodes; expected one or 3$"):
        run_batch([sm.model] * 2, init, open_loop(c, 5), 2, 5)


def test_mean_columns_show_the_controller_the_period_mean(batch):
    # issue 12's touch averaging: the chosen columns are the mean over the previous call's
    # physics steps, the others the last step's; the physics (the trace) is untouched.
    sm, c, init = batch
    K = sm.n_substeps
    cols = np.array([sm.sensor["torso_pos"][0] + 2, sm.sensor["torso_zaxis"][0] + 2])
    seen = []

    def controller(obs, n):
        seen.append(obs.sensordata.copy())
        return open_loop(c, K)(obs, n)

    plain = run_batch(sm.model, init, open_loop(c, K), 30, K)
    tr = run_batch(sm.model, init, controller, 30, K, mean_columns=cols)
    assert np.array_equal(tr.state, plain.state) and np.array_equal(tr.sensordata, plain.sensordata)
    for k in (1, 10, 29):
        prev = tr.sensordata[:, (k - 1) * K:k * K]
        assert np.allclose(seen[k][:, cols], prev[:, :, cols].mean(axis=1), rtol=0, atol=1e-15)
        rest = np.setdiff1d(np.arange(sm.model.nsensordata), cols)
        assert np.array_equal(seen[k][:, rest], prev[:, -1, rest])
