"""Closed-loop (or disturbed open-loop) walking episodes on the batched stepper.

:func:`simulate_feedback` runs prepared episodes of one robot and length through
:func:`zmpwalk.sim.stepper.run_batch`, one control period (5 ms, ``n_substeps`` physics steps: 8
at the default 0.625 ms) per call. Each period the :class:`~zmpwalk.balance.BalanceController` (``feedback=True``) reads the robot's own
sensors of the whole batch (IMU ``imu_quat`` and ``imu_gyro`` at the ``imu`` site, the hinge
encoders, the 8 touch zones) and returns joint-target offsets, added to the planned servo targets
with the servo's first-order hold and velocity feed-forward (:mod:`zmpwalk.sim.servo`): the offset
ramps from its previous to its new value over the period. Without feedback the planned inputs are
replayed in chunks of :data:`OPEN_LOOP_CHUNK` periods. Pushes (:class:`~zmpwalk.sim.disturbance.Push`)
enter as the torso's ``xfrc_applied``; per-episode model variants carry mass and friction errors.

Encoder readings are the hinge entries of the state at the start of the period; the IMU and touch
readings are one physics step older (the rollout's sensor timing); by default the touch zones
are read as their mean over the previous period's physics steps (``touch_average``). The feedback
starts with the planned walk (the keyframe prelude runs open loop). An episode leaves the batch when it falls
(after the prelude); its terms are then measured up to the fall.
"""

from __future__ import annotations

from collections.abc import Sequence

import mujoco
import numpy as np

from zmpwalk.balance import (
    BalanceController,
    BalanceGains,
    BalanceReference,
    Sensors,
    balance_reference,
    batch_rows,
    foot_geometry,
)
from zmpwalk.errors import InvalidParameter, SimulationError
from zmpwalk.gait.segments import smoothstep5
from zmpwalk.robot.sensor_names import GYRO_SENSOR, IMU_QUAT_SENSOR, TOUCH_SENSORS
from zmpwalk.sim.disturbance import Push, torso_body
from zmpwalk.sim.episode import (
    FALL_HEIGHT,
    EpisodeResult,
    PreparedEpisode,
    _failed,
    _initial_state,
    _measure,
)
from zmpwalk.sim.episode_cache import remember
from zmpwalk.sim.feedforward import planned_torques_of
from zmpwalk.sim.model import SimModel
from zmpwalk.sim.stepper import Observation, control_size, run_batch

#: Periods per rollout call without feedback (0.25 s).
OPEN_LOOP_CHUNK = 50


