"""Measurements of a walking episode from recorded arrays (pure NumPy, no simulator).

All terms are computed from what the physics recorded at every physics step of length
``sim_dt`` [s]; the control period is ``ctrl_dt`` [s] (an integer multiple of ``sim_dt``).

* ``sum_tau2`` [N^2 m^2]: the paper's cost, the sum over actuated joints and **control steps** of
  the squared joint torque. With several physics steps per control step the torque is averaged in
  the square sense over the control period, i.e. ``sum_tau2 = sum_{steps} sum_j tau_j^2 * sim_dt / ctrl_dt``,
  which equals the plain control-step sum when the torque is constant over each control period.
* ``joule_energy_J`` [J]: winding losses ``sum_j (R/Kt^2)_j tau_j^2 dt`` (NAO_FACTS 4.3).
* ``mech_work_J`` [J]: ``sum_j |tau_j qd_j| dt`` (positive and negative work both cost).
* ``cot``: cost of transport ``joule_energy_J / (m g distance)``; ``inf`` when the robot made no
  forward progress (never NaN).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from zmpwalk.errors import InvalidParameter

GRAVITY = 9.81  # [m/s^2]
MIN_PROGRESS = 1e-3  #: forward travel below which the cost of transport is inf [m]


@dataclass(frozen=True)
class EnergyTerms:
    """Named energy terms of one episode (see the module docstring for definitions)."""

    sum_tau2: float
    joule_energy_J: float
    mech_work_J: float
    cot: float

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


def energy_terms(
    tau: np.ndarray,
    qd: np.ndarray,
    r_over_kt2: np.ndarray,
    sim_dt: float,
    ctrl_dt: float,
    mass: float,
    distance: float,
) -> EnergyTerms:
    """Energy terms from actuator torques and joint speeds.

    Args:
        tau: (T, nu) actuator torques at every physics step [N m].
        qd: (T, nu) speeds of the joints the actuators drive [rad/s].
        r_over_kt2: (nu,) joint-level R/Kt^2 [W/(N m)^2].
        sim_dt: physics step [s]. ctrl_dt: control period [s].
        mass: robot mass [kg]. distance: forward travel [m].
    """
    tau = np.asarray(tau, dtype=float)
    qd = np.asarray(qd, dtype=float)
    k = np.asarray(r_over_kt2, dtype=float)
    if tau.ndim != 2 or tau.shape != qd.shape or k.shape != (tau.shape[1],):
        raise InvalidParameter(
            f"shapes tau {tau.shape}, qd {qd.shape}, r_over_kt2 {k.shape} do not match; "
            "expected (T, nu), (T, nu), (nu,)"
        )
    tau2 = tau * tau
    sum_tau2 = float(tau2.sum() * (sim_dt / ctrl_dt))
    joule = float((tau2 @ k).sum() * sim_dt)
    work = float(np.abs(tau * qd).sum() * sim_dt)
    cot = joule / (mass * GRAVITY * distance) if distance > MIN_PROGRESS else float("inf")
    return EnergyTerms(sum_tau2=sum_tau2, joule_energy_J=joule, mech_work_J=work, cot=float(cot))


def detect_fall(
    t: np.ndarray,
    up_z: np.ndarray,
    torso_height: np.ndarray,
    up_threshold: float = 0.6,
    min_height: float = 0.15,
) -> tuple[bool, float]:
    """First time the torso tips over or sinks.

    A fall is the torso up-vector's world z below ``up_threshold`` (0.6, as in the RoboCup 3D
    magmaChallenge, i.e. tilted by more than ~53 deg) or the torso origin below ``min_height`` [m].

    Returns:
        (fallen, time_to_fall_s): time_to_fall_s is the first such time [s], or the episode's
        last time when the robot did not fall.
    """
    t = np.asarray(t, dtype=float)
    bad = (np.asarray(up_z) < up_threshold) | (np.asarray(torso_height) < min_height)
    if bad.any():
        return True, float(t[int(np.argmax(bad))])
    return False, float(t[-1]) if t.size else 0.0


def centre_of_pressure(
    points: np.ndarray, normal_forces: np.ndarray, min_force: float = 1.0
) -> np.ndarray:
    """Centre of pressure in the ground plane from contact points and normal forces.

    Args:
        points: (K, 2) contact positions in the ground plane [m].
        normal_forces: (K,) normal force of each contact [N] (non-negative).
        min_force: below this total normal force [N] the CoP is undefined.

    Returns:
        (2,) CoP [m], or (nan, nan) when the total force is below ``min_force`` (the caller must
        mask those samples; nothing downstream averages a NaN).
    """
    f = np.asarray(normal_forces, dtype=float)
    total = f.sum()
    if total < min_force:
        return np.full(2, np.nan)
    return (np.asarray(points, dtype=float) * f[:, None]).sum(axis=0) / total


def rms(x: np.ndarray) -> float:
    """Root mean square over all finite entries of x (rows with any NaN are skipped)."""
    a = np.asarray(x, dtype=float)
    if a.ndim == 1:
        a = a[:, None]
    ok = np.isfinite(a).all(axis=1)
    if not ok.any():
        return float("inf")
    return float(np.sqrt(np.mean(np.sum(a[ok] ** 2, axis=1))))


def centre_of_pressure_batch(points: np.ndarray, normal_forces: np.ndarray,
                             min_force: float = 1.0) -> np.ndarray:
    """Vectorised :func:`centre_of_pressure`: points (N, K, 2), forces (N, K) -> (N, 2)."""
    f = np.asarray(normal_forces, dtype=float)
    total = f.sum(axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        cop = (np.asarray(points) * f[..., None]).sum(axis=1) / total[:, None]
    cop[total < min_force] = np.nan
    return cop
