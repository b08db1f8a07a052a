"""Energy of the walk in the RoboCup 3D league server (rcsssmj) beside our own simulator's.

For every grid speed of the paper (step length 0.06/0.10/0.14/0.18 m x period 0.4/0.6/0.8 s),
three heights as ``zmpwalk walk`` names them: ``fixed`` (the baseline fixed height that walks in
our simulator), ``rule`` (the reach rule) and ``learned`` (inside the learned model's region), the
agent walks
10 s in a headless ``rcssservermj --no-realtime`` started from `zmpwalk league setup`'s venv;
the same walk in our simulator comes from the agent's feed-forward episode. Prints JSON (and
writes it with ``--out``): per speed and height, the league terms and ours.

    python benchmarks/bench_league.py [--out docs/league/energy.json] [--speeds 0.06,0.6;...]
"""

from __future__ import annotations

import argparse
import json
import sys
import time

GRID = [(L, T) for L in (0.06, 0.10, 0.14, 0.18) for T in (0.4, 0.6, 0.8)]
KEEP = ("sum_tau2", "joule_energy_J", "distance_m", "commanded_distance_m", "fallen",
        "time_to_fall_s", "tracking_rms_rad", "peak_torque_ratio")


def main(argv=None) -> int:
    from zmpwalk.atomic import atomic_write_text
    from zmpwalk.errors import ZmpWalkError
    from zmpwalk.jsonsafe import json_safe
    from zmpwalk.league.agent import AgentConfig
    from zmpwalk.league.run import league_walk
    from zmpwalk.league.server import free_port, start_server, stop_server
    from zmpwalk.league.venv import setup
    from zmpwalk.league.walk_targets import constant_walk

    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=None)
    ap.add_argument("--speeds", default=None, help="'L,T;L,T' (default: the 12 grid speeds)")
    ap.add_argument("--feedforward", choices=("on", "off"), default="on",
                    help="send our simulator's torques as feed-forward (default on)")
    ap.add_argument("--feedback", choices=("on", "off"), default="on",
                    help="attitude damping (default on)")
    ap.add_argument("--heights", default="fixed,rule,learned",
                    help="comma-separated heights (default fixed,rule,learned)")
    ap.add_argument("--kp", type=float, default=None, help="leg kp [N m/rad] (default the agent's)")
    ap.add_argument("--kd", type=float, default=None, help="leg kd [N m s/rad]")
    args = ap.parse_args(argv)
    speeds = GRID if not args.speeds else [tuple(float(v) for v in s.split(","))
                                           for s in args.speeds.split(";")]
    setup(log=lambda m: print(m, file=sys.stderr))
    port, mport = free_port(), free_port()
    proc = start_server(aport=port, mport=mport)
    from dataclasses import replace

    from zmpwalk.league.balance import BalanceGains

    cfg = AgentConfig()
    cfg = replace(cfg, feedforward=args.feedforward == "on",
                  kp_leg=cfg.kp_leg if args.kp is None else args.kp,
                  kd_leg=cfg.kd_leg if args.kd is None else args.kd,
                  balance=cfg.balance if args.feedback == "on" else BalanceGains(0.0, 0.0))
    rows, t0 = [], time.perf_counter()
    try:
        for L, T in speeds:
            for height in args.heights.split(","):
                row = {"step_length_m": L, "step_period_s": T, "height": height}
                try:
                    walk = constant_walk("nao-rcss3d", L, T, height, 10.0)
                    lw = league_walk("127.0.0.1", port, walk, cfg=cfg)
                except ZmpWalkError as exc:
                    row.update(status="not planned", message=str(exc))
                    rows.append(row)
                    print(json.dumps(json_safe(row)), file=sys.stderr)
                    continue
                row.update(status="ok", height_m=list(walk.height_m),
                           league={k: lw.terms[k] for k in KEEP})
                if lw.sim_terms is not None:
                    row["ours"] = {k: lw.sim_terms[k] for k in KEEP}
                rows.append(row)
                print(json.dumps(json_safe(row)), file=sys.stderr)
    finally:
        stop_server(proc)
    out = json_safe({
        "server": "rcsssmj 0.2.1 (mujoco 3.5.0, 5 ms Euler x 4 = 20 ms cycle), --no-realtime",
        "agent": {"kp_leg": cfg.kp_leg, "kd_leg": cfg.kd_leg, "k_att": cfg.balance.k_att,
                  "k_rate": cfg.balance.k_rate, "feedforward": cfg.feedforward},
        "duration_s": 10.0, "wall_s": time.perf_counter() - t0, "walks": rows})
    text = json.dumps(out, indent=1, allow_nan=False)
    if args.out:
        atomic_write_text(args.out, text + "\n")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
