"""Programming the running network with a stored pattern (an addition to DESIGN 3.4).

A programmable CPG stores what it learned in its parameters: once taught a teaching signal, the
network's frequencies ``omega``, weights ``alpha``, phase differences ``phi`` and offset, together
with its oscillators' phases, reproduce that signal (Righetti & Ijspeert 2006). A speed change
needs the network to produce the *new* speed's learned height from the first new step on. Left to
the learning rules it does not: measured on the paper's change (0.10 m, 0.8 s) -> (0.14 m, 0.4 s),
nao-v5's shipped tables, with the frequency re-seed and hold of :mod:`zmpwalk.cpg.modulation`, the
output was still 6.5-6.9 mm from the new Fourier height 1.5-3 s after the first new step (10
trials), oscillator 0 drifted from 7.67 to 6.77 rad/s (the new stride frequency is 7.85 rad/s), and
3/10 trials drove nao-v5's ankle out of its range at 0.8 s into the new steps. Faster amplitude
learning made it worse (``eta`` 4/s: 2 of the 4 trials tried still out of range and 8 mm late; 8/s
and 16/s: the planned CoM falls faster than gravity). The shape of a new gait takes the learning
rules seconds because each oscillator's phase relative to oscillator 0 moves only through the weak
Kuramoto coupling. Programmed (below), the paper's change plans and walks on both robots in 10/10
trials, open loop and with the feedback (planned peak |zdd| 5.2 m/s^2 on nao-v5, 4.3 on nao-rcss3d;
the re-seed alone: 4.8 and 5.2).

So at a speed change the network is *programmed*: the new speed's teaching signal is learned
offline from the default initial state (as the first speed's is,
:func:`zmpwalk.transition.learned_cpg`), kept as a :class:`StoredPattern`, and over a window of
``duration`` the running network's parameters move to the stored ones and each oscillator turns
onto the stored oscillator's phase, along the quintic ``s(u)``
(:class:`zmpwalk.cpg.network.Programme`). The learning is paused in the window: every learning rule
and the coupling are multiplied by a gain that fades to 0 over the window's first 15 % and back to
1 over its last (:meth:`~zmpwalk.cpg.network.Programme.learning_gain`; an abrupt pause steps the
output's velocity by ``eta_bias F + sum_i eta x_i^2 F``: 3-4 m/s^2 finite-difference spikes
measured), and the frequencies are held. The drive alone moves the state, so at the window's end
the state is the stored network's up to what the learning did in the two fades, and the learning
resumes on a signal it already reproduces. The output stays ``Q = alpha_bias + sum alpha_i x_i`` of
the one network throughout, continuous with continuous first and second derivatives (``s'`` and
``s''`` vanish at both ends of the window; the analytic derivatives include the drive's terms).

The turn of oscillator ``i`` is ``wrap(R*_i(t_e) - R_i(t_s) - (omega_i + omega*_i) d / 2)``: the
stored oscillator's phase at the window's end ``t_e`` (the stored network integrated there: its
phase advances at the signal's harmonic, which its intrinsic ``omega*_i`` only ripples about) less
where the running oscillator gets by its own frequency, which ramps from ``omega_i`` to
``omega*_i`` (the quintic's mean over the window is 1/2), so both phases agree at the window's end.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from zmpwalk.cpg.network import CpgState, integrate
from zmpwalk.cpg.params import HopfParams
from zmpwalk.validate import check_range


def wrap(a: Any) -> np.ndarray:
    """Angles [rad] wrapped into (-pi, pi]."""
    a = np.asarray(a, float)
    return np.pi - np.mod(np.pi - a, 2.0 * np.pi)


@dataclasses.dataclass(frozen=True)
class StoredPattern:
    """A network learned on ``signal`` (a teaching signal periodic with ``stride`` [s]), in phase
    with it at ``state.t``: any time a whole number of strides after another such time is one too
    (e.g. the learned state retimed to 0, :meth:`zmpwalk.cpg.CpgState.retimed`)."""

    state: CpgState
    signal: Any
    stride: float

    def __post_init__(self) -> None:
        check_range("stride", self.stride, 0.0, None, "s", lo_open=True)

    def at(self, t: float, params: HopfParams) -> CpgState:
        """The stored network at time ``t`` [s]: retimed to the last whole stride at or before
        ``t`` and taught ``signal`` from there (with ``params``) up to ``t``."""
        n = math.floor((t - self.state.t) / self.stride + 1e-9)
        start = self.state.retimed(self.state.t + n * self.stride)
        return integrate(start, self.signal, max(t - start.t, 0.0), params).state


def programme_delta(state: CpgState, start: CpgState, end: CpgState) -> np.ndarray:
    """The moves ``(4 N + 1,)`` that take ``state`` (at the window's start) onto the stored
    network, given as ``start`` and ``end``, the stored network at the window's start and end:
    oscillator turns (module docstring), then the differences of omega, alpha, phi (wrapped)
    and alpha_bias at the start."""
    if start.n != state.n or end.n != state.n:
        raise ValueError(f"the stored network has {start.n} oscillators; expected {state.n}")
    duration = end.t - start.t
    d_omega = start.omega - state.omega
    turn = wrap(end.phase - state.phase - 0.5 * duration * (state.omega + start.omega))
    return np.concatenate([turn, d_omega, start.alpha - state.alpha,
                           wrap(start.phi - state.phi), [start.alpha_bias - state.alpha_bias]])
