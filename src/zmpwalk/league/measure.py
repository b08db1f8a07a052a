"""The walk's terms from what the agent commanded and perceived (pure NumPy).

The server perceives no joint torque, so the torque is the PD law the agent commanded,
``tau = clip(kp (q* - q) + kd (dq* - dq) + tau_ff, -limit, limit)``, evaluated at the server's
4 physics substeps of each 20 ms interval with the joint state interpolated linearly between
the two perceptions around it. A substep is 5 ms, the paper's control period, so
``sum_tau2`` is the sum over 5 ms steps as in :mod:`zmpwalk.sim.measure` (a constant torque over
10 s gives the same number in both simulators). Joule energy and mechanical work use the same
torques. Distance: the torso's travel along its heading at the walk's start; a fall: the fall
rule of the episode runner (torso up-vector z < 0.6 or torso origin below 0.15 m).
"""

from __future__ import annotations

import numpy as np

from zmpwalk.league.agent import AgentRecord
from zmpwalk.league.balance import up_z
from zmpwalk.robot import get_robot
from zmpwalk.sim.measure import detect_fall, energy_terms, rms

#: Physics substeps per server cycle.
SUBSTEPS = 4
#: The paper's control period, and the server's physics step [s].
SUBSTEP_DT = 0.005
FALL_UP_Z = 0.6
FALL_HEIGHT = 0.15


def substep_torques(rec: AgentRecord, limits: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(torques, joint speeds), each ((M - 1) * SUBSTEPS, J), over the walk's intervals."""
    frac = (np.arange(SUBSTEPS) / SUBSTEPS)[None, :, None]
    q = rec.q[:-1, None] + frac * (rec.q[1:] - rec.q[:-1])[:, None]
    dq = rec.dq[:-1, None] + frac * (rec.dq[1:] - rec.dq[:-1])[:, None]
    tau = (rec.kp * (rec.q_cmd[:-1, None] - q) + rec.kd * (rec.dq_cmd[:-1, None] - dq)
           + rec.tau_cmd[:-1, None])
    tau = np.clip(tau, -limits, limits)
    J = rec.q.shape[1]
    return tau.reshape(-1, J), dq.reshape(-1, J)


def walk_terms(rec: AgentRecord, robot_name: str, commanded_distance: float,
               duration: float) -> dict:
    """The ``zmpwalk walk`` terms of a league walk (see the module docstring)."""
    robot = get_robot(robot_name)
    c = robot.constants
    limits = np.array([c.JOINTS[j].torque_limit for j in rec.joints])
    rkt2 = np.array([c.JOINTS[j].r_over_kt2 for j in rec.joints])
    tau, dq = substep_torques(rec, limits)
    w, x, y, z = rec.quat[0]
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    heading = np.array([np.cos(yaw), np.sin(yaw)])
    distance = float((rec.pos[-1, :2] - rec.pos[0, :2]) @ heading)
    up = np.array([up_z(qq) for qq in rec.quat])
    fallen, t_fall = detect_fall(rec.t, up, rec.pos[:, 2], FALL_UP_Z, FALL_HEIGHT)
    energy = energy_terms(tau, dq, rkt2, SUBSTEP_DT, SUBSTEP_DT, robot.total_mass, distance)
    legs = [i for i, j in enumerate(rec.joints)
            if j in set(c.LEG_JOINTS["left"]) | set(c.LEG_JOINTS["right"])]
    standing = rec.t < t_fall if fallen else np.ones(len(rec.t), bool)
    err = (rec.q_plan - rec.q)[standing][:, legs]
    return {
        **energy.as_dict(),
        "distance_m": distance,
        "commanded_distance_m": float(commanded_distance),
        "fallen": bool(fallen),
        "time_to_fall_s": float(min(t_fall, duration)),
        "tracking_rms_rad": float(rms(err) / np.sqrt(len(legs))),
        "peak_torque_ratio": float(np.max(np.abs(tau) / limits)),
        "cycles": int(len(rec.t)),
    }
