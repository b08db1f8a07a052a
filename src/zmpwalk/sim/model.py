"""Compiled MuJoCo models with the measurement sensors and every id resolved once.

The MJCF of :mod:`zmpwalk.robot` is the source of truth for the robot; this module only sets the
physics step and integrator and appends the sensors the episode measurements need (the world
pose of each foot frame, and the torso's), through ``mujoco.MjSpec``. Models are cached per
(robot, physics step, integrator, friction cone).

Physics step: **0.625 ms** (8 physics steps per 5 ms control period), integrator ``euler``
(MuJoCo's semi-implicit Euler: the servos' damping ``kv`` explicit, only the joints' own damping
implicit). Chosen with ``benchmarks/bench_convergence.py`` (issue 12, ``docs/convergence/``):
every grid cell of both robots, motor-safe gait, 10 s walks at the baseline fixed heights held
fixed, the step against 4x finer. At 0.625 ms euler is within 1.98 % of 4x finer in sum_tau2 and
Joule energy in all 17 walking cells open loop (same fall outcome in all 19 plannable ones) and
within 2.4 % (sum_tau2) / 3.0 % (Joule) of ``implicitfast`` at 0.078 ms; with the balance feedback
(its touch zones read as their mean over the control period, :mod:`zmpwalk.sim.feedback`) within
1.80 % in all 19 walking cells (re-measured on 2026-12-25 with today's laws on all 24 cells: 19
within 2 %, the five 0.06 m cells other than nao-v5 0.06/0.8 at up to 3.6 % in Joule, 2.1 % in
sum_tau2; docs/convergence/README.md). Two numerical artefacts made the energy depend on the step and
are fixed where they arose: the servo input's first-order hold (a 200 Hz torque sawtooth,
:mod:`zmpwalk.sim.servo`) and, with ``implicitfast``, the torque measurement (the
``actuatorfrc`` sensor is off by the implicit damping term ``kv h qdd``,
:func:`zmpwalk.sim.episode.applied_torque`; with ``euler`` the sensor is what acted).

Why euler: the leg servos (kp 600 N m/rad, kv 6 N m s/rad) act on 0.004-0.01 kg m^2 of armature,
a damping pole ``kv / I`` ~ 1400 1/s (0.7 ms). The previous default, ``implicitfast`` (the MJCF's)
at 1.25 ms, integrates that damping implicitly; at ``kv h / I`` = 0.4-1.7 (0.3125-1.25 ms) this
damps the stance foot's rocking on its sole edge, so it was 14.1 % from 4x finer at worst
(nao-v5 0.14 m / 0.4 s; 8 of 17 walking cells within 2 %) and its 4x finer reference was not
converged either (at 0.078 ms, ``kv h / I`` = 0.11, the walks rock: nao-rcss3d 0.06 m / 0.4 s
costs 22.1e3 instead of 14.9e3). Euler reaches the same limit from every step (euler 0.156 ms and
implicitfast 0.078 ms agree within 0.3 % in 16 of the 17 walking cells). Its largest step within
2 % is 0.714 ms on nao-v5 and 0.625 ms on nao-rcss3d, so 0.625 ms for both; 2 ms is out of reach:
explicit servo damping is unstable above ``2 I / kv`` ~ 1.4 ms. It costs ~1.8x the physics CPU of
implicitfast at 1.25 ms. ``implicitfast`` stays a study option (``load_sim_model(...,
integrator="implicitfast")``, ``zmpwalk walk --integrator implicitfast --sim-dt 0.00125``,
``ZMPWALK_PHYSICS=implicitfast:0.00125`` for the previous numbers).

Contact: ``solref = (0.005, 1)``: a 5 ms time constant (8 physics steps; MuJoCo's guidance: at
least 2), critically damped (a rubber sole does not bounce); a real rubber sole sinks a few
micrometres under the robot's weight, stiffer than any contact a millisecond step resolves, so
the contact is kept stiff. Softer or differently damped contacts (solref 10-20 ms, solimp width
5 mm, noslip, elliptic cones) change the walk's energy itself more than its convergence and do
not converge the implicitfast 1.25 ms walk (11.3-25.5 % from 4x finer on six cells, issue 12).
Friction cone: MuJoCo's default ``pyramidal`` (:data:`CONE`); ``ZMPWALK_PHYSICS=euler:0.000625:elliptic``
selects the elliptic one, a study option: on the euler 0.625 ms step it moves the feedback walks'
``sum_tau2`` by -0.4 ... +1.1 % and lowers their CoP error at 18 of the 24 grid cells, but
nao-v5 0.18 m / 0.4 s no longer walks open loop there and 3 of 704 lateral test pushes fell with
the feedback (docs/balance/README.md); every landed number was measured on the pyramidal cone.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import mujoco
import numpy as np

from zmpwalk.errors import InvalidParameter
from zmpwalk.limits import INTEGRATORS as LIMITS_INTEGRATORS
from zmpwalk.physics import (
    CONE,
    CTRL_DT,
    INTEGRATOR,
    SIM_DT,
    SIM_DT_RANGE,
    check_sim_dt,
    default_cone,
    default_physics,
)
from zmpwalk.robot import Robot, get_robot

# SIM_DT (the physics step [s]), INTEGRATOR, CTRL_DT (the paper's control period dt [s]),
# check_sim_dt and default_physics live in :mod:`zmpwalk.physics` (pure Python, so that the
# MuJoCo-free core records them in its documents); the module docstring says why these values.
__all__ = ["CONE", "CTRL_DT", "INTEGRATOR", "INTEGRATORS", "MJ_CONES", "SIM_DT", "SIM_DT_RANGE", "SimModel",
           "check_integrator", "check_sim_dt", "default_physics", "load_sim_model"]

#: Integrators a model can be compiled with (:func:`load_sim_model`): MuJoCo's ``implicitfast``
#: (the MJCF's; the servos' damping ``kv`` is integrated implicitly) and ``euler`` (semi-implicit
#: Euler: the servos' ``kv`` explicit, only the joints' own damping implicit).
INTEGRATORS = LIMITS_INTEGRATORS
_MJ_INTEGRATOR = {"implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
                  "euler": mujoco.mjtIntegrator.mjINT_EULER}
#: MuJoCo's ``opt.cone`` value of each name of :data:`zmpwalk.limits.CONES`.
MJ_CONES = {"pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL, "elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC}


@dataclass(frozen=True, eq=False)
class SimModel:
    """A compiled model and the addresses the episode runner reads.

    Attributes:
        robot: the robot description.
        model: compiled MjModel (``opt.timestep`` = ``sim_dt``, ``opt.integrator`` = ``integrator``).
        integrator: a name of :data:`INTEGRATORS`. cone: the contact friction cone
            (``opt.cone``, a name of :data:`zmpwalk.limits.CONES`).
        sim_dt, ctrl_dt: physics step and control period [s]; ``n_substeps`` their ratio.
        key_qpos, key_ctrl: the standing keyframe.
        act_qpos, act_dof: (U,) qpos and dof address of each actuator's joint.
        kp, kv: (U,) servo gains [N m/rad], [N m s/rad].
        r_over_kt2: (U,) joint-level R/Kt^2 [W/(N m)^2] of each actuator's joint.
        speed_limit: (U,) joint speed limits [rad/s].
        torque_limit: (U,) actuator force limits [N m] (the MJCF forcerange).
        sensor: name -> (address, dim) in sensordata.
        torque_slice: sensordata slice of the actuator torques (U values, ctrl order).
        leg_act: indices of the leg actuators.
    """

    robot: Robot
    model: mujoco.MjModel
    integrator: str
    cone: str
    sim_dt: float
    ctrl_dt: float
    n_substeps: int
    key_qpos: np.ndarray
    key_ctrl: np.ndarray
    act_qpos: np.ndarray
    act_dof: np.ndarray
    kp: np.ndarray
    kv: np.ndarray
    r_over_kt2: np.ndarray
    speed_limit: np.ndarray
    torque_limit: np.ndarray
    sensor: dict[str, tuple[int, int]]
    torque_slice: slice
    leg_act: np.ndarray

    @property
    def implicit_damping(self) -> bool:
        """Whether the integrator applies the servos' damping at the end-of-step velocity."""
        return self.integrator == "implicitfast"

    def sensor_data(self, sensordata: np.ndarray, name: str) -> np.ndarray:
        """The columns of sensor ``name`` in a (..., nsensordata) array."""
        adr, dim = self.sensor[name]
        return sensordata[..., adr:adr + dim]


