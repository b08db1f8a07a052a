"""Online modulation: a stateful CPG stepped with the current teaching signal, and the
planner's height source (:class:`CpgHeightSource`, a :class:`zmpwalk.gait.HeightSource`).

When the speed command changes, only the teaching signal changes; the output ``z = Q`` follows
through the network's dynamics, so it stays continuous (no jump of z; its derivatives stay
bounded, see ``tests/cpg/test_modulation.py``). The planner re-solves at each step start and asks
``predict(t_now, t) -> (z, zd, zdd)``: times up to the current state time come from the recorded
executed output, later ones from integrating a *copy* of the network with the teaching schedule
known at ``t_now``. The real state moves only through :meth:`CpgModulator.advance_to`.

**Frequency re-seed** (``command(..., retune=k)``; an addition to DESIGN 3.4, which stays the
base): at the switch time every intrinsic frequency ``omega_i`` is multiplied by ``k`` (for a
new step period: ``k = L_old / L_new``). The frequency adaptation ``domega = -eps F y / r``
alone re-locks to a new period in many seconds (measured, 0.8 s -> 0.4 s steps: omega still
within 0.2 rad/s of the old values 5 s after the command), so without the re-seed oscillator i
keeps the old (i+1)-th harmonic and the new terms are only picked up by oscillators that happen
to sit on them. Scaling every omega by the same factor keeps the ratios ``omega_i / omega_0`` in
the phase coupling, so the learned shape (alpha, phi) carries over, time-compressed; x, y are
not touched, so z stays continuous and the output's velocity changes only through the phase
rate. Re-seeded at a step boundary of the old speed (a whole number of steps after its origin),
the stride phase ``pi k`` of the old series equals that of a new series phase-locked to that
boundary, so the re-seeded output meets the new steps at the phase they are planned for.

**Held frequencies** (``command(..., hold_frequency=)``; also an addition to DESIGN 3.4): over a
hold the frequency adaptation is off (``domega = 0``; the amplitudes, the offset and the phases
learn as usual, a re-seed still scales the frequencies). The adaptation rule of Righetti &
Ijspeert's adaptive-frequency oscillators, ``domega_i = -eps F y_i / r_i``, locks ``omega_i`` onto
a frequency component of a *periodic* teaching signal: over whole periods the error's projection
on ``y_i`` averages to zero once ``omega_i`` sits on it, and to a signed value that moves it there
otherwise. An error that is not periodic, such as the offset settling after a step of the
teaching signal's C, or a cross-fade between two signals, also projects on ``y_i``, but that
projection points at no component of either signal: it moves each frequency by the transient's
correlation with that oscillator. So a speed change (:func:`command_change`) holds the
frequencies from the command through the C step and through the cross-fade to the new shape,
where the re-seed ramp alone moves them; the re-seeded frequencies are then exactly the ones the
network had locked onto before the command, times the period ratio, and adaptation resumes on
the new periodic signal. Measured on the paper's change (0.10 m, 0.8 s) -> (0.14 m, 0.4 s) with
the shipped learned tables, trial 8, with the adaptation on through both transients (the previous
behaviour): on nao-v5 oscillator 0 drifted 3.96 -> 3.13 rad/s and oscillator 1 7.85 -> 8.30 rad/s
in the 0.48 s from the command to the first new step, so the re-seed gave 5.76 and 16.18 rad/s
instead of 7.92 and 15.70 (nao-rcss3d: 5.92 and 15.97 instead of 7.79 and 15.72). Held, the
re-seeded values are those targets exactly. The adaptation that resumes afterwards still moves
them (nao-v5 oscillator 1: 16.26 rad/s at 9 s, nao-rcss3d 15.78).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from zmpwalk.cpg.network import CpgState, Programme, integrate
from zmpwalk.cpg.params import HopfParams
from zmpwalk.cpg.programming import StoredPattern, programme_delta
from zmpwalk.cpg.teaching import TeachingSchedule
from zmpwalk.errors import InvalidParameter
from zmpwalk.validate import check_finite, check_range

_T_TOL = 1e-9

#: Length of the programming window of :func:`command_change`, as a share of the new step
#: period [-]. Measured on the paper's change (10 trials, shipped tables, planned), peak
#: |zdd| [m/s^2] of the plan nao-v5 | nao-rcss3d: 0.5 (0.2 s): 8.25 | 4.46; 0.75: 5.30 | 3.78;
#: 1.0: 6/10 nao-v5 trials out of RAnklePitch's range (the output up to 7.5 mm above the new
#: height in the window). Without programming (the frequency re-seed alone): 4.83 | 5.2, and
#: 3/10 nao-v5 trials out of LAnklePitch's range 0.8 s into the new steps.
PROGRAMME_SHARE = 0.75


class CpgModulator:
    """The programmed CPG running online.

    Args:
        state: learned network state (its ``t`` is the start time) [s].
        signal: teaching signal in force from the start.
        params: network constants (use the ones it learned with).
        history_duration: how long executed output is kept for ``predict`` [s].
        blend_duration: a new command cross-fades the teaching signal over this time [s]
            (quintic, see :class:`TeachingSchedule`). With 0 the output stays continuous but
            its velocity jumps at the switch by ``dF (eta_bias + eta sum x_i^2 + eps sum
            alpha_i)`` (``dF`` the jump of the teaching signal), a 5 ms finite-difference
            acceleration spike of about 20 m/s^2 for a 1 cm jump; 0.2 s keeps it near the new
            gait's own acceleration. The default 0.2 s is half the shortest step of the grid.
    """

    def __init__(self, state: CpgState, signal: Any, params: HopfParams | None = None,
                 *, history_duration: float = 10.0, blend_duration: float = 0.2) -> None:
        self.params = params or HopfParams()
        self._keep = check_range("history_duration", history_duration, 0.0, None, "s", lo_open=True)
        self._state = state
        self._t_start = state.t
        self.schedule = TeachingSchedule((state.t,), (signal,), blend_duration)
        self._retunes: tuple[tuple[float, float], ...] = ()
        self._holds: tuple[tuple[float, float], ...] = ()
        self._programmes: tuple[tuple[float, float, StoredPattern], ...] = ()
        self._deltas: dict[float, np.ndarray] = {}
        traj = integrate(state, signal, 0.0, self.params)
        self._hist = [np.array([[state.t, traj.z[0], traj.zd[0], traj.zdd[0]]])]

    @property
    def state(self) -> CpgState:
        """Current real state."""
        return self._state

    @property
    def t(self) -> float:
        """Time of the real state [s]."""
        return self._state.t

    def output(self) -> tuple[float, float, float]:
        """``(z, zd, zdd)`` now [u, u/s, u/s^2]."""
        last = self._hist[-1][-1]
        return float(last[1]), float(last[2]), float(last[3])

    @property
    def retunes(self) -> tuple[tuple[float, float], ...]:
        """Scheduled frequency re-seeds ``((t [s], factor [-]), ...)``, executed ones included."""
        return self._retunes

    @property
    def programmes(self) -> tuple[tuple[float, float, StoredPattern], ...]:
        """Programming windows ``((t_start [s], duration [s], pattern), ...)``, executed ones
        included (:mod:`zmpwalk.cpg.programming`)."""
        return self._programmes

    @property
    def holds(self) -> tuple[tuple[float, float], ...]:
        """Intervals ``((t_start, t_end) [s], ...)`` with the frequency adaptation off."""
        return self._holds

    def command(self, signal: Any, t_switch: float | None = None, *,
                retune: float | None = None, retune_duration: float = 0.0,
                hold_frequency: float = 0.0, programme: StoredPattern | None = None,
                programme_duration: float = 0.0) -> None:
        """Teach ``signal`` from ``t_switch`` [s] on (default: now); replaces later commands
        (and their re-seeds).

        Args:
            retune: multiply every intrinsic frequency by this factor [-] from ``t_switch`` on
                (module docstring; None or 1: no re-seed). For a new step period
                ``L_old / L_new``, see :func:`period_ratio`.
            retune_duration: spread the re-seed over this time [s]: ``log omega`` moves along
                the quintic ``s(u)`` of :class:`TeachingSchedule`, one factor per RK4 step. With
                0 the phase rate steps, so the output's velocity jumps (by about ``(k - 1) zd``)
                and its 5 ms finite-difference acceleration spikes (4.5-10 m/s^2 measured in the
                0.8 s -> 0.4 s change); over 0.2 s each RK4 step's share is small.
            hold_frequency: switch the frequency adaptation off (``domega = 0``; a re-seed
                still scales the frequencies) for this long from ``t_switch`` [s]; ``math.inf``:
                until the next command (module docstring: while the teaching signal is a
                transient, not a periodic signal). 0: adapt throughout.
            programme: program the network with this stored pattern (the new signal's learned
                network) over ``programme_duration`` [s] from ``t_switch``
                (:mod:`zmpwalk.cpg.programming`; learning paused in the window). Use it
                without ``retune``: the programme moves the frequencies itself.

        Raises:
            InvalidParameter: ``t_switch`` is before the current state time, ``retune`` is
                not in (0, 10] or would put a frequency above ``params.max_omega``, or
                ``retune_duration`` or ``hold_frequency`` < 0, or ``programme`` comes with
                ``retune`` or with a ``programme_duration`` not > 0.
        """
        t_switch = self.t if t_switch is None else check_finite("t_switch", t_switch, "s")
        if t_switch < self.t - _T_TOL:
            raise InvalidParameter(
                f"t_switch = {t_switch:g} s is in the past; expected >= {self.t:g} s")
        t_switch = max(t_switch, self.t)
        d = check_range("retune_duration", retune_duration, 0.0, None, "s")
        hold = (math.inf if hold_frequency == math.inf
                else check_range("hold_frequency", hold_frequency, 0.0, None, "s"))
        kept = tuple(r for r in self._retunes if r[0] < t_switch - _T_TOL)
        if retune is not None and retune != 1.0:
            k = check_range("retune", retune, 0.0, 10.0, "", lo_open=True)
            top = float(np.max(self._state.omega)) * k * float(np.prod([f for _, f in kept]))
            if top > self.params.max_omega:
                raise InvalidParameter(
                    f"retune = {k:g} puts omega at {top:g} rad/s; expected <= max_omega = "
                    f"{self.params.max_omega:g} rad/s")
            kept = (*kept, *_ramp(t_switch, k, d, self.params.step))
        self._retunes = kept
        progs = tuple(pr for pr in self._programmes if pr[0] < t_switch - _T_TOL)
        if programme is not None:
            if retune is not None and retune != 1.0:
                raise InvalidParameter(
                    f"retune = {retune:g} with a programme; expected None (the programme moves "
                    "the frequencies)")
            pd = check_range("programme_duration", programme_duration, 0.0, None, "s",
                             lo_open=True)
            progs = (*progs, (t_switch, pd, programme))
        self._programmes = progs
        self._deltas = {a: v for a, v in self._deltas.items() if a < t_switch - _T_TOL}
        holds = tuple((a, min(b, t_switch)) for a, b in self._holds if a < t_switch - _T_TOL)
        self._holds = (*holds, (t_switch, t_switch + hold)) if hold > 0.0 else holds
        self.schedule = self.schedule.then(t_switch, signal)

    def advance_to(self, t_target: float) -> None:
        """Integrate the real state to ``t_target`` [s] and record the executed output."""
        t_target = check_finite("t_target", t_target, "s")
        if t_target < self.t - _T_TOL:
            raise InvalidParameter(
                f"t_target = {t_target:g} s is in the past; expected >= {self.t:g} s")
        self._state, rows = self._run(self._state, t_target)
        if rows is not None:
            self._hist.append(rows[1:])
            self._prune()

    def predict(self, t_now: float, t: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(z, zd, zdd)`` [u, u/s, u/s^2] at ``t`` [s] (any shape) as known at ``t_now`` [s]
        (zd linear between samples).

        Times ``<=`` the real state's time come from the executed record (cubic Hermite in z,
        linear in zdd between 1 ms samples); times before the CPG started hold its first
        output with ``zdd = 0``; later times come from a copy integrated with the current
        schedule. The real state is not changed.

        Raises:
            InvalidParameter: ``t_now`` is before the real state's time, or ``t`` asks for
                executed output older than ``history_duration``.
        """
        t_now = check_finite("t_now", t_now, "s")
        if t_now < self.t - _T_TOL:
            raise InvalidParameter(
                f"t_now = {t_now:g} s is before the CPG state time {self.t:g} s; "
                "expected predict before advance_to")
        tq = np.asarray(t, dtype=float)
        hist = np.concatenate(self._hist)
        t_end = float(np.max(tq)) if tq.size else self.t
        if t_end > self.t + _T_TOL:
            _, rows = self._run(self._state, t_end)
            hist = np.concatenate([hist, rows[1:]])
        early = tq < self._t_start - _T_TOL
        oldest = self._t_start if hist[0, 0] <= self._t_start + _T_TOL else hist[0, 0]
        if np.any(tq[~early] < hist[0, 0] - _T_TOL) or (np.any(early) and oldest > self._t_start):
            raise InvalidParameter(
                f"t = {float(np.min(tq)):g} s is older than the kept history; "
                f"expected >= {hist[0, 0]:g} s (raise history_duration)")
        z, zd, zdd = _interp(tq, hist)
        return z, np.where(early, 0.0, zd), np.where(early, 0.0, zdd)

    def _run(self, state: CpgState, t_target: float) -> tuple[CpgState, np.ndarray | None]:
        """Integrate ``state`` to ``t_target`` segment by segment of the schedule (so every
        switch, blend end and re-seed falls on a step boundary; a re-seed at ``tk`` acts on the
        state at ``tk`` before the segment that starts there, so a state integrated up to ``tk``
        is re-seeded once, when it is integrated on; a segment inside a hold runs with the
        frequency adaptation off). Returns the state and rows (t, z, zd, zdd)."""
        retune_at = {tk: f for tk, f in self._retunes}
        ends = [tk for hold in self._holds for tk in hold if math.isfinite(tk)]
        windows = [tk for a, d, _ in self._programmes for tk in (a, a + d)]
        cuts = sorted({tk for tk in (*self.schedule.breakpoints, *retune_at, *ends, *windows)
                       if state.t + _T_TOL < tk < t_target - _T_TOL})
        rows = []
        for t_b in [*cuts, t_target]:
            state = _retuned(state, retune_at)
            if t_b - state.t <= _T_TOL:
                continue
            held = any(a - _T_TOL <= state.t < b - _T_TOL for a, b in self._holds)
            prog = self._programme_at(state)
            traj = integrate(state, self.schedule, t_b - state.t,
                             self.params, adapt_frequency=not held, programme=prog)
            rows.append(np.column_stack([traj.t, traj.z, traj.zd, traj.zdd])[(1 if rows else 0):])
            state = traj.state
        return state, (np.concatenate(rows) if rows else None)

    def _programme_at(self, state: CpgState) -> Programme | None:
        """The drive of the programming window ``state`` is in, or None. Its moves are taken
        from the first state that reaches the window's start (the real state or a planner's
        copy of it: the same trajectory) and kept, so every later segment uses the same."""
        for a, d, pattern in self._programmes:
            if a - _T_TOL <= state.t < a + d - _T_TOL:
                if a not in self._deltas:
                    if abs(state.t - a) > _T_TOL:  # pragma: no cover - windows start on cuts
                        raise RuntimeError(f"programme at {a:g} s entered at {state.t:g} s")
                    self._deltas[a] = programme_delta(state, pattern.at(a, self.params),
                                                      pattern.at(a + d, self.params))
                return Programme(a, d, self._deltas[a])
        return None

    def _prune(self) -> None:
        hist = np.concatenate(self._hist)
        keep = hist[:, 0] >= self.t - self._keep
        keep[-1] = True
        self._hist = [hist[keep]]


