"""MuJoCo walking episodes: they walk, the terms add up, inverse dynamics agrees, determinism."""

import copy

import mujoco
import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait import polygon_margin, support_polygon
from zmpwalk.sim.episode import prepare, run_episode, run_episodes
from zmpwalk.sim.model import CTRL_DT, load_sim_model
from zmpwalk.walking import WalkSpec


@pytest.fixture(scope="module")
def walk():
    """A recorded 10 s walk of the RoboCup 3D NAO at 0.06 m / 0.8 s (fixed-height rule)."""
    return run_episode(WalkSpec("nao-rcss3d", 0.06, 0.8))


def test_spec_validation_messages():
    with pytest.raises(InvalidParameter, match=r"^robot = 'nao' is not a valid choice; expected one of 'nao-v5', 'nao-rcss3d'$"):
        WalkSpec("nao", 0.1, 0.4)
    with pytest.raises(InvalidParameter, match=r"^step_period = nan s is not finite$"):
        WalkSpec("nao-v5", 0.1, float("nan"))
    with pytest.raises(InvalidParameter, match=r"^height has 3 values; expected 5 \(C, b1, b2, a1, a2\) \[m\]$"):
        WalkSpec("nao-v5", 0.1, 0.4, height=(0.25, 0.0, 0.0))


def test_walks_the_commanded_distance(walk):
    t = walk.terms
    assert walk.status == "ok" and not t["fallen"]
    # Start and stop: the torso ends over the feet midpoint with the CoM pinned by the planner;
    # allow 5 % of the distance + 1 cm for the open-loop slip of the feet.
    assert abs(t["distance_m"] - t["commanded_distance_m"]) < 0.05 * t["commanded_distance_m"] + 0.01
    assert t["zmp_rms_error_m"] < 0.05  # measured 0.026 m; the planned ZMP is open-loop
    assert t["tracking_rms_rad"] < 0.01  # measured 0.0012 rad with the 600 N m/rad leg servos


def test_cop_inside_the_planned_support_polygon(walk):
    rec = walk.record
    s = rec.plan.samples()
    params = rec.plan.params
    assert np.isfinite(rec.cop).all()  # the robot never leaves the ground
    hull = np.array([polygon_margin(support_polygon(params, 0, s.left_pos[i, :2], s.right_pos[i, :2]),
                                    rec.cop[i]) for i in range(len(s.t))])
    phase = np.array([polygon_margin(support_polygon(params, int(s.support[i]), s.left_pos[i, :2],
                                                     s.right_pos[i, :2]), rec.cop[i])
                      for i in range(len(s.t))])
    # The measured CoP is a convex combination of the sole corners in contact: it stays within
    # the planned footholds' hull (measured min margin -1.2 mm; 5 mm slack for foot slip) ...
    assert hull.min() > -0.005
    # ... and inside the planned support phase's polygon except when the swing foot touches down
    # early: the swing height 64 s^3 (1 - s)^3 h keeps the sole within 1 mm of the floor for the
    # last 10 % of the swing, so a slight foot tilt lands it early (measured: up to 80 ms before
    # the planned touch-down, 98.4 % of samples inside). Bound: 15 % of the single support.
    out = np.flatnonzero(phase < -0.005)
    touchdowns = np.flatnonzero((s.support[:-1] != 0) & (s.support[1:] == 0)) + 1
    lead = np.array([touchdowns[touchdowns >= i].min() - i for i in out]) * params.dt
    assert len(out) < 0.03 * len(s.t)
    single = (1 - params.double_support_ratio) * params.step_period
    assert lead.max() <= 0.15 * single


def test_energy_terms_add_up(walk):
    rec, t = walk.record, walk.terms
    sm = load_sim_model("nao-rcss3d")
    tau = rec.tau_phys[rec.n_prelude_steps:]
    qd = rec.qvel_phys[rec.n_prelude_steps:][:, sm.act_dof]
    per_joint = (tau**2).sum(axis=0) * sm.sim_dt / sm.ctrl_dt
    assert t["sum_tau2"] == pytest.approx(per_joint.sum(), rel=1e-12)
    assert t["joule_energy_J"] == pytest.approx((per_joint * sm.r_over_kt2).sum() * sm.ctrl_dt, rel=1e-12)
    assert t["mech_work_J"] == pytest.approx(np.abs(tau * qd).sum() * sm.sim_dt, rel=1e-12)
    assert t["cot"] == pytest.approx(t["joule_energy_J"] / (sm.robot.total_mass * 9.81 * t["distance_m"]))


