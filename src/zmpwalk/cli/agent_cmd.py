"""``zmpwalk agent``: walk as a league agent in a running rcsssmj server and report the terms.

Plans the walk as ``zmpwalk walk`` does (same planner, height choices ``fixed`` / ``rule`` /
``learned`` / Fourier terms, whole-body IK), joins the server
at ``--host:--port`` as ``--robot``, beams, stands up into the walk's first posture and walks,
sending every joint's target with PD gains each 20 ms cycle and damping the torso's attitude
(:mod:`zmpwalk.league.balance`). ``--json`` prints the terms of ``zmpwalk walk`` under the same
names (energy from the commanded PD law, distance from the perceived torso, the same fall rule),
plus the walk, the heights, the gains and ``server``. Exit 2 with one line: bad input, server not
reachable, protocol error, robot not installed.
"""

from __future__ import annotations

import argparse
import json

from zmpwalk.cli.common import finite_float
from zmpwalk.cli.walk_cmd import _UNSET, height_arg, schedule_arg
from zmpwalk.jsonsafe import json_safe


def register(subparsers) -> None:
    from zmpwalk.league.export import LEAGUE_ROBOT

    p = subparsers.add_parser(
        "agent", help="walk as an agent of the RoboCup 3D league server (rcsssmj)",
        description="Join a running rcsssmj server over TCP and walk the planned gait there.")
    p.add_argument("--host", default="127.0.0.1", help="server address (default 127.0.0.1)")
    p.add_argument("--port", type=int, default=60000, help="server agent port (default 60000)")
    p.add_argument("--robot", choices=(LEAGUE_ROBOT,), default=LEAGUE_ROBOT,
                   help="league robot (installed by `zmpwalk league setup`)")
    p.add_argument("--step-length", type=finite_float, default=None, metavar="M",
                   help="forward distance between footholds [m], 0..0.30")
    p.add_argument("--step-period", type=finite_float, default=None, metavar="S",
                   help="duration of one step [s], 0.2..2.0")
    p.add_argument("--schedule", type=schedule_arg, default=None, metavar="T:L,P;...",
                   help="speed command changing at times T (as in `zmpwalk walk --schedule`)")
    p.add_argument("--height", type=height_arg, default=_UNSET,
                   metavar="fixed|rule|learned|C,b1,b2,a1,a2",
                   help="CoM height as in `zmpwalk walk`: fixed (the baseline height that walks "
                   "in our simulator; default), rule (the reach rule), learned (default with "
                   "--schedule) or Fourier terms [m]")
    p.add_argument("--duration", type=finite_float, default=10.0, metavar="S",
                   help="planned walk [s], 2..120 (default 10; ~1.5 s stand-up before it)")
    p.add_argument("--feedback", choices=("on", "off"), default="on",
                   help="attitude damping on the supporting ankles (default on)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--plot", default=None, metavar="PATH",
                   help="PNG of the perceived torso trajectory beside the plan")
    p.set_defaults(func=run)


def agent_report(lw, args, cfg) -> dict:
    w = lw.walk
    rep = {"status": "ok", "message": "", "robot": args.robot, "server": f"{args.host}:{args.port}",
           "duration_s": w.duration, "height_rule": w.height_rule, "height_m": list(w.height_m),
           **lw.terms,
           "gains": {"kp_leg": cfg.kp_leg, "kd_leg": cfg.kd_leg, "kp_arm": cfg.kp_arm,
                     "kd_arm": cfg.kd_arm, "k_att": cfg.balance.k_att,
                     "k_rate": cfg.balance.k_rate}}
    if w.schedule is None:
        rep["step_length_m"], rep["step_period_s"] = args.step_length, args.step_period
    else:
        from zmpwalk.schedule import format_schedule

        rep["schedule"] = format_schedule(w.schedule.commands)
    if w.height_model:
        rep["height_model"] = w.height_model
    return json_safe(rep)


def run(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from zmpwalk.errors import InvalidParameter
    from zmpwalk.league.agent import AgentConfig
    from zmpwalk.league.balance import BalanceGains
    from zmpwalk.league.run import LEAGUE_ROBOTS, league_walk
    from zmpwalk.league.walk_targets import constant_walk, scheduled_walk
    from zmpwalk.walking import WalkSpec

    if not 1 <= args.port <= 65535:
        raise InvalidParameter(f"--port {args.port} is out of range; expected 1..65535")
    from zmpwalk.league.client import check_reachable

    robot = LEAGUE_ROBOTS[args.robot]
    if args.schedule is not None:
        if args.step_length is not None or args.step_period is not None:
            raise InvalidParameter("--schedule replaces --step-length and --step-period; "
                                   "expected one or the other")
        h = "learned" if args.height is _UNSET else ("fixed" if args.height is None else args.height)
        check_reachable(args.host, args.port)
        walk = scheduled_walk(robot, args.schedule, args.duration, h)
    else:
        missing = [f for f, v in (("--step-length", args.step_length),
                                  ("--step-period", args.step_period)) if v is None]
        if missing:
            raise InvalidParameter(f"the following arguments are required: {', '.join(missing)} "
                                   "(or --schedule)")
        h = "fixed" if args.height in (_UNSET, None) else args.height
        WalkSpec(robot, args.step_length, args.step_period, duration=args.duration)  # ranges
        check_reachable(args.host, args.port)  # before planning: the fixed height is a search
        walk = constant_walk(robot, args.step_length, args.step_period, h, args.duration)
    cfg = AgentConfig()
    if args.feedback == "off":
        cfg = replace(cfg, balance=BalanceGains(0.0, 0.0))
    lw = league_walk(args.host, args.port, walk, args.robot, cfg)
    rep = agent_report(lw, args, cfg)
    if args.plot:
        from zmpwalk.league.plot import save_league_plot

        rep["files"] = {"plot": str(save_league_plot(args.plot, lw))}
    if args.json:
        print(json.dumps(rep, allow_nan=False))
    else:
        for k, v in rep.items():
            print(f"  {k:<24} {v:.6g}" if isinstance(v, float) else f"  {k:<24} {v}")
    return 0