#: quat_to_matrix: entry (r, c) of R is base + 2 (q_a q_b + sign q_c q_d), flat indices into the
#: (4, 4) products of (w, x, y, z); base 1 with a minus (1 - 2 (...)) on the diagonal, else 0.
_QA = np.array([10, 6, 7, 6, 5, 11, 7, 11, 5])    # yy, xy, xz, xy, xx, yz, xz, yz, xx
_QB = np.array([15, 3, 2, 3, 15, 1, 2, 1, 10])    # zz, wz, wy, wz, zz, wx, wy, wx, yy
_QS = np.array([1.0, -1.0, 1.0, 1.0, 1.0, -1.0, -1.0, 1.0, 1.0])
_DIAG = np.array([0, 4, 8])
#: The products' weights: column c has 2 at _QA[c] and 2 _QS[c] at _QB[c], zeros elsewhere.
_W = np.zeros((16, 9))
_W[_QA, np.arange(9)] = 2.0
_W[_QB, np.arange(9)] = 2.0 * _QS


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrices (b, 3, 3) of unit quaternions (b, 4) ``(w, x, y, z)``.

    ``R = [[1 - 2(y^2 + z^2), 2(xy - wz), 2(xz + wy)], [2(xy + wz), 1 - 2(x^2 + z^2), 2(yz - wx)],
    [2(xz - wy), 2(yz + wx), 1 - 2(x^2 + y^2)]]``, every entry from one product table and one
    matrix product with two nonzero weights +-2 per entry: ``2 a +- 2 b`` rounds as
    ``2 (a +- b)`` (power-of-two weights are exact, the zero weights add exact zeros), so the
    entries equal the formula's in any summation order (tests/sim/test_feedback.py; an entry that
    is exactly zero may come out as +0 where the formula gives -0).
    """
    q = np.asarray(q, float)
    P = (q[..., :, None] * q[..., None, :]).reshape(-1, 16)
    R = P @ _W
    R[:, _DIAG] = 1.0 - R[:, _DIAG]
    # C order as np.stack gives: the einsums downstream round by memory layout
    return R.reshape(q.shape[:-1] + (3, 3))


class SensorReader:
    """Reads :class:`~zmpwalk.balance.Sensors` from state and sensordata rows of a batch."""

    def __init__(self, sm: SimModel) -> None:
        self.quat = slice(sm.sensor[IMU_QUAT_SENSOR][0], sm.sensor[IMU_QUAT_SENSOR][0] + 4)
        self.gyro = slice(sm.sensor[GYRO_SENSOR][0], sm.sensor[GYRO_SENSOR][0] + 3)
        self.touch = np.array([[sm.sensor[n][0] for n in TOUCH_SENSORS[s]] for s in ("left", "right")])
        self.hinges = slice(1 + 7, 1 + sm.model.nq)  # state = [time, qpos (free joint first), ...]

    def __call__(self, state: np.ndarray, sens: np.ndarray) -> Sensors:
        return Sensors(R=quat_to_matrix(sens[:, self.quat]), gyro=sens[:, self.gyro],
                       q=state[:, self.hinges], touch=sens[:, self.touch])


#: Balance references per prepared episode, by object id; an entry leaves with its episode
#: (:func:`zmpwalk.sim.episode_cache.remember`), so an id is never reused while its entry is here.
_REFERENCES: dict[int, BalanceReference] = {}


def reference_of(p: PreparedEpisode, com_shift: bool = False, stepping: bool = False,
                 heading: bool = False) -> BalanceReference:
    """The :func:`~zmpwalk.balance.balance_reference` of a prepared episode, computed once per
    episode object (a batch of pushed copies, a push sweep over several calls and repeated runs
    of one walk share it); ``com_shift``, ``stepping`` and ``heading`` as there (a cached
    reference without a part asked for is rebuilt with it, keeping the parts it had)."""
    cached = _REFERENCES.get(id(p))
    if (cached is None or (com_shift and cached.dq_dcom is None) or (stepping and cached.step is None)
            or (heading and cached.dq_dyaw is None)):
        if cached is not None:
            com_shift, stepping = com_shift or cached.dq_dcom is not None, stepping or cached.step is not None
            heading = heading or cached.dq_dyaw is not None
        cached = remember(_REFERENCES, p, balance_reference(
            p.sm.robot, p.plan, p.targets.q, p.targets.p_world_torso, com_shift, stepping, heading))
    return cached


def _push_table(pushes: Sequence[Sequence[Push]], p0: int, sim_dt: float):
    """Per-episode push windows as (episode, first step, end step, force) rows."""
    rows = []
    for b, ps in enumerate(pushes):
        for p in ps:
            eps = 1e-9
            first = p0 + int(np.ceil(p.t / sim_dt - eps))
            end = p0 + int(np.ceil((p.t + p.duration) / sim_dt - eps))
            rows.append((b, first, end, np.array(p.force)))
    return rows


def deflection_input(p: PreparedEpisode, share: float) -> np.ndarray:
    """(T, U) physics-rate servo input offsets [rad] of law 9: ``share`` times the planned
    torques over the servo stiffness, ``share tau* / kp`` (:mod:`zmpwalk.sim.feedforward`), at
    each walk sample's physics step, linear in between, faded in over the prelude as the
    prelude's targets are (quintic smoothstep) and held after the walk."""
    sm, K = p.sm, p.sm.n_substeps
    ff = share * planned_torques_of(p) / sm.kp  # (N, U)
    n_tot = p.servo.u.shape[0] // K
    e = smoothstep5(np.linspace(0.0, 1.0, p.n_pre, endpoint=False))[0][:, None]
    samples = np.empty((n_tot + 1, ff.shape[1]))
    samples[:p.n_pre] = e * ff[0]
    n = min(len(ff), n_tot - p.n_pre)
    samples[p.n_pre:p.n_pre + n] = ff[:n]
    samples[p.n_pre + n:] = ff[n - 1]
    frac = (np.arange(K) / K)[None, :, None]
    out = samples[:-1, None] + frac * (samples[1:] - samples[:-1])[:, None]
    return out.reshape(n_tot * K, -1)


