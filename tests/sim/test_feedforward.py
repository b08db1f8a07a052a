"""Law 9's planned torques (MuJoCo inverse dynamics of the plan) and the servo offsets they give."""

import copy

import mujoco
import numpy as np
import pytest

from zmpwalk.gait import Support
from zmpwalk.sim.episode import prepare
from zmpwalk.sim.feedback import deflection_input
from zmpwalk.sim.feedforward import (
    inverse_dynamics,
    planned_state,
    planned_torques,
    planned_torques_of,
)
from zmpwalk.walking import WalkSpec

SPEC = WalkSpec("nao-v5", 0.10, 0.6, height=(0.2625, 0.0, 0.0, 0.0, 0.0), duration=4.0)


@pytest.fixture(scope="module")
def walk():
    p = prepare(SPEC)
    return p, inverse_dynamics(p.sm, p.plan, p.targets)


def test_the_torques_and_ground_wrenches_reproduce_the_planned_accelerations(walk):
    """Forward dynamics without contacts, driven by ``tau`` on the hinges and the feet's wrenches
    as external forces, gives back the planned accelerations (the definition of inverse
    dynamics; to the solver's round-off: 1e-6 of the largest planned acceleration)."""
    p, (tau, wrench) = walk
    m = copy.copy(p.sm.model)
    m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT) | int(mujoco.mjtDisableBit.mjDSBL_ACTUATION)
    d = mujoco.MjData(m)
    pos, vel, acc = planned_state(p.targets)
    sites = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, n) for n in ("l_sole", "r_sole")]
    bodies = [int(m.site_bodyid[s]) for s in sites]
    assert np.all(tau[:, :6] == 0.0) or np.abs(tau[:, :6]).max() < 1e-8  # the base is not actuated
    for k in (0, 150, 333, len(pos) - 1):
        d.qpos[:3], d.qpos[3:7], d.qpos[7:] = pos[k, :3], (1, 0, 0, 0), pos[k, 6:]
        d.qvel[:] = vel[k]
        mujoco.mj_forward(m, d)
        d.qfrc_applied[:] = tau[k]
        d.xfrc_applied[:] = 0.0
        for f, (site, body) in enumerate(zip(sites, bodies, strict=True)):
            force, moment = wrench[k, f, :3], wrench[k, f, 3:]
            # the wrench about the site as a force and moment at the body's CoM (xfrc_applied's point)
            lever = d.site_xpos[site] - d.xipos[body]
            d.xfrc_applied[body, :3] += force
            d.xfrc_applied[body, 3:] += moment + np.cross(lever, force)
        mujoco.mj_forward(m, d)
        assert np.allclose(d.qacc, acc[k], atol=1e-6 * np.abs(acc).max()), k


def test_the_ground_carries_the_weight_and_only_the_stance_foot_in_single_support(walk):
    """Newton on the whole body: the feet's vertical forces sum to ``M (g + z''_com)`` (here
    checked while standing still at the start, where the CoM does not move: M g within 0.1 %);
    a planned swing foot carries no wrench at all."""
    p, (tau, wrench) = walk
    s = p.plan.samples()
    M = float(np.sum(p.sm.model.body_mass))
    fz = wrench[:, :, 2].sum(axis=1)
    assert fz[0] == pytest.approx(M * 9.81, rel=1e-3)
    sup = np.asarray(s.support)[:len(fz)]
    assert np.all(wrench[sup == Support.LEFT, 1] == 0.0) and np.all(wrench[sup == Support.RIGHT, 0] == 0.0)
    assert np.all(np.abs(wrench[sup == Support.LEFT, 0, 2]) > 0.5 * M * 9.81)


def test_deflection_input_is_the_share_of_tau_over_kp_at_each_walk_sample(walk):
    """The offset at walk sample k's physics step is ``share tau_k / kp`` exactly, 0 at the
    prelude's start, and linear between samples."""
    p, _ = walk
    tau = planned_torques(p.sm, p.plan, p.targets)
    assert np.array_equal(planned_torques_of(p), tau) and planned_torques_of(p) is planned_torques_of(p)
    K, n0 = p.sm.n_substeps, p.n_pre
    off = deflection_input(p, 0.5)
    assert off.shape == p.servo.u.shape
    assert np.all(off[0] == 0.0)
    for k in (0, 10, 200):
        assert np.allclose(off[(n0 + k) * K], 0.5 * tau[k] / p.sm.kp, rtol=0, atol=1e-15)
    mid = off[(n0 + 10) * K + K // 2]
    assert np.allclose(mid, 0.25 * (tau[10] + tau[11]) / p.sm.kp, rtol=0, atol=1e-15)
