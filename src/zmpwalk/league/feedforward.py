"""Feed-forward joint torques for the league agent from our own simulator's walk.

The league server steps its physics at 5 ms with an explicit Euler integrator, where our stiff
servos (kp 600, kv 6 N m/rad on the legs) are unstable: at kp 200 / kd 0.7 the robot already
chatters and falls while standing, at 150 / 0.5 it stands. Gains that low sag under the body's
weight (tracking errors of 0.015-0.02 rad). The missing torque is known: our own simulator walks
the same plan with the same model, and the torque its servos applied is the torque the walk
needs. The agent sends it as the ``tau`` of each joint term (its mean over each 20 ms interval),
so the server's PD corrects only the difference. This is the only place the agent uses MuJoCo,
before the walk starts (one episode, ~1 s).
"""

from __future__ import annotations

import numpy as np

from zmpwalk.league.walk_targets import WalkTargets


def simulated_torques(walk: WalkTargets, robot_name: str) -> tuple[np.ndarray, np.ndarray, dict]:
    """(t, tau, terms): the actuator torques (N, U) [N m] our simulator applied at the plan's
    5 ms samples walking ``walk`` open-loop, and that walk's terms (``zmpwalk walk``'s)."""
    from zmpwalk.sim.episode import prepare_targets, simulate

    res = simulate([prepare_targets(walk.spec, walk.plan, walk.targets)], record=True)[0]
    if res.status != "ok" or res.record is None:
        raise RuntimeError(f"feed-forward walk failed: {res.message}")
    return res.record.t, res.record.tau, dict(res.terms)


def interval_mean(t: np.ndarray, tau: np.ndarray, t0: float, t1: float) -> np.ndarray:
    """Mean of ``tau (N, U)`` sampled at ``t`` over ``[t0, t1)``; zero outside the samples."""
    m = (t >= t0) & (t < t1)
    if not m.any():
        return np.zeros(tau.shape[1])
    return tau[m].mean(axis=0)
