"""The JSON document of one episode: its walk, the height it used and its measured terms."""

from __future__ import annotations

from zmpwalk.jsonsafe import json_safe
from zmpwalk.physics import physics_document
from zmpwalk.walking import WalkSpec, height_terms
from zmpwalk.walking.gait_setup import foot_roll_default
from zmpwalk.walking.swing_choice import walk_preset


def episode_document(spec: WalkSpec, result, files: dict[str, str] | None = None,
                     model_spec: str | None = None, integrator: str | None = None,
                     sim_dt: float | None = None) -> dict:
    """The strict-JSON document of one episode (``zmpwalk walk --json``).

    Keys: ``status``, ``message``, the walk (``robot``, ``step_length_m``, ``step_period_s``,
    ``duration_s``), ``sim_dt_s`` (the physics step used [s]), ``height_rule`` (``"fixed"``: the rule, ``"given"``: ``spec.height``,
    ``"learned"``: given by the model ``model_spec``), ``height_m`` ``[C, b1, b2, a1, a2]``,
    ``foot_roll`` (toe-off and heel-strike used), ``gait_params`` (only when the walk sets
    any, :attr:`~zmpwalk.walking.WalkSpec.gait_params`), ``gait`` (``"motor-safe"``, the default, or ``"quintic"``),
    ``swing_preset`` (the motor-safe flat-footed walk's swing, :mod:`zmpwalk.walking.swing_choice`;
    None otherwise), every term of ``result`` under its own name, ``files`` (what was written), and
    ``height_model`` when ``model_spec`` is given, then the physics: ``integrator``,
    ``substeps`` (physics steps per 5 ms control period) and ``cone`` (with ``sim_dt_s``,
    :func:`zmpwalk.physics.physics_document`). The physics is the one the episode ran with, or for
    a walk that did not run (e.g. out of reach) the one it would have: ``integrator`` / ``sim_dt``
    as asked (``--integrator`` / ``--sim-dt``, study options), else the default (the project's or
    ``ZMPWALK_PHYSICS``'s). Non-finite values are None.
    """
    physics = physics_document(getattr(result, "integrator", None) or integrator,
                               getattr(result, "sim_dt", None) or sim_dt)
    roll = (spec.foot_roll if spec.foot_roll is not None
            else foot_roll_default(spec.robot, spec.step_length, spec.step_period))
    report = {
        "status": result.status,
        "message": result.message,
        "robot": spec.robot,
        "step_length_m": spec.step_length,
        "step_period_s": spec.step_period,
        "duration_s": spec.duration,
        "sim_dt_s": physics["sim_dt_s"],
        "height_rule": ("fixed" if spec.height is None else
                        "given" if model_spec is None else "learned"),
        "height_m": height_terms(spec).tolist(),
        "foot_roll": roll,
        "gait": "motor-safe" if spec.motor_safe else "quintic",
        "swing_preset": walk_preset(spec.robot, spec.step_length, spec.step_period,
                                    spec.motor_safe, roll, dict(spec.gait_params)),
        **result.terms,
        "files": files or {},
    }
    if spec.gait_params:  # only when given: the default document keeps its keys
        report["gait_params"] = dict(spec.gait_params)
    if model_spec is not None:
        report["height_model"] = model_spec
    report["integrator"] = physics["integrator"]
    report["substeps"] = physics["substeps"]
    report["cone"] = physics["cone"]
    return json_safe(report)

