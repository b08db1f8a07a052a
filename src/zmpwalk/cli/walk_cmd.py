"""``zmpwalk walk``: simulate one open-loop walk in MuJoCo and print its measurement terms.

A thin shell over :func:`zmpwalk.sim.episode.run_episode` (a :class:`zmpwalk.walking.WalkSpec`)
and :func:`zmpwalk.schedule.run_schedule`; ``--json`` prints their documents
(:func:`zmpwalk.sim.document.episode_document`, :func:`zmpwalk.schedule.schedule_document`), one
object: every term the runner
returns under its own name (``sum_tau2``, ``joule_energy_J``, ``mech_work_J``, ``cot``,
``distance_m``, ``fallen``, ``time_to_fall_s``, ``zmp_rms_error_m``, ``tracking_rms_rad``, ...),
plus ``status``, ``message``, the walk (``robot``, ``step_length_m``, ``step_period_s``,
``duration_s``), the physics: step ``sim_dt_s`` [s] (``--sim-dt S``, a study option for
convergence checks; default the project's), ``integrator`` (``--integrator``, a study option) and
``substeps`` (physics steps per 5 ms control period), the height used (``height_m``: ``[C, b1, b2, a1, a2]``, ``height_rule``:
``"fixed"``, ``"rule"`` or ``"given"``), ``foot_roll`` (toe-off and heel-strike used;
``--foot-roll``), ``gait`` (``--gait``), ``peak_target_speed_ratio`` (the fastest joint target over its motor's speed
limit, before the servo clips it) and the files written. JSON has no infinity or NaN: such a
value is written as ``null`` (e.g. ``cot`` when the robot made no forward progress).

``--height fixed`` (the default) is the baseline fixed height of
:func:`zmpwalk.sim.baseline_height.baseline_height`: the reach rule's height, lowered in 2 mm
steps until the simulated walk stays up (``baseline_height`` in ``--json``: the height, the rule's,
whether one walked and every height tried); ``--height rule`` walks at the reach rule itself.
``--multibody on|off`` switches the multi-body ZMP correction of the plan (default on); the
terms ``multibody_zmp_max_error_before_m`` / ``multibody_zmp_max_error_m`` give the planned
whole-body ZMP's largest distance from the reference before and after it.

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
exit 2 naming the entry. Schedules walk open loop unless told ``--feedback on`` (then with the
capture-point stepping unless ``--capture-step off``); ``--foot-roll``, ``--gait`` and
``--gait-param`` apply to every step, ``--segment-param "T:NAME=VALUE,..."`` to the steps of the
command at T only (:class:`zmpwalk.schedule.ScheduleGait`; ``foot_roll=1|0`` and the step fields of
:data:`zmpwalk.gait.params.STEP_GAIT_FIELDS`), and with ``--height fixed`` each command's height is
the fixed-height rule of its own gait; ``--height-rise step`` tells the CPG a higher C only at
the command's first step. ``--push``, ``--mass-scale`` and ``--friction`` disturb a schedule
as a constant-speed walk (the terms then carry ``pushes``, ``mass_scale``, ``friction``). The
``segments`` entries also give each command's ``distance_m``,
``commanded_distance_m`` and ``peak_target_speed_ratio`` (with its joint); with options the
document has ``gait_options`` / ``height_rise``.

Balance and disturbances (constant-speed walks): ``--feedback on|off`` switches the balance
feedback (:mod:`zmpwalk.balance` on the batched stepper :mod:`zmpwalk.sim.feedback`; default
:data:`DEFAULT_FEEDBACK`); ``--push "T:FX,FY,FZ:D; ..."`` applies forces [N] at the torso's CoM
(world frame) from T [s] (counted from the start of the planned walk) for D [s];
``--capture-step on|off`` (default on; with the feedback only) switches its capture-point step
adjustment (:mod:`zmpwalk.balance.stepping`: footholds moved when the ankles cannot hold the
DCM); ``--touch-average on|off`` (default on; with the feedback only, issue 12) makes the
controller read each touch zone as its mean over the last control period (on) or at the last
physics step (off; ``touch_average`` in ``--json`` with the feedback; a schedule's feedback reads
them averaged and takes no ``--touch-average``); ``--mass-scale K`` scales the torso's mass and inertia in the simulated model (0.5..2) and
``--friction MU`` sets the sole-floor sliding friction (0.05..2); the plan keeps the nominal robot.
The ``--json`` object then also has ``feedback``, ``pushes`` (``t_s``, ``force_N``,
``duration_s``, ``impulse_Ns``), ``mass_scale`` and ``friction``, with the feedback
``capture_step`` (and with the stepping ``capture_steps``, the landings it moved, and
``max_step_offset_m``); ``fallen`` and
``time_to_fall_s`` say whether and when it fell (a walk through the stepper stops at the fall, so
its energy terms cover the walk up to it). The baseline height (``--height fixed``) is searched
open loop and undisturbed, so both feedback modes walk at the same height. ``--feedback off``
without disturbances is the open-loop runner (:func:`zmpwalk.sim.episode.run_episode`).

Exit codes: 0 when the episode ran (a fall is a measurement, not an error: see ``fallen``);
2 for bad input, including a walk the planner or the IK cannot make (infeasible height,
unreachable step), with one line on stderr; 1 when the simulation itself failed.

The library is imported inside the handlers (planning pulls in SciPy, simulating MuJoCo), so that
``zmpwalk --help`` and bad flags answer at once.
"""