def _add_pose_sensors(spec: mujoco.MjSpec, site: str, prefix: str) -> None:
    spec.add_sensor(name=f"{prefix}_pos", type=mujoco.mjtSensor.mjSENS_FRAMEPOS,
                    objtype=mujoco.mjtObj.mjOBJ_SITE, objname=site)
    spec.add_sensor(name=f"{prefix}_xaxis", type=mujoco.mjtSensor.mjSENS_FRAMEXAXIS,
                    objtype=mujoco.mjtObj.mjOBJ_SITE, objname=site)
    spec.add_sensor(name=f"{prefix}_zaxis", type=mujoco.mjtSensor.mjSENS_FRAMEZAXIS,
                    objtype=mujoco.mjtObj.mjOBJ_SITE, objname=site)


def check_integrator(integrator: str | None) -> str:
    """``integrator`` (None: :data:`INTEGRATOR`) if it names one of :data:`INTEGRATORS`."""
    if integrator is None:
        return INTEGRATOR
    if integrator not in INTEGRATORS:
        raise InvalidParameter(f"integrator = {integrator!r} is not one of {', '.join(INTEGRATORS)}")
    return integrator


def load_sim_model(robot_name: str, sim_dt: float | None = None, ctrl_dt: float = CTRL_DT,
                   integrator: str | None = None) -> SimModel:
    """The compiled model of ``robot_name`` with measurement sensors (cached per robot, steps,
    integrator and cone: the same call, with or without the default arguments, returns the same
    object). ``sim_dt``, ``integrator`` (a name of :data:`INTEGRATORS`): None takes
    :func:`default_physics`'s; the friction cone is :func:`~zmpwalk.physics.default_cone`'s."""
    d_int, d_dt = default_physics()
    return _load(robot_name, float(d_dt if sim_dt is None else sim_dt), float(ctrl_dt),
                 check_integrator(d_int if integrator is None else integrator), default_cone())


