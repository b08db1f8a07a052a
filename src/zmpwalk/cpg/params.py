"""Constants of the adaptive Hopf network (DESIGN 3.4), in one frozen, validated dataclass.

The oscillator states ``x_i, y_i`` are dimensionless (limit-cycle radius ``sqrt(mu)``); the
teaching signal ``P(t)``, the error ``F = P - Q`` and the weights ``alpha_i`` carry the teaching
signal's unit, written ``[u]`` below: metres for the vertical CoM height.
"""

from __future__ import annotations

import dataclasses
import math
from typing import NamedTuple

from zmpwalk.validate import check_range


class KernelParams(NamedTuple):
    """The constants as the numba kernels (:mod:`zmpwalk.cpg._kernels`) read them, by name.

    Units as in :class:`HopfParams`; ``r2_max`` is the divergence guard on the squared radius,
    ``(max_radius_ratio * sqrt(mu))^2`` [-]; ``omega_gain`` [-] multiplies the frequency
    adaptation ``domega`` (1: DESIGN 3.4's rule; 0: frequencies held, see
    :meth:`zmpwalk.cpg.CpgModulator.command`'s ``hold_frequency``).
    """

    gamma: float
    mu: float
    eps: float
    eta: float
    eta_bias: float
    tau: float
    r2_max: float
    omega_max: float
    weight_max: float
    min_omega: float
    omega_gain: float = 1.0


@dataclasses.dataclass(frozen=True)
class HopfParams:
    """Constants of the programmable CPG.

    Attributes:
        gamma: pull back onto the limit cycle [1/s]. Larger is stiffer; RK4 at ``step`` needs
            ``gamma * mu * step`` well below 1.
        mu: squared limit-cycle radius [-]; a free oscillator settles at ``r = sqrt(mu)``.
        eps: gain of the teaching error in ``dx`` and in frequency learning
            ``domega = -eps F y / r`` [1/(u s)]. Because ``F`` is in metres and the CoM
            oscillates by millimetres, ``eps`` is large (``eps * |F|`` is what matters, [1/s]).
        eta: learning rate of the amplitudes, ``dalpha_i = eta x_i F`` [1/s]; amplitude error
            decays with time constant about ``2 / (eta mu)``.
        eta_bias: learning rate of the constant offset, ``dalpha_bias = eta_bias F`` [1/s].
            Keep it well below the lowest harmonic (pi/L >= 1.6 rad/s for L <= 2 s): the offset
            then only follows the mean of F; a fast offset also follows the fundamental and
            steals it from oscillator 0 (learning from scratch became 2-4x slower with 4/s).
        tau: strength of the Kuramoto coupling to oscillator 0 [1/s].
        step: fixed RK4 step [s].
        max_radius_ratio: divergence guard, ``r_i > max_radius_ratio * sqrt(mu)`` [-].
        max_omega: divergence guard on ``|omega_i|`` [rad/s].
        max_weight: divergence guard on ``|alpha_i|`` and ``|alpha_bias|`` [u].
        min_omega: frequency learning never lowers ``omega_i`` below this [rad/s] (the
            kernels hold ``domega_i = 0`` while ``omega_i <= min_omega`` and the learning rule
            points down, see :mod:`zmpwalk.cpg._kernels`). An
            oscillator whose harmonic left the teaching signal otherwise drifts towards
            the mean error at 0 rad/s, becomes a second offset and makes ``omega_i/omega_0``
            explode in the coupling.

    Defaults (tuned on the L in {0.4, 0.6, 0.8} s grid, 5-10 mm amplitudes): ``eps * |F|``
    about 1/s locks within seconds while the frequency ripple ``eps |F| / delta_omega`` stays
    small; larger ``eps`` (700-1000) learns faster from scratch but let idle oscillators drift
    onto occupied harmonics and tripled the acceleration transient of a speed change.
    """

    gamma: float = 8.0
    mu: float = 1.0
    eps: float = 200.0
    eta: float = 2.0
    eta_bias: float = 0.5
    tau: float = 0.5
    step: float = 1e-3
    max_radius_ratio: float = 10.0
    max_omega: float = 1e3
    max_weight: float = 1e3
    min_omega: float = 1.0

    def __post_init__(self) -> None:
        check_range("gamma", self.gamma, 0.0, None, "1/s", lo_open=True)
        check_range("mu", self.mu, 0.0, None, "", lo_open=True)
        check_range("eps", self.eps, 0.0, None, "1/(u s)")
        check_range("eta", self.eta, 0.0, None, "1/s")
        check_range("eta_bias", self.eta_bias, 0.0, None, "1/s")
        check_range("tau", self.tau, 0.0, None, "1/s")
        check_range("step", self.step, 0.0, 0.01, "s", lo_open=True)
        check_range("max_radius_ratio", self.max_radius_ratio, 1.0, None, "", lo_open=True)
        check_range("max_omega", self.max_omega, 0.0, None, "rad/s", lo_open=True)
        check_range("max_weight", self.max_weight, 0.0, None, "u", lo_open=True)
        check_range("min_omega", self.min_omega, 0.0, self.max_omega, "rad/s")
        check_range("gamma * mu * step", self.gamma * self.mu * self.step, None, 0.5, "")

    def kernel_params(self, *, adapt_frequency: bool = True) -> KernelParams:
        """The constants for the numba kernels (:class:`KernelParams`, all float); with
        ``adapt_frequency=False`` the frequency adaptation is off (``omega_gain`` 0)."""
        r_max = self.max_radius_ratio * math.sqrt(self.mu)
        return KernelParams(
            float(self.gamma), float(self.mu), float(self.eps), float(self.eta),
            float(self.eta_bias), float(self.tau), float(r_max * r_max), float(self.max_omega),
            float(self.max_weight), float(self.min_omega), 1.0 if adapt_frequency else 0.0)
