"""Argument types shared by subcommands: they raise argparse errors naming the bad value."""

from __future__ import annotations

import argparse
import math


def finite_float(text: str) -> float:
    """argparse type: a finite float (rejects nan/inf with a message naming the value)."""
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"{text!r} is not finite")
    return v


def float_list(n: int):
    """argparse type factory: exactly ``n`` comma-separated finite floats."""

    def parse(text: str) -> tuple[float, ...]:
        parts = [p.strip() for p in text.split(",")]
        if len(parts) != n:
            raise argparse.ArgumentTypeError(
                f"{text!r} has {len(parts)} comma-separated values; expected {n}"
            )
        return tuple(finite_float(p) for p in parts)

    return parse


def positive_int(text: str) -> int:
    """argparse type: an integer >= 1 (the message quotes the text as given)."""
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"{text!r} is out of range; expected an integer >= 1")
    return v


def _reraise(exc: Exception):
    raise argparse.ArgumentTypeError(str(exc)) from None


def int_in(name: str, rng: tuple[int, int]):
    """argparse type factory: an integer within ``rng`` (inclusive); the message is the Python
    API's (:func:`zmpwalk.validate.check_int`), e.g. ``trials = 0 is out of range; expected 1 <=
    trials <= 1000``."""
    from zmpwalk.errors import InvalidParameter
    from zmpwalk.validate import check_int

    def parse(text: str) -> int:
        try:
            v = int(text.strip())
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        try:
            return check_int(name, v, *rng)
        except InvalidParameter as exc:
            _reraise(exc)

    parse.__name__ = name
    return parse


def input_file(text: str) -> str:
    """argparse type: an existing, readable regular file (a named pipe would block the read)."""
    import os
    import stat

    if not text.strip() or "\x00" in text:
        raise argparse.ArgumentTypeError(f"{text!r} is not a file path")
    try:
        mode = os.stat(text).st_mode
    except OSError as exc:
        raise argparse.ArgumentTypeError(f"{text!r}: {exc.strerror}; expected an existing "
                                         "file") from None
    if not stat.S_ISREG(mode):
        from zmpwalk.atomic import special_kind

        raise argparse.ArgumentTypeError(f"{text!r} is {special_kind(mode)}; expected a "
                                         "regular file")
    if not os.access(text, os.R_OK):
        raise argparse.ArgumentTypeError(f"{text!r} is not readable; expected a readable file")
    return text


class OutputPath(str):
    """A validated output path (a str), so that the CLI can find every output flag of a command."""


def output_file(text: str) -> OutputPath:
    """argparse type: a file that can be written (:func:`zmpwalk.outpaths.check_output_file`),
    checked when the flags are parsed, before any work."""
    from zmpwalk.errors import OutputPathError
    from zmpwalk.outpaths import check_output_file

    try:
        check_output_file(text, flag="")
    except OutputPathError as exc:
        _reraise(exc)
    return OutputPath(text)


def output_dir(files: tuple[str, ...] = (), dirs: tuple[str, ...] = ()):
    """argparse type factory: a folder that is (or can be made) writable, with ``files`` and
    ``dirs`` inside it writable too (:func:`zmpwalk.outpaths.check_output_dir`)."""
    from zmpwalk.errors import OutputPathError
    from zmpwalk.outpaths import check_output_dir

    def parse(text: str) -> OutputPath:
        try:
            check_output_dir(text, flag="", files=files, dirs=dirs)
        except OutputPathError as exc:
            _reraise(exc)
        return OutputPath(text)

    parse.__name__ = "output_dir"
    return parse


def scheduler_url(text: str) -> str:
    """argparse type: ``tcp://HOST:PORT`` (or ``tls://``, ``inproc://``), port 1..65535."""
    import re

    m = re.fullmatch(r"(tcp|tls|inproc|ucx)://([^\s:/]+|\[[0-9a-fA-F:]+\]):(\d{1,5})/?", text.strip())
    if not m or not 1 <= int(m.group(3)) <= 65535:
        raise argparse.ArgumentTypeError(f"{text!r} is not a scheduler address; expected "
                                         "tcp://HOST:PORT with a port 1..65535")
    return text.strip()
