"""From joint targets at the control period to actuator inputs at every physics step (pure NumPy).

Each leg servo is a MuJoCo ``position`` actuator: ``tau = kp (u - q) - kv qd``, clamped to the
joint's torque limit. Two details decide whether the measured torques are the gait's or an
artefact of the servo:

* **C1 hold (cubic Hermite)**: between control samples the target follows the cubic Hermite
  segment through both samples with the samples' central-difference velocities, so the target
  and its velocity are continuous. A zero-order hold makes the stiff servo see a step every
  5 ms (``kp * dq`` ~ 18 N m at the knee in swing): on a 10 s walk that chatter was 78 % of
  ``sum_tau2``. A first-order hold (linear segments) still left the velocity feed-forward
  piecewise constant: the torque jumped by ``kv * qdd* * ctrl_dt`` (~1.5 N m at a swing knee)
  at every sample and relaxed within ~2 ms, a 200 Hz sawtooth that a 1 ms physics step does not
  resolve (nao-rcss3d 0.10 m / 0.6 s: sum_tau2 20500 at 1 ms vs 18319 at 0.25 ms, +11.9 %;
  with the Hermite hold 18251 vs 18509, -1.4 %).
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


def hermite_velocities(q: np.ndarray, dt: float) -> np.ndarray:
    """Sample velocities of ``q (T, U)`` [rad/s]: central differences, one-sided at both ends."""
    v = np.zeros_like(q)
    if len(q) > 1:
        v[1:-1] = (q[2:] - q[:-2]) / (2.0 * dt)
        v[0] = (q[1] - q[0]) / dt
        v[-1] = (q[-1] - q[-2]) / dt
    return v


def hermite(q: np.ndarray, dt: float, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cubic Hermite interpolation of samples ``q (T, U)`` (every ``dt`` [s], velocities from
    :func:`hermite_velocities`) at times ``t (N,)`` [s]: ``(q(t), qd(t))``, each (N, U).
    Times past the last sample hold it (zero velocity); times before 0 hold the first."""
    T, U = q.shape
    m = hermite_velocities(q, dt) * dt  # tangents per segment length
    x = np.clip(np.asarray(t, float) / dt, 0.0, T - 1.0)
    k = np.minimum(np.floor(x).astype(int), T - 2) if T > 1 else np.zeros(len(x), int)
    s = (x - k)[:, None]
    k1 = np.minimum(k + 1, T - 1)
    s2, s3 = s * s, s * s * s
    h00, h10, h01, h11 = 2 * s3 - 3 * s2 + 1, s3 - 2 * s2 + s, -2 * s3 + 3 * s2, s3 - s2
    d00, d10, d01, d11 = 6 * s2 - 6 * s, 3 * s2 - 4 * s + 1, -6 * s2 + 6 * s, 3 * s2 - 2 * s
    a, b, c, d = q[k], m[k], q[k1], m[k1]
    qt = h00 * a + h10 * b + h01 * c + h11 * d
    qdt = (d00 * a + d10 * b + d01 * c + d11 * d) / dt
    past = np.asarray(t, float) >= (T - 1) * dt
    qdt[past | (np.asarray(t, float) < 0)] = 0.0
    return qt, qdt


def servo_input(q_target: np.ndarray, ctrl_dt: float, n_substeps: int, kp: np.ndarray,
                kv: np.ndarray, speed_limit: np.ndarray) -> ServoInput:
    """Physics-rate inputs for targets ``q_target (T, U)`` sampled every ``ctrl_dt`` [s].

    Sample ``k`` of the targets is reached at physics step ``k * n_substeps``; in between the
    target follows the cubic Hermite segment of samples ``k`` and ``k + 1`` with their
    :func:`hermite_velocities` (exact for targets quadratic in time), and the feed-forward
    velocity is that segment's derivative. After the last sample the target holds still.
    """
    q, clipped = rate_limit(np.asarray(q_target, float), ctrl_dt, speed_limit)
    T, U = q.shape
    qp, qdp = hermite(q, ctrl_dt, np.arange(T * n_substeps) * (ctrl_dt / n_substeps))
    u = qp + (kv / kp) * qdp
    return ServoInput(u=u, q_target=q, speed_clipped=clipped)