def touch_columns(sm: SimModel) -> np.ndarray:
    """The sensordata columns of the touch zones of both soles."""
    return np.array([sm.sensor[n][0] for s in ("left", "right") for n in TOUCH_SENSORS[s]])


def simulate_feedback(prepared: Sequence[PreparedEpisode], *, feedback: bool = True,
                      gains: BalanceGains | None = None,
                      pushes: Sequence[Sequence[Push]] | None = None,
                      models: Sequence[mujoco.MjModel] | None = None, nthread: int = 1,
                      record: bool = False, until_s: float | None = None,
                      touch_average: bool = True) -> list[EpisodeResult]:
    """Simulate episodes of one robot and length with (or without) balance feedback.

    Args:
        prepared: episodes with equal robot and input length.
        feedback: run the balance controller (else replay the planned inputs).
        gains: controller gains (default :class:`BalanceGains`).
        pushes: per-episode pushes (times from the start of the walk).
        models: per-episode model variants (same sizes); default the robot's model.
        nthread: rollout threads (results do not depend on it). record: keep trajectories.
        until_s: stop every episode this long after the start of the walk [s] (default: the
            whole walk); its terms then cover the walk up to there.
        touch_average: the controller reads each touch zone as its mean over the last control
            period instead of the last physics step (issue 12: a single physics step carries
            the contact's step-dependent chatter; averaged, the closed-loop energy agrees with
            a 4x finer step within 2 % where the last-step reading gave 2.40 %). On by default,
            as a filtered force sensor reads.
    """
    if not prepared:
        return []
    sm = prepared[0].sm
    if any(p.sm is not sm or p.servo.u.shape != prepared[0].servo.u.shape for p in prepared):
        raise InvalidParameter("simulate_feedback() needs episodes of one robot and one length")
    B, m = len(prepared), sm.model
    pushes = [()] * B if pushes is None else [tuple(p) for p in pushes]
    models = [m] * B if models is None else list(models)
    if len(pushes) != B or len(models) != B:
        raise InvalidParameter(f"{len(pushes)} push lists and {len(models)} models for {B} "
                               "episodes; expected one each")
    K, n_pre = sm.n_substeps, prepared[0].n_pre
    p0 = n_pre * K
    u = np.stack([p.servo.u for p in prepared])  # (B, T, U)
    n_periods = u.shape[1] // K
    gains = gains or BalanceGains()
    if feedback and gains.feedforward > 0.0:  # 9. the planned torques' servo deflection
        u += np.stack([deflection_input(p, gains.feedforward) for p in prepared])
    if until_s is not None:
        n_periods = min(n_periods, n_pre + max(1, int(np.ceil(until_s / sm.ctrl_dt - 1e-9))))
    nu, nc = m.nu, control_size(m)
    force_cols = slice(nu + 6 * torso_body(sm), nu + 6 * torso_body(sm) + 3)
    table = _push_table(pushes, p0, sm.sim_dt)
    ratio = (sm.kv / sm.kp)[None, None, :]
    act_cols = [sm.robot.tree.joint(j) for j in sm.robot.constants.ACTUATOR_JOINTS.values()]
    frac = (np.arange(K) / K)[None, :, None]
    if feedback:
        refs = [reference_of(p, gains.max_shift > 0.0, gains.step is not None, gains.heading > 0.0)
                for p in prepared]
        ctl = BalanceController(refs, foot_geometry(sm.robot), gains, sm.ctrl_dt)
        read = SensorReader(sm)
        n_walk = refs[0].q.shape[0]
    offset = np.zeros((B, nu))
    # control periods in which some push acts (the per-row loop below runs only in those)
    push_periods = {k for _, first, end, _ in table for k in range(first // K, (end - 1) // K + 1)}

    def controller(obs: Observation, n: int) -> np.ndarray:
        a, i0 = obs.active, obs.period * K
        rows = batch_rows(a)
        out = np.zeros((len(a), n * K, nc))
        planned = u[rows, i0:i0 + n * K]
        j = obs.period - n_pre
        if feedback and 0 <= j < n_walk:
            new = ctl.step(j, a, read(obs.state, obs.sensordata))[:, act_cols]
            old = offset[rows]
            d = new - old
            out[..., :nu] = planned + (old[:, None] + frac * d[:, None] + ratio * (d / sm.ctrl_dt)[:, None])
            offset[rows] = new
        elif feedback:
            out[..., :nu] = planned + offset[rows][:, None]
        else:
            out[..., :nu] = planned
        if push_periods and not push_periods.isdisjoint(range(obs.period, obs.period + n)):
            pos = {int(b): r for r, b in enumerate(a)}
            for b, first, end, f in table:
                r = pos.get(b)
                lo, hi = max(first, i0), min(end, i0 + n * K)
                if r is not None and lo < hi:
                    out[r, lo - i0:hi - i0, force_cols] += f
        return out

    t_walk = p0 * sm.sim_dt
    # fallen: the torso's up axis below 0.6 (z of torso_zaxis) or its height below FALL_HEIGHT
    fall_cols = np.array([sm.sensor["torso_zaxis"][0] + 2, sm.sensor["torso_pos"][0] + 2])
    fall_below = np.array([0.6, FALL_HEIGHT])

    def stop(state: np.ndarray, sens: np.ndarray) -> np.ndarray:
        # the batch shares one clock (lockstep from the same start): the time of row 0 is everyone's
        walking = state[0, :, 0] > t_walk
        if not walking[-1]:  # still in the prelude
            return np.zeros(len(state), bool)
        low = sens[..., fall_cols] < fall_below  # (b, steps, 2)
        if walking[0]:  # the whole call after the prelude
            return low.any(axis=(1, 2))
        return (walking[:, None] & low).any(axis=(1, 2))

    init = np.repeat(_initial_state(prepared[0].spec.robot)[None], B, axis=0)
    try:
        tr = run_batch(models, init, controller, n_periods, K, nthread=nthread,
                       chunk_periods=1 if feedback else OPEN_LOOP_CHUNK, stop=stop,
                       mean_columns=touch_columns(sm) if touch_average and feedback else None)
    except SimulationError as exc:
        return [_failed(p.spec, exc) for p in prepared]
    out = []
    for b, p in enumerate(prepared):
        n = int(tr.n_steps[b])
        res = _measure(p, tr.state[b, :n], tr.sensordata[b, :n], record)
        if res.status == "ok":
            res.terms["feedback"] = bool(feedback)
            res.terms["pushes"] = [q.as_dict() for q in pushes[b]]
            if feedback and ctl.stepper is not None:  # capture-point stepping (balance law 6)
                res.terms["capture_steps"] = int(ctl.stepper.adjusted[b])
                res.terms["max_step_offset_m"] = float(ctl.stepper.max_offset[b])
        out.append(res)
    return out
