"""``zmpwalk walk``: simulate one open-loop walk in MuJoCo and print its measurement terms.

A thin shell over :func:`zmpwalk.sim.episode.run_episode`. ``--json`` prints one object: every term
the runner returns under its own name (``sum_tau2``, ``joule_energy_J``, ``mech_work_J``, ``cot``,
``distance_m``, ``fallen``, ``time_to_fall_s``, ``zmp_rms_error_m``, ``tracking_rms_rad``, ...),
plus ``status``, ``message``, the walk (``robot``, ``step_length_m``, ``step_period_s``,
``duration_s``), the height used (``height_m``: ``[C, b1, b2, a1, a2]``, ``height_rule``:
``"fixed"`` or ``"given"``) and the files written. JSON has no infinity or NaN: such a value
is written as ``null`` (e.g. ``cot`` when the robot made no forward progress).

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
    """argparse type of ``--height``: ``fixed`` (-> None) or five comma-separated floats [m]."""
    if text.strip().lower() == "fixed":
        return None
    if "," not in text:
        raise argparse.ArgumentTypeError(
            f"{text!r} is neither 'fixed' nor 5 comma-separated values C,b1,b2,a1,a2")
    return float_list(5)(text)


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
    p.add_argument("--step-length", type=finite_float, required=True, metavar="M",
                   help="forward distance between successive footholds [m], 0..0.30")
    p.add_argument("--step-period", type=finite_float, required=True, metavar="S",
                   help="duration of one step [s], 0.2..2.0")
    p.add_argument("--duration", type=finite_float, default=10.0, metavar="S",
                   help="planned walk [s], 2..120 (default 10; a 0.5 s prelude from the keyframe "
                   "comes on top)")
    p.add_argument("--height", type=height_arg, default=None, metavar="fixed|C,b1,b2,a1,a2",
                   help="CoM height: 'fixed' (default: the robot's fixed-height rule) or Fourier "
                   "coefficients [m], t counted from the first step; write --height=... when the "
                   "first value is negative (argparse reads '-0.1,...' as a flag)")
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
    return json_safe({
        "status": result.status,
        "message": result.message,
        "robot": spec.robot,
        "step_length_m": spec.step_length,
        "step_period_s": spec.step_period,
        "duration_s": spec.duration,
        "height_rule": "fixed" if spec.height is None else "given",
        "height_m": spec.height_vector().tolist(),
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
            "height_rule", "height_m", "files"}
    for key, value in report.items():
        if key in skip:
            continue
        text = "inf/undefined" if value is None else (
            f"{value:.6g}" if isinstance(value, float) else str(value))
        lines.append(f"  {key:<24} {text:>14} {UNITS.get(key, '')}".rstrip())
    lines += [f"  wrote {kind}: {path}" for kind, path in report["files"].items()]
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    from zmpwalk.errors import Infeasible, Unreachable, ZmpWalkError
    from zmpwalk.sim.episode import EpisodeSpec, run_episode

    spec = EpisodeSpec(robot=args.robot, step_length=args.step_length,
                       step_period=args.step_period, height=args.height, duration=args.duration)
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
    print(json.dumps(report, allow_nan=False) if args.json else _table(report))
    if result.status != "ok":
        print(f"zmpwalk: error: simulation failed: {result.message}", file=sys.stderr)
        return EXIT_SIM_FAILED
    return 0
