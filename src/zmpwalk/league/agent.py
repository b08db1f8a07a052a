"""The league agent: join, beam, stand up into the walk's first posture, walk, report.

Timing (read in rcsssmj 0.2.1's ``server/server.py``, parallel loop): in cycle ``n`` the server
generates perception ``S_n``, takes the agent's answer to ``S_{n-1}``, sends ``S_n`` and steps
20 ms with that answer. The answer to ``S_k`` therefore drives the physics from ``S_{k+1}`` to
``S_{k+2}``: the agent commands the interval ``[t_{k+1}, t_{k+2}]``, one cycle ahead. The first
step after joining runs with the new actuators' uninitialised controls (MuJoCo zeroes them all
for that step); the agent answers ``S_0`` with a command for every joint, so each later step is
driven.

Per interval the agent sends, for every joint, the plan's target at the interval's end, the
plan's mean speed over it as the target speed, its PD gains and, as the feed-forward torque,
the mean over the interval of the torque our own simulator applied on the same walk
(:mod:`zmpwalk.league.feedforward`); the attitude damping of :mod:`zmpwalk.league.balance`
adds to the supporting ankles' targets.

Phases (server time from ``S_0``): beam to :attr:`AgentConfig.beam` with the joints at 0 (the
server's beam zeroes them), a quintic blend to the walk's first posture in ``blend_s``, a
``settle_s`` stand, then the planned walk for its whole duration. Only the walk is measured.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from zmpwalk.gait.segments import smoothstep5
from zmpwalk.league.balance import BalanceGains, corrections
from zmpwalk.league.messages import Perception, action_message, init_message, parse_perception
from zmpwalk.league.walk_targets import WalkTargets
from zmpwalk.robot import get_robot

#: The server's cycle [s] (5 ms x 4 substeps).
CYCLE = 0.02


@dataclass(frozen=True)
class AgentConfig:
    """How the agent drives its robot.

    Attributes:
        kp_leg, kd_leg: leg PD gains [N m/rad], [N m s/rad]. kp_arm, kd_arm: head and arms.
        beam: (x [m], y [m], heading [rad]) to beam to before kick-off.
        blend_s: stand-up blend from the zero pose to the walk's first posture [s].
        settle_s: stand still after the blend [s].
        lead_s: the target is taken this far past the interval's end [s].
        balance: attitude damping gains. feedforward: send our simulator's torques of the
        same walk as each joint's ``tau`` (:mod:`zmpwalk.league.feedforward`).
        team, player: the init message's.
    """

    kp_leg: float = 100.0
    kd_leg: float = 0.3
    kp_arm: float = 20.0
    kd_arm: float = 0.2
    beam: tuple[float, float, float] = (-6.0, -4.0, 0.0)
    blend_s: float = 1.0
    settle_s: float = 0.5
    lead_s: float = 0.0
    balance: BalanceGains = field(default_factory=lambda: BalanceGains(0.3, 0.02))
    feedforward: bool = True
    team: str = "zmpwalk"
    player: int = 7


@dataclass(frozen=True)
class AgentRecord:
    """Per cycle of the walk (M cycles from the walk's start to its end), SI units.

    Attributes:
        t: (M,) walk time of each perception [s]. pos: (M, 3) torso [m]. quat: (M, 4).
        gyro: (M, 3) [rad/s]. q, dq: (M, J) joints. touch: (M, Z) sole zone forces [N].
        q_cmd, dq_cmd: (M, J) the command that drove the physics from perception i to i + 1
        (sent one cycle earlier, in answer to perception i - 1). tau_cmd: (M, J) its
        feed-forward torque [N m].
        kp, kd: (J,) gains. q_plan: (M, J) the plan's targets at each perception.
        joints: joint names. zones: touch zone names.
    """

    t: np.ndarray
    pos: np.ndarray
    quat: np.ndarray
    gyro: np.ndarray
    q: np.ndarray
    dq: np.ndarray
    touch: np.ndarray
    q_cmd: np.ndarray
    dq_cmd: np.ndarray
    tau_cmd: np.ndarray
    kp: np.ndarray
    kd: np.ndarray
    q_plan: np.ndarray
    joints: tuple[str, ...]
    zones: tuple[str, ...]


def _gains(joints, legs, cfg: AgentConfig) -> tuple[np.ndarray, np.ndarray]:
    is_leg = np.array([j in legs for j in joints])
    return (np.where(is_leg, cfg.kp_leg, cfg.kp_arm), np.where(is_leg, cfg.kd_leg, cfg.kd_arm))


def run_agent(conn, walk: WalkTargets, robot_name: str, league_robot: str,
              cfg: AgentConfig | None = None, feedforward=None) -> AgentRecord:
    """Drive one walk over an open :class:`~zmpwalk.league.client.Connection`; ``feedforward``
    is ``(t, tau)`` of :func:`zmpwalk.league.feedforward.simulated_torques` or None."""
    from zmpwalk.league.feedforward import interval_mean
    from zmpwalk.robot.sensor_names import TOUCH_SENSORS

    cfg = AgentConfig() if cfg is None else cfg
    c = get_robot(robot_name).constants
    joints = tuple(c.ACTUATOR_NAMES)
    zones = TOUCH_SENSORS["left"] + TOUCH_SENSORS["right"]
    legs = set(c.LEG_JOINTS["left"]) | set(c.LEG_JOINTS["right"])
    kp, kd = _gains(joints, legs, cfg)
    idx = {j: i for i, j in enumerate(joints)}
    ankles = {  # (pitch, roll) indices per side
        side: (idx[c.LEG_JOINTS[side][4]], idx[c.LEG_JOINTS[side][5]]) for side in ("left", "right")}
    support = walk.plan.samples().support
    n_blend = int(round(cfg.blend_s / CYCLE))
    k_walk = 2 + n_blend + int(round(cfg.settle_s / CYCLE))  # perception index of walk time 0
    n_walk = int(round(walk.duration / CYCLE)) + 1
    zero = np.zeros(len(joints))
    q0 = walk.at(0.0)
    rows: list[tuple] = []
    cmds: list[tuple] = []

    conn.send(init_message(league_robot, cfg.team, cfg.player))
    k = 0
    while True:
        p: Perception = parse_perception(conn.receive(), joints)
        t_end = (k + 2 - k_walk) * CYCLE  # walk time at the end of the interval commanded now
        tau_cmd = zero
        if k < 2:
            q_cmd, dq_cmd = zero, zero
        elif t_end <= 0.0:
            e = float(smoothstep5(np.array([min(1.0, (k - 1) / max(n_blend, 1))]))[0][0])
            q_cmd, dq_cmd = e * q0, zero
        else:
            t_a = t_end - CYCLE
            q_cmd = walk.at(t_end + cfg.lead_s).copy()
            dq_cmd = walk.velocity(max(t_a, 0.0), t_end)
            if feedforward is not None:
                tau_cmd = interval_mean(feedforward[0], feedforward[1], t_a, t_end)
            if cfg.balance.enabled:
                i = min(int(round(t_end / (walk.t[1] - walk.t[0]))), len(support) - 1)
                w_left = {0: 0.5, 1: 1.0, 2: 0.0}[int(support[i])]
                dp, dr = corrections(cfg.balance, p.quat, p.gyro, w_left)
                for s, side in enumerate(("left", "right")):
                    q_cmd[ankles[side][0]] += dp[s]
                    q_cmd[ankles[side][1]] += dr[s]
        conn.send(action_message(joints, q_cmd, dq_cmd, kp, kd, tau_cmd,
                                 beam=cfg.beam if k == 0 else None))
        if k >= k_walk:
            t_w = (k - k_walk) * CYCLE
            rows.append((t_w, p, walk.at(t_w)))
        if k >= k_walk - 1:
            cmds.append((q_cmd, dq_cmd, tau_cmd))  # drives perception k + 1 -> k + 2
        if k >= k_walk + n_walk - 1:
            break
        k += 1
    P = [r[1] for r in rows]
    return AgentRecord(
        t=np.array([r[0] for r in rows]),
        pos=np.array([x.pos for x in P]), quat=np.array([x.quat for x in P]),
        gyro=np.array([x.gyro for x in P]), q=np.array([x.q for x in P]),
        dq=np.array([x.dq for x in P]),
        touch=np.array([[x.touch.get(z, np.nan) for z in zones] for x in P]),
        q_cmd=np.array([c_[0] for c_ in cmds[:len(rows)]]),
        dq_cmd=np.array([c_[1] for c_ in cmds[:len(rows)]]),
        tau_cmd=np.array([c_[2] for c_ in cmds[:len(rows)]]),
        kp=kp, kd=kd, q_plan=np.array([r[2] for r in rows]), joints=joints, zones=zones,
    )
