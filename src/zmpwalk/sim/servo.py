"""From joint targets at the control period to actuator inputs at every physics step (pure NumPy).

Each leg servo is a MuJoCo ``position`` actuator: ``tau = kp (u - q) - kv qd``, clamped to the
joint's torque limit. Two details decide whether the measured torques are the gait's or an
artefact of the servo:

* **First-order hold**: the target is interpolated linearly between control samples (the NAO's
  motion board also interpolates timed commands). A zero-order hold makes the stiff servo see a
  step every 5 ms (``kp * dq`` ~ 18 N m at the knee in swing) and the torque chatters at 200 Hz:
  on a 10 s walk that chatter was 78 % of ``sum_tau2`` and saturated the knees 5 % of the time.
* **Velocity feed-forward**: the input is ``u = q* + (kv / kp) qd*``, which turns the actuator into
  ``tau = kp (q* - q) + kv (qd* - qd)``; without it ``-kv qd`` brakes every planned motion.

Joint speed limits (``JointSpec.speed_limit``) cannot be enforced by a position actuator; the
targets are rate-limited here and the number of clipped samples is reported.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ServoInput:
    """Actuator inputs at the physics rate.

    Attributes:
        u: (T * n_substeps, U) actuator inputs [rad].
        q_target: (T, U) rate-limited targets at the control samples [rad].
        speed_clipped: number of (sample, actuator) pairs whose target speed hit the limit.
    """

    u: np.ndarray
    q_target: np.ndarray
    speed_clipped: int


def rate_limit(q: np.ndarray, dt: float, speed_limit: np.ndarray) -> tuple[np.ndarray, int]:
    """Limit the change of ``q (T, U)`` per sample to ``speed_limit * dt``; returns (q, clipped)."""
    step = np.diff(q, axis=0)
    lim = np.asarray(speed_limit) * dt
    over = np.abs(step) > lim
    if not over.any():
        return q, 0
    out = q.copy()
    for k in range(1, len(q)):  # only reached when a limit binds
        out[k] = out[k - 1] + np.clip(q[k] - out[k - 1], -lim, lim)
    return out, int(over.sum())


def servo_input(q_target: np.ndarray, ctrl_dt: float, n_substeps: int, kp: np.ndarray,
                kv: np.ndarray, speed_limit: np.ndarray) -> ServoInput:
    """Physics-rate inputs for targets ``q_target (T, U)`` sampled every ``ctrl_dt`` [s].

    Sample ``k`` of the targets is reached at physics step ``k * n_substeps``; in between the
    target moves linearly, and its velocity is the slope of that segment.
    """
    q, clipped = rate_limit(np.asarray(q_target, float), ctrl_dt, speed_limit)
    T, U = q.shape
    slope = np.zeros_like(q)
    slope[:-1] = np.diff(q, axis=0) / ctrl_dt
    frac = (np.arange(n_substeps) / n_substeps)[None, :, None]
    q_phys = q[:, None, :] + frac * (slope * ctrl_dt)[:, None, :]
    qd_phys = np.broadcast_to(slope[:, None, :], q_phys.shape)
    u = (q_phys + (kv / kp) * qd_phys).reshape(T * n_substeps, U)
    return ServoInput(u=u, q_target=q, speed_clipped=clipped)
