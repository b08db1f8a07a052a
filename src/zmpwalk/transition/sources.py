"""Height sources of a speed change, one per method, all faded in and out like a plain walk.

* :class:`SwitchedFourier`: the Fourier height of the first speed, then that of the second from
  ``t_switch`` on. With ``t_switch`` = the command time it is the paper's abrupt switch (Fig. 11);
  with ``t_switch`` = the first step of the new speed it is the latched switch. z jumps by
  ``F2(t_switch) - F1(t_switch)``.
* :func:`cpg_source`: the programmed CPG (:mod:`zmpwalk.cpg`), taught the first speed before the
  walk; its teaching signal switches at the command time and its output ``(z, zd, zdd)`` is the
  height (paper Fig. 10). For the horizontal solve the planner gets future z by integrating a copy
  of the CPG forward with the planned teaching schedule (:class:`zmpwalk.cpg.CpgHeightSource`).

The CPG's output is floored by :class:`FloorGuard` (default on, :data:`CPG_FLOOR_WIDTH`): it never
goes below the lowest height either speed's own Fourier height reaches (:func:`fourier_floor`), the
lowest height the plan is known to reach at those speeds. Measured without it (nao-v5, learned
tables, (0.10, 0.8) -> (0.14, 0.4), change at 4 s): the old speed's step-harmonic amplitude
(b2 = -7.2 mm) survives the frequency re-seed and the offset overshoots, so in the first second of
the new steps z runs up to 10 mm below the new table's lowest point (222.6 vs 230.0 mm) and the
stance ankle leaves its range (LAnklePitch 0.035-0.054 rad past -1.189 rad) in 10/10 trials
(with the CPG's frequency hold, :mod:`zmpwalk.cpg.modulation`: 1.9-5.4 mm below, 0.0008-0.022 rad
past, still 10/10).

Every source is wrapped in :class:`Faded`: ``z = c + e(t) (z_src - c)`` with the envelope ``e`` of
:class:`zmpwalk.gait.envelope.FadedHeight` (0 -> 1 over the 0.5 s before the first step, 1 -> 0
over the 0.5 s after the last landing) and ``c`` the first speed's offset during the fade-in, the
second's during the fade-out, so the robot starts and ends at rest exactly as a constant-speed
walk does (:func:`zmpwalk.walking.walk_height`). The change must lie between the two fades.
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass
from typing import Any

import numpy as np

from zmpwalk.cpg import CpgHeightSource, CpgModulator, HopfParams, LearnResult, learn
from zmpwalk.cpg.modulation import command_change  # also zmpwalk.transition.command_change
from zmpwalk.cpg.programming import StoredPattern
from zmpwalk.gait import FourierHeight
from zmpwalk.gait.envelope import FadedHeight
from zmpwalk.walking.targets import HEIGHT_FADE_DURATION

#: Offset learning rate of the CPG while it runs online [1/s]. It learns the first speed with the
#: default :class:`HopfParams` (``eta_bias = 0.5/s``: slow enough not to steal the fundamental from
#: oscillator 0 while learning from scratch); once programmed it runs with ``eta_bias = 4/s``, so
#: the offset follows a change of C with a time constant of 0.25 s. Measured (default heights,
#: change at 4 s): with 0.5/s the CoM stays up to 9 mm above the new speed's heights for a second
#: and the longer steps' legs run 1-4 mm out of reach (nao-v5 and nao-rcss3d, both speed pairs);
#: 2/s still fails by 0.4-1 mm on two of the four; 4/s plans all four, peak |zdd| 0.45-0.66 m/s^2.
ONLINE_ETA_BIAS = 4.0

#: Cross-fade of the CPG's teaching signal at a command [s] (CpgModulator's default: half the
#: shortest step of the grid; with 0 the output's velocity jumps, see CpgModulator).
CPG_BLEND_DURATION = 0.2

#: Width of :class:`FloorGuard`'s smooth corner [m]: heights ``CPG_FLOOR_WIDTH`` or more above the
#: floor pass unchanged; below, the height bends C2-smoothly onto the floor (its curvature adds at
#: most ``0.75 zd^2 / width`` to |zdd|; a height exactly at the floor is lifted by 0.1875 width).
#: Measured on the paper's change (10 trials, open loop, regenerated tables, with the CPG's
#: frequency hold), CPG failures / peak |zdd| [m/s^2] nao-v5 | nao-rcss3d: 1.5 mm 0 / 12.5 |
#: 2 falls / 16.4; 3 mm 0 / 6.9 | 1 fall / 8.6; 6 mm 0 / 5.7 | 0 / 5.0 (without the floor: nao-v5
#: 10/10 and nao-rcss3d 6/10 out of the ankle range; before the hold 6 mm gave 0 / 6.1 | 1 fall /
#: 4.8). A corner below the floor (z unchanged down to the floor, at least 3 mm under it) left
#: nao-v5's ankle range 10/10 (measured before the hold).
CPG_FLOOR_WIDTH = 0.006

#: Program the CPG with the new speed's stored pattern at the first new step
#: (:mod:`zmpwalk.cpg.programming`) instead of the frequency re-seed alone.
PROGRAMMED = True


@dataclass(frozen=True)
class FloorGuard:
    """``source`` kept at or above ``floor`` [m] by a C2 smooth maximum (a HeightSource).

    ``z_g = f + w h((z - f) / w)`` with ``h(x) = 0`` for ``x <= -1``, ``x`` for ``x >= 1`` and
    ``2 u^3 - u^4`` (``u = (x + 1) / 2``) between: ``z_g >= f`` always, ``z_g = z`` wherever
    ``z >= f + w``; ``zd_g = h' zd``, ``zdd_g = h'' zd^2 / w + h' zdd``. Pointwise in time, so
    the planner's preview and the executed height are the same function of the source's.
    """

    source: Any
    floor: float
    width: float = CPG_FLOOR_WIDTH

    def predict(self, t_now: float, t: np.ndarray):
        z, zd, zdd = (np.asarray(v, float) for v in self.source.predict(t_now, t))
        w = self.width
        x = np.clip((z - self.floor) / w, -1.0, 1.0)
        u = 0.5 * (x + 1.0)
        h = np.where(z - self.floor >= w, (z - self.floor) / w, 2 * u**3 - u**4)
        dh = np.where(z - self.floor >= w, 1.0, 3 * u**2 - 2 * u**3)
        ddh = np.where(z - self.floor >= w, 0.0, 3 * u * (1 - u))
        return self.floor + w * h, dh * zd, ddh * zd**2 / w + dh * zdd


def fourier_floor(*heights: FourierHeight, samples: int = 2001) -> float:
    """The lowest value [m] any of ``heights`` takes over one stride (``2 T``), sampled densely
    (2001 points: within 0.01 mm of the true minimum for the table's harmonics)."""
    lows = []
    for f in heights:
        t = f.t0 + np.linspace(0.0, 2.0 * f.period, samples)
        lows.append(float(np.min(f.predict(0.0, t)[0])))
    return min(lows)


@dataclass(frozen=True)
class SwitchedFourier:
    """``before`` until ``t_switch`` [s], ``after`` from then on (a HeightSource)."""

    before: FourierHeight
    after: FourierHeight
    t_switch: float

    def predict(self, t_now: float, t: np.ndarray):
        t = np.asarray(t, float)
        a, b = self.before.predict(t_now, t), self.after.predict(t_now, t)
        late = t >= self.t_switch - 1e-9  # a switch on a sample time takes that sample
        return tuple(np.where(late, y, x) for x, y in zip(a, b, strict=True))


@dataclass(frozen=True)
class Faded:
    """``source`` with its oscillation faded in over ``[on_start, on_end]`` about ``c_on`` [m] and
    out over ``[off_start, off_end]`` about ``c_off`` [m] (times [s]); a HeightSource.

    ``zd = e' (z - c) + e zd_src``, ``zdd = e'' (z - c) + 2 e' zd_src + e zdd_src``.
    """

    source: Any
    on_start: float
    on_end: float
    off_start: float
    off_end: float
    c_on: float
    c_off: float

    def envelope(self, t):
        """``(e, e', e'')`` [-], [1/s], [1/s^2] at times ``t`` [s]."""
        dummy = FourierHeight.fixed(1.0)
        return FadedHeight(dummy, self.on_start, self.on_end, self.off_start,
                           self.off_end).envelope(t)

    def predict(self, t_now: float, t: np.ndarray):
        t = np.asarray(t, float)
        z, zd, zdd = (np.asarray(v, float) for v in self.source.predict(t_now, t))
        e, de, dde = self.envelope(t)
        c = np.where(t < 0.5 * (self.on_end + self.off_start), self.c_on, self.c_off)
        osc = z - c
        return c + e * osc, de * osc + e * zd, dde * osc + 2 * de * zd + e * zdd


def faded(source: Any, c_on: float, c_off: float, first_step_time: float,
          last_landing: float) -> Faded:
    """Wrap ``source`` with the walk's fade-in before ``first_step_time`` and fade-out after
    ``last_landing`` [s] (each :data:`HEIGHT_FADE_DURATION` long)."""
    f = HEIGHT_FADE_DURATION
    return Faded(source, first_step_time - f, first_step_time, last_landing, last_landing + f,
                 c_on, c_off)


@functools.lru_cache(maxsize=32)
def _learned(signal: FourierHeight, params: HopfParams) -> LearnResult:
    return learn(signal, params=params)


def learned_cpg(signal: FourierHeight, params: HopfParams | None = None) -> LearnResult:
    """The CPG taught ``signal`` from its default initial state (cached; deterministic).

    The learned state's time is a whole number of strides ``2 L`` after the start, so it is
    retimed to 0 by the caller without changing the phase (``CpgState.retimed``).
    """
    return _learned(signal, params or HopfParams())


def stored_pattern(signal: FourierHeight, params: HopfParams | None = None) -> StoredPattern:
    """``signal``'s learned network (:func:`learned_cpg`) as a stored pattern, retimed to t = 0:
    a whole number of strides ``2 L`` earlier, so in the same phase (learning runs whole strides
    from t = 0)."""
    res = learned_cpg(signal, params)
    stride = 2.0 * signal.period
    shift = res.state.t - round(res.state.t / stride) * stride
    if abs(shift) > 1e-6:  # pragma: no cover - learn() always runs whole strides from t = 0
        raise RuntimeError(f"learned CPG time {res.state.t:g} s is not a whole number of strides")
    return StoredPattern(res.state.retimed(0.0), signal, stride)


def cpg_source(before: FourierHeight, after: FourierHeight, t_command: float,
               params: HopfParams | None = None, *, online_eta_bias: float | None = ONLINE_ETA_BIAS,
               blend_duration: float = CPG_BLEND_DURATION,
               t_boundary: float | None = None,
               retune: bool = True, programmed: bool = PROGRAMMED) -> tuple[CpgHeightSource, LearnResult]:
    """A fresh planner height source: the CPG taught ``before`` with ``params``, then run online
    with ``eta_bias = online_eta_bias`` [1/s] (None: keep ``params``') and commanded ``after``.
    Returns the source (stateful: one per plan) and the learning record.

    Without ``t_boundary`` the teaching signal switches to ``after`` at ``t_command`` [s] and
    the frequencies adapt by DESIGN 3.4 alone. With ``t_boundary`` [s] (the first step of the new
    speed, a whole number of old steps after ``before.t0``; ``after`` phase-locked to it):

    1. from ``t_command`` the CPG is taught ``before``'s shape at ``after``'s offset C: the
       offset has until the new steps to settle (``eta_bias`` 4/s: time constant 0.25 s). Lower
       is where the longer steps of a change need the CoM; measured (0.10, 0.8) -> (0.14, 0.4),
       the CPG output was still 8 mm above the new height 0.45 s into the new steps and nao-v5's
       legs ran out of reach by up to 0.28 mm. The frequencies are held meanwhile
       (``hold_frequency``): the offset's settling is a transient, not a periodic signal to
       lock onto (:mod:`zmpwalk.cpg.modulation`);
    2. from ``t_boundary`` it is taught ``after``; with ``programmed`` (the default) the network
       is programmed with ``after``'s stored pattern (:func:`stored_pattern`,
       :mod:`zmpwalk.cpg.programming`) over :data:`zmpwalk.cpg.modulation.PROGRAMME_SHARE` of
       the new step. Without it every oscillator frequency is re-seeded by
       ``before.period / after.period`` over the blend (:meth:`zmpwalk.cpg.CpgModulator.command`,
       ``retune``, ``retune_duration``; held over the blend too, so the re-seed scales the
       frequencies locked onto before the command): without that the oscillators stay within
       0.2 rad/s of the old frequencies 5 s on (``retune=False``: no re-seed).
    """
    params = params or HopfParams()
    res = learned_cpg(before, params)
    state = stored_pattern(before, params).state
    if online_eta_bias is not None:
        params = dataclasses.replace(params, eta_bias=online_eta_bias)
    cpg = CpgModulator(state, before, params, blend_duration=blend_duration)
    if t_boundary is None:
        cpg.command(after, t_switch=t_command)
    else:
        command_change(cpg, before, after, t_command, t_boundary, retune=retune,
                       programme=stored_pattern(after) if programmed else None)
    return CpgHeightSource(cpg), res
