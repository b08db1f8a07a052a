"""Checkpoints: pickled run states written atomically (temp file in the same folder, fsync, rename).

A reader sees either the previous complete file or the new complete one, never a torn write, so a
run killed at any instant (SIGKILL included) resumes from its last finished iteration.
"""

from __future__ import annotations

import pickle

from zmpwalk.atomic import atomic_write_bytes
from zmpwalk.errors import InvalidParameter

FORMAT = 1  #: checkpoint format version


def save_checkpoint(path, state) -> None:
    """Pickle ``state`` to ``path`` atomically."""
    atomic_write_bytes(path, pickle.dumps({"format": FORMAT, "state": state}, protocol=5))


def load_checkpoint(path):
    """The state saved by :func:`save_checkpoint`.

    Raises:
        InvalidParameter: the file is not a zmpwalk checkpoint of this format.
    """
    try:
        with open(path, "rb") as f:
            blob = pickle.load(f)
    except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError) as exc:
        raise InvalidParameter(f"checkpoint {str(path)!r} cannot be read ({exc})") from None
    if not isinstance(blob, dict) or blob.get("format") != FORMAT:
        raise InvalidParameter(f"checkpoint {str(path)!r} is not a zmpwalk checkpoint of format {FORMAT}")
    return blob["state"]
