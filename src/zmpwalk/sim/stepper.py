"""Batched closed-loop stepping: ``mujoco.rollout`` one control period (or chunk) at a time.

A batch of episodes is advanced ``n_substeps`` physics steps per control period by one
``mujoco.rollout`` call over every active episode, the state carried over from call to call
(MuJoCo's full physics state; the constraint solver's warm start restarts from zero each call, as
in every ``mujoco.rollout``, which moves a 4.5 s walk by 5e-8 in qpos and 2e-5 in qvel against one
uninterrupted rollout: the solver's tolerance). Between calls a controller
callback computes the next controls of the **whole batch** in one vectorised NumPy step from what
the previous call returned; Python never runs inside the physics loop.

* **Controls** are ``mjSTATE_CTRL | mjSTATE_XFRC_APPLIED`` vectors (:data:`CONTROL_SPEC`): the
  actuator inputs followed by the external wrench of every body (``nbody x 6``, world frame: force,
  then torque), so pushes are part of the control and cost nothing when zero.
* **Open loop** is the special case of a controller that returns precomputed controls
  (:func:`open_loop`); it may be called every ``chunk_periods`` periods so the only cost of the
  stepping is the early exit.
* **Early exit**: after each call ``stop(state, sensordata)`` decides per episode whether it leaves
  the batch (e.g. :func:`fall_stop`); its rows after that call stay NaN and ``n_steps`` says how
  many physics steps it ran.

Timing convention (that of ``mujoco.rollout``): row ``i`` of ``sensordata`` is measured at the
start of physics step ``i`` (time ``i * sim_dt``), row ``i`` of ``state`` at its end. The controller
of period ``k`` therefore sees the state at ``k * n_substeps * sim_dt`` and the sensors one physics
step earlier (for period 0: the sensors of the initial state from ``mj_forward``).

Results do not depend on ``nthread``: every episode is stepped from its own carried-over state.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np
from mujoco import rollout

from zmpwalk.errors import InvalidParameter, SimulationError

#: Control vector layout of every stepper call: ctrl (nu) then xfrc_applied (nbody x 6).
CONTROL_SPEC = int(mujoco.mjtState.mjSTATE_CTRL) | int(mujoco.mjtState.mjSTATE_XFRC_APPLIED)
STATE_SPEC = int(mujoco.mjtState.mjSTATE_FULLPHYSICS)


@dataclass(frozen=True)
class Observation:
    """What a controller sees before control period ``period``.

    Attributes:
        period: index of the period about to be simulated.
        active: (b,) batch indices of the episodes still running.
        state: (b, nstate) full physics state at the start of the period.
        sensordata: (b, nsensordata) sensors one physics step before it (see the module docstring).
    """

    period: int
    active: np.ndarray
    state: np.ndarray
    sensordata: np.ndarray


#: ``controller(obs, n_periods) -> (b, n_periods * n_substeps, ncontrol)`` controls.
Controller = Callable[[Observation, int], np.ndarray]
#: ``stop(state (b, n, nstate), sensordata (b, n, nsens)) -> (b,) bool``: leave the batch.
StopRule = Callable[[np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True)
class Trace:
    """Everything a batch run recorded at every physics step (T = n_periods * n_substeps).

    Attributes:
        state: (B, T, nstate) state after each step (NaN after an episode left the batch).
        sensordata: (B, T, nsensordata) sensors at the start of each step (NaN likewise).
        ctrl: (B, T, nu) actuator inputs applied (NaN likewise).
        n_steps: (B,) physics steps each episode ran.
        stopped: (B,) True where ``stop`` ended the episode early.
    """

    state: np.ndarray
    sensordata: np.ndarray
    ctrl: np.ndarray
    n_steps: np.ndarray
    stopped: np.ndarray


def control_size(model: mujoco.MjModel) -> int:
    """Length of one control vector (:data:`CONTROL_SPEC`)."""
    return int(mujoco.mj_stateSize(model, CONTROL_SPEC))


def pack_controls(model: mujoco.MjModel, ctrl: np.ndarray, xfrc: np.ndarray | None = None) -> np.ndarray:
    """Control vectors (..., ncontrol) from ctrl (..., nu) and xfrc (..., nbody, 6) or None."""
    ctrl = np.asarray(ctrl, float)
    out = np.zeros(ctrl.shape[:-1] + (control_size(model),))
    out[..., :model.nu] = ctrl
    if xfrc is not None:
        out[..., model.nu:] = np.asarray(xfrc, float).reshape(ctrl.shape[:-1] + (-1,))
    return out


def initial_sensordata(model: mujoco.MjModel, state: np.ndarray) -> np.ndarray:
    """(B, nsensordata) sensors of each initial state (``mj_forward``)."""
    d = mujoco.MjData(model)
    out = np.empty((len(state), model.nsensordata))
    for b, s in enumerate(state):
        mujoco.mj_setState(model, d, s, STATE_SPEC)
        mujoco.mj_forward(model, d)
        out[b] = d.sensordata
    return out


def open_loop(controls: np.ndarray, n_substeps: int) -> Controller:
    """A controller replaying precomputed ``controls (B, T, ncontrol)`` (open loop)."""
    controls = np.asarray(controls, float)

    def controller(obs: Observation, n_periods: int) -> np.ndarray:
        i0 = obs.period * n_substeps
        return controls[obs.active, i0:i0 + n_periods * n_substeps]

    return controller


def fall_stop(sensor: dict[str, tuple[int, int]], up_threshold: float = 0.6,
              min_height: float = 0.15) -> StopRule:
    """Stop rule of :func:`zmpwalk.sim.measure.detect_fall` from the ``torso_zaxis`` and
    ``torso_pos`` sensors (``sensor``: name -> (address, dim), as in ``SimModel.sensor``)."""
    za = sensor["torso_zaxis"][0] + 2
    pz = sensor["torso_pos"][0] + 2

    def stop(state: np.ndarray, sens: np.ndarray) -> np.ndarray:
        return ((sens[..., za] < up_threshold) | (sens[..., pz] < min_height)).any(axis=1)

    return stop


def run_batch(models: mujoco.MjModel | Sequence[mujoco.MjModel], init_state: np.ndarray,
              controller: Controller, n_periods: int, n_substeps: int, *, nthread: int = 1,
              chunk_periods: int = 1, stop: StopRule | None = None,
              sensordata0: np.ndarray | None = None,
              mean_columns: np.ndarray | None = None) -> Trace:
    """Step a batch of episodes ``n_periods`` control periods of ``n_substeps`` physics steps.

    Args:
        models: one model, or one per episode (same sizes, e.g. perturbed masses or friction).
        init_state: (B, nstate) initial full physics states.
        controller: controls for the next ``chunk_periods`` periods of the active episodes.
        n_periods: control periods to simulate. n_substeps: physics steps per period.
        nthread: rollout threads (results do not depend on it).
        chunk_periods: periods per rollout call (1 for feedback; more for open loop).
        stop: early-exit rule evaluated on every call's output.
        sensordata0: (B, nsensordata) sensors of the initial states (default: ``mj_forward``).
        mean_columns: sensordata columns the controller sees as their mean over the physics
            steps of the previous call (e.g. the touch sensors over the last control period, a
            sensor low-pass that does not depend on the step) instead of the last step's value;
            the recorded trace is unchanged.

    Raises:
        InvalidParameter: bad sizes. SimulationError: ``mujoco.rollout`` failed.
    """
    init_state = np.atleast_2d(np.asarray(init_state, float))
    B = len(init_state)
    model_list = [models] * B if isinstance(models, mujoco.MjModel) else list(models)
    if len(model_list) != B:
        raise InvalidParameter(f"{len(model_list)} models for {B} episodes; expected one or {B}")
    if n_periods < 1 or n_substeps < 1 or chunk_periods < 1:
        raise InvalidParameter(f"n_periods = {n_periods}, n_substeps = {n_substeps}, chunk_periods = "
                               f"{chunk_periods}; expected positive integers")
    m0 = model_list[0]
    nstate, nsens, nu, nc = init_state.shape[1], m0.nsensordata, m0.nu, control_size(m0)
    T = n_periods * n_substeps
    state = np.full((B, T, nstate), np.nan)
    sens = np.full((B, T, nsens), np.nan)
    ctrl = np.full((B, T, nu), np.nan)
    n_steps = np.zeros(B, int)
    stopped = np.zeros(B, bool)
    cur_state = init_state.copy()
    cur_sens = initial_sensordata(m0, init_state) if sensordata0 is None else np.array(sensordata0, float)
    datas = [mujoco.MjData(m0) for _ in range(max(1, nthread))]
    # Buffers of the whole batch, reused every call; with b active episodes the first b rows
    # (contiguous) are passed. While no episode has left, ``rows`` is a slice (views, no gathers).
    steps_max = min(chunk_periods, n_periods) * n_substeps
    st_buf = np.empty((B, steps_max, nstate))
    se_buf = np.empty((B, steps_max, nsens))
    warm = np.zeros((B, m0.nv))
    active = np.arange(B)
    rows: slice | np.ndarray = slice(0, B)
    batch_models = model_list
    k = 0
    with rollout.Rollout(nthread=nthread if nthread > 1 else 0) as pool:
        while k < n_periods and len(active):
            n = min(chunk_periods, n_periods - k)
            steps = n * n_substeps
            b = len(active)
            u = np.asarray(controller(Observation(k, active, cur_state[rows].copy(), cur_sens[rows].copy()), n), float)
            if u.shape != (b, steps, nc):
                raise InvalidParameter(f"controller returned shape {u.shape}; expected "
                                       f"{(b, steps, nc)}")
            st = st_buf[:b, :steps] if steps == steps_max else np.empty((b, steps, nstate))
            se = se_buf[:b, :steps] if steps == steps_max else np.empty((b, steps, nsens))
            try:  # shapes checked above; skip_checks spares the wrapper's per-call inference
                pool.rollout(batch_models, datas, np.ascontiguousarray(cur_state[rows]),
                             np.ascontiguousarray(u), control_spec=CONTROL_SPEC, skip_checks=True,
                             nstep=steps, initial_warmstart=warm[:b], state=st,
                             sensordata=se, chunk_size=max(1, -(-b // max(1, nthread))))
            except Exception as exc:  # mujoco raises plain errors on bad inputs or divergence
                raise SimulationError(f"mujoco.rollout failed at period {k}: {exc}") from exc
            i0 = k * n_substeps
            state[rows, i0:i0 + steps] = st
            sens[rows, i0:i0 + steps] = se
            ctrl[rows, i0:i0 + steps] = u[..., :nu]
            cur_state[rows] = st[:, -1]
            if mean_columns is None:
                cur_sens[rows] = se[:, -1]
            else:
                last = se[:, -1].copy()
                last[:, mean_columns] = se[:, :, mean_columns].mean(axis=1)
                cur_sens[rows] = last
            k += n
            if stop is not None:
                leave = np.asarray(stop(st, se), bool) | ~np.isfinite(st[:, -1]).all(axis=1)
                if leave.any():
                    n_steps[active[leave]] = k * n_substeps
                    stopped[active[leave]] = k < n_periods
                    active = active[~leave]
                    rows = active
                    batch_models = [model_list[i] for i in active]
    n_steps[active] = k * n_substeps
    return Trace(state, sens, ctrl, n_steps, stopped)
