"""The process-wide physics override ``ZMPWALK_PHYSICS`` (pure Python, no MuJoCo import).

The project's physics (integrator and step, :mod:`zmpwalk.sim.model`: ``euler`` at 0.625 ms) is
used by every walk that names none. ``ZMPWALK_PHYSICS="INTEGRATOR:SIM_DT"`` (e.g.
``implicitfast:0.00125``, the previous default, to reproduce the numbers measured with it)
replaces it for a whole process and the worker processes it starts, so that one setting
regenerates everything with another physics: ``walk``, ``learn``, ``reproduce``
(learning, baselines, robustness, savings, generalisation) and the benchmarks. Dask workers
started separately need the same variable in their environment. Documents that depend on it
say so: ``walk --json`` reports ``sim_dt_s`` and (when not the project's) ``integrator``,
``learn``/``reproduce`` add ``physics`` to ``results.json`` when the override is set.
"""

from __future__ import annotations

import os

from zmpwalk.errors import InvalidParameter
from zmpwalk.limits import INTEGRATORS

#: The environment variable (unset or empty: the project's physics).
PHYSICS_ENV = "ZMPWALK_PHYSICS"


def physics_override() -> tuple[str, float] | None:
    """``(integrator, sim_dt [s])`` from :data:`PHYSICS_ENV`, or None when it is unset or empty.

    Raises:
        InvalidParameter: the value is not ``INTEGRATOR:SIM_DT`` with an integrator of
            :data:`zmpwalk.limits.INTEGRATORS` and a finite positive step (the step's divisibility
            of the control period is checked where the model is loaded).
    """
    raw = os.environ.get(PHYSICS_ENV, "").strip()
    if not raw:
        return None
    name, sep, dt = raw.partition(":")
    try:
        value = float(dt)
    except ValueError:
        value = float("nan")
    if not sep or name not in INTEGRATORS or not value > 0.0 or value == float("inf"):
        raise InvalidParameter(
            f"{PHYSICS_ENV} = {raw!r}; expected INTEGRATOR:SIM_DT with INTEGRATOR one of "
            f"{', '.join(INTEGRATORS)} and SIM_DT a step in seconds, e.g. 'implicitfast:0.00125'")
    return name, value


def physics_document() -> dict | None:
    """``{"integrator": ..., "sim_dt_s": ..., "source": PHYSICS_ENV}`` when the override is set."""
    o = physics_override()
    return None if o is None else {"integrator": o[0], "sim_dt_s": o[1], "source": PHYSICS_ENV}
