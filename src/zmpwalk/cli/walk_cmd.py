"""``zmpwalk walk``: simulate one open-loop walk in MuJoCo and print its measurement terms.

A thin shell over :func:`zmpwalk.sim.episode.run_episode`. ``--json`` prints one object: every term
the runner returns under its own name (``sum_tau2``, ``joule_energy_J``, ``mech_work_J``, ``cot``,
``distance_m``, ``fallen``, ``time_to_fall_s``, ``zmp_rms_error_m``, ``tracking_rms_rad``, ...),
plus ``status``, ``message``, the walk (``robot``, ``step_length_m``, ``step_period_s``,
``duration_s``), the height used (``height_m``: ``[C, b1, b2, a1, a2]``, ``height_rule``:
``"fixed"`` or ``"given"``) and the files written. JSON has no infinity or NaN: such a value
is written as ``null`` (e.g. ``cot`` when the robot made no forward progress).

``--height learned`` takes the Fourier terms from the learned-height model of the robot
(:func:`zmpwalk.generalize.load_model`: regression over the shipped learned table, reach-guarded);
``height_rule`` is then ``"learned"`` and ``height_model`` names the model. A speed outside the
model's region exits 2 with a message naming the speed and the region.

``--schedule "T0:L0,P0; T1:L1,P1; ..."`` (instead of ``--step-length``/``--step-period``) walks
with a speed command changing at the given times, the height from the CPG
(:mod:`zmpwalk.schedule`; heights ``learned`` by default, or ``fixed``). Its ``--json`` object has
the episode terms, ``schedule``, ``commands`` (per command: ``t_s``, ``step_length_m``,
``step_period_s``, ``height_m``, ``first_step_s``, ``steps``), ``segments`` (``sum_tau2`` per
command's steps, adding up to the total), ``guard_lowered_m`` and ``files``. Malformed schedules
exit 2 naming the entry.

Exit codes: 0 when the episode ran (a fall is a measurement, not an error: see ``fallen``);
2 for bad input, including a walk the planner or the IK cannot make (infeasible height,
unreachable step), with one line on stderr; 1 when the simulation itself failed.
"""

from __future__ import annotations

import argparse
import json
import math
import sys

from zmpwalk.cli.common import finite_float, float_list

#: ``--height`` not given: ``fixed`` for a constant-speed walk, ``learned`` for a schedule.
_UNSET = object()

#: Robots the runner knows (kept here so that ``--help`` does not import the models).
ROBOTS = ("nao-v5", "nao-rcss3d")
#: Unit of each term in the human table (terms not listed are printed without a unit).
UNITS = {
    "sum_tau2": "N^2 m^2", "joule_energy_J": "J", "mech_work_J": "J", "cot": "",
    "distance_m": "m", "commanded_distance_m": "m", "time_to_fall_s": "s",
    "zmp_rms_error_m": "m", "tracking_rms_rad": "rad", "com_residual_m": "m",
}
EXIT_SIM_FAILED = 1


def height_arg(text: str):
    """argparse type of ``--height``: ``fixed`` (-> None), ``learned`` (-> ``"learned"``) or
    five comma-separated floats [m]."""
    if text.strip().lower() == "fixed":
        return None
    if text.strip().lower() == "learned":
        return "learned"
    if "," not in text:
        raise argparse.ArgumentTypeError(
            f"{text!r} is neither 'fixed', 'learned' nor 5 comma-separated values C,b1,b2,a1,a2")
    return float_list(5)(text)


def schedule_arg(text: str):
    """argparse type of ``--schedule``: the commands of ``"T0:L0,P0; T1:L1,P1; ..."``."""
    from zmpwalk.errors import InvalidParameter
    from zmpwalk.schedule.parse import parse_schedule

    try:
        return parse_schedule(text)
    except InvalidParameter as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def size_arg(text: str) -> tuple[int, int]:
    """argparse type of ``--video-size``: ``WIDTHxHEIGHT`` in pixels."""
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not WIDTHxHEIGHT, e.g. 640x480") from None
    return w, h


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "walk", help="walk a robot in MuJoCo and measure torque, energy, CoP and falls",
        description="Plan a straight walk, turn it into joint targets (whole-body IK), simulate it "
        "open-loop in MuJoCo from the standing keyframe and print the measurement terms.",
        epilog="Non-finite terms (e.g. cot = inf when the robot made no progress) are null in "
        "--json. Exit 2: bad input or a walk that cannot be planned; exit 1: simulation failed.",
    )
    p.add_argument("--robot", choices=ROBOTS, required=True, help="robot model")
    p.add_argument("--step-length", type=finite_float, default=None, metavar="M",
                   help="forward distance between successive footholds [m], 0..0.30")
    p.add_argument("--step-period", type=finite_float, default=None, metavar="S",
                   help="duration of one step [s], 0.2..2.0")
    p.add_argument("--schedule", type=schedule_arg, default=None, metavar="T:L,P;...",
                   help="speed command changing at times T [s] (first 0, increasing) to step "
                   "length L [m] and period P [s], e.g. '0:0.06,0.6; 4:0.10,0.7'; replaces "
                   "--step-length/--step-period; the height comes from the CPG")
    p.add_argument("--duration", type=finite_float, default=10.0, metavar="S",
                   help="planned walk [s], 2..120 (default 10; a 0.5 s prelude from the keyframe "
                   "comes on top)")
    p.add_argument("--height", type=height_arg, default=_UNSET,
                   metavar="fixed|learned|C,b1,b2,a1,a2",
                   help="CoM height: 'fixed' (the robot's fixed-height rule; default without "
                   "--schedule), 'learned' (the learned-height model of the robot; default with "
                   "--schedule) or Fourier coefficients [m], t counted from the first step; write "
                   "--height=... when the first value is negative (argparse reads '-0.1,...' as "
                   "a flag)")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    p.add_argument("--plot", default=None, metavar="PATH", help="PNG plot to write")
    p.add_argument("--video", default=None, metavar="PATH", help="MP4 video to write (~30 fps)")
    p.add_argument("--video-size", type=size_arg, default=(640, 480), metavar="WxH",
                   help="video frame size [px], multiples of 8 up to 1280x720 (default 640x480)")
    p.set_defaults(func=run)


