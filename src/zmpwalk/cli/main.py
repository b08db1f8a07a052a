"""Entry point of the ``zmpwalk`` command.

Each subcommand lives in its own module of this package exposing ``register(subparsers)``, which adds
its parser and sets ``func`` (``args -> int``). Heavy imports (MuJoCo, matplotlib) happen inside the
handlers so that ``zmpwalk --help`` and bad flags answer at once.

:func:`main` is the one error boundary of the CLI. Exit codes:

* 0: the command ran (a fall is a measurement).
* 2: the user's input cannot work: a bad flag or value (argparse, any
  :class:`~zmpwalk.errors.ZmpWalkError` but a simulation failure), an output path that cannot be
  written, a file-system error (permissions, disk full, read-only), an unusable rendering back-end
  (``MUJOCO_GL``), out of memory. One line ``zmpwalk: error: ...`` on stderr naming the value and
  what is valid.
* 1: the simulation failed (:class:`~zmpwalk.errors.SimulationError`, or a command reporting it).
* 3: a bug in zmpwalk: one line ``zmpwalk: internal error: ...``; ``--debug`` (anywhere on the
  command line, or ``ZMPWALK_DEBUG=1``) shows the traceback instead, of any error.
* 130: interrupted (Ctrl-C).

Before a command runs, every output flag (argument types :func:`~zmpwalk.cli.common.output_file`
and :func:`~zmpwalk.cli.common.output_dir`) has been checked while parsing, two output flags may
not name the same file, and commands that simulate check ``MUJOCO_GL`` and that MuJoCo imports.
``--quiet`` (anywhere, like ``--debug``) turns the progress bars off; they are drawn on stderr
only when it is a terminal.
"""

from __future__ import annotations

import argparse
import errno
import importlib
import os
import re
import sys
from collections.abc import Sequence

from zmpwalk.errors import SimulationError, ZmpWalkError

#: Subcommand modules, in the order they appear in ``--help``.
COMMAND_MODULES = (
    "zmpwalk.cli.plan_cmd",
    "zmpwalk.cli.robot_cmd",
    "zmpwalk.cli.walk_cmd",
    "zmpwalk.cli.learn_cmd",
    "zmpwalk.cli.transition_cmd",
    "zmpwalk.cli.league_cmd",
    "zmpwalk.cli.agent_cmd",
)
#: Commands that never simulate or render (no ``MUJOCO_GL`` check); any other one is checked.
PURE_COMMANDS = frozenset({"plan", "robot"})
#: Flags read by :func:`main` itself, wherever they stand before a ``--``.
GLOBAL_FLAGS = ("--debug", "--quiet")

EXIT_OK = 0
EXIT_SIM_FAILED = 1
EXIT_USAGE = 2
EXIT_INTERNAL = 3
EXIT_INTERRUPTED = 130

#: What an OSError's errno asks of the user (the message's "expected ...").
_ERRNO_HINTS = {
    errno.ENOSPC: "free space on its disk",
    errno.EDQUOT: "room in your disk quota",
    errno.EACCES: "a path you may write",
    errno.EPERM: "a path you may write",
    errno.EROFS: "a writable file system",
    errno.ENOENT: "an existing path",
    errno.ENOTDIR: "a path whose parents are folders",
    errno.EISDIR: "a file, not a folder",
    errno.ENAMETOOLONG: "a shorter path",
    errno.EMFILE: "fewer open files (raise ulimit -n)",
    errno.EFBIG: "a smaller file",
}


class UsageError(Exception):
    """Raised by :class:`Parser` instead of printing usage and exiting."""


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line and exit code 2 (no usage dump)."""

    def error(self, message: str):  # type: ignore[override]
        raise UsageError(message)


def build_parser() -> Parser:
    parser = Parser(prog="zmpwalk", description=__doc__.splitlines()[0],
                    epilog="Exit codes: 0 ran, 1 simulation failed, 2 bad input (one line on "
                    "stderr), 3 internal error. --debug and --quiet may stand anywhere.")
    from zmpwalk import __version__

    parser.add_argument("--version", action="version", version=f"zmpwalk {__version__}")
    parser.add_argument("--debug", action="store_true",
                        help="show the traceback of an error instead of one line")
    parser.add_argument("--quiet", action="store_true", help="no progress bars")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    sub.required = True
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:  # a subcommand not written yet
            if exc.name != name:
                raise
            continue
        module.register(sub)
    return parser


def split_global_flags(argv: Sequence[str]) -> tuple[list[str], set[str]]:
    """``argv`` without the :data:`GLOBAL_FLAGS` before a ``--``, and the set of those found."""
    rest, found, literal = [], set(), False
    for a in argv:
        if not literal and a in GLOBAL_FLAGS:
            found.add(a)
            continue
        literal = literal or a == "--"
        rest.append(a)
    return rest, found


def one_line(text: str) -> str:
    """``text`` on one line (newlines and runs of blanks become one space)."""
    return " ".join(str(text).split())


def usage_hint(message: str, argv: Sequence[str]) -> str:
    """``message`` plus a hint when argparse took a negative value for a flag."""
    m = re.match(r"argument (-[-\w]+)(?:/-[-\w]+)*: expected one argument", message)
    if not m:
        return message
    flag = m.group(1)
    for i, a in enumerate(argv[:-1]):
        if a == flag and argv[i + 1].startswith("-") and re.match(r"-[\d.]", argv[i + 1]):
            return (f"{message}; a value that starts with '-' must be joined to its flag: "
                    f"{flag}={argv[i + 1]}")
    return message


def os_error_message(exc: OSError) -> str:
    """One line naming the file (when known), the system's reason and what would work."""
    reason = exc.strerror or str(exc) or type(exc).__name__
    where = f"{str(exc.filename)!r}: " if exc.filename is not None else ""
    hint = _ERRNO_HINTS.get(exc.errno)
    return f"{where}{reason}" + (f"; expected {hint}" if hint else "")