@functools.lru_cache(maxsize=16)
def _load(robot_name: str, sim_dt: float, ctrl_dt: float, integrator: str, cone: str) -> SimModel:
    robot = get_robot(robot_name)
    c = robot.constants
    spec = mujoco.MjSpec.from_file(str(robot.mjcf))
    _add_pose_sensors(spec, c.TORSO_SITE, "torso")
    for side in ("left", "right"):
        _add_pose_sensors(spec, c.FOOT_SITES[side], f"{side}_foot")
    model = spec.compile()
    model.opt.timestep = sim_dt
    model.opt.integrator = _MJ_INTEGRATOR[integrator]
    model.opt.cone = MJ_CONES[cone]
    n_sub = int(round(ctrl_dt / sim_dt))
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, c.KEYFRAME)
    jid = model.actuator_trnid[:, 0]
    joint_names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j) for j in jid]
    sensor = {}
    for i in range(model.nsensor):
        sensor[mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_SENSOR, i)] = (
            int(model.sensor_adr[i]), int(model.sensor_dim[i]))
    torque_adr = [sensor[c.TORQUE_SENSORS[a]][0] for a in c.ACTUATOR_NAMES]
    if torque_adr != list(range(torque_adr[0], torque_adr[0] + model.nu)):
        raise RuntimeError(f"{robot_name}: torque sensors are not contiguous in actuator order")
    legs = set(c.LEG_JOINTS["left"]) | set(c.LEG_JOINTS["right"])
    return SimModel(
        robot=robot,
        model=model,
        integrator=integrator,
        cone=cone,
        sim_dt=sim_dt,
        ctrl_dt=ctrl_dt,
        n_substeps=n_sub,
        key_qpos=model.key_qpos[key].copy(),
        key_ctrl=model.key_ctrl[key].copy(),
        act_qpos=model.jnt_qposadr[jid].copy(),
        act_dof=model.jnt_dofadr[jid].copy(),
        kp=model.actuator_gainprm[:, 0].copy(),
        kv=-model.actuator_biasprm[:, 2].copy(),
        r_over_kt2=np.array([c.JOINTS[j].r_over_kt2 for j in joint_names]),
        speed_limit=np.array([c.JOINTS[j].speed_limit for j in joint_names]),
        torque_limit=model.actuator_forcerange[:, 1].copy(),
        sensor=sensor,
        torque_slice=slice(torque_adr[0], torque_adr[0] + model.nu),
        leg_act=np.array([i for i, j in enumerate(joint_names) if j in legs]),
    )