from __future__ import annotations

import argparse
import json
import sys
from contextlib import contextmanager
from dataclasses import replace

from zmpwalk.cli.common import finite_float, float_list, output_file
from zmpwalk.errors import Infeasible, InvalidParameter, Unreachable, ZmpWalkError
from zmpwalk.limits import EPISODE_DURATION, HEIGHT_AMPLITUDE_MAX, HEIGHT_C_MAX, INTEGRATORS
from zmpwalk.robot.registry import ROBOT_NAMES

#: ``--height`` not given: ``fixed`` for a constant-speed walk, ``learned`` for a schedule.
_UNSET = object()

#: Unit of each term in the human table (terms not listed are printed without a unit).
UNITS = {
    "sum_tau2": "N^2 m^2", "joule_energy_J": "J", "mech_work_J": "J", "cot": "",
    "distance_m": "m", "commanded_distance_m": "m", "time_to_fall_s": "s",
    "zmp_rms_error_m": "m", "zmp_rms_error_fsr_m": "m", "tracking_rms_rad": "rad", "com_residual_m": "m", "sim_dt_s": "s",
}
#: Keys of a constant-speed report that its table prints in the header, not as terms.
_HEADER_KEYS = {"status", "message", "robot", "step_length_m", "step_period_s", "duration_s",
                "height_rule", "height_m", "height_model", "files", "baseline_height", "pushes"}
#: Terms the table of a scheduled walk prints, in order.
SCHEDULE_TERMS = ("sum_tau2", "joule_energy_J", "mech_work_J", "cot", "distance_m",
                  "commanded_distance_m", "fallen", "time_to_fall_s", "zmp_rms_error_m")
EXIT_SIM_FAILED = 1
#: ``--feedback`` when not given (constant-speed walks).
DEFAULT_FEEDBACK = "on"


def push_arg(text: str):
    """argparse type of ``--push``: the pushes of ``"T:FX,FY,FZ:D; ..."``."""
    from zmpwalk.sim.disturbance import parse_pushes

    try:
        return parse_pushes(text)
    except InvalidParameter as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def height_arg(text: str):
    """argparse type of ``--height``: ``fixed`` (-> None), ``rule`` (-> ``"rule"``), ``learned``
    (-> ``"learned"``) or five comma-separated floats [m]."""
    if text.strip().lower() == "fixed":
        return None
    if text.strip().lower() == "rule":
        return "rule"
    if text.strip().lower() == "learned":
        return "learned"
    if "," not in text:
        raise argparse.ArgumentTypeError(
            f"{text!r} is neither 'fixed', 'rule', 'learned' nor 5 comma-separated values C,b1,b2,a1,a2")
    return float_list(5)(text)


