"""Open-loop walking episodes in MuJoCo: joint targets -> servo inputs -> rollout -> measurements.

An episode (a :class:`zmpwalk.walking.WalkSpec`; :data:`EpisodeSpec` is its old name) starts
from the standing keyframe, moves the joint targets to the walk's initial posture in :data:`PRELUDE_DURATION` (quintic blend), then follows the planned
walk for ``duration`` seconds: it stands, shifts the ZMP, walks, stops with the feet together and
stands. The joint trajectory is open-loop, so it is computed up front and MuJoCo is stepped by
``mujoco.rollout`` without Python in the loop, several episodes per call and thread-parallel.

Layers (issue 14): the walk's description and its plan + joint targets are pure NumPy in
:mod:`zmpwalk.walking` (:class:`~zmpwalk.walking.WalkSpec`, :func:`~zmpwalk.walking.prepare_walk`,
which also resolves the fixed-height rule); this module only adds the servo inputs
(:func:`prepare_targets`), simulates (:func:`simulate`) and measures. :func:`prepare` and
:func:`prepare_plan` are the two ways in: a spec, or a custom plan (e.g. a changing speed).

Every measurement covers the planned walk (the prelude excluded): see :mod:`zmpwalk.sim.measure`
for the energy terms. ``distance_m`` is the torso's forward travel; ``commanded_distance_m`` the
planned travel of the feet midpoint; a fall is the torso up-vector's z below 0.6 or the torso
origin below :data:`FALL_HEIGHT`.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass, field

import mujoco
import numpy as np
from mujoco import rollout

from zmpwalk.errors import Infeasible, InvalidParameter, SimulationError, Unreachable, ZmpWalkError
from zmpwalk.gait import WalkPlan
from zmpwalk.gait.segments import smoothstep5
from zmpwalk.robot.sensor_names import TOUCH_SENSORS
from zmpwalk.sim import stepper
from zmpwalk.sim.cop_support import single_support_inside
from zmpwalk.sim.measure import centre_of_pressure_batch, detect_fall, energy_terms, rms
from zmpwalk.sim.model import SimModel, check_sim_dt, load_sim_model
from zmpwalk.sim.servo import ServoInput, servo_input
from zmpwalk.validate import check_range
from zmpwalk.walking import JointTargets, WalkSpec, prepare_walk, targets_for
from zmpwalk.walking.multibody import MultibodyCorrection
from zmpwalk.walking.speed import target_speed_report

#: Blend from the keyframe to the walk's first posture [s] (not measured).
PRELUDE_DURATION = 0.5
#: Torso origin below this height [m] counts as a fall (standing: ~0.33 m nao-v5, ~0.36 m rcss3d).
FALL_HEIGHT = 0.15
#: Total foot normal force below which the measured CoP is undefined [N].
COP_MIN_FORCE = 5.0
STATUSES = ("ok", "infeasible", "unreachable", "simulation_error")
#: Most episodes one :func:`simulate` call steps together, and most distinct walks
#: :func:`run_episodes` holds prepared at once. For memory: a 10 s walk at 8 physics steps per
#: control period holds ~27 MB (its state and sensor histories at the physics rate, 17 MB, and its
#: servo input, 3 MB, twice), so the 360-400 leave-one-out walks of a full ``reproduce``, one
#: ``run_episodes`` call, peaked at 10.2 GB. Results do not depend on it: every episode is stepped
#: from its own initial state, and the solver's warm start restarts with every rollout call.
SIM_BATCH = 16


#: The description of a walk moved to :class:`zmpwalk.walking.WalkSpec` (issue 14); this alias keeps
#: the old name working.
EpisodeSpec = WalkSpec


@dataclass(frozen=True)
class EpisodeRecord:
    """Trajectories of one episode at the control samples of the planned walk (N of them).

    Attributes:
        t: (N,) [s] from the start of the walk. plan: the planned walk. targets: IK targets.
        tau: (N, U) actuator torques [N m]. q: (N, U) actuated joint angles [rad].
        q_target: (N, U) servo targets [rad]. cop: (N, 2) measured CoP [m] (NaN in flight).
        torso_pos: (N, 3) [m]. com_z_planned: (N,) [m].
        qpos_phys: (T, nq) qpos at every physics step, prelude included (for video/inverse).
        qvel_phys: (T, nv). tau_phys: (T, U). sim_dt: physics step [s].
        correction: the plan's multi-body ZMP correction record (None when off).
    """

    t: np.ndarray
    plan: WalkPlan
    targets: JointTargets
    tau: np.ndarray
    q: np.ndarray
    q_target: np.ndarray
    cop: np.ndarray
    torso_pos: np.ndarray
    qpos_phys: np.ndarray
    qvel_phys: np.ndarray
    tau_phys: np.ndarray
    sim_dt: float
    n_prelude_steps: int
    correction: MultibodyCorrection | None = None


@dataclass(frozen=True)
class EpisodeResult:
    """Outcome of one episode: ``status`` in :data:`STATUSES`, a message, the named terms."""

    spec: WalkSpec
    status: str
    message: str = ""
    terms: dict = field(default_factory=dict)
    record: EpisodeRecord | None = None
    sim_dt: float | None = None  #: physics step it ran at [s] (None: it did not run)
    integrator: str | None = None  #: the integrator it ran with (None: it did not run)


@dataclass(frozen=True)
class PreparedEpisode:
    """Everything an episode needs before the physics: plan, IK targets, servo inputs.

    Attributes:
        spec: the episode's description (for a custom plan, any :class:`WalkSpec` naming the
            robot and duration; it is carried into the result).
        sm: the compiled model. plan: the planned walk. targets: IK targets.
        servo: physics-rate inputs, prelude included. n_pre: prelude length [control samples].
        correction: the multi-body ZMP correction's record (None when not applied).
    """

    spec: WalkSpec
    sm: SimModel
    plan: WalkPlan
    targets: JointTargets
    servo: ServoInput
    n_pre: int
    correction: MultibodyCorrection | None = None


@functools.lru_cache(maxsize=8)
def _initial_state(robot: str, sim_dt: float | None = None) -> np.ndarray:
    sm = load_sim_model(robot, sim_dt)
    d = mujoco.MjData(sm.model)
    d.qpos[:] = sm.key_qpos
    d.ctrl[:] = sm.key_ctrl
    mujoco.mj_forward(sm.model, d)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    s = np.empty(mujoco.mj_stateSize(sm.model, spec))
    mujoco.mj_getState(sm.model, d, s, spec)
    return s


def prepare_targets(spec: WalkSpec, plan: WalkPlan, targets: JointTargets,
                    correction: MultibodyCorrection | None = None,
                    sim_dt: float | None = None, integrator: str | None = None) -> PreparedEpisode:
    """Servo inputs (prelude from the keyframe included) for ``targets`` of ``plan``.

    ``sim_dt`` [s]: the physics step (default :func:`zmpwalk.sim.model.default_physics`'s:
    :data:`~zmpwalk.sim.model.SIM_DT` unless ``ZMPWALK_PHYSICS`` is set; a study option,
    e.g. for convergence checks); it must divide the 5 ms control period. ``integrator``: a name
    of :data:`zmpwalk.sim.model.INTEGRATORS` (default: :func:`~zmpwalk.sim.model.default_physics`'s;
    a study option too). The servo inputs do not depend on the integrator.
    """
    sm = load_sim_model(spec.robot, None if sim_dt is None else check_sim_dt(sim_dt),
                        integrator=integrator)
    n_pre = int(round(PRELUDE_DURATION / sm.ctrl_dt))
    e = smoothstep5(np.linspace(0.0, 1.0, n_pre, endpoint=False))[0][:, None]
    prelude = (1.0 - e) * sm.key_ctrl + e * targets.ctrl[0]
    servo = servo_input(np.vstack([prelude, targets.ctrl]), sm.ctrl_dt, sm.n_substeps, sm.kp,
                        sm.kv, sm.speed_limit)
    return PreparedEpisode(spec, sm, plan, targets, servo, n_pre, correction)


def prepare_plan(spec: WalkSpec, plan: WalkPlan, sim_dt: float | None = None,
                 integrator: str | None = None) -> PreparedEpisode:
    """Targets and servo inputs for any planned walk (e.g. one whose speed changes), multi-body
    corrected when ``spec.multibody`` (:func:`zmpwalk.walking.targets_for`); ``sim_dt`` and
    ``integrator`` as in :func:`prepare_targets`.

    Raises:
        Unreachable, Infeasible: from the whole-body IK.
    """
    walk = targets_for(load_sim_model(spec.robot).robot, plan, spec.multibody)
    return prepare_targets(spec, walk.plan, walk.targets, walk.correction, sim_dt, integrator)


def prepare(spec: WalkSpec, sim_dt: float | None = None,
            integrator: str | None = None) -> PreparedEpisode:
    """Plan, IK (:func:`zmpwalk.walking.prepare_walk`) and servo inputs of a constant-speed episode
    (raises Infeasible / Unreachable); ``sim_dt`` and ``integrator`` as in :func:`prepare_targets`."""
    walk = prepare_walk(spec)
    return prepare_targets(spec, walk.plan, walk.targets, walk.correction, sim_dt, integrator)


def _measure(p: PreparedEpisode, state: np.ndarray, sens: np.ndarray, record: bool) -> EpisodeResult:
    sm, m = p.sm, p.sm.model
    if not (np.isfinite(state).all() and np.isfinite(sens).all()):
        bad = int(np.argmax(~np.isfinite(state).all(axis=1)))
        return EpisodeResult(p.spec, "simulation_error",
                             f"non-finite simulation state at t = {bad * sm.sim_dt:.3f} s",
                             sim_dt=sm.sim_dt, integrator=sm.integrator)
    K = sm.n_substeps
    p0 = p.n_pre * K  # physics index of the walk's start (sensordata[i] is at time i * sim_dt)
    nq = m.nq
    qpos = np.vstack([_initial_state(p.spec.robot, sm.sim_dt)[None, 1:1 + nq], state[:-1, 1:1 + nq]])
    qvel = np.vstack([np.zeros((1, m.nv)), state[:-1, 1 + nq:1 + nq + m.nv]])
    tau = applied_torque(sm, sens[:, sm.torque_slice], qvel[:, sm.act_dof],
                         state[:, 1 + nq:1 + nq + m.nv][:, sm.act_dof])
    walk = slice(p0, None)
    t_phys = np.arange(len(sens)) * sm.sim_dt - p0 * sm.sim_dt
    up_z = sm.sensor_data(sens, "torso_zaxis")[:, 2]
    torso = sm.sensor_data(sens, "torso_pos")
    fallen, t_fall = detect_fall(t_phys[walk], up_z[walk], torso[walk, 2], 0.6, FALL_HEIGHT)
    t_fall = min(t_fall, p.spec.duration)
    distance = float(torso[-1, 0] - torso[p0, 0])
    energy = energy_terms(tau[walk], qvel[walk][:, sm.act_dof], sm.r_over_kt2, sm.sim_dt,
                          sm.ctrl_dt, sm.robot.total_mass, distance)
    s = p.plan.samples()
    commanded = float(0.5 * (s.left_pos[-1, 0] + s.right_pos[-1, 0])
                      - 0.5 * (s.left_pos[0, 0] + s.right_pos[0, 0]))
    idx = p0 + np.arange(len(s.t)) * K
    idx = idx[idx < len(sens)]
    cop, cop_fsr = _cop_readings(sm, sens, idx)
    n = len(idx)
    standing = s.t[:n] < t_fall if fallen else np.ones(n, bool)  # the CoP of a fallen robot is not a walk's
    zmp_err = rms((cop - s.zmp[:n])[standing])
    in_support = single_support_inside(p.plan, cop, standing)
    q_act = qpos[idx][:, sm.act_qpos]
    q_tgt = p.servo.q_target[p.n_pre:p.n_pre + n]
    legs = sm.leg_act
    limits = np.array([sm.robot.constants.JOINTS[j].torque_limit
                       for j in sm.robot.constants.ACTUATOR_JOINTS.values()])
    terms = {
        **energy.as_dict(),
        "distance_m": distance,
        "commanded_distance_m": commanded,
        "fallen": bool(fallen),
        "time_to_fall_s": float(t_fall),
        "zmp_rms_error_m": zmp_err,
        "cop_in_support_ss": in_support,
        "zmp_rms_error_fsr_m": rms((cop_fsr - s.zmp[:n])[standing]),
        "cop_in_support_ss_fsr": single_support_inside(p.plan, cop_fsr, standing),
        "tracking_rms_rad": float(rms(q_tgt[:, legs] - q_act[:, legs]) / np.sqrt(len(legs))),
        "peak_torque_ratio": float(np.max(np.abs(tau[walk]) / limits)),
        "speed_clipped_samples": int(p.servo.speed_clipped),
        "peak_target_speed_ratio": target_speed_report(sm.robot, p.targets.t, p.targets.ctrl).peak_ratio,
        "com_residual_m": p.targets.com_residual,
        "multibody": p.correction is not None,
    }
    if p.correction is not None:
        terms["multibody_zmp_max_error_before_m"] = p.correction.max_error[0]
        terms["multibody_zmp_max_error_m"] = p.correction.max_error[-1]
    rec = None
    if record:
        rec = EpisodeRecord(
            t=s.t[:n], plan=p.plan, targets=p.targets, tau=tau[idx], q=q_act, q_target=q_tgt,
            cop=cop, torso_pos=torso[idx], qpos_phys=qpos, qvel_phys=qvel, tau_phys=tau,
            sim_dt=sm.sim_dt, n_prelude_steps=p0, correction=p.correction,
        )
    return EpisodeResult(p.spec, "ok", "", terms, rec, sm.sim_dt, sm.integrator)


def applied_torque(sm: SimModel, tau_sensor: np.ndarray, qd: np.ndarray,
                   qd_next: np.ndarray) -> np.ndarray:
    """The actuator torque that acted over each physics step (T, U) [N m].

    The implicit integrator applies the servo's damping at the *end-of-step* velocity,
    ``tau = kp (u - q_n) - kv qd_{n+1}``, while the ``actuatorfrc`` sensor reports it at the
    start, ``- kv qd_n``: the two differ by ``kv * h * qdd`` (0.35 N m at a swinging knee at
    1.25 ms, the previous default), a bias of order h in every torque. A clamped actuator has no
    implicit term (MuJoCo skips its velocity derivative), so its sensor value is what acted. With the ``euler``
    integrator the servos' damping is explicit and the sensor value is what acted throughout.
    """
    if not sm.implicit_damping:
        return tau_sensor
    corrected = tau_sensor - sm.kv * (qd_next - qd)
    limit = sm.torque_limit
    clamped = np.abs(tau_sensor) >= limit * (1.0 - 1e-9)
    return np.where(clamped, tau_sensor, corrected)


def _touch(sm: SimModel, sens: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World ground-plane positions (T, 8, 2) [m] and normal forces (T, 8) [N] of both soles'
    touch zones (left then right) at each row of ``sens``, from the foot-frame pose sensors."""
    points, forces = [], []
    for side in ("left", "right"):
        p = sm.sensor_data(sens, f"{side}_foot_pos")
        x = sm.sensor_data(sens, f"{side}_foot_xaxis")
        z = sm.sensor_data(sens, f"{side}_foot_zaxis")
        y = np.cross(z, x)
        R = np.stack([x, y, z], axis=-1)  # columns: foot axes in world
        local = sm.robot.touch_points(side)
        points.append(p[:, None, :] + np.einsum("nij,kj->nki", R, local))
        forces.append(np.column_stack([sm.sensor_data(sens, n)[:, 0] for n in TOUCH_SENSORS[side]]))
    return np.concatenate(points, 1)[..., :2], np.concatenate(forces, 1)


