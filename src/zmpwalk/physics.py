"""The process-wide physics override ``ZMPWALK_PHYSICS`` (pure Python, no MuJoCo import).

The project's physics (integrator, step and contact friction cone, :mod:`zmpwalk.sim.model`:
``euler`` at 0.625 ms, ``pyramidal``) is used by every walk that names none.
``ZMPWALK_PHYSICS="INTEGRATOR:SIM_DT[:CONE]"`` (e.g. ``implicitfast:0.00125``, the previous
default, to reproduce the numbers measured with it, or ``euler:0.000625:elliptic`` for MuJoCo's
elliptic friction cone; without ``CONE`` the project's) replaces it for a whole process and the
worker processes it starts, so that one setting
regenerates everything with another physics: ``walk``, ``learn``, ``reproduce``
(learning, baselines, robustness, savings, generalisation) and the benchmarks. Dask workers
started separately need the same variable in their environment.

Every document records the physics it used: ``walk --json`` (and ``--schedule``) reports
``sim_dt_s``, ``integrator``, ``substeps`` and ``cone``; ``learn``/``reproduce`` write ``physics``
(:func:`physics_document`) into ``results.json`` (and the learned tables' provenance), and
``report.md`` says it in its first paragraph. The project's values live here, in pure Python, so
that the MuJoCo-free core can record them; :mod:`zmpwalk.sim.model` (which says why these values)
re-exports them.
"""

from __future__ import annotations

import os

from zmpwalk.errors import InvalidParameter
from zmpwalk.limits import CONES, INTEGRATORS
from zmpwalk.validate import check_range

#: The environment variable (unset or empty: the project's physics).
PHYSICS_ENV = "ZMPWALK_PHYSICS"
#: The project's integrator and physics step [s] (why: :mod:`zmpwalk.sim.model`).
INTEGRATOR = "euler"
SIM_DT = 0.000625
#: The project's contact friction cone (MuJoCo's default; why: :mod:`zmpwalk.sim.model`).
CONE = "pyramidal"
#: Control period [s] (the paper's dt).
CTRL_DT = 0.005
#: Physics steps accepted by :func:`check_sim_dt` [s] (a study range: 0.05 ms .. the control period).
SIM_DT_RANGE = (5e-5, CTRL_DT)
#: ``source`` of :func:`physics_document`: the project's values, the override, or a caller's.
SOURCES = ("project", PHYSICS_ENV, "given")


def check_sim_dt(sim_dt: float, ctrl_dt: float = CTRL_DT) -> float:
    """``sim_dt`` [s] if it lies in :data:`SIM_DT_RANGE` and divides ``ctrl_dt`` into a whole
    number of physics steps (to 1e-9 relative); raises InvalidParameter naming the value."""
    v = check_range("sim_dt", sim_dt, *SIM_DT_RANGE, "s")
    n = ctrl_dt / v
    if abs(n - round(n)) > 1e-9 * n:
        raise InvalidParameter(
            f"sim_dt = {v:g} s does not divide the control period {ctrl_dt:g} s into whole "
            f"physics steps; use {ctrl_dt:g} s / n, e.g. {ctrl_dt / 2:g}, {ctrl_dt / 4:g}, {ctrl_dt / 8:g} s")
    return ctrl_dt / round(n)


def _override() -> tuple[str, float, str] | None:
    """``(integrator, sim_dt, cone)`` of :data:`PHYSICS_ENV` (see :func:`physics_override`)."""
    raw = os.environ.get(PHYSICS_ENV, "").strip()
    if not raw:
        return None
    parts = raw.split(":")
    name, dt = parts[0], parts[1] if len(parts) > 1 else ""
    cone = parts[2] if len(parts) == 3 else CONE
    try:
        value = float(dt)
    except ValueError:
        value = float("nan")
    if (len(parts) not in (2, 3) or name not in INTEGRATORS or not value > 0.0
            or value == float("inf") or cone not in CONES):
        raise InvalidParameter(
            f"{PHYSICS_ENV} = {raw!r}; expected INTEGRATOR:SIM_DT[:CONE] with INTEGRATOR one of "
            f"{', '.join(INTEGRATORS)}, SIM_DT a step in seconds and CONE one of {', '.join(CONES)}, "
            "e.g. 'implicitfast:0.00125' or 'euler:0.000625:elliptic'")
    return name, value, cone


def physics_override() -> tuple[str, float] | None:
    """``(integrator, sim_dt [s])`` from :data:`PHYSICS_ENV`, or None when it is unset or empty.

    Raises:
        InvalidParameter: the value is not ``INTEGRATOR:SIM_DT[:CONE]`` with an integrator of
            :data:`zmpwalk.limits.INTEGRATORS`, a finite positive step (its divisibility of the
            control period is checked where the model is loaded) and a cone of
            :data:`zmpwalk.limits.CONES`.
    """
    o = _override()
    return None if o is None else (o[0], o[1])


def default_cone() -> str:
    """The contact friction cone of every walk: :data:`PHYSICS_ENV`'s when it names one, else
    :data:`CONE` (raises InvalidParameter as :func:`physics_override`)."""
    o = _override()
    return CONE if o is None else o[2]


def default_physics() -> tuple[str, float]:
    """``(integrator, sim_dt [s])`` of a walk that names none: the override :data:`PHYSICS_ENV`
    when set (its step checked by :func:`check_sim_dt`), else :data:`INTEGRATOR`, :data:`SIM_DT`."""
    o = physics_override()
    return (INTEGRATOR, SIM_DT) if o is None else (o[0], check_sim_dt(o[1]))


def substeps(sim_dt: float, ctrl_dt: float = CTRL_DT) -> int:
    """Physics steps per control period (``sim_dt`` as :func:`check_sim_dt` accepts it)."""
    return int(round(ctrl_dt / sim_dt))


def physics_document(integrator: str | None = None, sim_dt: float | None = None) -> dict:
    """The physics a run uses, as its documents record it: ``integrator``, ``sim_dt_s`` [s],
    ``ctrl_dt_s`` [s], ``substeps`` (physics steps per control period), ``cone`` (the contact
    friction cone, :func:`default_cone`: a walk names none) and ``source``
    (:data:`SOURCES`: ``"project"``, :data:`PHYSICS_ENV`, or ``"given"`` when the caller names
    either value). ``integrator`` / ``sim_dt`` None: :func:`default_physics`'s."""
    d_int, d_dt = default_physics()
    given = integrator is not None or sim_dt is not None
    dt = d_dt if sim_dt is None else check_sim_dt(sim_dt)
    return {"integrator": d_int if integrator is None else integrator, "sim_dt_s": dt,
            "ctrl_dt_s": CTRL_DT, "substeps": substeps(dt), "cone": default_cone(),
            "source": "given" if given else PHYSICS_ENV if physics_override() else "project"}