def schedule_arg(text: str):
    """argparse type of ``--schedule``: the commands of ``"T0:L0,P0; T1:L1,P1; ..."``."""
    from zmpwalk.schedule.parse import parse_schedule

    try:
        return parse_schedule(text)
    except InvalidParameter as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def gait_param_arg(text: str) -> tuple[str, float]:
    """argparse type of ``--gait-param``: ``NAME=VALUE`` (a GaitParams field of
    :data:`zmpwalk.walking.gait_setup.GAIT_PARAM_NAMES`, SI units)."""
    from zmpwalk.walking.spec import check_gait_params

    name, sep, value = text.partition("=")
    if not sep:
        raise argparse.ArgumentTypeError(f"{text!r} is not NAME=VALUE, e.g. toe_off_angle=0.25")
    try:
        return check_gait_params([(name.strip(), value.strip())])[0]
    except InvalidParameter as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def segment_param_arg(text: str) -> tuple[float, tuple[tuple[str, float], ...]]:
    """argparse type of ``--segment-param``: ``T:NAME=VALUE[,NAME=VALUE...]``, the step fields
    of the schedule's command at ``T`` [s] (:func:`zmpwalk.schedule.walk.check_segment_params`)."""
    from zmpwalk.schedule.walk import check_segment_params

    head, sep, tail = text.partition(":")
    pairs = [p.partition("=") for p in tail.split(",")] if sep else []
    if not sep or not pairs or any(not eq or not n.strip() for n, eq, _ in pairs):
        raise argparse.ArgumentTypeError(
            f"{text!r} is not T:NAME=VALUE[,NAME=VALUE...], e.g. 9:foot_roll=1,toe_off_angle=0.25")
    try:
        t = finite_float(head)
        values = [(n.strip(), finite_float(v)) for n, _, v in pairs]
        return check_segment_params([(t, values)])[0]
    except (InvalidParameter, argparse.ArgumentTypeError) as exc:
        raise argparse.ArgumentTypeError(f"{text!r}: {exc}") from None


