"""State of the adaptive Hopf network and its fixed-step RK4 integration (DESIGN 3.4).

The equations are in :mod:`zmpwalk.cpg._kernels` (numba). This module holds the state record,
initial states, and :func:`integrate`, which samples the teaching signal, runs the kernel and
turns a non-finite or exploding state into :class:`CpgDiverged` instead of returning NaN.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from zmpwalk.cpg import _kernels
from zmpwalk.cpg.params import HopfParams
from zmpwalk.cpg.teaching import sample
from zmpwalk.errors import InvalidParameter, SimulationError
from zmpwalk.validate import check_array_finite, check_finite, check_range


class CpgDiverged(SimulationError):
    """The CPG state became non-finite or left the guard limits of :class:`HopfParams`."""


def phase(x: Any, y: Any) -> np.ndarray:
    """Oscillator phase ``R = sgn(x) arccos(-y / r)`` [rad] in (-pi, pi], computed as
    ``atan2(x, -y)`` (the same for x != 0, and defined, 0, at r = 0). It equals the polar
    angle of (x, y) plus pi/2, so it advances at ``omega`` on the limit cycle."""
    return np.arctan2(np.asarray(x, dtype=float), -np.asarray(y, dtype=float))


@dataclasses.dataclass(frozen=True)
class CpgState:
    """One state of the network at time ``t``.

    Attributes:
        vector: ``(5 N + 1,)`` ``[x (N), y (N), omega (N) [rad/s], alpha (N) [u], phi (N) [rad],
            alpha_bias [u]]``; stored read-only.
        t: time [s].
    """

    vector: np.ndarray
    t: float = 0.0

    def __post_init__(self) -> None:
        v = check_array_finite("state", np.array(self.vector, dtype=np.float64).ravel())
        if v.size < 6 or (v.size - 1) % 5:
            raise InvalidParameter(f"state has {v.size} entries; expected 5 N + 1 with N >= 1")
        v.flags.writeable = False
        object.__setattr__(self, "vector", v)
        object.__setattr__(self, "t", check_finite("t", self.t, "s"))

    def retimed(self, t: float) -> CpgState:
        """The same state at time ``t`` [s]. Valid for a periodic teaching signal when the
        shift is a whole number of its periods (e.g. strides 2L), so that a state learned
        over tens of seconds can start a walk at t = 0."""
        return CpgState(self.vector, t)

    @property
    def n(self) -> int:
        """Number of oscillators N."""
        return (self.vector.size - 1) // 5

    def _part(self, k: int) -> np.ndarray:
        return self.vector[k * self.n:(k + 1) * self.n]

    x = property(lambda self: self._part(0), doc="(N,) oscillator x [-].")
    y = property(lambda self: self._part(1), doc="(N,) oscillator y [-].")
    omega = property(lambda self: self._part(2), doc="(N,) intrinsic frequencies [rad/s].")
    alpha = property(lambda self: self._part(3), doc="(N,) output weights [u].")
    phi = property(lambda self: self._part(4), doc="(N,) learned phase differences to 0 [rad].")

    @property
    def alpha_bias(self) -> float:
        """Learned constant offset [u]."""
        return float(self.vector[-1])

    @property
    def radius(self) -> np.ndarray:
        """(N,) ``r_i`` [-]."""
        return np.hypot(self.x, self.y)

    @property
    def phase(self) -> np.ndarray:
        """(N,) ``R_i`` [rad]."""
        return phase(self.x, self.y)

    @property
    def output(self) -> float:
        """``Q = alpha_bias + sum alpha_i x_i`` [u]."""
        return float(self.alpha_bias + self.alpha @ self.x)


def initial_state(
    omega: Any, params: HopfParams | None = None, *, alpha_bias: float = 0.0, t: float = 0.0
) -> CpgState:
    """Oscillators on their limit cycle (``x = sqrt(mu), y = 0``), ``alpha = 0``, and each
    ``phi_i`` equal to the current scaled phase difference, so the coupling starts at rest.

    Args:
        omega: (N,) initial frequencies [rad/s], all > 0.
        params: network constants (only ``mu`` is used).
        alpha_bias: initial offset [u].
        t: initial time [s].
    """
    params = params or HopfParams()
    w = check_array_finite("omega", np.atleast_1d(np.asarray(omega, dtype=float)))
    for i, wi in enumerate(w):
        check_range(f"omega[{i}]", wi, 0.0, params.max_omega, "rad/s", lo_open=True)
    n = w.size
    r_phase = phase(math.sqrt(params.mu), 0.0)  # pi / 2 for every oscillator
    phi = np.angle(np.exp(1j * ((w / w[0]) * r_phase - r_phase)))
    phi[0] = 0.0
    v = np.concatenate([np.full(n, math.sqrt(params.mu)), np.zeros(n), w, np.zeros(n), phi,
                        [check_finite("alpha_bias", alpha_bias, "u")]])
    return CpgState(v, t)


def initial_state_for(
    signal: Any, n_oscillators: int = 4, params: HopfParams | None = None, *, t: float = 0.0
) -> CpgState:
    """Initial state for teaching ``signal`` (an object with ``period`` = step period L [s]).

    Oscillator i starts at the (i+1)-th harmonic ``(i+1) pi / L`` [rad/s], so with the default
    N = 4 and a 5-term Fourier height oscillators 0 and 1 sit on its two terms, and 2, 3 on
    ``3 pi/L, 4 pi/L``: after a switch to half the step period the new terms ``2 pi/L, 4 pi/L``
    already have an oscillator each. ``alpha_bias`` starts at the signal's mean over one stride
    (its C): starting at 0 would present a ~0.25 m error, ``eps F`` of tens of 1/s, which stalls
    the oscillators and drives their frequencies away before the offset is learned.
    """
    if n_oscillators < 1:
        raise InvalidParameter(f"n_oscillators = {n_oscillators} is out of range; expected >= 1")
    period = check_range("signal.period", getattr(signal, "period", math.nan), 0.0, None, "s",
                         lo_open=True)
    omega = math.pi / period * np.arange(1, n_oscillators + 1)
    ts = t + np.linspace(0.0, 2.0 * period, 400, endpoint=False)
    return initial_state(omega, params, alpha_bias=float(np.mean(sample(signal, ts)[0])), t=t)


@dataclasses.dataclass(frozen=True)
class Trajectory:
    """Output of :func:`integrate` on the grid ``t``.

    Attributes:
        state: final state.
        t: (n + 1,) times [s]. p: (n + 1,) teaching signal [u].
        z, zd, zdd: (n + 1,) output Q and its analytic first and second time derivatives
            [u, u/s, u/s^2].
    """

    state: CpgState
    t: np.ndarray
    p: np.ndarray
    z: np.ndarray
    zd: np.ndarray
    zdd: np.ndarray

    @property
    def error(self) -> np.ndarray:
        """(n + 1,) teaching error ``F = P - Q`` [u]."""
        return self.p - self.z


#: Share of a programming window over which the learning gains fade out (at its start) and back
#: in (at its end) [-] (:meth:`Programme.learning_gain`). The fades trade smoothness against
#: accuracy: the learning still acts in them. Measured, largest output error after the window in
#: six seeded 0.8 s -> 0.4 s changes (tests/cpg/test_programming.py) and the paper's change's
#: planned peak |zdd| (10 trials, nao-v5 | nao-rcss3d): 0.1: 0.67 mm, 5.19 | 6.19 m/s^2;
#: 0.15: 0.90 mm, 5.23 | 4.27; 0.2: 1.11 mm, 5.27 | 3.80; 0.25: 1.31 mm, 5.31 | 3.80.
PAUSE_RAMP = 0.15


@dataclasses.dataclass(frozen=True)
class Programme:
    """A programming drive of the network over ``[t_start, t_start + duration]`` [s]: the
    state moves by ``delta`` along the quintic ``s(u) = 10 u^3 - 15 u^4 + 6 u^5``,
    ``u = (t - t_start) / duration`` (:func:`zmpwalk.cpg._kernels.add_program`; ``delta``
    ``(4 N + 1,)``: oscillator turns [rad], then omega [rad/s], alpha [u], phi [rad] and
    alpha_bias [u] moves). ``s'`` and ``s''`` vanish at both ends, so the output and its first
    two derivatives stay continuous where the drive starts and stops."""

    t_start: float
    duration: float
    delta: np.ndarray

    def rates(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(s'(t), s''(t))`` [1/s, 1/s^2]; 0 outside the window."""
        d = self.duration
        u = (np.asarray(t, float) - self.t_start) / d
        inside = (u > 0.0) & (u < 1.0)
        u = np.clip(u, 0.0, 1.0)
        sp = np.where(inside, 30.0 * u**2 * (1.0 - u) ** 2 / d, 0.0)
        spp = np.where(inside, 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / d**2, 0.0)
        return sp, spp

    def learning_gain(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(g(t), g'(t))`` [-, 1/s]: the factor on the learning and coupling gains, 1 outside
        the window, 0 inside but for a quintic smoothstep down over the first and up over the
        last :data:`PAUSE_RAMP` of it (so the output's acceleration stays continuous:
        an abrupt pause would step its velocity by ``eta_bias F + sum eta x_i F x_i``)."""
        d, r = self.duration, PAUSE_RAMP
        u = np.clip((np.asarray(t, float) - self.t_start) / d, 0.0, 1.0)
        v = np.clip(np.minimum(u, 1.0 - u) / r, 0.0, 1.0)
        b = v**3 * (10.0 - 15.0 * v + 6.0 * v**2)
        db = 30.0 * v**2 * (1.0 - v) ** 2 / (r * d) * np.where(u < 0.5, 1.0, -1.0)
        db = np.where((v > 0.0) & (v < 1.0), db, 0.0)
        return 1.0 - b, -db


def integrate(
    state: CpgState, signal: Any, duration: float, params: HopfParams | None = None,
    *, adapt_frequency: bool = True, programme: Programme | None = None,
) -> Trajectory:
    """Integrate the network for ``duration`` [s] while teaching ``signal``.

    Fixed RK4 steps of ``params.step``; a last shorter step lands exactly on
    ``state.t + duration``. The teaching signal is sampled at every half step. With
    ``adapt_frequency=False`` the intrinsic frequencies are held (``domega = 0``); everything
    else (amplitudes, offset, phases, coupling) learns as usual. ``programme`` adds its drive
    (:class:`Programme`) on top of the learning dynamics.

    Raises:
        CpgDiverged: the state became non-finite or exceeded the guards; names time and state.
    """
    params = params or HopfParams()
    duration = check_range("duration", duration, 0.0, None, "s")
    h = params.step
    n = int(math.floor(duration / h + 1e-9))
    rest = duration - n * h
    prm = params.kernel_params(adapt_frequency=adapt_frequency)
    s = np.array(state.vector)
    n_delta = 4 * state.n + 1
    if programme is not None and programme.delta.shape != (n_delta,):
        raise InvalidParameter(f"programme delta has shape {programme.delta.shape}; expected "
                               f"({n_delta},) for {state.n} oscillators")
    delta = np.zeros(n_delta) if programme is None else np.asarray(programme.delta, float)

    def rates(t):
        if programme is None:
            return np.zeros(t.shape), np.zeros(t.shape), np.ones(t.shape), np.zeros(t.shape)
        return (*programme.rates(t), *programme.learning_gain(t))

    t_full = state.t + h * np.arange(n + 1)
    t_half = state.t + 0.5 * h * np.arange(2 * n + 1)
    p_half, _ = sample(signal, t_half)
    _, pd = sample(signal, t_full)
    rh, rf = rates(t_half), rates(t_full)
    z, zd, zdd = np.empty(n + 1), np.empty(n + 1), np.empty(n + 1)
    status, k = _kernels.integrate(s, h, p_half, pd, prm, z, zd, zdd, rh[0], rf[1], rh[2],
                                   rf[3], delta)
    _raise_if_bad(status, state.t + k * h, s)
    p_full = p_half[::2]
    if rest > 1e-12:
        t_end = state.t + duration
        t3 = np.array([t_full[-1], t_full[-1] + 0.5 * rest, t_end])
        ph, _ = sample(signal, t3)
        _, pde = sample(signal, np.array([t_full[-1], t_end]))
        z2, zd2, zdd2 = np.empty(2), np.empty(2), np.empty(2)
        rh, rf = rates(t3), rates(t3[::2])
        status, _ = _kernels.integrate(s, rest, ph, pde, prm, z2, zd2, zdd2, rh[0], rf[1],
                                       rh[2], rf[3], delta)
        _raise_if_bad(status, t_end, s)
        t_full = np.append(t_full, t_end)
        p_full = np.append(p_full, ph[-1])
        z, zd, zdd = np.append(z, z2[1]), np.append(zd, zd2[1]), np.append(zdd, zdd2[1])
    final = CpgState(s, float(t_full[-1]))
    return Trajectory(final, t_full, p_full, z, zd, zdd)


def _raise_if_bad(status: int, t: float, s: np.ndarray) -> None:
    if status == _kernels.OK:
        return
    what = "became non-finite" if status == _kernels.NON_FINITE else "exceeded the divergence guards"
    n = (s.size - 1) // 5
    raise CpgDiverged(
        f"CPG state {what} at t = {t:g} s (max r = {np.nanmax(np.hypot(s[:n], s[n:2 * n])):g}, "
        f"omega = {np.array2string(s[2 * n:3 * n], precision=3)} rad/s, "
        f"alpha = {np.array2string(s[3 * n:4 * n], precision=4)}); "
        "expected a bounded state: lower eps or step, or check the teaching signal"
    )