#: The previous default physics, kept as a study option: the servos' damping integrated implicitly.
IMPLICITFAST = ("implicitfast", CTRL_DT / 4)


@pytest.mark.parametrize("robot, physics", [("nao-rcss3d", None), ("nao-v5", None),
                                            ("nao-rcss3d", IMPLICITFAST), ("nao-v5", IMPLICITFAST)])
def test_torques_match_inverse_dynamics(robot, physics, walk):
    # physics None: the project's (euler 0.625 ms); IMPLICITFAST: implicitfast at 1.25 ms.
    integrator, sim_dt = physics or (None, None)
    if robot == "nao-rcss3d" and physics is None:
        spec, rec = walk.spec, walk.record
    else:
        spec = WalkSpec(robot, 0.06, 0.8, duration=4.0)
        rec = run_episode(spec, sim_dt=sim_dt, integrator=integrator).record
    sm = load_sim_model(robot, sim_dt, integrator=integrator)
    assert sm.implicit_damping == (physics is not None)
    m = copy.copy(sm.model)
    m.opt.enableflags |= int(mujoco.mjtEnableBit.mjENBL_INVDISCRETE)  # match the discrete step
    d = mujoco.MjData(m)
    i0 = rec.n_prelude_steps + 1500 // sm.n_substeps * sm.n_substeps
    n = int(round(0.8 / sm.sim_dt))  # 0.8 s of walking: single and double support, a touch-down
    inv = []
    for i in range(i0, i0 + n):
        d.qpos[:], d.qvel[:] = rec.qpos_phys[i], rec.qvel_phys[i]
        d.qacc[:] = (rec.qvel_phys[i + 1] - rec.qvel_phys[i]) / sm.sim_dt
        mujoco.mj_inverse(m, d)
        inv.append(d.qfrc_inverse[sm.act_dof].copy())
    inv = np.array(inv)
    tau = rec.tau_phys[i0:i0 + n]
    # The discrete inverse returns the actuator force at the start-of-step velocity (what the
    # actuatorfrc sensor reads). With euler the servo damping acts at that velocity, so that is
    # the torque that acted: tau = inv. With implicitfast it acts at the end-of-step velocity:
    # tau = inv - kv (qd_{n+1} - qd_n) (a clamped actuator has no implicit damping term). Equal
    # up to round-off (measured <= 1.7e-12 N m) except at single steps where the discrete
    # inverse's own soft-constraint force differs from the forward step's (measured: euler
    # nao-v5 3 steps of 1280, by up to 1.34e-2 N m; none in the other three walks); there the
    # forward actuator force recomputed from the state and the servo input agrees with tau
    # (+ kv dqd with implicitfast) to round-off (checked below on every 10th step). Bounds:
    # 99.5 % of the steps within 1e-8, every step within 2e-2 N m (the torques are ~1-10 N m).
    dqd = (rec.qvel_phys[i0 + 1:i0 + n + 1] - rec.qvel_phys[i0:i0 + n])[:, sm.act_dof]
    free = np.abs(inv) < sm.torque_limit
    assert free.mean() > 0.99
    implicit = free if sm.implicit_damping else np.zeros_like(free)
    err = np.where(implicit, inv - sm.kv * dqd - tau, inv - tau)
    assert np.mean(np.abs(err).max(axis=1) < 1e-8) > 0.995
    assert np.abs(err).max() < 2e-2
    u = prepare(spec, sim_dt, integrator).servo.u
    d2 = mujoco.MjData(sm.model)
    for k in range(0, n, 10):
        d2.qpos[:], d2.qvel[:], d2.ctrl[:] = rec.qpos_phys[i0 + k], rec.qvel_phys[i0 + k], u[i0 + k]
        mujoco.mj_forward(sm.model, d2)
        applied = np.where(implicit[k], d2.actuator_force - sm.kv * dqd[k], d2.actuator_force)
        assert np.abs(applied - tau[k]).max() < 1e-9
    # The term is not negligible (measured max 0.77-0.91 N m with implicitfast, 0.19-0.38 N m
    # with euler): implicitfast's sensor torque has an O(h) bias, and euler's would get one if
    # the implicit correction were applied to it.
    assert np.abs(sm.kv * dqd).max() > 0.1


