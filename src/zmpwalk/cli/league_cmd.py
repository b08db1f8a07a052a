"""``zmpwalk league setup|server``: the RoboCup 3D league's MuJoCo server in its own venv.

``setup [--venv PATH]`` creates the venv (default ``~/.cache/zmpwalk/rcsssmj-venv``), installs
``rcsssmj==0.2.1`` and exports our ``nao-rcss3d`` model into the server's robot folder
(idempotent). ``server [--venv PATH] [--host H] [--aport N] [--mport N] [--realtime]`` runs
``rcssservermj --no-render`` in the foreground (``--no-realtime`` unless ``--realtime``); Ctrl-C
or SIGTERM stops it cleanly (exit 0).
"""

from __future__ import annotations

import argparse


def _port(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    if not 1 <= v <= 65535:
        raise argparse.ArgumentTypeError(f"port {v} is out of range; expected 1..65535")
    return v


def register(subparsers) -> None:
    p = subparsers.add_parser("league", help="install and run the RoboCup 3D league server (rcsssmj)")
    sub = p.add_subparsers(dest="league_command", metavar="ACTION", parser_class=type(p))
    sub.required = True
    s = sub.add_parser("setup", help="create the server's venv, install rcsssmj and our robot")
    s.add_argument("--venv", default=None, metavar="PATH",
                   help="venv folder (default ~/.cache/zmpwalk/rcsssmj-venv)")
    s.set_defaults(func=run_setup)
    r = sub.add_parser("server", help="run the server headless in the foreground")
    r.add_argument("--venv", default=None, metavar="PATH", help="venv folder of `league setup`")
    r.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    r.add_argument("--aport", type=_port, default=60000, help="agent port (default 60000)")
    r.add_argument("--mport", type=_port, default=60001, help="monitor port (default 60001)")
    r.add_argument("--realtime", action="store_true",
                   help="step in real time (default: as fast as the agents answer, sync mode)")
    r.set_defaults(func=run_server)


def run_setup(args: argparse.Namespace) -> int:
    from zmpwalk.league.venv import setup

    setup(args.venv)
    return 0


def run_server(args: argparse.Namespace) -> int:
    from zmpwalk.league.server import run_foreground

    return run_foreground(args.venv, args.host, args.aport, args.mport, args.realtime)