def check_distinct_outputs(args: argparse.Namespace) -> None:
    """Two output flags naming the same file would overwrite one result with another."""
    from zmpwalk.cli.common import OutputPath
    from zmpwalk.outpaths import check_distinct

    outs = {f"--{k.replace('_', '-')}": v for k, v in vars(args).items() if isinstance(v, OutputPath)}
    check_distinct(outs)


def check_simulator() -> None:
    """A valid ``MUJOCO_GL`` and a MuJoCo that imports with it (its back-end libraries present)."""
    from zmpwalk.errors import RenderError
    from zmpwalk.glenv import check_mujoco_gl

    check_mujoco_gl()
    os.environ.setdefault("MUJOCO_GL", "egl")
    try:
        import mujoco  # noqa: F401
    except Exception as exc:  # noqa: BLE001 - e.g. osmesa without libOSMesa: AttributeError
        raise RenderError(
            f"MuJoCo cannot start with MUJOCO_GL = {os.environ['MUJOCO_GL']!r} "
            f"({type(exc).__name__}: {exc}); expected a back-end whose libraries are installed "
            "(egl: libegl1; osmesa: libosmesa6)") from None


def _run(argv: list[str], flags: set[str]) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    args.debug = "--debug" in flags or bool(getattr(args, "debug", False))
    if "--quiet" in flags:
        args.quiet = True
    if getattr(args, "quiet", False):
        from zmpwalk import progress

        progress.QUIET = True
    check_distinct_outputs(args)
    if args.command not in PURE_COMMANDS:
        check_simulator()
    return int(args.func(args) or 0)


def _describe(exc: Exception, argv: Sequence[str]) -> tuple[str, int]:
    """The one stderr line and the exit code of a failure that reached the boundary."""
    if isinstance(exc, UsageError):
        return f"zmpwalk: error: {one_line(usage_hint(str(exc), argv))}", EXIT_USAGE
    if isinstance(exc, SimulationError):
        return f"zmpwalk: error: simulation failed: {one_line(exc)}", EXIT_SIM_FAILED
    if isinstance(exc, ZmpWalkError):
        return f"zmpwalk: error: {one_line(exc)}", EXIT_USAGE
    if isinstance(exc, OSError):
        return f"zmpwalk: error: {one_line(os_error_message(exc))}", EXIT_USAGE
    if isinstance(exc, MemoryError):
        return ("zmpwalk: error: out of memory; expected a smaller run (fewer trials, a shorter "
                "walk, a smaller video)"), EXIT_USAGE
    return (f"zmpwalk: internal error: {type(exc).__name__}: {one_line(exc)} (a bug in "
            "zmpwalk; --debug shows the traceback)"), EXIT_INTERNAL


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; returns the process exit code (also used by ``sys.exit``)."""
    argv, flags = split_global_flags(sys.argv[1:] if argv is None else argv)
    debug = "--debug" in flags or os.environ.get("ZMPWALK_DEBUG", "") not in ("", "0")
    from zmpwalk import progress

    quiet_before = progress.QUIET
    try:
        return _run(argv, flags)
    except BrokenPipeError:  # stdout closed early (| head): nothing left to say
        try:
            sys.stdout = open(os.devnull, "w")  # noqa: SIM115 - no flush error at exit
        except OSError:
            pass
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("zmpwalk: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as exc:  # noqa: BLE001 - the boundary: one line unless --debug
        if debug:
            raise
        message, code = _describe(exc, argv)
        print(message, file=sys.stderr)
        return code
    finally:
        progress.QUIET = quiet_before


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