def size_arg(text: str) -> tuple[int, int]:
    """argparse type of ``--video-size``: ``WIDTHxHEIGHT`` in pixels, in the valid range."""
    from zmpwalk.validate import check_video_size

    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not WIDTHxHEIGHT, e.g. 640x480") from None
    try:
        return check_video_size((w, h))
    except InvalidParameter as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "walk", help="walk a robot in MuJoCo and measure torque, energy, CoP and falls",
        description="Plan a straight walk, turn it into joint targets (whole-body IK), simulate it "
        "open-loop in MuJoCo from the standing keyframe and print the measurement terms.",
        epilog="Non-finite terms (e.g. cot = inf when the robot made no progress) are null in "
        "--json. Exit 2: bad input or a walk that cannot be planned; exit 1: simulation failed.",
    )
    p.add_argument("--robot", choices=ROBOT_NAMES, required=True, help="robot model")
    p.add_argument("--step-length", type=finite_float, default=None, metavar="M",
                   help="forward distance between successive footholds [m], 0..0.30")
    p.add_argument("--step-period", type=finite_float, default=None, metavar="S",
                   help="duration of one step [s], 0.2..2.0")
    p.add_argument("--schedule", type=schedule_arg, default=None, metavar="T:L,P;...",
                   help="speed command changing at times T [s] (first 0, increasing) to step "
                   "length L [m] and period P [s], e.g. '0:0.06,0.6; 4:0.10,0.7'; replaces "
                   "--step-length/--step-period; the height comes from the CPG")
    p.add_argument("--duration", type=finite_float, default=10.0, metavar="S",
                   help=f"planned walk [s], {EPISODE_DURATION[0]:g}..{EPISODE_DURATION[1]:g} "
                   "(default 10; a 0.5 s prelude from the keyframe comes on top)")
    p.add_argument("--height", type=height_arg, default=_UNSET,
                   metavar="fixed|rule|learned|C,b1,b2,a1,a2",
                   help="CoM height: 'fixed' (the baseline fixed height: the highest 2 mm step "
                   "at or below the reach rule whose walk stays up in simulation; default without "
                   "--schedule), 'rule' (the reach rule's height itself), 'learned' (the learned-height model of the robot; default with "
                   f"--schedule) or Fourier coefficients [m], t counted from the first step "
                   f"(0 < C <= {HEIGHT_C_MAX:g}, amplitudes within +-{HEIGHT_AMPLITUDE_MAX:g}); write "
                   "--height=... when the first value is negative (argparse reads '-0.1,...' as "
                   "a flag)")
    p.add_argument("--multibody", choices=("on", "off"), default="on",
                   help="multi-body ZMP correction of the plan (default on): the CoM is shifted "
                   "until the ZMP of the whole-body motion, legs and arms included, follows the "
                   "reference within 0.5 mm; off: the plain pendulum plan")
    p.add_argument("--feedback", choices=("on", "off"), default=None,
                   help=f"balance feedback from the robot's sensors (default {DEFAULT_FEEDBACK}; "
                   "constant-speed walks only)")
    p.add_argument("--capture-step", choices=("on", "off"), default=None,
                   help="with --feedback on: move the next footholds when the ankles cannot hold "
                   "the measured capture point (default on)")
    p.add_argument("--touch-average", choices=("on", "off"), default=None,
                   help="with --feedback on: the controller reads the touch zones as their mean "
                   "over the last 5 ms control period (default on; a step-independent sensor "
                   "reading, issue 12) or at the last physics step (off)")
    p.add_argument("--push", type=push_arg, default=(), metavar="T:FX,FY,FZ:D;...",
                   help="external forces [N] at the torso's CoM (world frame) from T [s] after the "
                   "walk's start for D [s], each |F| <= 500 N and 0 < D <= 10 s, e.g. "
                   "'3.0:30,0,0:0.05'")
    p.add_argument("--mass-scale", type=finite_float, default=1.0, metavar="K",
                   help="torso mass and inertia scale of the simulated robot, 0.5..2 (default 1)")
    p.add_argument("--friction", type=finite_float, default=None, metavar="MU",
                   help="sole-floor sliding friction of the simulated robot, 0.05..2 (default: "
                   "the model's)")
    p.add_argument("--sim-dt", type=finite_float, default=None, metavar="S",
                   help="physics step [s], a study option for convergence checks (default: the "
                   "project's, zmpwalk.sim.model.SIM_DT = 0.000625); it must divide the 5 ms "
                   "control period, e.g. 0.00125 (the previous default, with --integrator "
                   "implicitfast), 0.00015625; constant-speed walks only (the baseline height of "
                   "--height fixed is still chosen at the default step)")
    p.add_argument("--integrator", choices=INTEGRATORS, default=None,
                   help="MuJoCo integrator, a study option for convergence checks (default: the "
                   "project's, zmpwalk.sim.model.INTEGRATOR = 'euler', the servos' damping "
                   "explicit); 'implicitfast' integrates it implicitly (the previous default, "
                   "with --sim-dt 0.00125); constant-speed walks only (the baseline height of "
                   "--height fixed is still chosen with the default)")
    p.add_argument("--foot-roll", choices=("auto", "on", "off"), default="auto",
                   help="toe-off and heel-strike: 'on', 'off', or 'auto' (default: the robot's "
                   "default for the speed, zmpwalk.walking.gait_setup.foot_roll_default)")
    p.add_argument("--gait", choices=("motor-safe", "quintic"), default="motor-safe",
                   help="'motor-safe' (default): cruise swing profile "
                   "(zmpwalk.walking.gait_setup.SWING_RAMP) and a fixed-height rule that also keeps "
                   "every joint target within its motor's speed limit where a height can; "
                   "'quintic': the quintic swing and the knee-only rule (the default before)")
    p.add_argument("--gait-param", type=gait_param_arg, action="append", default=None,
                   metavar="NAME=VALUE",
                   help="replace one gait parameter of the robot's gait (repeatable; opt-in "
                   "studies): swing_height [m], double_support_ratio, swing_ramp, zmp_offset_x [m], "
                   "toe_off_angle / heel_strike_angle [rad] (with --foot-roll on), toe_off_fraction, "
                   "heel_strike_fraction, zmp_travel_x [m]")
    p.add_argument("--segment-param", type=segment_param_arg, action="append", default=None,
                   metavar="T:NAME=VALUE,...",
                   help="with --schedule: the gait of the command at T [s] only (repeatable; "
                   "after --foot-roll and --gait-param): foot_roll=1|0 (the toe-off / heel-strike "
                   "preset on / off), double_support_ratio, toe_off_angle, heel_strike_angle [rad], "
                   "toe_off_fraction, heel_strike_fraction, swing_height [m]; e.g. "
                   "'9:foot_roll=1,toe_off_angle=0.25'")
    p.add_argument("--height-rise", choices=("command", "step"), default=None,
                   help="with --schedule: when the CPG is told a higher C than the previous "
                   "command's: at the command's time ('command', default) or at its first step "
                   "('step': the CoM stays low until the last long step's rear leg has lifted)")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    p.add_argument("--plot", default=None, type=output_file, metavar="PATH",
                   help="PNG plot to write")
    p.add_argument("--video", default=None, type=output_file, metavar="PATH",
                   help="MP4 video to write (~30 fps; written together with --plot: both or "
                   "neither)")
    p.add_argument("--video-size", type=size_arg, default=(640, 480), metavar="WxH",
                   help="video frame size [px], multiples of 8 up to 1280x720 (default 640x480)")
    p.set_defaults(func=run)


