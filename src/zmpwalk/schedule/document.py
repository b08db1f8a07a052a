"""The JSON document of a scheduled walk: its commands, heights, per-command energy and terms."""

from __future__ import annotations

from zmpwalk.jsonsafe import json_safe
from zmpwalk.physics import physics_document
from zmpwalk.schedule.parse import format_schedule
from zmpwalk.schedule.walk import ScheduledPlan, segment_energy, segment_motion


def schedule_document(sp: ScheduledPlan, result, files: dict[str, str] | None = None) -> dict:
    """The strict-JSON document of a scheduled walk (``zmpwalk walk --schedule ... --json``).

    Keys: ``status``, ``message``, ``robot``, ``schedule`` (its text), ``duration_s``, ``sim_dt_s`` [s]
    (with ``integrator`` and ``substeps`` at the end: the physics it ran with, or would have),
    ``height_rule``, ``height_model``, ``guard_lowered_m``, ``commands`` (per command: ``t_s``,
    ``step_length_m``, ``step_period_s``, ``height_m``, ``first_step_s``, ``steps``), every term
    of ``result``, ``segments`` (:func:`segment_energy` and :func:`segment_motion` per command;
    empty without a record) and ``files``; with gait options (:class:`ScheduleGait`) also
    ``gait_options`` (``foot_roll``, ``motor_safe``, ``gait_params``, ``segments``), and with
    ``rise="step"`` ``height_rise``. A closed-loop walk's terms
    carry ``feedback``, ``capture_step``, ``touch_average`` and the stepping's counts (as
    ``zmpwalk walk``'s).
    """
    segments = []
    if result.record is not None:
        segments = [{**e, **m} for e, m in zip(segment_energy(sp, result.record),
                                               segment_motion(sp, result.record), strict=True)]
    physics = physics_document(getattr(result, "integrator", None), getattr(result, "sim_dt", None))
    extra = {} if sp.gait.is_default else {"gait_options": sp.gait.as_dict()}
    if sp.rise != "command":
        extra["height_rise"] = sp.rise
    return json_safe({
        "status": result.status, "message": result.message, "robot": sp.robot,
        "schedule": format_schedule(sp.commands), "duration_s": sp.duration,
        "sim_dt_s": physics["sim_dt_s"],
        "height_rule": sp.height_rule, "height_model": sp.model,
        "guard_lowered_m": sp.lowered_m,
        "commands": [{"t_s": c.t, "step_length_m": c.step_length, "step_period_s": c.step_period,
                      "height_m": h.tolist(), "first_step_s": b, "steps": n}
                     for c, h, b, n in zip(sp.commands, sp.heights, sp.boundaries, sp.steps,
                                           strict=True)],
        **result.terms,
        "segments": segments,
        **extra,
        "files": files or {},
        "integrator": physics["integrator"], "substeps": physics["substeps"], "cone": physics["cone"],
    })