def json_safe(value):
    """``value`` with NumPy scalars made Python ones and non-finite floats made None (-> null)."""
    if isinstance(value, dict):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [json_safe(v) for v in value]
    if hasattr(value, "item") and not isinstance(value, str):  # NumPy scalar or 0-d array
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def walk_report(spec, result, files: dict[str, str]) -> dict:
    """The ``--json`` object of one episode (see the module docstring)."""
    from zmpwalk.walking import height_terms

    return json_safe({
        "status": result.status,
        "message": result.message,
        "robot": spec.robot,
        "step_length_m": spec.step_length,
        "step_period_s": spec.step_period,
        "duration_s": spec.duration,
        "height_rule": "fixed" if spec.height is None else "given",
        "height_m": height_terms(spec).tolist(),
        **result.terms,
        "files": files,
    })


def _table(report: dict) -> str:
    h = report["height_m"]
    lines = [
        f"{report['robot']}: step {report['step_length_m']:g} m every {report['step_period_s']:g} s "
        f"for {report['duration_s']:g} s, height C,b1,b2,a1,a2 = "
        f"{', '.join(f'{v:.4f}' for v in h)} m ({report['height_rule']})",
        f"status: {report['status']}" + (f" ({report['message']})" if report["message"] else ""),
    ]
    skip = {"status", "message", "robot", "step_length_m", "step_period_s", "duration_s",
            "height_rule", "height_m", "height_model", "files"}
    for key, value in report.items():
        if key in skip:
            continue
        text = "inf/undefined" if value is None else (
            f"{value:.6g}" if isinstance(value, float) else str(value))
        lines.append(f"  {key:<24} {text:>14} {UNITS.get(key, '')}".rstrip())
    lines += [f"  wrote {kind}: {path}" for kind, path in report["files"].items()]
    return "\n".join(lines)


def _learned_height(args):
    from zmpwalk.errors import Infeasible, Unreachable, ZmpWalkError
    from zmpwalk.generalize import load_model
    from zmpwalk.walking import WalkSpec

    WalkSpec(args.robot, args.step_length, args.step_period, duration=args.duration)  # ranges
    model = load_model(args.robot)
    try:
        vec = model.predict(args.step_length, args.step_period, duration=args.duration)
    except (Infeasible, Unreachable) as exc:
        raise ZmpWalkError(f"cannot plan {args.robot} at {args.step_length:g} m / "
                           f"{args.step_period:g} s: {exc}") from None
    return tuple(float(v) for v in vec), model.spec


def schedule_report(sp, result, files: dict[str, str]) -> dict:
    """The ``--json`` object of a scheduled walk (see the module docstring)."""
    from zmpwalk.schedule import format_schedule, segment_energy

    return json_safe({
        "status": result.status, "message": result.message, "robot": sp.robot,
        "schedule": format_schedule(sp.commands), "duration_s": sp.duration,
        "height_rule": sp.height_rule, "height_model": sp.model,
        "guard_lowered_m": sp.lowered_m,
        "commands": [{"t_s": c.t, "step_length_m": c.step_length, "step_period_s": c.step_period,
                      "height_m": h.tolist(), "first_step_s": b, "steps": n}
                     for c, h, b, n in zip(sp.commands, sp.heights, sp.boundaries, sp.steps,
                                           strict=True)],
        **result.terms,
        "segments": segment_energy(sp, result.record) if result.record is not None else [],
        "files": files,
    })


