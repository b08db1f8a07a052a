"""Entry point of the ``zmpwalk`` command.

Each subcommand lives in its own module of this package exposing ``register(subparsers)``, which adds
its parser and sets ``func`` (``args -> int``). Heavy imports (MuJoCo, matplotlib) happen inside the
handlers so that ``zmpwalk --help`` and bad flags answer at once.

Bad input never shows a traceback: argparse errors and any :class:`~zmpwalk.errors.ZmpWalkError`
print one line ``zmpwalk: error: ...`` on stderr and exit with code 2.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from zmpwalk.errors import ZmpWalkError

#: Subcommand modules, in the order they appear in ``--help``.
COMMAND_MODULES = (
    "zmpwalk.cli.plan_cmd",
    "zmpwalk.cli.robot_cmd",
    "zmpwalk.cli.walk_cmd",
    "zmpwalk.cli.learn_cmd",
    "zmpwalk.cli.transition_cmd",
)

EXIT_USAGE = 2


class UsageError(Exception):
    """Raised by :class:`Parser` instead of printing usage and exiting."""


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line and exit code 2 (no usage dump)."""

    def error(self, message: str):  # type: ignore[override]
        raise UsageError(message)


def build_parser() -> Parser:
    parser = Parser(prog="zmpwalk", description=__doc__.splitlines()[0])
    from zmpwalk import __version__

    parser.add_argument("--version", action="version", version=f"zmpwalk {__version__}")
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


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; returns the process exit code (also used by ``sys.exit``)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        parser = build_parser()
        args = parser.parse_args(argv)
        return int(args.func(args) or 0)
    except UsageError as exc:
        print(f"zmpwalk: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except ZmpWalkError as exc:
        print(f"zmpwalk: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("zmpwalk: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
