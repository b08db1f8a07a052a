"""S-expressions and message framing of the league protocol (SimSpark's, which rcsssmj keeps).

Every message on the TCP stream is a 4-byte big-endian unsigned length followed by that many
bytes of UTF-8 S-expressions, e.g. ``(time (now 1.24))(HJ (n LKneePitch)(ax 12.5)(vx -3.1))``.
A message holds several top-level expressions; atoms are runs of characters other than
parentheses and whitespace. :func:`parse` returns nested lists of ``str`` atoms.
"""

from __future__ import annotations

import re
import struct

from zmpwalk.errors import ZmpWalkError

#: Largest message accepted [bytes] (a perception of one robot is ~3 KB; vision adds ~2 KB).
MAX_MESSAGE = 1 << 20
_TOKEN = re.compile(rb"\(|\)|[^\s()]+")


class ProtocolError(ZmpWalkError):
    """A message that is not the league protocol (bad length prefix or S-expression)."""


def frame(payload: bytes) -> bytes:
    """``payload`` with its 4-byte big-endian length prefix."""
    if len(payload) > MAX_MESSAGE:
        raise ProtocolError(f"message of {len(payload)} bytes; expected at most {MAX_MESSAGE}")
    return struct.pack(">I", len(payload)) + payload


def frame_length(prefix: bytes) -> int:
    """The payload length announced by a 4-byte prefix (raises on an absurd length)."""
    if len(prefix) != 4:
        raise ProtocolError(f"length prefix of {len(prefix)} bytes; expected 4")
    (n,) = struct.unpack(">I", prefix)
    if n > MAX_MESSAGE:
        raise ProtocolError(f"announced message length {n} bytes; expected at most {MAX_MESSAGE}")
    return n


def parse(payload: bytes) -> list:
    """The top-level expressions of ``payload`` as nested lists of atoms (``str``)."""
    stack: list[list] = [[]]
    for tok in _TOKEN.findall(payload):
        if tok == b"(":
            stack.append([])
        elif tok == b")":
            if len(stack) == 1:
                raise ProtocolError(f"unbalanced ')' in {payload[:80]!r}")
            done = stack.pop()
            stack[-1].append(done)
        else:
            stack[-1].append(tok.decode("utf-8", "replace"))
    if len(stack) != 1:
        raise ProtocolError(f"{len(stack) - 1} unclosed '(' in {payload[:80]!r}")
    return stack[0]


def _atom(v) -> str:
    if isinstance(v, float):
        text = f"{v:.6g}"
        if "inf" in text or "nan" in text:
            raise ProtocolError(f"non-finite value {v} in a command")
        return text
    text = str(v)
    if not text or any(ch in text for ch in "() \t\r\n"):
        raise ProtocolError(f"atom {text!r} is empty or holds parentheses/whitespace")
    return text


def dumps(*exprs) -> bytes:
    """Encode expressions (tuples/lists of atoms, nested allowed) without the length prefix."""

    def enc(e) -> str:
        if isinstance(e, list | tuple):
            return "(" + " ".join(enc(x) for x in e) + ")"
        return _atom(e)

    return "".join(enc(e) for e in exprs).encode("utf-8")