@contextmanager
def cannot_plan(what: str):
    """Turn the planner's and the IK's refusals into one bad-input error naming the walk."""
    try:
        yield
    except (Infeasible, Unreachable) as exc:
        raise ZmpWalkError(f"cannot plan {what}: {exc}") from None


def _status_line(report: dict) -> str:
    return f"status: {report['status']}" + (f" ({report['message']})" if report["message"] else "")


def _term_lines(report: dict, keys) -> list[str]:
    """One aligned line per term (None: a non-finite value; for ``friction``, not set: the
    model's own), then the files written."""
    lines = []
    for key in keys:
        value = report.get(key)
        if value is None:
            text = "the model's" if key == "friction" else "inf/undefined"
        else:
            text = f"{value:.6g}" if isinstance(value, float) else str(value)
        lines.append(f"  {key:<24} {text:>14} {UNITS.get(key, '')}".rstrip())
    return lines + [f"  wrote {kind}: {path}" for kind, path in report["files"].items()]


def walk_table(report: dict) -> str:
    """The human table of a constant-speed walk's report."""
    h = report["height_m"]
    return "\n".join([
        f"{report['robot']}: step {report['step_length_m']:g} m every {report['step_period_s']:g} s "
        f"for {report['duration_s']:g} s, height C,b1,b2,a1,a2 = "
        f"{', '.join(f'{v:.4f}' for v in h)} m ({report['height_rule']})",
        _status_line(report),
        *_term_lines(report, [k for k in report if k not in _HEADER_KEYS]),
        *[f"  push from {q['t_s']:g} s for {q['duration_s']:g} s: force "
          f"{', '.join(f'{v:g}' for v in q['force_N'])} N ({q['impulse_Ns']:.3g} N s)"
          for q in report.get("pushes", [])],
    ])


def schedule_table(report: dict) -> str:
    """The human table of a scheduled walk's report."""
    lowered = report["guard_lowered_m"]
    lines = [f"{report['robot']}: schedule {report['schedule']} for {report['duration_s']:g} s "
             f"through the CPG, {report['height_rule']} heights"
             + (f" ({report['height_model']})" if report["height_model"] else "")
             + (f", C lowered {lowered * 1e3:.0f} mm by the reach guard" if lowered else ""),
             _status_line(report)]
    for c, seg in zip(report["commands"], report["segments"] or [{}] * len(report["commands"]),
                      strict=True):
        lines.append(f"  from {c['t_s']:g} s: {c['step_length_m']:g} m / "
                     f"{c['step_period_s']:g} s, C = {c['height_m'][0]:.4f} m, {c['steps']} "
                     f"steps from {c['first_step_s']:.2f} s"
                     + (f", sum_tau2 {seg['sum_tau2']:.4g}" if seg else ""))
    return "\n".join(lines + _term_lines(report, SCHEDULE_TERMS))


def _check_video(args: argparse.Namespace) -> None:
    """Fail on a bad ``--video-size`` or an unusable GL back-end before the simulation."""
    if args.video:
        from zmpwalk.sim import render
        from zmpwalk.sim.video import check_video_size

        check_video_size(args.video_size)
        render.check_render_backend()


