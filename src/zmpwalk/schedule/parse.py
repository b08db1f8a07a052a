"""Speed schedules: ``"T0:L0,P0; T1:L1,P1; ..."`` = from time Tk [s] walk with step length Lk [m]
and step period Pk [s].

Rules (each broken one is an :class:`~zmpwalk.errors.InvalidParameter` whose message names the
entry): entries are separated by ``;`` (one trailing ``;`` is allowed), each is ``T:L,P`` with
finite numbers, the first command is at 0 s, times strictly increase, and every speed is in the
planner's ranges (:data:`zmpwalk.gait.params.STEP_LENGTH_RANGE`, ``STEP_PERIOD_RANGE``). Whether a speed is one the learned heights support, and whether the
commands leave room for their steps, is checked when the walk is planned
(:mod:`zmpwalk.schedule.walk`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait.params import STEP_LENGTH_RANGE, STEP_PERIOD_RANGE

FORMAT = "T:L,P (time [s]: step length [m], step period [s])"


@dataclass(frozen=True)
class Command:
    """Walk at ``step_length`` [m] per ``step_period`` [s] from ``t`` [s] on."""

    t: float
    step_length: float
    step_period: float

    def as_row(self) -> tuple[float, float, float]:
        """``(t_from, L, T)``, the row of :meth:`zmpwalk.gait.StepSequence.from_schedule`."""
        return (self.t, self.step_length, self.step_period)


def _number(text: str, k: int, entry: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise InvalidParameter(
            f"schedule entry {k} {entry!r}: {text.strip()!r} is not a number") from None
    if not math.isfinite(v):
        raise InvalidParameter(f"schedule entry {k} {entry!r}: {text.strip()!r} is not finite")
    return v


def parse_schedule(text: str) -> tuple[Command, ...]:
    """The commands of a schedule string (see the module docstring for the rules).

    >>> parse_schedule("0:0.06,0.6; 4:0.10,0.6")[1]
    Command(t=4.0, step_length=0.1, step_period=0.6)
    """
    entries = [e.strip() for e in str(text).split(";")]
    if len(entries) > 1 and entries[-1] == "":
        entries.pop()
    if entries == [""]:
        raise InvalidParameter(f"schedule {text!r} is empty; expected entries {FORMAT} "
                               "separated by ';'")
    out: list[Command] = []
    for k, entry in enumerate(entries, start=1):
        head, sep, tail = entry.partition(":")
        parts = tail.split(",")
        if not sep or ":" in tail or len(parts) != 2:
            raise InvalidParameter(f"schedule entry {k} {entry!r} is not {FORMAT}")
        t, L, P = (_number(s, k, entry) for s in (head, *parts))
        lo, hi = STEP_LENGTH_RANGE
        if not lo <= L <= hi:
            raise InvalidParameter(f"schedule entry {k} {entry!r}: step length {L:g} m is out of "
                                   f"range; expected {lo:g} <= L <= {hi:g} m")
        lo, hi = STEP_PERIOD_RANGE
        if not lo <= P <= hi:
            raise InvalidParameter(f"schedule entry {k} {entry!r}: step period {P:g} s is out of "
                                   f"range; expected {lo:g} <= P <= {hi:g} s")
        if k == 1 and t != 0.0:
            raise InvalidParameter(
                f"schedule entry 1 {entry!r} starts at {t:g} s; expected the first command at 0 s")
        if out and t <= out[-1].t:
            raise InvalidParameter(
                f"schedule entry {k} {entry!r} at {t:g} s does not come after entry {k - 1} at "
                f"{out[-1].t:g} s; expected strictly increasing times")
        out.append(Command(t, L, P))
    return tuple(out)


def format_schedule(commands) -> str:
    """The schedule string of ``commands`` (inverse of :func:`parse_schedule`)."""
    return "; ".join(f"{c.t:g}:{c.step_length:g},{c.step_period:g}" for c in commands)