def test_deterministic_and_thread_independent():
    specs = [WalkSpec("nao-v5", 0.06, 0.6, duration=4.0),
             WalkSpec("nao-v5", 0.06, 0.6, height=(0.262, 0.0, -0.003, 0.0, 0.002), duration=4.0)]
    a = run_episodes(specs, nthread=1)
    b = run_episodes(specs, nthread=2)
    c = run_episodes(specs, nthread=2)
    assert [r.terms for r in a] == [r.terms for r in b] == [r.terms for r in c]
    assert a[0].terms["sum_tau2"] != a[1].terms["sum_tau2"]


def test_failures_become_statuses():
    res = run_episodes([WalkSpec("nao-v5", 0.18, 0.4, motor_safe=False),  # quintic: no preset
                        WalkSpec("nao-v5", 0.06, 0.6, height=(0.35, 0, 0, 0, 0), duration=4.0),
                        WalkSpec("nao-v5", 0.06, 0.6, height=(0.25, 0, 0.2, 0, 0), duration=4.0)])
    assert res[0].status == "infeasible" and res[0].message.startswith("no fixed height between")
    assert res[1].status == "unreachable" and "out of reach by" in res[1].message
    assert res[2].status == "infeasible" and "g + zdd" in res[2].message


def test_early_exit_stops_a_fallen_walk_and_keeps_a_walking_one():
    # nao-v5 0.14 m / 0.4 s at the quintic gait's fixed-height rule with the plain pendulum plan
    # falls (measured at 2.59 s; the default motor-safe gait walks it).
    specs = [WalkSpec("nao-v5", 0.14, 0.4, duration=4.0, multibody=False, motor_safe=False),
             WalkSpec("nao-v5", 0.06, 0.8, duration=4.0)]
    full = run_episodes(specs, nthread=2)
    early = run_episodes(specs, nthread=2, early_exit_s=1.0)
    fell, walked = full[0].terms, full[1].terms
    assert fell["fallen"] and not walked["fallen"]
    assert early[0].terms["fallen"] and early[0].terms["time_to_fall_s"] == fell["time_to_fall_s"]
    # stopped at the end of the 1 s chunk of the fall: less energy, the same fall
    assert early[0].terms["sum_tau2"] < fell["sum_tau2"]
    # a walk that stays up: the same to the solver's warm-start restarts (measured 2e-15)
    for key in ("sum_tau2", "joule_energy_J", "distance_m", "zmp_rms_error_m"):
        assert early[1].terms[key] == pytest.approx(walked[key], rel=1e-9, abs=1e-12)
    assert early[1].terms["fallen"] is False


def test_fsr_cop_is_the_force_weighted_mean_of_the_control_periods_steps(monkeypatch):
    """``cop_in_support_ss_fsr`` / ``zmp_rms_error_fsr_m`` read the CoP as the feedback's force
    sensors do (each zone's force over the control period's physics steps): at every control
    sample it equals the force-weighted mean of the single-step CoPs of the K steps ending there
    (1e-12 m), and the terms are those of that CoP."""
    from zmpwalk.sim import episode as E
    from zmpwalk.sim.cop_support import single_support_inside
    from zmpwalk.sim.measure import rms

    seen = {}
    measure = E._measure

    def spy(p, state, sens, record):
        seen["sens"] = sens.copy()
        return measure(p, state, sens, record)

    monkeypatch.setattr(E, "_measure", spy)
    p = prepare(WalkSpec("nao-rcss3d", 0.10, 0.4, duration=5.0))
    r = E.simulate([p], record=True)[0]
    sm, sens, K = p.sm, seen["sens"], p.sm.n_substeps
    s = p.plan.samples()
    n = len(r.record.cop)
    idx = r.record.n_prelude_steps + np.arange(n) * K
    single = E._cop(sm, sens)
    force = E._touch(sm, sens)[1].sum(axis=1)
    want = np.empty((n, 2))
    for j, k in enumerate(idx):
        w = force[k - K + 1:k + 1]
        want[j] = (single[k - K + 1:k + 1] * w[:, None]).sum(axis=0) / w.sum()
    got = E._cop_readings(sm, sens, idx)[1]
    assert np.isfinite(got).all() and np.abs(got - want).max() < 1e-12
    assert not np.array_equal(got, r.record.cop)  # a reading of its own, not the last step's
    assert r.terms["zmp_rms_error_fsr_m"] == pytest.approx(rms(got - s.zmp[:n]), rel=1e-12)
    assert r.terms["cop_in_support_ss_fsr"] == single_support_inside(p.plan, got)
