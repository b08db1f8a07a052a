"""Teaching the CPG: present a signal until the error F is small, keep the learned state.

Learning is embedded in the network's ODE (dynamic Hebbian learning, DESIGN 3.4); this module
only runs it window by window and decides convergence: the RMS of ``F = P - Q`` over one window
(default one stride, ``2 L``) must stay below ``tol_ratio`` times the signal's amplitude (half its
peak-to-peak excursion) for ``settle_windows`` consecutive windows.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from zmpwalk.cpg.network import CpgState, initial_state_for, integrate
from zmpwalk.cpg.params import HopfParams
from zmpwalk.cpg.teaching import sample
from zmpwalk.errors import InvalidParameter
from zmpwalk.validate import check_range


@dataclasses.dataclass(frozen=True)
class LearnResult:
    """Outcome of :func:`learn`.

    Attributes:
        state: learned state at the end of teaching (keep it: it is the programmed CPG).
        converged: whether the error criterion was met before ``max_duration``.
        duration: teaching time used [s].
        tolerance: RMS error threshold [u] (``tol_ratio * amplitude``).
        amplitude: half peak-to-peak of the teaching signal over one window [u].
        error_log: (K, 2) rows ``(window end time [s], RMS F over the window [u])``.
    """

    state: CpgState
    converged: bool
    duration: float
    tolerance: float
    amplitude: float
    error_log: np.ndarray

    @property
    def final_error(self) -> float:
        """RMS error of the last window [u]."""
        return float(self.error_log[-1, 1])


def learn(
    signal: Any,
    state: CpgState | None = None,
    params: HopfParams | None = None,
    *,
    n_oscillators: int = 4,
    tol_ratio: float = 0.01,
    window: float | None = None,
    settle_windows: int = 2,
    max_duration: float = 120.0,
) -> LearnResult:
    """Teach ``signal`` until converged or ``max_duration`` [s] has passed.

    Args:
        signal: teaching signal (``pos``/``vel`` object or callable of time [s]).
        state: start state; default :func:`initial_state_for` ``(signal, n_oscillators)``
            (needs ``signal.period``).
        params: network constants.
        n_oscillators: N when ``state`` is not given.
        tol_ratio: RMS error tolerance relative to the amplitude [-].
        window: error window [s]; default one stride ``2 * signal.period``.
        settle_windows: consecutive windows under tolerance required.
        max_duration: teaching time limit [s]; not converged by then gives ``converged=False``.

    Raises:
        CpgDiverged: the network diverged (never returns NaN).
    """
    params = params or HopfParams()
    check_range("tol_ratio", tol_ratio, 0.0, 1.0, "", lo_open=True)
    check_range("max_duration", max_duration, 0.0, None, "s", lo_open=True)
    if settle_windows < 1:
        raise InvalidParameter(f"settle_windows = {settle_windows} is out of range; expected >= 1")
    if window is None:
        period = getattr(signal, "period", None)
        if period is None:
            raise InvalidParameter("window = None needs signal.period; expected a window [s]")
        window = 2.0 * float(period)
    window = check_range("window", window, params.step, None, "s")
    state = state if state is not None else initial_state_for(signal, n_oscillators, params)
    ts = state.t + np.linspace(0.0, window, 2001)
    p = sample(signal, ts)[0]
    amplitude = 0.5 * float(p.max() - p.min())
    tolerance = tol_ratio * (amplitude if amplitude > 0.0 else max(abs(float(p.mean())), 1e-9))

    t0 = state.t
    log: list[tuple[float, float]] = []
    under = 0
    n_windows = max(1, math.ceil(max_duration / window - 1e-9))
    for _ in range(n_windows):
        traj = integrate(state, signal, window, params)
        state = traj.state
        rms = float(np.sqrt(np.mean(traj.error[1:] ** 2)))
        log.append((state.t, rms))
        under = under + 1 if rms < tolerance else 0
        if under >= settle_windows:
            break
    return LearnResult(state, under >= settle_windows, state.t - t0, tolerance, amplitude,
                       np.array(log))