def _cop(sm: SimModel, sens: np.ndarray) -> np.ndarray:
    """Measured CoP (N, 2) of both feet from the touch zones and the foot-frame poses."""
    return centre_of_pressure_batch(*_touch(sm, sens), COP_MIN_FORCE)


def _cop_readings(sm: SimModel, sens: np.ndarray, idx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two readings (N, 2) of the CoP at the control samples ``idx`` (physics rows of ``sens``),
    from one pass over the touch zones of each control period's ``n_substeps`` physics steps
    ending at the sample: the last step's (:func:`_cop`), and the one the feedback's force sensors
    read (every zone's force and position over the period:
    :func:`zmpwalk.sim.feedback.simulate_feedback`'s ``touch_average``), i.e. the force-weighted
    mean of those steps' CoPs. NaN where the (mean) total force is below :data:`COP_MIN_FORCE`."""
    K = sm.n_substeps
    rows = np.maximum(idx[:, None] - np.arange(K)[::-1], 0)  # (N, K) the period's physics steps
    pts, f = _touch(sm, sens[rows.ravel()])
    pts, f = pts.reshape(len(idx), K, -1, 2), f.reshape(len(idx), K, -1)
    last = centre_of_pressure_batch(pts[:, -1], f[:, -1], COP_MIN_FORCE)
    mean = centre_of_pressure_batch(pts.reshape(len(idx), -1, 2), f.reshape(len(idx), -1) / K,
                                    COP_MIN_FORCE)
    return last, mean


def _failed(spec: WalkSpec, exc: ZmpWalkError) -> EpisodeResult:
    kind = ("unreachable" if isinstance(exc, Unreachable)
            else "infeasible" if isinstance(exc, Infeasible | InvalidParameter)
            else "simulation_error")
    return EpisodeResult(spec, kind, str(exc))


def simulate(prepared: Sequence[PreparedEpisode], *, nthread: int = 1, record: bool = False,
             models: Sequence[mujoco.MjModel] | None = None,
             early_exit_s: float | None = None) -> list[EpisodeResult]:
    """Simulate prepared episodes of one robot and length in one ``mujoco.rollout`` call.

    At most :data:`SIM_BATCH` episodes share one rollout call (more are stepped in consecutive
    calls); a rollout that raises fails the episodes of its call.

    Args:
        prepared: episodes with equal robot and input length.
        nthread: rollout threads (results do not depend on it).
        record: keep the trajectories (:class:`EpisodeRecord`).
        models: optional per-episode variants of the compiled model (same sizes), e.g. with
            perturbed masses or friction; default the robot's model for all.
        early_exit_s: if given, step in chunks of this many seconds
            (:func:`zmpwalk.sim.stepper.run_batch`, state carried over) and stop an episode after
            the chunk in which it fell: its terms then cover the walk up to the end of that
            chunk (``fallen`` and ``time_to_fall_s`` are the same, energies and distance stop
            there). A walk that does not fall differs from the single call only by the
            constraint solver's warm start restarting at every chunk (1e-9 relative in
            ``sum_tau2``, measured).
    """
    if not prepared:
        return []
    if len(prepared) > SIM_BATCH:  # one rollout per SIM_BATCH episodes, their histories dropped
        out: list[EpisodeResult] = []
        for i in range(0, len(prepared), SIM_BATCH):
            out += simulate(prepared[i:i + SIM_BATCH], nthread=nthread, record=record,
                            models=None if models is None else list(models)[i:i + SIM_BATCH],
                            early_exit_s=early_exit_s)
        return out
    sm = prepared[0].sm
    if any(p.sm is not sm or p.servo.u.shape != prepared[0].servo.u.shape for p in prepared):
        raise InvalidParameter("simulate() needs episodes of one robot and one length")
    m = sm.model if models is None else list(models)
    init = np.repeat(_initial_state(prepared[0].spec.robot, sm.sim_dt)[None], len(prepared), axis=0)
    u = np.stack([p.servo.u for p in prepared])
    if early_exit_s is not None:
        return _simulate_chunked(prepared, m, init, u, nthread, record, early_exit_s)
    datas = [mujoco.MjData(sm.model) for _ in range(max(1, nthread))]
    try:
        state, sens = rollout.rollout(m, datas if nthread > 1 else datas[0], init, u)
    except Exception as exc:  # mujoco raises plain errors on bad inputs or divergence
        err = SimulationError(f"mujoco.rollout failed: {exc}")
        return [_failed(p.spec, err) for p in prepared]
    return [_measure(p, state[b], sens[b], record) for b, p in enumerate(prepared)]


def _simulate_chunked(prepared, m, init, u, nthread, record, chunk_s) -> list[EpisodeResult]:


    sm = prepared[0].sm
    K = sm.n_substeps
    n_periods = u.shape[1] // K
    extra = stepper.control_size(sm.model) - sm.model.nu  # xfrc_applied columns, zero here

    def controller(obs, n):
        i0 = obs.period * K
        part = u[obs.active, i0:i0 + n * K]
        return np.concatenate([part, np.zeros(part.shape[:2] + (extra,))], axis=2)

    check_range("early_exit_s", chunk_s, sm.ctrl_dt, None, "s")
    try:
        trace = stepper.run_batch(m, init, controller, n_periods, K, nthread=nthread,
                                  chunk_periods=max(1, int(round(chunk_s / sm.ctrl_dt))),
                                  stop=stepper.fall_stop(sm.sensor, 0.6, FALL_HEIGHT))
    except SimulationError as exc:
        return [_failed(p.spec, exc) for p in prepared]
    return [_measure(p, trace.state[b, :n], trace.sensordata[b, :n], record)
            for b, (p, n) in enumerate(zip(prepared, trace.n_steps, strict=True))]


def run_episodes(specs: Sequence[WalkSpec], *, nthread: int = 1, record: bool = False,
                 sim_dt: float | None = None,
                 early_exit_s: float | None = None,
                 models: Sequence[mujoco.MjModel | None] | None = None,
                 integrator: str | None = None, feedback: bool = False) -> list[EpisodeResult]:
    """Simulate episodes (deterministic; per-episode failures become a status, never raise).

    ``early_exit_s``: see :func:`simulate` (a fallen walk stops at the end of its chunk).
    ``feedback``: walk with the default balance feedback
    (:func:`zmpwalk.sim.feedback.simulate_feedback`; a fallen walk stops in the control period of
    its fall, so ``early_exit_s`` must be None).
    ``models``: optional per-spec model variants (None: the robot's model), e.g. perturbed
    (:func:`zmpwalk.sim.perturb.perturbed_model`); equal specs are planned and solved once.
    ``sim_dt``, ``integrator``: as in :func:`prepare_targets`.

    Episodes of the same robot and duration share ``mujoco.rollout`` calls over ``nthread``
    threads (results do not depend on ``nthread``); the specs are planned and simulated
    :data:`SIM_BATCH` distinct walks at a time, so memory does not grow with their number.
    """
    if models is not None and len(models) != len(specs):
        raise InvalidParameter(f"{len(models)} models for {len(specs)} specs; expected one each")
    if feedback and early_exit_s is not None:
        raise InvalidParameter(f"early_exit_s = {early_exit_s!r} with feedback; expected None (a "
                               "walk with the feedback stops in the control period of its fall)")
    if feedback:
        from zmpwalk.sim.feedback import simulate_feedback

        def sim(prepared, models):
            return simulate_feedback(prepared, feedback=True, models=models, nthread=nthread,
                                     record=record)
    else:
        def sim(prepared, models):
            return simulate(prepared, nthread=nthread, record=record, early_exit_s=early_exit_s,
                            models=models)
    results: list[EpisodeResult | None] = [None] * len(specs)
    where: dict[WalkSpec, list[int]] = {}  # each distinct walk and the specs that ask for it
    for i, spec in enumerate(specs):
        where.setdefault(spec, []).append(i)
    distinct = list(where)
    for b in range(0, len(distinct), SIM_BATCH):  # prepared SIM_BATCH walks at a time (memory)
        groups: dict[tuple, list[tuple[int, PreparedEpisode]]] = {}
        for spec in distinct[b:b + SIM_BATCH]:
            try:
                p = prepare(spec, sim_dt, integrator)
            except ZmpWalkError as exc:
                for i in where[spec]:
                    results[i] = _failed(spec, exc)
                continue
            for i in where[spec]:
                groups.setdefault((spec.robot, p.servo.u.shape[0]), []).append((i, p))
        for items in groups.values():
            m = None if models is None else [models[i] if models[i] is not None else p.sm.model
                                             for i, p in items]
            for (i, _), res in zip(items, sim([p for _, p in items], m), strict=True):
                results[i] = res
    return results  # type: ignore[return-value]


def run_episodes_by_mode(specs: Sequence[WalkSpec], feedback: Sequence[bool], *,
                         models: Sequence[mujoco.MjModel | None] | None = None,
                         early_exit_s: float | None = None, **kw) -> list[EpisodeResult]:
    """:func:`run_episodes` with a per-spec ``feedback`` flag: one call for the open-loop specs
    (with ``early_exit_s``) and one for those walked with the feedback (which stop in the control
    period of their fall), results in ``specs``' order; ``models`` and ``kw`` as there."""
    specs, flags = list(specs), [bool(f) for f in feedback]
    if len(flags) != len(specs):
        raise InvalidParameter(f"{len(flags)} feedback flags for {len(specs)} specs; expected one each")
    out: list[EpisodeResult | None] = [None] * len(specs)
    for mode in (False, True):
        idx = [i for i, f in enumerate(flags) if f == mode]
        if not idx:
            continue
        extra = dict(kw)  # only what is set, so a stand-in run_episodes may take less
        if models is not None:
            extra["models"] = [models[i] for i in idx]
        if mode:
            extra["feedback"] = True
        elif early_exit_s is not None:
            extra["early_exit_s"] = early_exit_s
        for i, res in zip(idx, run_episodes([specs[i] for i in idx], **extra), strict=True):
            out[i] = res
    return out  # type: ignore[return-value]


def run_episode(spec: WalkSpec, *, record: bool = True, progress: bool | None = None,
                sim_dt: float | None = None, integrator: str | None = None) -> EpisodeResult:
    """One episode; raises the planning/IK error instead of returning a failed status.

    ``progress`` shows the two stages (plan + IK, simulation; a 120 s walk takes ~10 s each) as
    a bar on stderr (None: when stderr is a terminal, see :mod:`zmpwalk.progress`). ``sim_dt``
    and ``integrator`` as in :func:`prepare_targets`.
    """
    from zmpwalk import progress as bars

    with bars.bar(2, desc="walk: plan + IK", unit="stage", flag=progress) as bar:
        prepared = prepare(spec, sim_dt, integrator)
        bar.update(1)
        bar.set_description("walk: simulate")
        result = simulate([prepared], record=record)[0]
        bar.update(1)
    return result
