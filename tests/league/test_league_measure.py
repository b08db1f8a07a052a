"""Energy from the commanded PD law at the server's substeps; distance; the fall rule."""

import numpy as np
import pytest

from zmpwalk.league.agent import AgentRecord
from zmpwalk.league.measure import SUBSTEPS, substep_torques, walk_terms
from zmpwalk.robot import get_robot

C = get_robot("nao-rcss3d").constants
J = len(C.ACTUATOR_NAMES)


def record(M=51, tau=0.0, kp=100.0, err=0.0, yaw=0.0, fall_at=None, speed=0.1):
    t = np.arange(M) * 0.02
    q = np.zeros((M, J))
    pos = np.zeros((M, 3))
    pos[:, 0], pos[:, 1], pos[:, 2] = speed * t * np.cos(yaw), speed * t * np.sin(yaw), 0.36
    quat = np.tile([np.cos(yaw / 2), 0, 0, np.sin(yaw / 2)], (M, 1))
    if fall_at is not None:
        pos[t >= fall_at, 2] = 0.1
    return AgentRecord(t=t, pos=pos, quat=quat, gyro=np.zeros((M, 3)), q=q, dq=np.zeros((M, J)),
                       touch=np.zeros((M, 8)), q_cmd=q + err, dq_cmd=np.zeros((M, J)),
                       tau_cmd=np.full((M, J), tau), kp=np.full(J, kp), kd=np.full(J, 0.3),
                       q_plan=q.copy(), joints=C.ACTUATOR_NAMES, zones=("a",) * 8)


def test_constant_torque_sums_over_5ms_substeps():
    rec = record(tau=1.5)
    tau, _ = substep_torques(rec, np.full(J, 10.0))
    assert tau.shape == ((len(rec.t) - 1) * SUBSTEPS, J) and np.allclose(tau, 1.5)
    terms = walk_terms(rec, "nao-rcss3d", 0.1, 1.0)
    # 1 s = 200 substeps of 5 ms, J joints at 1.5 N m: the same number our simulator gives
    assert terms["sum_tau2"] == pytest.approx(200 * J * 1.5**2)
    assert terms["distance_m"] == pytest.approx(0.1) and not terms["fallen"]


def test_pd_error_and_torque_limit():
    terms = walk_terms(record(kp=100.0, err=0.01), "nao-rcss3d", 0.1, 1.0)
    assert terms["sum_tau2"] == pytest.approx(200 * J * 1.0**2)  # kp * 0.01 rad = 1 N m
    capped = walk_terms(record(kp=100.0, err=1.0), "nao-rcss3d", 0.1, 1.0)
    assert capped["sum_tau2"] == pytest.approx(200 * J * 10.0**2)  # clipped at 10 N m
    assert capped["peak_torque_ratio"] == pytest.approx(1.0)


def test_distance_along_the_initial_heading_and_fall():
    terms = walk_terms(record(yaw=2.0), "nao-rcss3d", 0.1, 1.0)
    assert terms["distance_m"] == pytest.approx(0.1)
    fell = walk_terms(record(fall_at=0.5), "nao-rcss3d", 0.1, 1.0)
    assert fell["fallen"] and fell["time_to_fall_s"] == pytest.approx(0.5)