def _run_schedule(args: argparse.Namespace, heights) -> int:
    from zmpwalk.errors import Infeasible, InvalidParameter, Unreachable, ZmpWalkError
    from zmpwalk.schedule import format_schedule, run_schedule

    if heights not in ("learned", None):
        raise InvalidParameter("--schedule takes --height learned or fixed; expected no "
                               "Fourier coefficients (each speed has its own)")
    if args.video:
        from zmpwalk.sim.video import check_video_size

        check_video_size(args.video_size)
    try:
        sp, result = run_schedule(args.robot, args.schedule, args.duration,
                                  "fixed" if heights is None else "learned")
    except (Infeasible, Unreachable) as exc:
        raise ZmpWalkError(f"cannot plan {args.robot} on schedule "
                           f"{format_schedule(args.schedule)!r}: {exc}") from None
    files: dict[str, str] = {}
    if result.status == "ok" and args.plot:
        from zmpwalk.schedule.plot import save_schedule_plot

        files["plot"] = str(save_schedule_plot(args.plot, sp, result))
    if result.status == "ok" and args.video:
        from zmpwalk.sim.video import write_episode_video

        write_episode_video(args.video, result.record, args.robot, size=args.video_size)
        files["video"] = str(args.video)
    report = schedule_report(sp, result, files)
    if args.json:
        print(json.dumps(report, allow_nan=False))
    else:
        lines = [f"{sp.robot}: schedule {report['schedule']} for {sp.duration:g} s through the "
                 f"CPG, {sp.height_rule} heights" + (f" ({sp.model})" if sp.model else "")
                 + (f", C lowered {sp.lowered_m * 1e3:.0f} mm by the reach guard"
                    if sp.lowered_m else ""),
                 f"status: {result.status}" + (f" ({result.message})" if result.message else "")]
        for c, seg in zip(report["commands"], report["segments"] or [{}] * len(sp.commands),
                          strict=True):
            lines.append(f"  from {c['t_s']:g} s: {c['step_length_m']:g} m / "
                         f"{c['step_period_s']:g} s, C = {c['height_m'][0]:.4f} m, {c['steps']} "
                         f"steps from {c['first_step_s']:.2f} s"
                         + (f", sum_tau2 {seg['sum_tau2']:.4g}" if seg else ""))
        for key in ("sum_tau2", "joule_energy_J", "mech_work_J", "cot", "distance_m",
                    "commanded_distance_m", "fallen", "time_to_fall_s", "zmp_rms_error_m"):
            v = report.get(key)
            text = "inf/undefined" if v is None else f"{v:.6g}" if isinstance(v, float) else str(v)
            lines.append(f"  {key:<24} {text:>14} {UNITS.get(key, '')}".rstrip())
        lines += [f"  wrote {kind}: {path}" for kind, path in files.items()]
        print("\n".join(lines))
    if result.status != "ok":
        print(f"zmpwalk: error: simulation failed: {result.message}", file=sys.stderr)
        return EXIT_SIM_FAILED
    return 0


def run(args: argparse.Namespace) -> int:
    from zmpwalk.errors import Infeasible, InvalidParameter, Unreachable, ZmpWalkError
    from zmpwalk.sim.episode import run_episode
    from zmpwalk.walking import WalkSpec

    if args.schedule is not None:
        if args.step_length is not None or args.step_period is not None:
            raise InvalidParameter("--schedule replaces --step-length and --step-period; "
                                   "expected one or the other")
        return _run_schedule(args, "learned" if args.height is _UNSET else args.height)
    missing = [f for f, v in (("--step-length", args.step_length),
                              ("--step-period", args.step_period)) if v is None]
    if missing:
        raise InvalidParameter(f"the following arguments are required: {', '.join(missing)} "
                               "(or --schedule)")
    height, model_spec = (None if args.height is _UNSET else args.height), None
    if height == "learned":
        height, model_spec = _learned_height(args)
    spec = WalkSpec(robot=args.robot, step_length=args.step_length,
                       step_period=args.step_period, height=height, duration=args.duration)
    if args.video:
        from zmpwalk.sim.video import check_video_size

        check_video_size(args.video_size)  # fail before the simulation, not after it
    try:
        result = run_episode(spec, record=bool(args.plot or args.video))
    except (Infeasible, Unreachable) as exc:
        raise ZmpWalkError(
            f"cannot plan {spec.robot} at {spec.step_length:g} m / {spec.step_period:g} s: {exc}"
        ) from None
    files: dict[str, str] = {}
    if result.status == "ok" and args.plot:
        from zmpwalk.viz.walk_plot import save_walk_plot

        files["plot"] = str(save_walk_plot(args.plot, result))
    if result.status == "ok" and args.video:
        from zmpwalk.sim.video import write_episode_video

        write_episode_video(args.video, result.record, spec.robot, size=args.video_size)
        files["video"] = str(args.video)
    report = walk_report(spec, result, files)
    if model_spec is not None:
        report["height_rule"] = "learned"
        report = {**report, "height_model": model_spec}
    print(json.dumps(report, allow_nan=False) if args.json else _table(report))
    if result.status != "ok":
        print(f"zmpwalk: error: simulation failed: {result.message}", file=sys.stderr)
        return EXIT_SIM_FAILED
    return 0