def _write_files(args: argparse.Namespace, result, robot: str, save_plot) -> dict[str, str]:
    """The ``--plot`` (``save_plot(path)``) and ``--video`` files of a walk that ran: both or
    neither (staged in one atomic group and renamed together, the slow video first), so a failed
    video leaves no plot and a failed plot no video."""
    if result.status != "ok" or not (args.plot or args.video):
        return {}
    from zmpwalk.atomic import atomic_group

    files: dict[str, str] = {}
    with atomic_group() as group:
        if args.video:
            from zmpwalk.sim import video

            video.write_episode_video(group.path(args.video, ".mp4"), result.record, robot,
                                      size=args.video_size)
            files["video"] = str(args.video)
        if args.plot:
            save_plot(group.path(args.plot, ".png"))
            files["plot"] = str(args.plot)
    return {k: files[k] for k in ("plot", "video") if k in files}


def _finish(result) -> int:
    if result.status != "ok":
        print(f"zmpwalk: error: simulation failed: {result.message}", file=sys.stderr)
        return EXIT_SIM_FAILED
    return 0


def _run_schedule(args: argparse.Namespace, heights) -> int:
    from zmpwalk.schedule import ScheduleGait, format_schedule, run_schedule, schedule_document
    from zmpwalk.schedule.plot import save_schedule_plot

    if heights not in ("learned", None):
        raise InvalidParameter("--schedule takes --height learned or fixed; expected no "
                               "Fourier coefficients (each speed has its own)")
    _check_video(args)
    feedback = args.feedback == "on"  # schedules walk open loop unless told
    if args.capture_step is not None and not feedback:
        raise InvalidParameter(f"--capture-step {args.capture_step} is part of the balance feedback; "
                               "expected --feedback on with it")
    segments: dict[float, list] = {}
    for t, pairs in args.segment_param or ():
        segments.setdefault(t, []).extend(pairs)  # repeated times merge (a name twice is refused)
    gait = ScheduleGait({"auto": None, "on": True, "off": False}[args.foot_roll],
                        args.gait == "motor-safe", tuple(args.gait_param or ()),
                        tuple(segments.items()))
    with cannot_plan(f"{args.robot} on schedule {format_schedule(args.schedule)!r}"):
        sp, result = run_schedule(args.robot, args.schedule, args.duration,
                                  "fixed" if heights is None else "learned", gait=gait,
                                  feedback=feedback, capture_step=args.capture_step != "off",
                                  rise=args.height_rise or "command", pushes=args.push,
                                  mass_scale=args.mass_scale, friction=args.friction)
    files = _write_files(args, result, args.robot, lambda path: save_schedule_plot(path, sp, result))
    report = schedule_document(sp, result, files)
    print(json.dumps(report, allow_nan=False) if args.json else schedule_table(report))
    return _finish(result)


