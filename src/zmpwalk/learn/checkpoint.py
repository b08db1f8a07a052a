"""Checkpoints: pickled run states written atomically (temp file in the same folder, fsync, rename).

A reader sees either the previous complete file or the new complete one, never a torn write, so a
run killed at any instant (SIGKILL included) resumes from its last finished iteration.
"""

from __future__ import annotations

import hashlib
import os
import pickle

from zmpwalk.atomic import atomic_write_bytes
from zmpwalk.errors import CheckpointError

FORMAT = 2  #: checkpoint format version
#: First bytes of a checkpoint (format 2): magic, then the SHA-256 of the pickle, then the pickle.
MAGIC = b"ZMPWALK-CHECKPOINT 2\n"
_DIGEST = 64  #: hex digits of the SHA-256 line
#: Largest checkpoint read [bytes] (one scenario's run pickles to ~1 MB; anything far larger is
#: not ours, and reading it whole could exhaust memory).
MAX_BYTES = 256 * 2**20
_LEGACY = b"\x80\x05"  #: format 1: a bare protocol-5 pickle of {"format": 1, "state": ...}


def save_checkpoint(path, state) -> None:
    """Pickle ``state`` to ``path`` atomically, behind a header and a SHA-256 of the pickle."""
    blob = pickle.dumps({"format": FORMAT, "state": state}, protocol=5)
    digest = hashlib.sha256(blob).hexdigest().encode()
    atomic_write_bytes(path, MAGIC + digest + b"\n" + blob)


def _refuse(path, why: str) -> CheckpointError:
    return CheckpointError(
        f"{str(path)!r} is not a checkpoint of this run ({why}); expected a checkpoint written "
        "by zmpwalk with the same --out (use another --out or drop --resume)")


def load_checkpoint(path):
    """The state saved by :func:`save_checkpoint` (format 2, or a format-1 bare pickle).

    Any file that is not one (unreadable, a folder, empty, truncated, random bytes, another
    program's pickle, a bit flipped anywhere) is refused before or while unpickling; the pickle
    is only loaded when its digest matches, so a corrupt file never reaches ``pickle``. Pickles
    run code when loaded: resume only from checkpoints your own runs wrote.

    Raises:
        CheckpointError (an InvalidParameter): the file is not a zmpwalk checkpoint of this format.
    """
    try:
        size = os.stat(path).st_size
        if size > MAX_BYTES:
            raise _refuse(path, f"{size} bytes, more than any checkpoint's {MAX_BYTES}")
        with open(path, "rb") as f:
            data = f.read(MAX_BYTES + 1)
    except OSError as exc:
        raise _refuse(path, f"cannot be read: {exc.strerror or exc}") from None
    if not data:
        raise _refuse(path, "empty file")
    if data.startswith(MAGIC):
        head = len(MAGIC)
        digest, blob = data[head:head + _DIGEST], data[head + _DIGEST + 1:]
        if data[head + _DIGEST:head + _DIGEST + 1] != b"\n" or \
                hashlib.sha256(blob).hexdigest().encode() != digest:
            raise _refuse(path, "corrupt: its checksum does not match (truncated or altered)")
    elif data.startswith(_LEGACY):
        blob = data
    else:
        raise _refuse(path, "no zmpwalk checkpoint header")
    try:
        obj = pickle.loads(blob)
    except Exception as exc:  # noqa: BLE001 - any failure of a foreign pickle is "not ours"
        raise _refuse(path, f"cannot be unpickled: {type(exc).__name__}") from None
    if not isinstance(obj, dict) or obj.get("format") not in (1, FORMAT) or "state" not in obj:
        raise _refuse(path, f"not a zmpwalk checkpoint of format {FORMAT}")
    return obj["state"]