class CpgHeightSource:
    """The planner's height source (``zmpwalk.gait.HeightSource``): ``predict(t_now, t) ->
    (z, zd, zdd)`` [m, m/s, m/s^2].

    The planner calls it once per re-solve with ``t_now`` increasing and never asks for
    ``t < t_now``, so each call first advances the real CPG to ``t_now`` (the teaching schedule
    up to ``t_now`` is what was executed) and then predicts the window with a copy. Speed
    commands go to ``self.cpg.command``.
    """

    def __init__(self, cpg: CpgModulator) -> None:
        self.cpg = cpg

    def predict(self, t_now: float, t: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Advance to ``t_now`` [s] if it is later than the CPG time, then predict ``t`` [s]."""
        if t_now > self.cpg.t:
            self.cpg.advance_to(t_now)
        return self.cpg.predict(t_now, t)


def command_change(cpg: CpgModulator, before: Any, after: Any,
                   t_command: float, t_boundary: float, *, retune: bool = True,
                   programme: StoredPattern | None = None) -> None:
    """Command ``cpg`` (running ``before``, a Fourier height with ``C`` and ``period``) to
    ``after`` in two parts (the speed-change experiment's, see
    :func:`zmpwalk.transition.cpg_source`): ``before``'s shape at ``after``'s C from
    ``t_command`` [s] with the frequencies held (module docstring), then ``after`` from
    ``t_boundary`` [s] with the frequencies re-seeded by ``before.period / after.period`` over
    the blend, so the re-seed scales the frequencies locked onto before the command; with
    ``programme`` (``after``'s stored pattern, :mod:`zmpwalk.cpg.programming`) the network is
    instead programmed with it over :data:`PROGRAMME_SHARE` of the first new step (the
    frequencies held meanwhile). Later commands of ``cpg`` are replaced, so a
    schedule is commanded in time order.

    Raises:
        InvalidParameter: ``t_boundary`` before ``t_command``, or either in the CPG's past.
    """
    if t_boundary < t_command - 1e-9:
        raise InvalidParameter(
            f"t_boundary = {t_boundary:g} s is before t_command = {t_command:g} s; expected "
            "the first step of the new speed at or after its command")
    if t_boundary - t_command > 1e-9:
        cpg.command(dataclasses.replace(before, C=after.C), t_switch=t_command,
                    hold_frequency=math.inf)
    blend = cpg.schedule.blend_duration
    if programme is not None:
        window = PROGRAMME_SHARE * float(after.period)
        cpg.command(after, t_switch=t_boundary, hold_frequency=window, programme=programme,
                    programme_duration=window)
        return
    cpg.command(after, t_switch=t_boundary, retune=period_ratio(before, after) if retune else None,
                retune_duration=blend, hold_frequency=blend)


def period_ratio(old: Any, new: Any) -> float:
    """``old.period / new.period`` [-]: the frequency re-seed for a change of step period."""
    return float(old.period) / float(new.period)


def _ramp(t0: float, k: float, duration: float, h: float) -> tuple[tuple[float, float], ...]:
    """Re-seed factors ``((t_j, f_j), ...)`` whose product is ``k``, one per step ``h`` over
    ``duration`` (quintic in ``log omega``); a single ``(t0, k)`` for ``duration`` 0."""
    n = int(math.ceil(duration / h - 1e-9))
    if n <= 1:
        return ((t0, k),)
    u = np.arange(n + 1) / n
    s = u**3 * (10 - 15 * u + 6 * u**2)
    f = np.exp(math.log(k) * np.diff(s))
    return tuple((t0 + j * duration / n, float(f[j])) for j in range(n))


def _retuned(state: CpgState, retune_at: dict[float, float]) -> CpgState:
    """``state`` with its frequencies scaled when a re-seed is due exactly at its time."""
    for tk, f in retune_at.items():
        if abs(state.t - tk) <= _T_TOL:
            n = state.n
            v = np.array(state.vector)
            v[2 * n:3 * n] *= f
            return CpgState(v, state.t)
    return state


def _interp(tq: np.ndarray, hist: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cubic Hermite of z (with zd), linear zd and zdd on the non-uniform grid ``hist[:, 0]``."""
    tg, z, zd, zdd = hist[:, 0], hist[:, 1], hist[:, 2], hist[:, 3]
    flat = np.clip(tq.ravel(), tg[0], tg[-1])
    k = np.clip(np.searchsorted(tg, flat, side="right") - 1, 0, max(len(tg) - 2, 0))
    if len(tg) == 1:
        return np.full(tq.shape, z[0]), np.full(tq.shape, zd[0]), np.full(tq.shape, zdd[0])
    h = tg[k + 1] - tg[k]
    s = (flat - tg[k]) / h
    h00, h10 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s
    h01, h11 = -2 * s**3 + 3 * s**2, s**3 - s**2
    zq = h00 * z[k] + h10 * h * zd[k] + h01 * z[k + 1] + h11 * h * zd[k + 1]
    zdq = (1 - s) * zd[k] + s * zd[k + 1]
    zddq = (1 - s) * zdd[k] + s * zdd[k + 1]
    return zq.reshape(tq.shape), zdq.reshape(tq.shape), zddq.reshape(tq.shape)