def run(args: argparse.Namespace) -> int:
    from zmpwalk.jsonsafe import json_safe
    from zmpwalk.sim import episode
    from zmpwalk.sim.document import episode_document
    from zmpwalk.walking import WalkSpec

    if args.schedule is not None:
        if args.step_length is not None or args.step_period is not None:
            raise InvalidParameter("--schedule replaces --step-length and --step-period; "
                                   "expected one or the other")
        if args.sim_dt is not None:
            raise InvalidParameter("--sim-dt applies to constant-speed walks; expected no "
                                   "--sim-dt with --schedule")
        if args.integrator is not None:
            raise InvalidParameter("--integrator applies to constant-speed walks; expected no "
                                   "--integrator with --schedule")
        if args.touch_average is not None:  # a schedule's feedback reads them averaged
            raise InvalidParameter("--touch-average applies to constant-speed walks; expected no "
                                   "--touch-average with --schedule")
        return _run_schedule(args, "learned" if args.height is _UNSET else args.height)
    if args.segment_param or args.height_rise:
        raise InvalidParameter("--segment-param and --height-rise are options of a --schedule; "
                               "expected --schedule with them (or --gait-param for a constant-speed "
                               "walk)")
    missing = [f for f, v in (("--step-length", args.step_length),
                              ("--step-period", args.step_period)) if v is None]
    if missing:
        raise InvalidParameter(f"the following arguments are required: {', '.join(missing)} "
                               "(or --schedule)")
    height = None if args.height is _UNSET else args.height
    rule = "fixed" if height is None else height if height in ("rule", "learned") else "given"
    spec = WalkSpec(args.robot, args.step_length, args.step_period,
                    height if rule == "given" else None, args.duration,
                    multibody=args.multibody == "on",
                    foot_roll={"auto": None, "on": True, "off": False}[args.foot_roll],
                    motor_safe=args.gait == "motor-safe",
                    gait_params=tuple(args.gait_param or ()))
    what = f"{spec.robot} at {spec.step_length:g} m / {spec.step_period:g} s"
    for q in args.push:
        if q.t >= spec.duration:
            raise InvalidParameter(f"push time = {q.t:g} s is out of range; expected 0 <= T < "
                                   f"{spec.duration:g} s (the walk's duration)")
    feedback = (args.feedback or DEFAULT_FEEDBACK) == "on"
    if args.capture_step is not None and not feedback:
        raise InvalidParameter(f"--capture-step {args.capture_step} is part of the balance feedback; "
                               "expected --feedback on with it")
    capture = feedback and args.capture_step != "off"
    if args.touch_average is not None and not feedback:
        raise InvalidParameter(f"--touch-average {args.touch_average} is part of the balance "
                               "feedback; expected --feedback on with it")
    touch_average = feedback and args.touch_average != "off"
    variant = args.mass_scale != 1.0 or args.friction is not None
    if variant:
        from zmpwalk.sim.disturbance import check_variant

        check_variant(args.mass_scale, args.friction)  # before any simulation
    baseline = None
    if rule == "fixed":
        from zmpwalk.sim.baseline_height import baseline_height

        with cannot_plan(what):
            baseline = baseline_height(spec, nthread=2)
        spec = replace(spec, height=(baseline.height, 0.0, 0.0, 0.0, 0.0))
    model_spec = None
    if height == "learned":
        from zmpwalk.generalize import load_model

        model = load_model(spec.robot)
        with cannot_plan(what):
            vec = model.predict(spec.step_length, spec.step_period, duration=spec.duration)
        spec, model_spec = replace(spec, height=tuple(float(v) for v in vec)), model.spec
    extra = {}
    if args.sim_dt is not None:
        from zmpwalk.sim.model import check_sim_dt

        extra["sim_dt"] = check_sim_dt(args.sim_dt)
    if args.integrator is not None:
        extra["integrator"] = args.integrator
    _check_video(args)
    with cannot_plan(what):
        if feedback or args.push or variant:
            from zmpwalk.balance import BalanceGains
            from zmpwalk.sim.disturbance import model_variant
            from zmpwalk.sim.feedback import simulate_feedback

            p = episode.prepare(spec, extra.get("sim_dt"), extra.get("integrator"))
            models = [model_variant(p.sm, args.mass_scale, args.friction)] if variant else None
            gains = BalanceGains() if capture else BalanceGains(step=None)
            result = simulate_feedback([p], feedback=feedback, gains=gains, pushes=[args.push],
                                       models=models, record=bool(args.plot or args.video),
                                       touch_average=touch_average)[0]
        else:
            result = episode.run_episode(spec, record=bool(args.plot or args.video), **extra)

    def save_plot(path):
        from zmpwalk.viz.walk_plot import save_walk_plot

        return save_walk_plot(path, result)

    files = _write_files(args, result, spec.robot, save_plot)
    report = episode_document(spec, result, files, model_spec, extra.get("integrator"),
                              extra.get("sim_dt"))
    if model_spec is None:
        report["height_rule"] = rule
    if baseline is not None:
        report["baseline_height"] = json_safe(baseline.as_dict())
    report.update(feedback=feedback, pushes=[q.as_dict() for q in args.push],
                  mass_scale=args.mass_scale, friction=args.friction)
    if feedback:  # the open-loop document stays as it was
        report["capture_step"] = capture
        report["touch_average"] = touch_average
    print(json.dumps(report, allow_nan=False) if args.json else walk_table(report))
    return _finish(result)
