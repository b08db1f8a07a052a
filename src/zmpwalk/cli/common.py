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
